"""A block's poses for the lane loops, written once as plain Python for
:mod:`pkmkit.batch.tracing`: the rotation Rz(yaw) Ry(pitch) Rx(roll) of each task row,
with sines and cosines by a polynomial that LLVM vectorises (libm's are calls, one
pose at a time, and took a tenth of the kernel's time).

:func:`sin_cos` reduces the angle by multiples of π/2, in three parts (Cody and Waite:
the first two of 33 bits, so that n times them is exact for |n| < 2²⁰), and sums the
Taylor series of sine and cosine on |r| ≤ π/4 to r¹⁷ and r¹⁸, whose next terms are
below 10⁻¹⁹. Measured against libm, it is within 2 units in the last place
(``tests/test_lanes.py``). Above :data:`LARGE_ANGLE` the reduction loses bits: such a
row is computed again with libm (:func:`pkmkit.batch.closed_lanes.fill_block`).
"""

from __future__ import annotations

import math
from typing import Any

from .tracing import where

__all__ = ["LARGE_ANGLE", "pose_rows", "sin_cos"]

LARGE_ANGLE = 2.0**19
"""|angle| (rad) above which the polynomial's reduction is not exact."""

_HALF_PI = (
    float.fromhex("0x1.921fb54400000p+0"),
    float.fromhex("0x1.0b4611a600000p-34"),
    float.fromhex("0x1.3198a2e037073p-69"),
)
_ROUND = 1.5 * 2.0**52  # x + _ROUND - _ROUND rounds x to an integer (|x| < 2⁵¹)
_SIN = [(-1.0) ** k / math.factorial(2 * k + 1) for k in range(1, 9)]  # r³ … r¹⁷
_COS = [(-1.0) ** k / math.factorial(2 * k) for k in range(1, 10)]  # r² … r¹⁸


def _horner(z: Any, coefficients: list[float]) -> Any:
    total: Any = coefficients[-1]
    for c in reversed(coefficients[:-1]):
        total = c + z * total
    return total


def sin_cos(x: Any) -> tuple[Any, Any]:
    """(sin x, cos x) for |x| < :data:`LARGE_ANGLE`, without a branch."""
    n = (x * (2.0 / math.pi) + _ROUND) - _ROUND
    r = ((x - n * _HALF_PI[0]) - n * _HALF_PI[1]) - n * _HALF_PI[2]
    z = r * r
    s = r + r * (z * _horner(z, _SIN))
    c = 1.0 + z * _horner(z, _COS)
    quarter = ((n * 0.25 - 0.375) + _ROUND) - _ROUND  # ⌊n / 4⌋, n a whole number
    q = n - 4.0 * quarter
    one, two, three = q == 1.0, q == 2.0, q == 3.0
    sine = where(one, c, where(two, -s, where(three, -c, s)))
    cosine = where(one, -s, where(two, -c, where(three, s, c)))
    return sine, cosine


def pose_rows(poses: Any) -> dict[tuple[str, int], Any]:
    """From a block's task rows (rows 9 to 11 the position, 14 to 16 roll, pitch and
    yaw): the rotation by rows (rows 0 to 8), the position and the finite flag (row 13:
    1 where the six numbers are finite; a row that is not is computed as the origin)."""
    x = [poses[9], poses[10], poses[11], poses[14], poses[15], poses[16]]
    zeros: Any = 0.0
    for value in x:
        zeros = zeros + 0.0 * value  # NaN where one is inf or NaN
    finite = zeros == 0.0
    x = [where(finite, value, 0.0) for value in x]
    sr, cr = sin_cos(x[3])
    sp, cp = sin_cos(x[4])
    sy, cy = sin_cos(x[5])
    # as pkmkit.batch.compiled.rotation_rpy_into, operation for operation
    R = [
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    ]
    out = {("poses", k): value for k, value in enumerate(R)}
    out["poses", 9], out["poses", 10], out["poses", 11] = x[0], x[1], x[2]
    out["poses", 13] = where(finite, 1.0, 0.0)
    return out
