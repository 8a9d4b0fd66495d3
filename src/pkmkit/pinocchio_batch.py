"""The Pinocchio route for many poses of a machine without a passive leg.

The same route as :class:`~pkmkit.pinocchio_route.PinocchioMachine`, arranged for speed:

* the seeds (:func:`~pkmkit.leg_seeds.seed_joints`) are computed for all poses at once;
* the only per-pose work is Pinocchio's: one ``computeFrameJacobian`` and one closure
  check per leg (Newton runs only if the seed does not already close to 1e-12);
* the rest is stacked NumPy over poses × legs: the free wrench as the generalised cross
  product of the passive columns (no SVD), b_i1 and b_i2, and the virtual-joint
  stiffness of each leg in its exact rank-1 form K_i = w wᵀ / (wᵀ S w).

Model and Data objects are those of the machine, reused for every pose.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .batch import OK, SINGULAR, UNREACHABLE, BatchResult
from .errors import InvalidParameter, PkmError
from .kinematics import solve_legs
from .leg_seeds import seed_joints
from .pinocchio_route import CLOSURE_TOLERANCE, PinocchioMachine
from .pose import BOOK_FROM_PINOCCHIO, rotation_rpy
from .stacks import equilibrate, frobenius_condition, safe_inverse
from .virtual_joints import left_null_vector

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
        passive = J[..., legs[0].passive]  # (N, n, 6, 5): same joint indices in every leg
        wrench = left_null_vector(passive)
        # The volume of the dimensionless, normalised passive columns (see solve_leg):
        # minors scale with the row and column factors, so no second determinant.
        with np.errstate(invalid="ignore", divide="ignore"):
            rows = np.ones((N, n, 6))
            rows[..., 3:] = 1.0 / np.linalg.norm(link2, axis=-1)[..., None]
            columns = 1.0 / np.linalg.norm(passive * rows[..., None], axis=-2)
            scaled_w = (
                wrench
                * np.prod(columns, axis=-1)[..., None]
                * (np.prod(rows, axis=-1)[..., None] / rows)
            )
            volume = np.linalg.norm(scaled_w, axis=-1)
        status[(status == OK) & np.any(volume * limit < 1.0, axis=1)] = SINGULAR
        with np.errstate(invalid="ignore", divide="ignore"):
            wrench *= (
                np.einsum("pni,pni->pn", link2, wrench[..., 3:])
                / np.einsum("pni,pni->pn", wrench[..., 3:], wrench[..., 3:])
            )[..., None]
            springs = J[..., legs[0].actuated + legs[0].virtual]  # (N, n, 6, 3)
            link = 0.0 if k_link is None else 1.0 / k_link
            c = np.stack(
                [1.0 / design.actuator_stiffnesses, np.full(n, link), np.full(n, link)], axis=1
            )  # (n, 3)
            work = np.einsum("pnik,pni->pnk", springs, wrench)  # wᵀ J_θ: b_i1, b_i1, b_i2
            energy = np.einsum("pnk,nk->pn", work**2, c)  # wᵀ S w = Σ c (wᵀ J_θ)²
            K = np.einsum("pni,pnj,pn->pij", wrench, wrench, 1.0 / energy)
            scaled_A = wrench.copy()
            scaled_A[..., :3] /= design.platform_radius
            tilde = equilibrate(scaled_A, columns=False)
            ok = status == OK
            tilde_inv, invertible = safe_inverse(tilde, ok)
            condition = frobenius_condition(tilde, tilde_inv)
            status[ok & ~(invertible & (condition <= limit))] = SINGULAR
            ok = status == OK
            C, _ = safe_inverse(K, ok)
        K[~ok], C[~ok] = np.nan, np.nan
        return BatchResult(
            design.name,
            k_link,
            tasks,
            0.5 * (K + np.swapaxes(K, 1, 2)),
            0.5 * (C + np.swapaxes(C, 1, 2)),
            status,
            condition,
        )
