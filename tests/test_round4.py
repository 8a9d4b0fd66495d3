"""Never silently wrong, round 4: the cases that hostile use found on the FRF, the modes,
studies, architectures and the Python API, each held to a refusal that names the
argument or key and its value (a PkmError in the API, one line and exit 2 on the CLI),
or to the result the documentation promises."""

from __future__ import annotations

import inspect
import math
from pathlib import Path

import numpy as np
import pytest

import pkmkit
from pkmkit import PkmError
from pkmkit.analysis.modes import natural_modes
from pkmkit.analysis.response import frequency_response
from pkmkit.cli import main
from pkmkit.design import models_dir
from pkmkit.errors import InvalidDesign, InvalidParameter, InvalidStudy, UnreachablePose

MODELS = models_dir()


def _file(tmp_path: Path, base: str, old: str, new: str, name: str | None = None) -> Path:
    text = (MODELS / f"{base}.toml").read_text(encoding="utf-8")
    assert old in text, old
    path = tmp_path / f"{name or base}.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


def _cli(argv, capsys) -> str:
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert status == 2, (out, err)
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


# --- the API: arguments checked where they enter ---------------------------------------


@pytest.fixture(scope="module")
def stewart_result():
    return pkmkit.stiffness(pkmkit.load_design("stewart"))


@pytest.mark.parametrize(
    "offset, needle",
    [("abc", "'abc'"), ([1.0, 2.0], "[1.0, 2.0]"), ([math.nan, 0, 0], "nan"), (None, "None")],
)
def test_about_refuses_a_bad_point(stewart_result, offset, needle):
    with pytest.raises(InvalidParameter, match="offset") as err:
        stewart_result.about(offset)
    assert needle in str(err.value)


@pytest.mark.parametrize("limit", [-1, 0, 1.0, math.nan, math.inf, 1e13, "1e3", True])
def test_condition_limits_lie_in_their_range(stewart_result, limit):
    design = pkmkit.load_design("stewart")
    tasks = pkmkit.reference_task(design)[None]
    with pytest.raises(InvalidParameter, match="limit"):
        pkmkit.batch_stiffness(design, tasks, limit=limit)
    batch = pkmkit.batch_stiffness(design, tasks)
    with pytest.raises(InvalidParameter, match="limit"):
        batch.flagged(limit)
    with pytest.raises(InvalidParameter, match="limit"):
        stewart_result.near_singular(limit)


def test_a_good_limit_still_flags_nothing_at_home():
    design = pkmkit.load_design("stewart")
    batch = pkmkit.batch_stiffness(design, pkmkit.reference_task(design)[None], limit=1e12)
    assert (batch.status == 0).all() and not batch.flagged(1e12).any()


def test_rus6_singular_yaw_with_a_nan_limit_is_refused():
    from helpers.singular_poses import rus6_singular_yaw

    design = pkmkit.load_design("rus6")
    task = np.array([[0.0, 0.0, 0.68, 0.0, 0.0, rus6_singular_yaw()]])
    with pytest.raises(InvalidParameter, match="limit = nan"):
        pkmkit.batch_stiffness(design, task, limit=math.nan)


@pytest.mark.parametrize("design", ["hexapod", "stewart", "head3prs", "exechon", "hexaglide"])
def test_k_link_on_a_design_without_lumped_links_is_refused(design):
    loaded = pkmkit.load_design(design)
    assert not loaded.lumped_links
    with pytest.raises(InvalidParameter, match=f"k_link = 1000000.0: {design} has no lumped"):
        pkmkit.stiffness(loaded, None, k_link=1e6)
    with pytest.raises(InvalidParameter, match="k_link"):
        pkmkit.batch_stiffness(loaded, pkmkit.reference_task(loaded)[None], 1e6)


def test_k_link_still_acts_where_the_design_has_lumped_links():
    design = pkmkit.load_design("rus6")
    rigid, flexible = pkmkit.stiffness(design), pkmkit.stiffness(design, k_link=1e5)
    assert np.abs(rigid.stiffness - flexible.stiffness).max() > 1e-3 * np.abs(rigid.stiffness).max()


BANDS = [("a", 5), (5.0,), (5.0, math.inf), (0.0, 5.0), (10.0, 5.0), (math.nan, 5.0), "5:10"]


@pytest.mark.parametrize("band", BANDS, ids=[repr(b) for b in BANDS])
def test_the_band_is_two_finite_increasing_numbers(band):
    with pytest.raises(InvalidParameter, match="band"):
        frequency_response(pkmkit.load_design("stewart"), band=band)


@pytest.mark.parametrize("damping", ["0.02", -0.1, 1.0, math.nan, 0.0, True])
def test_damping_is_a_ratio(damping):
    with pytest.raises(InvalidParameter, match="damping"):
        frequency_response(pkmkit.load_design("stewart"), damping=damping)


@pytest.mark.parametrize("points", [5, 10.0, "100", 10**6, True])
def test_points_are_a_bounded_count(points):
    with pytest.raises(InvalidParameter, match="points"):
        frequency_response(pkmkit.load_design("stewart"), points=points)


@pytest.mark.parametrize("iterations", [2.5, 0, -1, "50", True])
def test_forward_kinematics_iterations_are_a_count(iterations):
    from pkmkit.kinematics.chains import forward_kinematics

    design = pkmkit.load_design("hexapod")
    with pytest.raises(InvalidParameter, match="iterations"):
        forward_kinematics(design, np.zeros(6), iterations)


@pytest.mark.parametrize("values", [[0.2], [0.2, 0.6, 1.0], ["a", "b"], [math.nan, 0.6]])
def test_a_study_evaluation_takes_one_value_per_parameter(values):
    from pkmkit.study.spec import load_study

    study = load_study(Path(__file__).resolve().parents[1] / "studies" / "hexapod-layout.toml")
    with pytest.raises(InvalidParameter, match=r"one per parameter|real numbers"):
        study.document_for(values)


@pytest.mark.parametrize("folder", [None, 5, "", 1.5])
def test_model_folders_are_paths(folder):
    from pkmkit.pinocchio import ConstraintMachine, PinocchioChains, load_model_folder

    design = pkmkit.load_design("rus6")
    for call in (
        lambda: pkmkit.PinocchioMachine.from_folder(design, folder),
        lambda: ConstraintMachine.from_folder(design, folder),
        lambda: load_model_folder(design, folder),
        lambda: PinocchioChains.from_folder(pkmkit.load_design("hexapod"), folder),
    ):
        with pytest.raises(InvalidParameter, match="folder"):
            call()


@pytest.mark.parametrize(
    "compliance, needle",
    [(-np.eye(6), "semi-definite"), (np.full((6, 6), np.nan), "finite"), (np.eye(3), "square")],
)
def test_modes_of_refuses_what_is_no_compliance(compliance, needle):
    from pkmkit.analysis.modes import modes_of

    with pytest.raises(InvalidParameter, match=needle):
        modes_of(compliance, np.eye(6))


@pytest.mark.parametrize("count", [0, -1, -3, 2.0, "3", True])
def test_mode_counts_are_positive_integers(count):
    with pytest.raises(InvalidParameter, match="count"):
        natural_modes(pkmkit.load_design("stewart"), count=count)


# --- the modes and the FRF --------------------------------------------------------------


def _slides(tmp_path: Path) -> Path:
    return _file(
        tmp_path,
        "head3prs",
        "[stiffness]",
        "[architecture.actuator]\nmass = 12.0\n\n[stiffness]",
        "slides",
    ).with_suffix(".toml")


def test_the_cli_and_the_api_give_the_same_first_mode(capsys):
    import json

    for name in ("hexapod", "exechon", "head3prs", "stewart_beams"):
        design = pkmkit.load_design(name)
        pose = [str(v) for v in _cli_pose(design)]
        assert main(["modes", name, "--pose", *pose, "--json", "--count", "3"]) == 0
        printed = json.loads(capsys.readouterr().out)
        api = natural_modes(design, count=3)
        assert printed["model"] == api.model
        assert printed["frequencies_hz"][0] == pytest.approx(api.frequencies[0], rel=1e-12)


def _cli_pose(design):
    task = pkmkit.reference_task(design)
    return [
        math.degrees(v) if n in ("roll", "pitch", "yaw") else v
        for n, v in zip(design.task_coordinates, task)
    ]


def test_declared_slide_masses_count_in_the_default_modes(tmp_path, capsys):
    """head3prs with 12 kg slides and its links as beams: the structure model counts
    the slides; without the beams the rigid-legs model does, and the platform model
    says what it leaves out."""
    path = _slides(tmp_path)
    design = pkmkit.load_design(path)
    found = natural_modes(design, count=3)
    assert found.model == "structure"
    slides = [kg for part, kg in found.masses if part.endswith(".slide")]
    assert slides == [12.0, 12.0, 12.0]
    text = path.read_text(encoding="utf-8")
    start = text.index("[architecture.link]")
    rigid = tmp_path / "rigid_slides.toml"
    rigid.write_text(text[:start] + text[text.index("[architecture.actuator]") :], "utf-8")
    design = pkmkit.load_design(rigid)
    found = natural_modes(design, count=3)
    assert found.model == "rigid-legs"
    assert sum(kg for _, kg in found.masses) == pytest.approx(25.0 + 36.0)
    light = natural_modes(design, count=3, model="platform")
    assert found.frequencies[0] < light.frequencies[0]  # the slides' mass lowers it
    assert [p for p, _ in light.left_out] == ["leg1.slide", "leg2.slide", "leg3.slide"]
    assert main(["modes", str(rigid), "--pose", "0.5", "0", "0", "--model", "platform"]) == 0
    assert "left out by this model: 36 kg" in capsys.readouterr().out


def test_rigid_legs_modes_print_their_energy_share(capsys):
    import json

    pose = ["0", "0", "0.7", "0", "0", "0"]
    argv = ["modes", "stewart_beams", "--pose", *pose, "--model", "rigid-legs", "--json"]
    assert main(argv) == 0
    document = json.loads(capsys.readouterr().out)
    for mode in document["modes"]:
        assert 0.0 < mode["platform_energy_share"] <= 1.0 + 1e-12
        assert mode["dominant"] in ("platform", "legs")


def _participating_top(response_design):
    """The highest mode with more than 3 % of the tool's static compliance in a
    direction, from the modes directly (not from the band code)."""
    found = natural_modes(response_design, count=48)
    r = found.pose.rotation @ np.asarray(response_design.tool.point, dtype=float)
    S = np.hstack([-pkmkit.spatial.pose.skew(r), np.eye(3)])
    static = np.diag(S @ found.compliance @ S.T)
    u = S @ found.shapes
    share = (u**2 / (2 * np.pi * found.frequencies) ** 2).T / static
    return float(found.frequencies[(share > 0.03).any(axis=1)].max())


@pytest.mark.parametrize("k_act", [2.0e7, 2.0e8])
def test_the_default_band_holds_the_mode_of_every_direction(tmp_path, k_act):
    """A tube-strut hexapod: its default band reaches 1.5× the highest mode that carries
    a few percent of the tool's compliance, and its minima equal those of a wide band."""
    path = _file(tmp_path, "hexapod", "k_act = 2.0e7", f"k_act = {k_act:g}", f"hex{k_act:g}")
    design = pkmkit.load_design(path)
    default = frequency_response(design)
    assert default.frequencies_hz[-1] >= 1.5 * _participating_top(design) * (1 - 1e-12)
    wide = frequency_response(design, band=(1.0, 10 * default.frequencies_hz[-1]))
    for axis, (value, at) in default.minimum_dynamic_stiffness().items():
        best, _ = wide.minimum_dynamic_stiffness()[axis]
        assert value == pytest.approx(best, rel=1e-3), axis
        assert not default.at_edge(at), axis


def test_a_minimum_at_the_band_edge_is_said(tmp_path, capsys):
    import json

    out = str(tmp_path / "frf")
    assert main(["frf", "hexapod", "--band", "1:20", "--out", out, "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["at_band_edge"] == {"x": True, "y": True, "z": True}
    assert main(["frf", "hexapod", "--band", "1:20", "--out", out, "--force"]) == 0
    assert "at the band's edge" in capsys.readouterr().out


# --- design files, architectures and studies ------------------------------------------


def test_a_rod_on_a_fixed_link_kind_is_refused(tmp_path):
    rod = "[architecture.link.rod]\nE = 210e9\nnu = 0.3\ndensity = 7850.0\nsection = 'rectangle'\nwidth = 0.03\nheight = 0.02\n\n[stiffness]"
    for base in ("head3prs", "hexaglide"):
        text = (MODELS / f"{base}.toml").read_text(encoding="utf-8")
        if "[architecture.link]" not in text:
            continue
        path = _file(tmp_path, base, "[stiffness]", rod, f"{base}_rod")
        with pytest.raises(InvalidDesign, match=r"architecture\.link\.rod.*fixed length"):
            pkmkit.load_design(path)


def test_cone_180_means_no_limit(tmp_path):
    path = _file(
        tmp_path, "hexapod", "stroke = [0.45, 0.95]", "stroke = [0.45, 0.95]\njoint_cone_deg = 180"
    )
    design = pkmkit.load_design(path)
    plain = pkmkit.load_design("hexapod")
    assert all(j.cone is None for leg in design.legs for j in leg.joints)
    a, b = pkmkit.stiffness(design), pkmkit.stiffness(plain)
    assert np.array_equal(a.compliance, b.compliance)


@pytest.mark.parametrize(
    "old, new, key",
    [
        ("wall = 0.005", "wall = 0.03", "architecture.link.wall"),
        ("stroke = [0.45, 0.95]", "stroke = [0.45, 0.55]", "architecture.stroke"),
        (
            "[stiffness]",
            "[architecture.actuator]\nmass = 2.0\ninertia = [1.0, 1.0, 5.0, 0.0, 0.0, 0.0]\n\n[stiffness]",
            "architecture.actuator.inertia",
        ),
    ],
)
def test_architecture_refusals_name_the_key_the_user_wrote(tmp_path, capsys, old, new, key):
    path = _file(tmp_path, "hexapod", old, new)
    with pytest.raises(InvalidDesign) as err:
        pkmkit.load_design(path)
    assert err.value.key == key
    line = _cli(["table", path], capsys)
    assert f"'{key}'" in line and "leg[" not in line


@pytest.mark.parametrize(
    "parameter, pair",
    [
        ("architecture.platform_radius", [-0.1, 0.2]),
        ("architecture.base_gap_deg", [100.0, 130.0]),
        ("architecture.home_height", [0.3, 0.7]),
    ],
)
def test_a_study_checks_the_ends_of_its_ranges(tmp_path, capsys, parameter, pair):
    study = tmp_path / "study.toml"
    study.write_text(
        'name = "s"\ndesign = "hexapod"\n[parameters]\n'
        f'"{parameter}" = {{ range = [{pair[0]}, {pair[1]}] }}\n'
        '[sampling]\nmethod = "grid"\npoints = 3\n[evaluation]\nresolution = 5\n',
        encoding="utf-8",
    )
    from pkmkit.study.spec import load_study

    with pytest.raises(InvalidStudy) as err:
        load_study(study)
    assert err.value.key == f"parameters.{parameter}"
    line = _cli(["sweep", study, "--out", tmp_path / "out"], capsys)
    assert parameter in line
    assert not (tmp_path / "out").exists()


def test_a_grid_value_outside_the_schema_is_named(tmp_path):
    from pkmkit.study.spec import load_study

    study = tmp_path / "study.toml"
    study.write_text(
        'name = "s"\ndesign = "hexapod"\n[parameters]\n'
        '"architecture.platform_radius" = { values = [0.2, 0.18, -0.05] }\n'
        '[sampling]\nmethod = "grid"\n[evaluation]\nresolution = 5\n',
        encoding="utf-8",
    )
    with pytest.raises(InvalidStudy, match=r"-0\.05"):
        load_study(study)


# --- the command line -----------------------------------------------------------------


def test_fk_out_of_stroke_names_the_stroke_not_a_passive_leg(capsys):
    line = _cli(["fk", "hexapod", "--joints", 0.6816, 0.6816, 0.96, 0.6816, 0.6816, 0.6816], capsys)
    assert "0.96" in line and "0.95" in line and "passive" not in line
    line = _cli(["fk", "hexapod", "--joints", 0.9, 0.5, 0.9, 0.5, 0.9, 0.5], capsys)
    assert "passive" not in line and "closes every leg" in line


def test_fk_names_the_values_given(capsys):
    line = _cli(["fk", "head3prs", "--joints", 0.15, "nan", 0.15], capsys)
    assert "[0.15, nan, 0.15]" in line and "leg2" in line
    line = _cli(["fk", "head3prs", "--joints", 0.15, 0.15], capsys)
    assert "np.float64" not in line and "[0.15, 0.15]" in line


@pytest.mark.parametrize("band", ["5:inf", "5", "a:b", "10:5", "0:5", "5:10:20", "nan:5"])
def test_frf_band_option(tmp_path, capsys, band):
    line = _cli(["frf", "hexapod", "--band", band, "--out", tmp_path / "f"], capsys)
    assert f"--band = '{band}'" in line and "numerical failure" not in line
    assert not (tmp_path / "f").exists()


@pytest.mark.parametrize("damping", ["-0.1", "1", "nan", "2"])
def test_frf_damping_option(tmp_path, capsys, damping):
    line = _cli(["frf", "hexapod", "--damping", damping, "--out", tmp_path / "f"], capsys)
    assert "--damping" in line


@pytest.mark.parametrize("count", ["-1", "-3", "0"])
def test_modes_count_option(capsys, count):
    line = _cli(["modes", "hexapod", "--pose", 0, 0, 0.6, 0, 0, 0, "--count", count], capsys)
    assert f"--count = {count}" in line


@pytest.mark.parametrize(
    "text, needle", [("closed_loop: [a", "not valid YAML"), ("- 1\n- 2\n", "mapping")]
)
def test_an_imported_sidecar_that_is_no_mapping_is_one_line(tmp_path, capsys, text, needle):
    from helpers.imported_models import five_bar

    urdf = five_bar(tmp_path, "3d")
    urdf.with_suffix(".yaml").write_text(text, encoding="utf-8")
    line = _cli(["table", urdf], capsys)
    assert needle in line


# --- every exported function takes only good arguments ---------------------------------


_BAD_DESIGNS = [None, "stewart", 5, object()]


def _exported_calls():
    design = pkmkit.load_design("stewart")
    task = pkmkit.reference_task(design)
    calls = {
        "analytic_stiffness": [(d,) for d in _BAD_DESIGNS]
        + [(pkmkit.load_design("rus6"), "abc"), (pkmkit.load_design("rus6"), None, -1.0)],
        "batch_stiffness": [(d, task[None]) for d in _BAD_DESIGNS]
        + [(design, "abc"), (design, np.zeros((2, 3))), (design, task[None], "x")],
        "iter_batches": [(d, task[None]) for d in _BAD_DESIGNS] + [(design, [[1, 2]])],
        "inverse_kinematics": [(d, pkmkit.Pose.from_xyz_rpy(0, 0, 0.68)) for d in _BAD_DESIGNS]
        + [(pkmkit.load_design("rus6"), "abc")],
        "load_design": [(None,), (5,), ("",), ("no_such_design",)],
        "pinocchio_stiffness": [(d,) for d in _BAD_DESIGNS],
        "platform_pose": [(d,) for d in _BAD_DESIGNS] + [(design, "abc"), (design, [1.0])],
        "reference_task": [(d,) for d in _BAD_DESIGNS],
        "route": [(d,) for d in _BAD_DESIGNS] + [(design, "fem"), (design, 5)],
        "stiffness": [(d,) for d in _BAD_DESIGNS] + [(design, "abc"), (design, [1.0, 2.0])],
        "virtual_joint_stiffness": [("a", "b"), (np.eye(6), [1.0, -1.0]), (np.eye(6), None)],
    }
    return calls


def test_every_exported_function_is_listed_here():
    functions = {n for n in pkmkit.__all__ if inspect.isfunction(getattr(pkmkit, n))}
    assert functions - {"available_designs"} == set(_exported_calls())


@pytest.mark.parametrize("name", sorted(_exported_calls()))
def test_exported_functions_raise_only_pkm_errors(name):
    function = getattr(pkmkit, name)
    for arguments in _exported_calls()[name]:
        try:
            out = function(*arguments)
            if inspect.isgenerator(out) or hasattr(out, "__next__"):
                list(out)
        except PkmError:
            continue
        except Exception as err:
            pytest.fail(f"{name}{arguments!r:.80} raised {type(err).__name__}: {err}")
        else:
            pytest.fail(f"{name}{arguments!r:.80} was accepted")


def test_unreachable_machine_message_names_no_leg():
    err = UnreachablePose("the machine", "closure residual", 3.0)
    assert "by the machine" in str(err)


# --- the options of every command, generated ------------------------------------------

_POSE = ["--pose", "0", "0", "0.6", "0", "0", "0"]
OPTION_CASES = {
    ("stiffness", "--k-link"): (
        ["stiffness", "rus6", *_POSE[:4], "0.68", "0", "0", "0"],
        ["nan", "inf", "-1", "0", "1e20"],
    ),
    ("stiffness", "--k-act"): (["stiffness", "hexapod", *_POSE], ["nan", "inf", "-1", "0", "1e20"]),
    ("stiffness", "--flag-limit"): (
        ["stiffness", "hexapod", *_POSE],
        ["nan", "inf", "-1", "0", "1", "1e13"],
    ),
    ("modes", "--count"): (["modes", "hexapod", *_POSE], ["0", "-1", "-3", "1001"]),
    ("modes", "--below"): (["modes", "hexapod", *_POSE], ["0", "-5", "nan"]),
    ("frf", "--damping"): (["frf", "hexapod"], ["-0.5", "1", "1.5", "nan", "inf"]),
    ("frf", "--k-link"): (["frf", "hexapod"], ["1e6", "nan", "-1"]),
    ("show", "--scale"): (
        ["show", "hexapod", "--html", "x.html"],
        ["0", "-1", "nan", "inf", "1e7"],
    ),
    ("show", "--fps"): (["show", "hexapod", "--html", "x.html"], ["0", "-1", "nan", "121"]),
    ("show", "--seconds"): (["show", "hexapod"], ["0", "-1", "nan", "1e6"]),
    ("show", "--mode"): (["show", "hexapod", "--html", "x.html"], ["0", "-1", "1000000"]),
    ("report", "--resolution"): (["report", "hexapod", "--out", "r"], ["0", "1", "-4", "100000"]),
    ("deflection", "--k-link"): (
        ["deflection", "hexapod", *_POSE, "--wrench", "0", "0", "-1", "0", "0", "0"],
        ["1e5", "nan"],
    ),
}


def _option_cases():
    return [
        pytest.param(command, option, value, id=f"{command}{option}={value}")
        for (command, option), (_, values) in OPTION_CASES.items()
        for value in values
    ]


@pytest.mark.parametrize("command, option, value", _option_cases())
def test_every_bounded_option_refuses_its_bad_values(
    tmp_path, capsys, monkeypatch, command, option, value
):
    monkeypatch.chdir(tmp_path)
    argv, _ = OPTION_CASES[(command, option)]
    line = _cli([*argv, option, value], capsys)
    assert option.lstrip("-").replace("-", "_") in line.replace("-", "_")
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_the_report_names_the_model_of_its_modes(tmp_path):
    """modes.md of a design whose slides carry mass (no beams) is of the rigid-legs
    model, as `pkmkit modes`, and says so, with the slides among its masses."""
    from pkmkit.outputs.report_modes import write_modes

    class Section:
        def add(self, path, text):
            self.text = text

    text = _slides(tmp_path).read_text(encoding="utf-8")
    start = text.index("[architecture.link]")
    rigid = tmp_path / "report_slides.toml"
    rigid.write_text(text[:start] + text[text.index("[architecture.actuator]") :], "utf-8")
    design = pkmkit.load_design(rigid)
    section = Section()
    write_modes(section, tmp_path, design, None)
    assert "rigid legs with their declared masses" in section.text
    assert "leg1.slide 12 kg" in section.text
    expected = natural_modes(design, count=12).frequencies
    assert section.modes == pytest.approx(expected.tolist(), rel=1e-12)
