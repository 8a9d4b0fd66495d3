"""Validated, frozen design data of a machine with R-U-S legs.

A design holds the geometry of §6.2 and the parameters of (6.25)–(6.36) for every
leg, the actuator stiffness, and the reference pose. It is checked when it is built,
so that the kinematics never see a negative length or a branch index of 3. Designs are
usually read from TOML files by :mod:`pkmkit.design.loader`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import ClassVar

import numpy as np

from ..core.validate import NAME_PATTERN, STIFFNESS_RANGE
from ..errors import InvalidDesign
from ..spatial.pose import Pose
from .base import DesignKind
from .inertia import PlatformMass
from .numbers import check_finite, check_positive, size_warning
from .passive_leg import PassiveLeg
from .tool import Tool
from .workspace import Workspace

__all__ = ["LegDesign", "RusDesign"]


def _leg_column(name: str, doc: str) -> cached_property:
    """A read-only array of one attribute of every leg, computed once."""

    def column(self: RusDesign) -> np.ndarray:
        return self._column(name)

    column.__doc__ = doc
    column.__name__ = name
    return cached_property(column)


@dataclass(frozen=True)
class LegDesign:
    """One actuated R-U-S leg (angles in rad, lengths in m, stiffness in N·m/rad).

    Attributes:
        number: 1-based label of the leg, used in messages and frame names.
        base_angle: θ_bi, angle of O→B_i from the x-axis.
        platform_angle: θ_pi, angle of P→P_i from the x'-axis.
        beta: β_i, angle of the actuator axis from O→B_i (6.25)–(6.26).
        branch: K_i = ±1, branch index of (6.33)–(6.34).
        link1_length: l_i1, actuator to Hooke joint.
        link2_length: l_i2, Hooke joint to spherical joint.
        actuator_stiffness: k_act of the actuator.
    """

    number: int
    base_angle: float
    platform_angle: float
    beta: float
    branch: int
    link1_length: float
    link2_length: float
    actuator_stiffness: float

    def __post_init__(self) -> None:
        leg = f"legs[{self.number}]"
        for name in ("base_angle", "platform_angle", "beta"):
            check_finite(f"{leg}.{name}", getattr(self, name))
        if isinstance(self.branch, bool) or self.branch not in (1, -1):
            raise InvalidDesign(f"{leg}.branch", self.branch, "branch index must be +1 or -1")
        for name in ("link1_length", "link2_length"):
            check_positive(f"{leg}.{name}", getattr(self, name))
        check_positive(f"{leg}.actuator_stiffness", self.actuator_stiffness, None, STIFFNESS_RANGE)


@dataclass(frozen=True)
class RusDesign:
    """A parallel machine with R-U-S legs (lengths in m).

    Attributes:
        name: Short name (``"rus6"``).
        base_radius: R_b, radius of the circle of base points B_i.
        platform_radius: R_p, radius of the circle of platform points P_i.
        legs: The actuated legs.
        reference_pose: The pose of the chapter's tables.
        description: Free text.
        workspace: Region used by maps, if any.
        platform_offset: Centre of the circle of platform points in platform axes (m):
            0 puts the platform frame (where stiffness is expressed) at that centre; a
            tool centre point is set by moving the frame, e.g. (0, 0, 0.1) for a tool
            tip 0.1 m below the attachment plane.
        table_note: Text printed under the design's comparison table.
        passive_leg: The passive constraining leg of an n-dof machine (§6.3), if any.
        tool: The tool centre point and axis in the platform frame (after
            ``platform_offset``); deflections are taken there.
        platform_mass: The platform as a rigid body, for natural frequencies.
        damping: ``[damping]``: (ζ of every mode, ζ of the lowest modes), or None.
        source: File the design was read from, if any.
    """

    kind: ClassVar[DesignKind] = "rus"

    name: str
    base_radius: float
    platform_radius: float
    legs: tuple[LegDesign, ...]
    reference_pose: Pose
    description: str = ""
    workspace: Workspace = field(default_factory=Workspace)
    platform_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    table_note: str = ""
    passive_leg: PassiveLeg | None = None
    tool: Tool = field(default_factory=Tool)
    platform_mass: PlatformMass | None = None
    damping: tuple[float, tuple[float, ...]] | None = None
    source: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not NAME_PATTERN.fullmatch(self.name):
            raise InvalidDesign(
                "name",
                self.name,
                f"must match {NAME_PATTERN.pattern} (it names files)",
                self.source,
            )
        check_positive("geometry.base_radius", self.base_radius, self.source)
        check_positive("geometry.platform_radius", self.platform_radius, self.source)
        offset = tuple(self.platform_offset)
        if len(offset) != 3:
            raise InvalidDesign("geometry.platform_offset", offset, "need 3 values", self.source)
        for value in offset:
            check_finite("geometry.platform_offset", value, self.source)
        object.__setattr__(self, "platform_offset", tuple(float(v) for v in offset))
        legs = tuple(self.legs)
        if not legs:
            raise InvalidDesign("legs", [], "a machine needs at least one leg", self.source)
        numbers = [leg.number for leg in legs]
        if len(set(numbers)) != len(numbers):
            raise InvalidDesign("legs.number", numbers, "leg numbers must be unique", self.source)
        object.__setattr__(self, "legs", legs)
        if not isinstance(self.reference_pose, Pose):
            raise InvalidDesign("reference_pose", self.reference_pose, "must be a Pose")

        if self.passive_leg is not None:
            self._check_passive_leg()
        elif len(legs) != 6:
            raise InvalidDesign(
                "legs",
                len(legs),
                "a machine without a passive leg needs six legs: the models of §6.2 "
                "(A square, B⁻¹A) are defined for six; fewer legs need a [passive_leg]",
                self.source,
            )
        unknown = (set(self.workspace.ranges) | set(self.workspace.fixed)) - set(
            self.task_coordinates
        )
        if unknown:
            name = sorted(unknown)[0]
            raise InvalidDesign(
                f"workspace.{name}",
                name,
                f"not a task coordinate of '{self.name}' ({', '.join(self.task_coordinates)})",
                self.source,
            )

    def _check_passive_leg(self) -> None:
        """n legs for n real joints, which span n dimensions; all six span six."""
        leg = self.passive_leg
        if leg.dof != self.n_legs:
            raise InvalidDesign(
                "passive_leg.joints",
                [j.role for j in leg.joints],
                f"{leg.dof} real joints for {self.n_legs} actuated legs",
                self.source,
            )
        J = leg.screws_at(self.reference_pose.position)
        J[3:] /= max(float(np.linalg.norm(self.reference_pose.position)), self.base_radius)
        for columns, size, what in ((leg.real, leg.dof, "real"), (range(6), 6, "all")):
            singular = np.linalg.svd(J[:, list(columns)], compute_uv=False)
            rank = int(np.sum(singular > 1e-9 * singular[0]))
            if rank < size:
                names = [leg.joints[i].name for i in columns]
                raise InvalidDesign(
                    "passive_leg.joints",
                    names,
                    f"{what} joints span {rank} of {size} dimensions at the reference pose",
                    self.source,
                )

    @property
    def task_coordinates(self) -> tuple[str, ...]:
        """Names of the task coordinates (see :mod:`pkmkit.spatial.task_space`)."""
        if self.passive_leg is None:
            return ("x", "y", "z", "roll", "pitch", "yaw")
        return self.passive_leg.task_coordinates

    @property
    def dof(self) -> int:
        """Mobility of the platform."""
        return len(self.task_coordinates)

    actuator_unit = "N·m/rad"
    """Unit of the actuators' stiffness (revolute actuators)."""

    lumped_links = True
    """The links of an R-U-S leg are lumped springs of stiffness ``k_link`` (§6.2)."""

    @property
    def constrained(self) -> bool:
        """True when a constraining (passive) leg sets the mobility."""
        return self.passive_leg is not None

    @property
    def n_legs(self) -> int:
        """Number of actuated legs."""
        return len(self.legs)

    def _column(self, name: str) -> np.ndarray:
        values = np.array([getattr(leg, name) for leg in self.legs], dtype=float)
        values.setflags(write=False)
        return values

    link1_lengths = _leg_column("link1_length", "l_i1 of every leg (m), shape (n,).")
    link2_lengths = _leg_column("link2_length", "l_i2 of every leg (m), shape (n,).")
    branches = _leg_column("branch", "K_i of every leg, shape (n,).")
    actuator_stiffnesses = _leg_column(
        "actuator_stiffness", "k_act of every leg (N·m/rad), shape (n,)."
    )

    @cached_property
    def base_points(self) -> np.ndarray:
        """b_i = R_b (cos θ_bi, sin θ_bi, 0) in world axes (m), shape (n, 3)."""
        angle = self._column("base_angle")
        points = self.base_radius * np.stack([np.cos(angle), np.sin(angle), 0 * angle], axis=1)
        points.setflags(write=False)
        return points

    @cached_property
    def platform_points_local(self) -> np.ndarray:
        """r'_i = offset + R_p (cos θ_pi, sin θ_pi, 0) in platform axes (m), shape (n, 3)."""
        angle = self._column("platform_angle")
        points = self.platform_radius * np.stack([np.cos(angle), np.sin(angle), 0 * angle], axis=1)
        points += np.asarray(self.platform_offset, dtype=float)
        points.setflags(write=False)
        return points

    @cached_property
    def actuator_axes(self) -> np.ndarray:
        """Unit actuator axes a_i = (cos(θ_bi+β_i), sin(θ_bi+β_i), 0), shape (n, 3)."""
        angle = self._column("base_angle") + self._column("beta")
        axes = np.stack([np.cos(angle), np.sin(angle), 0 * angle], axis=1)
        axes.setflags(write=False)
        return axes

    @cached_property
    def swing_axes(self) -> np.ndarray:
        """Unit vectors u_i = (−sin(θ_bi+β_i), cos(θ_bi+β_i), 0): link 1 at θ_i1 = 0."""
        angle = self._column("base_angle") + self._column("beta")
        axes = np.stack([-np.sin(angle), np.cos(angle), 0 * angle], axis=1)
        axes.setflags(write=False)
        return axes

    @property
    def size_warning(self) -> str | None:
        """One line if the machine's size is implausible (:func:`~pkmkit.design.numbers.
        size_warning`; its span: the base and platform radii and the platform's height)."""
        position = self.reference_pose.position
        span = max(float(np.linalg.norm(position)), 2 * self.base_radius, 2 * self.platform_radius)
        return size_warning(span, self.tool.point)

    def with_actuator_stiffness(self, k_act: float) -> RusDesign:
        """A copy of the design in which every actuator has stiffness ``k_act`` (N·m/rad)."""
        check_positive("k_act", k_act, None, STIFFNESS_RANGE)
        legs = tuple(replace(leg, actuator_stiffness=float(k_act)) for leg in self.legs)
        return replace(self, legs=legs)

    def leg(self, number: int) -> LegDesign:
        """The leg labelled ``number``."""
        for leg in self.legs:
            if leg.number == number:
                return leg
        raise InvalidDesign("legs.number", number, f"no such leg in design '{self.name}'")
