"""Profile the compiled rus6 kernel: its arithmetic per pose, the time of its parts, and
how far it is from the machine's limits, measured (scripts/machine_rates.py).

It times, in one run on the same reachable poses: the whole kernel
(:func:`pkmkit.batch.kernel.kernel_evaluate`); the 6×6 inverse alone
(:func:`pkmkit.batch.compiled.inverse6`, on the poses' A matrices); and the building
of K and C from A, A⁻¹ and the legs' compliances alone. The flop counts are those of the
kernel's loops, counted by hand in :data:`FLOPS`.

Usage: python scripts/profile_kernel.py [--poses 200000] [--json FILE]
"""

from __future__ import annotations

import argparse

import numba
import numpy as np

import pkmkit
from benchmark_machines import timed
from pkmkit.analytic import jacobian_A, leg_b1, leg_b2, leg_compliances
from pkmkit.batch.compiled import inverse6
from pkmkit.batch.kernel import kernel_evaluate
from pkmkit.kinematics.legs import solve_legs
from pkmkit.spatial.pose import rotation_rpy

FLOPS = {
    "rotation (6 sin/cos)": 20,
    "legs: IK, row of A, b1, b2, compliance (× 6)": 6 * 80,
    "6×6 inverse by LU (factor and 6 columns)": 432,
    "condition of the dimensionless A": 200,
    "K and C from the weighted rows (21 entries × 2)": 72 + 504,
}
"""Floating-point operations per pose, by part (sqrt, division and trig count once)."""


@numba.njit(parallel=True, cache=True)
def _inverses(A, out):  # pragma: no cover - compiled by numba
    for p in numba.prange(A.shape[0]):
        LU, piv = np.empty((6, 6)), np.empty(6, np.int64)
        inverse6(A[p], LU, piv, out[p])


@numba.njit(parallel=True, cache=True)
def _results(A, X, legs, K, C):  # pragma: no cover - compiled by numba
    for p in numba.prange(A.shape[0]):
        for r in range(6):
            for c in range(r, 6):
                k_rc, c_rc = 0.0, 0.0
                for i in range(6):
                    k_rc += A[p, i, r] * A[p, i, c] / legs[p, i]
                    c_rc += X[p, r, i] * X[p, c, i] * legs[p, i]
                K[p, r, c] = K[p, c, r] = k_rc
                C[p, r, c] = C[p, c, r] = c_rc


def _best(function, seconds: float = 5.0) -> float:
    """The best time of ``function`` over runs for at least ``seconds``, after one
    warm-up run (see benchmark_machines.timed on this VM's slow phases)."""
    function()
    return timed(function, seconds)[0]


def profile(poses: int = 200_000, seconds: float = 5.0) -> dict:
    """The figures of the module docstring, and the kernel's share of this machine's
    measured scalar and SIMD rates (scripts/machine_rates.py), with the poses/s that
    each rate would give at the kernel's flops per pose."""
    design = pkmkit.load_design("rus6")
    rng = np.random.default_rng(5)
    tasks = np.zeros((poses, 6))
    tasks[:, 2] = 0.68
    tasks[:, :2] += rng.uniform(-0.03, 0.03, (poses, 2))
    tasks[:, 3:] += rng.uniform(-0.05, 0.05, (poses, 3))
    kin = solve_legs(design, tasks[:, :3], rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5]))
    A = np.ascontiguousarray(jacobian_A(kin))
    legs = leg_compliances(leg_b1(kin), leg_b2(kin), design.actuator_stiffnesses, 1e5)
    X, K, C = np.empty_like(A), np.empty_like(A), np.empty_like(A)
    whole = _best(lambda: kernel_evaluate(design, tasks, 1e5, 1e6), seconds)
    inverse = _best(lambda: _inverses(A, X), seconds)
    results = _best(lambda: _results(A, X, legs, K, C), seconds)
    flops = sum(FLOPS.values())
    per_pose = whole / poses
    figures = {
        "poses": poses,
        "threads": numba.get_num_threads(),
        "poses_per_s": poses / whole,
        "flops_per_pose": flops,
        "gflops": flops / per_pose / 1e9,
        "bytes_written_per_pose": 2 * 36 * 8 + 8 * 2 + 1,
        "write_gb_per_s": (2 * 36 * 8 + 17) / per_pose / 1e9,
        "share_inverse": inverse / whole,
        "share_results": results / whole,
    }
    from machine_rates import machine_rates

    rates = machine_rates(min(seconds, 1.0) or 0.3)
    figures.update(rates)
    for kind in ("scalar", "simd"):
        figures[f"{kind}_limit_poses_per_s"] = rates[f"{kind}_gflops"] * 1e9 / flops
        figures[f"share_of_{kind}"] = figures["gflops"] / rates[f"{kind}_gflops"]
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=200_000)
    parser.add_argument("--json", help="write the figures to this file")
    args = parser.parse_args()
    figures = profile(args.poses)
    flops = figures["flops_per_pose"]
    print(
        f"rus6 kernel, {args.poses:,} poses on {figures['threads']} threads: "
        f"{figures['poses_per_s']:,.0f} poses/s, {flops} flops a pose "
        f"= {figures['gflops']:.2f} GFlop/s, {figures['write_gb_per_s']:.2f} GB/s written"
    )
    for part, count in FLOPS.items():
        print(f"  {part}: {count} flops")
    print(
        f"  measured alone: the 6×6 inverses {100 * figures['share_inverse']:.0f} % of the "
        f"kernel's time, building K and C {100 * figures['share_results']:.0f} %"
    )
    print(
        f"  this machine, measured: scalar FMA chains {figures['scalar_gflops']:.1f} GFlop/s "
        f"(the kernel reaches {100 * figures['share_of_scalar']:.0f} %), SIMD lanes "
        f"{figures['simd_gflops']:.1f} GFlop/s ({100 * figures['share_of_simd']:.0f} %)"
    )
    from benchmark_machines import write_json

    write_json(args.json, figures)


if __name__ == "__main__":
    main()
