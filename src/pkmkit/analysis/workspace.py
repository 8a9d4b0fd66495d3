"""The grid of a design's workspace, where maps and studies evaluate it."""

from __future__ import annotations

import numbers

import numpy as np

from ..design.base import Design
from ..errors import InvalidDesign, InvalidParameter
from ..registry import reference_task

__all__ = ["MAX_RESOLUTION", "WorkspaceGrid", "workspace_grid", "workspace_ranges"]

WorkspaceGrid = tuple[
    tuple[str, str], np.ndarray, np.ndarray, dict[str, float], tuple[float, float], np.ndarray
]
"""``(names, u, v, fixed, reference, tasks)`` of :func:`workspace_grid`."""


def workspace_ranges(design: Design) -> dict[str, tuple[float, float]]:
    """The workspace's ranges per task coordinate (m, rad): as given for a parallel
    machine; for a serial arm, whose design cannot know where its end effector is before
    its model is loaded, offsets from the end-effector pose at the ready configuration.

    Args:
        design: Any design.
    """
    ranges = dict(design.workspace.ranges)
    if design.workspace.relative:
        reference = dict(zip(design.task_coordinates, reference_task(design)))
        ranges = {n: (reference[n] + low, reference[n] + high) for n, (low, high) in ranges.items()}
    return ranges


MAX_RESOLUTION = 1001
"""Largest map grid: 1001 points a side (10⁶ poses)."""


def workspace_grid(design: Design, resolution: int) -> WorkspaceGrid:
    """The grid of a design's workspace: ``(names, u, v, fixed, reference, tasks)``.

    ``names`` are the two ranged task coordinates (the first varies along columns),
    ``u`` and ``v`` their ``resolution`` values, ``fixed`` the other coordinates (the
    workspace's, else the reference pose's), ``reference`` the reference pose's values
    of the two, and ``tasks`` (resolution², n) the grid's task coordinates row by row,
    in the design's order (SI).

    Args:
        design: Any design with a workspace of two ranges.
        resolution: Points along each range, 2 … 1001.

    Raises:
        InvalidParameter: for a resolution that is not an integer in 2 … 1001.
        InvalidDesign: for a workspace without exactly two ranges, or naming a
            coordinate the design does not have.
    """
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
