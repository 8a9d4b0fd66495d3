"""Stiffness maps over a grid of task coordinates (the setting of Fig. 6.4).

A map evaluates the analytic model (batched route, :mod:`pkmkit.batch`) at every point
of a 2-D grid of two task coordinates, the others held fixed. It keeps the six diagonal terms and the six
eigenvalues of the stiffness matrix, or of the compliance matrix where the stiffness is
infinite (rigid links with a passive leg). Points that the machine cannot reach, or
where it is singular, are gaps (NaN, with ``valid`` False), never zeros; points whose
condition number exceeds ``flag_limit`` are kept but flagged.

Maps are data; :mod:`pkmkit.outputs.figures` draws them and :func:`save_map` writes them.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..analysis.deflection import machine_size, tool_deflections
from ..analysis.indices import stiffness_indices_batch
from ..analysis.parasitic import parasitic_batch, parasitic_names
from ..analysis.workspace import workspace_grid
from ..core.validate import check_flag_limit
from ..design.base import links_label
from ..design.rus import RusDesign
from ..registry import iter_batches, route
from ..spatial.task_space import TASK_UNITS
from ..statics.result import (
    DEFAULT_FLAG_LIMIT,
    DISPLAY_AXES,
    QUANTITY_UNITS,
    STATUS_NAMES,
    diagonal_in,
    reported_quantity,
)

__all__ = [
    "DEFAULT_FLAG_LIMIT",
    "WorkspaceMap",
    "compute_map",
    "map_values",
    "save_map",
]


@dataclass(frozen=True, eq=False)
class WorkspaceMap:
    """Diagonal terms and eigenvalues of K (or C) on a grid of task coordinates.

    Attributes:
        mechanism: Design name.
        quantity: ``"stiffness"`` or ``"compliance"``.
        k_link: Link stiffness (N·m/rad) or ``None`` for rigid links.
        grid_names: The two task coordinates of the grid (first varies along columns).
        u, v: Their values (SI), shapes (nu,) and (nv,).
        fixed: The other task coordinates (SI).
        axes: Order of the six diagonal terms.
        diagonal: Shape (nv, nu, 6); NaN at gaps.
        eigenvalues: Shape (nv, nu, 6), ascending; NaN at gaps.
        condition: Frobenius condition number of the dimensionless A (or A·J_{n+1}),
            shape (nv, nu); NaN where unreachable.
        valid: Shape (nv, nu): the model was evaluated there.
        flagged: Shape (nv, nu): valid, but closer to singular than ``flag_limit``.
        gaps: Why points are gaps: ``"unreachable"`` or ``"singular"`` → count.
        status: Shape (nv, nu): :data:`pkmkit.statics.result.STATUS_NAMES` code of each point.
        translational, rotational: Shape (nv, nu, 2): weakest and stiffest
            translational (N/m) and rotational (N·m/rad) stiffness at the platform
            centre (:mod:`pkmkit.analysis.indices`); ``inf`` where held rigidly, NaN at gaps.
        reference: The reference pose's values of the two grid coordinates (SI).
        dependent: Pose coordinates that are not task coordinates (set by the passive
            leg), for titles.
        flag_limit: The condition number above which points are flagged.
        tool_deflection_um: For each load of :func:`compute_map`, |tool displacement|
            (µm) under it, shape (nv, nu); NaN at gaps.
        tool_nonlinearity: For each load, the larger of the platform's rotation (rad)
            and the tool's displacement per metre of machine
            (:func:`pkmkit.analysis.deflection.machine_size`) under it: above
            :data:`pkmkit.analysis.deflection.LINEAR_LIMIT` the linear model does not hold.
        links: How the links are treated (:func:`pkmkit.design.base.links_label`).
        parasitic: For a machine of lower mobility, each parasitic motion from the
            reference pose (m or rad; :mod:`pkmkit.analysis.parasitic`), shape (nv, nu);
            NaN at gaps.
    """

    mechanism: str
    quantity: str
    k_link: float | None
    grid_names: tuple[str, str]
    u: np.ndarray
    v: np.ndarray
    fixed: dict[str, float]
    axes: tuple[str, ...]
    diagonal: np.ndarray
    eigenvalues: np.ndarray
    condition: np.ndarray
    valid: np.ndarray
    flagged: np.ndarray
    gaps: dict[str, int] = field(default_factory=dict)
    status: np.ndarray | None = None
    translational: np.ndarray | None = None
    rotational: np.ndarray | None = None
    reference: tuple[float, float] | None = None
    dependent: tuple[str, ...] = ()
    flag_limit: float = DEFAULT_FLAG_LIMIT
    tool_deflection_um: dict[str, np.ndarray] = field(default_factory=dict)
    tool_nonlinearity: dict[str, np.ndarray] = field(default_factory=dict)
    parasitic: dict[str, np.ndarray] = field(default_factory=dict)
    links: str = ""

    def task_at(self, row: int, column: int, design: RusDesign) -> np.ndarray:
        """Task coordinates of grid point (row, column), in the design's order."""
        values = dict(self.fixed)
        values[self.grid_names[0]] = self.u[column]
        values[self.grid_names[1]] = self.v[row]
        return np.array([values[n] for n in design.task_coordinates])


def map_values(
    design: RusDesign,
    tasks: np.ndarray,
    k_link: float | None = None,
    eigenvalues: bool = True,
    flag_limit: float = DEFAULT_FLAG_LIMIT,
    chunk_size: int = 16384,
    show_progress: bool = True,
    loads: Mapping[str, Sequence[float] | None] | None = None,
) -> dict[str, np.ndarray]:
    """Diagonal terms (display order) and eigenvalues of K or C at every task row.

    Streams :func:`~pkmkit.registry.iter_batches` chunk by chunk and keeps only the
    reductions, so that memory grows with N·12 numbers, not with N 6×6 matrices.
    Returns arrays ``diagonal`` and ``eigenvalues`` (N, 6; NaN at gaps), the weakest and
    stiffest ``translational`` (N/m) and ``rotational`` (N·m/rad) stiffness at the
    platform centre (N, 2; :mod:`pkmkit.analysis.indices`), ``condition``,
    ``status`` and ``flagged`` (N,), and the ``quantity`` and ``axes`` used. For each
    named wrench of ``loads`` (``fx fy fz mx my mz`` at the tool, N and N·m, world axes;
    None: the platform's weight), ``deflection:NAME`` (|tool displacement|, µm) and
    ``nonlinearity:NAME`` (N,), by :func:`pkmkit.analysis.deflection.tool_deflections` chunk by
    chunk.

    Args:
        design: Any design.
        tasks: Task-coordinate rows (N, dof), SI.
        k_link: Lumped link stiffness (N·m/rad), or None.
        eigenvalues: Also the eigenvalues of K or C.
        flag_limit: Condition number above which a point is flagged, in (1, 1e12].
        chunk_size: Poses per chunk.
        show_progress: Show a progress bar on stderr.
        loads: Named wrenches at the tool (N, N·m), None for the platform's weight.
    """
    flag_limit = check_flag_limit("flag_limit", flag_limit)
    loads = dict(loads or {})
    quantity = reported_quantity(design.constrained)
    axes = DISPLAY_AXES[quantity]
    N = len(tasks)
    out = {
        "diagonal": np.full((N, 6), np.nan),
        # not asked for: one NaN seen N × 6 times (read-only), not 48 MB of them at 10⁶
        "eigenvalues": np.full((N, 6), np.nan)
        if eigenvalues
        else np.broadcast_to(np.full((1, 6), np.nan), (N, 6)),
        "translational": np.full((N, 2), np.nan),
        "rotational": np.full((N, 2), np.nan),
        "condition": np.full(N, np.nan),
        "status": np.zeros(N, np.int8),
        "flagged": np.zeros(N, bool),
    }
    for name in loads:
        out[f"deflection:{name}"], out[f"nonlinearity:{name}"] = (
            np.full(N, np.nan),
            np.full(N, np.nan),
        )
    size = machine_size(design) if loads else 1.0
    for name in parasitic_names(design):
        out[f"parasitic:{name}"] = np.full(N, np.nan)
    start = 0
    for part in iter_batches(  # each chunk reduced before the next: one set of arrays
        design, tasks, k_link, chunk_size=chunk_size, show_progress=show_progress, reuse=True
    ):
        rows = slice(start, start + len(part.tasks))
        matrices = part.stiffness if quantity == "stiffness" else part.compliance
        out["diagonal"][rows] = diagonal_in(matrices, axes)
        if eigenvalues and part.valid.any():
            values = np.full((len(part.tasks), 6), np.nan)
            values[part.valid] = np.linalg.eigvalsh(matrices[part.valid])
            out["eigenvalues"][rows] = values
        indices = stiffness_indices_batch(part.compliance)
        out["translational"][rows] = indices["translational"]
        out["rotational"][rows] = indices["rotational"]
        out["condition"][rows] = part.condition
        out["status"][rows] = part.status
        out["flagged"][rows] = part.flagged(flag_limit)
        for name, wrench in loads.items():
            translations, rotations = tool_deflections(design, part, wrench)
            moved = np.linalg.norm(translations, axis=1)
            out[f"deflection:{name}"][rows] = moved * 1e6
            out[f"nonlinearity:{name}"][rows] = np.maximum(
                np.linalg.norm(rotations, axis=1), moved / size
            )
        if parasitic_names(design):
            positions, rotations, _ = route(design).complete_poses(part.tasks)
            for name, value in parasitic_batch(design, positions, rotations).items():
                out[f"parasitic:{name}"][rows] = np.where(part.valid, value, np.nan)
        start += len(part.tasks)
    out["quantity"], out["axes"] = quantity, axes
    return out


def compute_map(
    design: RusDesign,
    k_link: float | None = None,
    resolution: int = 31,
    flag_limit: float = DEFAULT_FLAG_LIMIT,
    show_progress: bool = True,
    eigenvalues: bool = False,
    loads: Mapping[str, Sequence[float] | None] | None = None,
) -> WorkspaceMap:
    """Evaluate the model over the design's workspace grid by the batched route (with
    ``eigenvalues``, also those of K or C, which mix units: NaN otherwise), and the
    tool's deflection under each named wrench of ``loads`` (:func:`map_values`).

    Args:
        design: Any design with a workspace of two ranges.
        k_link: Lumped link stiffness (N·m/rad), or None.
        resolution: Grid points a side.
        flag_limit: Condition number above which a point is flagged, in (1, 1e12].
        show_progress: Show a progress bar on stderr.
        eigenvalues: Also the eigenvalues of K or C (mixed units).
        loads: Named wrenches at the tool (N, N·m), None for the platform's weight.
    """
    names, u, v, fixed, reference, tasks = workspace_grid(design, resolution)
    values = map_values(
        design,
        tasks,
        k_link,
        eigenvalues,
        flag_limit=flag_limit,
        show_progress=show_progress,
        loads=loads,
    )
    shape = (len(v), len(u))
    status = values["status"].reshape(shape)
    gaps = {
        name: int(np.sum(status == code))
        for code, name in STATUS_NAMES.items()
        if np.any(status == code)
    }
    return WorkspaceMap(
        design.name,
        values["quantity"],
        k_link,
        names,
        u,
        v,
        fixed,
        values["axes"],
        values["diagonal"].reshape(*shape, 6),
        values["eigenvalues"].reshape(*shape, 6),
        values["condition"].reshape(shape),
        status == 0,
        values["flagged"].reshape(shape),
        gaps,
        status,
        values["translational"].reshape(*shape, 2),
        values["rotational"].reshape(*shape, 2),
        reference,
        parasitic_names(design),
        flag_limit,
        {name: values[f"deflection:{name}"].reshape(shape) for name in loads or {}},
        {name: values[f"nonlinearity:{name}"].reshape(shape) for name in loads or {}},
        {name: values[f"parasitic:{name}"].reshape(shape) for name in parasitic_names(design)},
        links_label(design, k_link),
    )


def save_map(workspace_map: WorkspaceMap, stem: str | Path) -> list[Path]:
    """Write ``<stem>.npz`` (arrays and metadata) and ``<stem>.csv`` (one row a point).

    Args:
        workspace_map: A computed map.
        stem: The path of the files without their suffixes.
    """
    m = workspace_map
    stem = Path(stem)
    units = QUANTITY_UNITS[m.quantity]
    meta = {
        "mechanism": m.mechanism,
        "quantity": m.quantity,
        "k_link": m.k_link,
        "grid": list(m.grid_names),
        "grid_units": [TASK_UNITS[n] for n in m.grid_names],
        "fixed": m.fixed,
        "axes": list(m.axes),
        "units": [units[a] for a in m.axes],
        "gaps": m.gaps,
    }
    npz = stem.with_suffix(".npz")
    np.savez_compressed(
        npz,
        u=m.u,
        v=m.v,
        diagonal=m.diagonal,
        eigenvalues=m.eigenvalues,
        condition=m.condition,
        valid=m.valid,
        flagged=m.flagged,
        status=m.status,
        translational=m.translational,
        rotational=m.rotational,
        metadata=json.dumps(meta),
    )
    csv = stem.with_suffix(".csv")
    header = [
        f"{m.grid_names[0]} ({TASK_UNITS[m.grid_names[0]]})",
        f"{m.grid_names[1]} ({TASK_UNITS[m.grid_names[1]]})",
        "valid",
        "flagged",
        "condition",
    ]
    letter = "K" if m.quantity == "stiffness" else "C"
    header += [f"{letter}_{a} ({units[a]})" for a in m.axes]
    header += [
        "weakest translational stiffness (N/m)",
        "stiffest translational stiffness (N/m)",
        "weakest rotational stiffness (N·m/rad)",
        "stiffest rotational stiffness (N·m/rad)",
    ]
    lines = [",".join(header)]
    for row in range(len(m.v)):
        for column in range(len(m.u)):
            values = [
                m.u[column],
                m.v[row],
                int(m.valid[row, column]),
                int(m.flagged[row, column]),
                m.condition[row, column],
                *m.diagonal[row, column],
                *m.translational[row, column],
                *m.rotational[row, column],
            ]
            lines.append(
                ",".join(
                    "" if isinstance(x, float) and np.isnan(x) else f"{x:.10g}" for x in values
                )
            )
    csv.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [npz, csv]
