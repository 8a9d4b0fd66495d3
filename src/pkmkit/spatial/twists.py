"""Free motions of a platform: the twist that a set of wrenches leaves undone, and that
twist in words (a rotation about an axis through a point, a translation, a screw).

Twists are [ω; v] (rad/s, m/s per unit of motion) and wrenches [m; f] (N·m, N), world
axes. A wrench does no work on a twist when mᵀω + fᵀv = 0 with both about the same
point; so the free twist of a wrench system W (rows [m; f]) is its null vector. The
singular value decomposition runs on the dimensionless system (moments divided by a
length of the machine), so that the answer does not depend on the units.
"""

from __future__ import annotations

import numpy as np

__all__ = ["describe_twist", "free_twist"]


def free_twist(
    wrenches: np.ndarray,
    point: np.ndarray,
    length: float,
    basis: np.ndarray | None = None,
) -> np.ndarray:
    """The twist on which the wrench rows do least work, [ω; v] with v of the world
    origin, scaled to |[ω L; v]| = 1 (sign: largest component positive).

    Args:
        wrenches: Rows [m; f] about ``point`` (k × 6).
        point: The point (m, world) that the moments and the twists' v refer to.
        length: A length of the machine (m) that makes moments and forces comparable.
        basis: Where the platform's motion is limited to the columns of ``basis``
            (6 × n, twists [ω; v] about ``point``, such as a constraining leg's
            motions), the free twist is sought among them.
    """
    W = np.asarray(wrenches, dtype=float).reshape(-1, 6)
    B = np.eye(6) if basis is None else np.asarray(basis, dtype=float)
    scaled = B.copy()
    scaled[3:] /= length  # [ω; v/L]: W·B u = (W diag(1, L)) (diag(1, 1/L) B) u
    work = W.copy()
    work[:, 3:] *= length
    M = work @ scaled
    columns = np.linalg.norm(scaled, axis=0)
    columns[columns == 0] = 1.0
    rows = np.linalg.norm(M, axis=1)
    rows[rows == 0] = 1.0
    _, _, vt = np.linalg.svd((M / rows[:, None]) / columns, full_matrices=True)
    twist = B @ (vt[-1] / columns)
    twist[3:] -= np.cross(twist[:3], np.asarray(point, dtype=float))  # v of the origin
    size = np.hypot(np.linalg.norm(twist[:3]) * length, np.linalg.norm(twist[3:]))
    twist /= size
    return twist if twist[np.argmax(np.abs(twist))] > 0 else -twist


def describe_twist(twist: np.ndarray, near: np.ndarray | None = None) -> str:
    """A twist [ω; v] (v of the world origin) in words: a rotation about an axis
    through a point (the point of that axis closest to ``near``, m, world, such as the
    platform centre; the origin by default; to 1 µm), a translation along a direction,
    or a screw motion with its pitch (m/rad, shown above 1 µm/rad)."""
    twist = np.asarray(twist, dtype=float)
    omega, v = twist[:3], twist[3:]
    near = np.zeros(3) if near is None else np.asarray(near, dtype=float)
    size = float(np.linalg.norm(omega))
    if size < 1e-9 * max(float(np.linalg.norm(v)), 1e-300):
        return "translation along ({:.2f} {:.2f} {:.2f})".format(*_tidy(v / np.linalg.norm(v), 2))
    axis = omega / size
    point = np.cross(omega, v) / size**2  # on the axis, closest to the origin
    point = point + axis * float(axis @ (near - point))
    pitch = float(omega @ v) / size**2
    text = "rotation about ({:.2f} {:.2f} {:.2f}) through ({:.3g}, {:.3g}, {:.3g})".format(
        *_tidy(axis, 2), *_tidy(point, 6)
    )
    return text if abs(pitch) < 1e-6 else f"{text}, pitch {pitch:.3g} m/rad"


def _tidy(values: np.ndarray, decimals: int) -> np.ndarray:
    """Rounded for print, without negative zeros (a direction to 0.01, a point to 1 µm)."""
    return np.round(values, decimals) + 0.0
