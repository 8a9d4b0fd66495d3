"""The loaded equilibrium of a chain design and its stiffness there.

Under a wrench the machine deflects, its joints carry loads, and the stiffness gains a
geometric term. Each leg, for a platform pose x, takes the joint values q that minimise
its elastic energy E = ½ Σ k_s (q_s − q_s⁰)² while closing on x (actuated joints rest at
their commanded values q⁰, virtual ones at 0, passive joints are free). With the leg's
Jacobian J (platform twist at its centre per joint rate) the stationarity conditions are

    K_q (q − q⁰) + Jᵀ λ = 0,   FK(q) = x,

λ being the wrench (book order [m; f], at the platform centre) that the leg applies to
the platform. The platform is in equilibrium when Σ λ_i + w = 0 for the applied wrench
w (about the platform centre). Differentiating the leg's conditions at fixed load,

    [[K_q + H, Jᵀ], [J, 0]] [dq; dλ] = [0; dx],   H = ∂(Jᵀ λ)/∂q,

gives dλ = −K_i dx, so that K_i is the leg's loaded stiffness: the virtual-joint method
with exact passive elimination when λ = 0, plus the geometric term H, the derivative of
the joint Jacobian contracted with the joint loads (Pashkevich, Klimchik and Chablat,
*Mech. Mach. Theory* 46, 2011). H is taken by central differences of J (h = 1e-6), which
does not affect the equilibrium (its residuals are exact), only the rate of Newton's
convergence and K's last digits (about 1e-8 relative).

The machine's loaded stiffness is Σ K_i, less the derivative of the applied wrench about
the centre where it acts elsewhere (a force f at a point r from the centre turns with the
platform: d(r × f) = [f]× [r]× dθ). Newton on the platform pose solves Σ λ_i + w = 0.
Chain designs whose every leg closes with six joints are handled, and machines with a
constraining leg when its virtual joints are springs (``k_link``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..core.validate import check_stiffness
from ..design.base import Design, DesignKind, require_kind
from ..design.chain import Chain, ChainDesign
from ..errors import InvalidParameter, UnreachablePose
from ..kinematics.chains import chain_pose
from ..kinematics.screws import chain_forward_batch
from ..spatial.pose import BOOK_AXES, CARTESIAN_AXES, Pose, PoseInput, reorder, rotation_log, skew

__all__ = ["EQUILIBRIUM_KINDS", "LoadedEquilibrium", "loaded_equilibrium"]

EQUILIBRIUM_KINDS: tuple[DesignKind, ...] = ("chain",)
"""The kinds of design whose loaded equilibrium is modelled: chain designs, whose every
joint is a screw of its own."""

TOLERANCE = 1e-12
"""Closure (m, rad) and joint balance (relative to the joint loads) of each leg."""
BALANCE = 1e-10
"""Force balance of the platform, relative to the applied load, that Newton must reach
(the legs' own balance, to TOLERANCE, leaves a few 1e-12 of it)."""


def _error(position, rotation, target: Pose) -> np.ndarray:
    """The twist [θ; δ] that moves the frame (position, rotation) onto ``target``."""
    return np.concatenate([rotation_log(target.rotation @ rotation.T), target.position - position])


class _Leg:
    """One leg's elastic closure (module docstring)."""

    def __init__(self, design: ChainDesign, leg: Chain, q_rest: np.ndarray, k_link) -> None:
        self.leg, self.reference = leg, design.reference_pose
        springs = design.springs(leg)
        compliance = dict(zip(springs, design.joint_compliances(leg, k_link)))
        passive = leg.indices("passive")
        self.free = [i for i in range(len(leg.joints)) if i in passive or compliance.get(i, 0) > 0]
        self.k = np.array([0.0 if i in passive else 1.0 / compliance[i] for i in self.free])
        self.q_rest = np.array(q_rest, dtype=float)
        self.q = self.q_rest.copy()
        self.wrench = np.zeros(6)

    def _forward(self, q: np.ndarray):
        position, rotation, J = chain_forward_batch(self.leg, q, self.reference)
        return position, rotation, J[:, self.free]

    def _geometric(self, q: np.ndarray, wrench: np.ndarray, h: float = 1e-6) -> np.ndarray:
        """H = ∂(J_Fᵀ λ)/∂q_F by central differences."""
        columns = []
        for j in self.free:
            step = np.zeros_like(q)
            step[j] = h
            ahead, behind = self._forward(q + step)[2], self._forward(q - step)[2]
            columns.append((ahead - behind).T @ wrench / (2 * h))
        return np.array(columns).T

    def solve(self, target: Pose) -> tuple[np.ndarray, np.ndarray]:
        """Close on ``target`` with the springs in equilibrium: the leg's wrench on the
        platform and its loaded stiffness (6×6)."""
        q, wrench, n = self.q.copy(), self.wrench.copy(), len(self.free)
        for _ in range(60):
            position, rotation, J = self._forward(q)
            closure = _error(position, rotation, target)
            balance = self.k * (q[self.free] - self.q_rest[self.free]) + J.T @ wrench
            scale = max(1.0, float(np.abs(wrench).max()))
            if np.abs(closure).max() <= TOLERANCE and np.abs(balance).max() <= TOLERANCE * scale:
                break
            H = self._geometric(q, wrench)
            system = np.block([[np.diag(self.k) + H, J.T], [J, np.zeros((6, 6))]])
            try:
                step = np.linalg.solve(system, -np.concatenate([balance, -closure]))
            except np.linalg.LinAlgError as err:
                raise UnreachablePose(
                    self.leg.name, "loaded closure", float(np.abs(closure).max()), "singular"
                ) from err
            q[self.free] += step[:n]
            wrench += step[n:]
        else:
            raise UnreachablePose(
                self.leg.name,
                "loaded closure residual",
                float(np.abs(closure).max()),
                "Newton did not converge under this load",
            )
        self.q, self.wrench = q, wrench
        H = self._geometric(q, wrench)  # J is the converged iterate's
        system = np.block([[np.diag(self.k) + H, J.T], [J, np.zeros((6, 6))]])
        rhs = np.vstack([np.zeros((n, 6)), np.eye(6)])
        return wrench, -np.linalg.solve(system, rhs)[n:]


@dataclass(frozen=True, eq=False)
class LoadedEquilibrium:
    """The machine under a load.

    Attributes:
        mechanism: Design name.
        unloaded: The commanded (unloaded) platform pose.
        pose: The loaded equilibrium pose.
        wrench: The applied ``fx fy fz mx my mz`` (N, N·m, world axes) at ``point``.
        point: Where it acts, in the platform frame (m).
        displacement: [θ; δ] from the unloaded pose (rad, m; book order, at the
            platform centre).
        stiffness: The loaded stiffness (6×6, book order, at the platform centre).
        iterations: Newton steps on the platform pose.
    """

    mechanism: str
    unloaded: Pose
    pose: Pose
    wrench: np.ndarray
    point: np.ndarray
    displacement: np.ndarray
    stiffness: np.ndarray
    iterations: int


def loaded_equilibrium(
    design: Design,
    pose: PoseInput = None,
    wrench: Sequence[float] | np.ndarray = (0.0,) * 6,
    k_link: float | None = None,
    point: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0),
) -> LoadedEquilibrium:
    """The equilibrium of ``design`` commanded to ``pose`` under ``wrench`` (N, N·m,
    ``fx fy fz mx my mz``, world axes) applied at ``point`` (platform frame, m).

    Args:
        design: A chain design.
        pose: The commanded pose (``None``: the reference pose).
        wrench: ``fx fy fz mx my mz`` (N, N·m, world axes) at ``point``.
        k_link: Lumped link stiffness (N·m/rad), or None for rigid links.
        point: Where the wrench acts, in the platform frame (m).

    Raises:
        InvalidParameter: for a design that is not a chain design, a rigid constraining
            leg (give ``k_link``), or a bad wrench.
        UnreachablePose: where Newton fails (the load is beyond what the machine holds).
    """
    require_kind(design, *EQUILIBRIUM_KINDS, what="the loaded equilibrium")
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    load = np.asarray(wrench, dtype=float).ravel()
    if load.shape != (6,) or not np.all(np.isfinite(load)):
        raise InvalidParameter("wrench", load.tolist(), "need fx fy fz mx my mz, finite")
    unloaded, _, solution = chain_pose(design, pose)
    legs = [_Leg(design, leg, q[0], k_link) for leg, q in zip(design.legs, solution.q)]
    for item in legs:
        if len(item.free) < 6:
            raise InvalidParameter(
                "k_link", k_link, f"leg '{item.leg.name}' is rigid: give its virtual joints springs"
            )
    local = np.asarray(point, dtype=float)
    current, iterations, share, step = unloaded, 0, 0.0, 1.0
    while share < 1.0:  # the load in steps, halved where Newton fails (continuation)
        target = min(1.0, share + step)
        saved = [(item.q.copy(), item.wrench.copy()) for item in legs]
        try:
            current, stiffness, count = _balance(design.name, legs, current, target * load, local)
        except UnreachablePose:
            for item, (q, w) in zip(legs, saved):
                item.q, item.wrench = q, w
            step /= 2
            if step < 1.0 / 64:
                raise
            continue
        iterations += count
        share, step = target, min(2 * step, 1.0 - target) or 1.0
    displacement = np.concatenate(
        [
            rotation_log(current.rotation @ unloaded.rotation.T),
            current.position - unloaded.position,
        ]
    )
    return LoadedEquilibrium(
        design.name, unloaded, current, load, local, displacement, stiffness, iterations
    )


def _balance(name: str, legs: list[_Leg], start: Pose, load: np.ndarray, local: np.ndarray):
    """Newton on the platform pose from ``start`` until Σ λ_i + w = 0: the pose, the
    loaded stiffness there and the number of steps."""
    force, moment = load[:3], load[3:]
    current = start
    for iterations in range(31):
        r = current.rotation @ local
        applied = reorder(
            np.concatenate([force, moment + np.cross(r, force)]), CARTESIAN_AXES, BOOK_AXES
        )
        parts = [item.solve(current) for item in legs]
        residual = sum(w for w, _ in parts) + applied
        stiffness = sum(K for _, K in parts)
        stiffness[:3, :3] -= skew(force) @ skew(r)  # the load turns with the platform
        step = np.linalg.solve(stiffness, residual)
        if np.abs(residual).max() <= BALANCE * max(1.0, float(np.abs(load).max())) or (
            np.abs(step).max() <= 1e-13 * max(1.0, float(np.linalg.norm(current.position)))
        ):
            return current, stiffness, iterations
        if not np.all(np.isfinite(step)) or np.abs(step[:3]).max() > 0.5:
            break  # diverging: a smaller load step
        current = current.moved(step)
    raise UnreachablePose(
        name,
        "loaded force balance (N)",
        float(np.abs(residual).max()),
        "no equilibrium under this load",
    )
