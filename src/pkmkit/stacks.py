"""Linear algebra on stacks of small matrices (shape (..., k, k)), for the batched routes."""

from __future__ import annotations

import numpy as np

__all__ = ["equilibrate", "frobenius_condition", "safe_inverse"]


def frobenius_condition(M: np.ndarray, M_inv: np.ndarray) -> np.ndarray:
    """‖M‖_F ‖M⁻¹‖_F, an upper bound of the 2-norm condition number (at most k times it)."""
    return np.linalg.norm(M, axis=(-2, -1)) * np.linalg.norm(M_inv, axis=(-2, -1))


def equilibrate(M: np.ndarray, columns: bool) -> np.ndarray:
    """Rows (then columns) scaled to unit norm, as condition_number_A (AJ) does."""
    M = M / np.linalg.norm(M, axis=-1, keepdims=True)
    return M / np.linalg.norm(M, axis=-2, keepdims=True) if columns else M


def safe_inverse(M: np.ndarray, ok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverses of the stack M where ``ok`` and M is invertible; the mask of those."""
    inverse = np.full_like(M, np.nan)
    rows = np.flatnonzero(ok)
    if rows.size:
        det = np.linalg.det(M[rows])
        good = rows[np.isfinite(det) & (np.abs(det) > 1e-300)]
        inverse[good] = np.linalg.inv(M[good])
        ok = np.zeros_like(ok)
        ok[good] = True
    return inverse, ok
