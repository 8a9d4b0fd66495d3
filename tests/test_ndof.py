"""The n-dof machines with a passive constraining leg (§6.3): the models of §6.3.4–6.3.5."""

from __future__ import annotations

import json

import numpy as np
import pinocchio as pin
import pytest

from helpers.machines import cli_pose_args, task_sample
from pkmkit import (
    analytic_stiffness,
    inverse_kinematics,
)
from pkmkit.analytic import jacobian_A, jacobian_B1
from pkmkit.cli import main
from pkmkit.kinematics import chain_forward, passive_jacobian, rus_pose
from pkmkit.outputs.tables import stiffness_table, table_json
from pkmkit.spatial.pose import BOOK_AXES

CONSTRAINED = {"rus5p": ["rz"], "rus4p": ["rz", "y"], "rus3p": ["rz"]}
K_LINKS = [1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10]


def _index(axes):
    return [BOOK_AXES.index(a) for a in axes]


def test_rigid_compliance_rank_and_constrained_directions(design_n):
    C = analytic_stiffness(design_n).compliance
    scale = np.abs(C).max()
    singular = np.linalg.svd(C, compute_uv=False)
    assert np.sum(singular > 1e-12 * singular[0]) == design_n.dof
    for i in _index(CONSTRAINED[design_n.name]):
        assert np.abs(C[i]).max() <= 1e-15 * scale
    free = [i for i in range(6) if i not in _index(CONSTRAINED[design_n.name])]
    assert np.all(np.diag(C)[free] > 1e-6 * scale)


def test_constrained_entries_fall_as_one_over_k_link(design_n):
    """C(k)[i, i] · k is the same for every k: the virtual joints alone give way there."""
    for i in _index(CONSTRAINED[design_n.name]):
        scaled = [analytic_stiffness(design_n, None, k).compliance[i, i] * k for k in K_LINKS]
        np.testing.assert_allclose(scaled, scaled[0], rtol=1e-6)


def test_flexible_converges_to_rigid(design_n):
    rigid = analytic_stiffness(design_n).compliance
    gaps = [
        np.abs(analytic_stiffness(design_n, None, k).compliance - rigid).max() / np.abs(rigid).max()
        for k in (1e4, 1e6, 1e8, 1e10, 1e15)
    ]
    for k in range(3):
        assert gaps[k + 1] / gaps[k] == pytest.approx(1e-2, rel=0.05)
    assert gaps[4] / gaps[3] == pytest.approx(1e-5, rel=0.05)


@pytest.mark.parametrize("k_link", [1e3, 1e5, 1e8])
def test_6_97_and_its_closed_form_inverse(design_n, task_offsets, k_link):
    """K of (6.97) and the closed-form compliance are computed apart: K C = I."""
    result = analytic_stiffness(design_n, task_sample(design_n, task_offsets), k_link)
    K, C = result.stiffness, result.compliance
    np.testing.assert_array_equal(K, K.T)
    assert np.linalg.eigvalsh(K).min() > 0
    np.testing.assert_allclose(K @ C, np.eye(6), atol=1e-8)


def test_rigid_compliance_is_positive_semidefinite(design_n, task_offsets):
    C = analytic_stiffness(design_n, task_sample(design_n, task_offsets)).compliance
    np.testing.assert_array_equal(C, C.T)
    assert np.linalg.eigvalsh(C).min() > -1e-15 * np.abs(C).max()


def _twist(before, after, h):
    """Central-difference twist [ω; ṗ] between two poses 2h apart."""
    rotation = pin.log3(after.rotation @ before.rotation.T)
    return np.concatenate([rotation, after.position - before.position]) / (2 * h)


def test_J_n1_matches_finite_differences_of_the_passive_leg(design_n, task_offsets):
    """Columns of J_{n+1} (6.48) are the platform twists of the real joints.

    h = 1e-6: truncation ~h² and rounding ~1e-16/h, so 1e-8 is safe."""
    _, _, q = rus_pose(design_n, task_sample(design_n, task_offsets))
    J = passive_jacobian(design_n, q)
    h = 1e-6
    for k in range(6):
        step = np.zeros(6)
        step[k] = h
        before = chain_forward(design_n.passive_leg, q - step, design_n.reference_pose)[0]
        after = chain_forward(design_n.passive_leg, q + step, design_n.reference_pose)[0]
        np.testing.assert_allclose(_twist(before, after, h), J[:, k], atol=1e-8)


def test_actuated_rates_match_finite_differences_of_the_ik(design_n, task_offsets):
    """θ̇ = B⁻¹ A J_{n+1} θ̇_{n+1}: each passive-leg rate, through both IKs."""
    task = task_sample(design_n, task_offsets)
    pose, _, q = rus_pose(design_n, task)
    kin = inverse_kinematics(design_n, pose)
    real = design_n.passive_leg.real
    rates = np.linalg.solve(
        jacobian_B1(kin), jacobian_A(kin) @ passive_jacobian(design_n, q)[:, real]
    )
    h = 1e-6
    for column, k in enumerate(real):
        step = np.zeros(6)
        step[k] = h
        angles = []
        for sign in (1, -1):
            moved = chain_forward(design_n.passive_leg, q + sign * step, design_n.reference_pose)[0]
            moved_q = rus_pose(design_n, moved)[2]
            np.testing.assert_allclose(moved_q, q + sign * step, atol=1e-10)
            angles.append(inverse_kinematics(design_n, moved).theta1)
        np.testing.assert_allclose((angles[0] - angles[1]) / (2 * h), rates[:, column], atol=1e-8)


def test_passive_ik_round_trip(design_n, task_offsets):
    task = task_sample(design_n, task_offsets)
    pose, solved_task, q = rus_pose(design_n, task)
    np.testing.assert_allclose(solved_task, task, atol=1e-14)
    if "y" not in design_n.task_coordinates:
        assert abs(pose.position[1]) < 1e-14  # rus4p stays in the xz-plane
    again = rus_pose(design_n, pose)
    np.testing.assert_allclose(again[2], q, atol=1e-10)


def test_table_layout(design_n, capsys):
    table = stiffness_table(design_n)
    assert table.quantity == "compliance" and table.axes == BOOK_AXES
    for i in _index(CONSTRAINED[design_n.name]):
        assert table.diagonals[-1, i] == 0.0
        np.testing.assert_allclose(
            table.diagonals[:-1, i] * K_LINKS, table.diagonals[0, i] * 1e3, rtol=1e-6
        )
    assert main(["table", design_n.name]) == 0
    out = capsys.readouterr().out
    header = out.splitlines()[1].split()
    assert header[3:5] == ["κθx", "(rad/(N·m))"] and "κz" in header and "(m/N)" in header
    assert main(["table", design_n.name, "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document == json.loads(json.dumps(table_json(table)))
    assert document["quantity"] == "compliance" and document["axes"] == list(BOOK_AXES)


def test_cli_rigid_stiffness_is_null(design_n, capsys):
    task = task_sample(design_n, {"x": 0.01, "z": 0.01, "roll": 2.0, "pitch": -1.0})
    status = main(["stiffness", design_n.name, "--pose", *cli_pose_args(design_n, task), "--json"])
    document = json.loads(capsys.readouterr().out)
    assert status == 0 and document["stiffness"] is None
    assert len(document["pose"]) == design_n.dof
