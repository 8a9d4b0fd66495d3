"""The constraint route on the assembled machine: a third check of J = B⁻¹A."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from helpers.machines import random_reachable_poses, random_reachable_tasks, task_sample
from pkmkit import inverse_kinematics
from pkmkit.analytic import velocity_jacobian
from pkmkit.pinocchio import CLOSURE_TOLERANCE, ConstraintMachine, PinocchioMachine

REPO_MODELS = Path(__file__).resolve().parents[1] / "models"


@pytest.fixture
def machine(design6):
    return ConstraintMachine.from_folder(design6, REPO_MODELS / design6.name)


def test_constraint_jacobian_of_n_dof_machines(design_n, task_offsets):
    """J_c = J_{n+1} (A J_{n+1})⁻¹ B of the analytic model, from the constraints alone."""
    from pkmkit.analytic import closed_loop_jacobian, jacobian_A, jacobian_B1
    from pkmkit.kinematics import passive_jacobian, rus_pose

    machine = ConstraintMachine.from_folder(design_n, REPO_MODELS / design_n.name)
    legs = PinocchioMachine(design_n)
    for task in [task_sample(design_n, task_offsets), *random_reachable_tasks(design_n, 2, 5)]:
        J_c = machine.closed_loop_jacobian(task, legs)
        pose, _, q = rus_pose(design_n, task)
        kin = inverse_kinematics(design_n, pose)
        J_real = passive_jacobian(design_n, q)[:, design_n.passive_leg.real]
        expected = closed_loop_jacobian(jacobian_A(kin), jacobian_B1(kin), J_real, 1e6)
        assert J_c.shape == (6, design_n.dof)
        assert np.abs(J_c - expected).max() < 1e-10 * np.abs(expected).max()


def test_constraint_jacobian_inverts_B_inverse_A(machine, design6, pose):
    legs = PinocchioMachine(design6)
    for p in [pose, *random_reachable_poses(design6, 3, seed=11)]:
        J_c = machine.closed_loop_jacobian(p, legs)
        J = velocity_jacobian(inverse_kinematics(design6, p))
        np.testing.assert_allclose(J @ J_c, np.eye(6), rtol=0, atol=1e-10)
        assert np.abs(np.linalg.inv(J_c) - J).max() < 1e-10 * np.abs(J).max()


def test_assembled_configuration_closes(machine, design6, pose):
    legs = PinocchioMachine(design6)
    solutions = dict(zip((g.number for g in legs.legs), legs.solve(pose)))
    q = machine.configuration(solutions, legs)
    assert machine.residual(q) <= CLOSURE_TOLERANCE
    # Moving one actuated joint alone opens the loops.
    q[machine.model.joints[machine.model.getJointId("leg2_actuated")].idx_q] += 1e-3
    assert machine.residual(q) > 1e-5


def test_sizes(machine, design6):
    assert len(machine.actuated) == design6.n_legs
    assert len(machine.constraints) == design6.n_legs - 1
    assert all(c.residualSize() == 3 for c in machine.constraints)
