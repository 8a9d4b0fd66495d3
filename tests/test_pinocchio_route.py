"""The Pinocchio route against the book's analytic model."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from helpers.machines import MACHINES, cli_pose_args, random_reachable_tasks, task_sample
from pkmkit import (
    Pose,
    SingularConfiguration,
    UnreachablePose,
    analytic_stiffness,
    inverse_kinematics,
)
from pkmkit.analytic import jacobian_A, jacobian_B1, jacobian_B2
from pkmkit.cli import main
from pkmkit.pinocchio import CLOSURE_TOLERANCE, PinocchioMachine, pinocchio_stiffness
from pkmkit.urdf import leg_joint_names


@pytest.fixture(scope="module")
def machines():
    from pkmkit import load_design

    return {name: PinocchioMachine(load_design(name)) for name in MACHINES}


@pytest.fixture
def machine(machines, design6):
    return machines[design6.name]


@pytest.fixture
def any_machine(machines, design):
    return machines[design.name]


def _tasks(design, offsets):
    return [task_sample(design, offsets), *random_reachable_tasks(design, 2, seed=len(offsets))]


def _rel(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


def test_A_B_B2_equal_analytic(any_machine, design, task_offsets):
    """Rounding level agreement; 1e-10 leaves room for the conditioning of the solves."""
    from pkmkit.kinematics import rus_pose

    for task in _tasks(design, task_offsets):
        p = rus_pose(design, task)[0]
        kin = inverse_kinematics(design, p)
        A, B1, B2 = any_machine.jacobians(any_machine.platform(task)[0])
        assert _rel(A, jacobian_A(kin)) < 1e-10
        assert _rel(B1, jacobian_B1(kin)) < 1e-10
        assert _rel(B2, jacobian_B2(kin)) < 1e-10


def test_legs_close_and_match_analytic_angles(machine, design6, pose):
    theta = inverse_kinematics(design6, pose).theta1
    for leg, solution, t in zip(machine.legs, machine.solve(pose), theta):
        assert solution.residual <= CLOSURE_TOLERANCE
        assert solution.q[leg.actuated[0]] == pytest.approx(t, abs=1e-12)
        assert not solution.q[leg.virtual].any()
        # The in-plane virtual joint is coaxial with the actuator: same work.
        assert solution.wrench @ solution.jacobian[:, leg.virtual[0]] == pytest.approx(
            solution.b1, rel=1e-12
        )


@pytest.mark.parametrize("k_link", [None, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8])
def test_virtual_joint_stiffness_equals_book(any_machine, design, task_offsets, k_link):
    """VJM over the legs (and the passive leg) = the book's model, to 1e-9 relative:
    (6.12)/(6.23) for rus6, (6.78) compliance and (6.97) stiffness with a passive leg."""
    for task in _tasks(design, task_offsets):
        ours = any_machine.stiffness(task, k_link)
        book = analytic_stiffness(design, task, k_link)
        assert ours.pose.position == pytest.approx(book.pose.position, abs=1e-13)
        pairs = [(ours.compliance, book.compliance)]
        if book.stiffness is not None:
            pairs.append((ours.stiffness, book.stiffness))
        else:
            assert ours.stiffness is None
        for a, b in pairs:
            assert np.linalg.norm(a - b) / np.linalg.norm(b) < 1e-9


@pytest.mark.parametrize("k_link", [None, 1e4])
def test_leg_stiffness_rank_one_and_annihilates_passive_twists(machine, design6, pose, k_link):
    for leg, K, solution in zip(
        machine.legs, machine.leg_stiffnesses(pose, k_link), machine.solve(pose)
    ):
        singular = np.linalg.svd(K, compute_uv=False)
        assert singular[1] < 1e-12 * singular[0]
        passive = solution.jacobian[:, leg.passive]
        assert np.abs(K @ passive).max() < 1e-12 * singular[0] * np.abs(passive).max()


def test_chain_that_cannot_close_names_leg(machine):
    leg = machine.legs[2]
    far = pin.SE3(np.eye(3), np.array([0.0, 0.0, 2.0]))
    with pytest.raises(UnreachablePose) as info:
        machine.close_leg(leg, far, np.zeros(leg.model.nq))
    assert info.value.leg == leg.number and "closure residual" in str(info.value)


def _hooke_lock_angle(leg) -> float:
    """Angle of the second Hooke revolute that turns link 2 onto the first Hooke axis."""
    joint = leg.model.getJointId(f"leg{leg.number}_passive_hooke2")
    first_axis = leg.model.jointPlacements[joint].rotation.T @ np.array([0.0, 0.0, 1.0])
    return float(np.arctan2(-first_axis[2], first_axis[0]))


@pytest.mark.parametrize("joint", ["passive_sph2", "passive_hooke2"])
def test_passive_singularity_is_refused(machine, design6, joint):
    """At gimbal lock of the spherical joint, or with link 2 along the first Hooke axis,
    the passive columns lose rank: the leg is refused rather than given a wrong wrench."""
    leg = machine.legs[0]
    q = np.zeros(leg.model.nq)
    q[leg.actuated[0]] = inverse_kinematics(design6, design6.reference_pose).theta1[0]
    angle = np.pi / 2 if joint == "passive_sph2" else _hooke_lock_angle(leg)
    q[leg.model.joints[leg.model.getJointId(f"leg1_{joint}")].idx_q] = angle
    pin.framesForwardKinematics(leg.model, leg.data, q)
    placement = leg.data.oMf[leg.frame_id]
    pose = Pose(placement.translation.copy(), placement.rotation.copy())
    with pytest.raises(SingularConfiguration) as info:
        machine.solve_leg(leg, pose, q[leg.actuated[0]], seed=q)
    assert info.value.leg == 1 and "passive" in str(info.value)


def test_roles_follow_names(machine):
    for leg in machine.legs:
        names = leg_joint_names(leg.number)
        model = leg.model
        for role in ("actuated", "virtual", "passive"):
            indices = [model.joints[model.getJointId(n)].idx_v for n in names[role]]
            assert getattr(leg, role) == indices


@pytest.mark.parametrize("k_link", [None, 1e5])
def test_function_and_cli_use_the_pinocchio_route(design, capsys, k_link):
    import json

    result = pinocchio_stiffness(design, None, k_link)
    assert result.method == "pinocchio"
    argv = ["stiffness", design.name, "--pose", *cli_pose_args(design, result.task)]
    argv += ["--method", "pinocchio", "--json"]
    if k_link is not None:
        argv += ["--k-link", str(k_link)]
    status = main(argv)
    document = json.loads(capsys.readouterr().out)
    assert status == 0 and document["method"] == "pinocchio"
    assert document["pose"] == pytest.approx(result.task.tolist(), abs=1e-12)
    C = np.array(document["compliance"])
    assert _rel(C, result.compliance_in(document["axes"])) < 1e-12
    if result.stiffness is None:
        assert document["stiffness"] is None
    else:
        assert _rel(np.array(document["stiffness"]), result.stiffness_in(document["axes"])) < 1e-12


def test_from_committed_folder_equals_generated(design, any_machine):
    from pathlib import Path

    folder = Path(__file__).resolve().parents[1] / "models" / design.name
    loaded = PinocchioMachine.from_folder(design, folder).stiffness(None, 1e4).stiffness
    assert _rel(loaded, any_machine.stiffness(None, 1e4).stiffness) < 1e-12
