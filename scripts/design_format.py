"""Write docs/design-format.md from the design schema (pkmkit.design.schema).

Usage: python scripts/design_format.py [--out docs/design-format.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pkmkit.design.reference import format_reference


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = Path(__file__).resolve().parents[1] / "docs" / "design-format.md"
    parser.add_argument("--out", type=Path, default=default)
    args = parser.parse_args()
    args.out.write_text(format_reference() + "\n", encoding="utf-8")
    print(args.out)


if __name__ == "__main__":
    main()
