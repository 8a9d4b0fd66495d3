"""What the lane kernels do per pose once their six legs are done, written once as
plain Python for :mod:`pkmkit.batch.tracing` (the lanes of
:mod:`pkmkit.batch.lanes_generated`), in three loops that pass their results through
scratch rows (:data:`WORK`; one loop would keep too many numbers live, and spill them):
the checks in the kernel's order and K (:func:`tail_legs`), the inverse of the legs'
unit wrench rows with its Frobenius condition (:func:`tail_inverse`), and C with the
results (:func:`tail_results`).

Its inputs are those of :func:`pkmkit.batch.closed_legs.closed_leg` for each leg
(:data:`RES` rows: status, closing and transmission conditions, compliance along the
line, the free wrench [m; u]), the pose (:data:`POSE_ROWS`), and the settings
(:data:`CFG`). Where a leg fails, the first failure in leg order decides the status and the value reported, as
in the kernel's loop with ``break``; K and C are computed regardless and replaced by
NaN for a pose that fails. The six-leg R-U-S kernel has checks of its own
(:func:`pkmkit.batch.lane_rus.rus_tail_legs`) and shares the other two loops.

The inverse is Gauss–Jordan in place with partial pivoting, the pivot rows chosen and
swapped by selections, so that every lane does the same operations.
"""

from __future__ import annotations

import math
from typing import Any

from ..statics.result import FREE_MOTION, NOT_FINITE, OK, OUT_OF_RANGE, SINGULAR, UNREACHABLE
from .tracing import fabs, negation, reciprocal, sqrt, where

__all__ = [
    "CFG",
    "NLEGS",
    "OUT",
    "POSE_ROWS",
    "RES",
    "WORK",
    "add_leg",
    "inverse_frobenius",
    "tail_inverse",
    "tail_legs",
    "tail_results",
]

NLEGS = 6
"""Legs of a machine whose tail runs in lanes."""
RES = 16
"""Rows of one leg's results (:mod:`pkmkit.batch.closed_legs`)."""
POSE_ROWS = 17
"""Rows of a block's poses: the rotation by rows, the position, the length scale, 1
where the task row is finite (0 where it is not), and roll, pitch and yaw
(:mod:`pkmkit.batch.lane_pose`)."""
CFG = 2 + 3 * NLEGS
"""Settings: 1/L (L the length scale), the condition limit, each leg's platform joint
in the platform frame."""
OUT = 3 + 21 + 21
"""Rows of the tail's results: status, condition, the legs' worst transmission
condition, then the upper triangles of K and C by rows (NaN where the pose fails).
They go to the poses' arrays in a copy of their own: stores across poses, 36 numbers
apart, would keep the tail from being vectorised."""


WORK = 43
"""Rows of the tail's scratch between its three loops: Wm by rows (then its inverse),
each leg's e / n² (then exchanged as Wm's rows), the Frobenius condition."""
_UPPER = [(r, c) for r in range(6) for c in range(r, 6)]


def _above_base(R: Any, p: Any, cfg: Any) -> Any:
    """False where the platform centre or a leg's platform joint is not above z = 0."""
    above = p[2] > 0.0
    for leg in range(NLEGS):
        tip = [cfg[2 + 3 * leg + c] for c in range(3)]
        z = p[2]
        for c in range(3):
            z = z + R[6 + c] * tip[c]
        above = above & (z > 0.0)
    return above


def inverse_frobenius(M: list[list[Any]], g: list[Any]) -> tuple[Any, list[list[Any]], list[Any]]:
    """(‖M‖_F ‖M⁻¹‖_F, X, P g) of a 6×6 M by Gauss–Jordan in place with partial pivoting
    (the first largest pivot, as :func:`pkmkit.batch.compiled.lu_factor6`): X =
    (P M)⁻¹ = M⁻¹ Pᵀ, P the rows' exchanges, which are applied to ``g`` too, so that
    M⁻¹ diag(g) M⁻ᵀ = X diag(P g) Xᵀ and ‖M⁻¹‖_F = ‖X‖_F; inf where M is singular."""
    n = len(M)
    A, g = [list(row) for row in M], list(g)
    singular: Any = False
    for k in range(n):
        best, pick = fabs(A[k][k]), [False] * n
        for r in range(k + 1, n):
            size = fabs(A[r][k])
            pick[r] = size > best
            best = where(pick[r], size, best)
        later: Any = False  # the pivot is the last row that beat the best so far
        for r in range(n - 1, k, -1):
            pick[r], later = pick[r] & negation(later), later | pick[r]
        singular = singular | (best == 0.0)
        pivot_row, pivot_g = list(A[k]), g[k]
        for r in range(k + 1, n):
            pivot_row = [where(pick[r], A[r][c], pivot_row[c]) for c in range(n)]
            pivot_g = where(pick[r], g[r], pivot_g)
            A[r] = [where(pick[r], A[k][c], A[r][c]) for c in range(n)]
            g[r] = where(pick[r], g[k], g[r])
        inverse = reciprocal(pivot_row[k])
        A[k] = [inverse if c == k else pivot_row[c] * inverse for c in range(n)]
        g[k] = pivot_g
        for r in range(n):
            if r != k:
                f = A[r][k]
                A[r] = [-f * inverse if c == k else A[r][c] - f * A[k][c] for c in range(n)]
    a = sum((M[r][c] * M[r][c] for r in range(n) for c in range(n)), 0.0)
    b = sum((A[r][c] * A[r][c] for r in range(n) for c in range(n)), 0.0)
    value = sqrt(a * b)
    value = where(singular | negation(value == value), math.inf, value)
    return value, A, g


def add_leg(
    Kp: list[list[Any]], w: list[Any], c: Any, inverse_scale: Any, leg: int, out: dict
) -> None:
    """Leg ``leg``'s share of K (its upper triangle ``Kp`` += w wᵀ / c, w the leg's
    wrench or row [m; f], c its compliance along it), and its row [m / L; f] of unit
    length with c / n² (n its length before) into ``work``, for :func:`tail_inverse`."""
    weight = reciprocal(c)
    weighted = [x * weight for x in w]
    for r in range(6):
        for col in range(r, 6):
            Kp[r][col] = Kp[r][col] + weighted[r] * w[col]
    row = [w[r] * inverse_scale if r < 3 else w[r] for r in range(6)]
    norm: Any = 0.0
    for r in range(6):
        norm = norm + row[r] * row[r]
    inverse_norm = reciprocal(sqrt(norm))
    for r in range(6):
        out["work", 6 * leg + r] = row[r] * inverse_norm
    out["work", 36 + leg] = c * inverse_norm * inverse_norm


def tail_legs(res: Any, poses: Any, cfg: Any) -> dict[tuple[str, int], Any]:
    """The checks in leg order, K, and the legs' unit wrench rows Wm with each leg's
    e / n² (``work`` rows 0 to 35 and 36 to 41, :data:`WORK`)."""
    R, p = [poses[k] for k in range(9)], [poses[9 + k] for k in range(3)]
    inverse_scale, limit = cfg[0], cfg[1]
    state: Any = where((poses[13] > 0.5) & _above_base(R, p, cfg), OK, UNREACHABLE)
    first: Any = math.nan
    worst_B: Any = 1.0
    Kp = [[0.0] * 6 for _ in range(6)]
    out: dict[tuple[str, int], Any] = {}
    for leg in range(NLEGS):
        code, value, value_B, energy = (res[RES * leg + k] for k in range(4))
        w = [res[RES * leg + 4 + k] for k in range(6)]
        alive = state == OK
        state = where(alive & (code != OK), code, state)
        alive = alive & (code == OK)
        bad = alive & negation(value <= limit)
        state, first = where(bad, SINGULAR, state), where(bad, value, first)
        alive = alive & negation(bad)
        worst_B = where(alive & (value_B > worst_B), value_B, worst_B)
        bad = alive & negation(value_B <= limit)
        state, first = where(bad, SINGULAR, state), where(bad, value_B, first)
        alive = alive & negation(bad)
        bad = alive & negation(energy > 0.0)
        state, first = where(bad, SINGULAR, state), where(bad, math.inf, first)
        add_leg(Kp, w, energy, inverse_scale, leg, out)
    reached = (state != UNREACHABLE) & (state != OUT_OF_RANGE)
    out["out", 0] = state
    out["out", 1] = where(reached, first, math.nan)
    out["out", 2] = where(reached, worst_B, math.nan)
    for k, (r, c) in enumerate(_UPPER):
        out["out", 3 + k] = Kp[r][c]
    return out


def tail_inverse(work: Any) -> dict[tuple[str, int], Any]:
    """Wm⁻¹ up to the rows' exchanges, with them applied to e / n², and the Frobenius
    condition (:func:`inverse_frobenius`), in place of Wm in ``work``."""
    M = [[work[6 * r + c] for c in range(6)] for r in range(6)]
    value, X, g = inverse_frobenius(M, [work[36 + r] for r in range(6)])
    out = {("work", 6 * r + c): X[r][c] for r in range(6) for c in range(6)}
    out |= {("work", 36 + r): g[r] for r in range(6)}
    out["work", 42] = value
    return out


def tail_results(out: Any, work: Any, cfg: Any) -> dict[tuple[str, int], Any]:
    """C from the inverse, the free-motion and finiteness checks, and the results:
    status, condition, and K and C, NaN where the pose fails (``out``, :data:`OUT`)."""
    inverse_scale, limit = cfg[0], cfg[1]
    X = [[work[6 * r + c] for c in range(6)] for r in range(6)]
    g, value, state = [work[36 + r] for r in range(6)], work[42], out[0]
    ok = state == OK
    results: dict[tuple[str, int], Any] = {("out", 1): where(ok, value, out[1])}
    state = where(ok & negation(value <= limit), FREE_MOTION, state)
    finite: Any = True
    upper = []
    weighted = [[X[r][i] * g[i] for i in range(6)] for r in range(6)]
    for k, (r, c) in enumerate(_UPPER):
        total = 0.0
        for i in range(6):
            total = total + weighted[r][i] * X[c][i]
        sr, sc = (inverse_scale if r < 3 else 1.0), (inverse_scale if c < 3 else 1.0)
        upper.append((out[3 + k], total * sr * sc))
        for x in upper[-1]:
            finite = finite & (x - x == 0.0)  # neither inf nor NaN
    state = where((state == OK) & negation(finite), NOT_FINITE, state)
    results["out", 0] = state
    ok = state == OK
    for k, (K, C) in enumerate(upper):
        results["out", 3 + k] = where(ok, K, math.nan)
        results["out", 24 + k] = where(ok, C, math.nan)
    return results
