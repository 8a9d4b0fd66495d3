"""The result of a stiffness computation, whichever route produced it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .pose import BOOK_AXES, CARTESIAN_AXES, Pose, reorder

__all__ = ["DISPLAY_AXES", "QUANTITY_UNITS", "StiffnessResult"]

DISPLAY_AXES = {"stiffness": CARTESIAN_AXES, "compliance": BOOK_AXES}
"""Axis order in which each quantity is shown: Table 6.1 for stiffness, Tables 6.2–6.4
for compliance."""

QUANTITY_UNITS = {
    "stiffness": {
        "x": "N/m",
        "y": "N/m",
        "z": "N/m",
        "rx": "N·m/rad",
        "ry": "N·m/rad",
        "rz": "N·m/rad",
    },
    "compliance": {
        "x": "m/N",
        "y": "m/N",
        "z": "m/N",
        "rx": "rad/(N·m)",
        "ry": "rad/(N·m)",
        "rz": "rad/(N·m)",
    },
}
"""Units of the diagonal terms of K and C, by axis."""


@dataclass(frozen=True)
class StiffnessResult:
    """Cartesian stiffness and compliance at the platform centre, in world axes.

    Matrices are stored in the book order ``rx ry rz x y z`` (see :mod:`pkmkit.pose`);
    use :meth:`stiffness_in` / :meth:`compliance_in` for another order.

    Attributes:
        mechanism: Name of the design.
        method: ``"analytic"`` or ``"pinocchio"``.
        pose: The platform pose.
        task: Its task coordinates (SI), in the design's order.
        k_link: Lumped link stiffness (N·m/rad), or ``None`` for rigid links.
        stiffness: K (6×6), or ``None`` where it is infinite in some direction.
        compliance: C = K⁻¹ (6×6), or ``None`` where it is not defined.
        condition_A: Dimensionless condition number of A (or of A·J_{n+1}).
        condition_B: Condition number of the normalised B.
    """

    mechanism: str
    method: str
    pose: Pose
    task: np.ndarray
    k_link: float | None
    stiffness: np.ndarray | None
    compliance: np.ndarray | None
    condition_A: float
    condition_B: float

    def near_singular(self, limit: float = 1e3) -> bool:
        """True when A (or A·J_{n+1}) or B is closer to singular than ``limit``.

        Such a result is still computed (up to the refusal limit of the solvers), but a
        map flags it and the CLI warns.
        """
        return bool(self.condition_A > limit or self.condition_B > limit)

    @property
    def quantity(self) -> str:
        """``"stiffness"`` when K is finite, else ``"compliance"`` (rigid n-dof machines)."""
        return "compliance" if self.stiffness is None else "stiffness"

    def matrix_in(self, quantity: str, axes: Sequence[str]) -> np.ndarray | None:
        """K or C (by ``quantity``) with rows and columns in the order ``axes``."""
        return self.stiffness_in(axes) if quantity == "stiffness" else self.compliance_in(axes)

    def stiffness_in(self, axes: Sequence[str]) -> np.ndarray | None:
        """K with rows and columns in the order ``axes``."""
        return None if self.stiffness is None else reorder(self.stiffness, BOOK_AXES, axes)

    def compliance_in(self, axes: Sequence[str]) -> np.ndarray | None:
        """C with rows and columns in the order ``axes``."""
        return None if self.compliance is None else reorder(self.compliance, BOOK_AXES, axes)
