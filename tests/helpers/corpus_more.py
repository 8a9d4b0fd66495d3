"""More of the bad-input corpus: every key of the design schema misspelt and out of
range, design names and files, outputs, bounded resources and model files.

Each case runs through the API and the CLI (tests/test_bad_inputs.py).
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

from helpers.corpus import (
    REFERENCE_POSE,
    REPO_MODELS,
    Case,
    design_case,
    model_case,
    stiffness_case,
)
from helpers.machines import CHAIN_FIXTURES
from pkmkit import (
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    OutputError,
    SingularConfiguration,
    UnknownMechanism,
    UnreachablePose,
    load_design,
)
from pkmkit.design import models_dir
from pkmkit.design.schema import SCHEMA
from pkmkit.outputs.report import write_report
from pkmkit.pinocchio import load_model_folder
from pkmkit.registry import stiffness as pkmkit_stiffness
from pkmkit.urdf import write_models

__all__ = ["MORE_CASES"]


def _misspelt(name: str) -> str:
    """The key with its last two letters swapped (a typing slip), or doubled."""
    return name[:-2] + name[-1] + name[-2] if name[-1] != name[-2] else name + name[-1]


def _key_line(text: str, table: str, key: str) -> str | None:
    """The line ``key = ...`` of ``table`` in a design file, if it is there."""
    header = f"[{table}]" if table else None
    start = 0 if header is None else text.find(f"\n{header}\n")
    if start < 0:
        return None
    for line in text[start:].splitlines()[1 if header else 0 :]:
        if line.startswith("["):
            if header is None:
                continue
            return None
        if line.split("=")[0].strip() == key:
            return line
    return None


def _schema_cases() -> list[Case]:
    """Every key that a bundled file gives, misspelt; every numeric one, out of range."""
    cases = []
    for base in ("rus6", "rus3p"):
        text = (models_dir() / f"{base}.toml").read_text(encoding="utf-8")
        for table in SCHEMA:
            if table.array or table.name == "notes":
                continue
            for key in table.keys:
                line = _key_line(text, table.name, key.name)
                if line is None:
                    continue
                path = f"{table.name}.{key.name}" if table.name else key.name
                wrong = line.replace(key.name, _misspelt(key.name), 1)
                cases.append(
                    design_case(
                        f"misspelt-{base}-{path}", base, line, wrong, f"did you mean '{key.name}'"
                    )
                )
                if key.range is not None and key.kind != "per-leg integer":
                    value = line.split("=", 1)[1].split("#")[0].strip()
                    huge = (
                        "1e300" if not value.startswith("[") else value.replace("0.0", "1e300", 1)
                    )
                    if huge != value:
                        cases.append(
                            design_case(
                                f"range-{base}-{path}", base, line, f"{key.name} = {huge}", path
                            )
                        )
    return cases


def _written(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def file_case(id_, make, needle, error=InvalidDesign):
    """A design file made by ``make(tmp) -> Path``, read by ``table``."""
    return Case(
        id_,
        error,
        needle,
        lambda tmp: load_design(make(tmp)),
        lambda tmp: ["table", str(make(tmp))],
    )


def _rus6_text() -> str:
    return (models_dir() / "rus6.toml").read_text(encoding="utf-8")


def _fifo(tmp: Path) -> Path:
    path = tmp / "pipe.toml"
    if not path.exists():
        os.mkfifo(path)
    return path


def _zero(tmp: Path) -> Path:
    path = tmp / "zero.toml"
    if not path.is_symlink():
        path.symlink_to("/dev/zero")
    return path


DESIGN_FILE_CASES = [
    file_case(
        "toml-nested-deep",
        lambda t: _written(t / "deep.toml", "a = " + "[" * 100_000 + "]" * 100_000),
        "not valid TOML",
    ),
    file_case(
        "toml-not-utf8",
        lambda t: (t / "latin.toml").write_bytes(b'name = "r\xe9"\n') and t / "latin.toml",
        "not UTF-8",
    ),
    file_case(
        "toml-too-large", lambda t: _written(t / "big.toml", "# " + "x" * 1_100_000), "larger than"
    ),
    file_case("toml-fifo", _fifo, "not a regular file"),
    file_case("toml-dev-zero", _zero, "not a regular file"),
    file_case(
        "toml-folder",
        lambda t: (t / "dir.toml").mkdir(exist_ok=True) or t / "dir.toml",
        "not a regular file",
    ),
    Case(
        "name-5000",
        UnknownMechanism,
        "unknown mechanism",
        lambda t: load_design("r" * 5000),
        lambda t: ["table", "r" * 5000],
    ),
    Case(
        "path-5000",
        UnknownMechanism,
        "no such file",
        lambda t: load_design("r" * 5000 + ".toml"),
        lambda t: ["table", "r" * 5000 + ".toml"],
    ),
    design_case("name-path", "rus6", 'name = "rus6"', 'name = "../evil"', "must match"),
    design_case("name-absolute", "rus6", 'name = "rus6"', 'name = "/tmp/evil"', "must match"),
    design_case("name-newline", "rus6", 'name = "rus6"', 'name = "a\\nb"', "must match"),
    design_case("name-xml", "rus6", 'name = "rus6"', 'name = "<a&\\"b>"', "must match"),
    design_case("name-long", "rus6", 'name = "rus6"', f'name = "{"n" * 5000}"', "must match"),
    design_case("name-number", "rus6", 'name = "rus6"', "name = 6", "must be a string"),
    design_case(
        "description-number",
        "rus6",
        'description = "6-dof',
        'description = 5\n# "',
        "must be a string",
    ),
    design_case("stifness-table", "rus6", "[stiffness]", "[stifness]", "did you mean 'stiffness'"),
    design_case(
        "stiffness-k-link",
        "rus6",
        "k_act = 1000.0",
        "k_act = 1000.0\nk_link = 1e5",
        "unknown key 'stiffness.k_link'",
    ),
    design_case(
        "layout-leg", "rus3p", "legs = [2, 4, 6]", "leg = [2, 4, 6]", "did you mean 'legs'"
    ),
    design_case(
        "reference-rpy",
        "rus6",
        "rpy_deg = [0.0, 0.0, 0.0]",
        "rpy = [0.0, 0.0, 0.0]",
        "did you mean 'rpy_deg'",
    ),
    design_case(
        "top-level-key", "rus6", 'name = "rus6"', 'name = "rus6"\nnmae = "x"', "did you mean 'name'"
    ),
    design_case(
        "offset-misspelt",
        "rus6",
        "platform_radius = 0.06",
        "platform_radius = 0.06\nplatform_offest = [0, 0, 0.1]",
        "did you mean 'platform_offset'",
    ),
    design_case("layout-legs-empty", "rus3p", "legs = [2, 4, 6]", "legs = []", "non-empty array"),
    design_case(
        "layout-legs-duplicate",
        "rus3p",
        "legs = [2, 4, 6]",
        "legs = [2, 2, 4]",
        "distinct leg numbers",
    ),
    design_case(
        "layout-legs-strings",
        "rus3p",
        "legs = [2, 4, 6]",
        'legs = ["2", "4", "6"]',
        "array of integers",
    ),
    design_case(
        "pair-centres-empty",
        "rus6",
        "pair_centres_deg = [0.0, 120.0, 240.0]",
        "pair_centres_deg = []",
        "non-empty array",
    ),
    design_case(
        "five-legs-no-passive",
        "rus6",
        "[layout]\n",
        "[layout]\nlegs = [1, 2, 3, 4, 5]\n",
        "needs six legs",
    ),
    design_case("branch-zero", "rus6", "branch = 1 ", "branch = 0 ", "+1 or -1"),
    design_case("beta-string", "rus6", "beta_deg = 0.0", 'beta_deg = "x"', "must be a number"),
    design_case(
        "position-strings",
        "rus6",
        "position = [0.0, 0.0, 0.68]",
        'position = ["0", "0", "0.68"]',
        "must be a number",
    ),
    design_case(
        "rpy-four",
        "rus6",
        "rpy_deg = [0.0, 0.0, 0.0]",
        "rpy_deg = [0.0, 0.0, 0.0, 0.0]",
        "must have 3 entries",
    ),
    design_case(
        "radius-tiny",
        "rus6",
        "platform_radius = 0.06",
        "platform_radius = 1e-300",
        "geometry.platform_radius",
    ),
    design_case("k-act-huge", "rus6", "k_act = 1000.0", "k_act = 1e308", "stiffness.k_act"),
    design_case("k-act-subnormal", "rus6", "k_act = 1000.0", "k_act = 1e-320", "stiffness.k_act"),
    design_case(
        "workspace-unknown",
        "rus6",
        "z = 0.68\n",
        "z = 0.68\nw = 1.0\n",
        "unknown key 'workspace.w'",
    ),
    design_case(
        "workspace-reversed", "rus6", "x = [-0.03, 0.03]", "x = [0.03, -0.03]", "need low < high"
    ),
    design_case("workspace-string", "rus6", "z = 0.68\n", 'z = "high"\n', "must be a number"),
    design_case("workspace-not-task", "rus4p", "z = [", "y = 0.0\nz = [", "not a task coordinate"),
    design_case(
        "angles-twice", "rus6", "branch = 1 ", "branch = 1\nbase_angle_deg = 0.0 ", "not both"
    ),
    design_case("legs-missing", "rus6", "[legs]\n", "[legs_old]\n", "did you mean 'legs'"),
    design_case(
        "notes-number", "rus6", 'table = """', 'table = 5\nx = """', "unknown key 'notes.x'"
    ),
    design_case(
        "joint-key-misspelt", "rus3p", "length = 0.68", "lenght = 0.68", "did you mean 'length'"
    ),
    design_case(
        "passive-key-misspelt",
        "rus3p",
        "task_coordinates = ",
        "task_coordinate = ",
        "did you mean 'task_coordinates'",
    ),
    design_case(
        "task-yaw",
        "rus3p",
        'task_coordinates = ["x", "y", "z"]',
        'task_coordinates = ["x", "y", "yaw"]',
        "distinct names",
    ),
    design_case(
        "task-twice",
        "rus3p",
        'task_coordinates = ["x", "y", "z"]',
        'task_coordinates = ["x", "x", "z"]',
        "distinct names",
    ),
    design_case("axis-nan", "rus3p", "axis = [1.0, 0.0, 0.0]", "axis = [nan, 0.0, 0.0]", "axis"),
    design_case(
        "location-two",
        "rus3p",
        "location = [0.0, 0.0, 0.0]",
        "location = [0.0, 0.0]",
        "must have 3 entries",
    ),
    design_case("slide-long", "rus3p", "length = 0.68", "length = 1e9", "length"),
]


_U1 = 'name = "u1"\ntype = "revolute"\naxis = [-0.616396948321556, -0.7874355860004507, 0.0]'


def _all_passive(tmp: Path) -> Path:
    """The Stewart platform with no actuated joint at all."""
    text = (CHAIN_FIXTURES / "stewart.toml").read_text(encoding="utf-8")
    return _written(tmp / "no_motor.toml", text.replace('role = "actuated"', 'role = "passive"'))


CHAIN_CASES = [
    design_case(
        "chain-does-not-follow",
        "stewart",
        'name = "u2"\ntype = "revolute"',
        'name = "u2"\ntype = "revolute"\nrole_ = 1',
        "did you mean 'role'",
    ),
    design_case(
        "chain-five-joints",
        "stewart",
        _U1 + '\nlocation = [0.4401664203302126, -0.09356026086799171, 0.0]\nrole = "passive"',
        _U1 + '\nlocation = [0.4401664203302126, -0.09356026086799171, 0.0]\nrole = "virtual"',
        "a leg of n non-virtual joints constrains 6 − n directions",
    ),
    design_case(
        "chain-zero-axis",
        "stewart",
        "axis = [-0.616396948321556, -0.7874355860004507, 0.0]",
        "axis = [0.0, 0.0, 0.0]",
        "axis must not be zero",
    ),
    design_case(
        "chain-non-unit-axis",
        "stewart",
        "axis = [-0.616396948321556, -0.7874355860004507, 0.0]",
        "axis = [-0.6, -0.8, 0.1]",
        "must be a unit vector",
    ),
    design_case(
        "chain-nan-axis",
        "stewart",
        "axis = [-0.616396948321556, -0.7874355860004507, 0.0]",
        "axis = [nan, -0.7874355860004507, 0.0]",
        "axis",
    ),
    design_case(
        "chain-unknown-role",
        "stewart",
        'role = "actuated"',
        'role = "motor"',
        "must be one of actuated, passive, virtual",
    ),
    design_case(
        "chain-rus-table",
        "stewart",
        "[reference_pose]",
        "[geometry]\nbase_radius = 0.4\n\n[reference_pose]",
        "not both",
    ),
    design_case(
        "chain-joint-misspelt",
        "stewart",
        "location = [0.4401664203302126",
        "locaton = [0.4401664203302126",
        "did you mean 'location'",
    ),
    design_case("chain-leg-twice", "stewart", 'name = "leg2"', 'name = "leg1"', "unique names"),
    design_case(
        "chain-yaw-of-three",
        "tricept",
        'task_coordinates = ["x", "y", "z"]',
        'task_coordinates = ["x", "y", "yaw"]',
        "task_coordinates",
    ),
    design_case(
        "chain-tasks-not-setting-the-motions",
        "tricept",
        'task_coordinates = ["x", "y", "z"]',
        'task_coordinates = ["x", "y", "roll"]',
        "they do not set the motions that the legs allow",
    ),
    design_case(
        "chain-stiffness-passive",
        "stewart",
        _U1 + '\nlocation = [0.4401664203302126, -0.09356026086799171, 0.0]\nrole = "passive"',
        _U1
        + '\nlocation = [0.4401664203302126, -0.09356026086799171, 0.0]\nrole = "passive"\nstiffness = 5.0',
        "a passive joint is free",
    ),
    file_case("chain-no-actuated", _all_passive, "no joint of the machine is actuated"),
    Case(
        "arm-show-joints",
        InvalidParameter,
        "need 6 finite values",
        lambda t: _cli_api(["show", "ur5", "--joints", "1", "2", "--html", str(t / "p.html")]),
        lambda t: ["show", "ur5", "--joints", "1", "2", "--html", str(t / "p.html")],
    ),
    Case(
        "chain-method-analytic",
        InvalidParameter,
        "chain designs run on the screw, msa or pinocchio route",
        lambda t: pkmkit_stiffness(load_design("stewart"), None, k_link=None, method="analytic"),
        lambda t: [
            "stiffness",
            "stewart",
            "--pose",
            "0",
            "0",
            "0.7",
            "0",
            "0",
            "0",
            "--method",
            "analytic",
        ],
    ),
    Case(
        "chain-unreachable",
        UnreachablePose,
        "pose unreachable by leg leg1",
        lambda t: pkmkit_stiffness(load_design("hexaglide"), [0, 0, 3.0, 0, 0, 0]),
        lambda t: ["stiffness", "hexaglide", "--pose", "0", "0", "3", "0", "0", "0"],
    ),
]


def _cli_api(argv):
    from pkmkit.cli.parser import build_parser

    args = build_parser().parse_args(argv)
    return args.run(args)


def _user_file(folder: Path, name: str) -> Path:
    """A user's file that pkmkit must not overwrite."""
    return _written(folder / name, "my notes\n")


def output_case(id_, out, needle, error=OutputError, command="urdf"):
    """An output folder made by ``out(tmp) -> Path``, for ``urdf`` or ``report``."""

    def api(tmp):
        if command == "urdf":
            return write_models(load_design("rus3p"), out(tmp))
        return write_report(
            out(tmp), machines=("rus3p",), html=False, resolution=3, show_progress=False
        )

    def cli(tmp):
        if command == "urdf":
            return ["urdf", "rus3p", "--out", str(out(tmp))]
        return ["report", "--out", str(out(tmp)), "--no-html", "--resolution", "3"]

    return Case(id_, error, needle, api, cli)


def _file(tmp: Path) -> Path:
    return _written(tmp / "a_file", "x")


OUTPUT_CASES = [
    output_case("out-is-a-file", _file, "exists and is not a folder"),
    output_case("out-below-a-file", lambda t: _file(t) / "models", "is not a folder"),
    output_case("out-dev-null", lambda t: Path("/dev/null"), "exists and is not a folder"),
    output_case("out-proc", lambda t: Path("/proc/pkmkit-out"), "/proc/pkmkit-out: cannot"),
    output_case(
        "out-user-file",
        lambda t: _user_file(t / "models", "leg2.urdf").parent,
        "was not written by pkmkit",
    ),
    output_case("report-is-a-file", _file, "exists and is not a folder", command="report"),
    output_case(
        "report-user-file",
        lambda t: _user_file(t / "report", "README.md").parent,
        "was not written by pkmkit",
        command="report",
    ),
    output_case("report-proc", lambda t: Path("/proc/pkmkit-report"), "cannot", command="report"),
    Case(
        "report-unknown-second-machine",
        UnknownMechanism,
        "rus9",
        lambda t: write_report(
            t / "partial", machines=("rus3p", "rus9"), html=False, resolution=3, show_progress=False
        ),
        lambda t: ["report", "rus3p", "rus9", "--out", str(t / "partial")],
    ),
]


def _cli_only(id_, error, needle, argv):
    """An option that only the CLI has: the API side runs the same CLI function."""

    def api(tmp):
        from pkmkit.cli.parser import build_parser

        args = build_parser().parse_args(argv(tmp))
        return args.run(args)

    return Case(id_, error, needle, api, argv)


OPTION_CASES = [
    _cli_only(
        "resolution-huge",
        InvalidParameter,
        "--resolution",
        lambda t: ["report", "--out", str(t / "r"), "--resolution", "100000"],
    ),
    _cli_only(
        "resolution-one",
        InvalidParameter,
        "--resolution",
        lambda t: ["report", "--out", str(t / "r"), "--resolution", "1"],
    ),
    _cli_only("html-empty", InvalidParameter, "--html", lambda t: ["show", "rus3p", "--html", ""]),
    _cli_only(
        "seconds-negative",
        InvalidParameter,
        "--seconds",
        lambda t: ["show", "rus3p", "--seconds", "-1"],
    ),
    _cli_only(
        "seconds-nan",
        InvalidParameter,
        "--seconds",
        lambda t: ["show", "rus3p", "--seconds", "nan"],
    ),
    _cli_only(
        "seconds-inf",
        InvalidParameter,
        "--seconds",
        lambda t: ["show", "rus3p", "--seconds", "inf"],
    ),
    _cli_only(
        "scale-zero",
        InvalidParameter,
        "--scale",
        lambda t: ["show", "rus3p", "--scale", "0", "--html", str(t / "p.html")],
    ),
    _cli_only(
        "scale-nan",
        InvalidParameter,
        "--scale",
        lambda t: ["show", "rus3p", "--scale", "nan", "--html", str(t / "p.html")],
    ),
    _cli_only(
        "fps-zero",
        InvalidParameter,
        "--fps",
        lambda t: ["show", "rus3p", "--fps", "0", "--html", str(t / "p.html")],
    ),
    _cli_only(
        "html-user-file",
        OutputError,
        "was not written by pkmkit",
        lambda t: ["show", "rus3p", "--html", str(_user_file(t, "page.html"))],
    ),
    _cli_only(
        "wrench-count",
        InvalidParameter,
        "--wrench",
        lambda t: ["show", "rus6", "--wrench", "1", "-2", "--html", str(t / "p.html")],
    ),
]

NUMBER_CASES = [
    stiffness_case(
        "k-link-subnormal",
        InvalidParameter,
        "k_link",
        "rus6",
        REFERENCE_POSE,
        "1e-320",
        flag="--k-link",
    ),
    stiffness_case(
        "k-link-huge", InvalidParameter, "k_link", "rus6", REFERENCE_POSE, "1e308", flag="--k-link"
    ),
    stiffness_case(
        "k-link-above-range",
        InvalidParameter,
        "k_link",
        "rus5p",
        ["0", "0", "0.68", "0", "0"],
        "1e17",
        flag="--k-link",
    ),
    stiffness_case(
        "k-act-huge-cli",
        InvalidDesign,
        "k_act",
        "rus6",
        REFERENCE_POSE,
        extra=("--k-act", "1e308"),
        flag="--k-act",
    ),
    stiffness_case(
        "k-act-subnormal-cli",
        InvalidDesign,
        "k_act",
        "rus3p",
        ["0", "0", "0.68"],
        extra=("--k-act", "1e-320"),
        flag="--k-act",
    ),
    stiffness_case(
        "near-full-stretch",
        SingularConfiguration,
        "B (b_i1 of (6.5))",
        "rus6",
        ["0", "0", "0.8072865039350633", "0", "0", "0"],
    ),
    stiffness_case(
        "pose-count-rus3p", InvalidParameter, "3 values", "rus3p", ["0", "0", "0.68", "0"]
    ),
]


def _copy_models(mechanism: str, tmp: Path) -> Path:
    folder = tmp / f"models_{mechanism}"
    if not folder.exists():
        shutil.copytree(REPO_MODELS / mechanism, folder)
    return folder


def special_file_case(id_, mechanism, file, make, needle):
    """A model folder whose ``file`` is replaced by ``make(path)`` (a FIFO, a link…)."""

    def folder(tmp):
        root = _copy_models(mechanism, tmp)
        path = root / file
        if not path.is_symlink() and path.is_file():
            path.unlink()
            make(path)
        return root

    def api(tmp):
        return load_model_folder(load_design(mechanism), folder(tmp))

    return Case(
        id_,
        ModelFileError,
        needle,
        api,
        lambda tmp: ["check", mechanism, "--models", str(folder(tmp))],
    )


def _move_anchor(text: str) -> str:
    """The assembled model with platform anchor 2 moved 1 cm along x."""
    pattern = r'(name="platform_anchor_2_frame" type="fixed">\s*<origin xyz=")([-0-9.e]+)'
    return re.sub(pattern, lambda m: m.group(1) + repr(float(m.group(2)) + 0.01), text, count=1)


_BOMB = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 9) + "]\n"
    for i in range(8)
)

FILE_MODEL_CASES = [
    model_case(
        "sidecar-billion-laughs", "rus6", "rus6.yaml", lambda t: _BOMB, "anchors and aliases"
    ),
    model_case(
        "sidecar-too-large", "rus6", "rus6.yaml", lambda t: t + "#" * 1_100_000, "larger than"
    ),
    model_case(
        "sidecar-duplicate-closure",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace(
            "closed_loop: [", "closed_loop: [['leg2_sph_centre', 'platform_anchor_2'], "
        ).replace("type: [", "type: ['3d', "),
        "lists an entry twice",
    ),
    model_case(
        "sidecar-6d",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace("type: ['3d'", "type: ['6d'"),
        "close at points",
    ),
    model_case(
        "sidecar-virtual-missing",
        "rus6",
        "rus6.yaml",
        lambda t: t.replace("'leg1_virtual_inplane', ", ""),
        "name_virtual",
    ),
    model_case(
        "urdf-no-limits",
        "rus6",
        "leg2.urdf",
        lambda t: t.replace(
            '<limit lower="-6.283185307179586" upper="6.283185307179586" effort="1000" velocity="10" />',
            "",
            1,
        ),
        "does not specify limits",
    ),
    model_case(
        "urdf-actuator-axis",
        "rus6",
        "leg3.urdf",
        lambda t: t.replace('<axis xyz="0.0 0.0 1.0" />', '<axis xyz="0.0 1.0 0.0" />', 1),
        "leg3.urdf",
    ),
    model_case(
        "urdf-anchor-moved",
        "rus4p",
        "rus4p.urdf",
        _move_anchor,
        "frame 'platform_anchor_2'",
    ),
    model_case(
        "urdf-passive-screw",
        "rus3p",
        "constraining_leg.urdf",
        lambda t: t.replace('<axis xyz="1.0 0.0 0.0" />', '<axis xyz="0.0 0.0 1.0" />', 1),
        "the screw of joint 'base_rx'",
    ),
    special_file_case("urdf-fifo", "rus6", "leg1.urdf", os.mkfifo, "not a regular file"),
    special_file_case(
        "urdf-dev-zero",
        "rus6",
        "leg2.urdf",
        lambda p: p.symlink_to("/dev/zero"),
        "not a regular file",
    ),
    special_file_case(
        "urdf-latin1",
        "rus6",
        "leg4.urdf",
        lambda p: p.write_bytes(b"<robot name='\xe9'/>"),
        "not UTF-8",
    ),
    special_file_case(
        "urdf-folder", "rus6", "leg5.urdf", lambda p: p.mkdir(), "not a regular file"
    ),
    Case(
        "models-missing-folder",
        ModelFileError,
        "not a folder of model files",
        lambda t: load_model_folder(load_design("rus6"), t / "none"),
        lambda t: ["check", "rus6", "--models", str(t / "none")],
    ),
]

MORE_CASES = (
    _schema_cases()
    + DESIGN_FILE_CASES
    + CHAIN_CASES
    + OUTPUT_CASES
    + OPTION_CASES
    + NUMBER_CASES
    + FILE_MODEL_CASES
)


def _imported(tmp: Path, sidecar: str | None, options: str | None = None) -> Path:
    """pkmkit's own rus3p assembled model as an Extended-URDF model, with ``sidecar``."""
    folder = tmp / "imported"
    folder.mkdir(exist_ok=True)
    urdf = folder / "machine.urdf"
    urdf.write_text((REPO_MODELS / "rus3p" / "rus3p.urdf").read_text(encoding="utf-8"), "utf-8")
    if sidecar is not None:
        (folder / "machine.yaml").write_text(sidecar, encoding="utf-8")
    if options is not None:
        (folder / "machine.pkmkit.toml").write_text(options, encoding="utf-8")
    return urdf


_SIDECAR = (REPO_MODELS / "rus3p" / "rus3p.yaml").read_text(encoding="utf-8")


def imported_case(id_, error, needle, sidecar, options=None, argv=("fk",)):
    def api(tmp):
        from pkmkit.pinocchio import ImportedMachine

        return ImportedMachine(load_design(_imported(tmp, sidecar, options))).stiffness()

    def cli(tmp):
        return [argv[0], str(_imported(tmp, sidecar, options)), "--joints", "0", "0", "0"]

    return Case(id_, error, needle, api, cli)


IMPORTED_CASES = [
    imported_case("imported-no-sidecar", InvalidDesign, "needs its YAML sidecar", None),
    imported_case("imported-no-platform", InvalidDesign, "not a frame of the model", _SIDECAR),
    imported_case(
        "imported-bad-frame", InvalidDesign, "'nowhere'", _SIDECAR, 'platform_frame = "nowhere"\n'
    ),
    imported_case(
        "imported-options-key", InvalidDesign, "unknown key", _SIDECAR, 'platfrom = "platform"\n'
    ),
    imported_case(
        "imported-motor-missing",
        ModelFileError,
        "'leg9_actuated'",
        _SIDECAR.replace("leg2_actuated", "leg9_actuated"),
        'platform_frame = "platform"\n',
    ),
    imported_case(
        "imported-does-not-close",
        UnreachablePose,
        "the loops do not close",
        _SIDECAR,
        'platform_frame = "platform"\n',
        argv=("stiffness",),
    ),
]
MORE_CASES += IMPORTED_CASES
