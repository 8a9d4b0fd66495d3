"""How far the tool moves under a cutting wrench: the small displacement of the platform at
the tool centre point (or at the platform centre) from the compliance there.

A wrench ``fx fy fz mx my mz`` (N, N·m, world axes) applied at the point P (the tool
point or the platform centre) moves the platform by the twist C_P w, with C_P the
compliance about P (:mod:`pkmkit.spatial.reference_point`): a translation of P (m) and a small
rotation (rad, a rotation vector).

This is the linear model about the unloaded pose. It holds while the displacement is
small against the machine: :data:`LINEAR_LIMIT` bounds the rotation (rad) and the
translation over the machine's size (the distance of the platform centre from the base
origin at the reference pose). Beyond it the result is flagged ``linear = False``, and
for chain designs :func:`with_equilibrium` replaces it by the loaded equilibrium
(:mod:`pkmkit.analysis.loaded`), with the geometric stiffness of the joint loads.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from ..core.validate import check_option
from ..design.base import Design
from ..design.inertia import GRAVITY, platform_mass_of
from ..errors import InvalidParameter
from ..registry import Method, route, stiffness
from ..spatial.pose import (
    BOOK_AXES,
    CARTESIAN_AXES,
    Pose,
    PoseInput,
    reorder,
    rotation_log,
    rotation_rpy,
    rpy_from_rotation,
)
from ..statics.result import BatchResult, StiffnessResult
from .loaded import EQUILIBRIUM_KINDS, LoadedEquilibrium, loaded_equilibrium

__all__ = [
    "AT_POINTS",
    "LINEAR_LIMIT",
    "At",
    "Deflection",
    "deflection",
    "deflection_of",
    "self_weight",
    "tool_deflections",
    "weight_at_tool",
    "with_equilibrium",
]

At = Literal["tool", "platform"]
AT_POINTS = ("tool", "platform")

LINEAR_LIMIT = 1e-3
"""Largest rotation (rad), and translation per metre of machine, for which the linear
model is reported as holding (its relative error is of the order of these numbers)."""


@dataclass(frozen=True, eq=False)
class Deflection:
    """The small displacement of the platform under a wrench.

    Attributes:
        mechanism: Design name.
        pose: The unloaded platform pose.
        task: Its task coordinates (SI).
        wrench: ``fx fy fz mx my mz`` (N, N·m), world axes, applied at ``point``.
        at: ``"tool"`` or ``"platform"``: where the wrench acts and the motion is taken.
        point: That point, world frame (m).
        translation: Its displacement (m), world axes.
        rotation: The platform's small rotation (rad), a rotation vector in world axes.
        linear: Whether the linear model's displacement is within :data:`LINEAR_LIMIT`.
        nonlinearity: max(|rotation|, |translation| / size) of the linear model.
        equilibrium: The loaded equilibrium whose displacement is reported, where the
            linear model does not hold (chain designs), else None.
    """

    mechanism: str
    pose: Pose
    task: np.ndarray
    wrench: np.ndarray
    at: str
    point: np.ndarray
    translation: np.ndarray
    rotation: np.ndarray
    linear: bool
    nonlinearity: float
    equilibrium: LoadedEquilibrium | None = None


def with_equilibrium(
    moved: Deflection, design: Design, k_link: float | None, tool: Sequence[float] | np.ndarray
) -> Deflection:
    """``moved`` itself where the linear model holds or the design is not a chain
    design; otherwise the displacement of the same point at the loaded equilibrium.

    Args:
        moved: The linear deflection.
        design: Its design.
        k_link: Lumped link stiffness (N·m/rad), or None.
        tool: The tool centre point in the platform frame (m).

    Raises:
        UnreachablePose: where the machine has no equilibrium under the load.
    """
    if moved.linear or design.kind not in EQUILIBRIUM_KINDS:
        return moved
    local = np.asarray(tool if moved.at == "tool" else (0.0, 0.0, 0.0), dtype=float)
    found = loaded_equilibrium(design, moved.pose, moved.wrench, k_link, local)
    before, after = found.unloaded, found.pose
    translation = (after.position + after.rotation @ local) - (
        before.position + before.rotation @ local
    )
    rotation = rotation_log(after.rotation @ before.rotation.T)
    return replace(moved, translation=translation, rotation=rotation, equilibrium=found)


def deflection_of(
    result: StiffnessResult,
    wrench: Sequence[float] | np.ndarray,
    tool_point: Sequence[float] | np.ndarray,
    size: float,
    at: At = "tool",
) -> Deflection:
    """The deflection under ``wrench`` (N, N·m, ``fx fy fz mx my mz``, world axes, at the
    point ``at``) from a stiffness result at the platform centre.

    ``tool_point`` is the tool centre point in the platform frame (m); ``size`` the
    machine's size (m) against which translations are judged.

    Args:
        result: A stiffness result at the platform centre.
        wrench: ``fx fy fz mx my mz`` (N, N·m, world axes) at the point ``at``.
        tool_point: The tool centre point in the platform frame (m).
        size: The machine's size (m), against which translations are judged.
        at: ``"tool"`` or ``"platform"``.

    Raises:
        InvalidParameter: for a wrench that is not six finite numbers, an unknown ``at``,
            or a result without a compliance.
    """
    check_option("at", at, AT_POINTS)
    try:
        wrench = np.asarray(wrench, dtype=float).ravel()
    except (TypeError, ValueError) as err:
        raise InvalidParameter("wrench", wrench, "must be 6 numbers") from err
    if wrench.shape != (6,) or not np.all(np.isfinite(wrench)):
        raise InvalidParameter("wrench", wrench.tolist(), "need fx fy fz mx my mz, finite")
    if result.compliance is None:
        raise InvalidParameter("wrench", wrench.tolist(), f"'{result.mechanism}' has no compliance")
    pose = result.pose
    offset = pose.rotation @ np.asarray(tool_point, dtype=float) if at == "tool" else np.zeros(3)
    _, compliance = result.about(offset)
    motion = compliance @ reorder(wrench, CARTESIAN_AXES, BOOK_AXES)
    rotation, translation = motion[:3], motion[3:]
    nonlinearity = max(
        float(np.linalg.norm(rotation)), float(np.linalg.norm(translation)) / max(size, 1e-3)
    )
    return Deflection(
        result.mechanism,
        pose,
        result.task,
        wrench,
        at,
        pose.position + offset,
        translation,
        rotation,
        nonlinearity <= LINEAR_LIMIT,
        nonlinearity,
    )


def deflection(
    design: Design,
    pose: PoseInput = None,
    wrench: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    at: At = "tool",
    k_link: float | None = None,
    method: Method = "auto",
) -> Deflection:
    """The deflection of ``design`` at ``pose`` under ``wrench`` (see
    :func:`deflection_of`), its stiffness by the route ``method``; beyond the linear
    model, that of the loaded equilibrium for chain designs (:func:`with_equilibrium`).

    Args:
        design: Any design with task coordinates.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        wrench: ``fx fy fz mx my mz`` (N, N·m, world axes) at the point ``at``.
        at: ``"tool"`` (the tool centre point) or ``"platform"`` (its centre).
        k_link: Lumped link stiffness (N·m/rad), or None for rigid links.
        method: The route (:func:`pkmkit.route`).
    """
    check_option("at", at, AT_POINTS)
    result = stiffness(design, pose, k_link=k_link, method=method)
    tool = tool_point(design)
    moved = deflection_of(result, wrench, tool, machine_size(design, result), at)
    return with_equilibrium(moved, design, k_link, tool)


def tool_point(design) -> tuple[float, float, float]:
    """The design's tool centre point in the platform frame (m): its ``[tool]`` point, or
    the platform centre (end effector) of designs without one."""
    tool = getattr(design, "tool", None)
    return (0.0, 0.0, 0.0) if tool is None else tool.point


def machine_size(design, result: StiffnessResult | None = None) -> float:
    """The length (m) against which deflections are judged: the distance of the platform
    centre from the base origin at the reference pose (or at the result's pose for
    designs without a reference pose), at least 1 mm."""
    reference = getattr(design, "reference_pose", None)
    position = reference.position if reference is not None else None
    if position is None and result is not None:
        position = result.pose.position
    return max(float(np.linalg.norm(position)) if position is not None else 0.0, 1e-3)


def self_weight(
    design: Design, pose: PoseInput = None, k_link: float | None = None, method: Method = "auto"
) -> Deflection:
    """The tool's deflection under the weight of the platform (``[platform_mass]``): its
    weight moved to the tool point as a wrench there.

    Args:
        design: A design with a ``[platform_mass]``.
        pose: As :func:`deflection`.
        k_link: Lumped link stiffness (N·m/rad), or None.
        method: The route (:func:`pkmkit.route`).

    Raises:
        InvalidDesign: for a design without ``[platform_mass]``.
    """
    result = stiffness(design, pose, k_link=k_link, method=method)
    tool = tool_point(design)
    weight = weight_at_tool(design, result.pose)
    moved = deflection_of(result, weight, tool, machine_size(design, result), "tool")
    return with_equilibrium(moved, design, k_link, tool)


def weight_at_tool(design: Design, pose: Pose) -> np.ndarray:
    """The platform's weight as ``fx fy fz mx my mz`` (N, N·m) about the tool point.

    Args:
        design: A design with a ``[platform_mass]``.
        pose: As :func:`deflection`.

    Raises:
        InvalidDesign: for a design without ``[platform_mass]``.
    """
    at_tool = pose.position + pose.rotation @ np.asarray(tool_point(design))
    return platform_mass_of(design).weight_at(pose, at_tool)


def tool_deflections(
    design: Design,
    batch: BatchResult,
    wrench: Sequence[float] | np.ndarray | None = None,
    at: At = "tool",
) -> tuple[np.ndarray, np.ndarray]:
    """Translations (N, 3; m) of the tool point (or the platform centre) and rotations
    (N, 3; rad) over a batch, under a constant ``wrench`` (``fx fy fz mx my mz`` at that
    point, world axes) or, for None, the platform's weight; NaN where the batch has
    none. The linear model, as :func:`deflection_of`, pose by pose.

    Args:
        design: The design of ``batch``.
        batch: A batched result of that design.
        wrench: ``fx fy fz mx my mz`` at the point ``at`` (N, N·m), or None for the platform's
            weight.
        at: ``"tool"`` or ``"platform"``.
    """
    check_option("at", at, AT_POINTS)
    full = _xyz_rpy(design, batch.tasks)
    rotations = rotation_rpy(full[:, 3], full[:, 4], full[:, 5]).reshape(-1, 3, 3)
    local = np.asarray(tool_point(design) if at == "tool" else (0.0, 0.0, 0.0), dtype=float)
    offsets = rotations @ local
    if wrench is None:  # m g along -z at the centre of mass, about the point
        mass = platform_mass_of(design)
        force = np.array([0.0, 0.0, -mass.mass * GRAVITY])
        arms = rotations @ np.asarray(mass.centre, dtype=float) - offsets
        loads = np.concatenate([np.broadcast_to(force, arms.shape), np.cross(arms, force)], axis=1)
    else:
        loads = np.broadcast_to(np.asarray(wrench, dtype=float), (len(full), 6))
    book = np.concatenate([loads[:, 3:], loads[:, :3]], axis=1)  # [m; f] at the point
    at_centre = book.copy()
    at_centre[:, :3] += np.cross(offsets, book[:, 3:])
    twist = np.einsum("nij,nj->ni", batch.compliance, at_centre)
    rotation = twist[:, :3]
    return twist[:, 3:] + np.cross(rotation, offsets), rotation


def _xyz_rpy(design, tasks: np.ndarray) -> np.ndarray:
    """Full poses (N, 6) of task rows: the rows themselves for 6-dof designs; for the
    others, completed by the constraining (passive) leg's batched Newton, which sets the
    platform pose; NaN where it cannot reach the row."""
    tasks = np.asarray(tasks, dtype=float)
    if tasks.shape[1] == 6:
        return tasks
    with np.errstate(invalid="ignore"):
        positions, rotations, reached = route(design).complete_poses(tasks)
    full = np.concatenate([positions, rpy_from_rotation(rotations)], axis=1)
    full[~reached] = np.nan
    return full
