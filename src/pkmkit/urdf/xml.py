"""A small writer of URDF text: links with primitive visuals, joints, materials.

Numbers are written in their shortest round-trip decimal form, so that a model file
reads back to the same floats that wrote it. Every link gets a small but physical mass
and inertia: its visual shapes as solid aluminium (:data:`DENSITY`), or a 10 g bead
where it has none. Kinematics do not depend on them; tools that merge massless
concurrent revolute joints into spherical ones would otherwise change the machine.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np

from ..spatial.pose import rotation_rpy, rpy_from_rotation

__all__ = ["DENSITY", "UrdfBuilder", "cylinder_along", "inertia_of", "sphere"]

DENSITY = 2700.0
"""kg/m³ (aluminium) of the solid visual shapes, for the links' masses."""
_BEAD = (0.01, 0.005)  # kg and m: a link without visuals

_COLOURS = {
    "base": (0.55, 0.57, 0.60, 1.0),
    "actuator": (0.15, 0.15, 0.18, 1.0),
    "link1": (0.16, 0.40, 0.80, 1.0),
    "link2": (0.95, 0.55, 0.10, 1.0),
    "joint": (0.20, 0.20, 0.22, 1.0),
    "platform": (0.20, 0.70, 0.35, 1.0),
    "constraint": (0.55, 0.35, 0.70, 1.0),
}
_LIMIT = repr(2 * math.pi)


def _fmt(values) -> str:
    """Shortest round-trip decimal form of each value (no negative zero)."""
    return " ".join(repr(float(v) + 0.0) for v in values)


class UrdfBuilder:
    """Accumulates URDF links and joints."""

    def __init__(self, name: str) -> None:
        self.robot = ET.Element("robot", name=name)
        for colour, rgba in _COLOURS.items():
            ET.SubElement(
                ET.SubElement(self.robot, "material", name=colour), "color", rgba=_fmt(rgba)
            )

    def link(self, name: str, visuals: tuple = (), bodies: tuple = ()) -> None:
        """A link with its visual shapes; its inertial is theirs (as solid aluminium)
        and that of ``bodies`` (see :func:`inertia_of`)."""
        link = ET.SubElement(self.robot, "link", name=name)
        mass, centre, inertia = inertia_of(visuals, bodies)
        inertial = ET.SubElement(link, "inertial")
        ET.SubElement(inertial, "origin", xyz=_fmt(centre), rpy="0.0 0.0 0.0")
        ET.SubElement(inertial, "mass", value=_fmt([mass]))
        ET.SubElement(
            inertial,
            "inertia",
            **{
                f"i{a}{b}": _fmt([inertia[i, j]])
                for (a, i), (b, j) in (
                    (("x", 0), ("x", 0)),
                    (("x", 0), ("y", 1)),
                    (("x", 0), ("z", 2)),
                    (("y", 1), ("y", 1)),
                    (("y", 1), ("z", 2)),
                    (("z", 2), ("z", 2)),
                )
            },
        )
        for shape, size, xyz, rpy, colour in visuals:
            visual = ET.SubElement(link, "visual")
            ET.SubElement(visual, "origin", xyz=_fmt(xyz), rpy=_fmt(rpy))
            geometry = ET.SubElement(visual, "geometry")
            if shape == "cylinder":
                ET.SubElement(geometry, "cylinder", radius=_fmt([size[0]]), length=_fmt([size[1]]))
            else:
                ET.SubElement(geometry, "sphere", radius=_fmt([size[0]]))
            ET.SubElement(visual, "material", name=colour)

    def joint(self, name, kind, parent, child, xyz=(0, 0, 0), rotation=None, axis=None):
        """Add a joint from ``parent`` to ``child`` at ``xyz`` (m), turned by ``rotation``."""
        joint = ET.SubElement(self.robot, "joint", name=name, type=kind)
        rpy = (0, 0, 0) if rotation is None else rpy_from_rotation(rotation)
        ET.SubElement(joint, "origin", xyz=_fmt(xyz), rpy=_fmt(rpy))
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=child)
        if kind in ("revolute", "prismatic"):
            ET.SubElement(joint, "axis", xyz=_fmt(axis))
            limit = _LIMIT if kind == "revolute" else "1.0"
            ET.SubElement(
                joint, "limit", lower=f"-{limit}", upper=limit, effort="1000", velocity="10"
            )

    def text(self) -> str:
        """The URDF document."""
        ET.indent(self.robot)
        return '<?xml version="1.0"?>\n' + ET.tostring(self.robot, encoding="unicode") + "\n"


def cylinder_along(axis, start, length: float, radius: float, colour: str) -> tuple:
    """A cylinder from ``start`` along the unit vector ``axis`` (frame coordinates)."""
    axis = np.asarray(axis, dtype=float)
    pitch = math.acos(max(-1.0, min(1.0, axis[2])))
    yaw = math.atan2(axis[1], axis[0]) if abs(axis[2]) < 1 - 1e-12 else 0.0
    centre = np.asarray(start, dtype=float) + axis * length / 2
    return ("cylinder", (radius, length), centre, (0.0, pitch, yaw), colour)


def sphere(radius: float, colour: str, xyz=(0, 0, 0)) -> tuple:
    """A sphere at ``xyz`` (frame coordinates)."""
    return ("sphere", (radius,), xyz, (0, 0, 0), colour)


def inertia_of(visuals: tuple, bodies: tuple = ()) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass (kg), centre of mass (m) and inertia about it (kg·m², link axes) of the solid
    visual shapes at :data:`DENSITY`, plus ``bodies`` (mass, centre, inertia about it, in
    link coordinates: a beam, a platform's payload); a 10 g bead at the origin without
    either."""
    parts = [
        (float(m), np.asarray(c, dtype=float), np.asarray(i, dtype=float)) for m, c, i in bodies
    ]
    for shape, size, xyz, rpy, _ in visuals:
        if shape == "cylinder":
            radius, length = size
            mass = DENSITY * math.pi * radius**2 * length
            local = np.diag([mass * (3 * radius**2 + length**2) / 12] * 2 + [mass * radius**2 / 2])
        else:
            radius = size[0]
            mass = DENSITY * 4 / 3 * math.pi * radius**3
            local = np.eye(3) * 0.4 * mass * radius**2
        R = rotation_rpy(*rpy)
        parts.append((mass, np.asarray(xyz, dtype=float), R @ local @ R.T))
    if not parts:
        mass, radius = _BEAD
        return mass, np.zeros(3), np.eye(3) * 0.4 * mass * radius**2
    total = sum(m for m, _, _ in parts)
    centre = sum(m * c for m, c, _ in parts) / total
    inertia = np.zeros((3, 3))
    for m, c, own in parts:  # parallel-axis theorem
        d = c - centre
        inertia += own + m * (d @ d * np.eye(3) - np.outer(d, d))
    return total, centre, 0.5 * (inertia + inertia.T)
