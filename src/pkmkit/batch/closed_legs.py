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

Vectors are tuples of three floats, so that numba keeps them in registers.
"""

from __future__ import annotations

import math

from ..statics.result import OK, OUT_OF_RANGE, UNREACHABLE
from .compiled import inlined, jit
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

__all__ = ["closed_leg", "crank_angle", "moving_work"]


@jit
def _cross(a, b):  # pragma: no cover - compiled by numba
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@jit
def _dot(a, b):  # pragma: no cover - compiled by numba
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@jit
def _sub(a, b):  # pragma: no cover - compiled by numba
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@jit
def _scaled(s, a):  # pragma: no cover - compiled by numba
    """s a."""
    return (s * a[0], s * a[1], s * a[2])


@jit
def _axpy(s, a, b):  # pragma: no cover - compiled by numba
    """s a + b."""
    return (s * a[0] + b[0], s * a[1] + b[1], s * a[2] + b[2])


@jit
def _select(flag, a, b):  # pragma: no cover - compiled by numba
    """a if flag else b, component by component (selections, not branches)."""
    return (a[0] if flag else b[0], a[1] if flag else b[1], a[2] if flag else b[2])


@inlined
def _vec(row, at):  # pragma: no cover - compiled by numba
    return (row[at], row[at + 1], row[at + 2])


@jit
def _rotate(R, v):  # pragma: no cover - compiled by numba
    """R v, R given by rows as a tuple of nine."""
    return (
        R[0] * v[0] + R[1] * v[1] + R[2] * v[2],
        R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
        R[6] * v[0] + R[7] * v[1] + R[8] * v[2],
    )


@jit
def _turn(z, c, s, v):  # pragma: no cover - compiled by numba
    """v turned about the unit axis z by the angle of cosine c and sine s (Rodrigues)."""
    return _axpy((1.0 - c) * _dot(z, v), z, _axpy(s, _cross(z, v), _scaled(c, v)))


@jit
def _column(n2, m, f, L2):  # pragma: no cover - compiled by numba
    """|n [m; L f]|², one column of M⁻¹ (module docstring)."""
    return n2 * (_dot(m, m) + L2 * _dot(f, f))


@jit
def _row_length2(point, axis, centre, inverse_L2):  # pragma: no cover - compiled by numba
    """n² of a revolute's row [ω; v/L] at the platform centre."""
    v = _cross(_sub(point, centre), axis)
    return _dot(axis, axis) + _dot(v, v) * inverse_L2


@inlined
def _u_column(a, other, u, g2, gap, pU, arm_S, c, inverse_L2, L2):  # pragma: no cover
    """|column|² of the U axis ``a``'s dual: a force through the S centre, across the
    other U axis and what the actuator constrains (``g2``), unit work on ``a``."""
    g = _cross(_cross(other, u), g2)
    f = _scaled(1.0 / _dot(_cross(gap, g), a), g)
    return _column(_row_length2(pU, a, c, inverse_L2), _cross(arm_S, f), f, L2)


@inlined
def _s_column(
    kind, sk, si, sj, n_U, un, lam, u, d, o, pS, arm_S, c, inverse_L2, L2
):  # pragma: no cover
    """|column|² of the S axis ``sk``'s dual: a moment about the S centre along
    si × sj and a force, none of whose work falls on the U axes (normal n_U), the
    other S axes or the actuator."""
    tk = _cross(si, sj)
    beta = 1.0 / _dot(tk, sk)
    alpha = beta * _dot(u, tk) / un
    h = _axpy(-beta / lam, tk, _scaled(alpha / lam, n_U))
    f = _cross(h, u)
    if kind == LEG_SLIDE:
        f = _axpy(-_dot(f, d) / _dot(u, d), u, f)
    elif kind == LEG_CRANK:
        so = _sub(pS, o)
        along = -(beta * _dot(tk, d) + _dot(_cross(so, f), d)) / _dot(_cross(so, u), d)
        f = _axpy(along, u, f)
    moment = _axpy(beta, tk, _cross(arm_S, f))
    return _column(_row_length2(pS, sk, c, inverse_L2), moment, f, L2)


@inlined
def crank_angle(par, R, p):  # pragma: no cover - compiled by numba
    """(status, angle, its cosine, its sine) of a crank leg's actuator at the platform
    pose (R by rows, p): B cos θ + C sin θ = D, the reference's assembly mode."""
    pb = _axpy(1.0, _rotate(R, _vec(par, BP)), p)
    o, ell = _vec(par, ORG), par[ELL]
    rpar, rperp, zr = _vec(par, RPAR), _vec(par, RPERP), _vec(par, ZR)
    bo = _sub(pb, o)
    B, C = _dot(bo, rperp), _dot(bo, zr)
    D = 0.5 * (_dot(bo, bo) + _dot(rpar, rpar) + _dot(rperp, rperp) - ell * ell)
    D -= _dot(bo, rpar)
    rho = math.sqrt(B * B + C * C)
    code = OK if abs(D) <= rho else UNREACHABLE
    q = math.atan2(C, B) + par[BRANCH] * math.acos(D / rho)
    q = q - 2.0 * math.pi if q > math.pi else (q + 2.0 * math.pi if q <= -math.pi else q)
    return code, q, math.cos(q), math.sin(q)


@inlined
def closed_leg(kind, par, R, p, scale, crank):  # pragma: no cover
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
        code = OK if disc >= 0.0 else UNREACHABLE
        q = de - par[BRANCH] * math.sqrt(disc)
        pa = _axpy(q, d, pa)
    elif kind == LEG_CRANK:
        code, q, cq, sq = crank
        rpar, rperp, zr = _vec(par, RPAR), _vec(par, RPERP), _vec(par, ZR)
        pa = _axpy(sq, zr, _axpy(cq, rperp, _axpy(1.0, rpar, o)))
        oa = _turn(d, cq, sq, oa)
    line = _sub(pb, pa)
    length = math.sqrt(_dot(line, line))
    u = _scaled(1.0 / length, line)
    if kind == LEG_STRUT:
        q = (length - ell) * par[BRANCH]
    reading = par[HOME] + q
    outside = (reading < par[LOW]) | (reading > par[HIGH])  # no short circuit: lanes
    code = OUT_OF_RANGE if (code == OK) & outside else code
    # the axes at this pose (leg_classes: the U's link-side axis across the line)
    first = par[UFIRST] > 0.5  # the U on the base's side
    oU, pU = _select(first, oa, ob), _select(first, pa, pb)
    oS, pS = _select(first, ob, oa), _select(first, pb, pa)
    t = _cross(oU, u)
    t = _scaled(par[SIGMA] / math.sqrt(_dot(t, t)), t)
    s_in = _axpy(par[SIN], t, _axpy(par[SIN + 1], u, _scaled(par[SIN + 2], _cross(t, u))))
    s_mid = _cross(oS, s_in)
    s_mid = _scaled(1.0 / math.sqrt(_dot(s_mid, s_mid)), s_mid)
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
    total += _u_column(oU, t, u, g2, gap, pU, arm_S, c, inverse_L2, L2)
    total += _u_column(t, oU, u, g2, gap, pU, arm_S, c, inverse_L2, L2)
    n_U = _cross(oU, t)
    un, lam = _dot(u, n_U), _dot(gap, u)
    total += _s_column(kind, oS, s_mid, s_in, n_U, un, lam, u, d, o, pS, arm_S, c, inverse_L2, L2)
    total += _s_column(kind, s_mid, s_in, oS, n_U, un, lam, u, d, o, pS, arm_S, c, inverse_L2, L2)
    total += _s_column(kind, s_in, oS, s_mid, n_U, un, lam, u, d, o, pS, arm_S, c, inverse_L2, L2)
    closing = math.sqrt(6.0 * total)
    value = closing if closing == closing else math.inf
    return code, value, transmission, m, u, pS, q, cq, sq


@inlined
def moving_work(kind, spring, u, pS, d, o, q, cq, sq):  # pragma: no cover - compiled by numba
    """The work of the leg's unit force on a spring before its U or S (a row of
    :data:`~pkmkit.batch.leg_classes.NPROX` numbers), carried by the carriage's travel q
    or the crank's angle (cosine cq, sine sq) where it sits on them."""
    x, a = _vec(spring, 0), _vec(spring, 3)
    if spring[7] > 0.5:
        if kind == LEG_SLIDE:
            x = _axpy(q, d, x)
        else:
            x = _axpy(1.0, _turn(d, cq, sq, _sub(x, o)), o)
            a = _turn(d, cq, sq, a)
    if spring[6] > 0.5:
        return _dot(u, a)
    return _dot(_cross(_sub(pS, x), u), a)
