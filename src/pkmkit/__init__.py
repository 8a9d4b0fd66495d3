"""pkmkit: kinetostatics and stiffness of parallel kinematic machines, on Pinocchio.

It implements D. Zhang, *Parallel Robotic Machine Tools*, ch. 6 (R-U-S machines, with
and without a passive constraining leg), and extends it to machines whose legs are
chains of joints, imported Extended-URDF models and serial arms. Each result comes from
independent routes that agree to rounding: the book's closed forms
(:mod:`pkmkit.analytic`), the product of exponentials of joint screws
(:mod:`pkmkit.screw`), URDF models in Pinocchio with the virtual-joint method and with
loop-closure constraints (:mod:`pkmkit.pinocchio`), and matrix structural analysis
(:mod:`pkmkit.msa`); :mod:`pkmkit.registry` chooses the route of a design, and
:func:`stiffness` and :func:`batch_stiffness` are the entry points for every design.
"""

from __future__ import annotations

import warnings
from importlib.metadata import PackageNotFoundError, version
from typing import Any

from .analytic import analytic_stiffness
from .design import Design, LegDesign, RusDesign, available_designs, load_design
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
from .kinematics import LegKinematics, inverse_kinematics
from .registry import (
    Route,
    batch_stiffness,
    iter_batches,
    platform_pose,
    reference_task,
    route,
    stiffness,
)
from .spatial.pose import BOOK_AXES, CARTESIAN_AXES, Pose
from .statics.result import BatchResult, StiffnessResult
from .statics.vjm import virtual_joint_stiffness

try:
    __version__ = version("pkmkit")
except PackageNotFoundError:  # pragma: no cover - a source tree that was never installed
    __version__ = "0+unknown"

__all__ = [
    "BOOK_AXES",
    "CARTESIAN_AXES",
    "BatchResult",
    "ConstraintMachine",
    "Design",
    "InvalidDesign",
    "InvalidParameter",
    "LegDesign",
    "LegKinematics",
    "ModelFileError",
    "NumericalFailure",
    "OutputError",
    "PinocchioMachine",
    "PkmError",
    "Pose",
    "Route",
    "RusDesign",
    "SingularConfiguration",
    "StiffnessResult",
    "UnknownMechanism",
    "UnreachablePose",
    "__version__",
    "analytic_stiffness",
    "available_designs",
    "batch_stiffness",
    "inverse_kinematics",
    "iter_batches",
    "load_design",
    "pinocchio_stiffness",
    "platform_pose",
    "reference_task",
    "route",
    "stiffness",
    "virtual_joint_stiffness",
]


_LAZY = {"ConstraintMachine", "PinocchioMachine", "pinocchio_stiffness"}
"""Names from :mod:`pkmkit.pinocchio`, imported when first asked for, so that
``import pkmkit`` does not load Pinocchio."""


def __getattr__(name: str) -> Any:
    """The Pinocchio names on first use; ``MachineDesign``, the R-U-S design class's
    name before 0.2, with a warning."""
    if name in _LAZY:
        from . import pinocchio

        return getattr(pinocchio, name)
    if name == "MachineDesign":
        warnings.warn(
            "pkmkit.MachineDesign is now pkmkit.RusDesign; the old name goes in 0.3",
            DeprecationWarning,
            stacklevel=2,
        )
        return RusDesign
    raise AttributeError(f"module 'pkmkit' has no attribute {name!r}")
