"""URDF models of chain designs: one file per leg, the assembled tree, the sidecar.

Every leg is written as its chain (:func:`~pkmkit.urdf.legs.add_joint_chain`), joints
named by role (``leg3_actuated_slide``, ``leg3_passive_u1``, ``strut_virtual_torsion``),
ending at the frame ``<leg>_platform`` at the platform centre. The assembled tree hangs
the platform on the constraining leg (or the first leg); every other leg closes on the
platform with a 6-D closure of its end frame, so that no joint is dropped.
"""

from __future__ import annotations

import numpy as np

from ..design.chain import Chain, ChainDesign
from ..design.inertia import leg_bodies
from .legs import add_joint_chain
from .names import PLATFORM_FRAME, chain_joint_name, chain_platform_frame
from .xml import UrdfBuilder

__all__ = [
    "chain_assembled_urdf",
    "chain_leg_urdf",
    "chain_link_name",
    "chain_model_files",
    "chain_sidecar",
    "declared_bodies",
]


def _specs(leg: Chain) -> list[tuple]:
    """(URDF name, type, axis, location, slide length) of every joint of ``leg``: a
    real slide reaches to the next joint that is not virtual (or to the next joint); a
    virtual slide (a link's compliance) is drawn 1 mm long, i.e. not at all."""
    specs = []
    for k, joint in enumerate(leg.joints):
        length = 0.1
        rest = leg.joints[k + 1 :]
        following = [j for j in rest if j.role != "virtual"] or list(rest)
        if joint.type == "prismatic" and joint.role == "virtual":
            length = 0.001
        elif joint.type == "prismatic" and following:
            reach = np.array(following[0].location) - np.array(joint.location)
            length = max(float(reach @ np.array(joint.axis)), 0.05)
        specs.append(
            (chain_joint_name(leg.name, joint), joint.type, joint.axis, joint.location, length)
        )
    return specs


def _segments(leg: Chain) -> dict[int, np.ndarray]:
    """The links of fixed length to draw: from each joint to the next one where that is
    elsewhere and no real slide of the leg runs along the segment (a slide draws its own
    rod and housing)."""
    slides = [j for j in leg.joints if j.type == "prismatic" and j.role != "virtual"]
    out = {}
    for k, (joint, after) in enumerate(zip(leg.joints, leg.joints[1:])):
        start, end = np.array(joint.location), np.array(after.location)
        if np.linalg.norm(end - start) < 1e-6 or joint in slides or after in slides:
            continue
        on_slide = any(
            np.linalg.norm(np.cross(s.axis, start - np.array(s.location))) < 1e-9
            and np.linalg.norm(np.cross(s.axis, end - np.array(s.location))) < 1e-9
            for s in slides
        )
        if not on_slide:
            out[k] = end - start
    return out


def _carrier(design: ChainDesign) -> Chain:
    return design.constraining_leg or design.legs[0]


def declared_bodies(leg: Chain) -> dict[int, list]:
    """The declared masses of ``leg`` (:func:`~pkmkit.design.inertia.leg_bodies`) by the
    joint whose following link carries them: (mass kg, centre m and inertia kg·m² about
    it, world at the reference pose)."""
    bodies: dict[int, list] = {}
    for _, index, mass, centre, inertia in leg_bodies(leg):
        bodies.setdefault(index, []).append((mass, centre, inertia))
    return bodies


def _link_prefix(leg: Chain) -> str:
    """The URDF links of ``leg``: this prefix and the number of the joint before them,
    from 1 (:func:`~pkmkit.urdf.legs.add_joint_chain` numbers them)."""
    return f"{leg.name}_body"


def chain_link_name(leg: Chain, index: int) -> str:
    """The URDF link after joint ``index`` of ``leg``."""
    return f"{_link_prefix(leg)}{index + 1}"


def _add(b: UrdfBuilder, design: ChainDesign, leg: Chain) -> None:
    colour = "constraint" if leg is design.constraining_leg else "link1"
    add_joint_chain(
        b,
        _specs(leg),
        _link_prefix(leg),
        chain_platform_frame(leg.name),
        design.reference_pose,
        colour,
        declared_bodies(leg),
        _segments(leg),
    )


_PLATE = 0.01
"""Thickness of the drawn base and platform plates (m)."""


def _plates(design: ChainDesign) -> tuple[tuple, tuple]:
    """Visuals of a base plate under the legs' first joints and a platform plate
    through their last real joints, as discs whose radius reaches the farthest joint
    (drawing only: the plates carry no joint)."""
    legs = [leg for leg in design.legs if leg is not design.constraining_leg] or design.legs
    first = np.array([leg.joints[0].location for leg in legs])
    radius = max(float(np.max(np.hypot(first[:, 0], first[:, 1]))), 0.05)
    base = ("cylinder", (radius, _PLATE), (0, 0, first[:, 2].min() - _PLATE / 2), (0, 0, 0), "base")
    pose = design.reference_pose
    last = np.array([[j for j in leg.joints if j.role != "virtual"][-1].location for leg in legs])
    local = (last - pose.position) @ pose.rotation  # platform axes
    radius = max(float(np.max(np.hypot(local[:, 0], local[:, 1]))), 0.03)
    centre = (0.0, 0.0, float(np.mean(local[:, 2])))
    return base, ("cylinder", (radius, _PLATE), centre, (0, 0, 0), "platform")


def chain_leg_urdf(design: ChainDesign, leg: Chain) -> str:
    """URDF text of one leg, base to platform centre."""
    b = UrdfBuilder(f"{design.name}_{leg.name}")
    b.link("base")
    _add(b, design, leg)
    return b.text()


def chain_assembled_urdf(design: ChainDesign) -> str:
    """URDF text of the whole machine as a tree (module docstring)."""
    b = UrdfBuilder(design.name)
    base, platform = _plates(design)
    b.link("base", (base,))
    for leg in design.legs:
        _add(b, design, leg)
    payload = design.platform_mass
    bodies = () if payload is None else ((payload.mass, payload.centre, payload.inertia_matrix),)
    b.link(PLATFORM_FRAME, (platform,), bodies)
    b.joint(
        f"{PLATFORM_FRAME}_frame",
        "fixed",
        chain_platform_frame(_carrier(design).name),
        PLATFORM_FRAME,
    )
    return b.text()


def _flow(items) -> str:
    return "[" + ", ".join(items) + "]"


def chain_sidecar(design: ChainDesign) -> str:
    """YAML sidecar of :func:`chain_assembled_urdf`: 6-D closures of the other legs."""
    closing = [leg for leg in design.legs if leg is not _carrier(design)]
    pairs = [f"['{chain_platform_frame(leg.name)}', '{PLATFORM_FRAME}']" for leg in closing]
    names = {
        role: [
            f"'{chain_joint_name(leg.name, j)}'"
            for leg in design.legs
            for j in leg.joints
            if j.role == role
        ]
        for role in ("actuated", "virtual")
    }
    kinds = ["'6d'"] * len(pairs)
    return (
        f"# Loop closures of {design.name}.urdf (generated by pkmkit; do not edit).\n"
        f"closed_loop: {_flow(pairs)}\n"
        f"type: {_flow(kinds)}\n"
        f"name_mot: {_flow(names['actuated'])}\n"
        f"name_virtual: {_flow(names['virtual'])}\n"
    )


def chain_model_files(design: ChainDesign) -> dict[str, str]:
    """File name → text of every model file of a chain design."""
    files = {f"{leg.name}.urdf": chain_leg_urdf(design, leg) for leg in design.legs}
    files[f"{design.name}.urdf"] = chain_assembled_urdf(design)
    files[f"{design.name}.yaml"] = chain_sidecar(design)
    return files
