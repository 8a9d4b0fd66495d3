"""The parts that both design formats (R-U-S tables and ``[[leg]]`` chains) read alike,
from their checked tables: the reference pose, the workspace, the tool and the platform
mass."""

from __future__ import annotations

import math
from typing import Any

from ..spatial.pose import Pose
from .inertia import PlatformMass
from .tool import Tool
from .workspace import Workspace

__all__ = ["COMMON_TABLES", "common_parts", "mode_damping"]


def _damping(table: dict | None) -> tuple[float, tuple[float, ...]] | None:
    """(ratio, ratios of the lowest modes) of a ``[damping]`` table, or None."""
    if table is None:
        return None
    return float(table["ratio"]), tuple(float(v) for v in table["modes"] or ())


def mode_damping(design: Any, count: int, default: float = 0.02) -> list[float]:
    """ζ of each of ``count`` modes, lowest first: the design's ``[damping]`` (its
    ``modes``, then its ``ratio``), else ``default``.

    Args:
        design: Any design.
        count: How many modes.
        default: ζ without a ``[damping]`` table.
    """
    table = getattr(design, "damping", None)
    if table is None:
        return [default] * count
    ratio, lowest = table
    return [lowest[k] if k < len(lowest) else ratio for k in range(count)]


COMMON_TABLES = ("reference_pose", "workspace", "tool", "platform_mass", "damping")
"""The tables of both formats that :func:`common_parts` reads."""


def common_parts(tables: dict[str, Any]) -> dict[str, Any]:
    """The keyword arguments of a design's reference pose, workspace, tool and platform
    mass, from its checked tables (lengths in m, the pose's angles in degrees).

    Args:
        tables: The checked tables of a design file (:meth:`Checker.tables`).
    """
    pose = tables["reference_pose"]
    region = tables.get("workspace", {})
    return {
        "reference_pose": Pose.from_xyz_rpy(*pose["position"], *map(math.radians, pose["rpy_deg"])),
        "workspace": Workspace(
            ranges={k: tuple(v) for k, v in region.items() if isinstance(v, list)},
            fixed={k: v for k, v in region.items() if not isinstance(v, list)},
        ),
        "tool": Tool.from_table(tables.get("tool")),
        "platform_mass": PlatformMass.from_table(tables.get("platform_mass")),
        "damping": _damping(tables.get("damping")),
    }
