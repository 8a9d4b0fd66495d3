"""One serial chain's forward pass for the compiled chain kernel (numba): the end frame's
error to a target and the chain's Jacobian at the platform centre, by the product of
exponentials of :mod:`pkmkit.kinematics.screws`, with scalars in registers; the
rotation log of :func:`pkmkit.spatial.pose.rotation_log`; and a joint step that keeps the
joint's sine and cosine without calling them again.
"""

from __future__ import annotations

import math

from .compiled import inlined, jit

__all__ = ["below_base", "forward_into", "out_of_range", "rotation_error", "sincos_step"]


@inlined
def sincos_step(q, sine, cosine, k, step):  # pragma: no cover - compiled by numba
    """q[k] += step, with its sine and cosine kept by the angle-sum formulas: a short
    Taylor series for a small step (truncation below 1e-21 for |step| ≤ 1e-2), the
    functions themselves otherwise."""
    q[k] += step
    if abs(step) <= 1e-2:
        h = step * step
        s = step * (1.0 - h / 6.0 * (1.0 - h / 20.0 * (1.0 - h / 42.0)))
        c = 1.0 - h / 2.0 * (1.0 - h / 12.0 * (1.0 - h / 30.0 * (1.0 - h / 56.0)))
        sine[k], cosine[k] = sine[k] * c + cosine[k] * s, cosine[k] * c - sine[k] * s
    else:
        sine[k], cosine[k] = math.sin(q[k]), math.cos(q[k])


@jit
def forward_into(
    screws, n, q, sine, cosine, ref_p, ref_R, J, Rt, pt, e, end, D, rotation=True
):  # pragma: no cover
    """Fill J (6×n, book order, at the platform centre) and the error e = [δθ; δp] that
    moves the chain's end at ``q`` (revolutes' sines and cosines given) onto the target
    (Rt, pt); the end's rotation is left in ``end`` (3×3). Each joint's world twist
    (w, v) at the current configuration moves the frames after it by exp([w, v] q).
    Without ``rotation`` the rotation error e[:3] is not computed. D (3×3) is scratch."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px, py, pz = 0.0, 0.0, 0.0
    for k in range(n):
        a0, a1, a2 = screws[k, 0], screws[k, 1], screws[k, 2]
        b0, b1, b2 = screws[k, 3], screws[k, 4], screws[k, 5]
        wx = r00 * a0 + r01 * a1 + r02 * a2
        wy = r10 * a0 + r11 * a1 + r12 * a2
        wz = r20 * a0 + r21 * a1 + r22 * a2
        vx = r00 * b0 + r01 * b1 + r02 * b2 + py * wz - pz * wy
        vy = r10 * b0 + r11 * b1 + r12 * b2 + pz * wx - px * wz
        vz = r20 * b0 + r21 * b1 + r22 * b2 + px * wy - py * wx
        J[0, k], J[1, k], J[2, k], J[3, k], J[4, k], J[5, k] = wx, wy, wz, vx, vy, vz
        angle = q[k]
        if angle == 0.0:  # the frames after it stay where they are
            continue
        if a0 != 0.0 or a1 != 0.0 or a2 != 0.0:  # a revolute: Rodrigues about w
            s, c = sine[k], cosine[k]
            t = 1.0 - c
            e00, e01, e02 = c + t * wx * wx, t * wx * wy - s * wz, t * wx * wz + s * wy
            e10, e11, e12 = t * wx * wy + s * wz, c + t * wy * wy, t * wy * wz - s * wx
            e20, e21, e22 = t * wx * wz - s * wy, t * wy * wz + s * wx, c + t * wz * wz
            cx, cy, cz = wy * vz - wz * vy, wz * vx - wx * vz, wx * vy - wy * vx
            along = (wx * vx + wy * vy + wz * vz) * angle
            px, py, pz = (
                e00 * (px - cx) + e01 * (py - cy) + e02 * (pz - cz) + cx + wx * along,
                e10 * (px - cx) + e11 * (py - cy) + e12 * (pz - cz) + cy + wy * along,
                e20 * (px - cx) + e21 * (py - cy) + e22 * (pz - cz) + cz + wz * along,
            )
            r00, r01, r02, r10, r11, r12, r20, r21, r22 = (
                e00 * r00 + e01 * r10 + e02 * r20,
                e00 * r01 + e01 * r11 + e02 * r21,
                e00 * r02 + e01 * r12 + e02 * r22,
                e10 * r00 + e11 * r10 + e12 * r20,
                e10 * r01 + e11 * r11 + e12 * r21,
                e10 * r02 + e11 * r12 + e12 * r22,
                e20 * r00 + e21 * r10 + e22 * r20,
                e20 * r01 + e21 * r11 + e22 * r21,
                e20 * r02 + e21 * r12 + e22 * r22,
            )
        else:  # a slide
            px, py, pz = px + vx * angle, py + vy * angle, pz + vz * angle
    ox = r00 * ref_p[0] + r01 * ref_p[1] + r02 * ref_p[2] + px
    oy = r10 * ref_p[0] + r11 * ref_p[1] + r12 * ref_p[2] + py
    oz = r20 * ref_p[0] + r21 * ref_p[1] + r22 * ref_p[2] + pz
    for j in range(3):  # the end's rotation R ref_R
        end[0, j] = r00 * ref_R[0, j] + r01 * ref_R[1, j] + r02 * ref_R[2, j]
        end[1, j] = r10 * ref_R[0, j] + r11 * ref_R[1, j] + r12 * ref_R[2, j]
        end[2, j] = r20 * ref_R[0, j] + r21 * ref_R[1, j] + r22 * ref_R[2, j]
    for k in range(n):  # twists about the world origin, then about the platform centre
        wx, wy, wz = J[0, k], J[1, k], J[2, k]
        J[3, k] += wy * oz - wz * oy
        J[4, k] += wz * ox - wx * oz
        J[5, k] += wx * oy - wy * ox
    e[3], e[4], e[5] = pt[0] - ox, pt[1] - oy, pt[2] - oz
    if rotation:
        rotation_error(Rt, end, e, D)


@jit
def below_base(position, rotation, points):  # pragma: no cover - compiled by numba
    """True where the platform centre ``position``, or one of the ``points`` (rows,
    platform frame) of the platform at ``position``, ``rotation``, is not above the base
    plane z = 0."""
    if not position[2] > 0.0:
        return True
    for i in range(points.shape[0]):
        z = position[2]
        for c in range(3):
            z += rotation[2, c] * points[i, c]
        if not z > 0.0:
            return True
    return False


@jit
def out_of_range(readings, n, q):  # pragma: no cover - compiled by numba
    """True where a joint of a leg (``readings[k]`` = home, low, high) leaves its range
    at its values ``q[:n]``."""
    for k in range(n):
        value = readings[k, 0] + q[k]
        if value < readings[k, 1] or value > readings[k, 2]:
            return True
    return False


@jit
def rotation_error(Rt, R, e, D):  # pragma: no cover - compiled by numba
    """e[:3] = log(Rt Rᵀ), the rotation vector (world axes) that turns R onto Rt; D (3×3)
    is scratch space."""
    for i in range(3):
        for j in range(3):
            D[i, j] = Rt[i, 0] * R[j, 0] + Rt[i, 1] * R[j, 1] + Rt[i, 2] * R[j, 2]
    # the rotation log, as pkmkit.spatial.pose.rotation_log
    trace = D[0, 0] + D[1, 1] + D[2, 2]
    vx, vy, vz = D[2, 1] - D[1, 2], D[0, 2] - D[2, 0], D[1, 0] - D[0, 1]
    twice_sine2 = vx * vx + vy * vy + vz * vz  # (2 sin θ)²
    if twice_sine2 < 4e-12 and trace > 1.0:  # θ < 1e-6: first order, as rotation_log
        e[0], e[1], e[2] = 0.5 * vx, 0.5 * vy, 0.5 * vz
    else:
        angle = math.atan2(0.5 * math.sqrt(twice_sine2), 0.5 * (trace - 1.0))
        ax, ay, az = vx, vy, vz
        if trace < -0.9:
            k = 0
            for j in range(1, 3):
                if 2 * D[j, j] - trace + 1.0 > 2 * D[k, k] - trace + 1.0:
                    k = j
            ax = D[0, k] + D[k, 0] - (trace - 1.0 if k == 0 else 0.0)
            ay = D[1, k] + D[k, 1] - (trace - 1.0 if k == 1 else 0.0)
            az = D[2, k] + D[k, 2] - (trace - 1.0 if k == 2 else 0.0)
            if ax * vx + ay * vy + az * vz < 0:
                ax, ay, az = -ax, -ay, -az
        norm = math.sqrt(ax * ax + ay * ay + az * az)
        e[0], e[1], e[2] = ax / norm * angle, ay / norm * angle, az / norm * angle
