"""Stiffness indices an engineer reads, each in its own unit, never from a matrix that
mixes N/m with N·m/rad.

At a point of the platform (its centre, or the tool), from the compliance C about it
(book order, world axes):

* under a pure force f (the moments at the point zero, the platform free to rotate) the
  point moves by C_tt f, C_tt the translational block (m/N): the translational
  stiffness in the direction u is 1 / (uᵀ C_tt u), so the weakest and stiffest are
  1/λ_max and 1/λ_min of C_tt (N/m), along its eigenvectors;
* under a pure moment m (no force at the point) the platform turns by C_rr m: the
  rotational stiffnesses are 1/λ of C_rr (N·m/rad), along its eigenvectors.

Both blocks are those of the same C, so both are exact statements about the machine;
the translational ones depend on the point (they are taken at the tool by default in the
CLI), the rotational ones do not. A direction that a constraining leg holds rigidly has
λ = 0: its stiffness is infinite (reported as ``inf``, JSON ``null``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..numerics.eigen3 import block_eigenvalue_extremes

__all__ = ["StiffnessIndices", "stiffness_indices", "stiffness_indices_batch"]


@dataclass(frozen=True, eq=False)
class StiffnessIndices:
    """The indices of one pose (module docstring).

    Attributes:
        translational: Weakest and stiffest translational stiffness (N/m).
        rotational: Weakest and stiffest rotational stiffness (N·m/rad).
        translational_directions: Unit directions (columns, world), weakest first.
        rotational_directions: Unit axes (columns, world), weakest first.
    """

    translational: tuple[float, float]
    rotational: tuple[float, float]
    translational_directions: np.ndarray
    rotational_directions: np.ndarray


def _stiffnesses(values: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """1/λ, with λ at rounding level (relative to the block) counted as 0 → inf."""
    with np.errstate(divide="ignore"):
        return np.where(values > 1e-12 * scale, 1.0 / np.maximum(values, 1e-300), np.inf)


def stiffness_indices_batch(compliance: np.ndarray) -> dict[str, np.ndarray]:
    """The indices of a stack of compliances (..., 6, 6): arrays ``translational`` and
    ``rotational`` (..., 2), weakest then stiffest; NaN where C is NaN.

    Args:
        compliance: A stack of C (N, 6, 6), book order; NaN rows stay NaN.
    """
    extremes = block_eigenvalue_extremes(compliance)  # (..., block, [λ_min, λ_max])
    lowest, highest = extremes[..., 0], extremes[..., 1]
    scale = np.maximum(np.abs(lowest), np.abs(highest))  # NaN where the block is
    k = np.empty(extremes.shape)
    k[..., 0], k[..., 1] = _stiffnesses(highest, scale), _stiffnesses(lowest, scale)
    k[np.isnan(scale)] = np.nan  # weakest (1/λ_max) first
    return {"rotational": k[..., 0, :], "translational": k[..., 1, :]}


def stiffness_indices(compliance: np.ndarray) -> StiffnessIndices:
    """The indices of one compliance (6×6, book order) about the point of interest.

    Args:
        compliance: C (6×6, book order) at the platform centre.
    """
    C = np.asarray(compliance, dtype=float)
    parts = {}
    for name, block in (("rotational", C[:3, :3]), ("translational", C[3:, 3:])):
        values, vectors = np.linalg.eigh(0.5 * (block + block.T))
        k = _stiffnesses(values[::-1], np.abs(values).max())
        parts[name] = ((float(k[0]), float(k[-1])), vectors[:, ::-1])
    return StiffnessIndices(
        parts["translational"][0],
        parts["rotational"][0],
        parts["translational"][1],
        parts["rotational"][1],
    )
