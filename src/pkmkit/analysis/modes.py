"""Natural frequencies and mode shapes of the rigid-platform model: the platform (with its
spindle and tool) as a rigid body of spatial inertia M on the machine's Cartesian
stiffness, the legs' own mass neglected.

Small vibrations about a pose obey M ẍ + K x = 0 with x the platform's small twist
displacement [θ; δ] at its centre: ω² are the eigenvalues of K φ = ω² M φ. pkmkit solves
it from the compliance, which also serves machines whose constraining leg makes K
infinite in some directions: with M = L Lᵀ (Cholesky), A = Lᵀ C L is symmetric and
positive semi-definite, and each of its eigenpairs (μ, ψ) with μ > 0 is a mode
ω² = 1/μ, φ = L⁻ᵀ ψ; the directions held rigidly (μ = 0) have no finite frequency.

This model holds while the legs are light against the platform. With ``legs=True`` the
legs' declared mass counts too: Pinocchio's CRBA of the assembled tree whose bodies carry
the declared masses only (the ``[platform_mass]``, each beam, each joint's own ``mass``;
:func:`pkmkit.pinocchio.constraints.declared_mass_model`: the drawing shapes that give
the written URDF's links their inertia never count) on the machine's closed-loop
motions, M_y = Nᵀ M N, with the stiffness on the same coordinates (t = T y):
C_y = T⁺ C T⁺ᵀ. The legs then move as the rigid kinematics carry them; the masses of
their elastic deformation are not modelled (the ``structure`` model has them).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..design.base import Design
from ..design.inertia import platform_mass_of
from ..errors import InvalidParameter
from ..registry import Method, stiffness
from ..spatial.pose import Pose, PoseInput
from ..statics.result import StiffnessResult

__all__ = ["ModeModel", "Modes", "default_mode_model", "modes_of", "natural_modes"]


ModeModel = Literal["structure", "platform", "rigid-legs"]
"""The models of natural modes: the whole structure (:mod:`pkmkit.msa.structure`), the
rigid platform on the machine's stiffness, or rigid legs with their declared masses."""


def default_mode_model(design: Design) -> ModeModel:
    """``structure`` for a chain design with beams (their mass and bending count),
    ``platform`` otherwise.

    Args:
        design: Any design.
    """
    beams = any(getattr(leg, "beams", ()) for leg in getattr(design, "legs", ()))
    return "structure" if design.kind == "chain" and beams else "platform"


@dataclass(frozen=True, eq=False)
class Modes:
    """The modes of one pose, lowest first.

    Attributes:
        mechanism: Design name.
        task: The pose's task coordinates (SI).
        pose: The platform pose.
        frequencies: Natural frequencies (Hz), ascending.
        shapes: Mode shapes (6 × n, book order [θ; δ] at the platform centre, world
            axes), normalised to unit modal mass φᵀ M φ = 1 (rad and m per √kg).
        mass_matrix: M (6×6, book order).
    """

    mechanism: str
    task: np.ndarray
    pose: Pose
    frequencies: np.ndarray
    shapes: np.ndarray
    mass_matrix: np.ndarray


def modes_of(compliance: np.ndarray, mass_matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz) and M-normalised shapes (columns) of C and M (module docstring).

    Args:
        compliance: C (6×6, book order) at the platform centre.
        mass_matrix: The platform's spatial inertia there (6×6, book order).

    Raises:
        InvalidParameter: if M is not positive definite.
    """
    try:
        L = np.linalg.cholesky(0.5 * (mass_matrix + mass_matrix.T))
    except np.linalg.LinAlgError as err:
        raise InvalidParameter(
            "mass_matrix", "not positive definite", "the platform needs mass and inertia"
        ) from err
    A = L.T @ compliance @ L
    values, vectors = np.linalg.eigh(0.5 * (A + A.T))
    keep = values > 1e-12 * values.max()
    mu, psi = values[keep][::-1], vectors[:, keep][:, ::-1]  # largest μ: lowest ω
    shapes = np.linalg.solve(L.T, psi)
    return np.sqrt(1.0 / mu) / (2 * np.pi), shapes


def natural_modes(
    design: Design,
    pose: PoseInput = None,
    k_link: float | None = None,
    method: Method = "auto",
    result: StiffnessResult | None = None,
    legs: bool = False,
) -> Modes:
    """The modes of ``design`` at ``pose`` (its stiffness by ``method``, or the
    ``result`` given): of the rigid platform, or with ``legs`` of the whole machine
    (module docstring; pkmkit's own R-U-S and chain designs).

    Args:
        design: A design with a ``[platform_mass]``.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        k_link: Lumped link stiffness (N·m/rad), or None.
        method: The route of the stiffness (:func:`pkmkit.route`).
        result: A stiffness result to use instead of computing one.
        legs: With the legs' masses (the whole machine), else the rigid platform alone.

    Raises:
        InvalidDesign: for a design without ``[platform_mass]``.
    """
    mass = platform_mass_of(design)
    result = result or stiffness(design, pose, k_link=k_link, method=method)
    if not legs:
        M = mass.spatial_inertia(result.pose)
        frequencies, shapes = modes_of(result.compliance, M)
        return Modes(design.name, result.task, result.pose, frequencies, shapes, M)
    from ..pinocchio import ConstraintMachine

    machine = ConstraintMachine(design)
    M_y, T = machine.closed_mass_matrix(machine.closed_configuration(result.pose))
    T_plus = np.linalg.pinv(T)
    frequencies, shapes_y = modes_of(T_plus @ result.compliance @ T_plus.T, M_y)
    mass_on_twists = T_plus.T @ M_y @ T_plus  # M on platform twists, within the motions
    return Modes(design.name, result.task, result.pose, frequencies, T @ shapes_y, mass_on_twists)
