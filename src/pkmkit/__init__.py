"""pkmkit: kinetostatics of parallel kinematic machines with revolute actuators.

Implements the models of D. Zhang, *Parallel Robotic Machine Tools*, ch. 6, by the
book's closed-form route and by a Pinocchio route built on URDF leg models.
"""

from .analytic import analytic_stiffness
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
from .pose import BOOK_AXES, CARTESIAN_AXES, Pose
from .result import StiffnessResult

__version__ = "0.1.0"

__all__ = [
    "BOOK_AXES",
    "CARTESIAN_AXES",
    "InvalidDesign",
    "InvalidParameter",
    "LegDesign",
    "LegKinematics",
    "MachineDesign",
    "ModelFileError",
    "PkmError",
    "Pose",
    "SingularConfiguration",
    "StiffnessResult",
    "UnknownMechanism",
    "UnreachablePose",
    "analytic_stiffness",
    "available_designs",
    "inverse_kinematics",
    "load_design",
]
