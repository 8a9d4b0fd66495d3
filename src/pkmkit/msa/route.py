"""The matrix-structural-analysis (MSA) route: a chain design's Cartesian stiffness from
one global assembly of rigid bodies, beam elements, elastic joints and joint
constraints (in the spirit of Klimchik, Pashkevich and Chablat, "Stiffness modeling of
robotic manipulators with passive joints", 2013).

Every rigid body of every leg between two joints, or on either side of a beam, is a node
with a small displacement u = [θ; δ] (rotation, and translation of its material point at
the platform centre P; world axes). The base is fixed; the platform is one node shared
by all legs. Then:

* a joint of screw s (at the closed pose, about P) between nodes a and b constrains the
  relative displacement to its axis, Δ = u_b − u_a ∈ span(s): five rows N ᵀ Δ = 0, with N
  the orthonormal complement of s. An actuated joint, or a virtual one with a stiffness,
  adds the energy ½ k q² of its motion q = sᵀΔ / sᵀs; a rigid virtual joint (no k_link)
  locks all six;
* a beam between its two nodes adds the 12×12 element stiffness of
  :func:`~pkmkit.msa.elements.beam_element_stiffness`, mapped from the nodes' [θ; δ at P]
  to its end points in its own axes (at the pose the chain has carried it to).

With Z a basis of the null space of the constraint rows (u = Z y), the platform's
compliance is C = Z_p (Zᵀ K Z)⁻¹ Z_pᵀ, Z_p the platform rows of Z: exact, with no penalty
springs; K = C⁻¹ where C has full rank (a machine with a rigid constraining leg has
not). Neither the virtual-joint method nor the free wrenches are used, so the route is an
independent check of :mod:`pkmkit.statics.kinetostatics`; the beams are not their midpoint
springs here but beam elements.
"""

from __future__ import annotations

import numpy as np

from ..core.validate import check_stiffness
from ..design.chain import ChainDesign
from ..errors import SingularConfiguration
from ..kinematics.chains import chain_pose
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import PoseInput
from ..statics.result import StiffnessResult
from .assembly import Assembly, add_leg

__all__ = ["msa_stiffness"]


def msa_stiffness(
    design: ChainDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> StiffnessResult:
    """Stiffness and compliance of a chain design at ``pose`` by matrix structural
    analysis (module docstring). Its conditions are not the routes' checks: they are
    reported as NaN, and a pose where the reduced stiffness is singular (to ``limit``²
    after equilibration) is refused.

    Raises:
        UnreachablePose: as the screw route.
        SingularConfiguration: where the structure has a mechanism.
    """
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    solved, task, solution = chain_pose(design, pose)
    assembly = Assembly()
    for leg, q, J in zip(design.legs, solution.q, solution.jacobians):
        add_leg(assembly, design, leg, q[0], J[0], k_link)
    K_all, G = assembly.matrices()
    _, values, vt = np.linalg.svd(G)
    rank = int(np.sum(values > 1e-12 * values[0]))
    Z = vt[rank:].T
    reduced = Z.T @ K_all @ Z
    scale = 1.0 / np.sqrt(np.abs(np.diag(reduced)))
    equilibrated = scale[:, None] * reduced * scale[None, :]
    condition = np.linalg.cond(equilibrated)
    if not condition <= limit**2:
        raise SingularConfiguration("reduced structural stiffness", condition, limit**2)
    Zp = Z[:6]
    C = Zp @ np.linalg.solve(reduced, Zp.T)
    C = 0.5 * (C + C.T)
    K = None
    if np.linalg.matrix_rank(C, tol=1e-9 * np.abs(C).max()) == 6:
        K = np.linalg.inv(C)
        K = 0.5 * (K + K.T)
    return StiffnessResult(
        design.name, "msa", solved, task, k_link, K, C, float("nan"), float("nan")
    )
