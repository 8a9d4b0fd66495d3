"""Design data: validated, frozen descriptions of machines, and the design-file reader.

Nothing here computes kinematics; every other layer reads these objects.
"""

from .arm import ArmDesign
from .chain import Chain, ChainDesign, ChainJoint
from .imported import ImportedDesign
from .loader import available_designs, design_from_dict, load_design, models_dir
from .machine import LegDesign, MachineDesign, Workspace
from .passive_leg import PassiveJoint, PassiveLeg

__all__ = [
    "ArmDesign",
    "Chain",
    "ChainDesign",
    "ChainJoint",
    "ImportedDesign",
    "LegDesign",
    "MachineDesign",
    "PassiveJoint",
    "PassiveLeg",
    "Workspace",
    "available_designs",
    "design_from_dict",
    "load_design",
    "models_dir",
]
