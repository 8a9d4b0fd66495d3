"""The screw route: chain designs by the product of exponentials and the virtual-joint
method with exact elimination of passive joints."""

from .route import screw_stiffness

__all__ = ["screw_stiffness"]
