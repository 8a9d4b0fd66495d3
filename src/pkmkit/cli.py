"""The ``pkmkit`` command line.

Every user error (unknown mechanism, bad design file, unreachable or singular pose,
bad numbers) is printed as one line on stderr, and the exit status is 2.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import sys
from collections.abc import Sequence
from typing import NoReturn

import numpy as np

from .errors import InvalidParameter, PkmError
from .pose import CARTESIAN_AXES

__all__ = ["main"]

EXIT_USER_ERROR = 2


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line, like ours."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message}\n")


def _format_matrix(matrix: np.ndarray, axes: Sequence[str]) -> str:
    head = "      " + "".join(f"{a:>14}" for a in axes)
    rows = [f"{a:>6}" + "".join(f"{v:14.6g}" for v in row) for a, row in zip(axes, matrix)]
    return "\n".join([head, *rows])


def _task_from_args(design, values: Sequence[float]) -> np.ndarray:
    """Task coordinates from the CLI (m and degrees) to SI (m and rad)."""
    from .task_space import TASK_UNITS

    names = design.task_coordinates
    if len(values) != len(names):
        raise InvalidParameter(
            "--pose",
            list(values),
            f"{design.name} takes {len(names)} values ({' '.join(names)}), got {len(values)}",
        )
    if not all(math.isfinite(v) for v in values):
        raise InvalidParameter("--pose", list(values), "values must be finite")
    return np.array(
        [math.radians(v) if TASK_UNITS[n] == "rad" else v for n, v in zip(names, values)]
    )


def _design(args: argparse.Namespace):
    from .loader import load_design
    from .stiffness import check_stiffness

    design = load_design(args.mechanism)
    if args.k_act is not None:
        design = design.with_actuator_stiffness(check_stiffness("--k-act", args.k_act))
    return design


def _cmd_table(args: argparse.Namespace) -> None:
    from .tables import render_table, stiffness_table, table_json

    design = _design(args)
    table = stiffness_table(design, note=design.table_note)
    if args.json:
        print(json.dumps(table_json(table), allow_nan=False))
    else:
        print(render_table(table))


def _cmd_stiffness(args: argparse.Namespace) -> None:
    from .analytic import analytic_stiffness
    from .stiffness import check_stiffness

    design = _design(args)
    task = _task_from_args(design, args.pose)
    k_link = check_stiffness("--k-link", args.k_link, allow_none=True)
    if args.method == "pinocchio":
        from .pinocchio_route import pinocchio_stiffness

        result = pinocchio_stiffness(design, task, k_link)
    else:
        result = analytic_stiffness(design, task, k_link)
    K, C = result.stiffness_in(CARTESIAN_AXES), result.compliance_in(CARTESIAN_AXES)
    if args.json:
        document = {
            "mechanism": result.mechanism,
            "method": result.method,
            "pose": [float(v) for v in result.task],
            "axes": list(CARTESIAN_AXES),
            "stiffness": None if K is None else K.tolist(),
            "compliance": None if C is None else C.tolist(),
        }
        print(json.dumps(document, allow_nan=False))
        return
    from .task_space import TASK_UNITS

    links = "rigid links" if k_link is None else f"k_link = {k_link:g} N·m/rad"
    print(f"{result.mechanism} ({result.method}, {links})")
    task = ", ".join(
        f"{n}={v:.6g} {TASK_UNITS[n]}" for n, v in zip(design.task_coordinates, result.task)
    )
    x, y, z, roll, pitch, yaw = result.pose.xyz_rpy()
    print(f"task coordinates: {task}")
    print(
        f"platform pose: x={x:.6g} y={y:.6g} z={z:.6g} m, "
        f"roll={roll:.6g} pitch={pitch:.6g} yaw={yaw:.6g} rad"
    )
    which = "A" if design.passive_leg is None else "A·J_{n+1}"
    print(f"condition numbers: {which} {result.condition_A:.4g}, B {result.condition_B:.4g}")
    if K is None:
        print("stiffness K: infinite in the directions the passive leg constrains (rigid links)")
    else:
        print("stiffness K (N/m, N/rad, N·m/rad; rows = wrench, columns = displacement):")
        print(_format_matrix(K, CARTESIAN_AXES))
    if C is not None:
        print("compliance C (m/N, rad/N, rad/(N·m)):")
        print(_format_matrix(C, CARTESIAN_AXES))


def _cmd_urdf(args: argparse.Namespace) -> None:
    from .assembly import write_models

    design = _design(args)
    for path in write_models(design, args.out):
        print(path)


def _cmd_show(args: argparse.Namespace) -> None:
    import time

    from .stiffness import check_stiffness
    from .viewer import MachineViewer, animation_path

    design = _design(args)
    task = None if args.pose is None else _task_from_args(design, args.pose)
    k_link = check_stiffness("--k-link", args.k_link, allow_none=True)
    viewer = MachineViewer(design)
    viewer.display(task)
    if args.ellipsoid:
        viewer.show_ellipsoid(task, k_link)
    if args.wrench is not None:
        if len(args.wrench) != 6:
            raise InvalidParameter("--wrench", args.wrench, "need fx fy fz mx my mz")
        moved = viewer.show_deflection(args.wrench, task, k_link, args.scale)
        print("deflection dx dy dz (m), dθx dθy dθz (rad): " + " ".join(f"{v:.4g}" for v in moved))
    if args.animate:
        frames = viewer.animate(animation_path(design))
        print(f"animation: {frames} frames along the workspace")
    if args.html:
        print(viewer.save_html(args.html))
        return
    print(f"meshcat viewer: {viewer.url}")
    print("press Ctrl-C to stop" if args.seconds is None else f"serving for {args.seconds:g} s")
    with contextlib.suppress(KeyboardInterrupt):
        time.sleep(1e9 if args.seconds is None else args.seconds)


def _cmd_report(args: argparse.Namespace) -> None:
    from .report import write_report

    if args.resolution < 2:
        raise InvalidParameter("--resolution", args.resolution, "need at least 2 points a side")
    paths = write_report(args.out, html=not args.no_html, resolution=args.resolution)
    print(f"report written to {args.out}/:")
    for path in paths:
        print(f"  {path}")


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="pkmkit", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def add_mechanism(p: argparse.ArgumentParser) -> None:
        p.add_argument("mechanism", help="bundled design name (e.g. rus6) or a design TOML file")
        p.add_argument("--k-act", type=float, help="actuator stiffness for every leg (N·m/rad)")

    table = sub.add_parser("table", help="the analog of Table 6.1 at the reference pose")
    add_mechanism(table)
    table.add_argument("--json", action="store_true", help="print JSON instead of text")
    table.set_defaults(run=_cmd_table)

    stiff = sub.add_parser("stiffness", help="stiffness and compliance at one pose")
    add_mechanism(stiff)
    stiff.add_argument(
        "--pose",
        type=float,
        nargs="+",
        required=True,
        metavar="V",
        help="the machine's task coordinates, lengths in m and angles in degrees: "
        "x y z roll pitch yaw for rus6, x y z roll pitch for rus5p, x z roll pitch for "
        "rus4p, x y z for rus3p (echoed back in SI)",
    )
    stiff.add_argument(
        "--k-link", type=float, help="lumped link stiffness (N·m/rad); omit for rigid links"
    )
    stiff.add_argument("--method", choices=["analytic", "pinocchio"], default="analytic")
    stiff.add_argument("--json", action="store_true", help="print JSON instead of text")
    stiff.set_defaults(run=_cmd_stiffness)

    show = sub.add_parser("show", help="show the machine posed by the closed-loop solve in Meshcat")
    add_mechanism(show)
    show.add_argument(
        "--pose",
        type=float,
        nargs="+",
        metavar="V",
        help="task coordinates as for 'stiffness' (default: reference pose)",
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
        help="draw the deflection under fx fy fz (N) mx my mz (N·m)",
    )
    show.add_argument("--scale", type=float, default=10.0, help="magnification of the deflection")
    show.add_argument("--animate", action="store_true", help="sweep through the workspace")
    show.add_argument("--html", help="write a self-contained HTML page instead of serving")
    show.add_argument("--seconds", type=float, help="serve this long, then exit")
    show.set_defaults(run=_cmd_show)

    report = sub.add_parser(
        "report", help="tables, maps, figures and Meshcat pages of all machines"
    )
    report.add_argument(
        "--out", default="pkmkit-report", help="output folder (default: %(default)s)"
    )
    report.add_argument("--no-html", action="store_true", help="skip the Meshcat pages")
    report.add_argument(
        "--resolution",
        type=int,
        default=31,
        help="map grid points along each axis (default: %(default)s)",
    )
    report.set_defaults(run=_cmd_report, k_act=None)

    urdf = sub.add_parser("urdf", help="write the URDF models and loop-closure sidecar")
    add_mechanism(urdf)
    urdf.add_argument("--out", required=True, help="output folder")
    urdf.set_defaults(run=_cmd_urdf)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status."""
    try:
        args = _build_parser().parse_args(argv)
    except SystemExit as exit_:  # usage errors (status 2) and --help (status 0)
        return int(exit_.code or 0)
    try:
        args.run(args)
    except PkmError as err:
        print(f"pkmkit: error: {err}".replace("\n", " "), file=sys.stderr)
        return EXIT_USER_ERROR
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
