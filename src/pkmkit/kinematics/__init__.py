"""Kinematics shared by every route: the closed-form R-U-S leg IK, the passive leg's
screw kinematics and inverse kinematics, and the task coordinates of a pose."""

from ..spatial.task_space import TASK_UNITS, task_array, task_jacobian, task_values
from .chains import chain_pose
from .constraining import PassiveSolution, PoseInput
from .legs import LegKinematics, actuator_frames, inverse_kinematics, solve_legs
from .platform import passive_jacobian, rus_pose, solve_passive_leg
from .screws import chain_forward, chain_forward_batch

__all__ = [
    "TASK_UNITS",
    "LegKinematics",
    "PassiveSolution",
    "PoseInput",
    "actuator_frames",
    "chain_forward",
    "chain_forward_batch",
    "chain_pose",
    "inverse_kinematics",
    "passive_jacobian",
    "rus_pose",
    "solve_legs",
    "solve_passive_leg",
    "task_array",
    "task_jacobian",
    "task_values",
]
