"""The tool of a machine: its centre point (TCP) and axis, fixed to the platform.

Stiffness, compliance and deflection can be given at the tool point instead of the
platform centre (:mod:`pkmkit.spatial.reference_point`). The default tool sits at the platform
centre, along the platform's z' axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.validate import finite_vector3
from ..errors import InvalidDesign

__all__ = ["Tool"]


@dataclass(frozen=True)
class Tool:
    """The tool centre point and axis in platform axes.

    Attributes:
        point: The tool centre point in the platform frame (m).
        axis: The tool axis in platform axes (unit vector).
    """

    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        point, axis = finite_vector3(self.point), finite_vector3(self.axis)
        if point is None:
            raise InvalidDesign("tool.point", self.point, "must be 3 finite numbers (m)")
        if axis is None or not abs(float(np.linalg.norm(axis)) - 1.0) <= 1e-9:
            raise InvalidDesign("tool.axis", self.axis, "must be a unit vector")
        object.__setattr__(self, "point", tuple(float(v) for v in point))
        object.__setattr__(self, "axis", tuple(float(v) for v in axis))

    @classmethod
    def from_table(cls, table: dict | None) -> Tool:
        """The tool of a checked ``[tool]`` table (absent: the default tool)."""
        if not table:
            return cls()
        return cls(tuple(table["point"]), tuple(table["axis"]))
