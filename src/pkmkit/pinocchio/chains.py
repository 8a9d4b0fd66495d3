"""The Pinocchio route on chain designs: each leg's URDF model closed by Newton on SE(3),
its frame Jacobian split by joint role, and the shared kinetostatics.

The legs' models are those :mod:`pkmkit.urdf.chains` writes (or a folder of them). The
platform pose of a machine with a constraining leg comes from that leg's own model;
every other leg is seeded with the screw model's closure and closed by Pinocchio
(:func:`~pkmkit.pinocchio.legs.close_chain`) to 1e-12, its frame Jacobian at the
platform centre (LOCAL_WORLD_ALIGNED) going to
:func:`pkmkit.statics.kinetostatics.machine_stiffness`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..core.validate import check_path, check_stiffness
from ..design.chain import Chain, ChainDesign
from ..errors import ModelFileError
from ..kinematics.chains import chain_task, close_leg
from ..kinematics.constraining import check_allowed
from ..kinematics.limits import limit_error
from ..kinematics.lower_mobility import solve_constrained_platform
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import BOOK_FROM_PINOCCHIO, Pose, PoseInput, rotation_rpy
from ..statics.kinetostatics import leg_terms, machine_stiffness
from ..statics.result import StiffnessResult
from ..urdf.chains import chain_leg_urdf
from ..urdf.names import chain_joint_name, chain_platform_frame
from .legs import close_chain
from .models import PRISMATIC_JOINTS, REVOLUTE_JOINTS, build_model, read_model_file
from .second_parser import compare_parsers

__all__ = ["ChainLegModel", "PinocchioChains"]


@dataclass(eq=False)
class ChainLegModel:
    """A leg's Pinocchio model with its joints in design order.

    Attributes:
        leg: The design's chain.
        model, data: Pinocchio's model and workspace.
        frame_id: The frame at the platform centre.
        q_index, v_index: Configuration and velocity index of each design joint.
        source: The file (or name) it was read from.
    """

    leg: Chain
    model: pin.Model
    data: pin.Data
    frame_id: int
    q_index: list[int]
    v_index: list[int]
    source: str

    def forward_batch(self, q: np.ndarray):
        """Platform positions, rotations and Jacobians (book order, design joint order) at
        rows of design-order joint values, as the constraining-leg solver takes them."""
        out = [], [], []
        for row in np.asarray(q, dtype=float).reshape(-1, len(self.leg.joints)):
            values = np.zeros(self.model.nq)
            values[self.q_index] = row
            J = pin.computeFrameJacobian(
                self.model, self.data, values, self.frame_id, pin.LOCAL_WORLD_ALIGNED
            )
            placement = pin.updateFramePlacement(self.model, self.data, self.frame_id)
            out[0].append(placement.translation.copy())
            out[1].append(placement.rotation.copy())
            out[2].append(J[BOOK_FROM_PINOCCHIO][:, self.v_index])
        return tuple(np.array(part) for part in out)


def chain_leg_model(leg: Chain, urdf: str, source: str) -> ChainLegModel:
    """Check and wrap the URDF of ``leg``: every joint of the naming scheme, of its type."""
    model = build_model(urdf, source)
    q_index, v_index = [], []
    for joint in leg.joints:
        name = chain_joint_name(leg.name, joint)
        if not model.existJointName(name):
            raise ModelFileError(source, f"missing joint '{name}'")
        jid = model.getJointId(name)
        kinds = REVOLUTE_JOINTS if joint.type == "revolute" else PRISMATIC_JOINTS
        if model.joints[jid].shortname() not in kinds:
            raise ModelFileError(source, f"joint '{name}' must be a 1-dof {joint.type}")
        q_index.append(model.joints[jid].idx_q)
        v_index.append(model.joints[jid].idx_v)
    if model.nv != len(leg.joints):
        raise ModelFileError(
            source, f"leg '{leg.name}' must have {len(leg.joints)} joints, has {model.nv}"
        )
    frame = chain_platform_frame(leg.name)
    if not model.existFrame(frame):
        raise ModelFileError(source, f"missing frame '{frame}'")
    return ChainLegModel(
        leg, model, model.createData(), model.getFrameId(frame), q_index, v_index, source
    )


class PinocchioChains:
    """The legs of a chain design as Pinocchio models, reused across poses."""

    def __init__(
        self,
        design: ChainDesign,
        leg_urdfs: dict[str, str] | None = None,
        sources: dict[str, str] | None = None,
        limit: float = DEFAULT_CONDITION_LIMIT,
    ) -> None:
        self.design, self.limit = design, limit
        texts = leg_urdfs or {leg.name: chain_leg_urdf(design, leg) for leg in design.legs}
        sources = sources or {}
        self.legs = [
            chain_leg_model(leg, texts[leg.name], sources.get(leg.name, f"{leg.name}.urdf"))
            for leg in design.legs
        ]

    @classmethod
    def from_folder(cls, design: ChainDesign, folder) -> PinocchioChains:
        """Load ``folder/<leg>.urdf`` for every leg, each read by Pinocchio and by yourdfpy."""
        folder = check_path("folder", folder)
        texts, sources = {}, {}
        for leg in design.legs:
            path = Path(folder) / f"{leg.name}.urdf"
            texts[leg.name], sources[leg.name] = read_model_file(path), str(path)
        machine = cls(design, texts, sources)
        for model in machine.legs:
            compare_parsers(model.model, texts[model.leg.name], model.source)
        return machine

    def platform(self, pose: PoseInput = None) -> tuple[Pose, np.ndarray, dict[str, np.ndarray]]:
        """The platform pose, its task coordinates, and the joint values of every
        constraining leg (by name; none for a 6-dof machine), those legs solved together
        on their own Pinocchio models (:func:`~pkmkit.kinematics.lower_mobility.
        solve_constrained_platform`)."""
        design = self.design
        asked, task = chain_task(design, pose)
        legs = design.constraining_legs
        if not legs:
            return Pose(task[:3], rotation_rpy(*task[3:])), task, {}
        models = [self.legs[design.legs.index(leg)] for leg in legs]
        solution = solve_constrained_platform(
            legs,
            design.task_coordinates,
            design.reference_pose,
            task[None],
            [model.forward_batch for model in models],
        )
        error = solution.error(0)
        if error is not None:
            raise error
        solved = Pose(solution.positions[0], solution.rotations[0])
        if asked is not None:
            check_allowed(solved, asked, ", ".join(leg.name for leg in legs))
        return solved, task, {leg.name: q[0] for leg, q in zip(legs, solution.q)}

    def close(
        self, pose: Pose, constraining_q: dict[str, np.ndarray] | None = None
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Every leg closed on ``pose`` by Pinocchio (the constraining legs at their joint
        values ``constraining_q``, by name): its joint values and frame Jacobian (book
        order), both in design joint order."""
        constraining_q = constraining_q or {}
        target = pin.SE3(np.asarray(pose.rotation), np.asarray(pose.position))
        out = []
        for model in self.legs:
            if model.leg.name in constraining_q:
                q = np.asarray(constraining_q[model.leg.name])
                out.append((q, model.forward_batch(q)[2][0]))
                continue
            seed_q, _, _ = close_leg(
                model.leg, self.design.reference_pose, pose.position[None], pose.rotation[None]
            )
            seed = np.zeros(model.model.nq)
            seed[model.q_index] = seed_q[0]
            unknowns = [model.v_index[i] for i in model.leg.closing]
            q, _, J = close_chain(
                model.model,
                model.data,
                model.frame_id,
                target,
                seed,
                unknowns,
                model.leg.name,
                self.limit,
            )
            out.append((q[model.q_index], J[BOOK_FROM_PINOCCHIO][:, model.v_index]))
        return out

    def stiffness(self, pose: PoseInput = None, k_link: float | None = None) -> StiffnessResult:
        """Stiffness and compliance at ``pose`` (as :func:`pkmkit.screw.screw_stiffness`)."""
        k_link = check_stiffness("k_link", k_link, allow_none=True)
        pose, task, constraining_q = self.platform(pose)
        closed = self.close(pose, constraining_q)
        error = limit_error(self.design, pose.position, pose.rotation, [q for q, _ in closed])
        if error is not None:
            raise error
        legs = leg_terms(self.design, [J for _, J in closed], k_link)
        K, C, cond_A, cond_B = machine_stiffness(self.design, legs, self.limit, pose.position)
        return StiffnessResult(  # mechanism, method, pose, task, k_link, K, C, conditions
            self.design.name,
            "pinocchio",
            pose,
            task,
            k_link,
            K,
            C,
            cond_A,
            cond_B,
        )
