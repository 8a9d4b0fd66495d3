"""One entry point to every single-pose route: the right one for the design, or the one
asked for.

* ``"analytic"``: the book's closed forms (R-U-S designs);
* ``"pinocchio"``: the URDF leg models in Pinocchio (R-U-S designs);
* ``"screw"``: the product of exponentials and the virtual-joint method (chain designs);
* ``"auto"``: analytic for R-U-S designs, screw for chain designs.
"""

from __future__ import annotations

from typing import Literal

from .analytic import analytic_stiffness
from .design.chain import ChainDesign
from .design.machine import MachineDesign, require_design
from .errors import InvalidParameter
from .kinematics.platform import PoseInput
from .result import StiffnessResult
from .screw import screw_stiffness
from .validate import check_option

__all__ = ["METHODS", "Method", "stiffness"]

Method = Literal["auto", "analytic", "pinocchio", "screw"]
METHODS = ("auto", "analytic", "pinocchio", "screw")


def stiffness(
    design: MachineDesign | ChainDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    method: Method = "auto",
) -> StiffnessResult:
    """Stiffness and compliance of ``design`` at ``pose`` by the route ``method``.

    Raises:
        InvalidParameter: for a route that does not handle the design, and as the routes.
    """
    check_option("method", method, METHODS)
    require_design(design, chains=True)
    chain = isinstance(design, ChainDesign)
    if method == "auto":
        method = "screw" if chain else "analytic"
    if chain != (method == "screw"):
        family = "chain designs" if chain else "R-U-S designs"
        raise InvalidParameter(
            "method",
            method,
            f"{family} run on the {'screw' if chain else 'analytic or pinocchio'} route",
        )
    if method == "screw":
        return screw_stiffness(design, pose, k_link)
    if method == "pinocchio":
        from .pinocchio import PinocchioMachine

        return PinocchioMachine(design).stiffness(pose, k_link)
    return analytic_stiffness(design, pose, k_link)
