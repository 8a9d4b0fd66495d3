"""A 50-digit reference of the book's model (mpmath), for precision tests.

It redoes, in multiple precision, the inverse kinematics (6.29)–(6.36), the rows of A
(6.6), b_i1 and b_i2 (6.11), and the stiffness (6.23) or (6.97) with its inverse. The
design's numbers are taken as exact binary values, so any gap to pkmkit is pkmkit's
rounding.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

mp.mp.dps = 50


def _vec(values):
    return mp.matrix([mp.mpf(float(v)) for v in values])


def _cross(a, b):
    return mp.matrix(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def _dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def leg_terms(design, pose):
    """Rows of A, and b_i1, b_i2, in multiple precision."""
    p = _vec(pose.position)
    Q = mp.matrix([[mp.mpf(float(v)) for v in row] for row in pose.rotation])
    rows, b1, b2 = [], [], []
    for i, leg in enumerate(design.legs):
        b = _vec(design.base_points[i])
        r = Q * _vec(design.platform_points_local[i])
        P = p + r
        angle = mp.mpf(float(leg.base_angle)) + mp.mpf(float(leg.beta))
        s, c = mp.sin(angle), mp.cos(angle)
        l1, l2 = mp.mpf(float(leg.link1_length)), mp.mpf(float(leg.link2_length))
        rel = P - b
        E = rel[1] * c - rel[0] * s
        F = rel[2]
        G = (_dot(rel, rel) + l1**2 - l2**2) / (2 * l1)
        H = E**2 + F**2 - G**2
        K = leg.branch
        sin1 = (F * G + K * E * mp.sqrt(H)) / (E**2 + F**2)
        cos1 = (E * G - K * F * mp.sqrt(H)) / (E**2 + F**2)
        u, z, a = mp.matrix([-s, c, 0]), mp.matrix([0, 0, 1]), mp.matrix([c, s, 0])
        knee = b + l1 * (cos1 * u + sin1 * z)
        L = P - knee
        d1 = l1 * (-sin1 * u + cos1 * z)
        d2 = l1 * a
        moment = _cross(r, L)
        rows.append([moment[0], moment[1], moment[2], L[0], L[1], L[2]])
        b1.append(_dot(L, d1))
        b2.append(_dot(L, d2))
    return mp.matrix(rows), b1, b2


def leg_compliances(design, b1, b2, k_link):
    """c_i = b_i1²/k_i1 + b_i2²/k_i2 with the compound k_i1 (None: rigid links)."""
    out = []
    for leg, x, y in zip(design.legs, b1, b2):
        ka = mp.mpf(float(leg.actuator_stiffness))
        if k_link is None:
            out.append(x**2 / ka)
        else:
            kl = mp.mpf(float(k_link))
            out.append(x**2 * (1 / ka + 1 / kl) + y**2 / kl)
    return out


def stiffness_6dof(design, pose, k_link):
    """(K, C) of (6.12)/(6.23) as numpy arrays of the 50-digit values (book order)."""
    A, b1, b2 = leg_terms(design, pose)
    c = leg_compliances(design, b1, b2, k_link)
    D = mp.diag([1 / ci for ci in c])
    K = A.T * D * A
    return _np(K), _np(mp.inverse(K))


def passive_jacobian_reference(design):
    """J'_{n+1} at the reference pose (all joints at 0): the joint screws moved to P."""
    P = _vec(design.reference_pose.position)
    columns = []
    for joint in design.passive_leg.joints:
        axis = _vec(joint.axis)
        if joint.type == "prismatic":
            columns.append([0, 0, 0, axis[0], axis[1], axis[2]])
        else:
            v = _cross(axis, P - _vec(joint.location))
            columns.append([axis[0], axis[1], axis[2], v[0], v[1], v[2]])
    return mp.matrix(columns).T


def stiffness_ndof(design, k_link):
    """At the reference pose: (K of (6.97), its inverse) or (None, C of (6.78))."""
    pose = design.reference_pose
    A, b1, b2 = leg_terms(design, pose)
    J = passive_jacobian_reference(design)
    leg = design.passive_leg
    if k_link is None:
        J_real = mp.matrix([[J[r, c] for c in leg.real] for r in range(6)])
        M = A * J_real
        B = mp.diag(b1)
        G = J_real * mp.inverse(M) * B
        Cact = mp.diag([1 / mp.mpf(float(g.actuator_stiffness)) for g in design.legs])
        return None, _np(G * Cact * G.T)
    c = leg_compliances(design, b1, b2, k_link)
    Kp = mp.diag([0 if j.role == "real" else mp.mpf(float(k_link)) for j in leg.joints])
    J_inv = mp.inverse(J)
    K = J_inv.T * Kp * J_inv + A.T * mp.diag([1 / ci for ci in c]) * A
    return _np(K), _np(mp.inverse(K))


def _np(matrix):
    return np.array([[float(matrix[i, j]) for j in range(matrix.cols)] for i in range(matrix.rows)])


def stiffness_at(design, pose, J_prime, k_link):
    """(K, C) at any pose: (6.12)/(6.23) without a passive leg (``J_prime`` None), else
    (6.97) and its inverse, or (None, (6.78)) for rigid links. ``pose`` and ``J_prime``
    (J'_{n+1} there) are taken as exact inputs; the legs are solved in 50 digits."""
    if J_prime is None:
        return stiffness_6dof(design, pose, k_link)
    A, b1, b2 = leg_terms(design, pose)
    J = mp.matrix([[mp.mpf(float(v)) for v in row] for row in J_prime])
    leg = design.passive_leg
    c = leg_compliances(design, b1, b2, k_link)
    if k_link is None:
        J_real = mp.matrix([[J[r, col] for col in leg.real] for r in range(6)])
        G = J_real * mp.inverse(A * J_real)
        return None, _np(G * mp.diag(c) * G.T)
    Kp = mp.diag([0 if j.role == "real" else mp.mpf(float(k_link)) for j in leg.joints])
    J_inv = mp.inverse(J)
    K = J_inv.T * Kp * J_inv + A.T * mp.diag([1 / ci for ci in c]) * A
    return _np(K), _np(mp.inverse(K))
