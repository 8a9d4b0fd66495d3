"""Which evaluator a batched route runs for a design of its kind: a compiled kernel
where one applies (and numba is installed), else the NumPy stacks. The registry
(:mod:`pkmkit.registry`) calls the function of the design's kind.

The kernels and the Pinocchio batch are imported when first chosen, so that numba and
Pinocchio load only for the work that needs them.
"""

from __future__ import annotations

from ..core.validate import check_option
from ..design.arm import ArmDesign
from ..design.chain import ChainDesign
from ..design.rus import RusDesign
from ..errors import InvalidParameter
from .chunks import ENGINES, SMALL_BATCH, Engine, Evaluator

__all__ = [
    "arm_evaluator",
    "chain_evaluator",
    "pinocchio_evaluator",
    "rus_evaluator",
]


def _small(engine: Engine, poses: int) -> bool:
    """``"auto"`` on fewer than :data:`SMALL_BATCH` poses: the NumPy route, which needs
    no compile."""
    return engine == "auto" and poses < SMALL_BATCH


def rus_evaluator(
    design: RusDesign, engine: Engine = "auto", poses: int = SMALL_BATCH
) -> tuple[Evaluator, bool]:
    """The analytic route's evaluator of an R-U-S design, and whether it is compiled.

    Args:
        design: An R-U-S design.
        engine: ``"kernel"`` (compiled), ``"numpy"``, or ``"auto"`` (the kernel for the
            design's structure where it applies, but NumPy for a batch of fewer than
            :data:`~pkmkit.batch.scaffold.SMALL_BATCH` poses).
        poses: How many poses the batch has.

    Raises:
        InvalidParameter: for an unknown engine, or a kernel that does not apply.
    """
    check_option("engine", engine, ENGINES)
    if engine == "numpy" or _small(engine, poses):
        from .rus_numpy import rus_evaluate

        return rus_evaluate, False
    if design.passive_leg is not None:
        from .passive_kernel import passive_kernel_applies, passive_kernel_evaluate

        applies, evaluate = passive_kernel_applies, passive_kernel_evaluate
    else:
        from .kernel import kernel_applies, kernel_evaluate

        applies, evaluate = kernel_applies, kernel_evaluate
    if engine == "kernel" or applies(design):
        return evaluate, True
    from .rus_numpy import rus_evaluate

    return rus_evaluate, False


def chain_evaluator(
    design: ChainDesign, engine: Engine = "auto", poses: int = SMALL_BATCH
) -> tuple[Evaluator, bool]:
    """The screw route's evaluator of a chain design, and whether it is compiled.

    Args:
        design: A chain design.
        engine: As :func:`rus_evaluator`.
        poses: How many poses the batch has.
    """
    check_option("engine", engine, ENGINES)
    from .chain_kernel import chain_kernel_applies, chain_kernel_evaluate
    from .screw import screw_evaluate

    compiled = engine == "kernel" or (
        engine != "numpy" and not _small(engine, poses) and chain_kernel_applies(design)
    )
    return (chain_kernel_evaluate if compiled else screw_evaluate), compiled


def _no_engine(engine: Engine, route: str) -> None:
    check_option("engine", engine, ENGINES)
    if engine != "auto":
        raise InvalidParameter("engine", engine, f"the {route} has one engine: use 'auto'")


def arm_evaluator(
    design: ArmDesign, engine: Engine = "auto", poses: int = 0
) -> tuple[Evaluator, bool]:
    """The Pinocchio route's evaluator of a serial arm (its IK pose after pose).

    Args:
        design: A serial arm.
        engine: Only ``"auto"``.
        poses: How many poses the batch has (unused: one engine).

    Raises:
        InvalidParameter: for an engine other than ``"auto"``.
    """
    _no_engine(engine, "serial-arm route")
    from .serial import arm_evaluate

    return arm_evaluate, False


def pinocchio_evaluator(
    design: RusDesign, engine: Engine = "auto", poses: int = 0
) -> tuple[Evaluator, bool]:
    """The Pinocchio route's batched evaluator of an R-U-S design (the URDF legs closed
    by Newton for all poses at once).

    Args:
        design: An R-U-S design.
        engine: Only ``"auto"``.
        poses: How many poses the batch has (unused: one engine).

    Raises:
        InvalidParameter: for an engine other than ``"auto"``.
    """
    _no_engine(engine, "Pinocchio route")
    from ..pinocchio import PinocchioMachine
    from .pinocchio import PinocchioBatch

    batch = PinocchioBatch(PinocchioMachine(design))

    def evaluate(design: RusDesign, tasks, k_link, limit):
        part = batch.stiffness(tasks, k_link, limit)
        return part.stiffness, part.compliance, part.status, part.condition, part.condition_B

    return evaluate, True
