"""The passive leg's screw kinematics, against its URDF model and finite differences."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit import InvalidParameter, Pose
from pkmkit.kinematics import chain_forward, task_jacobian, task_values
from pkmkit.pinocchio import PinocchioPassiveLeg


def test_screw_model_equals_urdf_model(design_n):
    """Product of exponentials (numpy) and the generated URDF (Pinocchio) agree."""
    pinocchio_leg = PinocchioPassiveLeg(design_n)
    rng = np.random.default_rng(3)
    for _ in range(10):
        q = rng.uniform(-0.4, 0.4, 6)
        ours, J = chain_forward(design_n.passive_leg, q, design_n.reference_pose)
        theirs, J_pin = pinocchio_leg.forward(q)
        np.testing.assert_allclose(ours.position, theirs.position, atol=1e-14)
        np.testing.assert_allclose(ours.rotation, theirs.rotation, atol=1e-14)
        np.testing.assert_allclose(J, J_pin, atol=1e-14)


@pytest.mark.parametrize("names", [("x", "y", "z", "roll", "pitch"), ("x", "z", "roll", "pitch")])
def test_task_jacobian_matches_finite_differences(names):
    """d(task)/dt by central differences of task_values along each unit twist."""
    pose = Pose.from_xyz_rpy(0.02, -0.01, 0.7, 0.1, -0.2, 0.3)
    analytic = task_jacobian(pose, names)
    h = 1e-6
    for k in range(6):
        twist = np.zeros(6)
        twist[k] = h
        numeric = (
            task_values(pose.displaced(twist), names) - task_values(pose.displaced(-twist), names)
        ) / (2 * h)
        np.testing.assert_allclose(numeric, analytic[:, k], atol=1e-8)


def test_tool_axis_angles():
    """roll, pitch define the tool axis rpy(roll, pitch, 0) e_z, whatever the yaw."""
    pose = Pose.from_xyz_rpy(0, 0, 0.7, 0.1, -0.2, 0.9)
    axis = pose.rotation[:, 2]
    roll, pitch = task_values(pose, ("roll", "pitch"))
    np.testing.assert_allclose(
        Pose.from_xyz_rpy(0, 0, 0, roll, pitch, 0).rotation[:, 2], axis, atol=1e-15
    )
    with pytest.raises(InvalidParameter):
        task_values(pose, ("x", "yaw"))


def test_one_newton_solver_for_one_and_many_poses(design_n):
    """The batched solver gives each row what it gives that row alone, and keeps for
    every failed row the quantity and the value that show why."""
    from pkmkit import UnreachablePose
    from pkmkit.kinematics import rus_pose, solve_passive_leg

    names = design_n.task_coordinates
    reference = rus_pose(design_n)[1]
    rng = np.random.default_rng(3)
    good = reference + rng.uniform(-0.01, 0.01, (5, len(names)))
    below = reference.copy()
    below[names.index("z")] = -0.2
    lost = np.full_like(reference, np.nan)  # no Newton step can reach it
    tasks = np.vstack([good, below, lost])
    batch = solve_passive_leg(design_n, tasks)
    assert batch.reached.tolist() == [True] * 5 + [False, False]
    for row in range(5):
        alone = solve_passive_leg(design_n, tasks[row][None])
        np.testing.assert_allclose(batch.q[row], alone.q[0], atol=1e-14)
        pose, _, q = rus_pose(design_n, tasks[row])
        np.testing.assert_allclose(q, batch.q[row], atol=1e-14)
        np.testing.assert_allclose(task_values(pose, names), tasks[row], atol=1e-12)
    error = batch.error(5)
    assert isinstance(error, UnreachablePose) and error.quantity == "z" and error.value == -0.2
    error = batch.error(6)
    assert error.leg is None and error.quantity == "task residual"
    assert batch.error(0) is None
    with pytest.raises(UnreachablePose, match=r"the passive leg: z = -0\.2"):
        rus_pose(design_n, below)


@pytest.mark.parametrize("axis", [["a", 1, 2], [1, 2], [0.0, float("nan"), 1.0], "xyz"])
@pytest.mark.parametrize("joint_class", ["PassiveJoint", "ChainJoint"])
def test_joint_vectors_must_be_three_finite_numbers(joint_class, axis):
    from pkmkit import InvalidDesign, design

    role = "real" if joint_class == "PassiveJoint" else "passive"
    with pytest.raises(InvalidDesign, match=r"axis.*must be 3 finite numbers"):
        getattr(design, joint_class)(
            name="j", type="revolute", axis=axis, location=[0, 0, 0], role=role
        )
