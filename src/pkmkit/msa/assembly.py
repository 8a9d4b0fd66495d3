"""The global assembly of matrix structural analysis: nodes, joints as constraints,
springs, beam elements, and (for modes) the elements' consistent masses and rigid bodies.

Node 0 is the platform; every other node is a body of a leg between two joints, or a
point inside a beam subdivided into elements. A node's small displacement is
u = [θ; δ] (its rotation, and the translation of its material point at the platform
centre P; world axes), so that every element maps to its end points by moving twists
from P (:func:`~pkmkit.spatial.reference_point.twist_transfer`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..design.beam import Beam
from ..design.chain import Chain, ChainDesign
from ..design.inertia import inertia_matrix, spatial_inertia
from ..kinematics.screws import chain_forward_batch
from ..spatial.pose import Pose
from ..spatial.reference_point import twist_transfer
from .elements import beam_element_mass, beam_element_stiffness

__all__ = ["Assembly", "add_leg"]

_IDENTITY = Pose(np.zeros(3), np.eye(3))


class _Prefix:
    """The first joints of a chain, for the placement of a body along it."""

    def __init__(self, leg: Chain, count: int) -> None:
        self.screws = leg.screws[:count]


class Assembly:
    """Stiffness, mass and constraint rows over the nodes (node 0 is the platform).

    Attributes:
        elements: Beam elements per beam (1 for statics: a beam element is exact there).
        masses: Whether to assemble the beams' consistent masses.
        labels: For each mass block, the part it belongs to (``leg1.body``, ``platform``).
        beam_nodes: For each beam, its label, its nodes from start to end (None: the
            base) and their points (m, world), for drawing its deformed shape.
    """

    def __init__(self, elements: int = 1, masses: bool = False) -> None:
        self.nodes = 1
        self.elements, self.with_masses = elements, masses
        self.stiffness: list[tuple[list[int], np.ndarray]] = []
        self.constraints: list[tuple[list[int], np.ndarray]] = []
        self.masses: list[tuple[list[int], np.ndarray]] = []
        self.labels: list[str] = []
        self.beam_nodes: list[tuple[str, list[int | None], np.ndarray]] = []

    def rigid_body(self, node: int, spatial_inertia: np.ndarray, label: str) -> None:
        """A rigid body's spatial inertia (6×6, book order, at the platform centre) on
        ``node``."""
        self.masses.append(([node], spatial_inertia))
        self.labels.append(label)

    def node(self) -> int:
        """A new node (a body or a point inside a beam): its index."""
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

    def beam(self, a: int | None, b: int, beam, label: str, axes, start, end, centre) -> None:
        """A beam from node ``a`` (its start; None: the base) to ``b`` (its end), as
        :attr:`elements` elements in series (new nodes between them), each with its
        stiffness and, with :attr:`with_masses`, its consistent mass."""
        props = beam.section_properties
        n = self.elements
        length = beam.length / n
        shear = 0.0
        if beam.theory == "timoshenko":
            shear = 12 * beam.E / (props["kappa"] * beam.G * props["A"] * length**2)
        K_local = beam_element_stiffness(
            length,
            beam.E * props["A"],
            beam.G * props["J"],
            beam.E * props["Iy"],
            beam.E * props["Iz"],
            shear * props["Iz"],
            shear * props["Iy"],
        )
        M_local = beam_element_mass(
            length, beam.density * props["A"], beam.density * (props["Iy"] + props["Iz"])
        )
        rotate = np.kron(np.eye(2), axes.T)  # world → local, for θ and δ
        points = [start + (end - start) * k / n for k in range(n + 1)]
        nodes = [a, *[self.node() for _ in range(n - 1)], b]
        self.beam_nodes.append((label, nodes, np.array(points)))
        for k in range(n):
            maps = [rotate @ twist_transfer(p - centre) for p in points[k : k + 2]]
            T = np.zeros((12, 12))
            T[:6, :6], T[6:, 6:] = maps
            for block, into in ((T.T @ K_local @ T, self.stiffness), (T.T @ M_local @ T, None)):
                if into is None and not self.with_masses:
                    continue
                pair = nodes[k : k + 2]
                entry = ([pair[1]], block[6:, 6:]) if pair[0] is None else (pair, block)
                if into is None:
                    self.masses.append(entry)  # type: ignore[arg-type]
                    self.labels.append(label)
                else:
                    into.append(entry)  # type: ignore[arg-type]

    def mass_matrix(self) -> np.ndarray:
        """The assembled mass matrix over every node's [θ; δ]."""
        return self._assembled(self.masses)

    def _assembled(self, blocks) -> np.ndarray:
        n = 6 * self.nodes
        out = np.zeros((n, n))
        for nodes, block in blocks:
            index = np.concatenate([np.arange(6 * i, 6 * i + 6) for i in nodes])
            out[np.ix_(index, index)] += block
        return out

    def matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """The assembled stiffness, and the constraint rows."""
        n = 6 * self.nodes
        K = self._assembled(self.stiffness)
        rows = sum(block.shape[0] for _, block in self.constraints)
        G = np.zeros((rows, n))
        row = 0
        for nodes, block in self.constraints:
            index = np.concatenate([np.arange(6 * i, 6 * i + 6) for i in nodes])
            G[row : row + block.shape[0], index] = block
            row += block.shape[0]
        return K, G


def _body_inertia(joint, rotation: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """The spatial inertia (6×6, book order, at the platform centre) of a joint's body
    at ``offset`` from the centre, its inertia turned by ``rotation``."""
    own = np.zeros((3, 3)) if joint.inertia is None else inertia_matrix(joint.inertia)
    return spatial_inertia(joint.mass, offset, rotation @ own @ rotation.T)


def add_leg(
    assembly: Assembly, design: ChainDesign, leg: Chain, q: np.ndarray, J: np.ndarray, k_link
) -> None:
    """Add ``leg``, closed at joint values ``q`` with Jacobian ``J`` (at the platform
    centre), to ``assembly``: a node per body, its joints as constraints and springs,
    its beams as elements (the beams' midpoint springs are not joints here)."""
    beam_joints = {name for beam in leg.beams for name in beam.spring_names}
    after: dict[str, list[Beam]] = {}
    for beam in leg.beams:
        after.setdefault(beam.after, []).append(beam)
    steps: list[tuple[str, Any]] = []  # ("joint", index) and ("beam", beam), base to platform
    for k, joint in enumerate(leg.joints):
        if joint.name in beam_joints:
            continue
        steps.append(("joint", k))
        steps.extend(("beam", beam) for beam in after.get(joint.name, []))
    position, _, _ = chain_forward_batch(leg, q, design.reference_pose)  # type: ignore[arg-type]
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
            if joint.mass is not None and assembly.with_masses:
                p, R, _ = chain_forward_batch(_Prefix(leg, item + 1), q[: item + 1], _IDENTITY)
                at = R @ np.array(joint.location) + p
                assembly.rigid_body(
                    target, _body_inertia(joint, R, at - centre), f"{leg.name}.{joint.name}"
                )
        else:
            k = leg.joints.index(next(j for j in leg.joints if j.name == item.after))
            p, R, _ = chain_forward_batch(_Prefix(leg, k + 1), q[: k + 1], _IDENTITY)
            start, end = R @ np.array(item.start) + p, R @ np.array(item.end) + p
            label = f"{leg.name}.{item.name}"
            assembly.beam(node, target, item, label, R @ item.axes, start, end, centre)
        node = target
