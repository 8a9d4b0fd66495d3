"""pkmkit: kinetostatics and stiffness of parallel kinematic machines, on Pinocchio.

It implements D. Zhang, *Parallel Robotic Machine Tools*, ch. 6 (R-U-S machines, with
and without a passive constraining leg), and extends it to machines whose legs are
chains of joints, imported Extended-URDF models and serial arms. Each result comes from
independent routes that agree to rounding: the book's closed forms
(:mod:`pkmkit.analytic`), the product of exponentials of joint screws
(:mod:`pkmkit.screw`), URDF models in Pinocchio with the virtual-joint method and with
loop-closure constraints (:mod:`pkmkit.pinocchio`), and matrix structural analysis
(:mod:`pkmkit.msa`); :mod:`pkmkit.batch` evaluates many poses at once.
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
from .spatial.pose import BOOK_AXES, CARTESIAN_AXES, Pose
from .statics.result import BatchResult, StiffnessResult
from .statics.vjm import virtual_joint_stiffness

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
