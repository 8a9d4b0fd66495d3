"""The naming scheme of pkmkit's model files: joints and frames by role.

Writers (:mod:`pkmkit.urdf.legs`, :mod:`pkmkit.urdf.assembly`) and readers
(:mod:`pkmkit.pinocchio.models`) both take names from here, so that a reader never
needs a writer. A joint's name gives its role: ``leg3_actuated``,
``leg3_virtual_inplane``, ``leg3_passive_hooke1``, ``constraining_virtual_torsion``.
"""

from __future__ import annotations

from ..design.base import Design
from ..design.passive_leg import PassiveJoint
from ..design.rus import RusDesign

__all__ = [
    "PASSIVE_LEG_FILE",
    "PASSIVE_PLATFORM_FRAME",
    "PLATFORM_FRAME",
    "anchor_frame",
    "assembled_files",
    "chain_joint_name",
    "chain_platform_frame",
    "leg_file",
    "leg_joint_names",
    "leg_platform_frame",
    "passive_joint_name",
    "passive_joint_names",
    "sphere_centre_frame",
]

PLATFORM_FRAME = "platform"
"""Frame of the assembled model at the platform centre."""
PASSIVE_PLATFORM_FRAME = "constraining_platform"
"""Frame of the passive leg's model at the platform centre."""
PASSIVE_LEG_FILE = "constraining_leg.urdf"


def leg_file(number: int) -> str:
    """File name of the model of leg ``number``."""
    return f"leg{number}.urdf"


def assembled_files(design: Design) -> tuple[str, str]:
    """File names of the assembled model and of its loop-closure sidecar."""
    return f"{design.name}.urdf", f"{design.name}.yaml"


def leg_joint_names(number: int) -> dict[str, list[str]]:
    """The movable joints of leg ``number`` by role, in chain order."""
    k = f"leg{number}"
    return {
        "actuated": [f"{k}_actuated"],
        "virtual": [f"{k}_virtual_inplane", f"{k}_virtual_outofplane"],
        "passive": [f"{k}_passive_hooke1", f"{k}_passive_hooke2"]
        + [f"{k}_passive_sph{j}" for j in (1, 2, 3)],
    }


def leg_platform_frame(number: int) -> str:
    """Frame at the platform centre at the end of leg ``number``'s chain."""
    return f"leg{number}_platform"


def sphere_centre_frame(number: int) -> str:
    """Frame at the spherical-joint centre of an open leg in the assembled tree."""
    return f"leg{number}_sph_centre"


def anchor_frame(number: int) -> str:
    """Frame of the platform at leg ``number``'s attachment point P_i."""
    return f"platform_anchor_{number}"


def passive_joint_name(joint: PassiveJoint) -> str:
    """URDF name of a joint of the passive leg: its role (real joints are passive)."""
    return f"constraining_{'passive' if joint.role == 'real' else 'virtual'}_{joint.name}"


def passive_joint_names(design: RusDesign) -> dict[str, list[str]]:
    """The joints of the passive leg by role, in chain order."""
    names: dict[str, list[str]] = {"passive": [], "virtual": []}
    for joint in design.passive_leg.joints:
        names["passive" if joint.role == "real" else "virtual"].append(passive_joint_name(joint))
    return names


def chain_joint_name(leg: str, joint) -> str:
    """URDF name of a joint of a chain design's leg: leg, role, name."""
    return f"{leg}_{joint.role}_{joint.name}"


def chain_platform_frame(leg: str) -> str:
    """Frame at the platform centre at the end of a chain design's leg."""
    return f"{leg}_platform"
