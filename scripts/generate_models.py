"""Regenerate the committed URDF models and sidecars of every bundled design.

The R-U-S models were checked outside the project (Gepetto's closed-loop Jacobian on
these files); regenerating them may change last digits (1e-16), which the drift test
tolerates.

Usage: python scripts/generate_models.py [--out models]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pkmkit
from pkmkit.urdf import write_models


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="models")
    args = parser.parse_args()
    for name in pkmkit.available_designs():
        design = pkmkit.load_design(name)
        if isinstance(design, pkmkit.design.ArmDesign):
            continue  # example-robot-data's own files
        for path in write_models(design, Path(args.out) / design.name, force=True):
            print(path)


if __name__ == "__main__":
    main()
