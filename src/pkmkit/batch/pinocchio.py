"""The Pinocchio route for many poses of a machine without a passive leg.

The same route as :class:`~pkmkit.pinocchio.legs.PinocchioMachine`, arranged for speed:

* the seeds (:func:`~pkmkit.pinocchio.seeds.seed_joints`) are computed for all poses at
  once;
* the only per-pose work is Pinocchio's: one ``computeFrameJacobian`` and one closure
  check per leg (Newton runs only if the seed does not already close to 1e-12);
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
        link2 = np.zeros((N, n, 3))
        frame, tolerance = pin.LOCAL_WORLD_ALIGNED, CLOSURE_TOLERANCE**2
        jacobian, placement, log6, se3 = (
            pin.computeFrameJacobian,
            pin.updateFramePlacement,
            pin.log6,
            pin.SE3,
        )
        chains = [
            (
                leg,
                leg.model,
                leg.data,
                leg.frame_id,
                leg.data.oMi,
                leg.sphere_joint,
                leg.hooke_joint,
            )
            for leg in machine.legs
        ]
        for p in np.flatnonzero(status == OK):
            target = se3(rotations[p], positions[p])
            for i, (leg, model, data, frame_id, oMi, sphere, hooke) in enumerate(chains):
                q = seeds[p, i]
                J = jacobian(model, data, q, frame_id, frame)
                error = log6(placement(model, data, frame_id).actInv(target)).vector
                if not error @ error <= tolerance:  # the seed does not close: Newton
                    try:
                        q, _, J = machine.close_leg(leg, target, q)
                    except PkmError:
                        status[p] = UNREACHABLE
                        break
                jacobians[p, i] = J
                link2[p, i] = oMi[sphere].translation - oMi[hooke].translation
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
