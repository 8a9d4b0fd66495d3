"""One closed-form leg of the compiled chain kernel (numba): the struts, carriage legs and
crank legs of :mod:`pkmkit.batch.leg_classes`, at one pose.

It gives what the kernel's Newton gives for a generic leg, from the geometry alone:

- the inverse kinematics: the strut's length; the carriage's travel from
  |b − a₀ − q d| = l (the root of the reference's side of the slide); the crank's angle
  from B cos θ + C sin θ = D (the reference's assembly mode);
- the free wrench, a unit force along the line of the U and S centres, [m; f] about the
  platform centre;
- the Frobenius condition of the closing joints' rows [ω; v/L] (unit length), from their
  dual basis: for rows M = D⁻¹ X Σ (X the twists, Σ = diag(1, 1, 1, 1/L, 1/L, 1/L), D
  the rows' lengths n_k), column k of M⁻¹ is n_k [m_k; L f_k], where (f_k, m_k) is the
  wrench that does unit work on joint k and none on the other five. Each is a line of
  force found by reciprocity: the actuator's is the leg's force; a U axis's passes
  through the S centre, across the other U axis and the actuator; an S axis's is a force
  with a moment about the S centre along the cross product of the other two S axes;
- the transmission condition 1/cos² of the actuator's row against the wrench [m/L; f];
- the compliance along the line: the link's constant part plus each moving spring's
  c (work)².

The formulas are plain Python on numbers and tuples of three: they run as they are on
floats, and :mod:`pkmkit.batch.tracing` records them once as the straight-line body of
the compiled lane loops of :mod:`pkmkit.batch.lanes_generated`. So nothing depends on
the pose but selections (:func:`~pkmkit.batch.tracing.where`), never a branch.
"""

from __future__ import annotations

import math

from ..statics.result import OK, OUT_OF_RANGE, UNREACHABLE
from .leg_classes import (
    A0,
    BP,
    BRANCH,
    DIR,
    ELL,
    HIGH,
    HOME,
    LEG_CRANK,
    LEG_SLIDE,
    LEG_STRUT,
    LOW,
    OA,
    OB,
    ORG,
    RPAR,
    RPERP,
    SIGMA,
    SIN,
    UFIRST,
    ZR,
)
from .tracing import acos, atan2, cos, fabs, sin, sqrt, where

__all__ = ["closed_leg", "crank_angle", "moving_work"]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _scaled(s, a):
    """s a."""
    return (s * a[0], s * a[1], s * a[2])


def _axpy(s, a, b):
    """s a + b."""
    return (s * a[0] + b[0], s * a[1] + b[1], s * a[2] + b[2])


def _select(flag, a, b):
    """a where ``flag``, else b, component by component (selections, not branches)."""
    return (where(flag, a[0], b[0]), where(flag, a[1], b[1]), where(flag, a[2], b[2]))


def _vec(row, at):
    return (row[at], row[at + 1], row[at + 2])


def _rotate(R, v):
    """R v, R given by rows as a tuple of nine."""
    return (
        R[0] * v[0] + R[1] * v[1] + R[2] * v[2],
        R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
        R[6] * v[0] + R[7] * v[1] + R[8] * v[2],
    )


def _turn(z, c, s, v):
    """v turned about the unit axis z by the angle of cosine c and sine s (Rodrigues)."""
    return _axpy((1.0 - c) * _dot(z, v), z, _axpy(s, _cross(z, v), _scaled(c, v)))


def _column(n2, m, f, L2):
    """|n [m; L f]|², one column of M⁻¹ (module docstring)."""
    return n2 * (_dot(m, m) + L2 * _dot(f, f))


def _row_length2(arm, arm2, axis, inverse_L2):
    """n² of a revolute's row [ω; v/L] at the platform centre, v = arm × ω (``arm``
    from the centre to the joint, ``arm2`` its square), |v|² by Lagrange's identity."""
    a2, along = _dot(axis, axis), _dot(arm, axis)
    return a2 + (arm2 * a2 - along * along) * inverse_L2


def _u_column(a, other, u, g2, gap, arm_U, arm_U2, arm_S, arm_S2, inverse_L2, L2):
    """|column|² of the U axis ``a``'s dual: a force through the S centre, across the
    other U axis and what the actuator constrains (``g2``), unit work on ``a``; the
    square of its moment arm_S × f by Lagrange's identity."""
    g = _cross(_cross(other, u), g2)
    f = _scaled(1.0 / _dot(_cross(gap, g), a), g)
    f2, along = _dot(f, f), _dot(arm_S, f)
    n2 = _row_length2(arm_U, arm_U2, a, inverse_L2)
    return n2 * (arm_S2 * f2 - along * along + L2 * f2)


def _s_column(kind, sk, si, sj, shared, u, d, arm_S, arm_S2, inverse_L2, L2):
    """|column|² of the S axis ``sk``'s dual: a moment about the S centre along
    si × sj and a force, none of whose work falls on the U axes (normal n_U), the
    other S axes or the actuator. ``shared``: what the three S columns have in common
    (:func:`_s_shared`)."""
    beta, inverse_un, inverse_lam, n_U, so, inverse_along = shared
    tk = _cross(si, sj)
    alpha = beta * _dot(u, tk) * inverse_un
    h = _axpy(-beta * inverse_lam, tk, _scaled(alpha * inverse_lam, n_U))
    f = _cross(h, u)
    if kind == LEG_SLIDE:
        f = _axpy(-_dot(f, d) * inverse_along, u, f)
    elif kind == LEG_CRANK:
        along = -(beta * _dot(tk, d) + _dot(_cross(so, f), d)) * inverse_along
        f = _axpy(along, u, f)
    moment = _axpy(beta, tk, _cross(arm_S, f))
    return _column(_row_length2(arm_S, arm_S2, sk, inverse_L2), moment, f, L2)


def _s_shared(kind, oS, s_mid, s_in, n_U, u, gap, d, o, pS):
    """The reciprocals that the three S columns share: of the S axes' triple product
    (the same for the three cyclic orders), of u·n_U and of the gap along u, and, for a
    carriage or a crank, of the force's work on the actuator."""
    so = _sub(pS, o)
    inverse_along = 1.0
    if kind == LEG_SLIDE:
        inverse_along = 1.0 / _dot(u, d)
    elif kind == LEG_CRANK:
        inverse_along = 1.0 / _dot(_cross(so, u), d)
    beta = 1.0 / _dot(_cross(s_mid, s_in), oS)
    return beta, 1.0 / _dot(u, n_U), 1.0 / _dot(gap, u), n_U, so, inverse_along


def crank_angle(par, R, p):
    """(status, angle, its cosine, its sine) of a crank leg's actuator at the platform
    pose (R by rows, p): B cos θ + C sin θ = D, the reference's assembly mode."""
    pb = _axpy(1.0, _rotate(R, _vec(par, BP)), p)
    o, ell = _vec(par, ORG), par[ELL]
    rpar, rperp, zr = _vec(par, RPAR), _vec(par, RPERP), _vec(par, ZR)
    bo = _sub(pb, o)
    B, C = _dot(bo, rperp), _dot(bo, zr)
    D = 0.5 * (_dot(bo, bo) + _dot(rpar, rpar) + _dot(rperp, rperp) - ell * ell)
    D -= _dot(bo, rpar)
    rho = sqrt(B * B + C * C)
    code = where(fabs(D) <= rho, OK, UNREACHABLE)
    q = atan2(C, B) + par[BRANCH] * acos(D / rho)
    q = where(q > math.pi, q - 2.0 * math.pi, where(q <= -math.pi, q + 2.0 * math.pi, q))
    return code, q, cos(q), sin(q)


def closed_leg(kind, par, R, p, scale, crank):
    """(status, closing condition, transmission condition, the free wrench's moment m
    and force u ([m; u], a unit force about p), the S centre, and the actuator's
    reading q with its cosine and sine for a crank) of a
    closed-form leg at the platform pose (R by rows, nine numbers; p, three); a crank's
    angle comes in ``crank`` (:func:`crank_angle`). The leg's compliance along its line
    is its link's constant part plus :func:`moving_work` for the springs before its U or S. Nothing but selections depends on the pose (no branch):
    :mod:`pkmkit.batch.closed_lanes` runs it over poses in lanes."""
    pb = _axpy(1.0, _rotate(R, _vec(par, BP)), p)
    ob = _rotate(R, _vec(par, OB))
    pa, oa, d, o = _vec(par, A0), _vec(par, OA), _vec(par, DIR), _vec(par, ORG)
    ell, q, cq, sq = par[ELL], 0.0, 1.0, 0.0
    code = OK
    if kind == LEG_SLIDE:
        e = _sub(pb, pa)
        de = _dot(d, e)
        disc = de * de - _dot(e, e) + ell * ell
        code = where(disc >= 0.0, OK, UNREACHABLE)
        q = de - par[BRANCH] * sqrt(disc)
        pa = _axpy(q, d, pa)
    elif kind == LEG_CRANK:
        code, q, cq, sq = crank
        rpar, rperp, zr = _vec(par, RPAR), _vec(par, RPERP), _vec(par, ZR)
        pa = _axpy(sq, zr, _axpy(cq, rperp, _axpy(1.0, rpar, o)))
        oa = _turn(d, cq, sq, oa)
    line = _sub(pb, pa)
    length = sqrt(_dot(line, line))
    u = _scaled(1.0 / length, line)
    if kind == LEG_STRUT:
        q = (length - ell) * par[BRANCH]
    reading = par[HOME] + q
    outside = (reading < par[LOW]) | (reading > par[HIGH])  # no short circuit: lanes
    code = where((code == OK) & outside, OUT_OF_RANGE, code)
    # the axes at this pose (leg_classes: the U's link-side axis across the line)
    first = par[UFIRST] > 0.5  # the U on the base's side
    oU, pU = _select(first, oa, ob), _select(first, pa, pb)
    oS, pS = _select(first, ob, oa), _select(first, pb, pa)
    t = _cross(oU, u)
    t = _scaled(par[SIGMA] / sqrt(_dot(t, t)), t)
    s_in = _axpy(par[SIN], t, _axpy(par[SIN + 1], u, _scaled(par[SIN + 2], _cross(t, u))))
    s_mid = _cross(oS, s_in)
    s_mid = _scaled(1.0 / sqrt(_dot(s_mid, s_mid)), s_mid)
    c = p
    arm_S = _sub(pS, c)
    m = _cross(arm_S, u)
    L2, inverse_L2 = scale * scale, 1.0 / (scale * scale)
    wr2 = _dot(m, m) * inverse_L2 + 1.0
    # the actuator: its work under the leg's force, its row's length, what it constrains
    if kind == LEG_CRANK:
        v_a = _cross(_sub(o, c), d)
        work = _dot(m, d) + _dot(u, v_a)
        n2_a = 1.0 + _dot(v_a, v_a) * inverse_L2
        transmission = wr2 * n2_a * L2 / (work * work)
        g2 = _cross(d, _sub(pS, o))
    else:
        work = par[BRANCH] if kind == LEG_STRUT else _dot(u, d)
        n2_a = inverse_L2
        transmission = wr2 / (work * work)
        g2 = u if kind == LEG_STRUT else d
    total = n2_a * (_dot(m, m) + L2) / (work * work)
    gap = _sub(pS, pU)  # ± length u
    # the U's duals (forces through the S centre), then the S's
    arm_U, arm_S2 = _sub(pU, c), _dot(arm_S, arm_S)
    arm_U2 = _dot(arm_U, arm_U)
    total += _u_column(oU, t, u, g2, gap, arm_U, arm_U2, arm_S, arm_S2, inverse_L2, L2)
    total += _u_column(t, oU, u, g2, gap, arm_U, arm_U2, arm_S, arm_S2, inverse_L2, L2)
    shared = _s_shared(kind, oS, s_mid, s_in, _cross(oU, t), u, gap, d, o, pS)
    total += _s_column(kind, oS, s_mid, s_in, shared, u, d, arm_S, arm_S2, inverse_L2, L2)
    total += _s_column(kind, s_mid, s_in, oS, shared, u, d, arm_S, arm_S2, inverse_L2, L2)
    total += _s_column(kind, s_in, oS, s_mid, shared, u, d, arm_S, arm_S2, inverse_L2, L2)
    closing = sqrt(6.0 * total)
    value = where(closing == closing, closing, math.inf)
    return code, value, transmission, m, u, pS, q, cq, sq


def moving_work(kind, spring, u, pS, d, o, q, cq, sq):
    """The work of the leg's unit force on a spring before its U or S (a row of
    :data:`~pkmkit.batch.leg_classes.NPROX` numbers), carried by the carriage's travel q
    or the crank's angle (cosine cq, sine sq) where it sits on them."""
    x, a = _vec(spring, 0), _vec(spring, 3)
    moved = spring[7] > 0.5
    if kind == LEG_SLIDE:
        x = _select(moved, _axpy(q, d, x), x)
    elif kind == LEG_CRANK:
        x = _select(moved, _axpy(1.0, _turn(d, cq, sq, _sub(x, o)), o), x)
        a = _select(moved, _turn(d, cq, sq, a), a)
    return where(spring[6] > 0.5, _dot(u, a), _dot(_cross(_sub(pS, x), u), a))
