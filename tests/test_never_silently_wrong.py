"""Never silently wrong, round 3 (first part): the command line's basics, numbers that are
refused rather than converted, NumPy scalars that are accepted as the numbers they are,
options spelt exactly, and rigid bodies that can exist."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pkmkit
from helpers.machines import CHAIN_FIXTURES
from pkmkit.cli import main
from pkmkit.design.beam import Beam
from pkmkit.design.inertia import PlatformMass
from pkmkit.errors import InvalidDesign, InvalidParameter, InvalidStudy
from pkmkit.study import load_study


def test_version_and_usage(capsys):
    """``pkmkit --version`` names the installed version; ``pkmkit`` alone prints the usage
    and the list of commands, and exits 2."""
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"pkmkit {pkmkit.__version__}"
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: pkmkit") and "stiffness" in err and "sweep" in err
    bare = subprocess.run(
        [sys.executable, "-m", "pkmkit.cli"], capture_output=True, text=True, timeout=120
    )
    assert bare.returncode == 2 and "usage: pkmkit" in bare.stderr


@pytest.mark.parametrize(
    "name, needle",
    [
        ("/no/such/design.toml", "no such file: '/no/such/design.toml'"),
        ("stewrt", "did you mean 'stewart'?"),
        ("hexapd", "did you mean 'hexapod'?"),
        ("qwertyuiop", "unknown mechanism 'qwertyuiop': not a design file"),
    ],
)
def test_names_that_are_no_design(name, needle, capsys):
    assert main(["table", name]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1


def test_a_file_named_without_its_toml_is_suggested(tmp_path, monkeypatch, capsys):
    (tmp_path / "my_machine.toml").write_text(
        (pkmkit.design.models_dir() / "rus6.toml").read_text()
    )
    monkeypatch.chdir(tmp_path)
    assert main(["table", "my_machine"]) == 2
    assert "there is a file 'my_machine.toml' here" in capsys.readouterr().err


@pytest.mark.parametrize("value", ["nan", "-1", "0", "1", "1e13", "inf"])
def test_flag_limit_must_lie_above_one_and_at_most_1e12(value, capsys):
    args = ["stiffness", "rus6", "--pose", "0", "0", "0.68", "0", "0", "0", "--flag-limit", value]
    assert main(args) == 2
    assert "--flag-limit" in capsys.readouterr().err
    assert main([*args[:-1], "1e12"]) == 0


@pytest.mark.parametrize(
    "task",
    [
        [0, 0, 0.68j, 0, 0, 0],
        ["0", "0", "0.68", "0", "0", "0"],
        [True, 0, 0.68, 0, 0, 0],
        np.array([0, 0, 0.68, 0, 0, 0], dtype=complex),
        np.ones(6, dtype=bool),
    ],
    ids=["complex", "strings", "bool", "complex-array", "bool-array"],
)
def test_task_coordinates_must_be_real_numbers(task):
    design = pkmkit.load_design("rus6")
    with pytest.raises(InvalidParameter, match="must be real numbers"):
        pkmkit.stiffness(design, task)
    with pytest.raises(InvalidParameter, match="must be real numbers"):
        pkmkit.batch_stiffness(design, [task])


def test_numpy_scalars_are_the_numbers_they_hold():
    """np.float32 and np.int64 pass where a Python number does, with the same result."""
    design = pkmkit.load_design("rus6")
    plain = pkmkit.stiffness(design, [0.0, 0.0, 0.68, 0.0, 0.0, 0.0]).compliance
    scalars = [np.float64(0), np.int64(0), np.float64(0.68), np.float32(0), 0, np.int32(0)]
    assert np.array_equal(pkmkit.stiffness(design, scalars).compliance, plain)
    beam = dict(
        name="b",
        after="u2",
        start=(0, 0, 0),
        end=(0, 0, 1),
        G=80e9,
        section="tube",
        dimensions=(("outer_diameter", 0.05), ("wall", 0.005)),
    )
    one = Beam(**beam, E=np.float64(210e9), density=np.int64(7850))
    other = Beam(**beam, E=210e9, density=7850.0)
    assert one.section_properties == other.section_properties and one.E == 210e9
    assert PlatformMass(np.float32(40), (0, 0, 0), (0.5, 0.5, 0.8, 0, 0, 0)).mass == 40.0


@pytest.mark.parametrize(
    "change, key",
    [({"theory": "Timoshenko"}, "theory"), ({"section": "Tube"}, "section"), ({"E": True}, "E")],
)
def test_beam_options_are_exact_and_moduli_are_numbers(change, key):
    beam = dict(
        name="b",
        after="u2",
        start=(0, 0, 0),
        end=(0, 0, 1),
        E=210e9,
        G=80e9,
        density=7850.0,
        section="tube",
        dimensions=(("outer_diameter", 0.05), ("wall", 0.005)),
    )
    with pytest.raises(InvalidDesign) as info:
        Beam(**{**beam, **change})
    assert info.value.key == f"beams[b].{key}"


def test_an_inertia_no_body_has_is_refused():
    """Positive definite is not enough: the principal moments of a rigid body obey the
    triangle inequality (a thin rod along z is the limit I_z → 0, I_x = I_y)."""
    with pytest.raises(InvalidDesign, match="the two smallest must sum"):
        PlatformMass(40.0, (0, 0, 0), (0.1, 0.1, 0.8, 0, 0, 0))
    PlatformMass(40.0, (0, 0, 0), (0.4, 0.4, 0.8, 0, 0, 0))  # a flat disc: the limit
    PlatformMass(40.0, (0, 0, 0), (0.5, 0.5, 1e-9, 0, 0, 0))  # a thin rod


def test_a_study_link_stiffness_out_of_range_is_refused_when_it_loads(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(
        'name = "s"\ndesign = "rus6"\n[parameters]\n"geometry.base_radius" = '
        "{ range = [0.4, 0.6] }\n[evaluation]\nk_link = 1e-9\n"
    )
    with pytest.raises(InvalidStudy, match=r"evaluation\.k_link"):
        load_study(path)


def _stewart_without(change) -> dict:
    import copy

    import tomllib

    document = tomllib.loads((CHAIN_FIXTURES / "stewart.toml").read_text())
    document = copy.deepcopy(document)
    change(document)
    return document


def _drop_a_strut(document):
    document["leg"] = document["leg"][:5]


def _idle_a_strut(document):
    for joint in document["leg"][5]["joints"]:
        if joint["role"] == "actuated":
            joint["role"] = "passive"


@pytest.mark.parametrize("change", [_drop_a_strut, _idle_a_strut], ids=["5-struts", "idle-strut"])
def test_a_mechanism_is_refused_naming_its_free_motion(change, tmp_path, capsys):
    """A Stewart platform with five struts (or a strut without its actuator) moves with
    every actuator held: it is refused when it loads, so at every entry point, and the
    message names the motion, which does no work against any strut's force (checked here
    from the struts' lines, to the two decimals the message gives)."""
    import re

    from pkmkit.design import design_from_dict
    from pkmkit.study.toml_text import toml_text

    document = _stewart_without(change)
    with pytest.raises(InvalidDesign, match="a mechanism, not a machine") as info:
        design_from_dict(document)
    numbers = [
        float(v)
        for v in re.findall(
            r"-?\d+\.?\d*(?:e-?\d+)?", str(info.value).split("motion at the reference pose:")[1]
        )
    ]
    axis, point = np.array(numbers[:3]), np.array(numbers[3:6])
    pitch = numbers[6] if len(numbers) > 6 else 0.0
    twist = np.concatenate([axis, np.cross(point, axis) + pitch * axis])
    for leg in document["leg"][:5]:
        joints = {j["name"]: np.array(j["location"]) for j in leg["joints"]}
        base, tip = joints["u1"], joints["s1"]
        u = (tip - base) / np.linalg.norm(tip - base)
        power = np.concatenate([np.cross(tip, u), u]) @ twist
        assert abs(power) < 0.02, (leg["name"], power)
    path = tmp_path / "five.toml"
    path.write_text(toml_text(document, "a mechanism"))
    for command in (
        ["stiffness", str(path), "--pose", "0", "0", "0.7", "0", "0", "0"],
        ["table", str(path)],
        ["modes", str(path), "--pose", "0", "0", "0.7", "0", "0", "0"],
    ):
        assert main(command) == 2
        err = capsys.readouterr().err
        assert "a mechanism, not a machine" in err and err.count("\n") == 1


@pytest.mark.parametrize(
    "command",
    [
        ["stiffness", "ur5", "--joints", "0", "-90", "90", "0", "90", "0"],
        ["stiffness", "stewart", "--pose", "0", "0", "0.7", "0", "0", "0"],
        [
            "deflection",
            "stewart_beams",
            "--pose",
            "0",
            "0",
            "0.7",
            "0",
            "0",
            "0",
            "--wrench",
            "0",
            "0",
            "-100",
            "0",
            "0",
            "0",
        ],
    ],
    ids=["arm", "rigid-struts", "beams"],
)
def test_k_link_is_refused_where_no_joint_takes_it(command, capsys):
    """``--k-link`` on a design without lumped link springs is refused, not echoed; the
    same command without it labels the links for what they are, and the design's table
    has one row."""
    assert main([*command, "--k-link", "1e3"]) == 2
    assert "has no lumped link springs" in capsys.readouterr().err
    assert main(command) == 0
    out = capsys.readouterr().out
    if command[0] == "stiffness":
        assert "no lumped link stiffness" in out
        assert ("rigid links" in out) == ("beams" not in command[1])


def test_designs_without_lumped_links_get_a_one_row_table():
    from pkmkit.outputs.tables import stiffness_table

    assert len(stiffness_table(pkmkit.load_design("stewart_beams")).k_links) == 1
    assert len(stiffness_table(pkmkit.load_design("tricept")).k_links) == 9


def test_show_and_deflection_load_the_same_point(tmp_path, capsys):
    """``show --wrench`` and ``deflection`` take the same wrench at the same point (the
    tool by default, or ``--at``), and draw and print the same displacement."""
    import json

    pose = ["--pose", "0.01", "0", "0.7", "0", "0", "0"]
    wrench = ["--wrench", "200", "0", "-300", "0", "0", "0"]
    for at in ("tool", "platform"):
        assert main(["deflection", "stewart_beams", *pose, *wrench, "--at", at, "--json"]) == 0
        expected = json.loads(capsys.readouterr().out)
        page = tmp_path / f"{at}.html"
        command = ["show", "stewart_beams", *pose, *wrench, "--at", at, "--html", str(page)]
        assert main(command) == 0
        line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("deflection"))
        assert ("tool centre point" if at == "tool" else "platform centre") in line
        drawn = np.array([float(v) for v in line.split(":")[-1].split()])
        assert np.allclose(drawn[:3], expected["translation"], rtol=1e-3, atol=1e-15)
        assert ("tool point" if at == "tool" else "platform centre") in page.read_text()


def test_json_documents_carry_conditions_flags_and_warnings(capsys):
    """Near a singularity the JSON of stiffness and deflection carries the condition
    numbers, ``flagged`` and the warning the text output prints; far from one, no flag."""
    import json

    from helpers.singular_poses import rus6_singular_yaw

    near = rus6_singular_yaw() * 0.98
    pose = ["--pose", "0", "0", "0.68", "0", "0", f"{near:.6f}"]
    assert main(["stiffness", "rus6", *pose, "--json", "--flag-limit", "50"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["flagged"] and document["condition_A"] > 50 and document["warnings"]
    assert main(["stiffness", "rus6", *pose, "--flag-limit", "50"]) == 0
    assert document["warnings"][0] in capsys.readouterr().out
    assert main(["stiffness", "rus6", "--pose", "0", "0", "0.68", "0", "0", "0", "--json"]) == 0
    calm = json.loads(capsys.readouterr().out)
    assert not calm["flagged"] and calm["warnings"] == [] and calm["condition_B"] >= 1
    wrench = ["--wrench", "0", "0", "-100", "0", "0", "0"]
    assert (
        main(["deflection", "rus6", "--pose", "0", "0", "0.68", "0", "0", "0", *wrench, "--json"])
        == 0
    )
    moved = json.loads(capsys.readouterr().out)
    assert {"condition_A", "condition_B", "flagged", "warnings"} <= set(moved)


def test_deflections_print_in_a_unit_of_their_size(capsys):
    """A large displacement prints in mm or m, not as millions of µm."""
    pose = ["--pose", "0", "0", "0.7", "0", "0"]
    assert (
        main(
            [
                "deflection",
                "rus5p",
                *pose,
                "--wrench",
                "1000",
                "0",
                "0",
                "0",
                "0",
                "0",
                "--at",
                "platform",
            ]
        )
        == 0
    )
    line = next(x for x in capsys.readouterr().out.splitlines() if "translation" in x)
    assert "(µm)" not in line and ("(mm)" in line or "(m)" in line)


ONE_PARAMETER = """
name = "radius"
design = "rus6"

[parameters]
"geometry.base_radius" = { range = [0.12, 0.20] }

[workspace]
x = [-0.1, 0.1]
y = [-0.1, 0.1]
z = 0.68

[evaluation]
resolution = 5

[optimise]
generations = 4
population = 5
"""


def test_a_one_parameter_study_is_optimised_by_a_bounded_line_search(tmp_path):
    """CMA-ES needs two dimensions: one parameter is searched by scipy's bounded scalar
    minimiser, which finds a design at least as good as any of a fine grid's but one
    step, within the range."""
    from pkmkit.study import evaluate_design, run_optimise

    path = tmp_path / "radius.toml"
    path.write_text(ONE_PARAMETER)
    study = load_study(path)
    found = run_optimise(study, show_progress=False)
    assert 0.12 <= found.values[0] <= 0.20 and found.evaluations <= 20
    grid = [evaluate_design(study, i, (r,)) for i, r in enumerate(np.linspace(0.12, 0.20, 9))]
    best = max(r["worst_translational_stiffness"] for r in grid if r["status"] == "ok")
    assert found.best["worst_translational_stiffness"] >= 0.98 * best


def test_a_study_too_large_is_refused_before_any_work(tmp_path):
    from pkmkit.study.spec import MAX_DESIGNS

    path = tmp_path / "huge.toml"
    text = ONE_PARAMETER.replace(
        '"geometry.base_radius" = { range = [0.12, 0.20] }',
        '"geometry.base_radius" = { range = [0.12, 0.20] }\n'
        '"geometry.platform_radius" = { range = [0.045, 0.08] }\n'
        '"layout.base_offset_deg" = { range = [30.0, 55.0] }\n'
        '"layout.platform_offset_deg" = { range = [12.0, 32.0] }\n'
        "[sampling]\npoints = 1000",
    ).replace("[optimise]\ngenerations = 4\npopulation = 5\n", "")
    path.write_text(text)
    with pytest.raises(InvalidStudy, match="1e\\+12 designs") as info:
        load_study(path)
    assert f"at most {MAX_DESIGNS:.0e} designs" in str(info.value)


def test_a_study_of_some_indices_sweeps_and_draws_what_varies(tmp_path, capsys):
    """A study whose [evaluation] indices leave out the default Pareto pair sweeps, and
    draws its Pareto figure from two indices that vary, or says why it draws none."""
    path = tmp_path / "some.toml"
    path.write_text(
        ONE_PARAMETER.replace("[optimise]\ngenerations = 4\npopulation = 5\n", "")
        + 'indices = ["worst_condition", "worst_rotational_stiffness"]\n'
    )
    assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    assert (tmp_path / "out" / "pareto.png").is_file()
    path.write_text(
        ONE_PARAMETER.replace("[optimise]\ngenerations = 4\npopulation = 5\n", "")
        + 'indices = ["worst_condition"]\n'
    )
    assert main(["sweep", str(path), "--out", str(tmp_path / "one"), "--workers", "1"]) == 0
    assert "no Pareto figure" in capsys.readouterr().out
    assert main(["optimise", str(path), "--workers", "1"]) == 2
    assert "is not among the study's [evaluation] indices" in capsys.readouterr().err


@pytest.mark.parametrize(
    "command",
    [
        lambda t: ["show", "rus6", "--html", str(t / ("a" * 300 + ".html"))],
        lambda t: ["urdf", "rus6", "--out", str(t / ("b" * 300))],
        lambda t: ["urdf", "rus6", "--out", "/proc/1/cwd"],
        lambda t: [
            "sweep",
            str(Path(__file__).resolve().parents[1] / "studies" / "rus6-radii.toml"),
            "--out",
            "/proc/x",
        ],
    ],
    ids=["long-page-name", "long-folder-name", "proc-cwd", "sweep-into-proc"],
)
def test_outputs_that_cannot_be_written_are_one_line(command, tmp_path, capsys):
    assert main(command(tmp_path)) == 2
    err = capsys.readouterr().err
    assert err.startswith("pkmkit: error:") and err.count("\n") == 1 and "Traceback" not in err
    assert "cannot write" in err  # refused for the output, not for some other reason


def test_a_sidecar_list_that_is_not_a_list_of_names_is_one_line(tmp_path, capsys):
    import shutil

    folder = tmp_path / "rus6"
    shutil.copytree(pkmkit.design.models_dir() / "rus6", folder)
    sidecar = folder / "rus6.yaml"
    text = sidecar.read_text()
    sidecar.write_text(
        "\n".join(
            "name_virtual: 5" if line.startswith("name_virtual") else line
            for line in text.splitlines()
        )
    )
    pose = ["--pose", "0", "0", "0.68", "0", "0", "0"]
    assert main(["stiffness", "rus6", *pose, "--models", str(folder), "--method", "pinocchio"]) == 2
    assert "must be a list of joint names, not 5" in capsys.readouterr().err


def test_fk_of_an_arm_counts_its_joints(capsys):
    assert main(["fk", "ur5", "--joints", "0", "0", "0"]) == 2
    assert "need 6 finite values" in capsys.readouterr().err


def test_a_design_or_a_tool_in_millimetres_warns_with_its_size(tmp_path, capsys):
    """Lengths are in metres: a chain file written in millimetres (every location ×1000)
    and a tool point in millimetres each give one warning line with the size, in the text
    and in the JSON document; a plausible design gives none."""
    import json
    import re

    text = (CHAIN_FIXTURES / "stewart.toml").read_text()

    def scaled(match: re.Match) -> str:
        values = [float(v) * 1000 for v in match.group(2).split(",")]
        return f"{match.group(1)}[{', '.join(map(repr, values))}]"

    path = tmp_path / "stewart_mm.toml"
    path.write_text(re.sub(r"^(location = |position = )\[([^\]]*)\]", scaled, text, flags=re.M))
    design = pkmkit.load_design(path)
    assert "spans 9" in design.size_warning and "millimetres" in design.size_warning
    assert main(["stiffness", str(path), "--pose", "0", "0", "700", "0", "0", "0", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert any("implausible size" in w for w in document["warnings"])
    hexapod = (pkmkit.design.models_dir() / "hexapod.toml").read_text()
    path.write_text(hexapod.replace("point = [0.0, 0.0, -0.1]", "point = [0.0, 0.0, -100.0]"))
    assert "100 m from the platform centre" in pkmkit.load_design(path).size_warning
    assert (
        main(
            [
                "deflection",
                str(path),
                "--pose",
                "0",
                "0",
                "0.6",
                "0",
                "0",
                "0",
                "--wrench",
                "0",
                "0",
                "-10",
                "0",
                "0",
                "0",
            ]
        )
        == 0
    )
    captured = capsys.readouterr()
    assert captured.err.count("implausible tool") == 1
    for name in pkmkit.available_designs():
        assert getattr(pkmkit.load_design(name), "size_warning", None) is None, name


def test_a_near_constant_field_has_a_plain_colour_bar():
    """A field constant to rounding gets one colour and says its value, with no offset
    notation ("1e7 + 9.375e12") on the colour bar."""
    from pkmkit.outputs.panels import colour_scale

    _, note, _ = colour_scale(np.array([1e7, 1e7 * (1 + 1e-12), 1e7 * (1 - 1e-12)]))
    assert note == "constant over the map: 1e+07"
    _, note, _ = colour_scale(np.array([1.0, 2.0, 3.0, 4.0]))
    assert "percentile" in note
