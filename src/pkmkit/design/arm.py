"""Serial arms of example-robot-data as machines with one chain: design data.

A serial robot is the simplest machine of all: one chain, every joint actuated. pkmkit
reads the arms that the ``example-robot-data`` package ships (its URDF files), with a
joint stiffness k_act for every joint; the Pinocchio route gives their Cartesian
stiffness at the end effector (:mod:`pkmkit.pinocchio.serial`).
"""

from __future__ import annotations

import importlib.metadata
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..core.validate import STIFFNESS_RANGE, in_range, is_real_number
from ..errors import InvalidDesign, UnknownMechanism
from .base import DesignKind
from .tool import Tool
from .workspace import Workspace

__all__ = ["ARMS", "ArmDesign", "arm_design", "robots_dir"]

_PI = 3.141592653589793
_UR_READY = (0.0, -_PI / 2, _PI / 2, -_PI / 2, -_PI / 2, 0.0)

# name → (URDF below robots/, end-effector frame, joints locked at their neutral value,
# the ready configuration: the reference of tables and maps, away from singularities)
ARMS: dict[str, tuple[str, str, tuple[str, ...], tuple[float, ...]]] = {
    "ur3": ("ur_description/urdf/ur3_robot.urdf", "tool0", (), _UR_READY),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "tool0", (), _UR_READY),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "tool0", (), _UR_READY),
    "panda": (
        "panda_description/urdf/panda.urdf",
        "panda_hand_tcp",
        ("panda_finger_joint1", "panda_finger_joint2"),
        (0.0, -_PI / 4, 0.0, -3 * _PI / 4, 0.0, _PI / 2, _PI / 4),
    ),
}

DEFAULT_JOINT_STIFFNESS = 1e5
"""N·m/rad: the order of a harmonic-drive joint of a collaborative arm; set your own with
``--k-act``."""


def robots_dir() -> Path:
    """The ``robots`` folder of the installed example-robot-data (a data-only package:
    its files sit under ``cmeel.prefix/share``)."""
    try:
        share = importlib.metadata.distribution("example-robot-data").locate_file(
            "cmeel.prefix/share"
        )
    except importlib.metadata.PackageNotFoundError as err:  # pragma: no cover
        raise UnknownMechanism("example-robot-data", sorted(ARMS)) from err
    return Path(str(share)) / "example-robot-data" / "robots"


@dataclass(frozen=True)
class ArmDesign:
    """A serial arm (one chain, every joint actuated with stiffness ``k_act``).

    Attributes:
        name: The arm's name (``"ur5"``).
        urdf: Its URDF file.
        frame: The end-effector frame, where stiffness is expressed.
        locked: Joints held at their neutral value (a gripper's fingers).
        ready: The reference configuration (rad), where tables are taken.
        k_act: Stiffness of every joint (N·m/rad).
        workspace: Region of maps: its ranges are offsets (m, rad) from the end-effector
            pose at the ready configuration.
    """

    kind: ClassVar[DesignKind] = "arm"

    name: str
    urdf: str
    frame: str
    locked: tuple[str, ...] = ()
    ready: tuple[float, ...] = ()
    k_act: float = DEFAULT_JOINT_STIFFNESS
    description: str = ""
    workspace: Workspace = field(
        default_factory=lambda: Workspace(
            ranges={"x": (-0.05, 0.05), "y": (-0.05, 0.05)}, relative=True
        )
    )
    source: str | None = None

    def __post_init__(self) -> None:

        if not is_real_number(self.k_act) or not in_range(self.k_act, STIFFNESS_RANGE):
            raise InvalidDesign("k_act", self.k_act, "must lie in the stiffness range")

    task_coordinates = ("x", "y", "z", "roll", "pitch", "yaw")
    tool = Tool()
    platform_mass = None
    lumped_links = False
    constrained = False
    table_note = ""
    actuator_unit = "N·m/rad"

    @property
    def actuator_stiffnesses(self) -> np.ndarray:
        """The joint stiffness (every joint has k_act), N·m/rad."""
        return np.array([self.k_act])

    @property
    def dof(self) -> int:
        """Task coordinates of the end effector."""
        return 6

    def with_actuator_stiffness(self, k_act: float) -> ArmDesign:
        """A copy with every joint of stiffness ``k_act`` (N·m/rad)."""
        return replace(self, k_act=float(k_act))


def arm_design(name: str) -> ArmDesign:
    """The arm ``name`` of example-robot-data (see :data:`ARMS`)."""
    path, frame, locked, ready = ARMS[name]
    urdf = robots_dir() / path
    return ArmDesign(
        name=name,
        urdf=str(urdf),
        frame=frame,
        locked=locked,
        ready=ready,
        description=f"{name} of example-robot-data, joint stiffness k_act at every joint",
        source=str(urdf),
    )
