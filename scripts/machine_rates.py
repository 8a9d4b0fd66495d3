"""This machine's arithmetic rates, measured rather than taken from its clock: scalar
fused multiply-adds (twelve independent chains a thread, numba's vectorisers off, in a
fresh process) and the same across SIMD lanes (64 lanes a thread, vectorised), on
numba's threads. A kernel's share of them says how far it is from the machine's limit.

Usage: python scripts/machine_rates.py [--seconds 1]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

STEPS = 2_000_000


def _kernels():
    import numba
    import numpy as np

    @numba.njit(parallel=True, fastmath={"contract"})
    def chains(steps, threads, a, b, out):  # pragma: no cover - compiled by numba
        for t in numba.prange(threads):
            x0, x1, x2, x3 = 1.0 + t, 1.1 + t, 1.2 + t, 1.3 + t
            x4, x5, x6, x7 = 1.4 + t, 1.5 + t, 1.6 + t, 1.7 + t
            x8, x9, x10, x11 = 1.8 + t, 1.9 + t, 2.0 + t, 2.1 + t
            for _ in range(steps):
                x0, x1, x2, x3 = x0 * a + b, x1 * a + b, x2 * a + b, x3 * a + b
                x4, x5, x6, x7 = x4 * a + b, x5 * a + b, x6 * a + b, x7 * a + b
                x8, x9, x10, x11 = x8 * a + b, x9 * a + b, x10 * a + b, x11 * a + b
            out[t] = x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7 + x8 + x9 + x10 + x11

    @numba.njit(parallel=True, fastmath={"contract"})
    def lanes(steps, threads, a, b, out):  # pragma: no cover - compiled by numba
        for t in numba.prange(threads):
            x = np.arange(64.0) * 1e-3 + t
            for _ in range(steps // 64 * 12):
                for i in range(64):
                    x[i] = x[i] * a + b
            out[t] = x.sum()

    return numba, np, chains, lanes


def _rate(kind: str, seconds: float) -> float:
    """GFlop/s of the ``kind`` kernel (``scalar`` or ``simd``): best of runs."""
    numba, np, chains, lanes = _kernels()
    function, flops_per_step = (chains, 24) if kind == "scalar" else (lanes, 2 * 64 * 12 // 64)
    threads = numba.get_num_threads()
    out = np.empty(threads)
    function(10, threads, 0.999999, 1e-7, out)  # compile
    best, end = np.inf, time.perf_counter() + seconds
    while time.perf_counter() < end or best == np.inf:
        start = time.perf_counter()
        function(STEPS, threads, 0.999999, 1e-7, out)
        best = min(best, time.perf_counter() - start)
    return threads * STEPS * flops_per_step / best / 1e9


def machine_rates(seconds: float = 1.0) -> dict:
    """The scalar (vectorisers off, a fresh process) and SIMD rates (GFlop/s) on
    numba's threads, and that thread count."""
    scalar_env = dict(os.environ, NUMBA_SLP_VECTORIZE="0", NUMBA_LOOP_VECTORIZE="0")
    command = [sys.executable, __file__, "--kind", "scalar", "--seconds", str(seconds)]
    scalar = json.loads(
        subprocess.run(command, check=True, env=scalar_env, capture_output=True, text=True).stdout
    )["gflops"]
    import numba

    return {
        "threads": numba.get_num_threads(),
        "scalar_gflops": scalar,
        "simd_gflops": _rate("simd", seconds),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--kind", choices=["scalar", "simd"], help="one rate, as JSON")
    args = parser.parse_args()
    if args.kind:
        print(json.dumps({"gflops": _rate(args.kind, args.seconds)}))
        return
    rates = machine_rates(args.seconds)
    print(
        f"{rates['threads']} threads: scalar FMA chains {rates['scalar_gflops']:.1f} GFlop/s, "
        f"SIMD lanes {rates['simd_gflops']:.1f} GFlop/s"
    )


if __name__ == "__main__":
    main()
