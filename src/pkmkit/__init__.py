"""pkmkit: kinetostatics of parallel kinematic machines with revolute actuators.

Implements the models of D. Zhang, *Parallel Robotic Machine Tools*, ch. 6, by three
routes: the book's closed-form formulas (:mod:`pkmkit.analytic`), URDF leg models in
Pinocchio with the virtual-joint method, and Pinocchio's loop-closure constraints on
the assembled machine (:mod:`pkmkit.pinocchio`); each also runs batched over many poses
(:mod:`pkmkit.batch`).
"""

from .analytic import analytic_stiffness
from .batch import batch_stiffness
from .design import LegDesign, MachineDesign, available_designs, load_design
from .errors import (
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    NumericalFailure,
    OutputError,
    PkmError,
    SingularConfiguration,
    UnknownMechanism,
    UnreachablePose,
)
from .kinematics import LegKinematics, inverse_kinematics, platform_pose
from .pinocchio import ConstraintMachine, PinocchioMachine, pinocchio_stiffness
from .pose import BOOK_AXES, CARTESIAN_AXES, Pose
from .result import BatchResult, StiffnessResult
from .vjm import virtual_joint_stiffness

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
    "NumericalFailure",
    "OutputError",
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
