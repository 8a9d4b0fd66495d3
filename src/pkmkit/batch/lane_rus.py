"""The six-leg R-U-S machines (the chapter's family without a passive leg) in lanes,
written once as plain Python for :mod:`pkmkit.batch.tracing`: each leg's closed-form
inverse kinematics (6.29)–(6.37), its row m_i of A (6.6), b_i1 and b_i2 (6.11), its
compliance along m_i and its transmission κ_B = (l_i1 l_i2 / b_i1)², as
:func:`pkmkit.batch.rus_legs.leg_row` computes them (:func:`rus_leg`); then the checks
in the kernel's order, K = Aᵀ diag(1/c) A, and the rows of the dimensionless A
(angular columns / R_p, rows of unit length) with c / n² for the tail that the chain
kernel shares (:func:`pkmkit.batch.lane_tail.tail_inverse` and
:func:`~pkmkit.batch.lane_tail.tail_results`): C = A⁻¹ diag(c) A⁻ᵀ and the Frobenius
condition of the dimensionless A come from its inverse.
"""

from __future__ import annotations

import math
from typing import Any

from ..statics.result import OK, SINGULAR, UNREACHABLE
from .lane_tail import NLEGS, add_leg
from .tracing import negation, sqrt, where

__all__ = ["LEG_PAR", "LEG_RES", "rus_leg", "rus_tail_legs"]

# a leg's parameters: base point, platform point (platform axes), swing axis (x, y),
# actuator axis, l1, l2, branch, 1/k_act, 1/k_link
BASE, LOCAL, SWING, AXIS, L1, L2, BRANCH, C_ACT, C_LINK = 0, 3, 6, 8, 11, 12, 13, 14, 15
LEG_PAR = 16
"""Numbers of a leg's parameters."""
LEG_RES = 9
"""Rows of a leg's results: reached (1 or 0), κ_B, the compliance c, the row of A."""


def rus_leg(par: Any, poses: Any) -> dict[tuple[str, int], Any]:
    """One leg at a pose (``poses`` rows: the rotation by rows, the position): its
    :data:`LEG_RES` rows of ``res``."""
    R = [poses[k] for k in range(9)]
    local = [par[LOCAL + k] for k in range(3)]
    o = [R[3 * r] * local[0] + R[3 * r + 1] * local[1] + R[3 * r + 2] * local[2] for r in range(3)]
    rx, ry, rz = (poses[9 + k] + o[k] - par[BASE + k] for k in range(3))
    sx, sy, l1, l2 = par[SWING], par[SWING + 1], par[L1], par[L2]
    E = rx * sx + ry * sy
    F = rz
    G = (rx * rx + ry * ry + rz * rz + l1 * l1 - l2 * l2) / (2 * l1)
    denom = E * E + F * F
    H = denom - G * G
    reached = (H >= 0.0) & (denom > 1e-24)
    root = sqrt(H)
    s1 = (F * G + par[BRANCH] * E * root) / denom
    c1 = (E * G - par[BRANCH] * F * root) / denom
    Lx, Ly, Lz = rx - l1 * c1 * sx, ry - l1 * c1 * sy, rz - l1 * s1
    b1 = l1 * (-s1 * (Lx * sx + Ly * sy) + c1 * Lz)
    b2 = l1 * (Lx * par[AXIS] + Ly * par[AXIS + 1] + Lz * par[AXIS + 2])
    row = [o[1] * Lz - o[2] * Ly, o[2] * Lx - o[0] * Lz, o[0] * Ly - o[1] * Lx, Lx, Ly, Lz]
    c = b1 * b1 * (par[C_ACT] + par[C_LINK]) + b2 * b2 * par[C_LINK]
    ratio = l1 * l2 / b1
    transmission = where(b1 != 0.0, ratio * ratio, math.inf)
    out = {("res", 0): where(reached, 1.0, 0.0), ("res", 1): transmission, ("res", 2): c}
    for k in range(6):
        out["res", 3 + k] = row[k]
    return out


def rus_tail_legs(res: Any, poses: Any, cfg: Any) -> dict[tuple[str, int], Any]:
    """The checks in the kernel's order (a leg out of reach: unreachable, and no
    condition; a leg's κ_B over the limit: singular, condition inf), K, and the rows of
    the dimensionless A with each leg's c / n² (``work``, as
    :func:`pkmkit.batch.lane_tail.tail_legs` leaves them). ``cfg``: 1/R_p, the limit."""
    inverse_radius, limit = cfg[0], cfg[1]
    zeros: Any = 0.0
    for k in (9, 10, 11, 14, 15, 16):
        zeros = zeros + 0.0 * poses[k]  # NaN where one task number is inf or NaN
    reached: Any = zeros == 0.0
    worst_B: Any = 0.0
    singular: Any = False
    Kp = [[0.0] * 6 for _ in range(6)]
    out: dict[tuple[str, int], Any] = {}
    for leg in range(NLEGS):
        at = LEG_RES * leg
        reached = reached & (res[at] > 0.5)
        transmission, c = res[at + 1], res[at + 2]
        A = [res[at + 3 + k] for k in range(6)]
        worst_B = where(reached & (transmission > worst_B), transmission, worst_B)
        singular = singular | (reached & negation(transmission <= limit))
        add_leg(Kp, A, c, inverse_radius, leg, out)
    state = where(reached, where(singular, SINGULAR, OK), UNREACHABLE)
    out["out", 0] = state
    out["out", 1] = where(reached, math.inf, math.nan)  # the condition unless OK
    out["out", 2] = where(reached, worst_B, math.nan)
    k = 3
    for r in range(6):
        for col in range(r, 6):
            out["out", k] = Kp[r][col]
            k += 1
    return out
