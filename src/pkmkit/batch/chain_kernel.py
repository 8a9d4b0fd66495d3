"""A compiled kernel (numba) of the screw route for chain designs whose legs all follow
the platform with six closing joints, five of them passive (one free wrench per leg,
one actuated joint): the Gough–Stewart platform, the Hexaglide, rus6 as chains.

Pose by pose it does what :mod:`pkmkit.batch.screw` does: each leg closed on the pose,
its free wrench, the checks of :mod:`pkmkit.statics.kinetostatics` (Frobenius conditions
of the dimensionless closing joints and of the legs' wrenches, each leg's transmission)
and K = Σ w wᵀ / (wᵀ J_θ C_θ J_θᵀ w), C = K⁻¹. It is a deliberate second copy of those
formulas; the tests hold it to the single-pose screw route to 1e-12.

Legs come in two kinds (:mod:`pkmkit.batch.leg_classes`). Struts, carriage legs and
crank legs have closed forms (:mod:`pkmkit.batch.closed_legs`), computed for blocks of
:data:`~pkmkit.batch.closed_lanes.LANES` poses at once, in lanes. Every other leg is
closed by Newton (:mod:`pkmkit.batch.chain_newton`). A machine whose six legs all have
closed forms takes :data:`~pkmkit.batch.closed_lanes.lanes_kernel`, in lanes from end
to end; a machine with a Newton leg takes this module's kernel, pose by pose after its
closed-form legs. C comes from the inverse that the legs' wrench condition needs anyway
(:func:`_write_K_C`).
"""

from __future__ import annotations

import math

import numpy as np

from ..design.chain import ChainDesign
from ..errors import InvalidParameter
from ..kinematics.limits import allowed_readings, platform_joints
from ..kinematics.screws import chain_forward_batch
from ..spatial.pose import rotation_log
from ..statics.result import FREE_MOTION, NOT_FINITE, OK, OUT_OF_RANGE, SINGULAR, UNREACHABLE
from .chain_forward import below_base, rotation_error
from .chain_newton import newton_leg, newton_scratch
from .closed_lanes import LANES, RES, closed_block, fill_block, lanes_kernel
from .compiled import frobenius_inverse6, inlined, numba
from .first_step import packed_curvature
from .lane_tail import CFG, NLEGS, POSE_ROWS
from .leg_classes import LEG_GENERIC, closed_form_legs, leg_springs
from .memo import per_design
from .scaffold import CURVATURE_STEP, kernel, mark_failed, run_in_threads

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


@inlined
def _write_K_C(p, Kp, inverse, g, inverse_scale, K, C):  # pragma: no cover - compiled by numba
    """K (from its upper triangle Kp) and C of pose p. K = Σ w wᵀ / e over the legs, so
    with the rows Σ w / n of the legs' wrenches Wm (Σ the scaling of moments by 1/L),
    C = K⁻¹ = Σ Wm⁻¹ diag(e / n²) Wm⁻ᵀ Σ: the inverse of the condition check
    (``inverse``) serves C too, and is better conditioned than K's own (κ(Wm) against
    about κ(Wm)²); ``g`` holds each leg's e / n². False where K or C is not finite."""
    finite = True
    for r in range(6):
        sr = inverse_scale if r < 3 else 1.0
        for c in range(r, 6):
            sc = inverse_scale if c < 3 else 1.0
            total = 0.0
            for i in range(6):
                total += inverse[r, i] * g[i] * inverse[c, i]
            K[p, r, c] = K[p, c, r] = Kp[r, c]
            C[p, r, c] = C[p, c, r] = total * sr * sc
            finite = finite and math.isfinite(Kp[r, c]) and math.isfinite(C[p, r, c])
    return finite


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
    kinds,
    pars,
    c_line,
    moving,
    n_moving,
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
    A6, inv6, piv6 = np.empty((6, 6)), np.empty((6, 6)), np.empty(6, np.int64)
    e0, w, pt, D3 = np.empty(6), np.empty(6), np.empty(3), np.empty((3, 3))
    g = np.empty(6)  # each leg's e / n² (below)
    scratch = newton_scratch(width)
    poses, res = np.empty(POSE_ROWS * LANES), np.empty(n_legs * RES * LANES)
    generic = False
    for leg in range(n_legs):
        generic = generic or kinds[leg] == LEG_GENERIC
    for start in range(lo, hi, LANES):
        n = min(LANES, hi - start)
        fill_block(tasks, start, n, Rt, scale, poses)
        for leg in range(n_legs):
            if kinds[leg] != LEG_GENERIC:
                closed_block(
                    kinds[leg],
                    pars[leg],
                    c_line[leg : leg + 1],
                    moving[leg],
                    n_moving[leg],
                    poses,
                    n,
                    res,
                    leg * RES * LANES,
                )
        for lane in range(n):
            p = start + lane
            for i in range(3):
                pt[i] = poses[(9 + i) * LANES + lane]
                for j in range(3):
                    Rt[i, j] = poses[(3 * i + j) * LANES + lane]
            Kp[:, :] = 0.0
            if generic:
                # Every chain ends on the platform's reference frame at q = 0, so the
                # first Newton step of every leg starts from one error e0, and needs no
                # forward pass.
                rotation_error(Rt, ref_R, e0, D3)
                for i in range(3):
                    e0[3 + i] = pt[i] - ref_p[i]
            first, worst_B = np.nan, 1.0
            finite = poses[13 * LANES + lane] > 0.5
            state = OK if finite and not below_base(pt, Rt, tips) else UNREACHABLE
            for leg in range(n_legs if state == OK else 0):
                if kinds[leg] != LEG_GENERIC:
                    at = leg * RES * LANES + lane
                    code = int(res[at])
                    value, value_B = res[at + LANES], res[at + 2 * LANES]
                    energy = res[at + 3 * LANES]
                    for r in range(6):
                        w[r] = res[at + (4 + r) * LANES]
                else:
                    code, value, value_B, energy = newton_leg(
                        screws[leg],
                        counts[leg],
                        closing[leg],
                        springs[leg],
                        n_springs[leg],
                        c_springs[leg],
                        actuated[leg],
                        ref_p,
                        ref_R,
                        first_step[leg],
                        curvature[leg],
                        readings[leg],
                        Rt,
                        pt,
                        e0,
                        inverse_scale,
                        scratch,
                        w,
                    )
                if code != OK:
                    state = code
                    break
                if not value <= limit:
                    state, first = SINGULAR, value
                    break
                worst_B = value_B if value_B > worst_B else worst_B  # as lane_tail
                if not value_B <= limit:
                    state, first = SINGULAR, value_B
                    break
                if not energy > 0:
                    state, first = SINGULAR, np.inf
                    break
                weight = 1.0 / energy
                for r in range(6):  # the upper triangle
                    for c in range(r, 6):
                        Kp[r, c] += w[r] * w[c] * weight
                norm = 0.0
                for r in range(6):
                    Wm[leg, r] = w[r] * inverse_scale if r < 3 else w[r]
                    norm += Wm[leg, r] * Wm[leg, r]
                inverse_norm = 1.0 / math.sqrt(norm)
                for r in range(6):
                    Wm[leg, r] *= inverse_norm
                g[leg] = energy * inverse_norm * inverse_norm
            status[p] = state
            reached = state != UNREACHABLE and state != OUT_OF_RANGE
            cond_B[p] = worst_B if reached else np.nan
            condition[p] = first if reached else np.nan
            if state == OK:
                value = frobenius_inverse6(Wm, A6, piv6, inv6)
                condition[p] = value
                if not value <= limit:
                    state = FREE_MOTION
            if state == OK and not _write_K_C(p, Kp, inv6, g, inverse_scale, K, C):
                state = NOT_FINITE  # as the NumPy route marks it
            if state != OK:
                mark_failed(status, K, C, p, state, True)


_poses_compiled = kernel(_poses, "chain (Newton legs)", 26.0)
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


def _settings(design: ChainDesign, limit: float, tips: np.ndarray) -> np.ndarray:
    """The tail's settings in lanes (:data:`~pkmkit.batch.lane_tail.CFG`)."""
    cfg = np.zeros(CFG)
    cfg[0], cfg[1] = 1.0 / float(design.length_scale), float(limit)
    cfg[2:] = tips.ravel()
    return cfg


def chain_kernel_evaluate(
    design: ChainDesign,
    tasks: np.ndarray,
    k_link: float | None,
    limit: float,
    closed_forms: bool = True,
    out: tuple[np.ndarray, ...] | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """K, C, status, condition and transmission condition of a chunk of task rows; legs
    of :mod:`pkmkit.batch.leg_classes` in closed form (``closed_forms``, else all by
    Newton); written into ``out`` (those five arrays, C-contiguous) where given."""
    if not chain_kernel_applies(design):
        raise InvalidParameter(
            "engine", "kernel", f"'{design.name}': not a design the chain kernel handles"
        )
    kinds, pars, _ = closed_form_legs(design)
    if not closed_forms:
        kinds = np.zeros_like(kinds)
    c_line, moving, n_moving = leg_springs(design, k_link)
    N = len(tasks)
    if out is None:
        out = np.empty((N, 6, 6)), np.empty((N, 6, 6)), np.zeros(N, np.int8)
        out += (np.zeros(N), np.zeros(N))
    K, C, status, condition, cond_B = out
    rows = np.ascontiguousarray(tasks, dtype=float)
    if len(design.legs) == NLEGS and (kinds != LEG_GENERIC).all():
        run_in_threads(
            lanes_kernel,
            N,
            rows,
            kinds,
            pars,
            c_line,
            moving,
            n_moving,
            float(design.length_scale),
            _settings(design, limit, platform_joints(design)),
            K.reshape(-1),
            C.reshape(-1),
            status,
            condition,
            cond_B,
        )
        return K, C, status, condition, cond_B
    run_in_threads(
        _poses_compiled,
        N,
        rows,
        *_newton_legs(design, k_link),
        kinds,
        pars,
        c_line,
        moving,
        n_moving,
        float(design.length_scale),
        float(limit),
        *_limits(design, max(len(leg.joints) for leg in design.legs)),
        K,
        C,
        status,
        condition,
        cond_B,
    )
    return K, C, status, condition, cond_B


def _newton_legs(design: ChainDesign, k_link: float | None) -> tuple[np.ndarray, ...]:
    """What the kernel's Newton needs of the legs, as arrays (rows padded to the longest
    leg): screws, joint counts, closing and actuated joints, springs and their
    compliances, the reference pose, and the second-order first steps."""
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
    reference = design.reference_pose
    ref_p, ref_R = np.array(reference.position), np.array(reference.rotation)
    fixed = (screws, counts, closing, springs, n_springs, c_springs, actuated, ref_p, ref_R)
    return (*fixed, *_first_steps(design))


chain_kernel_evaluate.checks_itself = True  # type: ignore[attr-defined]
chain_kernel_evaluate.writes_into = True  # type: ignore[attr-defined]
"""It marks non-finite task rows and results itself, and writes into given arrays
(:mod:`pkmkit.batch.chunks`)."""
