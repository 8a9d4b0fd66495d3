"""Write the performance page's tables from a benchmark's JSON (scripts/benchmark.py
--json), so that the page and the measurement cannot disagree.

Usage: python scripts/performance_table.py [--json docs/benchmark.json] [--page docs/performance.md]
Without --page it prints the tables.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BEGIN, END = "<!-- performance-table -->", "<!-- /performance-table -->"


def _n(value: float) -> str:
    return f"{value:,.0f}"


def tables(figures: dict) -> str:
    """The Markdown tables of ``figures`` (the benchmark's JSON)."""
    info = figures.get("platform", {})
    lines = [
        f"Measured in one run ({info.get('date', '?')}) on {info.get('machine', '?')} with "
        f"{info.get('cores', '?')} cores (Python {info.get('python', '?')}, NumPy "
        f"{info.get('numpy', '?')}, numba {info.get('numba', '?')}, pin {info.get('pin', '?')}); "
        f"k_link = 10⁵ N·m/rad for flexible links. Poses per second:",
        "",
        "| machine | links | per-pose loop | batched | batched / loop | Pinocchio | worst gap |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for name, rows in figures["machines"].items():
        for label in ("rigid", "flexible"):
            row = rows[label]
            gap = max(row["batched_gap"], row["pinocchio_gap"])
            mark = "*" if "date" in rows else ""
            lines.append(
                f"| {name}{mark} | {label} | {_n(row['loop_poses_per_s'])} | "
                f"{_n(row['batched_poses_per_s'])} | "
                f"{row['batched_poses_per_s'] / row['loop_poses_per_s']:,.0f} | "
                f"{_n(row['pinocchio_poses_per_s'])} | {gap:.0e} |"
            )
    again = [f"{n} ({r['date']})" for n, r in figures["machines"].items() if "date" in r]
    if again:
        lines += [
            "",
            "\\* Measured again, after a change to its kernel, in a later run of "
            f"`scripts/benchmark_machines.py` (three rounds): {', '.join(again)}.",
        ]
    lines += [
        "",
        "Maps streamed in chunks (`map_values`, flexible links): seconds and peak memory "
        "allocated, by size:",
        "",
        "| machine | 10⁴ poses | 10⁵ poses | 10⁶ poses | 10⁶ / 10⁴ throughput |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, rows in figures["machines"].items():
        sizes = rows.get("map")
        if not sizes:
            continue
        cells = [
            f"{sizes[s]['seconds']:.3g} s, {sizes[s]['peak_mb']:.0f} MB" if s in sizes else "—"
            for s in ("10000", "100000", "1000000")
        ]
        ratio = (
            f"{sizes['1000000']['poses_per_s'] / sizes['10000']['poses_per_s']:.2f}"
            if "1000000" in sizes
            else "—"
        )
        lines.append(f"| {name} | {' | '.join(cells)} | {ratio} |")
    closed = {n: r["closed_form"] for n, r in figures["machines"].items() if "closed_form" in r}
    if closed:
        lines += [
            "",
            "Against the numba closed form a user would write (`scripts/closed_form_baseline.py`"
            ": K, C and the condition, blocks of poses in `prange` with their scratch allocated "
            "once, 6×6 inverses by Gauss–Jordan written out), rigid links, on the same poses in "
            "one process, 2 threads; pkmkit's batched route also gives the transmission "
            "condition and the status of every pose, and checks each leg's closing joints:",
            "",
            "| machine | measured | poses | pkmkit (poses/s) | closed form (poses/s) | ratio | "
            "K gap | map of 10⁶ poses |",
            "|---|---|---:|---:|---:|---:|---:|---:|",
            *(
                f"| {name} | {figures['machines'][name].get('date', info.get('date', '?'))} | "
                f"{row['poses']:,} | "
                f"{_n(row['batched_poses_per_s'])} | {_n(row['closed_form_poses_per_s'])} | "
                f"{row['ratio']:.2f} | {row['K_gap']:.0e} | {row['map_seconds']:.2f} s |"
                for name, row in closed.items()
            ),
        ]
        counted = {n: r for n, r in closed.items() if "operations_per_pose" in r}
        if counted:
            lines += [
                "",
                "Operations a pose of the kernel of closed-form legs, counted in its generated "
                "loops (no fused multiply-adds), and its share of this machine's rates measured "
                "in the same run (`scripts/machine_rates.py`, which counts an FMA as two flops; "
                "the best rate of each over the rounds):",
                "",
                "| machine | flops | selections | comparisons | GFlop/s | of scalar FMA rate "
                "| of SIMD FMA rate |",
                "|---|---:|---:|---:|---:|---:|---:|",
                *(
                    f"| {name} | {r['operations_per_pose']['flops']:,} | "
                    f"{r['operations_per_pose']['selections']:,} | "
                    f"{r['operations_per_pose']['comparisons']:,} | {r['gflops']:.1f} | "
                    f"{100 * r['share_of_scalar']:.0f} % | {100 * r['share_of_simd']:.0f} % |"
                    for name, r in counted.items()
                ),
            ]
    profile = figures.get("rus6_profile")
    if profile and "share_of_scalar" in profile:
        lines += [
            "",
            f"The rus6 kernel (`scripts/profile_kernel.py`, {profile['poses']:,} poses on "
            f"{profile['threads']} threads): {profile['flops_per_pose']:,} flops a pose, "
            f"{_n(profile['poses_per_s'])} poses/s = {profile['gflops']:.1f} GFlop/s, writing "
            f"{profile['write_gb_per_s']:.1f} GB/s (K and C); by part, counted in its "
            "generated loops: "
            + "; ".join(f"{part} {n:,}" for part, n in profile.get("flops_by_part", {}).items())
            + ". This machine, measured on the same "
            f"threads (`scripts/machine_rates.py`): twelve independent scalar FMA chains "
            f"{profile['scalar_gflops']:.1f} GFlop/s, the same across SIMD lanes "
            f"{profile['simd_gflops']:.1f} GFlop/s; the kernel reaches "
            f"{100 * profile['share_of_scalar']:.0f} % of the first and "
            f"{100 * profile['share_of_simd']:.0f} % of the second.",
        ]
    calls = figures.get("first_calls")
    if calls:
        lines += [
            "",
            "First calls in a fresh process (`scripts/first_calls.py`, best of fresh "
            "processes): each kernel's first batch with numba's cache emptied (the compile) "
            "and with the cache it left, and commands a user types first:",
            "",
            "| kernel (design) | cold | warm |",
            "|---|---:|---:|",
            *(
                f"| {what} ({row['design']}) | {row['cold_s']:.1f} s | {row['warm_s']:.1f} s |"
                for what, row in calls["kernels"].items()
            ),
            "",
            *(f"- `{label}`: {row['best_s']:.2f} s" for label, row in calls["commands"].items()),
        ]
        designs = calls.get("designs")
        if designs:
            for what, command in (
                ("stiffness_s", "stiffness NAME --pose …"),
                ("table_s", "table NAME"),
            ):
                name, row = max(designs.items(), key=lambda item: item[1][what])
                lines.append(
                    f"- `pkmkit {command}` for each of the {len(designs)} bundled designs: at "
                    f"most {row[what]:.2f} s ({name})"
                )
    study = figures.get("study")
    if study:
        lines += [
            "",
            f"Design study `{study['name']}` ({study['designs']} designs × "
            f"{study['poses_per_design']} poses, wall time with the local cluster's start): "
            f"{_n(study['design_poses_per_s_1_worker'])} design-poses/s with 1 worker, "
            f"{_n(study['design_poses_per_s_2_workers'])} with 2.",
        ]
    return "\n".join(lines) + "\n"


def replaced(page: str, figures: dict) -> str:
    """``page`` with its performance block replaced by :func:`tables`."""
    head, rest = page.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{tables(figures)}{END}{tail}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=ROOT / "docs" / "benchmark.json")
    parser.add_argument("--page", type=Path, help="rewrite this page's block in place")
    args = parser.parse_args()
    figures = json.loads(args.json.read_text(encoding="utf-8"))
    if args.page is None:
        print(tables(figures))
        return
    args.page.write_text(replaced(args.page.read_text(encoding="utf-8"), figures), encoding="utf-8")
    print(args.page)


if __name__ == "__main__":
    main()
