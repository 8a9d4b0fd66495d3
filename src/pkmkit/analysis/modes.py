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
from typing import Literal, get_args

import numpy as np

from ..core.validate import check_count, check_option, real_array
from ..design.base import Design, has_beams
from ..design.inertia import declared_masses, platform_mass_of
from ..errors import InvalidParameter
from ..registry import Method, stiffness
from ..spatial.pose import Pose, PoseInput
from ..statics.result import StiffnessResult

__all__ = [
    "MODE_MODELS",
    "MODE_TITLES",
    "ModeModel",
    "Modes",
    "default_mode_model",
    "modes_of",
    "natural_modes",
]


ModeModel = Literal["structure", "platform", "rigid-legs"]
"""The models of natural modes: the whole structure (:mod:`pkmkit.msa.structure`), the
rigid platform on the machine's stiffness, or rigid legs with their declared masses."""
MODE_MODELS: tuple[ModeModel, ...] = get_args(ModeModel)
"""The values of :data:`ModeModel`, for checks and the CLI's choices."""
MODE_TITLES: dict[ModeModel, str] = {
    "structure": "the whole structure (beams with their consistent mass, the platform "
    "rigid; only declared mass)",
    "platform": "the rigid platform on the machine's stiffness, legs massless",
    "rigid-legs": "the platform and rigid legs with their declared masses (beams, joints' "
    "masses), on the machine's stiffness",
}
"""Each model in words, for the headers of the CLI and the report."""


def default_mode_model(design: Design) -> ModeModel:
    """The model in which every declared mass counts: ``structure`` for a chain design
    with beams (their mass and bending count), ``rigid-legs`` for a chain design whose
    joints carry masses of their own (a slide's carriage, a motor), ``platform``
    otherwise (the platform's mass is the only one declared). The CLI, the API, the
    frequency response and the report all default to it.

    Args:
        design: Any design.
    """
    if design.kind != "chain":
        return "platform"
    if has_beams(design):
        return "structure"
    masses = any(j.mass for leg in design.legs for j in leg.joints)  # type: ignore[attr-defined]
    return "rigid-legs" if masses else "platform"


@dataclass(frozen=True, eq=False)
class Modes:
    """The modes of one pose, lowest first.

    Attributes:
        mechanism: Design name.
        task: The pose's task coordinates (SI).
        pose: The platform pose.
        frequencies: Natural frequencies (Hz), ascending.
        shapes: Mode shapes (6 × n, book order [θ; δ] at the platform centre, world
            axes), normalised to unit modal mass (rad and m per √kg).
        mass_matrix: M (6×6, book order) on platform twists; ``None`` for the whole
            structure, whose mass is not the platform's alone.
        model: The model of the modes (:data:`ModeModel`).
        platform_share: The platform's share of each mode's kinetic energy, (n,).
        dominant: The part with most of each mode's kinetic energy.
        masses: Every mass the model counts, (part, kg).
        left_out: Declared masses the model does not count, (part, kg).
        compliance: The static compliance at the platform centre (6×6, book order) on
            which the modes stand.
    """

    mechanism: str
    task: np.ndarray
    pose: Pose
    frequencies: np.ndarray
    shapes: np.ndarray
    mass_matrix: np.ndarray | None
    model: ModeModel
    platform_share: np.ndarray
    dominant: tuple[str, ...]
    masses: tuple[tuple[str, float], ...]
    left_out: tuple[tuple[str, float], ...]
    compliance: np.ndarray


def modes_of(compliance: np.ndarray, mass_matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz) and M-normalised shapes (columns) of C and M (module docstring).

    Args:
        compliance: C (6×6, book order) at the platform centre.
        mass_matrix: The platform's spatial inertia there (6×6, book order).

    Raises:
        InvalidParameter: if C or M is not a finite square matrix of one size, M is not
            positive definite, or C is not positive semi-definite (a compliance).
    """
    C = real_array("compliance", compliance, "m/N, rad/(N·m)")
    M = real_array("mass_matrix", mass_matrix, "kg, kg·m²")
    for name, matrix in (("compliance", C), ("mass_matrix", M)):
        if matrix.ndim != 2 or matrix.shape[0] != matrix.shape[1] or matrix.shape != C.shape:
            raise InvalidParameter(name, matrix.shape, "need two square matrices of one size")
        if not np.all(np.isfinite(matrix)):
            raise InvalidParameter(name, "not finite", "every entry must be a finite number")
    try:
        L = np.linalg.cholesky(0.5 * (M + M.T))
    except np.linalg.LinAlgError as err:
        raise InvalidParameter(
            "mass_matrix", "not positive definite", "the platform needs mass and inertia"
        ) from err
    A = L.T @ C @ L
    values, vectors = np.linalg.eigh(0.5 * (A + A.T))
    top = float(np.abs(values).max(initial=0.0))
    if top == 0.0 or values.min() < -1e-9 * top:
        raise InvalidParameter(
            "compliance",
            f"eigenvalues {values.min():.3g} … {values.max():.3g}",
            "a compliance is positive semi-definite and not zero",
        )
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
    model: ModeModel | None = None,
    count: int = 1000,
) -> Modes:
    """The modes of ``design`` at ``pose`` in ``model`` (default: the design's
    :func:`default_mode_model`, as ``pkmkit modes``), the stiffness by ``method`` or the
    ``result`` given.

    Args:
        design: A design with a ``[platform_mass]``.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        k_link: Lumped link stiffness (N·m/rad), or None.
        method: The route of the stiffness (:func:`pkmkit.route`).
        result: A stiffness result to use instead of computing one (not for
            ``structure``, which assembles its own).
        legs: The same as ``model="rigid-legs"``.
        model: ``structure``, ``platform`` or ``rigid-legs`` (module docstring).
        count: The lowest ``count`` modes at most.

    Raises:
        InvalidDesign: for a design without ``[platform_mass]``.
        InvalidParameter: for an unknown model, or one the design cannot take.
    """
    if not isinstance(legs, bool):
        raise InvalidParameter("legs", legs, "must be True or False")
    if legs and model not in (None, "rigid-legs"):
        raise InvalidParameter("legs", legs, f"is model='rigid-legs', not {model!r}")
    chosen = check_option(
        "model", "rigid-legs" if legs else (model or default_mode_model(design)), MODE_MODELS
    )
    count = check_count("count", count, 1000)
    mass = platform_mass_of(design)
    if chosen == "structure":
        return _structure(design, pose, k_link, count)
    result = result or stiffness(design, pose, k_link=k_link, method=method)
    declared = declared_masses(design, legs=True)
    M_p = mass.spatial_inertia(result.pose)
    if chosen == "platform":
        frequencies, shapes = modes_of(result.compliance, M_p)
        frequencies, shapes = frequencies[:count], shapes[:, :count]
        return Modes(
            design.name, result.task, result.pose, frequencies, shapes, M_p, "platform",
            np.ones(len(frequencies)), ("platform",) * len(frequencies),
            declared[:1], declared[1:], np.asarray(result.compliance),
        )  # fmt: skip
    if design.kind not in ("chain", "rus"):
        raise InvalidParameter("model", chosen, f"is for pkmkit's own designs, not {design.kind}")
    from ..pinocchio import ConstraintMachine

    machine = ConstraintMachine(design)
    M_y, T = machine.closed_mass_matrix(machine.closed_configuration(result.pose))
    T_plus = np.linalg.pinv(T)
    frequencies, shapes_y = modes_of(T_plus @ result.compliance @ T_plus.T, M_y)
    shapes = (T @ shapes_y)[:, :count]
    share = np.einsum("ik,ij,jk->k", shapes, M_p, shapes)
    dominant = tuple("platform" if s >= 0.5 else "legs" for s in share)
    mass_on_twists = T_plus.T @ M_y @ T_plus  # M on platform twists, within the motions
    return Modes(
        design.name, result.task, result.pose, frequencies[:count], shapes, mass_on_twists,
        "rigid-legs", share, dominant, declared, (), np.asarray(result.compliance),
    )  # fmt: skip


def _structure(design: Design, pose: PoseInput, k_link: float | None, count: int) -> Modes:
    """The whole structure's modes (:func:`pkmkit.msa.structure.structure_modes`)."""
    if design.kind != "chain":
        raise InvalidParameter("model", "structure", "is for chain designs (their beams)")
    from ..msa.structure import structure_modes

    whole = structure_modes(design, pose, k_link, count=count)  # type: ignore[arg-type]
    return Modes(
        design.name, whole.task, whole.pose, whole.frequencies, whole.shapes, None,
        "structure", whole.platform_share, whole.dominant, whole.masses, (),
        whole.static_compliance(),
    )  # fmt: skip
