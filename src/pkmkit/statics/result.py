"""The results of a stiffness computation, whichever route produced them: one pose
(:class:`StiffnessResult`) or many (:class:`BatchResult`), and the rules that every
output applies to them (which quantity a machine reports, in which axis order, and
when a pose counts as near-singular)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..core.validate import check_flag_limit, check_option, check_point
from ..errors import (
    FreeMotion,
    JointOutOfRange,
    NumericalFailure,
    SingularConfiguration,
    UnreachablePose,
)
from ..spatial.pose import BOOK_AXES, CARTESIAN_AXES, Pose, reorder
from ..spatial.reference_point import compliance_at, stiffness_at

__all__ = [
    "DEFAULT_FLAG_LIMIT",
    "DISPLAY_AXES",
    "FREE_MOTION",
    "NOT_FINITE",
    "OK",
    "OUT_OF_RANGE",
    "QUANTITIES",
    "QUANTITY_UNITS",
    "SINGULAR",
    "STATUS_NAMES",
    "UNREACHABLE",
    "BatchResult",
    "Quantity",
    "StiffnessResult",
    "diagonal_in",
    "near_singular",
    "refusal_status",
    "reported_quantity",
]

Quantity = Literal["stiffness", "compliance"]
QUANTITIES = ("stiffness", "compliance")

DEFAULT_FLAG_LIMIT = 1e3
"""Condition number above which a computed pose is flagged as near-singular."""

OK, UNREACHABLE, SINGULAR, NOT_FINITE, OUT_OF_RANGE, FREE_MOTION = 0, 1, 2, 3, 4, 5
"""Status codes of the batched routes: computed, unreachable, refused as singular (a
leg's joints or its transmission), refused because the result would not be finite,
reached only with a joint outside its range, and refused because the actuated and
constraint wrenches do not hold the platform (a free motion: A, A·J_{n+1} or the legs'
wrenches past the limit, the same limit as every singularity check's)."""
STATUS_NAMES = {
    UNREACHABLE: "unreachable",
    SINGULAR: "singular",
    NOT_FINITE: "not finite",
    OUT_OF_RANGE: "out of range",
    FREE_MOTION: "free motion",
}


def refusal_status(err: SingularConfiguration | UnreachablePose) -> int:
    """The status code of a pose that a single-pose route refused with ``err``:
    :data:`FREE_MOTION`, :data:`SINGULAR`, :data:`OUT_OF_RANGE` or :data:`UNREACHABLE`.

    Args:
        err: The refusal.
    """
    if isinstance(err, FreeMotion):
        return FREE_MOTION
    if isinstance(err, SingularConfiguration):
        return SINGULAR
    return OUT_OF_RANGE if isinstance(err, JointOutOfRange) else UNREACHABLE


def reported_quantity(has_passive_leg: bool) -> Quantity:
    """What a machine's tables and maps show: the stiffness of a 6-dof machine, the
    compliance of a machine with a passive leg (whose rigid stiffness is infinite in
    the directions the leg constrains).

    Args:
        has_passive_leg: Whether a constraining leg sets the mobility.
    """
    return "compliance" if has_passive_leg else "stiffness"


def near_singular(
    condition_A: float | np.ndarray,
    condition_B: float | np.ndarray,
    limit: float = DEFAULT_FLAG_LIMIT,
) -> bool | np.ndarray:
    """True where A (or A·J_{n+1}) or B is closer to singular than ``limit``; the one
    rule of single-pose results, batches and maps (NaN counts as not flagged).

    Args:
        condition_A: The condition number of A (or A·J_{n+1}).
        condition_B: The worst transmission condition.
        limit: The flag limit.
    """
    return (np.nan_to_num(condition_A) > limit) | (np.nan_to_num(condition_B) > limit)


def diagonal_in(matrices: np.ndarray, axes: Sequence[str]) -> np.ndarray:
    """Diagonals (..., 6) of book-order matrices (..., 6, 6), in the order ``axes``.

    Args:
        matrices: A 6×6 matrix or a stack of them, book order.
        axes: The axis order wanted.
    """
    return reorder(np.diagonal(matrices, axis1=-2, axis2=-1), BOOK_AXES, axes)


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


@dataclass(frozen=True, eq=False)
class StiffnessResult:
    """Cartesian stiffness and compliance at the platform centre, in world axes.

    Matrices are stored in the book order ``rx ry rz x y z`` (see :mod:`pkmkit.spatial.pose`);
    use :meth:`stiffness_in` / :meth:`compliance_in` for another order.

    Attributes:
        mechanism: Name of the design.
        method: ``"analytic"`` or ``"pinocchio"``.
        pose: The platform pose.
        task: Its task coordinates (SI), in the design's order.
        k_link: Lumped link stiffness (N·m/rad), or ``None`` for rigid links.
        stiffness: K (6×6), or ``None`` where it is infinite in some direction.
        compliance: C = K⁻¹ (6×6), or ``None`` where it is not defined.
        condition_A: Condition number of the dimensionless A (or of A·J_{n+1}); NaN
            where A is not square and there is no passive leg.
        condition_B: Worst transmission condition (l_i1 l_i2 / b_i1)² over the legs
            (see :mod:`pkmkit.numerics.linalg`).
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

    def __post_init__(self) -> None:
        for name in ("stiffness", "compliance"):
            matrix = getattr(self, name)
            if matrix is not None and not np.all(np.isfinite(matrix)):
                raise NumericalFailure(name, f"not finite at the pose {self.task.tolist()}")

    def near_singular(self, limit: float = 1e3) -> bool:
        """True when A (or A·J_{n+1}) or B is closer to singular than ``limit``.

        Such a result is still computed (up to the refusal limit of the solvers), but a
        map flags it and the CLI warns.
        """
        limit = check_flag_limit("limit", limit)
        return bool(near_singular(self.condition_A, self.condition_B, limit))

    @property
    def quantity(self) -> str:
        """``"stiffness"`` when K is finite, else ``"compliance"`` (rigid n-dof machines)."""
        return "compliance" if self.stiffness is None else "stiffness"

    def matrix_in(self, quantity: Quantity, axes: Sequence[str]) -> np.ndarray | None:
        """K or C (by ``quantity``) with rows and columns in the order ``axes``."""
        check_option("quantity", quantity, QUANTITIES)
        return self.stiffness_in(axes) if quantity == "stiffness" else self.compliance_in(axes)

    def stiffness_in(self, axes: Sequence[str]) -> np.ndarray | None:
        """K with rows and columns in the order ``axes``."""
        return None if self.stiffness is None else reorder(self.stiffness, BOOK_AXES, axes)

    def compliance_in(self, axes: Sequence[str]) -> np.ndarray | None:
        """C with rows and columns in the order ``axes``."""
        return None if self.compliance is None else reorder(self.compliance, BOOK_AXES, axes)

    def about(self, offset) -> tuple[np.ndarray | None, np.ndarray | None]:
        """K and C (book order) about the platform point ``offset`` (m, world axes, from
        the platform centre), e.g. a tool centre point (:mod:`pkmkit.spatial.reference_point`)."""
        offset = check_point("offset", offset)
        compliance = None if self.compliance is None else compliance_at(self.compliance, offset)
        return stiffness_at(self.stiffness, offset), compliance


@dataclass(frozen=True, eq=False)
class BatchResult:
    """Stiffness and compliance of N poses (book order, world axes, platform centre).

    Attributes:
        mechanism: Design name.
        k_link: Link stiffness (N·m/rad), ``None`` for rigid links.
        tasks: The task coordinates, shape (N, m), SI.
        stiffness: Shape (N, 6, 6), NaN where masked; ``None`` where K is infinite
            (rigid links with a passive leg).
        compliance: Shape (N, 6, 6), NaN where masked.
        status: :data:`OK`, :data:`UNREACHABLE`, :data:`SINGULAR`, :data:`NOT_FINITE`,
            :data:`OUT_OF_RANGE` or :data:`FREE_MOTION`, shape (N,).
        condition: Condition number of the dimensionless A or A·J_{n+1} (NaN where
            unreachable), shape (N,).
        condition_B: Worst transmission condition of the legs (NaN where unreachable).
    """

    mechanism: str
    k_link: float | None
    tasks: np.ndarray
    stiffness: np.ndarray | None
    compliance: np.ndarray
    status: np.ndarray
    condition: np.ndarray
    condition_B: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        """Poses that were computed."""
        return self.status == OK

    def flagged(self, limit: float = DEFAULT_FLAG_LIMIT) -> np.ndarray:
        """Computed poses closer to singular than ``limit`` (see :func:`near_singular`)."""
        limit = check_flag_limit("limit", limit)
        return self.valid & near_singular(self.condition, self.condition_B, limit)

    @classmethod
    def joined(cls, parts: Sequence[BatchResult]) -> BatchResult:
        """The results of consecutive chunks of poses as one (at least one part)."""
        if len(parts) == 1:
            return parts[0]

        def field(name: str) -> np.ndarray | None:
            arrays = [getattr(part, name) for part in parts]
            return None if arrays[0] is None else np.concatenate(arrays)

        names = ("tasks", "stiffness", "compliance", "status", "condition", "condition_B")
        return cls(parts[0].mechanism, parts[0].k_link, *(field(n) for n in names))

    def failures(self) -> dict[str, int]:
        """Count of masked poses by reason."""
        return {
            name: int(np.sum(self.status == code))
            for code, name in STATUS_NAMES.items()
            if np.any(self.status == code)
        }
