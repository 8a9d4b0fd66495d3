"""Write docs/study-format.md, the reference of design-study files, from their schema
(pkmkit.study.schema).

Usage: python scripts/study_format.py [--out docs/study-format.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pkmkit.study.schema import format_study_reference


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = Path(__file__).resolve().parents[1] / "docs" / "study-format.md"
    parser.add_argument("--out", type=Path, default=default)
    args = parser.parse_args()
    args.out.write_text(format_study_reference(), encoding="utf-8")
    print(args.out)


if __name__ == "__main__":
    main()
