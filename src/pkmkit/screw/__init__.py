"""The screw route: chain designs by the product of exponentials and the virtual-joint
method with exact elimination of passive joints."""

from .route import LegTerms, leg_terms, machine_stiffness, screw_stiffness

__all__ = ["LegTerms", "leg_terms", "machine_stiffness", "screw_stiffness"]
