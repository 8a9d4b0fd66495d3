"""Profile the compiled rus6 kernel: its arithmetic per pose, counted part by part in its
generated loops (pkmkit.batch.lanes_generated), its rate, and how far it is from the
machine's limits, measured (scripts/machine_rates.py).

Usage: python scripts/profile_kernel.py [--poses 200000] [--json FILE]
"""

from __future__ import annotations

import argparse

import numba
import numpy as np

import pkmkit
from benchmark_machines import count_operations, timed
from pkmkit.batch.kernel import kernel_evaluate

PARTS = {
    "rotation (sine and cosine in lanes)": ["pose_lanes"],
    "legs: IK, row of A, b1, b2, compliance (× 6)": ["rus_leg_lanes"] * 6,
    "checks, K and the dimensionless A": ["rus_tail_legs_lanes"],
    "its inverse (Gauss–Jordan, pivoted) and condition": ["tail_inverse_lanes"],
    "C and the results": ["tail_results_lanes"],
}
"""The kernel's loops, by part, as often as each runs for a pose."""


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
    whole = _best(lambda: kernel_evaluate(design, tasks, 1e5, 1e6), seconds)
    parts = {part: count_operations(loops)["flops"] for part, loops in PARTS.items()}
    flops = sum(parts.values())
    per_pose = whole / poses
    figures = {
        "poses": poses,
        "threads": numba.get_num_threads(),
        "poses_per_s": poses / whole,
        "flops_per_pose": flops,
        "flops_by_part": parts,
        "gflops": flops / per_pose / 1e9,
        "bytes_written_per_pose": 2 * 36 * 8 + 8 * 2 + 1,
        "write_gb_per_s": (2 * 36 * 8 + 17) / per_pose / 1e9,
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
    for part, count in figures["flops_by_part"].items():
        print(f"  {part}: {count} flops")
    print(
        f"  this machine, measured: scalar FMA chains {figures['scalar_gflops']:.1f} GFlop/s "
        f"(the kernel reaches {100 * figures['share_of_scalar']:.0f} %), SIMD lanes "
        f"{figures['simd_gflops']:.1f} GFlop/s ({100 * figures['share_of_simd']:.0f} %)"
    )
    from benchmark_machines import write_json

    write_json(args.json, figures)


if __name__ == "__main__":
    main()
