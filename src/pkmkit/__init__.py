"""pkmkit: kinetostatics of parallel kinematic machines with revolute actuators.

Implements the models of D. Zhang, *Parallel Robotic Machine Tools*, ch. 6, by three
routes: the book's closed-form formulas, URDF leg models in Pinocchio with the
virtual-joint method, and Pinocchio's loop-closure constraints on the assembled machine.
"""

from .analytic import analytic_stiffness, platform_pose
from .batch import BatchResult, batch_stiffness
from .constraint_route import ConstraintMachine
from .design import LegDesign, MachineDesign
from .errors import (
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    PkmError,
    SingularConfiguration,
    UnknownMechanism,
    UnreachablePose,
)
from .kinematics import LegKinematics, inverse_kinematics
from .loader import available_designs, load_design
from .pinocchio_route import PinocchioMachine, pinocchio_stiffness
from .pose import BOOK_AXES, CARTESIAN_AXES, Pose
from .result import StiffnessResult
from .virtual_joints import virtual_joint_stiffness

__version__ = "0.1.0"

__all__ = [
    "BOOK_AXES",
    "CARTESIAN_AXES",
    "BatchResult",
    "ConstraintMachine",
    "InvalidDesign",
    "InvalidParameter",
    "LegDesign",
    "LegKinematics",
    "MachineDesign",
    "ModelFileError",
    "PinocchioMachine",
    "PkmError",
    "Pose",
    "SingularConfiguration",
    "StiffnessResult",
    "UnknownMechanism",
    "UnreachablePose",
    "analytic_stiffness",
    "available_designs",
    "batch_stiffness",
    "inverse_kinematics",
    "load_design",
    "pinocchio_stiffness",
    "platform_pose",
    "virtual_joint_stiffness",
]
