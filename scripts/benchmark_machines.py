"""Benchmark every bundled machine of the chapter's family and the chain designs.

For each machine, rigid and with flexible links (k_link = 10⁵ N·m/rad), in one process
and one run: the per-pose loop of its single-pose route, the batched route
(:func:`pkmkit.batch.batch_stiffness`) and the Pinocchio route, on the same random
reachable poses, each checked against the single-pose results; for the chapter's family,
maps (:func:`pkmkit.outputs.maps.map_values`, streamed in chunks) of 10⁴, 10⁵ and 10⁶
poses, each timed and then run once more under tracemalloc for its peak memory (which
tracemalloc would otherwise slow down). The batched routes and maps are timed as the
best of runs repeated for at least two seconds, and at least five runs of a 10⁶-pose
map (once with --quick); see :func:`timed`. All of it is done in three rounds, minutes
apart, and each figure is the best of the rounds (each round's is kept in the JSON
beside it): this VM has slow phases of several seconds, which a single window of a
few seconds does not always escape.

Usage: python scripts/benchmark_machines.py [--json FILE] [--quick]
(scripts/benchmark.py runs it too and puts its figures under "machines".)
"""

from __future__ import annotations

import argparse
import json
import re
import time
import tracemalloc

import numpy as np

import pkmkit
from pkmkit import batch_stiffness
from pkmkit.outputs.maps import map_values
from pkmkit.registry import reference_task, stiffness

FAMILY = ("rus6", "rus5p", "rus4p", "rus3p")
CHAINS = ("stewart", "hexaglide", "tricept")
CLOSED_FORM = ("stewart", "hexaglide")
"""Machines measured against the numba closed form a user would write
(``closed_form_baseline.py``)."""
K_LINK = 1e5


def _k_link(design):
    """K_LINK where the design has lumped link springs (beams have their own)."""
    return K_LINK if design.lumped_links else None


def _tasks(design, count: int, seed: int) -> np.ndarray:
    """Random task rows around the reference pose that the batched route computes."""
    rng = np.random.default_rng(seed)
    spread = np.array([0.03 if n in "xyz" else np.radians(5) for n in design.task_coordinates])
    found = np.zeros((0, design.dof))
    while len(found) < count:
        draw = reference_task(design) + rng.uniform(-1, 1, (2 * count, design.dof)) * spread
        found = np.concatenate([found, draw[batch_stiffness(design, draw, _k_link(design)).valid]])
    return found[:count]


def timed(function, minimum_seconds: float = 0.0, minimum_runs: int = 1):
    """Run ``function`` (again until ``minimum_seconds`` have passed and it has run
    ``minimum_runs`` times); best time, result.

    This VM's speed varies by up to 2× (other tenants), in slow phases of a few
    seconds: the best of runs spread over seconds is the machine's, where a few runs in
    a row may all fall into a slow phase (and :func:`all_machines` adds rounds minutes
    apart)."""
    best, result, spent, runs = np.inf, None, 0.0, 0
    while True:
        start = time.perf_counter()
        result = function()
        elapsed = time.perf_counter() - start
        best, spent, runs = min(best, elapsed), spent + elapsed, runs + 1
        if spent >= minimum_seconds and runs >= minimum_runs:
            return best, result


def _gap(batch, singles) -> float:
    return max(float(np.abs(batch[i] - s).max() / np.abs(s).max()) for i, s in enumerate(singles))


def _pinocchio(design):
    """The Pinocchio route over rows of tasks: batched for R-U-S machines, per pose for
    chain designs."""
    if isinstance(design, pkmkit.RusDesign):
        from pkmkit.batch.pinocchio import PinocchioBatch

        batch = PinocchioBatch(pkmkit.PinocchioMachine(design))
        return lambda tasks, k: list(batch.stiffness(tasks, k).compliance)
    from pkmkit.pinocchio import PinocchioChains

    chains = PinocchioChains(design)
    return lambda tasks, k: [chains.stiffness(t, k).compliance for t in tasks]


def _map(design, rows: np.ndarray) -> None:
    map_values(design, rows, _k_link(design), eigenvalues=False, show_progress=False)


def machine_rates(name: str, poses: int, single_poses: int, quick: bool) -> dict:
    """The figures of one machine (module docstring)."""
    design = pkmkit.load_design(name)
    tasks = _tasks(design, poses, seed=2026)
    few = tasks[:single_poses]
    seconds = 0.0 if quick else 2.0
    pinocchio = _pinocchio(design)
    batched = isinstance(design, pkmkit.RusDesign)  # its Pinocchio route is batched
    more = tasks[: 10 * len(few)] if batched else few
    figures = {}
    flexible = _k_link(design)
    for label, k in (("rigid", None), ("flexible", flexible)):
        batch_stiffness(design, tasks[:64], k)  # compiled before timing
        loop_time, singles = timed(lambda k=k: [stiffness(design, t, k_link=k) for t in few])
        batch_time, batch = timed(lambda k=k: batch_stiffness(design, tasks, k), seconds)
        pin_time, by_pinocchio = timed(lambda k=k: pinocchio(more, k), seconds if batched else 0)
        reference = [s.compliance for s in singles]
        figures[label] = {
            "loop_poses_per_s": len(few) / loop_time,
            "batched_poses_per_s": len(tasks) / batch_time,
            "pinocchio_poses_per_s": len(more) / pin_time,
            "batched_gap": _gap(batch.compliance, reference),
            "pinocchio_gap": _gap(np.array(by_pinocchio[: len(few)]), reference),
        }
    if name in CLOSED_FORM:
        figures["closed_form"] = _against_closed_form(design, tasks, seconds, quick)
    if name in FAMILY:
        sizes = (10_000,) if quick else (10_000, 100_000, 1_000_000)
        rng = np.random.default_rng(7)
        scaling = {}
        for size in sizes:
            rows = tasks[rng.integers(0, len(tasks), size)]
            # a 10⁶-pose map takes about a second: five of them, to get past a slow phase
            runs = 5 if seconds and size >= 10**6 else 1
            took, _ = timed(lambda rows=rows: _map(design, rows), seconds, runs)
            # tracemalloc slows every allocation down: the peak is taken in a pass of
            # its own, not in the timed ones
            tracemalloc.start()
            _map(design, rows)
            peak = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
            scaling[str(size)] = {
                "poses_per_s": size / took,
                "seconds": took,
                "peak_mb": peak,
            }
        figures["map"] = scaling
    return figures


def count_operations(loops: list[str]) -> dict:
    """Operations of the generated loops ``loops`` (names in pkmkit.batch.lanes_generated,
    one assignment an operation, a loop named as often as it runs a pose): flops (+, −,
    ×, ÷, √; no fused multiply-adds: the kernels round as NumPy does), selections,
    comparisons and trigonometric calls."""
    import inspect

    from pkmkit.batch import lanes_generated

    counts = {"flops": 0, "selections": 0, "comparisons": 0, "trigonometric": 0}
    for loop in loops:
        for line in inspect.getsource(getattr(lanes_generated, loop)).splitlines():
            expression = line.split(" = ", 1)[-1] if line.startswith("        t") else ""
            if "select(" in expression:
                counts["selections"] += 1
            elif "math.sqrt" in expression or re.fullmatch(r"\S+ [-+*/] \S+", expression):
                counts["flops"] += 1
            elif re.fullmatch(r"\S+ (<|>|<=|>=|==|!=) \S+", expression):
                counts["comparisons"] += 1
            elif re.search(r"math\.(atan2|acos|cos|sin)", expression):
                counts["trigonometric"] += 1
    return counts


def operations_per_pose(design) -> dict:
    """Operations per pose of the kernel of closed-form legs on ``design``
    (:func:`count_operations`)."""
    from pkmkit.batch.leg_classes import LEG_CRANK, LEG_SLIDE, closed_form_legs, leg_springs

    names = {LEG_SLIDE: "slide", LEG_CRANK: "crank"}
    kinds = closed_form_legs(design)[0]
    n_moving = leg_springs(design, K_LINK)[2]
    loops = ["pose_lanes", "tail_legs_lanes", "tail_inverse_lanes", "tail_results_lanes"]
    for kind, springs in zip(kinds, n_moving):
        name = names.get(kind, "strut")
        loops += [f"{name}_lanes"] + [f"{name}_moving_lanes"] * int(springs)
        loops += ["crank_angle_lanes"] if kind == LEG_CRANK else []
    return count_operations(loops)


def _against_closed_form(design, tasks: np.ndarray, seconds: float, quick: bool) -> dict:
    """pkmkit's batched route (K, C, conditions and status) against the numba closed form
    (K, C and the condition), rigid links, on the same 10⁵ poses (4,000 with --quick); the
    gap between their K; and a map of 10⁶ poses (10⁵) of the machine."""
    from closed_form_baseline import closed_form_inputs, closed_form_stiffness
    from machine_rates import machine_rates

    rows = np.tile(tasks, (10, 1))
    legs, scale = closed_form_inputs(design)
    closed_form_stiffness(rows[:64], legs, scale)  # compiled before timing
    ours, by_pkmkit = timed(lambda: batch_stiffness(design, rows, engine="kernel"), seconds, 3)
    theirs, (K, _, _) = timed(lambda: closed_form_stiffness(rows, legs, scale), seconds, 3)
    size = 100_000 if quick else 1_000_000
    big = rows[np.random.default_rng(5).integers(0, len(rows), size)]
    took, _ = timed(
        lambda: map_values(design, big, None, eigenvalues=False, show_progress=False),
        seconds,
        1 if quick else 3,
    )
    gap = float(np.abs(K - by_pkmkit.stiffness).max() / np.abs(by_pkmkit.stiffness).max())
    counts = operations_per_pose(design)
    rates = machine_rates(0.1 if quick else 1.0)
    gflops = counts["flops"] * len(rows) / ours / 1e9
    return {
        "poses": len(rows),
        "batched_poses_per_s": len(rows) / ours,
        "closed_form_poses_per_s": len(rows) / theirs,
        "K_gap": gap,
        "map_poses": size,
        "map_seconds": took,
        "operations_per_pose": counts,
        "gflops": gflops,
        "scalar_gflops": rates["scalar_gflops"],
        "simd_gflops": rates["simd_gflops"],
    }


def write_json(path: str | None, figures: dict) -> None:
    """Write ``figures`` to ``path`` (if any) as indented JSON."""
    if path:
        with open(path, "w", encoding="utf-8") as out:
            json.dump(figures, out, indent=1)
            out.write("\n")


ROUNDS = 3
"""Rounds over all machines (module docstring)."""


def _merged(rounds: list[dict]) -> dict:
    """One machine's figures over rounds: the best rate and the worst gap and peak of
    each figure, with every round's rate kept beside it (``..._rounds``)."""
    merged: dict = {}
    for key, value in rounds[0].items():
        values = [r[key] for r in rounds]
        if isinstance(value, dict):
            merged[key] = _merged(values)
        elif key.endswith("_per_s"):
            merged[key], merged[f"{key}_rounds"] = max(values), values
        elif key.endswith("seconds"):
            merged[key] = min(values)
        else:  # gaps and peak memory: the worst
            merged[key] = max(values)
    return merged


def all_machines(quick: bool, names: tuple[str, ...] | None = None) -> dict:
    """Every machine's figures, keyed by name: :data:`ROUNDS` rounds over all machines
    (one with ``quick``), merged by :func:`_merged`; ``names`` chooses the machines."""
    poses, single = (400, 10) if quick else (10_000, 300)
    chosen = names or FAMILY + CHAINS
    rounds = [
        {name: machine_rates(name, poses, single, quick) for name in chosen}
        for _ in range(1 if quick else ROUNDS)
    ]
    merged = {name: _merged([r[name] for r in rounds]) for name in chosen}
    for row in merged.values():  # the ratio of the best rates, and each round's
        if "closed_form" in row:
            row = row["closed_form"]
            pairs = zip(row["batched_poses_per_s_rounds"], row["closed_form_poses_per_s_rounds"])
            row["ratio"] = row["batched_poses_per_s"] / row["closed_form_poses_per_s"]
            row["ratio_rounds"] = [a / b for a, b in pairs]
            for kind in ("scalar", "simd"):  # the best rate of the kernel and of the machine
                row[f"share_of_{kind}"] = row["gflops"] / row[f"{kind}_gflops"]
    return merged


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures to this file")
    parser.add_argument("--quick", action="store_true", help="fewer poses (smoke test)")
    args = parser.parse_args()
    figures = all_machines(args.quick)
    for name, rows in figures.items():
        for label in ("rigid", "flexible"):
            row = rows[label]
            print(
                f"{name:10s} {label:8s} loop {row['loop_poses_per_s']:>10,.0f}  batched "
                f"{row['batched_poses_per_s']:>12,.0f}  Pinocchio {row['pinocchio_poses_per_s']:>9,.0f}"
                f" poses/s  (gaps {row['batched_gap']:.0e}, {row['pinocchio_gap']:.0e})"
            )
    write_json(args.json, figures)


if __name__ == "__main__":
    main()
