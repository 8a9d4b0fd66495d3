"""The moving platform's mass: what the natural frequencies of the machine are made of
when its legs are light against it (the rigid-platform model of :mod:`pkmkit.analysis.modes`).

The platform with what it carries (spindle, tool, fixture) is a rigid body of mass m,
centre of mass c in the platform frame, and inertia I_c about c in platform axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.validate import finite_vector3, is_real_number
from ..errors import InvalidDesign
from ..spatial.pose import Pose, skew

__all__ = [
    "GRAVITY",
    "PlatformMass",
    "declared_masses",
    "inertia_matrix",
    "leg_bodies",
    "platform_mass_of",
    "spatial_inertia",
]

GRAVITY = 9.80665
"""Standard gravity (m/s²), along −z of the world frame."""


def inertia_matrix(values) -> np.ndarray:
    """The symmetric 3×3 matrix of ``ixx, iyy, izz, ixy, ixz, iyz`` (kg·m²)."""
    ixx, iyy, izz, ixy, ixz, iyz = values
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def spatial_inertia(mass: float, offset: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """M (6×6, book order) with kinetic energy ½ tᵀ M t for the twist t = [ω; v] at a
    point, of a body of ``mass`` whose centre of mass is ``offset`` from that point and
    whose inertia about its centre of mass is ``inertia`` (3×3), all in world axes:
    [[I − m [c]×², m [c]×], [−m [c]×, m 1]]."""
    c = skew(np.asarray(offset, dtype=float))
    m = float(mass)
    return np.block([[inertia - m * c @ c, m * c], [-m * c, m * np.eye(3)]])


@dataclass(frozen=True)
class PlatformMass:
    """The platform as a rigid body (SI).

    Attributes:
        mass: m (kg).
        centre: Its centre of mass in the platform frame (m).
        inertia: I_c about the centre of mass, platform axes: ixx, iyy, izz, ixy, ixz,
            iyz (kg·m²), positive definite.
    """

    mass: float
    centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[float, float, float, float, float, float] = (0.0,) * 6

    def __post_init__(self) -> None:
        if not (is_real_number(self.mass) and math.isfinite(self.mass) and self.mass > 0):
            raise InvalidDesign("platform_mass.mass", self.mass, "must be a positive mass (kg)")
        object.__setattr__(self, "mass", float(self.mass))
        if finite_vector3(self.centre) is None:
            raise InvalidDesign("platform_mass.centre", self.centre, "must be 3 finite numbers")
        values = tuple(float(v) for v in self.inertia)
        if len(values) != 6 or not all(math.isfinite(v) for v in values):
            raise InvalidDesign("platform_mass.inertia", self.inertia, "needs 6 finite numbers")
        object.__setattr__(self, "inertia", values)
        principal = np.linalg.eigvalsh(self.inertia_matrix)
        if principal.min() <= 0:
            raise InvalidDesign(
                "platform_mass.inertia", self.inertia, "must be positive definite (kg·m²)"
            )
        # A rigid body's principal moments obey I_a + I_b >= I_c (its mass lies off the
        # axes, never on the far side of them): a positive definite matrix may not.
        if principal[0] + principal[1] < principal[2] * (1 - 1e-12):
            raise InvalidDesign(
                "platform_mass.inertia",
                self.inertia,
                f"no rigid body has these principal moments ({principal[0]:.4g}, "
                f"{principal[1]:.4g}, {principal[2]:.4g} kg·m²): the two smallest must sum "
                "to at least the largest",
            )

    @classmethod
    def from_table(cls, table: dict | None) -> PlatformMass | None:
        """The platform mass of a checked ``[platform_mass]`` table (absent: None)."""
        if not table:
            return None
        return cls(table["mass"], tuple(table["centre"]), tuple(table["inertia"]))

    @property
    def inertia_matrix(self) -> np.ndarray:
        """I_c (3×3, kg·m², platform axes)."""
        return inertia_matrix(self.inertia)

    def spatial_inertia(self, pose: Pose) -> np.ndarray:
        """M (6×6, book order) with kinetic energy ½ tᵀ M t for the platform twist
        t = [ω; v] at the platform centre, world axes, at ``pose``:
        :func:`spatial_inertia` with c the centre of mass from the platform centre."""
        R = pose.rotation
        offset = R @ np.asarray(self.centre, dtype=float)
        return spatial_inertia(self.mass, offset, R @ self.inertia_matrix @ R.T)

    def weight_at(self, pose: Pose, point_world) -> np.ndarray:
        """The platform's weight as ``fx fy fz mx my mz`` (N, N·m, world axes) about the
        world point ``point_world`` (m), at ``pose``: m g along −z at the centre of mass."""
        force = np.array([0.0, 0.0, -self.mass * GRAVITY])
        centre = pose.position + pose.rotation @ np.asarray(self.centre, dtype=float)
        arm = centre - np.asarray(point_world, dtype=float)
        return np.concatenate([force, np.cross(arm, force)])


def platform_mass_of(design) -> PlatformMass:
    """The design's ``[platform_mass]``.

    Raises:
        InvalidDesign: for a design without one (frequencies and weights need it).
    """
    mass = getattr(design, "platform_mass", None)
    if mass is None:
        raise InvalidDesign(
            "platform_mass", None, f"'{design.name}' gives no [platform_mass] (kg, kg·m²)"
        )
    return mass


def leg_bodies(leg: Any) -> list[tuple[str, int, float, np.ndarray, np.ndarray]]:
    """The declared masses of a chain design's leg, each as (part, the joint whose
    following link carries it, mass kg, centre m, inertia kg·m² about it; world at the
    reference pose): each beam (section × density × length, on the link after its last
    midpoint spring), then each joint's own ``mass`` and ``inertia`` (a motor, a
    carriage, at the joint's location).

    Args:
        leg: A leg of a chain design.
    """
    names = [joint.name for joint in leg.joints]
    out = []
    for beam in leg.beams:
        mass, centre, inertia = beam.inertia()
        out.append(
            (f"{leg.name}.{beam.name}", names.index(beam.spring_names[-1]), mass, centre, inertia)
        )
    for k, joint in enumerate(leg.joints):
        if joint.mass is not None:
            own = np.zeros((3, 3)) if joint.inertia is None else inertia_matrix(joint.inertia)
            out.append((f"{leg.name}.{joint.name}", k, joint.mass, np.array(joint.location), own))
    return out


def declared_masses(design: Any, legs: bool = True) -> tuple[tuple[str, float], ...]:
    """Every declared mass of ``design``, part by part (name, kg): the platform with
    what it carries, and with ``legs`` those of :func:`leg_bodies`. Drawing shapes
    never count.

    Args:
        design: A design with a ``[platform_mass]``.
        legs: Whether the legs' masses count.
    """
    parts: list[tuple[str, float]] = [("platform", float(platform_mass_of(design).mass))]
    for leg in getattr(design, "legs", ()) if legs and design.kind == "chain" else ():
        parts.extend((part, float(kg)) for part, _, kg, _, _ in leg_bodies(leg))
    return tuple(parts)
