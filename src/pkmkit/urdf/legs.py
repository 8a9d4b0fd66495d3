"""URDF models of the actuated legs and of the passive constraining leg.

Each actuated leg is the serial chain of docs/design-notes.md, from the base to a frame at
the platform centre::

    leg<k>_actuated           revolute about the actuator axis a_i at B_i (q = θ_i1)
    leg<k>_virtual_inplane    revolute, coaxial: in-plane bending of link 1
    leg<k>_virtual_outofplane revolute about d_i × a_i: out-of-plane bending (θ_i2)
    (link 1, length l_i1)
    leg<k>_passive_hooke1     revolute parallel to the actuator axis at B'_i
    leg<k>_passive_hooke2     revolute normal to it and to link 2
    (link 2, length l_i2)
    leg<k>_passive_sph1..3    three concurrent revolutes at P_i (spherical joint)
    leg<k>_platform           frame at the platform centre, platform axes

Joint values are the book's: the actuated joint reads θ_i1 (link 1 along
u_i = (−sin(θ_bi+β_i), cos(θ_bi+β_i), 0) at 0), the virtual joints are 0 when unloaded,
and the passive joints are 0 at the design's reference pose. Their zero positions are
computed once from the reference pose when the file is written; the Pinocchio route
then closes every leg by Newton's method on its own.

The passive constraining leg (§6.3) is written from the joint list of the design file:
``constraining_passive_<name>`` for its real joints, ``constraining_virtual_<name>`` for
its virtual ones, and the frame ``constraining_platform`` at the platform centre.
"""

from __future__ import annotations

import numpy as np

from ..design.rus import LegDesign, RusDesign
from ..kinematics.legs import actuator_frames, inverse_kinematics
from ..spatial.pose import rotation_about
from .names import (
    PASSIVE_PLATFORM_FRAME,
    leg_platform_frame,
    passive_joint_name,
    sphere_centre_frame,
)
from .xml import UrdfBuilder, cylinder_along, sphere

__all__ = ["add_leg", "add_passive_leg", "leg_urdf", "passive_leg_urdf"]


def _cylinder_x(length: float, radius: float, colour: str) -> tuple:
    """A cylinder from the frame origin along +x."""
    return cylinder_along((1.0, 0.0, 0.0), (0.0, 0.0, 0.0), length, radius, colour)


def _leg_geometry(design: RusDesign, index: int) -> dict[str, np.ndarray]:
    """Frame placements of leg ``index`` that put the passive zero at the reference pose."""
    kin = inverse_kinematics(design, design.reference_pose)
    actuator = actuator_frames(design)[index]  # Q_i0 of (6.47)
    link1 = actuator @ rotation_about(2, kin.theta1[index])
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


def add_leg(b: UrdfBuilder, design: RusDesign, leg: LegDesign, closed: bool) -> None:
    """Append ``leg`` below link ``base``.

    ``closed`` ends it with the spherical joint and the platform-centre frame; otherwise
    it ends at the spherical-joint centre, frame ``leg<k>_sph_centre``, for a 3-D closure.
    """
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
        centre = sphere_centre_frame(leg.number)
        b.link(centre, (("sphere", (0.012,), (0, 0, 0), (0, 0, 0), "joint"),))
        joint(f"{centre}_frame", "fixed", f"{k}_link2", centre, (l2, 0, 0))
        return
    b.link(f"{k}_sph_a")
    joint(f"{k}_passive_sph1", "revolute", f"{k}_link2", f"{k}_sph_a", (l2, 0, 0), axis=(0, 0, 1))
    b.link(f"{k}_sph_b")
    joint(f"{k}_passive_sph2", "revolute", f"{k}_sph_a", f"{k}_sph_b", axis=(0, 1, 0))
    b.link(f"{k}_sph_body", (("sphere", (0.012,), (0, 0, 0), (0, 0, 0), "joint"),))
    joint(f"{k}_passive_sph3", "revolute", f"{k}_sph_b", f"{k}_sph_body", axis=(1, 0, 0))
    platform = leg_platform_frame(leg.number)
    b.link(platform)
    joint(
        f"{platform}_frame",
        "fixed",
        f"{k}_sph_body",
        platform,
        g["platform_xyz"],
        g["platform_rotation"],
    )


def leg_urdf(design: RusDesign, number: int) -> str:
    """URDF text of the serial chain of leg ``number``, base to platform centre."""
    b = UrdfBuilder(f"{design.name}_leg{number}")
    b.link("base")
    add_leg(b, design, design.leg(number), closed=True)
    return b.text()


def add_joint_chain(
    b: UrdfBuilder,
    joints: list[tuple[str, str, tuple, tuple, float]],
    prefix: str,
    platform_frame: str,
    reference,
    colour: str,
    bodies: dict[int, list] | None = None,
    segments: dict[int, np.ndarray] | None = None,
) -> None:
    """Append a chain of joints below ``base``; its last frame is ``platform_frame``, at
    the platform frame of the reference pose.

    ``joints`` holds (URDF name, type, axis, location, slide length) in chain order.
    Every joint frame is parallel to the world frame at the reference pose, at the
    joint's location, so that the axes can be written as they are. ``bodies`` adds, to
    the link after joint k, rigid bodies (mass, centre, inertia; world frame at the
    reference pose). ``segments`` draws, on the link after joint k, a bar from the joint
    to a point (world offset at the reference pose): a link of fixed length.
    """
    parent, previous = "base", np.zeros(3)
    for index, (name, kind, axis, location, length) in enumerate(joints):
        location = np.array(location)
        child = f"{prefix}{index + 1}"
        if kind == "prismatic":  # the moving rod: the upper half of the slide
            half = np.array(axis) * length / 2
            visuals = [cylinder_along(axis, half, length / 2, 0.007, colour)]
        else:
            visuals = [sphere(0.018, colour)]
        if segments and index in segments:
            bar = np.asarray(segments[index], dtype=float)
            size = float(np.linalg.norm(bar))
            visuals.append(cylinder_along(bar / size, np.zeros(3), size, 0.009, colour))
        following = joints[index + 1] if index + 1 < len(joints) else None
        if following is not None and following[1] == "prismatic":  # its housing
            start = np.array(following[3]) - location
            visuals.append(cylinder_along(following[2], start, following[4] / 2, 0.014, colour))
        extra = tuple(
            (mass, np.asarray(centre) - location, inertia)
            for mass, centre, inertia in (bodies or {}).get(index, ())
        )
        b.link(child, tuple(visuals), extra)
        b.joint(name, kind, parent, child, location - previous, axis=axis)
        parent, previous = child, location
    b.link(platform_frame)
    b.joint(
        f"{platform_frame}_frame",
        "fixed",
        parent,
        platform_frame,
        reference.position - previous,
        reference.rotation,
    )


def add_passive_leg(b: UrdfBuilder, design: RusDesign) -> None:
    """Append the passive leg below ``base``; its last frame is ``constraining_platform``."""
    joints = [
        (passive_joint_name(j), j.type, j.axis, j.location, j.length)
        for j in design.passive_leg.joints
    ]
    add_joint_chain(
        b, joints, "constraining_body", PASSIVE_PLATFORM_FRAME, design.reference_pose, "constraint"
    )


def passive_leg_urdf(design: RusDesign) -> str:
    """URDF text of the passive constraining leg, base to platform centre."""
    b = UrdfBuilder(f"{design.name}_constraining_leg")
    b.link("base")
    add_passive_leg(b, design)
    return b.text()
