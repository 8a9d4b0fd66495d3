"""What the registry knows of each kind of design: its routes, single-pose and batched,
how its poses are given and solved, and its forward kinematics.

Pinocchio and the MSA route are imported where they are first used, so that
``import pkmkit`` stays light.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from .. import batch as _batch
from ..analytic import analytic_stiffness
from ..core.validate import real_array
from ..design.base import DESIGN_KINDS, DesignKind
from ..errors import InvalidParameter, JointOutOfRange
from ..kinematics import chain_pose, rus_pose, solve_passive_leg
from ..kinematics.chains import forward_kinematics as chain_forward_kinematics
from ..kinematics.limits import allowed_readings, reading_unit
from ..kinematics.lower_mobility import ConstrainedSolution, solve_constrained_platform
from ..screw import screw_stiffness
from ..spatial.pose import Pose, PoseInput
from ..spatial.task_space import task_array
from ..statics.result import StiffnessResult
from .route import Family

__all__ = ["FAMILIES"]


def _pinocchio_rus(design: Any, pose: PoseInput, k_link: float | None) -> StiffnessResult:
    from ..pinocchio import PinocchioMachine

    return PinocchioMachine(design).stiffness(pose, k_link)


def _pinocchio_chain(design: Any, pose: PoseInput, k_link: float | None) -> StiffnessResult:
    from ..pinocchio import PinocchioChains

    return PinocchioChains(design).stiffness(pose, k_link)


def _msa(design: Any, pose: PoseInput, k_link: float | None) -> StiffnessResult:
    from ..msa import msa_stiffness

    return msa_stiffness(design, pose, k_link)


def _arm(design: Any, pose: PoseInput, k_link: float | None) -> StiffnessResult:
    from ..pinocchio import SerialArm

    return SerialArm(design).stiffness(pose, k_link)


def _imported(design: Any, pose: PoseInput, k_link: float | None) -> StiffnessResult:
    from ..pinocchio import ImportedMachine

    return ImportedMachine(design).stiffness(pose, k_link)


def _arm_pose(design: Any, pose: PoseInput) -> tuple[Pose, np.ndarray]:
    from ..pinocchio import SerialArm

    if pose is None:
        pose = SerialArm(design).reference_pose
    elif not isinstance(pose, Pose):
        pose = Pose.from_xyz_rpy(*task_array(pose, design.task_coordinates))
    return pose, pose.xyz_rpy()


def _imported_pose(design: Any, pose: PoseInput) -> tuple[Pose, np.ndarray]:
    if pose is not None:
        raise InvalidParameter(
            "pose", pose, "an imported model is posed by its joints (its neutral configuration)"
        )
    result = _imported(design, None, None)
    return result.pose, result.task


def _chain_forward(design: Any, joints: Sequence[float]) -> tuple[Pose, float]:
    """Actuated joints' readings (m, or degrees) → pose: each joint's value in the
    chain is its reading less its reading at the reference pose (``home``). The
    readings are checked as given (count, finite, within each joint's range) before
    the closure is solved, so that a refusal names the value the user wrote."""
    actuated = [(leg, j) for leg in design.legs for j in leg.joints if j.role == "actuated"]
    values = [float(v) for v in real_array("joints", joints, "m, or degrees").ravel()]
    if len(values) != len(actuated):
        raise InvalidParameter(
            "joints", values, f"need {len(actuated)} values, one per actuated joint"
        )
    for value, (leg, joint) in zip(values, actuated):
        scale, unit = reading_unit(joint)
        if not math.isfinite(value):
            raise InvalidParameter(
                "joints", values, f"{leg.name} {joint.name} = {value} {unit} is not finite"
            )
        if joint.range is not None:
            reading = value if joint.type == "prismatic" else math.radians(value)
            low, high = allowed_readings(joint)
            if not low <= reading <= high:
                bound = joint.range[0] if reading < low else joint.range[1]
                raise JointOutOfRange(leg.name, joint.name, value, bound * scale, unit)
    si = [
        (v if joint.type == "prismatic" else np.radians(v)) - joint.home
        for v, (_, joint) in zip(values, actuated)
    ]
    return chain_forward_kinematics(design, np.array(si))


def _chain_complete(design: Any, tasks: np.ndarray) -> ConstrainedSolution:
    return solve_constrained_platform(
        design.constraining_legs, design.task_coordinates, design.reference_pose, tasks
    )


def _arm_forward(design: Any, joints: Sequence[float]) -> tuple[Pose, float]:
    from ..pinocchio import SerialArm

    arm = SerialArm(design)
    values = np.asarray(joints, dtype=float).ravel()
    if values.size != arm.model.nq or not np.all(np.isfinite(values)):
        raise InvalidParameter(
            "joints", values.tolist(), f"need {arm.model.nq} finite values (degrees), one per joint"
        )
    return arm.forward(np.radians(values)), 0.0


def _arm_at_joints(design: Any, joints: Sequence[float], k_link: float | None) -> StiffnessResult:
    from ..pinocchio import SerialArm

    return SerialArm(design).stiffness(None, k_link, np.radians(np.asarray(joints, dtype=float)))


def _imported_at_joints(
    design: Any, joints: Sequence[float], k_link: float | None
) -> StiffnessResult:
    from ..pinocchio import ImportedMachine

    machine = ImportedMachine(design)
    return machine.stiffness(None, k_link, machine.actuated_in_model_units(joints))


def _imported_forward(design: Any, joints: Sequence[float]) -> tuple[Pose, float]:
    from ..pinocchio import ImportedMachine

    machine = ImportedMachine(design)
    return machine.forward(machine.actuated_in_model_units(joints))


FAMILIES: dict[DesignKind, Family] = {
    "rus": Family(
        auto="analytic",
        single={"analytic": analytic_stiffness, "pinocchio": _pinocchio_rus},
        batched={"analytic": _batch.rus_evaluator, "pinocchio": _batch.pinocchio_evaluator},
        pose=lambda design, pose: rus_pose(design, pose)[:2],
        complete=solve_passive_leg,
        generated_models=True,
    ),
    "chain": Family(
        auto="screw",
        single={"screw": screw_stiffness, "msa": _msa, "pinocchio": _pinocchio_chain},
        batched={"screw": _batch.chain_evaluator},
        pose=lambda design, pose: chain_pose(design, pose)[:2],
        forward=_chain_forward,
        complete=_chain_complete,
        generated_models=True,
    ),
    "arm": Family(
        auto="pinocchio",
        single={"pinocchio": _arm},
        batched={"pinocchio": _batch.arm_evaluator},
        pose=_arm_pose,
        forward=_arm_forward,
        at_joints=_arm_at_joints,
    ),
    "imported": Family(
        auto="pinocchio",
        single={"pinocchio": _imported},
        batched={},
        pose=_imported_pose,
        takes_poses=False,  # posed by its joints only
        forward=_imported_forward,
        at_joints=_imported_at_joints,
    ),
}
assert set(FAMILIES) == set(DESIGN_KINDS)
