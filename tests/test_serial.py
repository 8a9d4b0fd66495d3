"""Serial arms of example-robot-data through pkmkit: loading, IK, and the end-effector
stiffness against (J K_θ⁻¹ Jᵀ)⁻¹ from Pinocchio's frame Jacobian."""

from __future__ import annotations

import importlib.metadata
import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from helpers.machines import STIFFNESS_JSON_KEYS
from pkmkit import Pose, load_design
from pkmkit.cli import main
from pkmkit.design.arm import ARMS, ArmDesign
from pkmkit.pinocchio import SerialArm
from pkmkit.registry import stiffness
from pkmkit.spatial.pose import CARTESIAN_AXES, reorder


def _reference_stiffness(name: str, q: np.ndarray, k: float) -> np.ndarray:
    """(J K_θ⁻¹ Jᵀ)⁻¹ in Pinocchio's order [v; ω], straight from the URDF (fingers of
    the panda locked at 0), x y z rx ry rz."""
    share = importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share")
    urdf = Path(str(share)) / "example-robot-data" / "robots" / ARMS[name][0]
    model = pin.buildModelFromUrdf(str(urdf))
    locked = [model.getJointId(n) for n in ARMS[name][2]]
    if locked:
        model = pin.buildReducedModel(model, locked, pin.neutral(model))
    data = model.createData()
    frame = model.getFrameId(ARMS[name][1])
    J = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)
    return np.linalg.inv(J @ J.T / k)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_arm_stiffness_equals_the_serial_formula(name):
    design = load_design(name)
    assert isinstance(design, ArmDesign)
    arm = SerialArm(design)
    rng = np.random.default_rng(4)
    for _ in range(3):
        q = arm.ready + rng.uniform(-0.3, 0.3, arm.model.nq)
        result = arm.stiffness(None, None, joints=q)
        expected = _reference_stiffness(name, q, design.k_act)
        ours = result.stiffness_in(CARTESIAN_AXES)
        assert np.linalg.norm(ours - expected) / np.linalg.norm(expected) < 1e-10
        np.testing.assert_allclose(result.compliance @ result.stiffness, np.eye(6), atol=1e-9)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_ik_reaches_the_pose_from_the_neutral_configuration(name):
    arm = SerialArm(load_design(name))
    target = arm.forward(arm.ready + 0.2)
    q = arm.inverse_kinematics(target)
    reached = arm.forward(q)
    np.testing.assert_allclose(reached.position, target.position, atol=1e-11)
    np.testing.assert_allclose(reached.rotation, target.rotation, atol=1e-11)
    by_route = stiffness(load_design(name), target)
    by_joints = arm.stiffness(None, None, joints=q)
    np.testing.assert_allclose(by_route.stiffness, by_joints.stiffness, rtol=1e-9)


def test_stiffness_cli_on_ur5(capsys):
    """`pkmkit stiffness ur5 --pose` and `--joints` agree, with the JSON schema of the
    other machines."""
    assert (
        main(["stiffness", "ur5", "--joints", "10", "-80", "70", "-80", "-90", "20", "--json"]) == 0
    )
    by_joints = json.loads(capsys.readouterr().out)
    pose = [*by_joints["pose"][:3], *np.degrees(by_joints["pose"][3:])]
    assert main(["stiffness", "ur5", "--pose", *map(str, pose), "--json"]) == 0
    by_pose = json.loads(capsys.readouterr().out)
    assert set(by_pose) == STIFFNESS_JSON_KEYS
    a, b = np.array(by_pose["stiffness"]), np.array(by_joints["stiffness"])
    assert np.linalg.norm(a - b) / np.linalg.norm(b) < 1e-9
    K = reorder(np.array(by_pose["stiffness"]), CARTESIAN_AXES, CARTESIAN_AXES)
    assert np.all(np.linalg.eigvalsh(K) > 0)


def test_arms_report_and_refusals(tmp_path, capsys):
    assert main(["table", "panda", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mechanism"] == "panda"
    assert main(["stiffness", "ur5", "--pose", "5", "0", "0", "0", "0", "0"]) == 2
    assert "ur5" in capsys.readouterr().err
    assert main(["stiffness", "rus6", "--joints", "0", "0"]) == 2
    assert "joint values are for serial arms" in capsys.readouterr().err
    # A route other than Pinocchio's, or a models folder, is refused with --joints too.
    joints = ["--joints", "10", "-80", "70", "-80", "-90", "20"]
    assert main(["stiffness", "ur5", *joints, "--method", "analytic"]) == 2
    assert "serial arms run on the pinocchio route" in capsys.readouterr().err
    assert main(["stiffness", "ur5", *joints, "--models", str(tmp_path)]) == 2
    assert "--models" in capsys.readouterr().err


def test_fk_cli_on_chains(capsys):
    """The slides read their lengths: home lengths, two of them changed by 1 cm."""
    slides = [
        j.home for leg in load_design("stewart").legs for j in leg.joints if j.name == "slide"
    ]
    joints = [v + dv for v, dv in zip(slides, [0.01, 0, 0, 0, 0, -0.01])]
    assert main(["fk", "stewart", "--joints", *map(str, joints), "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["residual"] <= 1e-12
    design = load_design("stewart")
    pose = Pose.from_xyz_rpy(*document["pose"])
    result = stiffness(design, pose)  # the FK pose closes every leg again
    assert result.stiffness is not None


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_arm_maps_are_around_the_ready_pose(name):
    """An arm's workspace ranges are offsets from its ready end-effector pose: the map's
    grid is centred there, and every pose of it is reached with a finite stiffness."""
    from pkmkit.analysis.workspace import workspace_ranges
    from pkmkit.outputs.maps import compute_map
    from pkmkit.registry import reference_task

    design = load_design(name)
    reference = dict(zip(design.task_coordinates, reference_task(design)))
    for coordinate, (low, high) in workspace_ranges(design).items():
        offsets = design.workspace.ranges[coordinate]
        assert low == pytest.approx(reference[coordinate] + offsets[0], abs=1e-15)
        assert high == pytest.approx(reference[coordinate] + offsets[1], abs=1e-15)
    result = compute_map(design, resolution=3, show_progress=False)
    assert result.valid.all() and not result.flagged.any()
    assert result.u[1] == pytest.approx(reference[result.grid_names[0]], abs=1e-12)
    assert result.v[1] == pytest.approx(reference[result.grid_names[1]], abs=1e-12)
