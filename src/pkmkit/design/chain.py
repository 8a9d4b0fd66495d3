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
from typing import ClassVar

import numpy as np

from ..core.validate import NAME_PATTERN, STIFFNESS_RANGE, in_range, is_real_number
from ..errors import InvalidDesign
from ..spatial.pose import Pose
from .base import DesignKind
from .chain_joint import CHAIN_ROLES, Chain, ChainJoint, joint_screw
from .inertia import PlatformMass
from .mobility import check_mobility
from .numbers import size_warning
from .tool import Tool
from .workspace import Workspace

__all__ = ["CHAIN_ROLES", "Chain", "ChainDesign", "ChainJoint", "joint_screw"]

TASK_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")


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
        damping: ``[damping]``: (ζ of every mode, ζ of the lowest modes), or None.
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
    damping: tuple[float, tuple[float, ...]] | None = None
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

        check_mobility(self)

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
