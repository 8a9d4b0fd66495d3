"""One entry point to every single-pose route: the right one for the design, or the one
asked for.

* ``"analytic"``: the book's closed forms (R-U-S designs);
* ``"pinocchio"``: the URDF leg models in Pinocchio (R-U-S designs);
* ``"screw"``: the product of exponentials and the virtual-joint method (chain designs);
* ``"msa"``: matrix structural analysis, one global assembly (chain designs);
* ``"auto"``: analytic for R-U-S designs, screw for chain designs, Pinocchio for the
  serial arms of example-robot-data.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from .analytic import analytic_stiffness
from .design.arm import ArmDesign
from .design.chain import ChainDesign
from .design.imported import ImportedDesign
from .design.machine import MachineDesign, require_design
from .errors import InvalidParameter
from .kinematics.platform import PoseInput, platform_pose
from .result import StiffnessResult
from .screw import screw_stiffness
from .validate import check_option

__all__ = ["METHODS", "Method", "reference_task", "route_for", "stiffness", "workspace_ranges"]

Method = Literal["auto", "analytic", "pinocchio", "screw", "msa"]
METHODS = ("auto", "analytic", "pinocchio", "screw", "msa")


def route_for(
    design: MachineDesign | ChainDesign | ArmDesign | ImportedDesign, method: Method = "auto"
) -> Literal["analytic", "pinocchio", "screw", "msa"]:
    """The route that evaluates ``design`` when ``method`` is asked for (``"auto"``
    resolved).

    Raises:
        InvalidParameter: for an unknown method, or a route that does not handle the design.
    """
    check_option("method", method, METHODS)
    if isinstance(design, (ImportedDesign, ArmDesign)):
        if method not in ("auto", "pinocchio"):
            family = "imported models" if isinstance(design, ImportedDesign) else "serial arms"
            raise InvalidParameter("method", method, f"{family} run on the pinocchio route")
        return "pinocchio"
    require_design(design, chains=True)
    chain = isinstance(design, ChainDesign)
    if method == "auto":
        return "screw" if chain else "analytic"
    if chain != (method in ("screw", "msa")):
        family = "chain designs" if chain else "R-U-S designs"
        raise InvalidParameter(
            "method",
            method,
            f"{family} run on the {'screw or msa' if chain else 'analytic or pinocchio'} route",
        )
    return method


def stiffness(
    design: MachineDesign | ChainDesign | ArmDesign | ImportedDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    method: Method = "auto",
) -> StiffnessResult:
    """Stiffness and compliance of ``design`` at ``pose`` by the route ``method``.

    Raises:
        InvalidParameter: for a route that does not handle the design (:func:`route_for`),
            and as the routes.
    """
    method = route_for(design, method)
    if isinstance(design, ImportedDesign):
        from .pinocchio import ImportedMachine

        return ImportedMachine(design).stiffness(pose, k_link)
    if isinstance(design, ArmDesign):
        from .pinocchio import SerialArm

        return SerialArm(design).stiffness(pose, k_link)
    if method == "screw":
        return screw_stiffness(design, pose, k_link)
    if method == "msa":
        from .msa import msa_stiffness

        return msa_stiffness(design, pose, k_link)
    if method == "pinocchio":
        from .pinocchio import PinocchioMachine

        return PinocchioMachine(design).stiffness(pose, k_link)
    return analytic_stiffness(design, pose, k_link)


def reference_task(design: MachineDesign | ChainDesign | ArmDesign) -> np.ndarray:
    """The task coordinates of the design's reference pose (SI): for a serial arm, the
    end-effector pose at its neutral configuration."""
    if isinstance(design, ArmDesign):
        from .pinocchio import SerialArm

        return SerialArm(design).reference_pose.xyz_rpy()
    return platform_pose(design)[1]


def workspace_ranges(design: MachineDesign | ChainDesign | ArmDesign) -> dict[str, tuple]:
    """The workspace's ranges per task coordinate (m, rad): as given for a parallel
    machine; for a serial arm, whose design cannot know where its end effector is before
    its model is loaded, offsets from the end-effector pose at the ready configuration."""
    ranges = dict(design.workspace.ranges)
    if isinstance(design, ArmDesign):
        reference = dict(zip(design.task_coordinates, reference_task(design)))
        ranges = {n: (reference[n] + low, reference[n] + high) for n, (low, high) in ranges.items()}
    return ranges
