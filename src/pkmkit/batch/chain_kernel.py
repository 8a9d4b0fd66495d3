"""A compiled kernel (numba) of the screw route for chain designs whose legs all follow
the platform with six closing joints, five of them passive (one free wrench per leg,
one actuated joint): the Gough–Stewart platform, the Hexaglide, rus6 as chains.

Pose by pose and in parallel it does what :mod:`pkmkit.batch.screw` does: each leg
closed by Newton on SE(3) from the reference (the product of exponentials of
:mod:`pkmkit.kinematics.screws`), its free wrench (the generalised cross product of the
passive columns), the checks of :mod:`pkmkit.kinetostatics` (Frobenius conditions of the
dimensionless closing joints and of the legs' wrenches, each leg's transmission) and
K = Σ w wᵀ / (wᵀ J_θ C_θ J_θᵀ w), C = K⁻¹. It is a deliberate second copy of those
formulas; the tests hold it to the single-pose screw route to 1e-12.
"""

from __future__ import annotations

import math

import numpy as np

from ..design.chain import ChainDesign
from ..errors import InvalidParameter

__all__ = ["chain_kernel_applies", "chain_kernel_evaluate"]

try:
    import numba
except ImportError:  # pragma: no cover
    numba = None

_compiled = None


def chain_kernel_applies(design: ChainDesign) -> bool:
    """True for a chain design the kernel handles (module docstring), with numba."""
    if numba is None or design.constrained or design.dof != 6:
        return False
    return all(
        len(leg.closing) == 6
        and len(leg.indices("passive")) == 5
        and len(leg.indices("actuated")) == 1
        for leg in design.legs
    )


def _lu_factor(A, piv):  # pragma: no cover - compiled by numba
    """LU with partial pivoting of A in place (row order in ``piv``): the number of row
    swaps, or -1 if A is singular."""
    n = A.shape[0]
    swaps = 0
    for k in range(n):
        piv[k] = k
    for k in range(n):
        pivot, best = k, abs(A[k, k])
        for r in range(k + 1, n):
            if abs(A[r, k]) > best:
                pivot, best = r, abs(A[r, k])
        if best == 0.0:
            return -1
        if pivot != k:
            for c in range(n):
                A[k, c], A[pivot, c] = A[pivot, c], A[k, c]
            piv[k], piv[pivot] = piv[pivot], piv[k]
            swaps += 1
        for r in range(k + 1, n):
            A[r, k] /= A[k, k]
            for c in range(k + 1, n):
                A[r, c] -= A[r, k] * A[k, c]
    return swaps


def _lu_apply(A, piv, b, x):  # pragma: no cover - compiled by numba
    """x with (the factored) A x = b."""
    n = A.shape[0]
    for r in range(n):
        x[r] = b[piv[r]]
    for r in range(n):
        for c in range(r):
            x[r] -= A[r, c] * x[c]
    for r in range(n - 1, -1, -1):
        for c in range(r + 1, n):
            x[r] -= A[r, c] * x[c]
        x[r] /= A[r, r]


def _frobenius_inverse(M, A, piv, unit, column, out):  # pragma: no cover
    """‖M‖_F ‖M⁻¹‖_F of a 6×6 M (inf if singular), M⁻¹ left in ``out``."""
    n = M.shape[0]
    for r in range(n):
        for c in range(n):
            A[r, c] = M[r, c]
    if _lu_factor(A, piv) < 0:
        return np.inf
    a, b = 0.0, 0.0
    for c in range(n):
        for r in range(n):
            unit[r] = 1.0 if r == c else 0.0
        _lu_apply(A, piv, unit, column)
        for r in range(n):
            out[r, c] = column[r]
            b += column[r] * column[r]
    for r in range(n):
        for c in range(n):
            a += M[r, c] * M[r, c]
    value = math.sqrt(a * b)
    return value if value == value else np.inf


def _det(P, piv):  # pragma: no cover - compiled by numba
    """det P, factoring P in place."""
    swaps = _lu_factor(P, piv)
    if swaps < 0:
        return 0.0
    det = -1.0 if swaps % 2 else 1.0
    for k in range(P.shape[0]):
        det *= P[k, k]
    return det


def _forward(
    screws, n, q, ref_p, ref_R, J, Rt, pt, e, R, Rk, tmp, p, W, V, pos
):  # pragma: no cover
    """Fill J (6×n, book order, at the platform centre) and the error e = [δθ; δp] that
    moves the chain's end at ``q`` onto the target (Rt, pt). R, Rk, tmp (3×3), p (3),
    W, V (3×n), pos (3) are scratch space."""
    for i in range(3):
        p[i] = 0.0
        for j in range(3):
            R[i, j] = 1.0 if i == j else 0.0
    for k in range(n):
        w0x, w0y, w0z = screws[k, 0], screws[k, 1], screws[k, 2]
        v0x, v0y, v0z = screws[k, 3], screws[k, 4], screws[k, 5]
        wx = R[0, 0] * w0x + R[0, 1] * w0y + R[0, 2] * w0z
        wy = R[1, 0] * w0x + R[1, 1] * w0y + R[1, 2] * w0z
        wz = R[2, 0] * w0x + R[2, 1] * w0y + R[2, 2] * w0z
        W[0, k], W[1, k], W[2, k] = wx, wy, wz
        V[0, k] = R[0, 0] * v0x + R[0, 1] * v0y + R[0, 2] * v0z + p[1] * wz - p[2] * wy
        V[1, k] = R[1, 0] * v0x + R[1, 1] * v0y + R[1, 2] * v0z + p[2] * wx - p[0] * wz
        V[2, k] = R[2, 0] * v0x + R[2, 1] * v0y + R[2, 2] * v0z + p[0] * wy - p[1] * wx
        angle = q[k]
        if w0x != 0.0 or w0y != 0.0 or w0z != 0.0:  # a revolute: Rodrigues
            s, c = math.sin(angle), math.cos(angle)
            u = (w0x, w0y, w0z)
            skew = ((0.0, -w0z, w0y), (w0z, 0.0, -w0x), (-w0y, w0x, 0.0))
            for i in range(3):
                for j in range(3):
                    square = u[i] * u[j] - (1.0 if i == j else 0.0)  # [w]× [w]×
                    Rk[i, j] = (1.0 if i == j else 0.0) + s * skew[i][j] + (1.0 - c) * square
            cx, cy, cz = w0y * v0z - w0z * v0y, w0z * v0x - w0x * v0z, w0x * v0y - w0y * v0x
            along = (w0x * v0x + w0y * v0y + w0z * v0z) * angle
            px = cx - (Rk[0, 0] * cx + Rk[0, 1] * cy + Rk[0, 2] * cz) + w0x * along
            py = cy - (Rk[1, 0] * cx + Rk[1, 1] * cy + Rk[1, 2] * cz) + w0y * along
            pz = cz - (Rk[2, 0] * cx + Rk[2, 1] * cy + Rk[2, 2] * cz) + w0z * along
        else:  # a slide
            for i in range(3):
                for j in range(3):
                    Rk[i, j] = 1.0 if i == j else 0.0
            px, py, pz = v0x * angle, v0y * angle, v0z * angle
        for i in range(3):
            p[i] += R[i, 0] * px + R[i, 1] * py + R[i, 2] * pz
        for i in range(3):
            for j in range(3):
                tmp[i, j] = R[i, 0] * Rk[0, j] + R[i, 1] * Rk[1, j] + R[i, 2] * Rk[2, j]
        for i in range(3):
            for j in range(3):
                R[i, j] = tmp[i, j]
    for i in range(3):
        pos[i] = R[i, 0] * ref_p[0] + R[i, 1] * ref_p[1] + R[i, 2] * ref_p[2] + p[i]
    for i in range(3):  # the end's rotation R ref_R, then D = Rt (R ref_R)ᵀ
        for j in range(3):
            tmp[i, j] = R[i, 0] * ref_R[0, j] + R[i, 1] * ref_R[1, j] + R[i, 2] * ref_R[2, j]
    for k in range(n):
        wx, wy, wz = W[0, k], W[1, k], W[2, k]
        J[0, k], J[1, k], J[2, k] = wx, wy, wz
        J[3, k] = V[0, k] + wy * pos[2] - wz * pos[1]
        J[4, k] = V[1, k] + wz * pos[0] - wx * pos[2]
        J[5, k] = V[2, k] + wx * pos[1] - wy * pos[0]
    for i in range(3):
        for j in range(3):
            Rk[i, j] = Rt[i, 0] * tmp[j, 0] + Rt[i, 1] * tmp[j, 1] + Rt[i, 2] * tmp[j, 2]
    D = Rk  # rotation log, as pkmkit.pose.rotation_log
    trace = D[0, 0] + D[1, 1] + D[2, 2]
    vx, vy, vz = D[2, 1] - D[1, 2], D[0, 2] - D[2, 0], D[1, 0] - D[0, 1]
    sine = 0.5 * math.sqrt(vx * vx + vy * vy + vz * vz)
    angle = math.atan2(sine, 0.5 * (trace - 1.0))
    if angle < 1e-6:
        e[0], e[1], e[2] = 0.5 * vx, 0.5 * vy, 0.5 * vz
    else:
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
    for i in range(3):
        e[3 + i] = pt[i] - pos[i]


def _kernel(
    tasks,
    screws,
    counts,
    closing,
    passive,
    springs,
    n_springs,
    c_springs,
    actuated,
    ref_p,
    ref_R,
    scale,
    limit,
    K,
    C,
    status,
    condition,
    cond_B,
):  # pragma: no cover
    n_legs = screws.shape[0]
    for p in numba.prange(tasks.shape[0]):
        cr, sr = math.cos(tasks[p, 3]), math.sin(tasks[p, 3])
        cp, sp = math.cos(tasks[p, 4]), math.sin(tasks[p, 4])
        cy, sy = math.cos(tasks[p, 5]), math.sin(tasks[p, 5])
        Rt = np.array(
            [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ]
        )
        pt = tasks[p, :3].copy()
        Kp = np.zeros((6, 6))
        Wm = np.zeros((6, 6))
        e = np.zeros(6)
        M = np.empty((6, 6))
        P = np.empty((5, 5))
        w = np.empty(6)
        A6, inv6, unit6, col6, step = (
            np.empty((6, 6)),
            np.empty((6, 6)),
            np.empty(6),
            np.empty(6),
            np.empty(6),
        )
        piv6, piv5, pos3 = np.empty(6, np.int64), np.empty(5, np.int64), np.empty(3)
        R3, Rk3, tmp3, p3 = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3)), np.empty(3)
        width = screws.shape[1]
        Wsc, Vsc, Jsc = np.empty((3, width)), np.empty((3, width)), np.empty((6, width))
        qsc = np.empty(width)
        state, first, worst_B = 0, np.nan, 1.0
        for leg in range(n_legs):
            n = counts[leg]
            q = qsc
            q[:] = 0.0
            J = Jsc
            residual = np.inf
            fresh = False  # whether J is at the current q
            for _ in range(40):
                _forward(
                    screws[leg], n, q, ref_p, ref_R, J, Rt, pt, e, R3, Rk3, tmp3, p3, Wsc, Vsc, pos3
                )
                fresh = True
                residual = 0.0
                for k in range(6):
                    residual = max(residual, abs(e[k]))
                if residual <= 1e-15:
                    break
                for r in range(6):
                    for c in range(6):
                        M[r, c] = J[r, closing[leg, c]]
                if _lu_factor(M, piv6) < 0:
                    break
                _lu_apply(M, piv6, e, step)
                for c in range(6):
                    q[closing[leg, c]] += step[c]
                fresh = False
            if not residual <= 1e-12:
                state = 1
                break
            if not fresh:
                _forward(
                    screws[leg], n, q, ref_p, ref_R, J, Rt, pt, e, R3, Rk3, tmp3, p3, Wsc, Vsc, pos3
                )
            for c in range(6):  # closing joints as rows [ω; v/L] of unit length
                norm = 0.0
                for r in range(6):
                    value = J[r, closing[leg, c]] / (scale if r >= 3 else 1.0)
                    M[c, r] = value
                    norm += value * value
                for r in range(6):
                    M[c, r] /= math.sqrt(norm)
            value = _frobenius_inverse(M, A6, piv6, unit6, col6, inv6)
            if not value <= limit:
                state, first = 2, value
                break
            for j in range(6):  # the free wrench: generalised cross product
                row = 0
                for r in range(6):
                    if r != j:
                        for c in range(5):
                            P[row, c] = J[r, passive[leg, c]]
                        row += 1
                w[j] = (1.0 if j % 2 == 0 else -1.0) * _det(P, piv5)
            wn, an, dot = 0.0, 0.0, 0.0
            for r in range(6):  # transmission: [m/L; f] against the actuator's [ω; v/L]
                wr = w[r] / scale if r < 3 else w[r]
                ar = J[r, actuated[leg]] / (scale if r >= 3 else 1.0)
                wn += wr * wr
                an += ar * ar
                dot += wr * ar
            cosine = abs(dot) / math.sqrt(wn * an) if wn * an > 0 else 0.0
            value = np.inf if cosine == 0 else 1.0 / (cosine * cosine)
            worst_B = max(worst_B, value)
            if not value <= limit:
                state, first = 2, value
                break
            energy = 0.0
            for s in range(n_springs[leg]):
                work = 0.0
                for r in range(6):
                    work += w[r] * J[r, springs[leg, s]]
                energy += c_springs[leg, s] * work * work
            if not energy > 0:
                state, first = 2, np.inf
                break
            for r in range(6):
                for c in range(6):
                    Kp[r, c] += w[r] * w[c] / energy
            norm = 0.0
            for r in range(6):
                Wm[leg, r] = w[r] / scale if r < 3 else w[r]
                norm += Wm[leg, r] * Wm[leg, r]
            for r in range(6):
                Wm[leg, r] /= math.sqrt(norm)
        status[p] = state
        cond_B[p] = np.nan if state == 1 else worst_B
        condition[p] = np.nan if state == 1 else first
        if state == 0:
            value = _frobenius_inverse(Wm, A6, piv6, unit6, col6, inv6)
            condition[p] = value
            if not value <= limit:
                state = 2
                status[p] = 2
        if state != 0:
            K[p, :, :] = np.nan
            C[p, :, :] = np.nan
            continue
        _frobenius_inverse(Kp, A6, piv6, unit6, col6, inv6)
        inverse = inv6
        for r in range(6):
            for c in range(6):
                K[p, r, c] = 0.5 * (Kp[r, c] + Kp[c, r])
                C[p, r, c] = 0.5 * (inverse[r, c] + inverse[c, r])


def _compile():
    global _compiled, _lu_factor, _lu_apply, _frobenius_inverse, _det, _forward
    if _compiled is None:
        _lu_factor, _lu_apply, _frobenius_inverse, _det, _forward = (
            numba.njit(cache=True)(f)
            for f in (_lu_factor, _lu_apply, _frobenius_inverse, _det, _forward)
        )
        _compiled = numba.njit(parallel=True, cache=True)(_kernel)
    return _compiled


def chain_kernel_evaluate(
    design: ChainDesign, tasks: np.ndarray, k_link: float | None, limit: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """K, C, status, condition and transmission condition of a chunk of task rows."""
    if not chain_kernel_applies(design):
        raise InvalidParameter(
            "engine", "kernel", f"'{design.name}': not a design the chain kernel handles"
        )
    legs = design.legs
    width = max(len(leg.joints) for leg in legs)
    screws = np.zeros((len(legs), width, 6))
    counts = np.array([len(leg.joints) for leg in legs])
    closing = np.array([leg.closing for leg in legs])
    passive = np.array([leg.indices("passive") for leg in legs])
    actuated = np.array([leg.indices("actuated")[0] for leg in legs])
    n_springs = np.array([len(design.springs(leg)) for leg in legs])
    springs = np.zeros((len(legs), width), dtype=np.int64)
    c_springs = np.zeros((len(legs), width))
    for i, leg in enumerate(legs):
        screws[i, : len(leg.joints)] = np.array(leg.screws)
        springs[i, : n_springs[i]] = design.springs(leg)
        c_springs[i, : n_springs[i]] = design.joint_stiffness(leg, k_link)
    N = len(tasks)
    K, C = np.empty((N, 6, 6)), np.empty((N, 6, 6))
    status, condition, cond_B = np.zeros(N, np.int8), np.zeros(N), np.zeros(N)
    _compile()(
        np.ascontiguousarray(tasks, dtype=float),
        screws,
        counts,
        closing,
        passive,
        springs,
        n_springs,
        c_springs,
        actuated,
        np.array(design.reference_pose.position),
        np.array(design.reference_pose.rotation),
        float(design.length_scale),
        float(limit),
        K,
        C,
        status,
        condition,
        cond_B,
    )
    return K, C, status, condition, cond_B
