"""The batched routes: the analytic model of R-U-S designs on stacks of poses (NumPy, and
compiled kernels), the screw model of chain designs (NumPy and a compiled kernel), the
Pinocchio route over many poses, and serial arms. :mod:`pkmkit.registry` chooses among
them; :func:`pkmkit.batch_stiffness` is the entry point."""

from .chunks import ENGINES, Engine, Evaluator, empty_result, pose_by_pose, run_chunks
from .evaluators import arm_evaluator, chain_evaluator, pinocchio_evaluator, rus_evaluator

__all__ = [
    "ENGINES",
    "Engine",
    "Evaluator",
    "arm_evaluator",
    "chain_evaluator",
    "empty_result",
    "pinocchio_evaluator",
    "pose_by_pose",
    "run_chunks",
    "rus_evaluator",
]
