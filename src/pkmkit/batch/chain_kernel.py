"""A compiled kernel (numba) of the screw route for chain designs whose legs all follow
the platform with six closing joints, five of them passive (one free wrench per leg,
one actuated joint): the Gough–Stewart platform, the Hexaglide, rus6 as chains.

Pose by pose and in parallel it does what :mod:`pkmkit.batch.screw` does: each leg
closed by Newton on SE(3) from the reference (the product of exponentials of
:mod:`pkmkit.kinematics.screws`), its free wrench (reciprocal to the passive
columns: a column of the inverse of the closing joints' matrix, which the condition
check inverts anyway), the checks of :mod:`pkmkit.statics.kinetostatics` (Frobenius conditions of the
dimensionless closing joints and of the legs' wrenches, each leg's transmission) and
K = Σ w wᵀ / (wᵀ J_θ C_θ J_θᵀ w), C = K⁻¹. It is a deliberate second copy of those
formulas; the tests hold it to the single-pose screw route to 1e-12.

What makes it fast (about 9 µs per pose and core for the Gough–Stewart platform, against
22 µs for a plain transcription): every chain ends on the platform's reference frame at
q = 0, so each leg's first Newton step is precomputed to second order (J⁻¹ and the
curvature of the leg's kinematics at the reference, applied to one pose error shared by
all legs), which leaves three forward passes a leg instead of four; the joints' sines
and cosines follow the Newton steps by the angle-sum formulas; scratch space is
allocated once per chunk of poses; the 6×6 inverses solve all columns in one
row-oriented pass; scales are applied as multiplications by reciprocals.
"""

from __future__ import annotations

import math

import numpy as np

from ..design.chain import ChainDesign
from ..errors import InvalidParameter
from ..kinematics.limits import allowed_readings, platform_joints
from ..kinematics.screws import chain_forward_batch
from ..spatial.pose import rotation_log
from ..statics.result import FREE_MOTION, OK, OUT_OF_RANGE, SINGULAR, UNREACHABLE
from .chain_forward import below_base, forward_into, out_of_range, rotation_error, sincos_step
from .compiled import frobenius_inverse6, lu_factor6, lu_solve6, numba, rotation_rpy_into
from .first_step import packed_curvature, second_order_step
from .memo import per_design
from .scaffold import (
    CLOSURE_EXACT,
    CURVATURE_STEP,
    NEWTON_ITERATIONS,
    NEWTON_TOLERANCE,
    kernel,
    mark_failed,
    run_in_threads,
)

__all__ = ["chain_kernel_applies", "chain_kernel_evaluate"]


def chain_kernel_applies(design: ChainDesign) -> bool:
    """True for a chain design the kernel handles (module docstring), with numba."""
    if numba is None or design.constrained or design.dof != 6 or design.has_cones:
        return False  # cones are checked by the NumPy route
    return all(
        len(leg.closing) == 6
        and len(leg.indices("passive")) == 5
        and len(leg.indices("actuated")) == 1
        for leg in design.legs
    )


def _poses(
    lo,
    hi,
    tasks,
    screws,
    counts,
    closing,
    springs,
    n_springs,
    c_springs,
    actuated,
    ref_p,
    ref_R,
    first_step,
    curvature,
    scale,
    limit,
    readings,
    tips,
    K,
    C,
    status,
    condition,
    cond_B,
):  # pragma: no cover
    n_legs, width = screws.shape[0], screws.shape[1]
    inverse_scale = 1.0 / scale
    # scratch space once per chunk of poses
    Rt, Kp, Wm = np.empty((3, 3)), np.empty((6, 6)), np.empty((6, 6))
    M, A6, inv6 = np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6))
    e, e0, w, step = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    piv6, pt = np.empty(6, np.int64), np.empty(3)
    end3, D3, J = np.empty((3, 3)), np.empty((3, 3)), np.empty((6, width))
    q, sin_q, cos_q = np.empty(width), np.empty(width), np.empty(width)
    for p in range(lo, hi):
        rotation_rpy_into(Rt, tasks[p, 3], tasks[p, 4], tasks[p, 5])
        for i in range(3):
            pt[i] = tasks[p, i]
        Kp[:, :] = 0.0
        # Every chain ends on the platform's reference frame at q = 0, so the first
        # Newton step of every leg starts from one error e0, and needs no forward pass.
        rotation_error(Rt, ref_R, e0, D3)
        for i in range(3):
            e0[3 + i] = pt[i] - ref_p[i]
        first, worst_B = np.nan, 1.0
        state = UNREACHABLE if below_base(pt, Rt, tips) else OK  # never a result
        for leg in range(n_legs if state == OK else 0):
            n = counts[leg]
            for k in range(q.size):  # q = 0 (an explicit loop: no slice views)
                q[k], sin_q[k], cos_q[k] = 0.0, 0.0, 1.0
            second_order_step(first_step[leg], curvature[leg], e0, 6, w, step)
            for c in range(6):
                sincos_step(q, sin_q, cos_q, closing[leg, c], step[c])
            residual = np.inf
            for _ in range(NEWTON_ITERATIONS):
                forward_into(screws[leg], n, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3)
                residual = 0.0
                for k in range(6):
                    residual = max(residual, abs(e[k]))
                if residual <= CLOSURE_EXACT:
                    break
                for r in range(6):
                    for c in range(6):
                        M[r, c] = J[r, closing[leg, c]]
                if not lu_factor6(M, piv6):
                    break
                lu_solve6(M, piv6, e, step)
                for c in range(6):
                    sincos_step(q, sin_q, cos_q, closing[leg, c], step[c])
            if not residual <= NEWTON_TOLERANCE:
                state = UNREACHABLE
                break
            if out_of_range(readings[leg], n, q):
                state = OUT_OF_RANGE
                break
            if residual > CLOSURE_EXACT:  # J is from before the last step
                forward_into(screws[leg], n, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3)
            for c in range(6):  # closing joints as rows [ω; v/L] of unit length
                norm = 0.0
                for r in range(6):
                    value = J[r, closing[leg, c]] * (inverse_scale if r >= 3 else 1.0)
                    M[c, r] = value
                    norm += value * value
                inverse_norm = 1.0 / math.sqrt(norm)
                for r in range(6):
                    M[c, r] *= inverse_norm
            value = frobenius_inverse6(M, A6, piv6, inv6)
            if not value <= limit:
                state, first = SINGULAR, value
                break
            # The free wrench is reciprocal to the five passive twists: the actuated
            # joint's column of M⁻¹ (rows [ω; v/L] of the closing joints), back in
            # [m; f] units. Its scale and sign drop out of everything below.
            for r in range(6):
                w[r] = inv6[r, actuated[leg]] * (inverse_scale if r >= 3 else 1.0)
            wn, an, dot = 0.0, 0.0, 0.0
            for r in range(6):  # transmission: [m/L; f] against the actuator's [ω; v/L]
                wr = w[r] * inverse_scale if r < 3 else w[r]
                ar = M[actuated[leg], r]
                wn += wr * wr
                an += ar * ar
                dot += wr * ar
            cosine = abs(dot) / math.sqrt(wn * an) if wn * an > 0 else 0.0
            value = np.inf if cosine == 0 else 1.0 / (cosine * cosine)
            worst_B = max(worst_B, value)
            if not value <= limit:
                state, first = SINGULAR, value
                break
            energy = 0.0
            for s in range(n_springs[leg]):
                work = 0.0
                for r in range(6):
                    work += w[r] * J[r, springs[leg, s]]
                energy += c_springs[leg, s] * work * work
            if not energy > 0:
                state, first = SINGULAR, np.inf
                break
            weight = 1.0 / energy
            for r in range(6):
                for c in range(6):
                    Kp[r, c] += w[r] * w[c] * weight
            norm = 0.0
            for r in range(6):
                Wm[leg, r] = w[r] * inverse_scale if r < 3 else w[r]
                norm += Wm[leg, r] * Wm[leg, r]
            inverse_norm = 1.0 / math.sqrt(norm)
            for r in range(6):
                Wm[leg, r] *= inverse_norm
        status[p] = state
        reached = state != UNREACHABLE and state != OUT_OF_RANGE
        cond_B[p] = worst_B if reached else np.nan
        condition[p] = first if reached else np.nan
        if state == OK:
            value = frobenius_inverse6(Wm, A6, piv6, inv6)
            condition[p] = value
            if not value <= limit:
                state = FREE_MOTION
        if state != OK:
            mark_failed(status, K, C, p, state, True)
            continue
        frobenius_inverse6(Kp, A6, piv6, inv6)
        for r in range(6):
            for c in range(6):
                K[p, r, c] = 0.5 * (Kp[r, c] + Kp[c, r])
                C[p, r, c] = 0.5 * (inv6[r, c] + inv6[c, r])


_poses_compiled = kernel(_poses, "chain", 9.0)
"""The kernel: poses ``lo`` to ``hi`` - 1, compiled once (see
:mod:`pkmkit.batch.scaffold`), run on threads by ``run_in_threads``."""


@per_design
def _first_steps(design: ChainDesign) -> tuple[np.ndarray, np.ndarray]:
    """Each leg's first Newton step from q = 0 (where its end is on the platform's
    reference frame) to order two, in the pose coordinates ψ(q) = [log(R R_refᵀ);
    o − o_ref] of its end: J⁻¹ (J the closing joints' twists at the platform centre,
    6×6) and ½ J⁻¹ H (H the second derivatives of ψ by the closing joints, by central
    second differences), packed as :func:`pkmkit.batch.first_step.packed_curvature`."""
    reference, h = design.reference_pose, CURVATURE_STEP
    first_step = np.empty((len(design.legs), 6, 6))
    curvature = np.empty((len(design.legs), 21, 6))  # the 21 pairs a ≤ b
    signs = np.array([[1, 1], [1, -1], [-1, 1], [-1, -1]], dtype=float)
    weights = np.array([1.0, -1.0, -1.0, 1.0])
    for i, leg in enumerate(design.legs):
        twists = np.array(leg.screws)[list(leg.closing)]
        at_centre = np.hstack(
            [twists[:, :3], twists[:, 3:] + np.cross(twists[:, :3], reference.position)]
        )
        first_step[i] = np.linalg.inv(at_centre.T)
        q = np.zeros((6, 6, 4, len(leg.joints)))  # (a, b, corner, joint)
        for a, joint_a in enumerate(leg.closing):
            for b, joint_b in enumerate(leg.closing):
                q[a, b, :, joint_a] += h * signs[:, 0]
                q[a, b, :, joint_b] += h * signs[:, 1]
        position, rotation, _ = chain_forward_batch(leg, q, reference)
        psi = np.concatenate(
            [
                rotation_log(rotation @ reference.rotation.T),
                position - reference.position,
            ],
            axis=-1,
        )
        H = np.einsum("abck,c->kab", psi, weights) / (4 * h * h)
        curvature[i] = packed_curvature(first_step[i], H)
    return first_step, curvature


def _limits(design: ChainDesign, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Each joint's home reading and the readings allowed (±inf where it has no range),
    as :func:`~pkmkit.kinematics.limits.check_ranges` takes them, and each leg's platform
    joint in the platform's reference frame."""
    readings = np.empty((len(design.legs), width, 3))
    readings[..., 0], readings[..., 1], readings[..., 2] = 0.0, -np.inf, np.inf
    for i, leg in enumerate(design.legs):
        for k, joint in enumerate(leg.joints):
            readings[i, k, 0] = joint.home
            if joint.range is not None:
                readings[i, k, 1:] = allowed_readings(joint)
    return readings, platform_joints(design)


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
    actuated = np.array([leg.closing.index(leg.indices("actuated")[0]) for leg in legs])
    n_springs = np.array([len(design.springs(leg)) for leg in legs])
    springs = np.zeros((len(legs), width), dtype=np.int64)
    c_springs = np.zeros((len(legs), width))
    for i, leg in enumerate(legs):
        screws[i, : len(leg.joints)] = np.array(leg.screws)
        springs[i, : n_springs[i]] = design.springs(leg)
        c_springs[i, : n_springs[i]] = design.joint_compliances(leg, k_link)
    first_step, curvature = _first_steps(design)
    readings, tips = _limits(design, width)
    N = len(tasks)
    K, C = np.empty((N, 6, 6)), np.empty((N, 6, 6))
    status, condition, cond_B = np.zeros(N, np.int8), np.zeros(N), np.zeros(N)
    run_in_threads(
        _poses_compiled,
        N,
        np.ascontiguousarray(tasks, dtype=float),
        screws,
        counts,
        closing,
        springs,
        n_springs,
        c_springs,
        actuated,
        np.array(design.reference_pose.position),
        np.array(design.reference_pose.rotation),
        first_step,
        curvature,
        float(design.length_scale),
        float(limit),
        readings,
        tips,
        K,
        C,
        status,
        condition,
        cond_B,
    )
    return K, C, status, condition, cond_B
