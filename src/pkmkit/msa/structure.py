"""Natural modes of the whole structure of a chain design, by matrix structural analysis.

The assembly of :mod:`pkmkit.msa.assembly` with every beam subdivided into elements,
each with its consistent mass (:func:`~pkmkit.msa.elements.beam_element_mass`), and the
platform as a rigid body of its declared ``[platform_mass]``: joints are constraints,
actuators and virtual joints springs. With Z a basis of the constrained displacements,
the modes solve Zᵀ K Z y = ω² Zᵀ M Z y. Massless bodies (the crosses of U joints, a
slide's carriage) have no inertia, so the system is solved through the stiffness:
with Zᵀ K Z = L Lᵀ, the eigenpairs (μ, ψ) of L⁻¹ Zᵀ M Z L⁻ᵀ give ω² = 1/μ and
y = L⁻ᵀ ψ / √μ (unit modal mass); directions without mass (μ = 0) have no finite
frequency and are dropped.

Only declared mass counts: the beams (section × density × length), the bodies declared
on joints (``mass`` and ``inertia``: motors, carriages, housings) and the platform with
what it carries. Each mode reports the platform's share of its kinetic energy and the
part (a beam, or the platform) that carries most of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..core.validate import check_count, check_stiffness
from ..design.chain import ChainDesign
from ..design.inertia import declared_masses, platform_mass_of
from ..errors import FreeMotion, SingularConfiguration
from ..kinematics.chains import chain_pose
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import Pose, PoseInput
from ..spatial.twists import describe_twist
from ..statics.kinetostatics import leg_terms, machine_stiffness
from .assembly import Assembly, add_leg

__all__ = [
    "ELEMENTS_PER_BEAM",
    "StructureModes",
    "modes_of_system",
    "reduced_system",
    "structure_modes",
]

ELEMENTS_PER_BEAM = 8
"""Elements of each beam: with consistent masses, the first bending modes of a
cantilever converge to 1e-4 with eight (the tests hold the first three to their closed
forms)."""


@dataclass(frozen=True, eq=False)
class StructureModes:
    """The lowest modes of the whole structure at one pose.

    Attributes:
        mechanism: Design name.
        task: The pose's task coordinates (SI).
        pose: The platform pose.
        frequencies: Natural frequencies (Hz), ascending.
        shapes: The platform's motion in each mode (6 × n, book order [θ; δ] at its
            centre, world axes), of a mode of unit modal mass (rad and m per √kg).
        platform_share: The platform's share of each mode's kinetic energy, (n,).
        dominant: The part carrying most of each mode's kinetic energy.
        masses: Every mass used, (part, kg), and nothing else.
        reduced: The modes in the constrained coordinates y (columns), the reduced
            stiffness and mass matrices, and the platform's rows of the basis Z
            (:func:`reduced_system`): for checks and the frequency response.
        beams: For each beam, its label, its nodes' points at the pose (k × 3, m,
            world) and their translations in each mode (modes × k × 3, m per √kg):
            the deformed shape that ``show --mode`` draws.
    """

    mechanism: str
    task: np.ndarray
    pose: Pose
    frequencies: np.ndarray
    shapes: np.ndarray
    platform_share: np.ndarray
    dominant: tuple[str, ...]
    masses: tuple[tuple[str, float], ...]
    reduced: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
    beams: tuple[tuple[str, np.ndarray, np.ndarray], ...] = ()

    def static_compliance(self) -> np.ndarray:
        """The structure's compliance at the platform centre (6×6, book order)."""
        _, K_r, _, Z_p = self.reduced
        return Z_p @ np.linalg.solve(K_r, Z_p.T)

    @property
    def total_mass(self) -> float:
        """The sum of the declared masses (kg)."""
        return float(sum(kg for _, kg in self.masses))


def reduced_system(assembly: Assembly) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Z (a basis of the displacements that respect every constraint), Zᵀ K Z and
    Zᵀ M Z of an assembly."""
    K_all, G = assembly.matrices()
    if G.shape[0] == 0:
        Z = np.eye(K_all.shape[0])
    else:
        _, values, vt = np.linalg.svd(G)
        rank = int(np.sum(values > 1e-12 * values[0]))
        Z = vt[rank:].T
    return Z, Z.T @ K_all @ Z, Z.T @ assembly.mass_matrix() @ Z


def modes_of_system(
    K_r: np.ndarray, M_r: np.ndarray, count: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz, ascending) and unit-modal-mass shapes (columns) of
    K_r y = ω² M_r y, through the stiffness (module docstring): massless directions are
    dropped. With ``count``, only the lowest ``count`` modes (LAPACK's subset solver,
    several times faster than the whole spectrum of a subdivided machine).

    Raises:
        SingularConfiguration: if K_r is not positive definite, or its condition number
            exceeds 10¹² (the square of the singularity limit: a mechanism to rounding).
    """
    K_r = 0.5 * (K_r + K_r.T)
    values = np.linalg.eigvalsh(K_r)
    condition = float(values[-1] / values[0]) if values[0] > 0 else float("inf")
    limit = DEFAULT_CONDITION_LIMIT**2  # a stiffness: the square of a wrench system's
    if not condition <= limit:
        raise SingularConfiguration("structural stiffness (a mechanism)", condition, limit)
    try:
        L = np.linalg.cholesky(K_r)
    except np.linalg.LinAlgError as err:
        raise SingularConfiguration("structural stiffness (a mechanism)", np.inf, limit) from err
    inverse = np.linalg.inv(L)
    A = inverse @ M_r @ inverse.T
    A = 0.5 * (A + A.T)
    n = A.shape[0]
    if count is not None and count < n:
        mu, psi = scipy.linalg.eigh(A, subset_by_index=[n - count, n - 1])
    else:
        mu, psi = np.linalg.eigh(A)
    keep = mu > 1e-12 * mu.max()
    mu, psi = mu[keep][::-1], psi[:, keep][:, ::-1]  # largest μ: lowest frequency
    return 1.0 / np.sqrt(mu) / (2 * np.pi), inverse.T @ psi / np.sqrt(mu)


def _mechanism(Z: np.ndarray, K_r: np.ndarray, centre: np.ndarray) -> SingularConfiguration:
    """The refusal of a structure whose stiffness is singular: its softest motion moves
    the platform (node 0, [θ; δ] at its centre), a :class:`FreeMotion` naming that
    motion, or only parts of a leg."""
    values, vectors = np.linalg.eigh(0.5 * (K_r + K_r.T))
    condition = float(values[-1] / values[0]) if values[0] > 0 else float("inf")
    limit = DEFAULT_CONDITION_LIMIT**2
    motion = Z @ vectors[:, 0]
    platform = motion[:6].copy()
    if not np.linalg.norm(platform) > 1e-6 * np.linalg.norm(motion):
        return SingularConfiguration(
            "structural stiffness (a leg moves inside itself)", condition, limit
        )
    platform[3:] -= np.cross(platform[:3], centre)  # δ of the world origin
    platform /= np.linalg.norm(platform)
    return FreeMotion(
        "structural stiffness", condition, limit, platform, describe_twist(platform, centre)
    )


def structure_modes(
    design: ChainDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    count: int = 12,
    below: float | None = None,
    elements: int = ELEMENTS_PER_BEAM,
    leg_masses: bool = True,
) -> StructureModes:
    """The lowest ``count`` modes (or all below ``below`` Hz) of ``design`` at ``pose``.

    Args:
        design: A chain design with a ``[platform_mass]``.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        k_link: Stiffness of virtual joints without their own (N·m/rad), or None.
        count: How many modes, lowest first.
        below: Only the modes below this frequency (Hz), if given.
        elements: Elements per beam.
        leg_masses: Whether the beams carry their mass (False: the platform alone, on
            massless legs).

    Raises:
        InvalidDesign: for a design without ``[platform_mass]``.
        FreeMotion: where the legs' wrenches do not hold the platform (the same check
            and limit as the stiffness routes), or the assembled structure lets the
            platform move freely; the message names the motion.
        SingularConfiguration: where a leg is singular, or moves inside itself freely.
    """
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    count = check_count("count", count, 1000)
    mass = platform_mass_of(design)
    solved, task, solution = chain_pose(design, pose)
    jacobians = [J[0] for J in solution.jacobians]
    machine_stiffness(
        design, leg_terms(design, jacobians, k_link), DEFAULT_CONDITION_LIMIT, solved.position
    )
    assembly = Assembly(elements=elements, masses=leg_masses)
    for leg, q, J in zip(design.legs, solution.q, solution.jacobians):
        add_leg(assembly, design, leg, q[0], J[0], k_link)
    assembly.rigid_body(0, mass.spatial_inertia(solved), "platform")
    Z, K_r, M_r = reduced_system(assembly)
    try:
        frequencies, shapes = modes_of_system(K_r, M_r, None if below is not None else count)
    except SingularConfiguration as err:
        raise _mechanism(Z, K_r, solved.position) from err
    chosen = np.arange(min(count, len(frequencies)))
    if below is not None:
        chosen = chosen[frequencies[chosen] < below]
    modes = Z @ shapes[:, chosen]  # every node's [θ; δ]
    energies = _part_energies(assembly, modes)
    parts = sorted(energies)
    table = np.array([energies[p] for p in parts])  # parts × modes
    dominant = tuple(parts[i] for i in np.argmax(table, axis=0))
    return StructureModes(
        design.name,
        task,
        solved,
        frequencies[chosen],
        modes[:6],
        energies["platform"],
        dominant,
        declared_masses(design, leg_masses),
        (shapes[:, chosen], K_r, M_r, Z[:6]),
        _beam_shapes(assembly, modes, solved.position),
    )


def _beam_shapes(assembly: Assembly, modes: np.ndarray, centre: np.ndarray) -> tuple:
    """Each beam's node points and their translations per mode: a node's [θ; δ] (at
    the platform centre) moves its point x by δ + θ × (x − c)."""
    out = []
    for label, nodes, points in assembly.beam_nodes:
        moved = np.zeros((modes.shape[1], len(points), 3))
        for k, (node, point) in enumerate(zip(nodes, points)):
            if node is None:  # the base does not move
                continue
            theta, delta = modes[6 * node : 6 * node + 3], modes[6 * node + 3 : 6 * node + 6]
            moved[:, k] = (delta + np.cross(theta.T, point - centre).T).T
        out.append((label, points, moved))
    return tuple(out)


def _part_energies(assembly: Assembly, modes: np.ndarray) -> dict[str, np.ndarray]:
    """Each part's share of each mode's kinetic energy (unit modal mass: the shares sum
    to 1)."""
    out: dict[str, np.ndarray] = {}
    for (nodes, block), label in zip(assembly.masses, assembly.labels):
        index = np.concatenate([np.arange(6 * i, 6 * i + 6) for i in nodes])
        part = modes[index]
        share = np.einsum("im,ij,jm->m", part, block, part)
        out[label] = out.get(label, 0.0) + share
    return out
