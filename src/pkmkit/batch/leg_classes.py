"""Legs of a chain design whose kinematics has a closed form, recognised once per design
for the compiled chain kernel (:mod:`pkmkit.batch.closed_legs` evaluates them).

A leg qualifies when its six closing joints are one actuated joint and five passive
revolutes that form a universal joint (two revolutes at one centre, perpendicular) and a
spherical joint (three at one centre, the middle one perpendicular to the others), in
either order from the base, and the actuated joint is

- a slide between them along the line of their centres: a U-P-S or S-P-U strut
  (:data:`LEG_STRUT`);
- a slide before them: a P-U-S or P-S-U leg, a link of fixed length on a carriage
  (:data:`LEG_SLIDE`);
- a revolute before them: an R-U-S or R-S-U leg, a crank and a link (:data:`LEG_CRANK`).

Between its U and S centres such a leg is a two-force member: the only wrench it can
pass to the platform is a force along the line of the centres, and every body between
them keeps that line fixed in its own frame. The work of a unit force along the line on
a spring (actuated or virtual joint) between the centres is therefore the same at every
pose, and those springs add up to one constant compliance along the line; springs on the
carriage or crank, before the U or S, move with it and are evaluated at each pose.

The U's link-side axis must be perpendicular to the line, so that it is fixed by the
line and the U's other axis; otherwise, or where a passive joint has a range, a
virtual joint lies beyond the platform-side centre or the actuated joint elsewhere, the
leg keeps the kernel's generic Newton (:data:`LEG_GENERIC`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..design.chain import Chain, ChainDesign
from ..kinematics.limits import allowed_readings
from .memo import per_design

__all__ = [
    "LEG_CRANK",
    "LEG_GENERIC",
    "LEG_SLIDE",
    "LEG_STRUT",
    "NPAR",
    "NPROX",
    "closed_form_legs",
    "leg_springs",
]

LEG_GENERIC, LEG_STRUT, LEG_SLIDE, LEG_CRANK = 0, 1, 2, 3

# offsets into a leg's row of parameters (see closed_form_legs)
A0, BP, OA, OB, SIN, DIR, ORG, RPAR, RPERP, ZR = 0, 3, 6, 9, 12, 15, 18, 21, 24, 27
SIGMA, ELL, BRANCH, HOME, LOW, HIGH, UFIRST = 30, 31, 32, 33, 34, 35, 36
NPAR = 37
NPROX = 9  # a spring before the U or S: point (3), axis (3), prismatic?, moved?, compliance
_TIGHT = 1e-9  # relative tolerance of the geometric conditions


def _unit(vector: np.ndarray) -> np.ndarray:
    return vector / np.linalg.norm(vector)


def _groups(leg: Chain) -> tuple[list[int], list[int], int] | None:
    """The two runs of passive revolutes at one centre each and the actuated joint."""
    joints, closing = leg.joints, leg.closing
    actuated = leg.indices("actuated")
    if len(closing) != 6 or len(actuated) != 1:
        return None
    passive = [k for k in closing if k != actuated[0]]
    if any(joints[k].type != "revolute" or joints[k].range is not None for k in passive):
        return None
    runs: list[list[int]] = [[passive[0]]]
    for k in passive[1:]:
        same = np.allclose(joints[k].location, joints[runs[-1][-1]].location, atol=1e-12)
        if k == runs[-1][-1] + 1 and same:
            runs[-1].append(k)
        else:
            runs.append([k])
    if len(runs) != 2 or sorted(map(len, runs)) != [2, 3]:
        return None
    return runs[0], runs[1], actuated[0]


def _classify(design: ChainDesign, leg: Chain) -> tuple[int, np.ndarray, list] | None:
    found = _groups(leg)
    if found is None:
        return None
    A, B, act = found
    joints = leg.joints
    if any(j.role == "virtual" and j.range is not None for j in joints) or len(joints) - 1 > B[-1]:
        return None  # a ranged virtual joint, or springs carried by the platform
    act_joint = joints[act]
    if A[0] < act < B[0] and act_joint.type == "prismatic":
        kind = 1
    elif act < A[0]:
        kind = 2 if act_joint.type == "prismatic" else 3
    else:
        return None
    axis = [np.array(j.axis, dtype=float) for j in joints]
    pA, pB = np.array(joints[A[0]].location), np.array(joints[B[0]].location)
    ell = float(np.linalg.norm(pB - pA))
    u = (pB - pA) / ell
    scale = max(1.0, ell)
    U, S = (A, B) if len(A) == 2 else (B, A)
    u_outer, u_inner = (axis[U[0]], axis[U[1]]) if U is A else (axis[U[1]], axis[U[0]])
    s_outer, s_inner = (axis[S[0]], axis[S[2]]) if S is A else (axis[S[2]], axis[S[0]])
    cross = np.cross(u_outer, u)
    if (
        abs(u_outer @ u_inner) > _TIGHT
        or abs(u_inner @ u) > _TIGHT
        or abs(axis[S[1]] @ s_outer) > _TIGHT
        or abs(axis[S[1]] @ s_inner) > _TIGHT
        or np.linalg.norm(cross) < 1e-6
        or (kind == 1 and np.linalg.norm(np.cross(axis[act], u)) > _TIGHT)
    ):
        return None
    t = _unit(cross)
    sigma = float(np.sign(t @ u_inner))
    t = sigma * t
    reference = design.reference_pose
    R0, p0 = np.array(reference.rotation), np.array(reference.position)
    par = np.zeros(NPAR)
    par[A0 : A0 + 3] = pA
    par[BP : BP + 3] = R0.T @ (pB - p0)
    par[OA : OA + 3] = axis[A[0]]
    par[OB : OB + 3] = R0.T @ axis[B[-1]]
    par[SIN : SIN + 3] = [s_inner @ t, s_inner @ u, s_inner @ np.cross(t, u)]
    par[SIGMA], par[ELL], par[UFIRST] = sigma, ell, float(U is A)
    par[DIR : DIR + 3] = axis[act]
    par[ORG : ORG + 3] = np.array(act_joint.location)
    low, high = allowed_readings(act_joint) if act_joint.range else (-np.inf, np.inf)
    par[HOME], par[LOW], par[HIGH] = act_joint.home, low, high
    if kind == 1:
        par[BRANCH] = float(axis[act] @ u)  # ±1: the slide's reading grows with the length
    elif kind == 2:
        par[BRANCH] = float(np.sign((pB - pA) @ axis[act]))
        if par[BRANCH] == 0.0:
            return None  # the link across its slide: a fold of the leg at the reference
    else:
        z, o = axis[act], par[ORG : ORG + 3]
        r = pA - o
        r_par = (r @ z) * z
        r_perp = r - r_par
        par[RPAR : RPAR + 3], par[RPERP : RPERP + 3] = r_par, r_perp
        par[ZR : ZR + 3] = np.cross(z, r_perp)
        slope = float((pB - o) @ np.cross(z, r_perp))  # d/dθ of (b − o)·knee at θ = 0
        if abs(slope) < 1e-9 * scale * scale:
            return None
        par[BRANCH] = -np.sign(slope)
    springs = _spring_works(leg, act, A, B, pB, u)
    return kind, par, springs


def _spring_works(leg: Chain, act: int, A: list[int], B: list[int], pB, u):
    """For each spring of the leg, in the order of :meth:`ChainDesign.springs`:
    ``("link", work)`` with the constant work of a unit force along the line, or
    ``("moving", row)`` for a spring before the U or S (NPROX numbers, the compliance
    left 0 for :func:`leg_springs`; the actuator of a carriage or crank too)."""
    out: list[tuple[str, Any]] = []
    for k in ChainDesign.springs(leg):
        joint = leg.joints[k]
        axis, point = np.array(joint.axis, dtype=float), np.array(joint.location)
        prismatic = joint.type == "prismatic"
        if A[-1] < k < B[0]:  # on the link: its work is the same at every pose
            out.append(("link", float(u @ axis if prismatic else np.cross(pB - point, u) @ axis)))
            continue
        row = np.zeros(NPROX)
        row[0:3], row[3:6] = point, axis
        row[6], row[7] = float(prismatic), float(k > act)
        out.append(("moving", row))
    return out


@per_design
def closed_form_legs(design: ChainDesign) -> tuple[np.ndarray, np.ndarray, list]:
    """Each leg's class (``LEG_*``), its parameters (rows of :data:`NPAR`; zero for a
    generic leg) and its springs (:func:`_spring_works`; None for a generic leg)."""
    kinds = np.zeros(len(design.legs), dtype=np.int64)
    pars = np.zeros((len(design.legs), NPAR))
    springs: list = []
    for i, leg in enumerate(design.legs):
        found = _classify(design, leg)
        springs.append(None if found is None else found[2])
        if found is not None:
            kinds[i], pars[i] = found[0], found[1]
    return kinds, pars, springs


def leg_springs(
    design: ChainDesign, k_link: float | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For the closed-form legs at this ``k_link``: each leg's constant compliance along
    its line (m/N, the springs on its link), and its moving springs (rows of NPROX
    numbers, the last one the spring's compliance) with their count."""
    kinds, _, springs = closed_form_legs(design)
    n = len(design.legs)
    width = max([1] + [sum(s[0] == "moving" for s in leg) for leg in springs if leg])
    c_line, moving, counts = np.zeros(n), np.zeros((n, width, NPROX)), np.zeros(n, np.int64)
    for i, leg in enumerate(design.legs):
        if kinds[i] == LEG_GENERIC:
            continue
        for (where, value), c in zip(springs[i], design.joint_compliances(leg, k_link)):
            if where == "link":
                c_line[i] += c * value * value
            else:
                moving[i, counts[i]] = value
                moving[i, counts[i], 8] = c
                counts[i] += 1
    return c_line, moving, counts
