"""Design data: validated, frozen descriptions of machines, and the design-file reader.

Nothing here computes kinematics; every other layer reads these objects.
"""

from .arm import ArmDesign
from .base import DESIGN_KINDS, Design, DesignKind, require_kind
from .chain import Chain, ChainDesign, ChainJoint
from .imported import ImportedDesign
from .loader import available_designs, design_from_dict, load_design, models_dir
from .passive_leg import PassiveJoint, PassiveLeg
from .rus import LegDesign, RusDesign
from .workspace import Workspace

__all__ = [
    "DESIGN_KINDS",
    "ArmDesign",
    "Chain",
    "ChainDesign",
    "ChainJoint",
    "Design",
    "DesignKind",
    "ImportedDesign",
    "LegDesign",
    "PassiveJoint",
    "PassiveLeg",
    "RusDesign",
    "Workspace",
    "available_designs",
    "design_from_dict",
    "load_design",
    "models_dir",
    "require_kind",
]


def __getattr__(name: str):
    """``MachineDesign``, the R-U-S design class's name before 0.2, with a warning."""
    if name == "MachineDesign":
        import warnings

        warnings.warn(
            "pkmkit.design.MachineDesign is now RusDesign; the old name goes in 0.3",
            DeprecationWarning,
            stacklevel=2,
        )
        return RusDesign
    raise AttributeError(f"module 'pkmkit.design' has no attribute {name!r}")
