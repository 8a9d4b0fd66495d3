"""Links as beams: material, cross-section, and the six springs that give a beam's
cantilever compliance exactly in the virtual-joint method.

A straight prismatic beam of length L from ``start`` to ``end``, local axes x along it
and y, z the principal axes of its section, has at its free end (the other end fixed)
the Euler–Bernoulli compliance, in [θ; δ] per [m; f]:

    δx = L/(EA) fx,   θx = L/(GJ) mx,
    δy = L³/(3EIz) fy + L²/(2EIz) mz,   θz = L²/(2EIz) fy + L/(EIz) mz,
    δz = L³/(3EIy) fz − L²/(2EIy) my,   θy = −L²/(2EIy) fz + L/(EIy) my,

plus L/(κGA) on δy and δz with Timoshenko's shear (κ the section's shear factor).
Expressed about the beam's midpoint the bending couplings vanish (the coupling term
L²/2EI less L/2 · L/EI is 0), so the beam is exactly six uncoupled virtual joints at its
midpoint along and about its local axes: translations of compliance L/(EA),
L³/(12EIz) + L/(κGA), L³/(12EIy) + L/(κGA), rotations of compliance L/(GJ), L/(EIy),
L/(EIz) (:meth:`Beam.midpoint_springs`). The virtual-joint method of
Pashkevich, Chablat and Wenger (*Mech. Mach. Theory* 44, 2009) then carries them like
any lumped virtual joint, with the passive joints still eliminated exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..core.validate import finite_vector3, is_real_number
from ..errors import InvalidDesign

__all__ = ["SECTIONS", "SPRING_SUFFIXES", "THEORIES", "Beam", "cantilever_compliance"]

SECTIONS = ("tube", "solid", "rectangle", "properties")
SPRING_SUFFIXES = ("tx", "ty", "tz", "rx", "ry", "rz")
"""The midpoint springs of a beam, named ``<beam>_<suffix>`` among the chain's joints."""
Section = Literal["tube", "solid", "rectangle", "properties"]
Theory = Literal["euler-bernoulli", "timoshenko"]
THEORIES = ("euler-bernoulli", "timoshenko")


def cantilever_compliance(
    length: float, EA: float, GJ: float, EIy: float, EIz: float, shear: float = 0.0
) -> np.ndarray:
    """The 6×6 compliance at the free end of a cantilever in its local axes, book order
    ([θx θy θz δx δy δz] per [mx my mz fx fy fz]); ``shear`` is L/(κGA) (0: none)."""
    L = length
    C = np.zeros((6, 6))
    C[0, 0] = L / GJ
    C[1, 1], C[2, 2] = L / EIy, L / EIz
    C[3, 3] = L / EA
    C[4, 4] = L**3 / (3 * EIz) + shear
    C[5, 5] = L**3 / (3 * EIy) + shear
    C[2, 4] = C[4, 2] = L**2 / (2 * EIz)
    C[1, 5] = C[5, 1] = -(L**2) / (2 * EIy)
    return C


@dataclass(frozen=True)
class Beam:
    """A link of a chain modelled as a beam (module docstring); SI units.

    Attributes:
        name: Beam name (an identifier, unique in its leg).
        after: The joint after which the beam sits in the chain (it moves with the body
            that joint carries).
        start, end: Its end points, world frame at the reference pose (m).
        E: Young's modulus (Pa). G: shear modulus (Pa). density: kg/m³.
        section: ``"tube"`` (outer diameter, wall), ``"solid"`` (diameter),
            ``"rectangle"`` (width along ``y_axis``, height), or ``"properties"``
            (A, Iy, Iz, J given).
        dimensions: The section's numbers, by name (m, m², m⁴).
        y_axis: A direction (world) that fixes the section's y axis (projected normal
            to the beam); default: the one of world x, y, z least aligned with it.
        theory: ``"euler-bernoulli"``, or ``"timoshenko"`` (with shear deflection).
    """

    name: str
    after: str
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    E: float
    G: float
    density: float
    section: Section
    dimensions: tuple[tuple[str, float], ...]
    y_axis: tuple[float, float, float] | None = None
    theory: Theory = "euler-bernoulli"

    def __post_init__(self) -> None:
        key = f"beams[{self.name}]"
        for name in ("start", "end"):
            if finite_vector3(getattr(self, name)) is None:
                raise InvalidDesign(
                    f"{key}.{name}", getattr(self, name), "must be 3 finite numbers"
                )
        if not self.length > 1e-6:
            raise InvalidDesign(f"{key}.end", self.end, "a beam needs two distinct end points")
        for name in ("E", "G", "density"):
            value = getattr(self, name)
            if not (is_real_number(value) and math.isfinite(value) and value > 0):
                raise InvalidDesign(f"{key}.{name}", value, "must be a positive number")
            object.__setattr__(self, name, float(value))
        for name, allowed in (("section", SECTIONS), ("theory", THEORIES)):
            value = getattr(self, name)
            if value not in allowed:  # exact: "Timoshenko" is not a theory pkmkit knows
                raise InvalidDesign(f"{key}.{name}", value, f"must be one of {', '.join(allowed)}")
        if self.y_axis is not None:
            axis = finite_vector3(self.y_axis)
            if axis is None or np.linalg.norm(np.cross(axis, self.x_axis)) < 1e-6:
                raise InvalidDesign(
                    f"{key}.y_axis", self.y_axis, "must be finite and not along the beam"
                )
        for name, value in self.section_properties.items():
            if not (math.isfinite(value) and value > 0):
                raise InvalidDesign(f"{key}.{name}", value, "the section gives no positive value")

    @property
    def length(self) -> float:
        """L (m)."""
        return float(np.linalg.norm(np.subtract(self.end, self.start)))

    @property
    def x_axis(self) -> np.ndarray:
        """The beam's axis, start → end (unit, world)."""
        return np.subtract(self.end, self.start) / self.length

    @property
    def axes(self) -> np.ndarray:
        """Local axes x, y, z (columns, world)."""
        x = self.x_axis
        hint = self.y_axis
        if hint is None:
            hint = np.eye(3)[int(np.argmin(np.abs(x)))]
        y = np.asarray(hint, dtype=float) - np.dot(hint, x) * x
        y /= np.linalg.norm(y)
        return np.column_stack([x, y, np.cross(x, y)])

    @property
    def section_properties(self) -> dict[str, float]:
        """A (m²), Iy, Iz (m⁴, about the local y and z axes), J (m⁴, torsion) and the
        shear factor κ (Cowper, *J. Appl. Mech.* 33, 1966, with ν = E/2G − 1)."""
        d = dict(self.dimensions)
        nu = min(max(self.E / (2 * self.G) - 1.0, 0.0), 0.5)
        need = {
            "tube": ("outer_diameter", "wall"),
            "solid": ("diameter",),
            "rectangle": ("width", "height"),
            "properties": ("A", "Iy", "Iz", "J"),
        }[self.section]
        missing = [n for n in need if n not in d]
        if missing:
            raise InvalidDesign(
                f"beams[{self.name}].{missing[0]}", None, f"a {self.section} section needs it"
            )
        if self.section == "tube":
            outer, wall = d["outer_diameter"], d["wall"]
            if not 0 < wall <= outer / 2:
                raise InvalidDesign(f"beams[{self.name}].wall", wall, "must be in (0, d/2]")
            inner = outer - 2 * wall
            A = math.pi / 4 * (outer**2 - inner**2)
            second = math.pi / 64 * (outer**4 - inner**4)
            m2 = (inner / outer) ** 2
            kappa = (
                6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)
            )
            return {"A": A, "Iy": second, "Iz": second, "J": 2 * second, "kappa": kappa}
        if self.section == "solid":
            D = d["diameter"]
            second = math.pi * D**4 / 64
            return {
                "A": math.pi * D**2 / 4,
                "Iy": second,
                "Iz": second,
                "J": 2 * second,
                "kappa": 6 * (1 + nu) / (7 + 6 * nu),
            }
        if self.section == "rectangle":
            b, h = d["width"], d["height"]  # b along y, h along z
            long, short = max(b, h), min(b, h)
            torsion = (
                long * short**3 * (1 / 3 - 0.21 * short / long * (1 - short**4 / (12 * long**4)))
            )
            return {
                "A": b * h,
                "Iy": b * h**3 / 12,
                "Iz": h * b**3 / 12,
                "J": torsion,
                "kappa": 10 * (1 + nu) / (12 + 11 * nu),
            }
        return {
            "A": d["A"],
            "Iy": d["Iy"],
            "Iz": d["Iz"],
            "J": d["J"],
            "kappa": 5 / 6,
        }

    @property
    def spring_names(self) -> tuple[str, ...]:
        """Names of the six virtual joints that carry the beam in its chain."""
        return tuple(f"{self.name}_{suffix}" for suffix in SPRING_SUFFIXES)

    @property
    def mass(self) -> float:
        """ρ A L (kg)."""
        return self.density * self.section_properties["A"] * self.length

    def inertia(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass (kg), centre (the midpoint; world at the reference pose, m) and inertia
        about it (kg·m², world axes) of the uniform beam: ρL(Iy + Iz) about its axis,
        ρL·I + mL²/12 about the section's axes."""
        p, L, m = self.section_properties, self.length, self.mass
        local = np.diag(
            [
                self.density * L * (p["Iy"] + p["Iz"]),
                self.density * L * p["Iy"] + m * L**2 / 12,
                self.density * L * p["Iz"] + m * L**2 / 12,
            ]
        )
        axes = self.axes
        centre = 0.5 * (np.asarray(self.start, dtype=float) + np.asarray(self.end, dtype=float))
        return m, centre, axes @ local @ axes.T

    def compliance(self) -> np.ndarray:
        """The cantilever compliance at the end, local axes, book order (module doc)."""
        p = self.section_properties
        shear = self.length / (p["kappa"] * self.G * p["A"]) if self.theory == "timoshenko" else 0.0
        return cantilever_compliance(
            self.length, self.E * p["A"], self.G * p["J"], self.E * p["Iy"], self.E * p["Iz"], shear
        )

    def midpoint_springs(self) -> list[tuple[str, str, np.ndarray, np.ndarray, float]]:
        """The six uncoupled springs that make the beam (module docstring): per spring
        its suffix, ``"prismatic"`` or ``"revolute"``, world axis, location (the
        midpoint) and stiffness (N/m or N·m/rad)."""
        L, p = self.length, self.section_properties
        E, G = self.E, self.G
        shear = L / (p["kappa"] * G * p["A"]) if self.theory == "timoshenko" else 0.0
        compliances = {  # in the order of SPRING_SUFFIXES
            "tx": L / (E * p["A"]),
            "ty": L**3 / (12 * E * p["Iz"]) + shear,
            "tz": L**3 / (12 * E * p["Iy"]) + shear,
            "rx": L / (G * p["J"]),
            "ry": L / (E * p["Iy"]),
            "rz": L / (E * p["Iz"]),
        }
        middle = 0.5 * (np.asarray(self.start, dtype=float) + np.asarray(self.end, dtype=float))
        axes = self.axes
        return [
            (
                suffix,
                "prismatic" if suffix[0] == "t" else "revolute",
                axes[:, "xyz".index(suffix[1])],
                middle,
                1.0 / value,
            )
            for suffix, value in compliances.items()
        ]
