"""The joints and legs of a chain design: each joint a 1-dof revolute or prismatic
joint with its role, stiffness, reading, range and declared body, and each leg the
chain of them from the base to the platform (:mod:`pkmkit.design.chain`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np

from ..core.validate import NAME_PATTERN, STIFFNESS_RANGE, finite_vector3, in_range, is_real_number
from ..errors import InvalidDesign
from .beam import Beam
from .inertia import PlatformMass

__all__ = ["CHAIN_ROLES", "Chain", "ChainJoint", "joint_screw"]

CHAIN_ROLES = ("actuated", "passive", "virtual")
Role = Literal["actuated", "passive", "virtual"]
JointType = Literal["revolute", "prismatic"]


def joint_screw(kind: str, axis, location) -> np.ndarray:
    """Unit screw [ω; v] of a joint at the reference pose, about the world origin."""
    axis, point = np.asarray(axis, dtype=float), np.asarray(location, dtype=float)
    if kind == "prismatic":
        return np.concatenate([np.zeros(3), axis])
    return np.concatenate([axis, np.cross(point, axis)])


def _vector(key: str, value, unit_length: bool) -> tuple[float, float, float]:
    array = finite_vector3(value)
    if array is None:
        raise InvalidDesign(key, value, "must be 3 finite numbers")
    if unit_length and not abs(float(np.linalg.norm(array)) - 1.0) <= 1e-9:
        reason = "must not be zero" if not array.any() else "must be a unit vector"
        raise InvalidDesign(key, value, f"axis {reason} (|axis| = {np.linalg.norm(array):.6g})")
    x, y, z = (float(v) for v in array)
    return x, y, z


@dataclass(frozen=True)
class ChainJoint:
    """One joint of a chain (world axes at the reference pose; m).

    Attributes:
        name: Joint name (an identifier, unique in its chain).
        type: ``"revolute"`` or ``"prismatic"``.
        axis: Unit axis.
        location: A point of the axis (m).
        role: ``"actuated"``, ``"passive"`` or ``"virtual"``.
        stiffness: N·m/rad (revolute) or N/m (prismatic); ``None``: the design's k_act
            for actuated joints, the run-time k_link for virtual ones.
        home: The joint's reading at the reference pose (m or rad), where its value in
            the chain's kinematics is 0: a slide's length there, for example.
        range: Allowed readings ``(low, high)`` (m or rad, the same reading as
            ``home``), or ``None`` for no limit.
        cone: On the first revolute of a universal or spherical joint (two or three
            revolutes at one centre), the largest tilt of the link through it from its
            direction at the reference pose (rad), or ``None``.
        mass: A body carried by the link after the joint (a motor, a slide's
            carriage, a housing): its mass (kg) at the joint's location, or ``None``.
        inertia: Its inertia about that point (ixx, iyy, izz, ixy, ixz, iyz; world axes
            at the reference pose, kg·m²); ``None``: a point mass.
    """

    name: str
    type: JointType
    axis: tuple[float, float, float]
    location: tuple[float, float, float]
    role: Role
    stiffness: float | None = None
    home: float = 0.0
    range: tuple[float, float] | None = None
    cone: float | None = None
    mass: float | None = None
    inertia: tuple[float, float, float, float, float, float] | None = None

    def __post_init__(self) -> None:
        key = f"joints[{self.name}]"
        if not is_real_number(self.home) or not math.isfinite(self.home):
            raise InvalidDesign(f"{key}.home", self.home, "must be a finite number")
        object.__setattr__(self, "home", float(self.home))
        if self.range is not None:
            bounds = np.asarray(self.range, dtype=object).ravel()
            if (
                bounds.size != 2
                or not all(is_real_number(b) and not math.isnan(b) for b in bounds)
                or not float(bounds[0]) < float(bounds[1])
            ):
                raise InvalidDesign(f"{key}.range", self.range, "must be [low, high], low < high")
            low, high = float(bounds[0]), float(bounds[1])
            if not low <= self.home <= high:
                raise InvalidDesign(
                    f"{key}.range",
                    self.range,
                    f"the reference pose (reading {self.home:.6g}) must lie within it",
                )
            object.__setattr__(self, "range", (low, high))
        if self.mass is not None:
            if not is_real_number(self.mass) or not 0 < self.mass < math.inf:
                raise InvalidDesign(f"{key}.mass", self.mass, "must be a positive mass (kg)")
            object.__setattr__(self, "mass", float(self.mass))
        if self.inertia is not None:
            if self.mass is None:
                raise InvalidDesign(f"{key}.inertia", self.inertia, "an inertia needs its mass")
            try:  # a body's inertia: positive definite, the triangle inequality
                body = PlatformMass(self.mass, (0.0, 0.0, 0.0), tuple(self.inertia))  # type: ignore[arg-type]
            except InvalidDesign as err:
                raise InvalidDesign(f"{key}.inertia", self.inertia, err.reason) from err
            object.__setattr__(self, "inertia", body.inertia)
        if self.cone is not None:  # rad; π (180°) tilts any way: no limit
            if not is_real_number(self.cone) or not 0 < self.cone <= math.pi:
                raise InvalidDesign(f"{key}.cone", self.cone, "must lie in (0°, 180°]")
            object.__setattr__(self, "cone", None if self.cone >= math.pi else float(self.cone))
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InvalidDesign(f"{key}.name", self.name, "must be an identifier")
        if self.type not in ("revolute", "prismatic"):
            raise InvalidDesign(f"{key}.type", self.type, "must be one of revolute, prismatic")
        if self.role not in CHAIN_ROLES:
            raise InvalidDesign(
                f"{key}.role", self.role, f"must be one of {', '.join(CHAIN_ROLES)}"
            )
        object.__setattr__(self, "axis", _vector(f"{key}.axis", self.axis, True))
        object.__setattr__(self, "location", _vector(f"{key}.location", self.location, False))
        if self.stiffness is not None:
            if not is_real_number(self.stiffness) or not in_range(self.stiffness, STIFFNESS_RANGE):
                raise InvalidDesign(
                    f"{key}.stiffness",
                    self.stiffness,
                    f"must lie in {STIFFNESS_RANGE[0]:g} … {STIFFNESS_RANGE[1]:g}",
                )
            if self.role == "passive":
                raise InvalidDesign(f"{key}.stiffness", self.stiffness, "a passive joint is free")
            object.__setattr__(self, "stiffness", float(self.stiffness))

    @property
    def screw(self) -> np.ndarray:
        """Unit screw [ω; v] at the reference pose, about the world origin."""
        return joint_screw(self.type, self.axis, self.location)


@dataclass(frozen=True)
class Chain:
    """A leg: its joints from the base to the platform, and the beams among its links
    (their springs are already among the joints, as virtual joints)."""

    name: str
    joints: tuple[ChainJoint, ...]
    beams: tuple[Beam, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not NAME_PATTERN.fullmatch(self.name):
            raise InvalidDesign("leg.name", self.name, f"must match {NAME_PATTERN.pattern}")
        joints = tuple(self.joints)
        names = [j.name for j in joints]
        if not joints:
            raise InvalidDesign(f"leg[{self.name}].joints", [], "a chain needs joints")
        if len(set(names)) != len(names):
            raise InvalidDesign(f"leg[{self.name}].joints", names, "joint names must be unique")
        object.__setattr__(self, "joints", joints)
        _ = self.cones  # checked at loading

    @cached_property
    def screws(self) -> tuple[np.ndarray, ...]:
        """The joints' unit screws at the reference pose."""
        return tuple(joint.screw for joint in self.joints)

    @cached_property
    def cones(self) -> tuple[tuple[int, tuple[int, ...], np.ndarray], ...]:
        """Each cone: the index of its first revolute, the revolutes of its U or S joint,
        and the link's unit direction through it at the reference pose (from the centre
        to the next joint elsewhere, or along the slide next to it; at the chain's end,
        from the last joint elsewhere)."""
        out = []
        for k, joint in enumerate(self.joints):
            if joint.cone is None:
                continue
            centre = np.array(joint.location)
            group = [k]
            for other in self.joints[k + 1 :]:
                here = np.linalg.norm(np.array(other.location) - centre) < 1e-9
                if other.type != "revolute" or other.role == "virtual" or not here:
                    break
                group.append(group[-1] + 1)
            if len(group) < 2:
                raise InvalidDesign(
                    f"leg[{self.name}].joints[{joint.name}].cone",
                    math.degrees(joint.cone),
                    "a cone belongs to the first revolute of a U or S joint (two or three "
                    "revolutes at one centre)",
                )
            out.append((k, tuple(group), self._link_direction(group, centre)))
        return tuple(out)

    def _link_direction(self, group: list[int], centre: np.ndarray) -> np.ndarray:
        after, before = self.joints[group[-1] + 1 :], self.joints[: group[0]][::-1]
        for joints, sign in ((after, 1.0), (before, -1.0)):
            for other in joints:
                if other.type == "prismatic" and other.role != "virtual":
                    return np.array(other.axis)
                gap = np.array(other.location) - centre
                if np.linalg.norm(gap) > 1e-9:
                    return sign * gap / np.linalg.norm(gap)
        raise InvalidDesign(f"leg[{self.name}].joints", "…", "a cone needs a link through it")

    def indices(self, role: Role) -> list[int]:
        """Indices of the joints of ``role``, chain order."""
        return [i for i, j in enumerate(self.joints) if j.role == role]

    @property
    def closing(self) -> list[int]:
        """Indices of the non-virtual joints: those that close the chain on a pose."""
        return [i for i, j in enumerate(self.joints) if j.role != "virtual"]
