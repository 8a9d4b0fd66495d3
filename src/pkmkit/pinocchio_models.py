"""Load and check the URDF leg models and the loop-closure sidecar with Pinocchio.

A model that does not parse, that lacks a joint or frame of the naming scheme of
:mod:`pkmkit.urdf`, or whose joints are not 1-dof revolutes, is refused with
:class:`~pkmkit.errors.ModelFileError` naming the file and the defect.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from .design import MachineDesign
from .errors import ModelFileError
from .urdf import leg_joint_names, passive_joint_name

__all__ = [
    "LegModel",
    "PassiveLegModel",
    "Sidecar",
    "build_model",
    "check_sidecar",
    "joint_velocity_indices",
    "leg_model",
    "load_sidecar",
    "parse_sidecar",
    "passive_leg_model",
    "read_model_file",
]


_REVOLUTE = {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned"}
_PRISMATIC = {"JointModelPX", "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned"}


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
    if joint.shortname() not in (_REVOLUTE if kind == "revolute" else _PRISMATIC):
        raise ModelFileError(
            source, f"joint '{name}' must be a 1-dof {kind}, is {joint.shortname()}"
        )
    return joint_id


@dataclass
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
    """Check and wrap the URDF of leg ``number`` (text of :func:`pkmkit.urdf.leg_urdf`)."""
    model = build_model(urdf, source)
    roles = leg_joint_names(number)
    ids = {role: [_joint_index(model, n, source) for n in names] for role, names in roles.items()}
    expected = sum(len(v) for v in ids.values())
    if model.nv != expected:
        raise ModelFileError(source, f"leg {number} must have {expected} joints, has {model.nv}")
    frame = f"leg{number}_platform"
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


@dataclass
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
    """Check and wrap the URDF of the passive leg (:func:`pkmkit.urdf.passive_leg_urdf`)."""
    model = build_model(urdf, source)
    if model.nv != 6:
        raise ModelFileError(source, f"the passive leg must have 6 joints, has {model.nv}")
    joint_ids = [
        _joint_index(model, passive_joint_name(joint), source, joint.type)
        for joint in design.passive_leg.joints
    ]
    if not model.existFrame("constraining_platform"):
        raise ModelFileError(source, "missing frame 'constraining_platform'")
    return PassiveLegModel(
        model=model,
        data=model.createData(),
        frame_id=model.getFrameId("constraining_platform"),
        joints=[model.joints[j].idx_v for j in joint_ids],
    )


@dataclass(frozen=True)
class Sidecar:
    """Loop closures of an assembled model (example-parallel-robots' YAML convention)."""

    closed_loop: tuple[tuple[str, str], ...]
    types: tuple[str, ...]
    motors: tuple[str, ...]
    virtual: tuple[str, ...] = ()


def parse_sidecar(text: str, source: str = "<string>") -> Sidecar:
    """Parse and check a sidecar: ``closed_loop`` pairs, one ``type`` each, ``name_mot``."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise ModelFileError(source, f"not valid YAML: {str(err).splitlines()[0]}") from err
    if not isinstance(data, dict):
        raise ModelFileError(source, "sidecar must be a mapping")
    for key in ("closed_loop", "type", "name_mot"):
        if not isinstance(data.get(key), list):
            raise ModelFileError(source, f"key '{key}' missing or not a list")
    pairs = data["closed_loop"]
    if not all(
        isinstance(p, list) and len(p) == 2 and all(isinstance(n, str) for n in p) for p in pairs
    ):
        raise ModelFileError(source, "each 'closed_loop' entry must be a pair of frame names")
    types = [str(t).lower() for t in data["type"]]
    if len(types) != len(pairs) or any(t not in ("3d", "6d") for t in types):
        raise ModelFileError(
            source,
            f"'type' must give '3d' or '6d' for each of the "
            f"{len(pairs)} closures, got {data['type']!r}",
        )
    return Sidecar(
        closed_loop=tuple((a, b) for a, b in pairs),
        types=tuple(types),
        motors=tuple(str(m) for m in data["name_mot"]),
        virtual=tuple(str(m) for m in data.get("name_virtual", []) or []),
    )


def read_model_file(path: str | Path) -> str:
    """Text of a model file, or :class:`ModelFileError` naming it."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ModelFileError(str(path), f"cannot read: {err}") from err


def load_sidecar(path: str | Path) -> Sidecar:
    """Read a sidecar file (see :func:`parse_sidecar`)."""
    return parse_sidecar(read_model_file(path), str(path))


def check_sidecar(model: pin.Model, sidecar: Sidecar, source: str = "<string>") -> None:
    """Check that every frame and motor the sidecar names exists in ``model``."""
    for pair in sidecar.closed_loop:
        for name in pair:
            if not model.existFrame(name):
                raise ModelFileError(source, f"closure frame '{name}' is not in the model")
    for name in (*sidecar.motors, *sidecar.virtual):
        if not model.existJointName(name):
            raise ModelFileError(source, f"joint '{name}' is not in the model")


def joint_velocity_indices(model: pin.Model, names: list[str]) -> np.ndarray:
    """Velocity indices of the named 1-dof joints."""
    return np.array([model.joints[model.getJointId(n)].idx_v for n in names], dtype=int)
