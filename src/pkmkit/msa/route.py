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
from ..design.chain import Chain, ChainDesign
from ..errors import SingularConfiguration
from ..kinematics.chains import chain_pose
from ..kinematics.screws import chain_forward_batch
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import Pose, PoseInput
from ..spatial.reference_point import twist_transfer
from ..statics.result import StiffnessResult
from .elements import beam_element_stiffness

__all__ = ["msa_stiffness"]

_IDENTITY = Pose(np.zeros(3), np.eye(3))


class _Prefix:
    """The first joints of a chain, for the placement of a body along it."""

    def __init__(self, leg: Chain, count: int) -> None:
        self.screws = leg.screws[:count]


class _Assembly:
    """Stiffness rows and constraint rows over the nodes (node 0 is the platform)."""

    def __init__(self) -> None:
        self.nodes = 1
        self.stiffness: list[tuple[list[int], np.ndarray]] = []
        self.constraints: list[tuple[list[int], np.ndarray]] = []

    def node(self) -> int:
        self.nodes += 1
        return self.nodes - 1

    def joint(self, a: int | None, b: int, screw: np.ndarray, stiffness: float | None, lock):
        """Joint from node ``a`` (None: the base) to ``b``; ``stiffness`` None: free."""
        nodes, sign = ([b], [1.0]) if a is None else ([a, b], [-1.0, 1.0])
        difference = np.hstack([s * np.eye(6) for s in sign])  # Δ = u_b − u_a
        if lock:
            self.constraints.append((nodes, difference))
            return
        _, _, vt = np.linalg.svd(screw[None, :])
        self.constraints.append((nodes, vt[1:] @ difference))
        if stiffness is not None:
            motion = (screw / (screw @ screw)) @ difference
            self.stiffness.append((nodes, stiffness * np.outer(motion, motion)))

    def beam(self, a: int | None, b: int, K_local: np.ndarray, axes, start, end, centre):
        """Beam element from node ``a`` (its start) to ``b`` (its end)."""
        rotate = np.kron(np.eye(2), axes.T)  # world → local, for θ and δ
        maps = [rotate @ twist_transfer(point - centre) for point in (start, end)]
        T = np.zeros((12, 12))
        T[:6, :6], T[6:, 6:] = maps
        K = T.T @ K_local @ T
        if a is None:  # fixed start: only the end's block
            self.stiffness.append(([b], K[6:, 6:]))
        else:
            self.stiffness.append(([a, b], K))

    def matrices(self) -> tuple[np.ndarray, np.ndarray]:
        n = 6 * self.nodes
        K = np.zeros((n, n))
        for nodes, block in self.stiffness:
            index = np.concatenate([np.arange(6 * i, 6 * i + 6) for i in nodes])
            K[np.ix_(index, index)] += block
        rows = sum(block.shape[0] for _, block in self.constraints)
        G = np.zeros((rows, n))
        row = 0
        for nodes, block in self.constraints:
            index = np.concatenate([np.arange(6 * i, 6 * i + 6) for i in nodes])
            G[row : row + block.shape[0], index] = block
            row += block.shape[0]
        return K, G


def _add_leg(
    assembly: _Assembly, design: ChainDesign, leg: Chain, q: np.ndarray, J: np.ndarray, k_link
) -> None:
    centre = None
    beam_joints = {name for beam in leg.beams for name in beam.spring_names}
    after = {}
    for beam in leg.beams:
        after.setdefault(beam.after, []).append(beam)
    steps = []  # ("joint", index) and ("beam", beam), base to platform
    for k, joint in enumerate(leg.joints):
        if joint.name in beam_joints:
            continue
        steps.append(("joint", k))
        steps.extend(("beam", beam) for beam in after.get(joint.name, []))
    position, _, _ = chain_forward_batch(leg, q, design.reference_pose)
    centre = position
    node = None
    for i, (kind, item) in enumerate(steps):
        target = 0 if i == len(steps) - 1 else assembly.node()
        if kind == "joint":
            joint = leg.joints[item]
            if joint.role == "passive":
                stiffness, lock = None, False
            else:
                compliance = design.joint_compliances(leg, k_link)[design.springs(leg).index(item)]
                stiffness, lock = (1.0 / compliance, False) if compliance > 0 else (None, True)
            assembly.joint(node, target, J[:, item], stiffness, lock)
        else:
            k = leg.joints.index(next(j for j in leg.joints if j.name == item.after))
            p, R, _ = chain_forward_batch(_Prefix(leg, k + 1), q[: k + 1], _IDENTITY)
            start, end = R @ np.array(item.start) + p, R @ np.array(item.end) + p
            props = item.section_properties
            shear = 0.0
            if item.theory == "timoshenko":
                shear_base = 12 * item.E / (props["kappa"] * item.G * props["A"] * item.length**2)
                shear = shear_base
            K_local = beam_element_stiffness(
                item.length,
                item.E * props["A"],
                item.G * props["J"],
                item.E * props["Iy"],
                item.E * props["Iz"],
                shear * props["Iz"],
                shear * props["Iy"],
            )
            assembly.beam(node, target, K_local, R @ item.axes, start, end, centre)
        node = target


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
    assembly = _Assembly()
    for leg, q, J in zip(design.legs, solution.q, solution.jacobians):
        _add_leg(assembly, design, leg, q[0], J[0], k_link)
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
