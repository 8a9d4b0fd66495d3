"""Write the lane loops of the chain kernel (src/pkmkit/batch/lanes_generated.py) from
their formulas (pkmkit.batch.lane_source); ``--check`` only says whether the file is
current (exit 1 if not).

Usage: python scripts/generated_kernels.py [--check]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pkmkit.batch.lane_source import generated_source

TARGET = Path(__file__).parents[1] / "src" / "pkmkit" / "batch" / "lanes_generated.py"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only check the file")
    args = parser.parse_args()
    text = generated_source()
    if args.check:
        current = TARGET.exists() and TARGET.read_text(encoding="utf-8") == text
        print(f"{TARGET.name}: {'current' if current else 'out of date'}")
        return 0 if current else 1
    TARGET.write_text(text, encoding="utf-8")
    print(f"wrote {TARGET} ({len(text.splitlines())} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
