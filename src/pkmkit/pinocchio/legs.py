"""The Pinocchio route: Jacobians and stiffness from the URDF leg models.

For a platform pose, each leg's serial chain is closed onto the pose by Newton's method
on SE(3), to a residual of 1e-12. The seed is the analytic IK: θ_i1, and the Hooke and
spherical angles that point link 2 at the IK's sphere centre (:meth:`PinocchioMachine.
seed`), so that Newton usually only confirms the closure. The frame Jacobian at the
platform-centre frame (LOCAL_WORLD_ALIGNED) is split into actuated, virtual and passive
columns. The wrench reciprocal to the passive columns (their generalised cross
product) is the leg's row of A; its work on the actuated and out-of-plane virtual
columns gives b_i1 and b_i2. The stiffness is the virtual-joint method applied to each
leg, summed over the legs (plus the passive leg's, for an n-dof machine). Singular
poses are refused by the checks of :mod:`pkmkit.numerics.linalg`, as on the analytic route.

Apart from the seed, no closed-form leg geometry enters this route: points and
directions come from Pinocchio's kinematics of the model.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..core.validate import check_path, check_stiffness
from ..design.base import require_kind
from ..design.rus import RusDesign
from ..errors import SingularConfiguration, UnreachablePose
from ..kinematics.legs import inverse_kinematics
from ..kinematics.platform import rus_pose
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_condition,
    check_free_motion,
    check_transmission,
    condition_A,
    condition_AJ,
    symmetric,
)
from ..spatial.pose import BOOK_FROM_PINOCCHIO, Pose, PoseInput
from ..statics.result import StiffnessResult
from ..statics.vjm import constrained_compliance, free_wrench, rank_one_stiffness
from ..urdf.legs import leg_urdf
from ..urdf.names import PASSIVE_LEG_FILE, leg_file
from .models import LegModel, leg_model, read_model_file
from .passive import PinocchioPassiveLeg
from .second_parser import compare_parsers
from .seeds import leg_frames, seed_joints

__all__ = [
    "CLOSURE_TOLERANCE",
    "LegSolution",
    "PinocchioMachine",
    "close_chain",
    "pinocchio_stiffness",
]

CLOSURE_TOLERANCE = 1e-12
"""Largest accepted closure residual of a leg (m and rad)."""


@dataclass(frozen=True, eq=False)
class LegSolution:
    """One leg closed onto a platform pose.

    Attributes:
        q: Joint values of the leg model (rad), chain order.
        residual: Norm of the closure error (m and rad).
        jacobian: Frame Jacobian at the platform centre, book order [ω; v], world axes.
        wrench: The reciprocal wrench [m; f], scaled so that f = p_i − b'_i: row of A.
        b1, b2: Its work on the actuated and the out-of-plane virtual columns.
    """

    q: np.ndarray
    residual: float
    jacobian: np.ndarray
    wrench: np.ndarray
    b1: float
    b2: float


def close_chain(
    model: pin.Model,
    data: pin.Data,
    frame_id: int,
    target: pin.SE3,
    seed: np.ndarray,
    unknowns: list[int],
    leg: int | str,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> tuple[np.ndarray, float, np.ndarray]:
    """Newton on SE(3) over the joints ``unknowns`` (velocity indices) of a serial model,
    from ``seed``, until the frame ``frame_id`` is at ``target``; the other joints keep
    their seed values. Returns the joint values, the residual and the frame Jacobian there
    (LOCAL_WORLD_ALIGNED, Pinocchio's [v; ω] rows).

    Raises:
        UnreachablePose: if the residual does not fall to :data:`CLOSURE_TOLERANCE`.
        SingularConfiguration: if the unknowns' columns are singular.
    """
    q = np.array(seed, dtype=float)
    residual = np.inf
    for _ in range(30):
        J = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL_WORLD_ALIGNED)
        current = pin.updateFramePlacement(model, data, frame_id)
        error = pin.log6(current.actInv(target)).vector
        residual = float(np.linalg.norm(error))
        if residual <= 1e-15 or not np.isfinite(residual):
            break
        local = np.zeros((6, 6))  # LOCAL = diag(Rᵀ, Rᵀ) LOCAL_WORLD_ALIGNED
        local[:3, :3] = local[3:, 3:] = current.rotation.T
        try:
            q[unknowns] += np.linalg.solve(local @ J[:, unknowns], error)
        except np.linalg.LinAlgError as err:
            raise SingularConfiguration("closure Jacobian", np.inf, limit, leg=leg) from err
    if not residual <= CLOSURE_TOLERANCE:
        raise UnreachablePose(
            leg, "closure residual", residual, "the leg's chain cannot close on the pose"
        )
    return q, residual, J


class PinocchioMachine:
    """The legs of a design as Pinocchio models, reused across poses."""

    def __init__(
        self,
        design: RusDesign,
        leg_urdfs: dict[int, str] | None = None,
        limit: float = DEFAULT_CONDITION_LIMIT,
        sources: dict[int, str] | None = None,
        passive_urdf: str | None = None,
    ) -> None:
        self.design = require_kind(design, "rus", what="PinocchioMachine")
        self.limit = limit
        texts = leg_urdfs or {leg.number: leg_urdf(design, leg.number) for leg in design.legs}
        sources = sources or {}
        self.legs: list[LegModel] = [
            leg_model(texts[leg.number], leg.number, sources.get(leg.number, leg_file(leg.number)))
            for leg in design.legs
        ]
        self.seed_frames = {leg.number: leg_frames(leg) for leg in self.legs}
        self.passive = (
            None
            if design.passive_leg is None
            else PinocchioPassiveLeg(design, passive_urdf, sources.get(0, ""))
        )

    @classmethod
    def from_folder(cls, design: RusDesign, folder: str | Path) -> PinocchioMachine:
        """Load the legs from ``folder/leg<k>.urdf`` (as written by ``pkmkit urdf``), each
        read by Pinocchio and by yourdfpy (:func:`~pkmkit.pinocchio.second_parser.
        compare_parsers`)."""
        folder = check_path("folder", folder)
        texts, sources = {}, {}
        for leg in design.legs:
            path = Path(folder) / leg_file(leg.number)
            texts[leg.number], sources[leg.number] = read_model_file(path), str(path)
        passive = None
        if design.passive_leg is not None:
            path = Path(folder) / PASSIVE_LEG_FILE
            passive, sources[0] = read_model_file(path), str(path)
        machine = cls(design, texts, sources=sources, passive_urdf=passive)
        for leg in machine.legs:
            compare_parsers(leg.model, texts[leg.number], sources[leg.number])
        if machine.passive is not None:
            compare_parsers(machine.passive.model.model, passive, sources[0])
        return machine

    def close_leg(
        self, leg: LegModel, target: pin.SE3, seed: np.ndarray
    ) -> tuple[np.ndarray, float, np.ndarray]:
        """Newton on SE(3) for the actuated and passive joints from ``seed``.

        The virtual joints keep their seed values (0 for the unloaded machine).
        Returns the joint values, the residual and the frame Jacobian there
        (LOCAL_WORLD_ALIGNED, Pinocchio's [v; ω] rows).

        Raises:
            UnreachablePose: if the residual does not fall to :data:`CLOSURE_TOLERANCE`.
        """
        return close_chain(
            leg.model,
            leg.data,
            leg.frame_id,
            target,
            seed,
            leg.actuated + leg.passive,
            leg.number,
            self.limit,
        )

    def seed(self, leg: LegModel, theta1: float, sphere: np.ndarray, pose: Pose) -> np.ndarray:
        """Joint values that put ``leg`` on the analytic IK (θ_i1, sphere centre): see
        :func:`pkmkit.pinocchio.seeds.seed_joints`."""
        frames = self.seed_frames[leg.number]
        return seed_joints(leg, frames, pose.rotation[None], np.array([theta1]), sphere[None])[0]

    def solve_leg(
        self,
        leg: LegModel,
        pose: Pose,
        theta1: float,
        seed: np.ndarray | None = None,
        sphere: np.ndarray | None = None,
    ) -> LegSolution:
        """Close ``leg`` on ``pose`` and extract its wrench, b_i1 and b_i2.

        The seed is :meth:`seed` when the IK's sphere centre is given, else ``seed`` (a
        full joint vector), else θ_i1 on the actuated joint and 0 elsewhere.

        Raises:
            UnreachablePose: if the chain cannot close on the pose.
            SingularConfiguration: if the passive (Hooke and spherical) columns lose rank,
                or the transmission of the actuator (b_i1) vanishes.
        """
        target = pin.SE3(np.asarray(pose.rotation), np.asarray(pose.position))
        if seed is None and sphere is not None:
            seed = self.seed(leg, theta1, sphere, pose)
        if seed is None:
            seed = np.zeros(leg.model.nq)
            seed[leg.actuated[0]] = theta1
        q, residual, J = self.close_leg(leg, target, seed)
        data = leg.data
        J = J[BOOK_FROM_PINOCCHIO]
        passive = J[:, leg.passive]
        link2 = data.oMi[leg.sphere_joint].translation - data.oMi[leg.hooke_joint].translation
        wrench, cond = free_wrench(passive, link2)
        b1 = float(wrench @ J[:, leg.actuated[0]])
        b2 = float(wrench @ J[:, leg.virtual[1]])
        design_leg = self.design.leg(leg.number)
        check_transmission(
            [b1], design_leg.link1_length, design_leg.link2_length, [leg.number], self.limit
        )
        check_condition("passive columns (Hooke/spherical)", cond, self.limit, leg=leg.number)
        return LegSolution(q, residual, J, wrench, b1, b2)

    def solve(self, pose: Pose) -> list[LegSolution]:
        """Close every leg on ``pose``, seeded by the analytic IK (see :meth:`seed`)."""
        kin = inverse_kinematics(self.design, pose)
        return [
            self.solve_leg(leg, pose, t, sphere=sphere)
            for leg, t, sphere in zip(self.legs, kin.theta1, kin.platform_points)
        ]

    def jacobians(
        self, pose: Pose, solutions: list[LegSolution] | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A, B1 (= B of (6.5)) and B2 from the leg models, book normalisation."""
        solutions = self.solve(pose) if solutions is None else solutions
        A = np.array([s.wrench for s in solutions])
        return A, np.diag([s.b1 for s in solutions]), np.diag([s.b2 for s in solutions])

    def leg_stiffnesses(
        self, pose: Pose, k_link: float | None, solutions: list[LegSolution] | None = None
    ) -> list[np.ndarray]:
        """Cartesian stiffness of each leg (book order), by the virtual-joint method.

        Springs: the actuator (1/k_act), and the two virtual joints (1/k_link each, 0
        for rigid links). The in-plane virtual joint is coaxial with the actuator, so
        the two act in series: the compound k_i1 of the analytic model.
        """
        solutions = self.solve(pose) if solutions is None else solutions
        link = 0.0 if k_link is None else 1.0 / k_link
        matrices = []
        for leg, design_leg, solution in zip(self.legs, self.design.legs, solutions):
            springs = solution.jacobian[:, leg.actuated + leg.virtual]
            compliances = np.array([1.0 / design_leg.actuator_stiffness, link, link])
            matrices.append(rank_one_stiffness(solution.wrench, springs, compliances))
        return matrices

    def platform(self, pose: PoseInput = None) -> tuple[Pose, np.ndarray, np.ndarray | None]:
        """Platform pose, task coordinates and passive-leg joints, from the URDF models."""
        forward = None if self.passive is None else self.passive.forward_batch
        return rus_pose(self.design, pose, forward)

    def stiffness(self, pose: PoseInput = None, k_link: float | None = None) -> StiffnessResult:
        """Stiffness and compliance of the machine at ``pose`` (book order).

        ``pose`` is as in :func:`pkmkit.kinematics.platform.rus_pose`. With a passive
        leg and rigid links the stiffness is infinite in the constrained directions: only
        the compliance is returned.
        """
        k_link = check_stiffness("k_link", k_link, allow_none=True)
        pose, task, q = self.platform(pose)
        solutions = self.solve(pose)
        K = sum(self.leg_stiffnesses(pose, k_link, solutions))
        A, B1, _ = self.jacobians(pose, solutions)
        design = self.design
        numbers = [leg.number for leg in design.legs]
        cond_B = check_transmission(
            np.diag(B1), design.link1_lengths, design.link2_lengths, numbers, self.limit
        )
        if q is None:
            cond_A = condition_A(A, design.platform_radius)
            check_free_motion(
                "A of (6.4)", cond_A, self.limit, A, pose.position, design.platform_radius
            )
            C = np.linalg.inv(K)
        else:
            leg = design.passive_leg
            J_prime = self.passive.forward(q)[1]
            J_real, J_virtual = J_prime[:, leg.real], J_prime[:, leg.virtual]
            cond_A = check_free_motion(
                "A·J_{n+1}",
                condition_AJ(A, J_real),
                self.limit,
                A,
                pose.position,
                design.platform_radius,
                J_real,
            )
            if k_link is None:
                C = constrained_compliance(K, J_real)
                K = None
            else:
                virtual = np.full(len(leg.virtual), 1.0 / k_link)
                C = constrained_compliance(K, J_real, J_virtual, virtual)
                K = K + self.passive.stiffness(J_prime, k_link)
        return StiffnessResult(
            mechanism=self.design.name,
            method="pinocchio",
            pose=pose,
            task=task,
            k_link=k_link,
            stiffness=K,
            compliance=symmetric(C),
            condition_A=cond_A,
            condition_B=cond_B,
        )


def pinocchio_stiffness(
    design: RusDesign, pose: PoseInput = None, k_link: float | None = None
) -> StiffnessResult:
    """Stiffness of ``design`` at ``pose`` by the Pinocchio route (see module doc).

    Args:
        design: An R-U-S design.
        pose: ``None`` (the reference pose), a Pose, or the task coordinates (SI).
        k_link: Lumped link stiffness (N·m/rad); ``None`` for rigid links.

    Raises:
        UnreachablePose, SingularConfiguration: as the analytic route.
    """
    return PinocchioMachine(design).stiffness(pose, k_link)
