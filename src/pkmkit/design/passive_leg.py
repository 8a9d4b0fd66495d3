"""The passive constraining leg of §6.3 as design data.

The leg is a serial chain of six 1-dof joints from the base to the platform, which is
fixed to its last body. Each joint is revolute or prismatic, *real* (a free joint of
the mechanism) or *virtual* (a lumped link compliance, 0 when unloaded). Axes and
locations are given in world axes at the design's reference pose, where every joint
coordinate is 0; each joint is carried along by the joints before it. Its kinematics
are in :mod:`pkmkit.kinematics.screws`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..core.validate import finite_vector3, is_real_number
from ..errors import InvalidDesign

__all__ = ["JOINT_TYPES", "PASSIVE_TASK_COORDINATES", "ROLES", "PassiveJoint", "PassiveLeg"]

JOINT_TYPES = ("revolute", "prismatic")
ROLES = ("real", "virtual")
PASSIVE_TASK_COORDINATES = ("x", "y", "z", "roll", "pitch")


def _vector(key: str, value, normalise: bool) -> tuple[float, float, float]:
    array = finite_vector3(value) if isinstance(value, (list, tuple)) else None
    if array is None:
        raise InvalidDesign(key, value, "must be 3 finite numbers")
    if normalise:
        norm = np.linalg.norm(array)
        if norm < 1e-12:
            raise InvalidDesign(key, value, "axis must not be zero")
        array = array / norm
    return tuple(float(v) for v in array)


@dataclass(frozen=True)
class PassiveJoint:
    """One joint of the passive leg (world axes at the reference pose; m).

    Attributes:
        name: Joint name, used in the URDF (``passive_leg_<name>``).
        type: ``"revolute"`` or ``"prismatic"``.
        axis: Unit axis (normalised on construction).
        location: A point of the axis (revolute) or the start of the slide (prismatic).
        role: ``"real"`` or ``"virtual"``.
        length: Prismatic only: extent of the slide at q = 0 (m); the slide's length is
            ``length + q`` and must stay positive.
    """

    name: str
    type: str
    axis: tuple[float, float, float]
    location: tuple[float, float, float]
    role: str
    length: float = 0.0

    def __post_init__(self) -> None:
        key = f"passive_leg.joints[{self.name}]"
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InvalidDesign(f"{key}.name", self.name, "must be an identifier")
        if self.type not in JOINT_TYPES:
            raise InvalidDesign(f"{key}.type", self.type, f"must be one of {JOINT_TYPES}")
        if self.role not in ROLES:
            raise InvalidDesign(f"{key}.role", self.role, f"must be one of {ROLES}")
        object.__setattr__(self, "axis", _vector(f"{key}.axis", self.axis, True))
        object.__setattr__(self, "location", _vector(f"{key}.location", self.location, False))
        if self.type == "prismatic" and not (
            is_real_number(self.length) and math.isfinite(self.length) and self.length > 0
        ):
            raise InvalidDesign(f"{key}.length", self.length, "a slide needs a positive length")

    @property
    def screw(self) -> np.ndarray:
        """Unit screw [ω; v] of the joint at the reference pose, about the world origin."""
        axis, point = np.array(self.axis), np.array(self.location)
        if self.type == "prismatic":
            return np.concatenate([np.zeros(3), axis])
        return np.concatenate([axis, np.cross(point, axis)])


@dataclass(frozen=True)
class PassiveLeg:
    """The six joints of the passive leg and the task coordinates it takes.

    Attributes:
        joints: Base to platform.
        task_coordinates: Names from ``x y z roll pitch`` (one per real joint); roll and
            pitch define the tool axis ``rpy(roll, pitch, 0) e_z``.
    """

    joints: tuple[PassiveJoint, ...]
    task_coordinates: tuple[str, ...]

    def __post_init__(self) -> None:
        joints = tuple(self.joints)
        names = [j.name for j in joints]
        if len(joints) != 6:
            raise InvalidDesign("passive_leg.joints", names, f"needs 6 joints, has {len(joints)}")
        if len(set(names)) != 6:
            raise InvalidDesign("passive_leg.joints", names, "joint names must be unique")
        tasks = tuple(self.task_coordinates)
        if len(set(tasks)) != len(tasks) or not set(tasks) <= set(PASSIVE_TASK_COORDINATES):
            raise InvalidDesign(
                "passive_leg.task_coordinates",
                list(tasks),
                f"must be distinct names from {PASSIVE_TASK_COORDINATES}",
            )
        n_real = sum(j.role == "real" for j in joints)
        if n_real != len(tasks) or n_real == 0:
            raise InvalidDesign(
                "passive_leg.joints",
                [j.role for j in joints],
                f"{n_real} real joints for {len(tasks)} task coordinates",
            )
        object.__setattr__(self, "joints", joints)
        object.__setattr__(self, "task_coordinates", tasks)

    @cached_property
    def screws(self) -> tuple[np.ndarray, ...]:
        """The joints' unit screws at the reference pose (see :attr:`PassiveJoint.screw`)."""
        return tuple(joint.screw for joint in self.joints)

    def screws_at(self, point: np.ndarray) -> np.ndarray:
        """The screws at the reference pose as twists of a body point at ``point`` (m):
        the columns of J'_{n+1} (6×6, book order) with every joint at 0."""
        columns = [np.concatenate([s[:3], s[3:] + np.cross(s[:3], point)]) for s in self.screws]
        return np.stack(columns, axis=1)

    @property
    def real(self) -> list[int]:
        """Indices of the real joints, chain order."""
        return [i for i, j in enumerate(self.joints) if j.role == "real"]

    @property
    def virtual(self) -> list[int]:
        """Indices of the virtual joints, chain order."""
        return [i for i, j in enumerate(self.joints) if j.role == "virtual"]

    @property
    def dof(self) -> int:
        """n, the number of real joints (the mobility of the machine)."""
        return len(self.real)
