"""The Pinocchio routes: URDF leg models closed by Newton on SE(3), frame Jacobians split
by joint role and the virtual-joint method (:mod:`~pkmkit.pinocchio.legs`), and the
assembled tree with Pinocchio's loop-closure constraints
(:mod:`~pkmkit.pinocchio.constraints`). No formula of the book is used here."""

from .chains import PinocchioChains
from .constraints import ConstraintMachine
from .imported import ImportedMachine
from .legs import CLOSURE_TOLERANCE, LegSolution, PinocchioMachine, pinocchio_stiffness
from .models import LegModel, build_model, leg_model, read_model_file
from .passive import PinocchioPassiveLeg
from .second_parser import compare_parsers
from .seeds import leg_frames, seed_joints
from .serial import SerialArm
from .sidecar import Sidecar, load_sidecar, parse_sidecar
from .verify import GEOMETRY_TOLERANCE, load_model_folder

__all__ = [
    "CLOSURE_TOLERANCE",
    "GEOMETRY_TOLERANCE",
    "ConstraintMachine",
    "ImportedMachine",
    "LegModel",
    "LegSolution",
    "PinocchioChains",
    "PinocchioMachine",
    "PinocchioPassiveLeg",
    "SerialArm",
    "Sidecar",
    "build_model",
    "compare_parsers",
    "leg_frames",
    "leg_model",
    "load_model_folder",
    "load_sidecar",
    "parse_sidecar",
    "pinocchio_stiffness",
    "read_model_file",
    "seed_joints",
]
