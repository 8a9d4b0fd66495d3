"""The corpus of bad inputs: every case through the Python API and through the CLI.

Each row of CORPUS names the input, the exception the API must raise, and a piece of the
message. The CLI must print that message as one line on stderr, print nothing on stdout,
and exit with status 2. No case may return a number (NaN or otherwise).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from helpers.corpus import (
    REFERENCE_POSE,
    REPO_MODELS,
    Case,
    design_case,
    model_case,
    stiffness_case,
)
from helpers.corpus_more import MORE_CASES
from helpers.singular_poses import rus4p_singular_height, rus6_boundary_height, rus6_singular_yaw
from pkmkit import (
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    OutputError,
    SingularConfiguration,
    UnknownMechanism,
    UnreachablePose,
    analytic_stiffness,
    load_design,
)
from pkmkit.cli import main
from pkmkit.design import models_dir

# --- design files ---------------------------------------------------------------------


_SLIDE = 'name = "slide"\ntype = "prismatic"'
_LAST_JOINT = '\n[[passive_leg.joints]]\nname = "torsion"'

DESIGN_CASES = [
    design_case("missing-key", "rus6", "base_radius = 0.15", "", "geometry.base_radius"),
    design_case("missing-table", "rus6", "[stiffness]\nk_act = 1000.0", "", "'stiffness'"),
    design_case("wrong-type", "rus6", "base_radius = 0.15", 'base_radius = "wide"', "wide"),
    design_case(
        "zero-radius",
        "rus6",
        "platform_radius = 0.06",
        "platform_radius = 0.0",
        "geometry.platform_radius",
    ),
    design_case("negative-length", "rus6", "link1_length = 0.46", "link1_length = -0.46", "-0.46"),
    design_case(
        "infinite-length", "rus6", "link2_length = 0.36", "link2_length = inf", "legs.link2_length"
    ),
    design_case("nan-stiffness", "rus6", "k_act = 1000.0", "k_act = nan", "stiffness.k_act"),
    design_case("negative-stiffness", "rus6", "k_act = 1000.0", "k_act = -1000.0", "-1000.0"),
    design_case("branch-2", "rus6", "branch = 1 ", "branch = 2 ", "+1 or -1"),
    design_case("branch-float", "rus6", "branch = 1 ", "branch = 1.0 ", "legs.branch"),
    design_case(
        "inconsistent-arrays",
        "rus6",
        "link1_length = 0.46",
        "link1_length = [0.46, 0.46, 0.46]",
        "inconsistent lengths",
    ),
    design_case(
        "pose-length",
        "rus6",
        "position = [0.0, 0.0, 0.68]",
        "position = [0.0, 0.68]",
        "reference_pose.position",
    ),
    design_case(
        "unknown-leg-key", "rus6", "branch = 1 ", "branch = 1\nbranchh = 1 ", "legs.branchh"
    ),
    design_case("malformed-toml", "rus6", 'name = "rus6"', "name = ", "not valid TOML"),
    design_case(
        "offset-size",
        "rus6",
        "platform_radius = 0.06",
        "platform_radius = 0.06\nplatform_offset = [0.0, 0.1]",
        "geometry.platform_offset",
    ),
    design_case("leg-selection", "rus3p", "legs = [2, 4, 6]", "legs = [2, 4, 9]", "layout.legs"),
    design_case("five-joints", "rus3p", _LAST_JOINT, None, "needs 6 joints"),
    design_case(
        "real-count", "rus3p", 'role = "virtual"', 'role = "real"', "4 real joints for 3 task"
    ),
    design_case(
        "legs-mismatch",
        "rus3p",
        "legs = [2, 4, 6]",
        "legs = [2, 4]",
        "3 real joints for 2 actuated legs",
    ),
    design_case(
        "dependent-real",
        "rus3p",
        "axis = [0.0, 1.0, 0.0]",
        "axis = [1.0, 0.0, 0.0]",
        "real joints span 2 of 3",
    ),
    design_case(
        "dependent-all",
        "rus3p",
        'name = "torsion"\ntype = "revolute"\naxis = [0.0, 0.0, 1.0]',
        'name = "torsion"\ntype = "revolute"\naxis = [1.0, 0.0, 0.0]',
        "span 5 of 6",
    ),
    design_case("joint-type", "rus3p", 'type = "revolute"', 'type = "spherical"', "must be one of"),
    design_case("joint-role", "rus3p", 'role = "real"', 'role = "active"', "must be one of"),
    design_case(
        "zero-axis",
        "rus3p",
        "axis = [1.0, 0.0, 0.0]",
        "axis = [0.0, 0.0, 0.0]",
        "axis must not be zero",
    ),
    design_case("slide-without-length", "rus3p", "length = 0.68", "", "positive length"),
    design_case("duplicate-joint-name", "rus3p", 'name = "base_ry"', 'name = "base_rx"', "unique"),
    design_case(
        "task-name",
        "rus3p",
        'task_coordinates = ["x", "y", "z"]',
        'task_coordinates = ["x", "y", "w"]',
        "passive_leg.task_coordinates",
    ),
]

# --- mechanisms, poses and numbers ------------------------------------------------------


POSE_CASES = [
    stiffness_case(
        "unreachable", UnreachablePose, "leg 1: H = ", "rus6", ["0", "0", "1.5", "0", "0", "0"]
    ),
    stiffness_case(
        "unreachable-sideways",
        UnreachablePose,
        "pose unreachable",
        "rus6",
        ["0.6", "0", "0.68", "0", "0", "0"],
    ),
    stiffness_case(
        "singular-B",
        SingularConfiguration,
        "B (b_i1 of (6.5)) of leg",
        "rus6",
        lambda: ["0", "0", f"{rus6_boundary_height()!r}", "0", "0", "0"],
    ),
    stiffness_case(
        "singular-A",
        SingularConfiguration,
        "A of (6.4) has condition number",
        "rus6",
        lambda: ["0", "0", "0.68", "0", "0", f"{rus6_singular_yaw()!r}"],
    ),
    stiffness_case(
        "singular-AJ",
        SingularConfiguration,
        "A·J_{n+1}",
        "rus4p",
        lambda: ["0", f"{rus4p_singular_height()!r}", "0", "0"],
    ),
    stiffness_case("pose-count-rus6", InvalidParameter, "6 values", "rus6", ["0", "0", "0.68"]),
    stiffness_case(
        "pose-count-rus4p", InvalidParameter, "4 values", "rus4p", ["0", "0", "0.68", "0", "0"]
    ),
    stiffness_case(
        "pose-nan", InvalidParameter, "finite", "rus6", ["0", "0", "nan", "0", "0", "0"]
    ),
    stiffness_case("pose-inf", InvalidParameter, "finite", "rus3p", ["inf", "0", "0.68"]),
    stiffness_case(
        "below-base", UnreachablePose, "the passive leg: z = -0.1", "rus3p", ["0", "0", "-0.1"]
    ),
    stiffness_case(
        "k-link-negative", InvalidParameter, "k_link", "rus6", REFERENCE_POSE, -1, flag="--k-link"
    ),
    stiffness_case(
        "k-link-zero",
        InvalidParameter,
        "k_link",
        "rus5p",
        ["0", "0", "0.68", "0", "0"],
        0,
        flag="--k-link",
    ),
    stiffness_case(
        "k-link-nan", InvalidParameter, "k_link", "rus6", REFERENCE_POSE, "nan", flag="--k-link"
    ),
    stiffness_case(
        "k-act-inf",
        InvalidDesign,
        "k_act",
        "rus6",
        REFERENCE_POSE,
        extra=("--k-act", "inf"),
        flag="--k-act",
    ),
    stiffness_case(
        "k-act-negative",
        InvalidDesign,
        "k_act",
        "rus3p",
        ["0", "0", "0.68"],
        extra=("--k-act", "-5"),
        flag="--k-act",
    ),
    Case(
        "unknown-mechanism",
        UnknownMechanism,
        "unknown mechanism 'rus9'",
        lambda tmp: load_design("rus9"),
        lambda tmp: ["table", "rus9"],
    ),
    Case(
        "missing-design-file",
        UnknownMechanism,
        "/no/such.toml",
        lambda tmp: load_design("/no/such.toml"),
        lambda tmp: ["table", "/no/such.toml"],
    ),
]


def _slide_design(tmp: Path) -> Path:
    """A 3-dof machine on three slides; x = -0.15 asks slide 'sx' for a negative length."""
    text = (models_dir() / "rus3p.toml").read_text(encoding="utf-8")
    head = text[: text.index("[[passive_leg.joints]]")]
    joints = [
        ("sx", "prismatic", "[1.0, 0.0, 0.0]", "[0.0, 0.0, 0.0]", "real", 0.1),
        ("sy", "prismatic", "[0.0, 1.0, 0.0]", "[0.0, 0.0, 0.0]", "real", 0.1),
        ("sz", "prismatic", "[0.0, 0.0, 1.0]", "[0.0, 0.0, 0.0]", "real", 0.68),
        ("bx", "revolute", "[1.0, 0.0, 0.0]", "[0.0, 0.0, 0.68]", "virtual", None),
        ("by", "revolute", "[0.0, 1.0, 0.0]", "[0.0, 0.0, 0.68]", "virtual", None),
        ("bz", "revolute", "[0.0, 0.0, 1.0]", "[0.0, 0.0, 0.68]", "virtual", None),
    ]
    for name, kind, axis, location, role, length in joints:
        head += (
            f'[[passive_leg.joints]]\nname = "{name}"\ntype = "{kind}"\naxis = {axis}\n'
            f'location = {location}\nrole = "{role}"\n'
        )
        head += f"length = {length}\n\n" if length else "\n"
    path = tmp / "slides.toml"
    path.write_text(head, encoding="utf-8")
    return path


POSE_CASES.append(
    Case(
        "slide-too-short",
        UnreachablePose,
        "slide 'sx'",
        lambda tmp: analytic_stiffness(load_design(_slide_design(tmp)), [-0.15, 0.0, 0.68]),
        lambda tmp: ["stiffness", str(_slide_design(tmp)), "--pose", "-0.15", "0", "0.68"],
    )
)

# --- model files ------------------------------------------------------------------------


def _move_frame(text: str, joint: str) -> str:
    """The URDF with the origin of fixed joint ``joint`` moved 1 cm along x."""
    pattern = rf'(name="{joint}" type="fixed">\s*<origin xyz=")([-0-9.e]+)'
    return re.sub(pattern, lambda m: m.group(1) + repr(float(m.group(2)) + 0.01), text, count=1)


def _leg2_as_leg1(text: str) -> str:
    """leg2's chain (another leg's geometry) under leg1's names."""
    return (REPO_MODELS / "rus6" / "leg2.urdf").read_text(encoding="utf-8").replace("leg2", "leg1")


MODEL_CASES = [
    model_case(
        "urdf-hooke-offset",
        "rus6",
        "leg1.urdf",
        lambda t: t.replace('<origin xyz="0.46 0.0 0.0"', '<origin xyz="0.5 0.0 0.0"', 1),
        "joint 'leg1_passive_hooke1' (B'_i) is [",
        command="stiffness",
    ),
    model_case(
        "urdf-moved-platform-frame",
        "rus6",
        "leg1.urdf",
        lambda t: _move_frame(t, "leg1_platform_frame"),
        "leg1.urdf: joint 'leg1_passive_hooke1' (B'_i) is [",
        command="stiffness",
    ),
    model_case(
        "urdf-other-leg",
        "rus6",
        "leg1.urdf",
        _leg2_as_leg1,
        "leg1.urdf: joint 'leg1_actuated' is [",
        command="stiffness",
    ),
    model_case(
        "sidecar-motor-is-passive",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace("name_mot: ['leg1_actuated'", "name_mot: ['leg1_passive_hooke1'"),
        "name_mot (the actuated joints): unexpected ['leg1_passive_hooke1']",
    ),
    model_case("urdf-not-xml", "rus6", "leg2.urdf", lambda t: "robot name=x", "no XML"),
    model_case(
        "urdf-truncated", "rus6", "leg3.urdf", lambda t: t[: len(t) // 2], "rejected by Pinocchio"
    ),
    model_case(
        "urdf-missing-joint",
        "rus6",
        "leg1.urdf",
        lambda t: t.replace("leg1_passive_sph2", "leg1_sph2"),
        "missing joint",
    ),
    model_case(
        "urdf-wrong-joint-type",
        "rus6",
        "leg1.urdf",
        lambda t: t.replace(
            'name="leg1_passive_hooke1" type="revolute"',
            'name="leg1_passive_hooke1" type="prismatic"',
        ),
        "must be a 1-dof revolute",
    ),
    model_case(
        "urdf-missing-frame",
        "rus6",
        "leg4.urdf",
        lambda t: t.replace('"leg4_platform"', '"leg4_tip"'),
        "missing frame",
    ),
    model_case(
        "urdf-passive-leg",
        "rus5p",
        "constraining_leg.urdf",
        lambda t: t.replace('type="prismatic"', 'type="revolute"'),
        "must be a 1-dof prismatic",
    ),
    model_case("urdf-missing-file", "rus6", "leg5.urdf", None, "cannot read"),
    model_case(
        "sidecar-yaml", "rus6", "rus6.yaml", lambda t: "closed_loop: [[a, b]\n", "not valid YAML"
    ),
    model_case(
        "sidecar-missing-key",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace("name_mot:", "motors:"),
        "name_mot",
    ),
    model_case(
        "sidecar-type-count",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace("type: ['3d', ", "type: ["),
        "'3d' or '6d'",
    ),
    model_case(
        "sidecar-unknown-frame",
        "rus4p",
        "rus4p.yaml",
        lambda t: t.replace("platform_anchor_2", "platform_anchor_9"),
        "platform_anchor_9",
    ),
]

CORPUS = DESIGN_CASES + POSE_CASES + MODEL_CASES + MORE_CASES

EXCEPTIONS = {
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    OutputError,
    SingularConfiguration,
    UnknownMechanism,
    UnreachablePose,
}


def test_corpus_is_large_and_named_once():
    assert len(CORPUS) >= 150
    assert len({case.id for case in CORPUS}) == len(CORPUS)
    assert {case.error for case in CORPUS} == EXCEPTIONS  # every class of the hierarchy


def _listing(folder: Path) -> dict[str, float]:
    """Every file below ``folder`` with its modification time."""
    return {
        str(p.relative_to(folder)): p.lstat().st_mtime_ns
        for p in folder.rglob("*")
        if not p.is_dir() or p.is_symlink()
    }


@pytest.mark.parametrize("case", CORPUS, ids=[case.id for case in CORPUS])
def test_api_raises_its_error(case, tmp_path):
    with pytest.raises(case.error) as info:
        result = case.api(tmp_path)
        pytest.fail(f"returned {result!r} instead of raising")
    assert case.needle in str(info.value)


@pytest.mark.parametrize("case", CORPUS, ids=[case.id for case in CORPUS])
def test_cli_prints_one_line_and_exits_2(case, tmp_path, capfd, monkeypatch):
    """One line on stderr (captured at the file descriptor, where C++ libraries write),
    nothing on stdout, status 2, and no file written or changed anywhere below the
    working folder."""
    argv = case.cli(tmp_path)
    monkeypatch.chdir(tmp_path)
    before = _listing(tmp_path)
    capfd.readouterr()
    status = main(argv)
    out, err = capfd.readouterr()
    assert status == 2 and out == "", (status, out)
    assert err.startswith("pkmkit") and err.endswith("\n") and err.count("\n") == 1, err
    assert (case.cli_needle or case.needle) in err and "Traceback" not in err
    assert _listing(tmp_path) == before, "partial output left behind"
