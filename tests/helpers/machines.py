"""Machines, poses and text checks that many tests share (the fixtures that use them are
in ``conftest.py``)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from pkmkit import Pose

SIX_DOF_MACHINES = ["rus6"]

# Reference, off-centre, tilted, and a mixed pose (m, degrees).
POSES_XYZ_RPY_DEG = {
    "reference": (0.0, 0.0, 0.68, 0.0, 0.0, 0.0),
    "off-centre": (0.03, -0.02, 0.66, 0.0, 0.0, 0.0),
    "tilted": (0.0, 0.0, 0.70, 6.0, -4.0, 0.0),
    "mixed": (-0.025, 0.015, 0.72, -3.0, 5.0, 8.0),
}


def make_pose(values: tuple[float, ...]) -> Pose:
    x, y, z, roll, pitch, yaw = values
    return Pose.from_xyz_rpy(x, y, z, *np.radians([roll, pitch, yaw]))


def random_reachable_poses(design, count: int, seed: int) -> list[Pose]:
    """Random poses around the reference pose, kept only if every leg reaches them."""
    from pkmkit import UnreachablePose, inverse_kinematics

    rng = np.random.default_rng(seed)
    poses = []
    while len(poses) < count:
        x, y = rng.uniform(-0.04, 0.04, 2)
        z = rng.uniform(0.62, 0.74)
        angles = np.radians(rng.uniform(-8.0, 8.0, 3))
        candidate = Pose.from_xyz_rpy(x, y, z, *angles)
        try:
            inverse_kinematics(design, candidate)
        except UnreachablePose:
            continue
        poses.append(candidate)
    return poses


MACHINES = ["rus6", "rus5p", "rus4p", "rus3p"]
PASSIVE_MACHINES = ["rus5p", "rus4p", "rus3p"]

# Offsets from the reference task coordinates (m, degrees), applied where the machine
# has the coordinate.
TASK_OFFSETS = {
    "reference": {},
    "off-centre": {"x": 0.02, "y": -0.015},
    "tilted": {"z": 0.02, "roll": 4.0, "pitch": -3.0},
    "mixed": {"x": -0.025, "y": 0.01, "z": -0.03, "roll": -3.0, "pitch": 5.0, "yaw": 6.0},
}


def task_sample(design, offsets: dict[str, float]) -> np.ndarray:
    """The reference task coordinates of ``design`` moved by ``offsets`` (SI)."""
    from pkmkit import platform_pose

    task = platform_pose(design)[1].copy()
    for i, name in enumerate(design.task_coordinates):
        value = offsets.get(name, 0.0)
        task[i] += np.radians(value) if name in ("roll", "pitch", "yaw") else value
    return task


def random_reachable_tasks(design, count: int, seed: int) -> list[np.ndarray]:
    """Random task coordinates around the reference, kept if the machine reaches them."""
    from pkmkit import PkmError
    from pkmkit.registry import stiffness

    rng = np.random.default_rng(seed)
    tasks = []
    while len(tasks) < count:
        offsets = {name: rng.uniform(-0.04, 0.04) for name in ("x", "y", "z")}
        offsets.update({name: rng.uniform(-8.0, 8.0) for name in ("roll", "pitch", "yaw")})
        candidate = task_sample(design, offsets)
        try:
            stiffness(design, candidate)
        except PkmError:
            continue
        tasks.append(candidate)
    return tasks


def cli_pose_args(design, task) -> list[str]:
    """The ``--pose`` values of task coordinates: lengths in m, angles in degrees."""
    return [
        f"{np.degrees(v) if n in ('roll', 'pitch', 'yaw') else v:.12g}"
        for n, v in zip(design.task_coordinates, task)
    ]


_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def assert_same_text_but_rounding(made: str, committed: str, where: str) -> None:
    """The same text, its numbers equal to a few ulp: a committed generated file against
    the generator's output, which another numpy build may round differently."""
    assert _NUMBER.split(made) == _NUMBER.split(committed), where
    for a, b in zip(_NUMBER.findall(made), _NUMBER.findall(committed), strict=True):
        # 1e-13, and 1e-18 m for zeros: a beam's compliance passes through a 6x6 inverse
        # (about 20 ulp apart between numpy builds, seen with numpy 2.4)
        assert float(a) == pytest.approx(float(b), rel=1e-13, abs=1e-18), f"{where}: {a} != {b}"


STIFFNESS_JSON_KEYS = {
    "mechanism",
    "method",
    "pose",
    "axes",
    "stiffness",
    "compliance",
    "indices",
    "condition_A",
    "condition_B",
    "flag_limit",
    "flagged",
    "warnings",
}
"""The keys of `pkmkit stiffness --json`, for every kind of design."""


CHAIN_FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "chains"
"""The joint-by-joint files of the designs that became architectures."""


def k_link_of(design, value: float = 1e5):
    """``value`` where the design has lumped link springs, else None: the API refuses a
    k_link that would change nothing."""
    return value if design.lumped_links else None
