"""The implementations of the ``pkmkit`` commands (the parser is in :mod:`pkmkit.cli.parser`)."""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..analysis.indices import stiffness_indices
from ..analysis.parasitic import PARASITIC_UNITS, parasitic_motion
from ..analysis.workspace import MAX_RESOLUTION
from ..core.files import write_text
from ..core.validate import check_flag_limit, check_stiffness
from ..design.base import Design, links_label
from ..design.loader import load_design
from ..errors import InvalidParameter, OutputError
from ..registry import route, stiffness
from ..registry.route import link_stiffness
from ..spatial.pose import CARTESIAN_AXES
from ..spatial.task_space import TASK_UNITS, task_text
from ..statics.result import DEFAULT_FLAG_LIMIT

MAX_SECONDS = 86400.0
"""Longest serving time of ``pkmkit show`` (s)."""
MAX_SCALE = 1e6
"""Largest magnification of a drawn deflection."""
MAX_FPS = 120.0
"""Largest frame rate of an animation."""

__all__ = [
    "MAX_FPS",
    "MAX_SCALE",
    "MAX_SECONDS",
    "cmd_check",
    "cmd_deflection",
    "cmd_fk",
    "cmd_report",
    "cmd_show",
    "cmd_stiffness",
    "cmd_table",
    "cmd_urdf",
    "design_from_args",
    "task_from_args",
]


def _clean_blocks(matrix: np.ndarray, axes: Sequence[str]) -> np.ndarray:
    """``matrix`` with rounding noise printed as 0: an entry below 1e-12 of the largest
    of its unit block (translation-translation, translation-rotation, rotation-rotation)
    is 0, and no entry is -0."""
    matrix = np.array(matrix, dtype=float)
    rotational = np.array([a.startswith("r") for a in axes])
    for rows in (rotational, ~rotational):
        for columns in (rotational, ~rotational):
            block = np.ix_(rows, columns)
            scale = np.abs(matrix[block]).max(initial=0.0)
            matrix[block] = np.where(np.abs(matrix[block]) <= 1e-12 * scale, 0.0, matrix[block])
    return matrix + 0.0


def _format_matrix(matrix: np.ndarray, axes: Sequence[str]) -> str:
    head = "      " + "".join(f"{a:>14}" for a in axes)
    matrix = _clean_blocks(matrix, axes)
    rows = [f"{a:>6}" + "".join(f"{v:14.6g}" for v in row) for a, row in zip(axes, matrix)]
    return "\n".join([head, *rows])


def task_from_args(design: Design, values: Sequence[float]) -> np.ndarray:
    """Task coordinates from the CLI (m and degrees) to SI (m and rad)."""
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


def link_stiffness_from_args(args: argparse.Namespace, design: Design) -> float | None:
    """``--k-link``, checked, and refused for a design none of whose joints it sets
    (:func:`pkmkit.registry.route.link_stiffness`, the rule of the API's ``k_link``)."""
    return link_stiffness("--k-link", args.k_link, design)


def design_from_args(args: argparse.Namespace) -> Design:
    """The design named on the command line (R-U-S, chain, arm or imported), with
    ``--platform`` and ``--k-act`` applied."""
    design = load_design(args.mechanism)
    if getattr(args, "platform", None) is not None:
        if not hasattr(design, "with_platform"):  # only imported models name their platform
            raise InvalidParameter(
                "--platform", args.platform, "is for imported Extended-URDF models"
            )
        design = design.with_platform(args.platform)
    if args.k_act is not None:
        design = design.with_actuator_stiffness(check_stiffness("--k-act", args.k_act))
    return design


def cmd_table(args: argparse.Namespace) -> None:
    """``pkmkit table``: the analog of Table 6.1 at the reference pose."""
    from ..outputs.tables import render_table, stiffness_table, table_json

    design = design_from_args(args)
    table = stiffness_table(design, note=design.table_note)
    if args.json:
        print(json.dumps(table_json(table), allow_nan=False))
    else:
        print(render_table(table))


def cmd_stiffness(args: argparse.Namespace) -> None:
    """``pkmkit stiffness``: K and C at one pose."""
    design = design_from_args(args)
    _print_stiffness(args, design, _stiffness_from_args(args, design))


def _stiffness_from_args(args: argparse.Namespace, design):
    """The stiffness result that ``--pose`` or ``--joints``, ``--k-link``, ``--method``
    and ``--models`` ask for."""
    k_link = link_stiffness_from_args(args, design)
    chosen = route(design, args.method)
    if args.models is not None and not chosen.generated_models:
        raise InvalidParameter(
            "--models", args.models, "is for pkmkit's designs: this model is its own URDF"
        )
    if args.joints is not None:
        if args.pose is not None:
            raise InvalidParameter("--pose", args.pose, "give --pose or --joints, not both")
        return chosen.stiffness_at_joints(args.joints, k_link)
    if args.pose is not None and not chosen.takes_poses:
        raise InvalidParameter("--pose", args.pose, "this model is posed by --joints")
    task = task_from_args(design, args.pose)
    if args.models is not None and args.method not in ("pinocchio", "auto"):
        raise InvalidParameter("--models", args.models, "goes with --method pinocchio")
    if args.models is not None:
        from ..pinocchio import load_model_folder

        return load_model_folder(design, args.models)[0].stiffness(task, k_link)
    return chosen.stiffness(task, k_link)


def cmd_deflection(args: argparse.Namespace) -> None:
    """``pkmkit deflection``: the tool's displacement under a wrench."""
    from ..analysis.deflection import (
        LINEAR_LIMIT,
        deflection_of,
        machine_size,
        tool_point,
        weight_at_tool,
        with_equilibrium,
    )

    design = design_from_args(args)
    result = _stiffness_from_args(args, design)
    tool = tool_point(design)
    wrench = args.wrench
    if args.self_weight:
        if args.at != "tool":
            raise InvalidParameter("--at", args.at, "the self-weight is measured at the tool")
        wrench = weight_at_tool(design, result.pose)
    moved = deflection_of(result, wrench, tool, machine_size(design, result), args.at)
    conditions, warnings = _conditions(result, DEFAULT_FLAG_LIMIT, design)
    if not moved.linear:
        moved = with_equilibrium(moved, design, result.k_link, tool)
        solved = (
            "the loaded equilibrium (Newton on the closed-loop statics) is reported"
            if moved.equilibrium is not None
            else "the loaded equilibrium is computed for chain designs only (e.g. MECH_chain)"
        )
        warnings.append(
            f"rotation (rad) or translation per metre of machine {moved.nonlinearity:.3g}"
            f" > {LINEAR_LIMIT:g} in the linear model: {solved}"
        )
    for warning in warnings:  # on stderr, beside a JSON document on stdout too
        print(f"warning: {warning}", file=sys.stderr)
    if args.json:
        document = {
            "mechanism": moved.mechanism,
            "pose": [float(v) + 0.0 for v in moved.task],
            "wrench": [float(v) + 0.0 for v in moved.wrench],
            "at": moved.at,
            "point": [float(v) + 0.0 for v in moved.point],
            "translation": [float(v) + 0.0 for v in moved.translation],
            "rotation": [float(v) + 0.0 for v in moved.rotation],
            "linear": moved.linear,
            **conditions,
            "warnings": warnings,
        }
        print(json.dumps(document, allow_nan=False))
        return
    where = "tool centre point" if moved.at == "tool" else "platform centre"
    point = " ".join(f"{v:.6g}" for v in moved.point)
    print(f"{design.name}: deflection at the {where} ({point}) m, world axes")
    print(
        "  wrench fx fy fz (N), mx my mz (N·m): " + " ".join(f"{v:g}" for v in _clean(moved.wrench))
    )
    size = float(np.linalg.norm(moved.translation))
    unit, factor = ("µm", 1e6) if size < 1e-3 else ("mm", 1e3) if size < 1.0 else ("m", 1.0)
    turn = float(np.linalg.norm(moved.rotation))
    angle, scale = ("µrad", 1e6) if turn < 1e-3 else ("mrad", 1e3) if turn < 1.0 else ("rad", 1.0)
    translation, rotation = moved.translation * factor, moved.rotation * scale
    print(
        f"  translation dx dy dz ({unit}): "
        + " ".join(f"{v:.4g}" for v in _clean(translation))
        + f"   |d| = {size * factor:.4g} {unit}"
    )
    print(
        f"  rotation θx θy θz ({angle}):   "
        + " ".join(f"{v:.4g}" for v in _clean(rotation))
        + f"   |θ| = {turn * scale:.4g} {angle}"
    )
    holds = "holds" if moved.linear else f"NOT within {LINEAR_LIMIT:g}"
    if moved.equilibrium is not None:
        holds += f"; loaded equilibrium after {moved.equilibrium.iterations} Newton steps"
    print(f"  linear model: {holds}")


def _finite_or_none(value: float) -> float | None:
    """JSON has no infinity: an infinite stiffness (a rigidly held direction) is null."""
    return float(value) if math.isfinite(value) else None


def _clean(values: np.ndarray) -> np.ndarray:
    """``values`` with rounding noise (below 1e-12 of the largest) printed as 0."""
    values = np.asarray(values, dtype=float)
    scale = float(np.abs(values).max(initial=0.0))
    return np.where(np.abs(values) <= 1e-12 * scale, 0.0, values) + 0.0


def _conditions(result, limit: float, design: Design) -> tuple[dict, list[str]]:
    """The JSON keys of a result's condition numbers and flag, and the warnings the text
    output prints for it (and the design's, of an implausible size)."""
    flagged = bool(result.near_singular(limit))
    warnings = [f"near a singularity (a condition number exceeds {limit:g})"] if flagged else []
    size = getattr(design, "size_warning", None)
    warnings += [size] if size else []
    keys = {
        "condition_A": _finite_or_none(result.condition_A),
        "condition_B": _finite_or_none(result.condition_B),
        "flag_limit": limit,
        "flagged": flagged,
    }
    return keys, warnings


def _print_stiffness(args: argparse.Namespace, design, result) -> None:
    k_link = result.k_link
    K, C = result.stiffness_in(CARTESIAN_AXES), result.compliance_in(CARTESIAN_AXES)
    limit = check_flag_limit("--flag-limit", args.flag_limit)
    conditions, warnings = _conditions(result, limit, design)
    if args.json:
        document = {
            "mechanism": result.mechanism,
            "method": result.method,
            "pose": [float(v) + 0.0 for v in result.task],
            "axes": list(CARTESIAN_AXES),
            "stiffness": None if K is None else K.tolist(),
            "compliance": None if C is None else C.tolist(),
            **conditions,
            "warnings": warnings,
        }
        if result.compliance is not None:
            found = stiffness_indices(result.compliance)
            document["indices"] = {
                "at": "platform",
                "translational_N_per_m": [_finite_or_none(v) for v in found.translational],
                "rotational_Nm_per_rad": [_finite_or_none(v) for v in found.rotational],
                "translational_directions": found.translational_directions.T.tolist(),
                "rotational_directions": found.rotational_directions.T.tolist(),
            }
        print(json.dumps(document, allow_nan=False))
        return
    links = links_label(design, k_link)
    print(f"{result.mechanism} ({result.method}, {links})")
    print(f"task coordinates: {task_text(design.task_coordinates, result.task, 6, si=True)}")
    full = ("x", "y", "z", "roll", "pitch", "yaw")
    print(f"platform pose: {task_text(full, result.pose.xyz_rpy(), 6)}")
    which = "A·J_{n+1}" if getattr(design, "constraining_leg", None) is not None else "A"
    print(f"condition numbers: {which} {result.condition_A:.4g}, B {result.condition_B:.4g}")
    for warning in warnings:
        print(f"warning: {warning}")
    if K is None:
        print("stiffness K: infinite in the directions the legs constrain (rigid links)")
    else:
        print("stiffness K (N/m, N/rad, N·m/rad; rows = wrench, columns = displacement):")
        print(_format_matrix(K, CARTESIAN_AXES))
    if C is not None:
        print("compliance C (m/N, rad/N, rad/(N·m)):")
        print(_format_matrix(C, CARTESIAN_AXES))
        found = stiffness_indices(result.compliance)
        for name, unit, (weak, stiff), axes in (
            ("translational", "N/m", found.translational, found.translational_directions),
            ("rotational", "N·m/rad", found.rotational, found.rotational_directions),
        ):
            direction = " ".join(f"{v + 0.0:.3f}" for v in _clean(axes[:, 0]))
            print(
                f"{name} stiffness at the platform centre ({unit}): weakest {weak:.4g} "
                f"along ({direction}), stiffest {stiff:.4g}"
            )


def cmd_urdf(args: argparse.Namespace) -> None:
    """``pkmkit urdf``: write the design's model files."""
    from ..urdf import write_models

    design = design_from_args(args)
    for path in write_models(design, args.out, force=args.force):
        print(path)


def _bounded(name: str, value: float | None, high: float) -> None:
    """A positive finite option not above ``high``."""
    if value is not None and not (math.isfinite(value) and 0 < value <= high):
        raise InvalidParameter(name, value, f"must lie in (0, {high:g}]")


def cmd_show(args: argparse.Namespace) -> None:
    """``pkmkit show``: the machine in Meshcat, live or as a page."""
    from ..outputs.viewer import MachineViewer

    _bounded("--seconds", args.seconds, MAX_SECONDS)
    _bounded("--scale", args.scale, MAX_SCALE)
    _bounded("--fps", args.fps, MAX_FPS)
    if args.html is not None and not args.html.strip():
        raise InvalidParameter("--html", args.html, "needs a file name")
    design = design_from_args(args)
    chosen = route(design)
    if args.joints is not None and not chosen.takes_joints:
        raise InvalidParameter(
            "--joints", args.joints, "is for serial arms and imported models: use --pose"
        )
    if args.pose is not None and not chosen.takes_poses:
        raise InvalidParameter("--pose", args.pose, "an imported model takes --joints")
    task = None if args.pose is None else task_from_args(design, args.pose)
    k_link = link_stiffness_from_args(args, design)
    if args.wrench is not None and len(args.wrench) != 6:
        raise InvalidParameter("--wrench", args.wrench, "need fx fy fz mx my mz")
    with MachineViewer(design, host=args.host) as viewer:
        _show(viewer, task, k_link, args)


def _show_mode(viewer, task, k_link: float | None, args) -> None:
    """``show --mode N``: the whole structure's mode where the design has beams (beams
    bend, legs move), else the rigid platform's on the machine's stiffness."""
    from ..analysis.modes import default_mode_model

    if default_mode_model(viewer.design) == "structure":
        from ..msa.structure import structure_modes
        from ..outputs.mode_animation import animate_structure_mode

        count = min(max(12, args.mode), 1000)  # enough to show mode N (argparse: an int)
        found = structure_modes(viewer.design, task, k_link, count=count)
        frames = animate_structure_mode(viewer, found, args.mode, fps=args.fps)
        frequency, what = found.frequencies[args.mode - 1], "the whole structure"
    else:
        from ..analysis.modes import natural_modes
        from ..outputs.scenes import mode_path

        modes = natural_modes(viewer.design, task, k_link)
        frames = viewer.animate(mode_path(viewer.design, modes, args.mode), fps=args.fps)
        frequency, what = modes.frequencies[args.mode - 1], "the rigid platform"
    print(f"mode {args.mode}: {frequency:.4g} Hz ({what}), {frames} frames (amplitude exaggerated)")


def _show(viewer, task, k_link: float | None, args) -> None:

    joints = args.joints
    viewer.display(task, joints)
    if args.ellipsoid:
        viewer.show_ellipsoid(task, k_link, joints=joints)
    if args.wrench is not None:
        moved = viewer.show_deflection(
            args.wrench, task, k_link, args.scale, joints=joints, at=args.at
        )
        text = " ".join(f"{v:.4g}" for v in np.concatenate([_clean(moved[:3]), _clean(moved[3:])]))
        where = "tool centre point" if args.at == "tool" else "platform centre"
        print(f"deflection at the {where}, dx dy dz (m), dθx dθy dθz (rad): " + text)
    if args.animate and args.mode is not None:
        raise InvalidParameter("--mode", args.mode, "animate either the workspace or a mode")
    if args.animate:
        frames = viewer.animate(viewer.scene.path(), fps=args.fps)
        print(f"animation: {frames} frames along the workspace")
    if args.mode is not None:
        _show_mode(viewer, task, k_link, args)
    if args.html is not None:
        print(viewer.save_html(args.html, force=args.force))
        return
    print(f"meshcat viewer: {viewer.url}")
    print("press Ctrl-C to stop" if args.seconds is None else f"serving for {args.seconds:g} s")
    with contextlib.suppress(KeyboardInterrupt):
        time.sleep(1e9 if args.seconds is None else args.seconds)


def workspace_from_args(values: Sequence[str] | None) -> dict[str, tuple[float, float]] | None:
    """``NAME=LOW:HIGH`` ranges (m; degrees for angles) to SI ranges."""
    if not values:
        return None
    ranges = {}
    for text in values:
        name, _, bounds = text.partition("=")
        low, _, high = bounds.partition(":")
        if name not in TASK_UNITS:
            raise InvalidParameter(
                "--workspace", text, f"need NAME=LOW:HIGH with NAME one of {' '.join(TASK_UNITS)}"
            )
        try:
            pair = (float(low), float(high))
        except ValueError as err:
            raise InvalidParameter("--workspace", text, "need NAME=LOW:HIGH, numbers") from err
        if not all(math.isfinite(v) for v in pair) or not pair[0] < pair[1]:
            raise InvalidParameter("--workspace", text, "need finite LOW < HIGH")
        if name in ranges:
            raise InvalidParameter("--workspace", text, f"{name} is given twice")
        angle = TASK_UNITS[name] == "rad"
        ranges[name] = tuple(math.radians(v) for v in pair) if angle else pair
    return ranges


def cmd_report(args: argparse.Namespace) -> None:
    """``pkmkit report``: tables, maps, figures and pages of machines."""
    from ..outputs.report import REPORT_MACHINES, ReportSettings, write_report

    if not 2 <= args.resolution <= MAX_RESOLUTION:
        raise InvalidParameter(
            "--resolution", args.resolution, f"need 2 … {MAX_RESOLUTION} points a side"
        )
    for flag, value in (("--k-act", args.k_act), ("--k-link", args.k_link)):
        if value is not None:
            check_stiffness(flag, value)
    if args.wrench is not None and not all(math.isfinite(v) for v in args.wrench):
        raise InvalidParameter("--wrench", args.wrench, "values must be finite")
    settings = ReportSettings(
        k_act=args.k_act,
        k_link=args.k_link,
        workspace=workspace_from_args(args.workspace),
        wrench=None if args.wrench is None else tuple(args.wrench),
        resolution=args.resolution,
    )
    machines = tuple(args.mechanisms) or REPORT_MACHINES
    paths = write_report(
        args.out, machines, html=not args.no_html, force=args.force, settings=settings
    )
    print(f"report written to {args.out}/:")
    for path in paths:
        print(f"  {path}")


def cmd_check(args: argparse.Namespace) -> None:
    """Load a folder of model files and check the three routes against each other."""
    from ..pinocchio import GEOMETRY_TOLERANCE, load_model_folder

    design = design_from_args(args)
    legs, closures = load_model_folder(design, args.models)
    k_link = 1e5 if design.lumped_links else None  # where the design has lumped springs
    book = stiffness(design, None, k_link=k_link)  # the analytic (or, for chains, screw) route
    ours = legs.stiffness(None, k_link)
    gap = np.linalg.norm(ours.compliance - book.compliance) / np.linalg.norm(book.compliance)
    J_c = closures.closed_loop_jacobian(None, legs)
    print(
        f"{args.models}: {len(legs.legs)} leg models"
        f"{_constraining_note(design)}, "
        f"{len(closures.constraints)} loop closures, {J_c.shape[1]} actuated joints"
    )
    print("every URDF read alike by Pinocchio and yourdfpy (link placements within 1e-12 m)")
    print(
        "geometry at the reference pose equal to the design's (joints, frames and rates "
        f"within {GEOMETRY_TOLERANCE:g} m); sidecar names the actuated, virtual and closure "
        "frames of the design"
    )
    print(
        f"reference pose, {links_label(design, k_link)}: Pinocchio vs {book.method} "
        f"compliance {gap:.2e} "
        "(relative Frobenius norm; tolerance 1e-9)"
    )
    if not gap < 1e-9:
        raise InvalidParameter(
            "model folder",
            str(args.models),
            f"models disagree with the design (relative gap {gap:.2e})",
        )


def _constraining_note(design: Design) -> str:
    """`` (2 constraining)``: how many legs constrain the platform, if any."""
    count = len(getattr(design, "constraining_legs", ())) or int(design.constrained)
    return f" ({count} constraining)" if count else ""


def cmd_fk(args: argparse.Namespace) -> None:
    """Closed-loop forward kinematics of a chain design, an imported model or an arm."""
    design = design_from_args(args)
    pose, residual = route(design).forward_kinematics(args.joints)
    x, y, z, roll, pitch, yaw = pose.xyz_rpy() + 0.0
    parasitic = parasitic_motion(design, pose)
    if args.json:
        document = {
            "mechanism": design.name,
            "joints": list(args.joints),
            "pose": [x, y, z, roll, pitch, yaw],
            "residual": residual,
        }
        if parasitic:
            document["parasitic_motion"] = {
                f"{name}_{'m' if name in 'xyz' else 'rad'}": value
                for name, value in parasitic.items()
            }
        print(json.dumps(document, allow_nan=False))
        return
    print(
        f"{design.name}: platform pose x={x:.6g} y={y:.6g} z={z:.6g} m, roll={math.degrees(roll):.6g} pitch={math.degrees(pitch):.6g} yaw={math.degrees(yaw):.6g} deg"
    )
    if parasitic:
        parts = [
            f"{n} = {v * 1e6 if abs(v) > 1e-12 else 0.0:.4g} {PARASITIC_UNITS[n]}"
            for n, v in parasitic.items()
        ]
        print("parasitic motion from the reference pose: " + ", ".join(parts))
    print(f"closure residual {residual:.3g} (m and rad)")


PARETO_PREFERENCE = (
    "worst_translational_stiffness",
    "workspace_share",
    "worst_rotational_stiffness",
    "worst_tool_deflection",
    "worst_condition",
)
"""The indices a Pareto figure takes by default, the first two of them that vary."""


def _varying_pair(table: dict, indices: list[str]) -> tuple[str, str] | None:
    """The first two indices of :data:`PARETO_PREFERENCE` in the study that vary over its
    evaluated designs (a constant index would collapse the figure to a line)."""
    ok = table["status"] == "ok"
    varying = []
    for name in PARETO_PREFERENCE:
        if name in indices:
            values = np.asarray(table[name], dtype=float)[ok]
            values = values[np.isfinite(values)]
            if values.size and np.ptp(values) > 1e-12 * max(np.abs(values).max(), 1e-300):
                varying.append(name)
    return (varying[0], varying[1]) if len(varying) >= 2 else None


def _study_figures(study, folder: Path, table: dict, base: dict, pareto) -> list[Path]:
    import matplotlib.pyplot as plt

    from ..outputs.study_figures import pareto_figure, sensitivity_figure

    indices = list(study.indices)  # --pareto was checked against them before the sweep
    axes = pareto or _varying_pair(table, indices)
    figures = []
    if axes is None:
        print("no Pareto figure: fewer than two of the study's indices vary over its designs")
    else:
        base_name = Path(study.design).stem
        figures.append(("pareto.png", pareto_figure(table, *axes, base, study.name, base_name)))
    keys = [p.key for p in study.parameters]
    figures.append(("sensitivity.png", sensitivity_figure(table, keys, indices, study.name)))
    paths = []
    for name, figure in figures:
        figure.savefig(folder / name, dpi=110)
        plt.close(figure)
        paths.append(folder / name)
    return paths


def cmd_sweep(args: argparse.Namespace) -> None:
    """Evaluate every design of a study on Dask; write its table and figures."""
    from ..study import evaluate_design, load_study, read_results, run_sweep

    study = load_study(args.study)
    if args.pareto:  # checked before any work
        for name in args.pareto:
            if name not in study.indices:
                raise InvalidParameter(
                    "--pareto", name, f"not an index of the study ({' '.join(study.indices)})"
                )
    result = run_sweep(study, args.out, args.scheduler, args.workers, args.resume, args.force)
    table = read_results(result.table)
    base = evaluate_design(study, -1, study.base_values)
    figures = _study_figures(study, Path(args.out), table, base, args.pareto)
    counts = {
        s: int(np.sum(table["status"] == s)) for s in ("ok", "invalid", "unreachable", "error")
    }
    feasible = int(np.sum(table["feasible"]))
    rate = result.computed / result.seconds if result.seconds > 0 else float("nan")
    print(
        f"{study.name}: {result.designs} designs ({', '.join(f'{n} {s}' for s, n in counts.items())}); "
        f"{feasible} meet the constraints; {result.computed} computed now, "
        f"{rate:.3g} designs/s ({rate * study.resolution**2:.3g} design-poses/s)"
    )
    for path in (result.table, result.csv, *figures):
        print(f"  {path}")


def cmd_optimise(args: argparse.Namespace) -> None:
    """Search a study's ranges for the best design; write it as a design file."""
    from ..study import load_study, run_optimise
    from ..study.cluster import dask_client
    from ..study.optimise import design_text

    study = load_study(args.study)
    out = Path(args.out or f"{study.name}_best.toml")
    if out.exists() and not args.force:  # said before the search, not after it
        raise OutputError(str(out), "exists: --force replaces it")
    with dask_client(args.scheduler, args.workers) as client:
        found = run_optimise(study, client)
    settings = study.optimise
    if found.best is None:
        raise InvalidParameter(
            "study", study.name, f"no feasible design in {found.evaluations} evaluations"
        )
    write_text(out, design_text(study, found.values, found.best), force=True)
    print(
        f"{study.name}: best {settings.objective} = {found.best[settings.objective]:.6g} "
        f"({settings.goal}, {found.evaluations} designs evaluated)"
    )
    for parameter, value in zip(study.parameters, found.values):
        print(f"  {parameter.key} = {value:.6g}")
    print(f"best design written to {out} (pkmkit report {out})")
