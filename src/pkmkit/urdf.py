"""URDF models of the legs and of the assembled machine, and their loop-closure sidecar.

Each actuated leg is the serial chain of the reference note, from the base to a frame at
the platform centre::

    leg<k>_actuated          revolute about the actuator axis a_i at B_i (q = θ_i1)
    leg<k>_virtual_inplane   revolute, coaxial: in-plane bending of link 1
    leg<k>_virtual_outofplane revolute about d_i × a_i: out-of-plane bending (θ_i2)
    (link 1, length l_i1)
    leg<k>_passive_hooke1    revolute parallel to the actuator axis at B'_i
    leg<k>_passive_hooke2    revolute normal to it and to link 2
    (link 2, length l_i2)
    leg<k>_passive_sph1..3   three concurrent revolutes at P_i (spherical joint)
    leg<k>_platform          frame at the platform centre, platform axes

Joint values are the book's: the actuated joint reads θ_i1 (link 1 along
u_i = (−sin(θ_bi+β_i), cos(θ_bi+β_i), 0) at 0), the virtual joints are 0 when unloaded,
and the passive joints are 0 at the design's reference pose. Their zero positions are
computed once from the reference pose when the file is written; the Pinocchio route
then closes every leg by Newton's method on its own.

The assembled machine is one tree: leg 1 carries the platform, every other leg ends at
its spherical-joint centre, and the sidecar lists the 3-D point closures.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .design import LegDesign, MachineDesign
from .kinematics import inverse_kinematics
from .pose import rpy_from_rotation

__all__ = [
    "assembled_urdf",
    "leg_joint_names",
    "leg_urdf",
    "loop_closure_sidecar",
    "model_files",
    "write_models",
]

_COLOURS = {
    "base": (0.55, 0.57, 0.60, 1.0),
    "actuator": (0.15, 0.15, 0.18, 1.0),
    "link1": (0.16, 0.40, 0.80, 1.0),
    "link2": (0.95, 0.55, 0.10, 1.0),
    "joint": (0.20, 0.20, 0.22, 1.0),
    "platform": (0.20, 0.70, 0.35, 1.0),
}
_LIMIT = repr(2 * math.pi)


def leg_joint_names(number: int) -> dict[str, list[str]]:
    """The movable joints of leg ``number`` by role, in chain order."""
    k = f"leg{number}"
    return {
        "actuated": [f"{k}_actuated"],
        "virtual": [f"{k}_virtual_inplane", f"{k}_virtual_outofplane"],
        "passive": [f"{k}_passive_hooke1", f"{k}_passive_hooke2"]
        + [f"{k}_passive_sph{j}" for j in (1, 2, 3)],
    }


def _fmt(values) -> str:
    """Shortest round-trip decimal form of each value (no negative zero)."""
    return " ".join(repr(float(v) + 0.0) for v in values)


class _Builder:
    """Accumulates URDF links and joints."""

    def __init__(self, name: str) -> None:
        self.robot = ET.Element("robot", name=name)
        for colour, rgba in _COLOURS.items():
            ET.SubElement(
                ET.SubElement(self.robot, "material", name=colour), "color", rgba=_fmt(rgba)
            )

    def link(self, name: str, visuals: tuple = ()) -> None:
        link = ET.SubElement(self.robot, "link", name=name)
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
        joint = ET.SubElement(self.robot, "joint", name=name, type=kind)
        rpy = (0, 0, 0) if rotation is None else rpy_from_rotation(rotation)
        ET.SubElement(joint, "origin", xyz=_fmt(xyz), rpy=_fmt(rpy))
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=child)
        if kind == "revolute":
            ET.SubElement(joint, "axis", xyz=_fmt(axis))
            ET.SubElement(
                joint, "limit", lower=f"-{_LIMIT}", upper=_LIMIT, effort="1000", velocity="10"
            )

    def text(self) -> str:
        ET.indent(self.robot)
        return '<?xml version="1.0"?>\n' + ET.tostring(self.robot, encoding="unicode") + "\n"


def _cylinder_x(length: float, radius: float, colour: str) -> tuple:
    """A cylinder from the frame origin along +x."""
    return ("cylinder", (radius, length), (length / 2, 0, 0), (0, math.pi / 2, 0), colour)


def _leg_geometry(design: MachineDesign, index: int) -> dict[str, np.ndarray]:
    """Frame placements of leg ``index`` that put the passive zero at the reference pose."""
    kin = inverse_kinematics(design, design.reference_pose)
    axis, swing = design.actuator_axes[index], design.swing_axes[index]
    actuator = np.column_stack([swing, np.cross(axis, swing), axis])  # Q_i0 of (6.47)
    t = kin.theta1[index]
    spin = np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]])
    link1 = actuator @ spin
    link2_dir = link1.T @ (kin.link2_vectors[index] / np.linalg.norm(kin.link2_vectors[index]))
    normal = np.cross([0.0, 0.0, 1.0], link2_dir)
    normal /= np.linalg.norm(normal)
    hooke = np.column_stack([link2_dir, normal, np.cross(link2_dir, normal)])
    link2 = link1 @ hooke
    Q = design.reference_pose.rotation
    return {
        "actuator": actuator,
        "hooke": hooke,
        "platform_xyz": link2.T @ (-kin.platform_offsets[index]),
        "platform_rotation": link2.T @ Q,
    }


def _add_leg(b: _Builder, design: MachineDesign, leg: LegDesign, closed: bool) -> None:
    """Append leg ``leg`` below link ``base``; ``closed`` ends it at the platform centre."""
    index = design.legs.index(leg)
    g = _leg_geometry(design, index)
    k, l1, l2 = f"leg{leg.number}", leg.link1_length, leg.link2_length
    joint = b.joint
    b.link(f"{k}_bend_a", (("cylinder", (0.02, 0.05), (0, 0, 0), (0, 0, 0), "actuator"),))
    joint(
        f"{k}_actuated",
        "revolute",
        "base",
        f"{k}_bend_a",
        design.base_points[index],
        g["actuator"],
        (0, 0, 1),
    )
    b.link(f"{k}_bend_b")
    joint(f"{k}_virtual_inplane", "revolute", f"{k}_bend_a", f"{k}_bend_b", axis=(0, 0, 1))
    b.link(f"{k}_link1", (_cylinder_x(l1, 0.010, "link1"),))
    joint(f"{k}_virtual_outofplane", "revolute", f"{k}_bend_b", f"{k}_link1", axis=(0, -1, 0))
    b.link(f"{k}_cross", (("sphere", (0.016,), (0, 0, 0), (0, 0, 0), "joint"),))
    joint(f"{k}_passive_hooke1", "revolute", f"{k}_link1", f"{k}_cross", (l1, 0, 0), axis=(0, 0, 1))
    b.link(f"{k}_link2", (_cylinder_x(l2, 0.007, "link2"),))
    joint(
        f"{k}_passive_hooke2",
        "revolute",
        f"{k}_cross",
        f"{k}_link2",
        rotation=g["hooke"],
        axis=(0, 1, 0),
    )
    if not closed:
        b.link(f"{k}_sph_centre", (("sphere", (0.012,), (0, 0, 0), (0, 0, 0), "joint"),))
        joint(f"{k}_sph_centre_frame", "fixed", f"{k}_link2", f"{k}_sph_centre", (l2, 0, 0))
        return
    b.link(f"{k}_sph_a")
    joint(f"{k}_passive_sph1", "revolute", f"{k}_link2", f"{k}_sph_a", (l2, 0, 0), axis=(0, 0, 1))
    b.link(f"{k}_sph_b")
    joint(f"{k}_passive_sph2", "revolute", f"{k}_sph_a", f"{k}_sph_b", axis=(0, 1, 0))
    b.link(f"{k}_sph_body", (("sphere", (0.012,), (0, 0, 0), (0, 0, 0), "joint"),))
    joint(f"{k}_passive_sph3", "revolute", f"{k}_sph_b", f"{k}_sph_body", axis=(1, 0, 0))
    b.link(f"{k}_platform")
    joint(
        f"{k}_platform_frame",
        "fixed",
        f"{k}_sph_body",
        f"{k}_platform",
        g["platform_xyz"],
        g["platform_rotation"],
    )


def leg_urdf(design: MachineDesign, number: int) -> str:
    """URDF text of the serial chain of leg ``number``, base to platform centre."""
    b = _Builder(f"{design.name}_leg{number}")
    b.link("base")
    _add_leg(b, design, design.leg(number), closed=True)
    return b.text()


def assembled_urdf(design: MachineDesign) -> str:
    """URDF text of the whole machine as a tree; the platform hangs on the first leg."""
    b = _Builder(design.name)
    thickness = 0.01
    b.link(
        "base",
        (("cylinder", (design.base_radius, thickness), (0, 0, -thickness / 2), (0, 0, 0), "base"),),
    )
    first = design.legs[0]
    for leg in design.legs:
        _add_leg(b, design, leg, closed=leg is first)
    b.link(
        "platform",
        (
            (
                "cylinder",
                (design.platform_radius, thickness),
                (0, 0, thickness / 2),
                (0, 0, 0),
                "platform",
            ),
        ),
    )
    b.joint("platform_frame", "fixed", f"leg{first.number}_platform", "platform")
    for leg, offset in zip(design.legs, design.platform_points_local):
        b.link(f"platform_anchor_{leg.number}")
        b.joint(
            f"platform_anchor_{leg.number}_frame",
            "fixed",
            "platform",
            f"platform_anchor_{leg.number}",
            offset,
        )
    return b.text()


def loop_closure_sidecar(design: MachineDesign) -> str:
    """YAML sidecar of :func:`assembled_urdf`, in example-parallel-robots' convention.

    ``closed_loop`` pairs the frames that coincide, ``type`` gives each closure's kind
    and ``name_mot`` the actuated joints; ``name_virtual`` lists the virtual joints,
    whose stiffnesses come from the design file (k_act, k_link).
    """
    others = design.legs[1:]
    kinds = ["'3d'"] * len(others)
    pairs = ", ".join(f"['leg{g.number}_sph_centre', 'platform_anchor_{g.number}']" for g in others)
    motors = ", ".join(f"'leg{g.number}_actuated'" for g in design.legs)
    virtual = ", ".join(f"'{n}'" for g in design.legs for n in leg_joint_names(g.number)["virtual"])
    return (
        f"# Loop closures of {design.name}.urdf (generated by pkmkit; do not edit).\n"
        f"closed_loop: [{pairs}]\n"
        f"type: [{', '.join(kinds)}]\n"
        f"name_mot: [{motors}]\n"
        f"name_virtual: [{virtual}]\n"
    )


def model_files(design: MachineDesign) -> dict[str, str]:
    """File name → text of every generated model file of ``design``."""
    files = {f"leg{g.number}.urdf": leg_urdf(design, g.number) for g in design.legs}
    files[f"{design.name}.urdf"] = assembled_urdf(design)
    files[f"{design.name}.yaml"] = loop_closure_sidecar(design)
    return files


def write_models(design: MachineDesign, out: str | Path) -> list[Path]:
    """Write :func:`model_files` into ``out/<mechanism>/``; return the paths written."""
    folder = Path(out) / design.name
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in model_files(design).items():
        path = folder / name
        path.write_text(text, encoding="utf-8")
        paths.append(path)
    return paths
