"""What a user would write instead of pkmkit for a machine of struts or carriage legs: a
numba closed form of K, C and the condition number, blocks of poses in parallel
(``prange``, scratch arrays allocated once per block, results written in place), the 6×6
inverses by Gauss–Jordan with partial pivoting, written out (numba's LAPACK call costs
more than the inverse of a 6×6). The benchmark measures it in the same run as pkmkit's
batched route, on the same poses, and checks that both give the same K.

Each leg is a two-force member along the line of its U and S centres, a (base side) and
b (platform frame): a unit force along the line gives the wrench w = [(R b) × u; u]
about the platform centre, and the leg's stiffness along the line is k_act / (u·d)², d
the actuator's slide (u for a strut). K = Σ w wᵀ k_act / (u·d)², C = K⁻¹, and the condition
is the Frobenius condition of the rows [m/L; f] of unit length (L the length scale).

Usage: python scripts/closed_form_baseline.py [--poses N] (both machines, one timing each;
``benchmark_machines.py`` is the benchmark)
"""

from __future__ import annotations

import argparse
import math
import time

import numba
import numpy as np

__all__ = ["closed_form_inputs", "closed_form_stiffness"]


def closed_form_inputs(design) -> tuple:
    """The geometry a user would type in: each leg's base-side centre (a point of its
    slide for a carriage leg), platform joint (platform frame), slide direction, link
    length (0 for a strut) and stiffness."""
    reference = design.reference_pose
    R0, p0 = np.array(reference.rotation), np.array(reference.position)
    rows = []
    for leg in design.legs:
        joints = leg.joints
        actuated = joints[leg.indices("actuated")[0]]
        passive = [j for j in joints if j.role == "passive"]
        a, b = np.array(passive[0].location), np.array(passive[-1].location)
        slide = np.array(actuated.axis)
        carriage = joints.index(actuated) < joints.index(passive[0])
        length = float(np.linalg.norm(b - a)) if carriage else 0.0
        k = design.k_act if actuated.stiffness is None else actuated.stiffness
        rows.append(np.concatenate([a, R0.T @ (b - p0), slide, [length, k]]))
    return np.array(rows), float(design.length_scale)


@numba.njit(cache=True)
def _invert6(A, out):  # pragma: no cover - compiled by numba
    """out = A⁻¹ by Gauss–Jordan with partial pivoting (A is overwritten); False if A is
    singular."""
    for r in range(6):
        for c in range(6):
            out[r, c] = 1.0 if r == c else 0.0
    for k in range(6):
        pivot = k
        for r in range(k + 1, 6):
            if abs(A[r, k]) > abs(A[pivot, k]):
                pivot = r
        if A[pivot, k] == 0.0:
            return False
        for c in range(6):
            A[k, c], A[pivot, c] = A[pivot, c], A[k, c]
            out[k, c], out[pivot, c] = out[pivot, c], out[k, c]
        inverse = 1.0 / A[k, k]
        for c in range(6):
            A[k, c] *= inverse
            out[k, c] *= inverse
        for r in range(6):
            if r != k:
                f = A[r, k]
                for c in range(6):
                    A[r, c] -= f * A[k, c]
                    out[r, c] -= f * out[k, c]
    return True


BLOCK = 512
"""Poses per task of ``prange``, with their scratch arrays allocated once."""


def closed_form_stiffness(tasks, legs, scale) -> tuple:
    """K, C and the condition of every task row (x, y, z, roll, pitch, yaw); the
    results allocated by NumPy, as pkmkit's are (NumPy asks the kernel for huge pages)."""
    N = len(tasks)
    K, C, condition = np.empty((N, 6, 6)), np.empty((N, 6, 6)), np.empty(N)
    _closed_form_into(tasks, legs, scale, K, C, condition)
    return K, C, condition


@numba.njit(parallel=True, cache=True)
def _closed_form_into(tasks, legs, scale, K_out, C_out, condition):  # pragma: no cover
    N = tasks.shape[0]
    for block in numba.prange((N + BLOCK - 1) // BLOCK):
        R, W, A, inverse = np.empty((3, 3)), np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6))
        w, arm = np.empty(6), np.empty(3)
        for p in range(block * BLOCK, min(N, (block + 1) * BLOCK)):
            cr, sr = math.cos(tasks[p, 3]), math.sin(tasks[p, 3])
            cp, sp = math.cos(tasks[p, 4]), math.sin(tasks[p, 4])
            cy, sy = math.cos(tasks[p, 5]), math.sin(tasks[p, 5])
            R[0, 0], R[0, 1], R[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
            R[1, 0], R[1, 1], R[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
            R[2, 0], R[2, 1], R[2, 2] = -sp, cp * sr, cp * cr
            K = K_out[p]
            K[:, :] = 0.0
            for i in range(legs.shape[0]):
                for r in range(3):
                    arm[r] = R[r, 0] * legs[i, 3] + R[r, 1] * legs[i, 4] + R[r, 2] * legs[i, 5]
                e0 = arm[0] + tasks[p, 0] - legs[i, 0]
                e1 = arm[1] + tasks[p, 1] - legs[i, 1]
                e2 = arm[2] + tasks[p, 2] - legs[i, 2]
                d0, d1, d2, length = legs[i, 6], legs[i, 7], legs[i, 8], legs[i, 9]
                along = 1.0
                if length > 0:  # a carriage: |b − a − q d| = length, the root nearer q = 0
                    de = e0 * d0 + e1 * d1 + e2 * d2
                    root = math.sqrt(de * de - (e0 * e0 + e1 * e1 + e2 * e2) + length * length)
                    q = de - root if abs(de - root) < abs(de + root) else de + root
                    e0, e1, e2 = e0 - q * d0, e1 - q * d1, e2 - q * d2
                inverse_length = 1.0 / math.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
                u0, u1, u2 = e0 * inverse_length, e1 * inverse_length, e2 * inverse_length
                if length > 0:
                    along = u0 * d0 + u1 * d1 + u2 * d2
                w[0] = arm[1] * u2 - arm[2] * u1
                w[1] = arm[2] * u0 - arm[0] * u2
                w[2] = arm[0] * u1 - arm[1] * u0
                w[3], w[4], w[5] = u0, u1, u2
                k = legs[i, 10] / (along * along)
                for r in range(6):
                    for c in range(r, 6):
                        K[r, c] += k * w[r] * w[c]
                norm = 0.0
                for r in range(6):
                    W[i, r] = w[r] / scale if r < 3 else w[r]
                    norm += W[i, r] * W[i, r]
                for r in range(6):
                    W[i, r] /= math.sqrt(norm)
            for r in range(6):
                for c in range(r):
                    K[r, c] = K[c, r]
            A[:, :] = K
            _invert6(A, C_out[p])
            a = 0.0
            for r in range(6):
                for c in range(6):
                    a += W[r, c] * W[r, c]
            A[:, :] = W
            _invert6(A, inverse)
            b = 0.0
            for r in range(6):
                for c in range(6):
                    b += inverse[r, c] * inverse[r, c]
            condition[p] = math.sqrt(a * b)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=100_000)
    args = parser.parse_args()
    import pkmkit

    for name in ("stewart", "hexaglide"):
        design = pkmkit.load_design(name)
        rng = np.random.default_rng(1)
        spread = np.array([0.03, 0.03, 0.03, 0.05, 0.05, 0.05])
        tasks = pkmkit.reference_task(design) + rng.uniform(-1, 1, (args.poses, 6)) * spread
        legs, scale = closed_form_inputs(design)
        closed_form_stiffness(tasks[:8], legs, scale)
        pkmkit.batch_stiffness(design, tasks[:8], engine="kernel")
        start = time.perf_counter()
        K, _, _ = closed_form_stiffness(tasks, legs, scale)
        theirs = time.perf_counter() - start
        start = time.perf_counter()
        ours = pkmkit.batch_stiffness(design, tasks, engine="kernel")
        mine = time.perf_counter() - start
        gap = np.abs(K - ours.stiffness).max() / np.abs(ours.stiffness).max()
        print(
            f"{name}: closed form {args.poses / theirs:,.0f} poses/s, pkmkit "
            f"{args.poses / mine:,.0f} poses/s, K gap {gap:.1e}"
        )


if __name__ == "__main__":
    main()
