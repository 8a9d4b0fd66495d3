"""One generic leg of the compiled chain kernel (numba): a leg with six closing joints,
one of them actuated, closed on the pose by Newton on SE(3) from the reference.

Its first step is precomputed to second order (:mod:`pkmkit.batch.first_step`), so that
three forward passes close it; the joints' sines and cosines follow the steps by the
angle-sum formulas. Then come the checks of :mod:`pkmkit.statics.kinetostatics`: the
Frobenius condition of the dimensionless closing joints (rows [ω; v/L] of unit length),
the free wrench (the actuated joint's column of their inverse, reciprocal to the five
passive twists), its transmission condition and the energy of the leg's springs under it.
"""

from __future__ import annotations

import math

import numpy as np

from ..statics.result import OK, OUT_OF_RANGE, UNREACHABLE
from .chain_forward import forward_into, out_of_range, sincos_step
from .compiled import frobenius_inverse6, inlined, lu_factor6, lu_solve6
from .first_step import second_order_step
from .scaffold import CLOSURE_EXACT, NEWTON_ITERATIONS, NEWTON_TOLERANCE

__all__ = ["newton_leg", "newton_scratch"]


@inlined
def newton_leg(
    screws,
    n,
    closing,
    springs,
    n_springs,
    c_springs,
    actuated,
    ref_p,
    ref_R,
    first_step,
    curvature,
    readings,
    Rt,
    pt,
    e0,
    inverse_scale,
    scratch,
    w,
):  # pragma: no cover - compiled by numba
    """(status, closing condition, transmission condition, energy of the springs under
    the free wrench) of one leg at the target (Rt, pt), whose pose error from the
    reference is ``e0``; the free wrench in ``w`` ([m; f] about pt, any scale).
    ``scratch`` holds the arrays of :func:`newton_scratch`."""
    M, A6, inv6, e, step, piv6, end3, D3, J, q, sin_q, cos_q = scratch
    for k in range(q.size):  # q = 0 (an explicit loop: no slice views)
        q[k], sin_q[k], cos_q[k] = 0.0, 0.0, 1.0
    second_order_step(first_step, curvature, e0, 6, w, step)
    for c in range(6):
        sincos_step(q, sin_q, cos_q, closing[c], step[c])
    residual = np.inf
    for _ in range(NEWTON_ITERATIONS):
        forward_into(screws, n, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3)
        residual = 0.0
        for k in range(6):
            residual = max(residual, abs(e[k]))
        if residual <= CLOSURE_EXACT:
            break
        for r in range(6):
            for c in range(6):
                M[r, c] = J[r, closing[c]]
        if not lu_factor6(M, piv6):
            break
        lu_solve6(M, piv6, e, step)
        for c in range(6):
            sincos_step(q, sin_q, cos_q, closing[c], step[c])
    if not residual <= NEWTON_TOLERANCE:
        return UNREACHABLE, np.nan, np.nan, np.nan
    if out_of_range(readings, n, q):
        return OUT_OF_RANGE, np.nan, np.nan, np.nan
    if residual > CLOSURE_EXACT:  # J is from before the last step
        forward_into(screws, n, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3)
    for c in range(6):  # closing joints as rows [ω; v/L] of unit length
        norm = 0.0
        for r in range(6):
            value = J[r, closing[c]] * (inverse_scale if r >= 3 else 1.0)
            M[c, r] = value
            norm += value * value
        inverse_norm = 1.0 / math.sqrt(norm)
        for r in range(6):
            M[c, r] *= inverse_norm
    value_closing = frobenius_inverse6(M, A6, piv6, inv6)
    # The free wrench is reciprocal to the five passive twists: the actuated joint's
    # column of M⁻¹ (rows [ω; v/L] of the closing joints), back in [m; f] units. Its
    # scale and sign drop out of everything the kernel makes of it.
    for r in range(6):
        w[r] = inv6[r, actuated] * (inverse_scale if r >= 3 else 1.0)
    wn, an, dot = 0.0, 0.0, 0.0
    for r in range(6):  # transmission: [m/L; f] against the actuator's [ω; v/L]
        wr = w[r] * inverse_scale if r < 3 else w[r]
        ar = M[actuated, r]
        wn += wr * wr
        an += ar * ar
        dot += wr * ar
    cosine = abs(dot) / math.sqrt(wn * an) if wn * an > 0 else 0.0
    value_B = np.inf if cosine == 0 else 1.0 / (cosine * cosine)
    energy = 0.0
    for s in range(n_springs):
        work = 0.0
        for r in range(6):
            work += w[r] * J[r, springs[s]]
        energy += c_springs[s] * work * work
    return OK, value_closing, value_B, energy


@inlined
def newton_scratch(width):  # pragma: no cover - compiled by numba
    """Scratch space of :func:`newton_leg` for legs of up to ``width`` joints."""
    return (
        np.empty((6, 6)),
        np.empty((6, 6)),
        np.empty((6, 6)),
        np.empty(6),
        np.empty(6),
        np.empty(6, np.int64),
        np.empty((3, 3)),
        np.empty((3, 3)),
        np.empty((6, width)),
        np.empty(width),
        np.empty(width),
        np.empty(width),
    )
