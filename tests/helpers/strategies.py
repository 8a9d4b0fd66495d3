"""Hypothesis strategies: random valid designs around the reference machines, and poses."""

from __future__ import annotations

import copy
import math
import sys

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st

from pkmkit import PkmError, Pose, analytic_stiffness
from pkmkit.design import design_from_dict, models_dir

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

REFERENCE_DATA = {
    name: tomllib.loads((models_dir() / f"{name}.toml").read_text(encoding="utf-8"))
    for name in ("rus6", "rus5p", "rus4p", "rus3p")
}


def _rotate_z(vector, angle):
    c, s = math.cos(angle), math.sin(angle)
    x, y, z = vector
    return [c * x - s * y, s * x + c * y, z]


def design_data(name: str, draw) -> dict:
    """Reference data of ``name`` with dimensions and angles drawn around it."""
    data = copy.deepcopy(REFERENCE_DATA[name])
    floats = st.floats
    data["geometry"]["base_radius"] = draw(floats(0.12, 0.18))
    data["geometry"]["platform_radius"] = draw(floats(0.045, 0.075))
    data["layout"]["base_offset_deg"] = draw(floats(36.0, 50.0))
    data["layout"]["platform_offset_deg"] = draw(floats(15.0, 30.0))
    data["legs"]["link1_length"] = draw(floats(0.42, 0.50))
    data["legs"]["link2_length"] = draw(floats(0.32, 0.40))
    data["legs"]["beta_deg"] = draw(floats(-8.0, 8.0))
    data["stiffness"]["k_act"] = draw(floats(200.0, 5000.0))
    return data


def rotated_data(data: dict, angle: float) -> dict:
    """The same machine turned by ``angle`` (rad) about the world z-axis.

    Attachment angles turn in the base and in the platform, so the platform frame of the
    turned machine is R Q Rᵀ where the original's is Q.
    """
    data = copy.deepcopy(data)
    degrees = math.degrees(angle)
    data["layout"]["pair_centres_deg"] = [c + degrees for c in data["layout"]["pair_centres_deg"]]
    data["reference_pose"]["position"] = _rotate_z(data["reference_pose"]["position"], angle)
    for joint in data.get("passive_leg", {}).get("joints", []):
        joint["axis"] = _rotate_z(joint["axis"], angle)
        joint["location"] = _rotate_z(joint["location"], angle)
    data.pop("workspace", None)
    return data


@st.composite
def designs(draw, names=("rus6", "rus5p", "rus4p", "rus3p")):
    """A random valid design (and its raw data) around one of the reference machines."""
    name = draw(st.sampled_from(names))
    data = design_data(name, draw)
    return design_from_dict(data), data


@st.composite
def poses(draw, design):
    """A reachable, non-singular platform pose of ``design`` near its reference pose."""
    from pkmkit import platform_pose

    reference = design.reference_pose
    offsets = np.array([draw(st.floats(-0.06, 0.06)) for _ in range(3)])
    angles = np.radians([draw(st.floats(-12.0, 12.0)) for _ in range(3)])
    candidate = Pose.from_xyz_rpy(*(reference.position + offsets), *angles)
    try:
        pose = platform_pose(
            design, candidate if design.passive_leg is None else _task_of(design, candidate)
        )[0]
        analytic_stiffness(design, pose)
    except PkmError:
        assume(False)
    return pose


def _task_of(design, pose):
    from pkmkit.kinematics import task_values

    return task_values(pose, design.task_coordinates)
