"""Cross-check the three routes (book formulas, leg frame Jacobians, constraints).

Usage: python scripts/compare_routes.py [--machine rus6] [--poses 20] [--k-link 1e5]
"""

from __future__ import annotations

import argparse

import numpy as np

import pkmkit
from pkmkit.analytic import closed_loop_jacobian, jacobian_A, jacobian_B1
from pkmkit.kinematics import passive_jacobian, rus_pose
from pkmkit.pinocchio import ConstraintMachine, PinocchioMachine


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--machine", default="rus6")
    parser.add_argument("--poses", type=int, default=20)
    parser.add_argument("--k-link", type=float, default=1e5)
    args = parser.parse_args()
    design = pkmkit.load_design(args.machine)
    legs, closures = PinocchioMachine(design), ConstraintMachine(design)
    reference = rus_pose(design)[1]
    rng = np.random.default_rng(0)
    worst = {"stiffness": 0.0, "jacobian": 0.0}
    done = 0
    while done < args.poses:
        task = reference + rng.uniform(-0.02, 0.02, reference.size)
        try:
            book = pkmkit.analytic_stiffness(design, task, args.k_link)
        except pkmkit.PkmError:
            continue
        ours = legs.stiffness(task, args.k_link)
        gap = np.linalg.norm(ours.stiffness - book.stiffness) / np.linalg.norm(book.stiffness)
        worst["stiffness"] = max(worst["stiffness"], gap)
        pose, _, q = rus_pose(design, task)
        kin = pkmkit.inverse_kinematics(design, pose)
        A, B = jacobian_A(kin), jacobian_B1(kin)
        if q is None:
            expected = np.linalg.inv(np.linalg.solve(B, A))
        else:
            expected = closed_loop_jacobian(
                A, B, passive_jacobian(design, q)[:, design.passive_leg.real], 1e6
            )
        J_c = closures.closed_loop_jacobian(task, legs)
        worst["jacobian"] = max(
            worst["jacobian"], np.abs(J_c - expected).max() / np.abs(expected).max()
        )
        done += 1
    print(f"{design.name}, {done} poses, k_link = {args.k_link:g} N·m/rad")
    print(f"  VJM stiffness vs book formulas:     worst relative gap {worst['stiffness']:.2e}")
    print(f"  constraint Jacobian vs book (B⁻¹A): worst relative gap {worst['jacobian']:.2e}")


if __name__ == "__main__":
    main()
