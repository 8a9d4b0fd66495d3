"""Load and check the URDF leg models and the loop-closure sidecar with Pinocchio.

A model that does not parse, that lacks a joint or frame of the naming scheme of
:mod:`pkmkit.urdf.names`, or whose joints are not 1-dof revolutes, is refused with
:class:`~pkmkit.errors.ModelFileError` naming the file and the defect. This module
reads model files; it never imports their writers.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pinocchio as pin

from ..design.machine import MachineDesign
from ..errors import ModelFileError
from ..urdf.names import (
    PASSIVE_PLATFORM_FRAME,
    leg_joint_names,
    leg_platform_frame,
    passive_joint_name,
)

__all__ = [
    "PRISMATIC_JOINTS",
    "REVOLUTE_JOINTS",
    "LegModel",
    "PassiveLegModel",
    "build_model",
    "leg_model",
    "passive_leg_model",
    "read_model_file",
]


# Pinocchio's 1-dof joint models, by the URDF type they come from.
REVOLUTE_JOINTS = {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned"}
PRISMATIC_JOINTS = {"JointModelPX", "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned"}


def build_model(urdf: str, source: str = "<string>") -> pin.Model:
    """Build a Pinocchio model from URDF text; ``source`` names it in errors."""
    if not urdf.lstrip().startswith("<"):
        raise ModelFileError(source, "not a URDF document (no XML)")
    try:
        return pin.buildModelFromXML(urdf)
    except (RuntimeError, ValueError) as err:
        reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise ModelFileError(source, f"URDF rejected by Pinocchio: {reason}") from err


def _joint_index(model: pin.Model, name: str, source: str, kind: str = "revolute") -> int:
    if not model.existJointName(name):
        raise ModelFileError(source, f"missing joint '{name}'")
    joint_id = model.getJointId(name)
    joint = model.joints[joint_id]
    if joint.shortname() not in (REVOLUTE_JOINTS if kind == "revolute" else PRISMATIC_JOINTS):
        raise ModelFileError(
            source, f"joint '{name}' must be a 1-dof {kind}, is {joint.shortname()}"
        )
    return joint_id


@dataclass(eq=False)
class LegModel:
    """A Pinocchio model of one actuated leg, with its joints sorted by role.

    Attributes:
        number: Leg label.
        model, data: The Pinocchio model and its workspace (reused between calls).
        frame_id: The frame at the platform centre.
        actuated, virtual, passive: Velocity indices of the joints of each role, in
            chain order (virtual: in-plane, out-of-plane; passive: Hooke 1–2, spherical 1–3).
        hooke_joint, sphere_joint: Joint ids whose origins are B'_i and P_i.
    """

    number: int
    model: pin.Model
    data: pin.Data
    frame_id: int
    actuated: list[int]
    virtual: list[int]
    passive: list[int]
    hooke_joint: int
    sphere_joint: int


def leg_model(urdf: str, number: int, source: str = "<string>") -> LegModel:
    """Check and wrap the URDF of leg ``number`` (as :func:`pkmkit.urdf.leg_urdf` writes)."""
    model = build_model(urdf, source)
    roles = leg_joint_names(number)
    ids = {role: [_joint_index(model, n, source) for n in names] for role, names in roles.items()}
    expected = sum(len(v) for v in ids.values())
    if model.nv != expected:
        raise ModelFileError(source, f"leg {number} must have {expected} joints, has {model.nv}")
    frame = leg_platform_frame(number)
    if not model.existFrame(frame):
        raise ModelFileError(source, f"missing frame '{frame}'")
    return LegModel(
        number=number,
        model=model,
        data=model.createData(),
        frame_id=model.getFrameId(frame),
        **{role: [model.joints[j].idx_v for j in joint_ids] for role, joint_ids in ids.items()},
        hooke_joint=ids["passive"][0],
        sphere_joint=ids["passive"][2],
    )


@dataclass(eq=False)
class PassiveLegModel:
    """A Pinocchio model of the passive constraining leg.

    Attributes:
        model, data: The model and its workspace.
        frame_id: The frame at the platform centre.
        joints: Velocity index of each joint of the design's list, in chain order.
    """

    model: pin.Model
    data: pin.Data
    frame_id: int
    joints: list[int]


def passive_leg_model(
    urdf: str, design: MachineDesign, source: str = "<string>"
) -> PassiveLegModel:
    """Check and wrap the URDF of the passive leg (as :func:`pkmkit.urdf.passive_leg_urdf`
    writes)."""
    model = build_model(urdf, source)
    if model.nv != 6:
        raise ModelFileError(source, f"the passive leg must have 6 joints, has {model.nv}")
    joint_ids = [
        _joint_index(model, passive_joint_name(joint), source, joint.type)
        for joint in design.passive_leg.joints
    ]
    if not model.existFrame(PASSIVE_PLATFORM_FRAME):
        raise ModelFileError(source, f"missing frame '{PASSIVE_PLATFORM_FRAME}'")
    return PassiveLegModel(
        model=model,
        data=model.createData(),
        frame_id=model.getFrameId(PASSIVE_PLATFORM_FRAME),
        joints=[model.joints[j].idx_v for j in joint_ids],
    )


def read_model_file(path: str | Path) -> str:
    """Text of a model file, or :class:`ModelFileError` naming it."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ModelFileError(str(path), f"cannot read: {err}") from err
