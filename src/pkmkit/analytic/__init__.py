"""The analytic route: the book's closed-form Jacobians and stiffness formulas.

The formulas are pure functions that accept stacks of poses; the batched route calls
them through this package's interface.
"""

from .jacobians import (
    check_actuation,
    checked_velocity_jacobian,
    compliant_B,
    jacobian_A,
    jacobian_B1,
    jacobian_B2,
    leg_b1,
    leg_b2,
    velocity_jacobian,
)
from .ndof import (
    closed_loop_jacobian,
    compliance_ndof,
    mobility_map,
    stiffness_flexible,
    virtual_residual,
)
from .route import analytic_stiffness
from .stiffness import (
    compliance_from_legs,
    compound_compliance,
    joint_compliances,
    leg_compliances,
    stiffness_from_legs,
)

__all__ = [
    "analytic_stiffness",
    "check_actuation",
    "checked_velocity_jacobian",
    "closed_loop_jacobian",
    "compliance_from_legs",
    "compliance_ndof",
    "compliant_B",
    "compound_compliance",
    "jacobian_A",
    "jacobian_B1",
    "jacobian_B2",
    "joint_compliances",
    "leg_b1",
    "leg_b2",
    "leg_compliances",
    "mobility_map",
    "stiffness_flexible",
    "stiffness_from_legs",
    "velocity_jacobian",
    "virtual_residual",
]
