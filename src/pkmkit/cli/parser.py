"""The ``pkmkit`` command line.

Every user error (unknown mechanism, bad design file, unreachable or singular pose,
bad numbers) is printed as one line on stderr, and the exit status is 2.
"""

from __future__ import annotations

import argparse
import re
import signal
import sys
import warnings
from collections.abc import Sequence
from typing import NoReturn

import numpy as np

from .. import __version__
from ..analysis.workspace import MAX_RESOLUTION
from ..errors import PkmError, SingularConfiguration, UnreachablePose
from ..outputs.report import DEFAULT_RESOLUTION
from . import commands, dynamics

__all__ = ["build_parser", "cli_reference", "main"]

EXIT_USER_ERROR = 2


# Values after --pose and --wrench may be negative in any float notation (-1e-3, -.5).
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line, like ours, and that reads
    negative numbers in any float notation as values, not as options."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message}\n")


def add_mechanism(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "mechanism",
        help="bundled design name (e.g. rus6), serial arm (ur5, panda), design TOML file, "
        "or Extended-URDF model (.urdf with its .yaml sidecar)",
    )
    p.add_argument("--k-act", type=float, help="actuator stiffness (N·m/rad; N/m for slides)")
    p.add_argument("--platform", metavar="FRAME", help="platform frame of an imported model")


def add_load_point(p: argparse.ArgumentParser, what: str) -> None:
    """``--at``: where a load acts and the motion is taken (one rule for every command)."""
    p.add_argument(
        "--at",
        choices=["tool", "platform"],
        default="tool",
        help=f"where {what} acts and the motion is taken: the design's [tool] point "
        "(default) or the platform centre",
    )


def add_pose(p, required: bool, help: str) -> None:
    p.add_argument("--pose", type=float, nargs="+", required=required, metavar="V", help=help)


def add_joints(p, help: str, required: bool = False) -> None:
    p.add_argument("--joints", type=float, nargs="+", metavar="Q", required=required, help=help)


def add_evaluation(p) -> None:
    """Where and how a single-pose result is computed (stiffness, deflection)."""
    add_mechanism(p)
    where = p.add_mutually_exclusive_group(required=True)
    add_pose(
        where,
        False,
        "the machine's task coordinates, lengths in m and angles in degrees: "
        "x y z roll pitch yaw for rus6, x y z roll pitch for rus5p, x z roll pitch for "
        "rus4p, x y z for rus3p (echoed back in SI)",
    )
    add_joints(
        where,
        "a serial arm's joint values (degrees), or an imported model's actuated ones "
        "(degrees, m for slides), instead of --pose",
    )
    p.add_argument(
        "--k-link", type=float, help="lumped link stiffness (N·m/rad); omit for rigid links"
    )
    p.add_argument(
        "--method",
        choices=["auto", "analytic", "pinocchio", "screw", "msa"],
        default="auto",
        help="the book's closed forms (analytic), the URDF leg models in Pinocchio, the "
        "joint screws of a chain design (screw), or matrix structural analysis of a chain "
        "design (msa); auto: analytic, or screw for a chain design (default)",
    )
    p.add_argument(
        "--models",
        help="folder of leg URDFs for --method pinocchio (default: generated from the design)",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of text")


def add_bounded(p: argparse.ArgumentParser, flag: str, default, high: float, what: str):
    shown = "" if default is None else f" (default: {default:g})"
    p.add_argument(flag, type=float, default=default, help=f"{what}, in (0, {high:g}]{shown}")


def add_force(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--force", action="store_true", help=f"overwrite {what} not written by pkmkit")


def add_cluster(p: argparse.ArgumentParser) -> None:
    p.add_argument("study", metavar="STUDY", help="design-study TOML file")
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="address of a running dask.distributed scheduler (tcp://host:8786); "
        "default: a local cluster started for the run",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=2,
        help="worker processes of the local cluster (default: %(default)s)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``pkmkit`` command line: one subcommand per task."""
    parser = _Parser(
        prog="pkmkit",
        description="Kinetostatics and stiffness of parallel kinematic machines "
        "(SI units; poses in m and degrees).",
    )
    parser.add_argument("--version", action="version", version=f"pkmkit {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in (_single_pose_commands, _viewer_commands, _study_commands, _model_commands):
        add(sub)
    return parser


def _single_pose_commands(sub) -> None:
    table = sub.add_parser("table", help="the analog of Table 6.1 at the reference pose")
    add_mechanism(table)
    table.add_argument("--json", action="store_true", help="print JSON instead of text")
    table.set_defaults(run=commands.cmd_table)

    stiff = sub.add_parser("stiffness", help="stiffness and compliance at one pose")
    add_evaluation(stiff)
    stiff.add_argument(
        "--flag-limit",
        type=float,
        default=1e3,
        help="warn above this condition number (default: %(default)g)",
    )
    stiff.set_defaults(run=commands.cmd_stiffness)

    bend = sub.add_parser(
        "deflection", help="how far the tool moves under a wrench (linear model at one pose)"
    )
    add_evaluation(bend)
    load = bend.add_mutually_exclusive_group(required=True)
    load.add_argument(
        "--wrench",
        type=float,
        nargs=6,
        metavar=("FX", "FY", "FZ", "MX", "MY", "MZ"),
        help="the load (N, N·m), world axes, applied at the point --at",
    )
    load.add_argument(
        "--self-weight",
        action="store_true",
        help="the weight of the design's [platform_mass] instead (measured at the tool)",
    )
    add_load_point(bend, "the wrench")
    bend.set_defaults(run=commands.cmd_deflection)

    modes = sub.add_parser(
        "modes", help="natural frequencies and mode shapes at one pose (the whole structure)"
    )
    add_evaluation(modes)
    modes.add_argument(
        "--model",
        choices=list(dynamics.MODELS),
        help="structure: every beam with its mass, the platform rigid, only declared mass "
        "(default for chain designs with beams); platform: the rigid platform on the "
        "machine's stiffness, legs massless (default otherwise); rigid-legs: the legs "
        "as rigid bodies with their declared masses (beams, joints' masses)",
    )
    modes.add_argument("--with-legs", action="store_true", help="the same as --model rigid-legs")
    modes.add_argument("--count", type=int, default=12, help="the lowest N modes (default 12)")
    modes.add_argument("--below", type=float, help="only the modes below this frequency (Hz)")
    modes.set_defaults(run=dynamics.cmd_modes)
    frf = sub.add_parser("frf", help="the tool-point frequency response (receptance) at one pose")
    add_mechanism(frf)
    add_pose(frf, False, "task coordinates as for 'stiffness' (default: reference pose)")
    frf.add_argument("--k-link", type=float, help="lumped link stiffness (N·m/rad)")
    frf.add_argument(
        "--damping",
        type=float,
        help="modal damping ratio of every mode (default: the design's [damping], else 0.02)",
    )
    frf.add_argument(
        "--band", help="LOW:HIGH in Hz (default: a tenth of the first mode to twice the twelfth)"
    )
    frf.add_argument("--out", help="folder for frf.csv and frf.png (default frf-MECH)")
    frf.add_argument("--force", action="store_true", help="overwrite files in --out")
    frf.add_argument("--json", action="store_true", help="print a JSON document")
    frf.set_defaults(run=dynamics.cmd_frf)


def _viewer_commands(sub) -> None:
    show = sub.add_parser("show", help="show the machine posed by the closed-loop solve in Meshcat")
    add_mechanism(show)
    posed = show.add_mutually_exclusive_group()
    add_pose(posed, False, "task coordinates as for 'stiffness' (default: reference pose)")
    add_joints(
        posed,
        "actuated joint values (degrees; m for slides) of a serial arm or an imported model "
        "(default: the arm's ready configuration, the imported model's closed neutral one)",
    )
    show.add_argument("--k-link", type=float, help="link stiffness for the ellipsoid (N·m/rad)")
    show.add_argument(
        "--ellipsoid", action="store_true", help="draw the translational compliance ellipsoid"
    )
    show.add_argument(
        "--wrench",
        type=float,
        nargs="+",
        metavar="W",
        help="draw the deflection under fx fy fz (N) mx my mz (N·m), applied at --at",
    )
    add_load_point(show, "--wrench")

    add_bounded(
        show,
        "--scale",
        None,
        commands.MAX_SCALE,
        "magnification of the deflection (default: drawn 15 %% of the machine's size)",
    )
    show.add_argument("--animate", action="store_true", help="sweep through the workspace")
    show.add_argument(
        "--mode",
        type=int,
        metavar="N",
        help="animate natural mode N (1 = lowest; the design needs a [platform_mass])",
    )
    add_bounded(show, "--fps", 20.0, commands.MAX_FPS, "frames per second of the animation")
    show.add_argument("--html", help="write a self-contained HTML page FILE instead of serving")
    add_bounded(show, "--seconds", None, commands.MAX_SECONDS, "serve this long (s), then exit")
    show.add_argument(
        "--host",
        default="127.0.0.1",
        help="address the live viewer listens on (default: %(default)s)",
    )
    add_force(show, "a page")
    show.set_defaults(run=commands.cmd_show)

    report = sub.add_parser("report", help="tables, maps, figures and Meshcat pages of machines")
    report.add_argument(
        "mechanisms",
        nargs="*",
        metavar="MECH",
        help="bundled design names or design TOML files (default: the bundled machines)",
    )
    report.add_argument(
        "--out", default="pkmkit-report", help="output folder (default: %(default)s)"
    )
    report.add_argument("--no-html", action="store_true", help="skip the Meshcat pages")
    report.add_argument(
        "--resolution",
        type=int,
        default=DEFAULT_RESOLUTION,
        help=f"map grid points along each axis, 2 … {MAX_RESOLUTION} (default: %(default)s)",
    )
    report.add_argument(
        "--k-act", type=float, help="actuator stiffness of every leg (N·m/rad; N/m for slides)"
    )
    report.add_argument(
        "--k-link",
        type=float,
        help="link stiffness (N·m/rad) of the maps, deflections, modes and pages "
        "(default: rigid links)",
    )
    report.add_argument(
        "--workspace",
        nargs="+",
        metavar="NAME=LOW:HIGH",
        help="map ranges of task coordinates (m; degrees for roll, pitch, yaw), "
        "e.g. x=-0.05:0.05 y=-0.05:0.05; one range replaces that coordinate's",
    )
    report.add_argument(
        "--wrench",
        type=float,
        nargs=6,
        metavar=("FX", "FY", "FZ", "MX", "MY", "MZ"),
        help="cutting load at the tool (N, N·m, world axes) for the deflection maps and pages",
    )
    add_force(report, "files")
    report.set_defaults(run=commands.cmd_report)


def _study_commands(sub) -> None:
    sweep = sub.add_parser(
        "sweep", help="evaluate every design of a study on Dask: one table, figures"
    )
    add_cluster(sweep)
    sweep.add_argument("--out", required=True, help="output folder of the study")
    sweep.add_argument("--resume", action="store_true", help="continue a stopped study in --out")
    sweep.add_argument("--force", action="store_true", help="restart a study already in --out")
    sweep.add_argument(
        "--pareto",
        nargs=2,
        metavar=("X", "Y"),
        help="the two indices of the Pareto figure (default: worst translational "
        "stiffness and workspace share)",
    )
    sweep.set_defaults(run=commands.cmd_sweep)

    optimise = sub.add_parser(
        "optimise", help="search a study's ranges for its best design (CMA-ES on Dask)"
    )
    add_cluster(optimise)
    optimise.add_argument(
        "--out",
        help="the best design's file (default: <study name>_best.toml here)",
    )
    add_force(optimise, "a file")
    optimise.set_defaults(run=commands.cmd_optimise)


def _model_commands(sub) -> None:
    fk = sub.add_parser("fk", help="closed-loop forward kinematics: actuated joints → pose")
    add_mechanism(fk)
    add_joints(
        fk,
        "actuated joint values, legs in design order: m for slides, degrees for revolutes",
        required=True,
    )
    fk.add_argument("--json", action="store_true", help="print JSON instead of text")
    fk.set_defaults(run=commands.cmd_fk)

    check = sub.add_parser("check", help="load a folder of model files and cross-check routes")
    add_mechanism(check)
    check.add_argument("--models", required=True, help="folder written by 'pkmkit urdf'")
    check.set_defaults(run=commands.cmd_check)

    urdf = sub.add_parser("urdf", help="write the URDF models and loop-closure sidecar")
    add_mechanism(urdf)
    urdf.add_argument("--out", required=True, help="output folder (the folder that --models reads)")
    add_force(urdf, "files")
    urdf.set_defaults(run=commands.cmd_urdf)


def cli_reference(width: int = 88) -> str:
    """The command-line reference (Markdown): ``pkmkit --help`` and every command's help,
    as the parser prints them at ``width`` columns (docs/cli.md is this text)."""
    parser = build_parser()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))

    def text(p: argparse.ArgumentParser) -> str:
        p.formatter_class = lambda prog: argparse.HelpFormatter(prog, width=width)
        return p.format_help().rstrip()

    lines = [
        "# Command line",
        "",
        "Every command takes SI units but for angles, which it reads and echoes in degrees."
        " A user error (unknown machine, bad design file, unreachable or singular pose,"
        " bad number) prints one line on stderr and exits with status 2; output files are"
        " written whole or not at all.",
        "",
        "This page is generated from the parser (`scripts/generated_docs.py`).",
        "",
        "```text",
        text(parser),
        "```",
    ]
    for name, sub in commands.choices.items():
        lines += ["", f"## pkmkit {name}", "", "```text", text(sub), "```"]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status."""
    parser = build_parser()
    if not (sys.argv[1:] if argv is None else list(argv)):
        parser.print_help(sys.stderr)  # no command: the usage and the list of commands
        return EXIT_USER_ERROR
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:  # usage errors (status 2) and --help (status 0)
        return int(exit_.code or 0)
    previous = signal.signal(signal.SIGTERM, _terminated)
    try:
        # Floating-point trouble that no check foresaw is an error, never a NaN in the
        # output; the code that expects NaN (masks of the batched routes) says so locally.
        with np.errstate(divide="raise", over="raise", invalid="raise"), warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            args.run(args)
    except PkmError as err:
        message = str(err)
        pose = getattr(args, "pose", None)
        if isinstance(err, (UnreachablePose, SingularConfiguration)) and pose is not None:
            typed = " ".join(f"{v:g}" for v in pose)
            message += (
                f"; at --pose {typed} (m, degrees): move it towards the reference pose, "
                "or inside the design's [workspace]"
            )
        print(f"pkmkit: error: {message}".replace("\n", " "), file=sys.stderr)
        return EXIT_USER_ERROR
    except (FloatingPointError, RuntimeWarning) as err:
        print(f"pkmkit: error: numerical failure: {err}".replace("\n", " "), file=sys.stderr)
        return EXIT_USER_ERROR
    except BrokenPipeError:  # output piped into a reader that stopped (e.g. head)
        sys.stderr.close()
    finally:
        signal.signal(signal.SIGTERM, previous)
    return 0


def _terminated(signum: int, frame: object) -> None:
    """SIGTERM ends the command as Ctrl-C does, so that servers and staging folders are
    cleaned up on the way out."""
    raise KeyboardInterrupt
