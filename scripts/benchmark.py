"""Benchmark the three ways of computing rus6's stiffness with flexible links.

All in one process and one run: (a) a per-pose loop over the analytic model, (b) the
batched analytic route, (c) the Pinocchio route (batched over poses), on the same random
reachable poses; then a 10⁶-pose workspace map in chunks, with its peak memory; then the Stewart
platform's compiled chain kernel; then a design study's sweep on a local Dask cluster of
one and of two workers; then every bundled machine (scripts/benchmark_machines.py), and the first calls of a
fresh process, cold and warm (scripts/first_calls.py). Each
route's results are checked against the single-pose analytic results first.

Usage: python scripts/benchmark.py [--poses 10000] [--map-poses 1000000] [--json FILE]
"""

from __future__ import annotations

import argparse
import platform
import resource
import tracemalloc
from pathlib import Path

import numpy as np

import pkmkit
from benchmark_machines import timed
from pkmkit import batch_stiffness
from pkmkit.batch.pinocchio import PinocchioBatch
from pkmkit.outputs.maps import map_values
from pkmkit.screw import screw_stiffness

K_LINK = 1e5


def reachable_tasks(design, count: int, seed: int) -> np.ndarray:
    """Random task coordinates around the reference pose that every leg reaches."""
    rng = np.random.default_rng(seed)
    reference = pkmkit.platform_pose(design)[1]
    spread = np.array([0.03, 0.03, 0.03, *np.radians([5.0, 5.0, 5.0])])
    tasks = np.zeros((0, 6))
    while len(tasks) < count:
        draw = reference + rng.uniform(-1, 1, (2 * count, 6)) * spread
        ok = batch_stiffness(design, draw, K_LINK).valid
        tasks = np.concatenate([tasks, draw[ok]])
    return tasks[:count]


def worst_gap(stacks: np.ndarray, reference: list[np.ndarray]) -> float:
    return max(float(np.abs(s - r).max() / np.abs(r).max()) for s, r in zip(stacks, reference))


def study_rates(path: str, quick: bool) -> dict:
    """Design-poses per second of a study's sweep on a local Dask cluster of one and of
    two workers (wall time, cluster start included), the two tables checked equal."""
    import dataclasses
    import tempfile

    from pkmkit.study import load_study, read_results, run_sweep

    study = load_study(path)
    if quick:
        study = dataclasses.replace(study, sampling="sobol", samples=64)
    rates, tables = {}, []
    with tempfile.TemporaryDirectory() as folder:
        for workers in (1, 2):
            result = run_sweep(study, f"{folder}/{workers}", workers=workers, show_progress=False)
            rates[workers] = result.designs * study.resolution**2 / result.seconds
            tables.append(read_results(result.table))
    for key in tables[0]:
        if not np.array_equal(tables[0][key], tables[1][key]):
            raise SystemExit(f"the study's {key} differs between 1 and 2 workers")
    return {
        "name": study.name,
        "designs": len(tables[0]["design"]),
        "poses_per_design": study.resolution**2,
        "design_poses_per_s_1_worker": rates[1],
        "design_poses_per_s_2_workers": rates[2],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=10_000)
    parser.add_argument("--map-poses", type=int, default=1_000_000)
    parser.add_argument("--json", help="write the figures to this file")
    parser.add_argument("--quick", action="store_true", help="no repeats (smoke test)")
    parser.add_argument(
        "--study",
        default=str(Path(__file__).resolve().parents[1] / "studies" / "rus6-radii.toml"),
        help="the design study whose sweep is timed with one and two workers",
    )
    args = parser.parse_args()
    design = pkmkit.load_design("rus6")
    tasks = reachable_tasks(design, args.poses, seed=2026)
    repeat = 0.0 if args.quick else 5.0

    batch_stiffness(design, tasks[:64], K_LINK)  # compile the kernel before timing
    loop_time, loop = timed(lambda: [pkmkit.analytic_stiffness(design, t, K_LINK) for t in tasks])
    batch_time, batch = timed(lambda: batch_stiffness(design, tasks, K_LINK), repeat)
    pinocchio = PinocchioBatch(pkmkit.PinocchioMachine(design))
    pin_time, by_pinocchio = timed(lambda: pinocchio.stiffness(tasks, K_LINK), repeat)
    single = [r.stiffness for r in loop]
    gaps = {
        "batched": worst_gap(batch.stiffness, single),
        "pinocchio": worst_gap(by_pinocchio.stiffness, single),
    }

    map_tasks = reachable_tasks(design, 1, 1).repeat(args.map_poses, axis=0)
    rng = np.random.default_rng(7)
    map_tasks[:, :2] += rng.uniform(-0.03, 0.03, (args.map_poses, 2))
    map_seconds, values = timed(
        lambda: map_values(design, map_tasks, K_LINK, eigenvalues=False, show_progress=False),
        repeat,
    )
    tracemalloc.start()  # in a pass of its own: it slows every allocation down
    map_values(design, map_tasks, K_LINK, eigenvalues=False, show_progress=False)
    peak_mb = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()

    n = len(tasks)
    figures = {
        "machine": design.name,
        "poses": n,
        "loop_poses_per_s": n / loop_time,
        "batched_poses_per_s": n / batch_time,
        "pinocchio_poses_per_s": n / pin_time,
        "map_1e6_seconds": map_seconds,
        "map_1e6_peak_mb": peak_mb,
    }
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        f"{design.name}, k_link = {K_LINK:g} N·m/rad, {n} random reachable poses, "
        f"{platform.machine()} with {__import__('os').cpu_count()} cores"
    )
    print(f"  (a) per-pose analytic loop: {figures['loop_poses_per_s']:>12,.0f} poses/s")
    print(
        f"  (b) batched analytic route: {figures['batched_poses_per_s']:>12,.0f} poses/s"
        f"   (worst gap to (a): {gaps['batched']:.1e})"
    )
    print(
        f"  (c) Pinocchio route:        {figures['pinocchio_poses_per_s']:>12,.0f} poses/s"
        f"   (worst gap to (a): {gaps['pinocchio']:.1e})"
    )
    print(
        f"  ratios: b/a = {figures['batched_poses_per_s'] / figures['loop_poses_per_s']:,.0f}, "
        f"b/c = {figures['batched_poses_per_s'] / figures['pinocchio_poses_per_s']:,.0f}"
    )
    print(
        f"  map of {args.map_poses:,} poses (diagonal of K, stiffness indices): "
        f"{map_seconds:.2f} s, peak {peak_mb:.0f} MB allocated "
        f"(process peak RSS {rss_mb:.0f} MB), {int(np.sum(values['status'] != 0))} gaps"
    )
    stewart = pkmkit.load_design("stewart")
    stewart_tasks = pkmkit.platform_pose(stewart)[1] + np.random.default_rng(3).uniform(
        -0.02, 0.02, (n, 6)
    )
    batch_stiffness(stewart, stewart_tasks[:64], engine="kernel")  # compile
    chain_time, by_kernel = timed(lambda: batch_stiffness(stewart, stewart_tasks), repeat)
    screw_time, _ = timed(lambda: batch_stiffness(stewart, stewart_tasks[:500], engine="numpy"))
    gaps["chain kernel"] = worst_gap(
        by_kernel.stiffness[:20],
        [screw_stiffness(stewart, t).stiffness for t in stewart_tasks[:20]],
    )
    figures["chains"] = {
        "stewart": {
            "kernel_poses_per_s": n / chain_time,
            "numpy_poses_per_s": 500 / screw_time,
        }
    }
    print(
        f"  stewart (chain design), rigid links: compiled kernel "
        f"{figures['chains']['stewart']['kernel_poses_per_s']:,.0f} poses/s, NumPy screw route "
        f"{figures['chains']['stewart']['numpy_poses_per_s']:,.0f} poses/s "
        f"(worst gap to the single-pose screw route: {gaps['chain kernel']:.1e})"
    )
    from benchmark_machines import all_machines

    # the smoke run (--quick) measures two machines: benchmark_machines.py has them all
    figures["machines"] = all_machines(args.quick, ("rus5p",) if args.quick else None)
    for name, rows in figures["machines"].items():
        print(
            f"  {name}: batched {rows['rigid']['batched_poses_per_s']:,.0f} (rigid), "
            f"{rows['flexible']['batched_poses_per_s']:,.0f} (flexible) poses/s"
        )
        gaps[f"{name} batched"] = max(rows[k]["batched_gap"] for k in ("rigid", "flexible"))
    from profile_kernel import profile

    figures["rus6_profile"] = profile(20_000 if args.quick else 200_000, repeat)
    figures["study"] = study_rates(args.study, args.quick)
    if not args.quick:  # fresh processes, caches emptied: scripts/first_calls.py
        from first_calls import first_calls

        figures["first_calls"] = first_calls()
        for what, row in figures["first_calls"]["kernels"].items():
            print(
                f"  first batch of the {what} kernel: cold {row['cold_s']:.1f} s, warm "
                f"{row['warm_s']:.1f} s"
            )
    print(
        f"  design study {figures['study']['name']} ({figures['study']['designs']} designs × "
        f"{figures['study']['poses_per_design']} poses, local Dask cluster, wall time with "
        f"its start): 1 worker {figures['study']['design_poses_per_s_1_worker']:,.0f}, "
        f"2 workers {figures['study']['design_poses_per_s_2_workers']:,.0f} design-poses/s"
    )
    if max(gaps.values()) > 1e-12:
        raise SystemExit(f"routes disagree: {gaps}")
    import datetime

    import numba
    import pinocchio as pin

    figures["platform"] = {
        "date": datetime.date.today().isoformat(),
        "machine": platform.machine(),
        "cores": __import__("os").cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "pin": pin.__version__,
    }
    from benchmark_machines import write_json

    write_json(args.json, figures)


if __name__ == "__main__":
    main()
