"""Generated URDF models: committed files, structure, yourdfpy agreement, the CLI."""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pkmkit.assembly import assembled_urdf, model_files
from pkmkit.cli import main
from pkmkit.pinocchio_models import load_sidecar
from pkmkit.urdf import leg_joint_names, leg_urdf

REPO_MODELS = Path(__file__).resolve().parents[1] / "models"
_NUMBER = re.compile(r"-?\d+\.?\d*(?:e-?\d+)?")


def assert_same_model_text(committed: str, generated: str) -> None:
    """Equal text, except that numbers may differ by rounding (1e-12 relative).

    Trigonometric functions may differ in the last bit between CPUs, so numbers are
    compared as numbers; names, structure and every digit of the layout as text.
    """
    assert _NUMBER.split(committed) == _NUMBER.split(generated)
    ours = np.array([float(v) for v in _NUMBER.findall(generated)])
    theirs = np.array([float(v) for v in _NUMBER.findall(committed)])
    np.testing.assert_allclose(ours, theirs, rtol=1e-12, atol=1e-15)


def test_committed_models_equal_generator(design6):
    folder = REPO_MODELS / design6.name
    files = model_files(design6)
    assert sorted(p.name for p in folder.iterdir()) == sorted(files)
    for name, text in files.items():
        assert_same_model_text((folder / name).read_text(encoding="utf-8"), text)


def test_comparison_detects_a_change(design6):
    text = leg_urdf(design6, 1)
    with pytest.raises(AssertionError):
        assert_same_model_text(text, text.replace("0.46", "0.47", 1))
    with pytest.raises(AssertionError):
        assert_same_model_text(text, text.replace("leg1_passive_hooke2", "leg1_hooke2"))


def test_cli_regenerates_models(design6, tmp_path, capsys):
    assert main(["urdf", design6.name, "--out", str(tmp_path)]) == 0
    written = capsys.readouterr().out.split()
    assert len(written) == design6.n_legs + 2
    for path in map(Path, written):
        expected = (REPO_MODELS / design6.name / path.name).read_text(encoding="utf-8")
        assert_same_model_text(expected, path.read_text(encoding="utf-8"))


def test_leg_chain_and_roles(design6):
    for leg in design6.legs:
        model = pin.buildModelFromXML(leg_urdf(design6, leg.number))
        roles = leg_joint_names(leg.number)
        expected = roles["actuated"] + roles["virtual"] + roles["passive"]
        assert list(model.names)[1:] == expected
        assert model.nq == model.nv == 8
        assert model.existFrame(f"leg{leg.number}_platform")
        for name in expected:
            role = name.split("_")[1]
            assert role in ("actuated", "virtual", "passive")


def test_reference_configuration_reaches_reference_pose(design6):
    """q = (θ_i1, 0, …, 0) puts every leg's platform frame on the reference pose."""
    from pkmkit import inverse_kinematics

    theta = inverse_kinematics(design6, design6.reference_pose).theta1
    for leg, t in zip(design6.legs, theta):
        model = pin.buildModelFromXML(leg_urdf(design6, leg.number))
        data = model.createData()
        q = np.zeros(model.nq)
        q[0] = t
        pin.framesForwardKinematics(model, data, q)
        placement = data.oMf[model.getFrameId(f"leg{leg.number}_platform")]
        np.testing.assert_allclose(
            placement.translation, design6.reference_pose.position, atol=1e-14
        )
        np.testing.assert_allclose(placement.rotation, design6.reference_pose.rotation, atol=1e-14)


def test_visual_primitives(design6):
    text = assembled_urdf(design6)
    assert text.count("<cylinder") == 1 + 2 * design6.n_legs + design6.n_legs + 1
    assert text.count("<sphere") == 2 * design6.n_legs
    assert "<mesh" not in text
    assert 'name="platform"' in text and 'name="base"' in text


@pytest.mark.parametrize("which", ["leg1", "leg4", "assembled"])
def test_yourdfpy_loads_validates_and_agrees_with_pinocchio(design6, which):
    text = assembled_urdf(design6) if which == "assembled" else leg_urdf(design6, int(which[3:]))
    robot = yourdfpy.URDF.load(io.StringIO(text), load_meshes=False)
    assert robot.validate()
    model = pin.buildModelFromXML(text)
    data = model.createData()
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = rng.uniform(-0.5, 0.5, model.nq)
        robot.update_cfg(
            {model.names[j]: q[model.joints[j].idx_q] for j in range(1, model.njoints)}
        )
        pin.framesForwardKinematics(model, data, q)
        for link in robot.link_map:
            frame = model.getFrameId(link, pin.FrameType.BODY)
            np.testing.assert_allclose(
                robot.get_transform(link, "base"), data.oMf[frame].homogeneous, atol=1e-12
            )


def test_sidecar_convention(design6):
    sidecar = load_sidecar(REPO_MODELS / design6.name / f"{design6.name}.yaml")
    assert len(sidecar.closed_loop) == design6.n_legs - 1
    assert set(sidecar.types) == {"3d"}
    assert sidecar.motors == tuple(f"leg{g.number}_actuated" for g in design6.legs)
    assert len(sidecar.virtual) == 2 * design6.n_legs
