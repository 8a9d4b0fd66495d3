"""The Pinocchio route for many poses of a machine without a passive leg.

The same route as :class:`~pkmkit.pinocchio.legs.PinocchioMachine`, arranged for speed:

* the seeds (:func:`~pkmkit.pinocchio.seeds.seed_joints`) are computed for all poses at
  once;
* the only per-pose work is Pinocchio's: one ``computeFrameJacobian`` per leg, whose
  joint and frame placements are read back; whether every seed closes its leg to 1e-12
  is then checked for all poses at once (Newton runs only where one does not);
* the rest is stacked NumPy over poses × legs, by the functions the single-pose route
  calls: the free wrench (:func:`~pkmkit.vjm.free_wrench`), b_i1 and b_i2,
  the checks of :mod:`pkmkit.linalg`, and the rank-1 virtual-joint stiffness of each
  leg (:func:`~pkmkit.vjm.rank_one_stiffness`).

Model and Data objects are those of the machine, reused for every pose.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..errors import InvalidParameter, PkmError
from ..kinematics.legs import solve_legs
from ..linalg import condition_A, safe_inverse, symmetric, transmission_condition
from ..pinocchio import CLOSURE_TOLERANCE, PinocchioMachine, seed_joints
from ..pose import BOOK_FROM_PINOCCHIO, rotation_rpy
from ..result import OK, SINGULAR, UNREACHABLE, BatchResult
from ..vjm import free_wrench, rank_one_stiffness

__all__ = ["PinocchioBatch"]


class PinocchioBatch:
    """Stiffness of many poses by the Pinocchio route (6-leg machines)."""

    def __init__(self, machine: PinocchioMachine) -> None:
        if machine.design.passive_leg is not None:
            raise InvalidParameter(
                "machine",
                machine.design.name,
                "the batched Pinocchio route needs a machine without passive leg",
            )
        self.machine = machine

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
        """K and C (book order) for task rows x y z roll pitch yaw (m, rad)."""
        machine, design = self.machine, self.machine.design
        limit = machine.limit if limit is None else limit
        tasks = np.asarray(tasks, dtype=float)
        N, n = len(tasks), design.n_legs
        positions = tasks[:, :3]
        rotations = rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
        status = np.zeros(N, np.int8)
        with np.errstate(invalid="ignore", divide="ignore"):
            kin = solve_legs(design, positions, rotations)
            status[~np.all(kin.H >= 0, axis=1)] = UNREACHABLE
            seeds = self.seeds(rotations, kin.theta1, kin.platform_points)
        jacobians = np.zeros((N, n, 6, 8))
        spheres_at, hookes_at = np.zeros((N, n, 3)), np.zeros((N, n, 3))
        ends = np.zeros((N, n, 4, 4))
        frame, jacobian = pin.LOCAL_WORLD_ALIGNED, pin.computeFrameJacobian
        chains = [
            (
                leg.model,
                leg.data,
                leg.frame_id,
                leg.data.oMi,
                leg.data.oMf,
                leg.sphere_joint,
                leg.hooke_joint,
            )
            for leg in machine.legs
        ]
        # Per pose and leg, only Pinocchio's work: the frame Jacobian at the seed (which
        # also places the joints and the end frame), and the placements read back.
        rows = np.flatnonzero(status == OK)
        for p in rows:
            for i, (model, data, frame_id, oMi, oMf, sphere, hooke) in enumerate(chains):
                jacobians[p, i] = jacobian(model, data, seeds[p, i], frame_id, frame)
                ends[p, i] = oMf[frame_id].homogeneous
                spheres_at[p, i] = oMi[sphere].translation
                hookes_at[p, i] = oMi[hooke].translation
        # Does each seed close its leg on the platform? Checked for all at once: the end
        # frame's placement against the pose, to the closure tolerance; Newton where not.
        gap_p = np.linalg.norm(ends[rows, :, :3, 3] - positions[rows, None, :], axis=-1)
        gap_R = np.linalg.norm(ends[rows, :, :3, :3] - rotations[rows, None], axis=(-2, -1))
        for p, i in zip(
            *np.nonzero(~((gap_p <= CLOSURE_TOLERANCE) & (gap_R <= CLOSURE_TOLERANCE)))
        ):
            p = rows[p]
            leg = machine.legs[i]
            try:
                _, _, J = machine.close_leg(leg, pin.SE3(rotations[p], positions[p]), seeds[p, i])
            except PkmError:
                status[p] = UNREACHABLE
                continue
            jacobians[p, i] = J
            spheres_at[p, i] = leg.data.oMi[leg.sphere_joint].translation
            hookes_at[p, i] = leg.data.oMi[leg.hooke_joint].translation
        link2 = spheres_at - hookes_at
        J = jacobians[:, :, BOOK_FROM_PINOCCHIO]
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
            condition = condition_A(wrench, design.platform_radius, status == OK)
            status[(status == OK) & ~(condition <= limit)] = SINGULAR
            ok = status == OK
            C, _ = safe_inverse(K, ok)
        K[~ok], C[~ok] = np.nan, np.nan
        unreachable = status == UNREACHABLE
        condition[unreachable], cond_B[unreachable] = np.nan, np.nan
        return BatchResult(
            design.name, k_link, tasks, symmetric(K), symmetric(C), status, condition, cond_B
        )
