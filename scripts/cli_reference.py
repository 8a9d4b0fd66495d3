"""Write docs/cli.md, the command-line reference, from pkmkit's argument parser.

Usage: python scripts/cli_reference.py [--out docs/cli.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pkmkit.cli.parser import cli_reference


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = Path(__file__).resolve().parents[1] / "docs" / "cli.md"
    parser.add_argument("--out", type=Path, default=default)
    args = parser.parse_args()
    args.out.write_text(cli_reference(), encoding="utf-8")
    print(args.out)


if __name__ == "__main__":
    main()
