"""The batched routes: the analytic model on stacks of poses (NumPy, and a compiled
kernel for six-leg machines), and the Pinocchio route over many poses."""

from .analytic import batch_stiffness, iter_batches

__all__ = ["batch_stiffness", "iter_batches"]
