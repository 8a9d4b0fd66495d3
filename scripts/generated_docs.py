"""Write the documentation pages that are generated from the code: the design-file
format (pkmkit.design.schema), the study-file format (pkmkit.study.schema) and the
command-line reference (pkmkit.cli.parser). Tests fail when the pages in docs/ differ.

Usage: python scripts/generated_docs.py [--out docs]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pkmkit.cli.parser import cli_reference
from pkmkit.design.reference import format_reference
from pkmkit.study.schema import format_study_reference

PAGES = {
    "design-format.md": lambda: format_reference() + "\n",
    "study-format.md": format_study_reference,
    "cli.md": cli_reference,
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "docs")
    args = parser.parse_args()
    for name, text in PAGES.items():
        (args.out / name).write_text(text(), encoding="utf-8")
        print(args.out / name)


if __name__ == "__main__":
    main()
