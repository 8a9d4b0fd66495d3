"""The Pinocchio route for many poses of an R-U-S machine, with or without a passive leg.

The same route as :class:`~pkmkit.pinocchio.legs.PinocchioMachine`, arranged for speed:

* the seeds (:func:`~pkmkit.pinocchio.seeds.seed_joints`) are computed for all poses at
  once;
* the only per-pose work is Pinocchio's: one ``computeFrameJacobian`` per leg, and its
  end frame's placement read back; whether every seed closes its leg to 1e-12 is then
  checked for all poses at once (Newton runs only where one does not);
* link 2 (Hooke centre to sphere centre), which scales the leg's row of A, is where
  the axes of those joints' Jacobian columns meet;
* the rest is stacked NumPy over poses × legs, by the functions the single-pose route
  calls: the free wrench (:func:`~pkmkit.statics.vjm.free_wrench`), b_i1 and b_i2,
  the checks of :mod:`pkmkit.numerics.linalg`, and the rank-1 virtual-joint stiffness of each
  leg (:func:`~pkmkit.statics.vjm.rank_one_stiffness`).

Model and Data objects are those of the machine, reused for every pose.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..errors import PkmError
from ..kinematics.legs import solve_legs
from ..kinematics.platform import solve_passive_leg
from ..numerics.linalg import (
    condition_A,
    condition_AJ,
    safe_inverse,
    symmetric,
    transmission_condition,
)
from ..pinocchio import CLOSURE_TOLERANCE, PinocchioMachine, seed_joints
from ..spatial.pose import BOOK_FROM_PINOCCHIO, rotation_rpy
from ..statics.result import FREE_MOTION, OK, SINGULAR, UNREACHABLE, BatchResult
from ..statics.vjm import free_wrench, rank_one_stiffness

__all__ = ["CHUNK", "PinocchioBatch"]

CHUNK = 2048
"""Poses evaluated together by :meth:`PinocchioBatch.stiffness`."""


class PinocchioBatch:
    """Stiffness of many poses by the Pinocchio route (R-U-S machines, with or without a
    passive leg)."""

    def __init__(self, machine: PinocchioMachine) -> None:
        self.machine = machine

    def passive_forward(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The passive leg's URDF model at rows of joint values (N, 6): platform
        positions (N, 3), rotations (N, 3, 3) and J'_{n+1} (N, 6, 6; book order), as
        :func:`pkmkit.kinematics.platform.solve_passive_leg` takes them. One Pinocchio
        frame Jacobian per row (it places the end frame too), read back in place."""
        m = self.machine.passive.model
        model, data, frame_id, joints = m.model, m.data, m.frame_id, m.joints
        q = np.asarray(q, dtype=float).reshape(-1, 6)
        positions, rotations = np.empty((len(q), 3)), np.empty((len(q), 3, 3))
        jacobians = np.empty((len(q), 6, model.nv))
        q_model = np.zeros(model.nq)
        frame, jacobian = pin.LOCAL_WORLD_ALIGNED, pin.computeFrameJacobian
        placement = data.oMf[frame_id]  # a reference into Data, which each call updates
        for row in range(len(q)):
            q_model[joints] = q[row]
            jacobians[row] = jacobian(model, data, q_model, frame_id, frame)
            positions[row], rotations[row] = placement.translation, placement.rotation
        return positions, rotations, jacobians[:, BOOK_FROM_PINOCCHIO][..., joints]

    def seeds(self, rotations: np.ndarray, theta1: np.ndarray, spheres: np.ndarray) -> np.ndarray:
        """Joint values (N, legs, 8) putting every leg on the analytic IK."""
        machine = self.machine
        return np.stack(
            [
                seed_joints(
                    leg, machine.seed_frames[leg.number], rotations, theta1[:, i], spheres[:, i]
                )
                for i, leg in enumerate(machine.legs)
            ],
            axis=1,
        )

    def stiffness(
        self, tasks: np.ndarray, k_link: float | None = None, limit: float | None = None
    ) -> BatchResult:
        """K (None for rigid links with a passive leg) and C (book order) for rows of
        the design's task coordinates (m, rad), :data:`CHUNK` rows at a time (the
        stacks of a chunk, some 10 MB, stay in memory that the allocator reuses)."""
        design = self.machine.design
        tasks = np.asarray(tasks, dtype=float).reshape(-1, design.dof)
        if len(tasks) <= CHUNK:
            return self._chunk(tasks, k_link, limit)
        return BatchResult.joined(
            [self._chunk(tasks[i : i + CHUNK], k_link, limit) for i in range(0, len(tasks), CHUNK)]
        )

    def _chunk(self, tasks: np.ndarray, k_link: float | None, limit: float | None) -> BatchResult:
        machine, design = self.machine, self.machine.design
        limit = machine.limit if limit is None else limit
        N, n = len(tasks), design.n_legs
        status = np.zeros(N, np.int8)
        constraining = design.passive_leg
        if constraining is None:
            positions = tasks[:, :3]
            rotations = rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
        else:  # the passive leg closed by Newton on its URDF model, all poses at once
            solution = solve_passive_leg(design, tasks, self.passive_forward)
            status[~solution.reached] = UNREACHABLE
            positions, rotations, J_prime = (
                solution.positions,
                solution.rotations,
                solution.jacobian,
            )
        with np.errstate(invalid="ignore", divide="ignore"):
            kin = solve_legs(design, positions, rotations)
            status[~np.all(kin.H >= 0, axis=1)] = UNREACHABLE
            seeds = self.seeds(rotations, kin.theta1, kin.platform_points)
        jacobians = np.zeros((N, n, 6, 8))
        ends = np.zeros((N, n, 4, 4))
        frame, jacobian = pin.LOCAL_WORLD_ALIGNED, pin.computeFrameJacobian
        # the end frames' placements: references into each leg's Data, which every
        # frame Jacobian updates (a look-up into oMf per pose would cost more)
        chains = [
            (leg.model, leg.data, leg.frame_id, leg.data.oMf[leg.frame_id]) for leg in machine.legs
        ]
        # Per pose and leg, only Pinocchio's work: the frame Jacobian at the seed (which
        # also places the joints and the end frame), and the placements read back.
        rows = np.flatnonzero(status == OK)
        for i, (model, data, frame_id, placement) in enumerate(chains):
            J_leg, end_leg, seeds_leg = jacobians[:, i], ends[:, i], seeds[:, i]
            for p in rows:
                J_leg[p] = jacobian(model, data, seeds_leg[p], frame_id, frame)
                end_leg[p] = placement.homogeneous
        # Does each seed close its leg on the platform? Checked for all at once: the end
        # frame's placement against the pose, to the closure tolerance; Newton where not.
        gap_p = np.linalg.norm(ends[rows, :, :3, 3] - positions[rows, None, :], axis=-1)
        gap_R = np.linalg.norm(ends[rows, :, :3, :3] - rotations[rows, None], axis=(-2, -1))
        # |log6| of the small gap: the translation and the angle, ‖ΔR‖_F / √2.
        closed = gap_p**2 + 0.5 * gap_R**2 <= CLOSURE_TOLERANCE**2
        for p, i in zip(*np.nonzero(~closed)):
            p = rows[p]
            leg = machine.legs[i]
            try:
                _, _, J = machine.close_leg(leg, pin.SE3(rotations[p], positions[p]), seeds[p, i])
            except PkmError:
                status[p] = UNREACHABLE
                continue
            jacobians[p, i] = J
        J = jacobians[:, :, BOOK_FROM_PINOCCHIO]
        # Link 2 runs from the Hooke centre to the sphere's: each is where the axes of
        # its joint's columns meet, read off Pinocchio's Jacobian (module docstring).
        first = machine.legs[0]
        hooke, sphere = first.passive[0], first.passive[2]
        link2 = _axes_meet(J[..., hooke], J[..., hooke + 1]) - _axes_meet(
            J[..., sphere], J[..., sphere + 1]
        )
        legs = machine.legs
        with np.errstate(invalid="ignore", divide="ignore"):
            # Same joint indices in every leg: (N, n, 6, 5) passive, (N, n, 6, 3) springs.
            wrench, passive = free_wrench(J[..., legs[0].passive], link2)
            status[(status == OK) & ~np.all(passive <= limit, axis=1)] = SINGULAR
            b1 = np.einsum("pni,pni->pn", wrench, J[..., legs[0].actuated[0]])
            cond_B = transmission_condition(b1, design.link1_lengths, design.link2_lengths)
            cond_B = cond_B.max(axis=1)
            status[(status == OK) & ~(cond_B <= limit)] = SINGULAR
            springs = J[..., legs[0].actuated + legs[0].virtual]
            link = 0.0 if k_link is None else 1.0 / k_link
            c = np.stack(
                [1.0 / design.actuator_stiffnesses, np.full(n, link), np.full(n, link)], axis=1
            )
            K = rank_one_stiffness(wrench, springs, c).sum(axis=1)
            if constraining is None:
                condition = condition_A(wrench, design.platform_radius, status == OK)
            else:
                J_real = J_prime[..., constraining.real]
                J_virtual = J_prime[..., constraining.virtual]
                condition = condition_AJ(wrench, J_real, status == OK)
            status[(status == OK) & ~(condition <= limit)] = FREE_MOTION
            ok = status == OK
            if constraining is None:
                C, _ = safe_inverse(K, ok)
            else:
                K, C = _constrained(K, J_prime, J_real, J_virtual, constraining, k_link, ok)
        if K is not None:
            K[~ok] = np.nan
        C[~ok] = np.nan
        unreachable = status == UNREACHABLE
        condition[unreachable], cond_B[unreachable] = np.nan, np.nan
        return BatchResult(
            design.name,
            k_link,
            tasks,
            None if K is None else symmetric(K),
            symmetric(C),
            status,
            condition,
            cond_B,
        )


def _axes_meet(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """P − o for two revolute columns a, b (..., 6; [ω; v] at the frame origin P) whose
    axes meet at o: the r with ω × r = v for both (v = ω × (P − o))."""
    wa, va, wb, vb = a[..., :3], a[..., 3:], b[..., :3], b[..., 3:]
    with np.errstate(invalid="ignore", divide="ignore"):  # poses not computed: NaN
        r0 = np.cross(va, wa) / np.einsum("...i,...i->...", wa, wa)[..., None]  # ⟂ ω_a
        normal = np.cross(wb, wa)
        alpha = np.einsum("...i,...i->...", vb - np.cross(wb, r0), normal) / np.einsum(
            "...i,...i->...", normal, normal
        )
    return r0 + alpha[..., None] * wa


def _constrained(K_legs, J_prime, J_real, J_virtual, passive, k_link, ok):
    """K and C of legs K_legs (N, 6, 6) constrained by the passive leg, stacked:
    :func:`pkmkit.statics.vjm.constrained_compliance` (C = J_r K_rr⁻¹ J_rᵀ + N C_v Nᵀ) and, with
    flexible links, K_legs plus the passive leg's J'⁻ᵀ diag(k at virtual joints) J'⁻¹."""
    T = np.swapaxes
    K_rr = T(J_real, -1, -2) @ K_legs @ J_real
    inverse, _ = safe_inverse(K_rr, ok)
    G = J_real @ inverse  # J_r K_rr⁻¹
    C = G @ T(J_real, -1, -2)
    if k_link is None:
        return None, C
    N_v = J_virtual - G @ (T(J_real, -1, -2) @ K_legs @ J_virtual)
    C = C + (N_v / k_link) @ T(N_v, -1, -2)
    J_inv, _ = safe_inverse(J_prime, ok)
    stiffness = np.array([0.0 if j.role == "real" else k_link for j in passive.joints])
    return K_legs + (T(J_inv, -1, -2) * stiffness) @ J_inv, C
