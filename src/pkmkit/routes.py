"""One entry point to every single-pose route: the right one for the design, or the one
asked for.

* ``"analytic"``: the book's closed forms (R-U-S designs);
* ``"pinocchio"``: the URDF leg models in Pinocchio (R-U-S designs);
* ``"screw"``: the product of exponentials and the virtual-joint method (chain designs);
* ``"msa"``: matrix structural analysis, one global assembly (chain designs);
* ``"auto"``: analytic for R-U-S designs, screw for chain designs, Pinocchio for the
  serial arms of example-robot-data.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from .analytic import analytic_stiffness
from .core.validate import check_option
from .design.arm import ArmDesign
from .design.chain import ChainDesign
from .design.imported import ImportedDesign
from .design.machine import MachineDesign, require_design
from .errors import InvalidDesign, InvalidParameter
from .kinematics.platform import PoseInput, platform_pose
from .screw import screw_stiffness
from .statics.result import StiffnessResult

__all__ = [
    "MAX_RESOLUTION",
    "METHODS",
    "Method",
    "reference_task",
    "route_for",
    "stiffness",
    "workspace_grid",
    "workspace_ranges",
]

Method = Literal["auto", "analytic", "pinocchio", "screw", "msa"]
METHODS = ("auto", "analytic", "pinocchio", "screw", "msa")


def route_for(
    design: MachineDesign | ChainDesign | ArmDesign | ImportedDesign, method: Method = "auto"
) -> Literal["analytic", "pinocchio", "screw", "msa"]:
    """The route that evaluates ``design`` when ``method`` is asked for (``"auto"``
    resolved).

    Raises:
        InvalidParameter: for an unknown method, or a route that does not handle the design.
    """
    check_option("method", method, METHODS)
    if isinstance(design, (ImportedDesign, ArmDesign)):
        if method not in ("auto", "pinocchio"):
            family = "imported models" if isinstance(design, ImportedDesign) else "serial arms"
            raise InvalidParameter("method", method, f"{family} run on the pinocchio route")
        return "pinocchio"
    require_design(design, chains=True)
    chain = isinstance(design, ChainDesign)
    if method == "auto":
        return "screw" if chain else "analytic"
    if chain != (method in ("screw", "msa")):
        family = "chain designs" if chain else "R-U-S designs"
        raise InvalidParameter(
            "method",
            method,
            f"{family} run on the {'screw or msa' if chain else 'analytic or pinocchio'} route",
        )
    return method


def stiffness(
    design: MachineDesign | ChainDesign | ArmDesign | ImportedDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    method: Method = "auto",
) -> StiffnessResult:
    """Stiffness and compliance of ``design`` at ``pose`` by the route ``method``.

    Raises:
        InvalidParameter: for a route that does not handle the design (:func:`route_for`),
            and as the routes.
    """
    method = route_for(design, method)
    if isinstance(design, ImportedDesign):
        from .pinocchio import ImportedMachine

        return ImportedMachine(design).stiffness(pose, k_link)
    if isinstance(design, ArmDesign):
        from .pinocchio import SerialArm

        return SerialArm(design).stiffness(pose, k_link)
    if method == "screw":
        return screw_stiffness(design, pose, k_link)
    if method == "msa":
        from .msa import msa_stiffness

        return msa_stiffness(design, pose, k_link)
    if method == "pinocchio":
        from .pinocchio import PinocchioMachine

        return PinocchioMachine(design).stiffness(pose, k_link)
    return analytic_stiffness(design, pose, k_link)


def reference_task(design: MachineDesign | ChainDesign | ArmDesign) -> np.ndarray:
    """The task coordinates of the design's reference pose (SI): for a serial arm, the
    end-effector pose at its neutral configuration."""
    if isinstance(design, ArmDesign):
        from .pinocchio import SerialArm

        return SerialArm(design).reference_pose.xyz_rpy()
    return platform_pose(design)[1]


def workspace_ranges(design: MachineDesign | ChainDesign | ArmDesign) -> dict[str, tuple]:
    """The workspace's ranges per task coordinate (m, rad): as given for a parallel
    machine; for a serial arm, whose design cannot know where its end effector is before
    its model is loaded, offsets from the end-effector pose at the ready configuration."""
    ranges = dict(design.workspace.ranges)
    if isinstance(design, ArmDesign):
        reference = dict(zip(design.task_coordinates, reference_task(design)))
        ranges = {n: (reference[n] + low, reference[n] + high) for n, (low, high) in ranges.items()}
    return ranges


MAX_RESOLUTION = 1001
"""Largest map grid: 1001 points a side (10⁶ poses)."""


def workspace_grid(design: MachineDesign | ChainDesign | ArmDesign, resolution: int):
    """The grid of a design's workspace: ``(names, u, v, fixed, reference, tasks)``.

    ``names`` are the two ranged task coordinates (the first varies along columns),
    ``u`` and ``v`` their ``resolution`` values, ``fixed`` the other coordinates (the
    workspace's, else the reference pose's), ``reference`` the reference pose's values
    of the two, and ``tasks`` (resolution², n) the grid's task coordinates row by row,
    in the design's order (SI).

    Raises:
        InvalidParameter: for a resolution that is not an integer in 2 … 1001.
        InvalidDesign: for a workspace without exactly two ranges, or naming a
            coordinate the design does not have.
    """
    import numbers

    if not isinstance(design, ArmDesign):
        require_design(design, chains=True)
    if isinstance(resolution, bool) or not isinstance(resolution, numbers.Integral):
        raise InvalidParameter("resolution", resolution, "must be an integer")
    if not 2 <= resolution <= MAX_RESOLUTION:
        raise InvalidParameter("resolution", resolution, f"need 2 … {MAX_RESOLUTION} points a side")
    resolution = int(resolution)
    ranges = workspace_ranges(design)
    if len(ranges) != 2:
        raise InvalidDesign("workspace", sorted(ranges), "a map needs exactly two ranges")
    reference = dict(zip(design.task_coordinates, reference_task(design)))
    unknown = (set(ranges) | set(design.workspace.fixed)) - set(design.task_coordinates)
    if unknown:
        raise InvalidDesign(
            f"workspace.{sorted(unknown)[0]}", None, f"not a task coordinate of {design.name}"
        )
    fixed = {
        n: design.workspace.fixed.get(n, reference[n])
        for n in design.task_coordinates
        if n not in ranges
    }
    names = tuple(n for n in design.task_coordinates if n in ranges)
    u, v = (np.linspace(*ranges[n], resolution) for n in names)
    grid = {names[0]: np.tile(u, len(v)), names[1]: np.repeat(v, len(u))}
    tasks = np.stack(
        [
            grid[n] if n in grid else np.full(len(u) * len(v), fixed[n])
            for n in design.task_coordinates
        ],
        axis=1,
    )
    return names, u, v, fixed, tuple(reference[n] for n in names), tasks
