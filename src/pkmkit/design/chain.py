"""Machines whose legs are given as joint chains: design data.

Each leg is a serial chain of 1-dof joints from the base to the platform. Axes and
locations are in world axes at the reference pose, where every joint value is 0 and the
chain's end frame is the platform frame; each joint is carried along by the joints
before it. A joint is *actuated* (a motor, stiffness k_act), *passive* (free) or
*virtual* (a lumped link compliance, 0 when unloaded). Universal and spherical joints
are 2 or 3 revolutes at one location. Prismatic actuators have their stiffness in N/m,
revolute ones in N·m/rad. Kinematics are in :mod:`pkmkit.kinematics.chains`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import ClassVar, Literal

import numpy as np

from ..core.validate import NAME_PATTERN, STIFFNESS_RANGE, finite_vector3, in_range, is_real_number
from ..errors import InvalidDesign
from ..spatial.pose import Pose
from ..spatial.task_space import task_jacobian_batch
from .base import DesignKind
from .beam import Beam
from .inertia import PlatformMass
from .numbers import size_warning
from .tool import Tool
from .workspace import Workspace

__all__ = ["CHAIN_ROLES", "Chain", "ChainDesign", "ChainJoint", "joint_screw"]

CHAIN_ROLES = ("actuated", "passive", "virtual")
Role = Literal["actuated", "passive", "virtual"]
JointType = Literal["revolute", "prismatic"]
TASK_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")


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
    return tuple(float(v) for v in array)


def _describe_twist(twist: np.ndarray) -> str:
    """A twist [ω; v] about the world origin in words: a rotation about an axis through
    a point, a translation along a direction, or a screw motion with its pitch."""
    omega, v = twist[:3], twist[3:]
    size = float(np.linalg.norm(omega))
    if size < 1e-9 * max(float(np.linalg.norm(v)), 1e-300):
        direction = v / np.linalg.norm(v)
        return "translation along ({:.2f} {:.2f} {:.2f})".format(*direction + 0.0)
    axis = omega / size
    point = np.cross(omega, v) / size**2
    pitch = float(omega @ v) / size**2
    text = "rotation about ({:.2f} {:.2f} {:.2f}) through ({:.3g}, {:.3g}, {:.3g})".format(
        *axis + 0.0, *point + 0.0
    )
    return text if abs(pitch) < 1e-9 else f"{text}, pitch {pitch:.3g} m/rad"


def _scaled(leg: Chain, joints: list[int], scale: float) -> np.ndarray:
    """The twists [ω; v/L] of ``joints`` of ``leg`` at the reference (6 × n)."""
    if not joints:
        return np.zeros((6, 0))
    J = np.stack([leg.screws[i] for i in joints], axis=1).copy()
    J[3:] /= scale
    return J


def _reciprocal(J: np.ndarray) -> np.ndarray:
    """Rows: a basis of the wrenches [m·L; f]... that do no work on the columns of J."""
    if J.shape[1] == 0:
        return np.eye(6)
    _, singular, vt = np.linalg.svd(J.T)
    rank = int(np.sum(singular > 1e-9 * singular[0]))
    return vt[rank:]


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
                body = PlatformMass(self.mass, (0.0, 0.0, 0.0), tuple(self.inertia))
            except InvalidDesign as err:
                raise InvalidDesign(f"{key}.inertia", self.inertia, err.reason) from err
            object.__setattr__(self, "inertia", body.inertia)
        if self.cone is not None:
            if not is_real_number(self.cone) or not 0 < self.cone < math.pi:
                raise InvalidDesign(f"{key}.cone", self.cone, "must lie in (0°, 180°)")
            object.__setattr__(self, "cone", float(self.cone))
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


@dataclass(frozen=True)
class ChainDesign:
    """A machine whose legs are joint chains (module docstring).

    Attributes:
        name, description, source: As for :class:`~pkmkit.design.rus.RusDesign`.
        task_coordinates: Names from ``x y z roll pitch yaw``; all six, or a subset of
            ``x y z roll pitch`` whose roll and pitch define the tool axis.
        reference_pose: The platform frame where every joint value is 0.
        k_act: Stiffness of actuated joints without their own.
        legs: The chains; every one has six independent non-virtual joints, except at
            most one (the constraining leg) with as many as the task coordinates.
        workspace: Region used by maps.
        tool: The tool centre point and axis (platform frame).
        platform_mass: The platform as a rigid body, for natural frequencies.
    """

    kind: ClassVar[DesignKind] = "chain"

    name: str
    task_coordinates: tuple[str, ...]
    reference_pose: Pose
    k_act: float
    legs: tuple[Chain, ...]
    description: str = ""
    workspace: Workspace = field(default_factory=Workspace)
    tool: Tool = field(default_factory=Tool)
    platform_mass: PlatformMass | None = None
    source: str | None = None

    def __post_init__(self) -> None:
        def fail(key, value, reason):
            return InvalidDesign(key, value, reason, self.source)

        if not isinstance(self.name, str) or not NAME_PATTERN.fullmatch(self.name):
            raise fail("name", self.name, f"must match {NAME_PATTERN.pattern} (it names files)")
        tasks = tuple(self.task_coordinates)
        allowed = TASK_NAMES if len(tasks) == 6 else TASK_NAMES[:5]
        if not tasks or len(set(tasks)) != len(tasks) or not set(tasks) <= set(allowed):
            raise fail(
                "task_coordinates",
                list(tasks),
                "all six of x y z roll pitch yaw, or distinct names from x y z roll pitch",
            )
        object.__setattr__(self, "task_coordinates", tasks)
        if not is_real_number(self.k_act) or not in_range(self.k_act, STIFFNESS_RANGE):
            raise fail("stiffness.k_act", self.k_act, "must lie in the stiffness range")
        legs = tuple(self.legs)
        names = [leg.name for leg in legs]
        if not legs or len(set(names)) != len(names):
            raise fail("leg", names, "a machine needs legs with unique names")
        object.__setattr__(self, "legs", legs)
        if not any(leg.indices("actuated") for leg in legs):
            raise fail("leg.joints.role", "actuated", "no joint of the machine is actuated")

        self._check_mobility()

    def _check_mobility(self) -> None:
        """Each leg's non-virtual joints are independent; the legs' constraint wrenches
        (reciprocal to all the non-virtual joints of a leg with fewer than six) leave the
        platform as many motions as it has task coordinates, and those coordinates set
        them; and the machine is not a mechanism (:meth:`_check_free_motion`)."""
        scale = max(float(np.linalg.norm(self.reference_pose.position)), 1e-3)
        constraints = []
        for leg in self.legs:
            J = _scaled(leg, leg.closing, scale)
            singular = np.linalg.svd(J, compute_uv=False)
            rank = int(np.sum(singular > 1e-9 * singular[0]))
            if rank < len(leg.closing):
                raise InvalidDesign(
                    f"leg[{leg.name}].joints",
                    [leg.joints[i].name for i in leg.closing],
                    f"its non-virtual joints span {rank} of {len(leg.closing)} motions",
                    self.source,
                )
            constraints.extend(_reciprocal(J))
        m = len(self.task_coordinates)
        W = np.array(constraints).reshape(-1, 6)
        singular = np.linalg.svd(W, compute_uv=False) if len(W) else np.zeros(0)
        rank = int(np.sum(singular > 1e-9 * singular[0])) if singular.size else 0
        if rank != 6 - m:
            shapes = [(leg.name, len(leg.closing)) for leg in self.legs]
            raise InvalidDesign(
                "leg",
                shapes,
                f"the legs' {len(W)} constraint wrenches leave the platform {6 - rank} "
                f"motions, but the design has {m} task coordinates "
                f"({' '.join(self.task_coordinates)}): a leg of n non-virtual joints "
                "constrains 6 − n directions",
                self.source,
            )
        if m < 6:
            self._check_task_coordinates(W, scale)
        self._check_free_motion(scale)

    def _check_task_coordinates(self, W: np.ndarray, scale: float) -> None:
        """The task coordinates must set the motions the legs allow at the reference."""
        vt = np.linalg.svd(W)[2]
        allowed = vt[6 - len(self.task_coordinates) :].T.copy()  # twists [ω; v/L], origin
        allowed[3:] *= scale
        centre = self.reference_pose.position
        allowed[3:] += np.cross(allowed[:3].T, centre).T  # velocity of the centre
        T = task_jacobian_batch(self.reference_pose.rotation, self.task_coordinates) @ allowed
        cosines = np.linalg.svd(T, compute_uv=False) / np.linalg.norm(T, 2)
        if cosines[-1] < 1e-9:
            raise InvalidDesign(
                "task_coordinates",
                list(self.task_coordinates),
                "they do not set the motions that the legs allow at the reference pose",
                self.source,
            )

    def _check_free_motion(self, scale: float) -> None:
        """Refuse a mechanism: the wrenches that the legs transmit with every actuator
        held (reciprocal to each leg's passive joints) must span all six directions at
        the reference pose, or the platform moves with every actuator held (the message
        names that motion)."""
        wrenches = []
        for leg in self.legs:
            wrenches.extend(_reciprocal(_scaled(leg, leg.indices("passive"), scale)))
        W = np.array(wrenches).reshape(-1, 6)
        singular = np.linalg.svd(W, compute_uv=False) if len(W) else np.zeros(0)
        rank = int(np.sum(singular > 1e-9 * singular[0])) if singular.size else 0
        if rank == 6:
            return
        _, _, vt = np.linalg.svd(W if len(W) else np.zeros((1, 6)))
        twist = vt[-1].copy()
        twist[3:] *= scale  # back to [ω; v] (rad, m)
        raise InvalidDesign(
            "leg",
            [leg.name for leg in self.legs],
            f"a mechanism, not a machine: {len(W)} actuated and constraint wrenches span "
            f"{rank} of 6 directions, so that the platform moves with every actuator held; "
            f"free motion at the reference pose: {_describe_twist(twist)}",
            self.source,
        )

    @cached_property
    def length_scale(self) -> float:
        """A characteristic length (m) that makes moments comparable with forces: the
        largest distance from the platform centre (reference pose) to the location of
        a leg's last joint (R_p for R-U-S legs), at least 1 mm."""
        centre = self.reference_pose.position
        distances = [
            np.linalg.norm(centre - np.array(leg.joints[-1].location)) for leg in self.legs
        ]
        return max([1e-3, *map(float, distances)])

    @property
    def size_warning(self) -> str | None:
        """One line if the machine's size is implausible (:func:`~pkmkit.design.numbers.
        size_warning`; its span: the widest distance between two joints, or the platform's
        height)."""
        points = np.array([j.location for leg in self.legs for j in leg.joints])
        span = float(np.max(np.linalg.norm(points[:, None] - points[None], axis=2)))
        span = max(span, float(np.linalg.norm(self.reference_pose.position)))
        return size_warning(span, self.tool.point)

    @property
    def dof(self) -> int:
        """Mobility of the platform."""
        return len(self.task_coordinates)

    @property
    def table_note(self) -> str:
        """Chain designs carry no notes on the chapter's numbers."""
        return ""

    @property
    def actuator_stiffnesses(self) -> np.ndarray:
        """Stiffness of every actuated joint (N/m or N·m/rad), legs in design order."""
        return np.array(
            [
                self.k_act if j.stiffness is None else j.stiffness
                for leg in self.legs
                for j in leg.joints
                if j.role == "actuated"
            ]
        )

    @property
    def actuator_unit(self) -> str:
        """Unit of the actuators' stiffness: N/m (slides), N·m/rad (revolutes)."""
        kinds = {j.type for leg in self.legs for j in leg.joints if j.role == "actuated"}
        return ({"prismatic"}.issuperset(kinds) and "N/m") or (
            "N·m/rad" if kinds == {"revolute"} else "N/m or N·m/rad"
        )

    @property
    def constrained(self) -> bool:
        """True when legs with fewer than six non-virtual joints set the mobility."""
        return self.dof < 6

    @property
    def n_legs(self) -> int:
        """Number of legs with an actuated joint."""
        return sum(bool(leg.indices("actuated")) for leg in self.legs)

    @property
    def constraining_legs(self) -> tuple[Chain, ...]:
        """The legs with fewer than six non-virtual joints: their constraints set the
        pose coordinates that are not task coordinates."""
        return tuple(leg for leg in self.legs if len(leg.closing) < 6)

    @property
    def constraining_leg(self) -> Chain | None:
        """The passive constraining leg, where it alone constrains the platform: a leg
        with fewer than six non-virtual joints and no actuated one, all others having
        six (the chapter's §6.3 machines, the Tricept); None otherwise."""
        legs = self.constraining_legs
        if len(legs) == 1 and not legs[0].indices("actuated"):
            return legs[0]
        return None

    @property
    def parasitic_coordinates(self) -> tuple[str, ...]:
        """The pose coordinates (``x y z roll pitch yaw``) that follow from the legs'
        constraints: all but the task coordinates."""
        return tuple(name for name in TASK_NAMES if name not in self.task_coordinates)

    @property
    def has_cones(self) -> bool:
        """True when some U or S joint has a cone."""
        return any(leg.cones for leg in self.legs)

    @cached_property
    def ranged_joints(self) -> tuple[tuple[int, int], ...]:
        """(leg index, joint index) of every joint with a range."""
        return tuple(
            (i, k)
            for i, leg in enumerate(self.legs)
            for k, joint in enumerate(leg.joints)
            if joint.range is not None
        )

    def joint_compliances(self, leg: Chain, k_link: float | None) -> np.ndarray:
        """Compliances (1/stiffness) of the actuated and virtual joints of ``leg``, in
        chain order of :meth:`springs`; 0 for a rigid virtual joint (``k_link`` None)."""
        values = []
        for i in self.springs(leg):
            joint = leg.joints[i]
            if joint.stiffness is not None:
                values.append(1.0 / joint.stiffness)
            elif joint.role == "actuated":
                values.append(1.0 / self.k_act)
            else:
                values.append(0.0 if k_link is None else 1.0 / k_link)
        return np.array(values)

    @cached_property
    def lumped_links(self) -> bool:
        """True when some virtual joint has no stiffness of its own, so that ``k_link``
        sets it (beams' springs have their own)."""
        return any(
            j.role == "virtual" and j.stiffness is None for leg in self.legs for j in leg.joints
        )

    @staticmethod
    def springs(leg: Chain) -> list[int]:
        """Indices of the joints that carry a spring (actuated and virtual)."""
        return [i for i, j in enumerate(leg.joints) if j.role != "passive"]

    def with_actuator_stiffness(self, k_act: float) -> ChainDesign:
        """A copy in which actuated joints without their own stiffness have ``k_act``."""
        if not is_real_number(k_act) or not math.isfinite(k_act):
            raise InvalidDesign("k_act", k_act, "must be a number")
        return replace(self, k_act=float(k_act))
