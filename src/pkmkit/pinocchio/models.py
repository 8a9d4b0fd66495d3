"""Load and check the URDF leg models and the loop-closure sidecar with Pinocchio.

A model that does not parse, that lacks a joint or frame of the naming scheme of
:mod:`pkmkit.urdf.names`, or whose joints are not 1-dof revolutes, is refused with
:class:`~pkmkit.errors.ModelFileError` naming the file and the defect. This module
reads model files; it never imports their writers.
"""

from __future__ import annotations

import contextlib
import os
import stat
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pinocchio as pin

from ..core.encodings import decode_model_text
from ..design.rus import RusDesign
from ..errors import ModelFileError
from ..urdf.names import (
    PASSIVE_PLATFORM_FRAME,
    leg_joint_names,
    leg_platform_frame,
    passive_joint_name,
)

__all__ = [
    "MAX_MODEL_BYTES",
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


MAX_MODEL_BYTES = 10_000_000
"""Largest accepted model file (bytes)."""


@contextlib.contextmanager
def _stderr_captured() -> Iterator[list[str]]:
    """Collect what C++ code writes on file descriptor 2 (urdfdom prints its reasons
    there) instead of letting it reach the terminal."""
    lines: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as capture:
        os.dup2(capture.fileno(), 2)
        try:
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            capture.seek(0)
            text = capture.read(65536).decode("utf-8", "replace")
            lines += [line.strip() for line in text.splitlines() if line.strip()]


def build_model(urdf: str, source: str = "<string>") -> pin.Model:
    """Build a Pinocchio model from URDF text; ``source`` names it in errors.

    urdfdom's own diagnostics are captured and their first reason goes into the
    :class:`ModelFileError`, so that a bad file gives one line, not several.
    """
    if not isinstance(urdf, str) or not urdf.lstrip().startswith("<"):
        raise ModelFileError(source, "not a URDF document (no XML)")
    with _stderr_captured() as diagnostics:
        try:
            return pin.buildModelFromXML(urdf)
        except (RuntimeError, ValueError) as err:
            failure = err
    said = [line for line in diagnostics if line.lower().startswith("error")]
    reason = said[0].split(":", 1)[-1].strip() if said else str(failure).strip().splitlines()[0]
    raise ModelFileError(source, f"URDF rejected by Pinocchio: {reason}") from failure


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
        source: The file (or name) the model was read from, for messages.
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
    source: str = "<string>"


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
        source=source,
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
    source: str = "<string>"


def passive_leg_model(urdf: str, design: RusDesign, source: str = "<string>") -> PassiveLegModel:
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
        source=source,
    )


def read_model_file(path: str | Path, limit: int = MAX_MODEL_BYTES) -> str:
    """Text of a model file (a regular file of at most ``limit`` bytes, in the encoding
    it declares: :func:`pkmkit.core.encodings.decode_model_text`), or
    :class:`ModelFileError` naming it. FIFOs, devices and folders are refused before
    they are opened, so that nothing blocks or reads without end."""
    try:
        info = os.stat(path)
        if not stat.S_ISREG(info.st_mode):
            raise ModelFileError(str(path), "not a regular file")
        if info.st_size > limit:
            raise ModelFileError(str(path), f"larger than {limit} bytes ({info.st_size})")
        with open(path, "rb") as handle:
            raw = handle.read(limit + 1)
    except OSError as err:
        raise ModelFileError(str(path), f"cannot read: {err.strerror or err}") from err
    return decode_model_text(raw, str(path))
