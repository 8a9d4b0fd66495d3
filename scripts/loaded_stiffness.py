"""How much a cutting load changes a machine's stiffness: rus6 (as a chain design, with a
machine-tool actuator stiffness) under a growing load at its tool.

For each load level the loaded equilibrium is solved (pkmkit.analysis.loaded) and the weakest
and stiffest translational and rotational stiffness are read from the loaded stiffness
there (pkmkit.analysis.indices), relative to the unloaded ones. Writes a PNG figure and prints
the table.

Usage: python scripts/loaded_stiffness.py [--out loaded-stiffness.png] [--levels 9]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import pkmkit
from pkmkit.analysis.indices import stiffness_indices
from pkmkit.analysis.loaded import loaded_equilibrium

K_ACT = 1.0e7  # N·m/rad: a stiff geared servo on each crank
K_LINK = 1.0e7  # N·m/rad
DIRECTION = np.array([0.3, -0.2, -1.0, 0.0, 0.0, 0.0])  # fx fy fz per kN, mostly thrust


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("loaded-stiffness.png"))
    parser.add_argument("--levels", type=int, default=9)
    parser.add_argument("--largest", type=float, default=2000.0, help="largest load (N)")
    args = parser.parse_args()
    design = pkmkit.load_design("rus6_chain").with_actuator_stiffness(K_ACT)
    direction = DIRECTION / np.linalg.norm(DIRECTION[:3])
    loads = np.linspace(0.0, args.largest, args.levels)
    rows = []
    for load in loads:
        found = loaded_equilibrium(design, None, load * direction, K_LINK)
        indices = stiffness_indices(np.linalg.inv(0.5 * (found.stiffness + found.stiffness.T)))
        rows.append((*indices.translational, *indices.rotational))
    rows = np.array(rows)
    relative = rows / rows[0]
    print(
        f"rus6 (chain design), k_act = {K_ACT:g} N·m/rad, k_link = {K_LINK:g} N·m/rad, reference pose"
    )
    print("load (N)   weakest N/m   stiffest N/m   weakest N·m/rad   stiffest N·m/rad")
    for load, row in zip(loads, rows):
        print(f"{load:8.0f}   {row[0]:11.4g}   {row[1]:12.4g}   {row[2]:15.4g}   {row[3]:16.4g}")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    labels = (
        "weakest translational",
        "stiffest translational",
        "weakest rotational",
        "stiffest rotational",
    )
    for column, label in enumerate(labels):
        ax.plot(loads, 100 * (relative[:, column] - 1), marker="o", label=label)
    ax.axhline(0.0, color="0.6", linewidth=0.8)
    ax.set_xlabel("cutting load at the platform centre (N), direction (0.3, −0.2, −1)")
    ax.set_ylabel("change of stiffness (%)")
    ax.set_title("rus6 under load: loaded stiffness against unloaded, reference pose")
    ax.legend(fontsize=8)
    fig.savefig(args.out, dpi=120)
    print(args.out)


if __name__ == "__main__":
    main()
