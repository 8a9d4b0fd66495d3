"""First calls, as a new user meets them: each compiled kernel's first batch in a fresh
process with numba's cache emptied (cold: the compile) and again with the cache it left
(warm: a load from disk), and the single-pose commands' wall time in a fresh process.

Each number is the best of ``--rounds`` fresh processes (every round kept in the JSON).

Usage: python scripts/first_calls.py [--rounds 2] [--quick] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

FIRST_BATCH = (
    "import numpy as np, pkmkit; d = pkmkit.load_design({name!r}); "
    "pkmkit.batch_stiffness(d, np.tile(pkmkit.reference_task(d), (16, 1)), 1e5, engine='kernel')"
)
NEWTON_BATCH = (  # no bundled design has a Newton leg: the closed forms turned off
    "import numpy as np, pkmkit; from pkmkit.batch.chain_kernel import chain_kernel_evaluate; "
    "d = pkmkit.load_design({name!r}); "
    "chain_kernel_evaluate(d, np.tile(pkmkit.reference_task(d), (16, 1)), 1e5, 1e6, False)"
)
KERNELS = {  # kernel: a design it serves, and the first batch
    "six-leg R-U-S": ("rus6", FIRST_BATCH),
    "passive-leg R-U-S": ("rus5p", FIRST_BATCH),
    "chain, closed-form legs": ("stewart", FIRST_BATCH),
    "chain, Newton legs": ("stewart", NEWTON_BATCH),
}


def _seconds(command: list[str], cache: str) -> float:
    """Wall time of ``command`` in a fresh process whose numba cache is ``cache``."""
    environment = dict(os.environ, NUMBA_CACHE_DIR=cache)
    start = time.perf_counter()
    subprocess.run(command, check=True, env=environment, capture_output=True)
    return time.perf_counter() - start


def first_calls(rounds: int = 2, quick: bool = False) -> dict:
    """Cold and warm first batches of each kernel, and fresh single-pose commands (s)."""
    kernels = dict(list(KERNELS.items())[:1]) if quick else KERNELS
    out: dict = {"kernels": {}, "commands": {}}
    for what, (name, batch) in kernels.items():
        cold, warm = [], []
        for _ in range(rounds):
            with tempfile.TemporaryDirectory() as cache:
                command = [sys.executable, "-c", batch.format(name=name)]
                cold.append(_seconds(command, cache))
                warm.append(_seconds(command, cache))
        out["kernels"][what] = {
            "design": name,
            "cold_s": min(cold),
            "warm_s": min(warm),
            "cold_rounds_s": cold,
            "warm_rounds_s": warm,
        }
    cli = "from pkmkit.cli import main; raise SystemExit(main({argv!r}))"
    commands = {
        "import pkmkit": [sys.executable, "-c", "import pkmkit"],
        "pkmkit stiffness stewart --pose 0 0 0.7 0 0 0": [
            sys.executable,
            "-c",
            cli.format(argv=["stiffness", "stewart", "--pose", *["0", "0", "0.7", "0", "0", "0"]]),
        ],
        "pkmkit table rus5p": [sys.executable, "-c", cli.format(argv=["table", "rus5p"])],
    }
    for label, command in commands.items():
        with tempfile.TemporaryDirectory() as cache:
            times = [_seconds(command, cache) for _ in range(rounds)]
        out["commands"][label] = {"best_s": min(times), "rounds_s": times}
    if not quick:
        out["designs"] = _every_design(rounds, cli)
    return out


def _every_design(rounds: int, cli: str) -> dict:
    """``pkmkit stiffness NAME --pose <its reference pose>`` and ``pkmkit table NAME`` of
    every bundled design, each in fresh processes with an empty cache (s, best of
    ``rounds``)."""
    import pkmkit

    figures = {}
    for name in pkmkit.available_designs():
        pose = [repr(float(x)) for x in pkmkit.reference_task(pkmkit.load_design(name))]
        row = {}
        for what, argv in (
            ("stiffness_s", ["stiffness", name, "--pose", *pose]),
            ("table_s", ["table", name]),
        ):
            with tempfile.TemporaryDirectory() as cache:
                command = [sys.executable, "-c", cli.format(argv=argv)]
                row[what] = min(_seconds(command, cache) for _ in range(rounds))
        figures[name] = row
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="one kernel, one round")
    parser.add_argument("--json", help="write the figures to this file")
    args = parser.parse_args()
    figures = first_calls(1 if args.quick else args.rounds, args.quick)
    print(f"first calls, {os.cpu_count()} cores (best of fresh processes, s):")
    for what, row in figures["kernels"].items():
        print(
            f"  {what} kernel ({row['design']}): cold {row['cold_s']:.1f} s (compile), "
            f"warm {row['warm_s']:.1f} s (cached on disk)"
        )
    for label, row in figures["commands"].items():
        print(f"  {label}: {row['best_s']:.2f} s")
    for what in ("stiffness_s", "table_s"):
        if "designs" in figures:
            slowest = max(figures["designs"].items(), key=lambda item: item[1][what])
            print(
                f"  slowest pkmkit {what[:-2]} of a bundled design: {slowest[0]}, "
                f"{slowest[1][what]:.2f} s"
            )
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump(figures, handle, indent=1)


if __name__ == "__main__":
    main()
