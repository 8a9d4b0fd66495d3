"""Generated URDF models: committed files, structure, yourdfpy agreement, the CLI."""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pkmkit.cli import main
from pkmkit.pinocchio import load_sidecar
from pkmkit.urdf import assembled_urdf, leg_joint_names, leg_urdf, model_files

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


def test_committed_models_equal_generator(design):
    folder = REPO_MODELS / design.name
    files = model_files(design)
    assert sorted(p.name for p in folder.iterdir()) == sorted(files)
    for name, text in files.items():
        assert_same_model_text((folder / name).read_text(encoding="utf-8"), text)


def test_comparison_detects_a_change(design6):
    text = leg_urdf(design6, 1)
    with pytest.raises(AssertionError):
        assert_same_model_text(text, text.replace("0.46", "0.47", 1))
    with pytest.raises(AssertionError):
        assert_same_model_text(text, text.replace("leg1_passive_hooke2", "leg1_hooke2"))


def test_cli_regenerates_models(design, tmp_path, capsys):
    assert main(["urdf", design.name, "--out", str(tmp_path)]) == 0
    written = capsys.readouterr().out.split()
    assert len(written) == design.n_legs + 2 + (design.passive_leg is not None)
    for path in map(Path, written):
        expected = (REPO_MODELS / design.name / path.name).read_text(encoding="utf-8")
        assert_same_model_text(expected, path.read_text(encoding="utf-8"))


def test_leg_chain_and_roles(design):
    for leg in design.legs:
        model = pin.buildModelFromXML(leg_urdf(design, leg.number))
        roles = leg_joint_names(leg.number)
        expected = roles["actuated"] + roles["virtual"] + roles["passive"]
        assert list(model.names)[1:] == expected
        assert model.nq == model.nv == 8
        assert model.existFrame(f"leg{leg.number}_platform")
        for name in expected:
            role = name.split("_")[1]
            assert role in ("actuated", "virtual", "passive")


def test_reference_configuration_reaches_reference_pose(design):
    """q = (θ_i1, 0, …, 0) puts every leg's platform frame on the reference pose."""
    from pkmkit import inverse_kinematics

    theta = inverse_kinematics(design, design.reference_pose).theta1
    for leg, t in zip(design.legs, theta):
        model = pin.buildModelFromXML(leg_urdf(design, leg.number))
        data = model.createData()
        q = np.zeros(model.nq)
        q[0] = t
        pin.framesForwardKinematics(model, data, q)
        placement = data.oMf[model.getFrameId(f"leg{leg.number}_platform")]
        np.testing.assert_allclose(
            placement.translation, design.reference_pose.position, atol=1e-14
        )
        np.testing.assert_allclose(placement.rotation, design.reference_pose.rotation, atol=1e-14)


def test_visual_primitives(design6):
    text = assembled_urdf(design6)
    assert text.count("<cylinder") == 1 + 2 * design6.n_legs + design6.n_legs + 1
    assert text.count("<sphere") == 2 * design6.n_legs
    assert "<mesh" not in text
    assert 'name="platform"' in text and 'name="base"' in text


def test_yourdfpy_loads_validates_and_agrees_with_pinocchio(design):
    """Every generated URDF: yourdfpy's forward kinematics equals Pinocchio's."""
    rng = np.random.default_rng(7)
    for name, text in model_files(design).items():
        if not name.endswith(".urdf"):
            continue
        robot = yourdfpy.URDF.load(io.StringIO(text), load_meshes=False)
        assert robot.validate(), name
        model = pin.buildModelFromXML(text)
        data = model.createData()
        for _ in range(3):
            q = rng.uniform(-0.5, 0.5, model.nq)
            cfg = {model.names[j]: q[model.joints[j].idx_q] for j in range(1, model.njoints)}
            robot.update_cfg(cfg)
            pin.framesForwardKinematics(model, data, q)
            for link in robot.link_map:
                frame = model.getFrameId(link, pin.FrameType.BODY)
                np.testing.assert_allclose(
                    robot.get_transform(link, "base"), data.oMf[frame].homogeneous, atol=1e-12
                )


def test_sidecar_convention(design):
    sidecar = load_sidecar(REPO_MODELS / design.name / f"{design.name}.yaml")
    passive = design.passive_leg
    assert len(sidecar.closed_loop) == design.n_legs - (passive is None)
    assert set(sidecar.types) == {"3d"}
    assert sidecar.motors == tuple(f"leg{g.number}_actuated" for g in design.legs)
    extra = 0 if passive is None else len(passive.virtual)
    assert len(sidecar.virtual) == 2 * design.n_legs + extra


def test_passive_leg_model(design_n):
    """The constraining leg: names by role, and its frame on the reference pose at q = 0."""
    text = model_files(design_n)["constraining_leg.urdf"]
    model = pin.buildModelFromXML(text)
    roles = [n.split("_")[1] for n in list(model.names)[1:]]
    assert roles == [
        "passive" if j.role == "real" else "virtual" for j in design_n.passive_leg.joints
    ]
    data = model.createData()
    pin.framesForwardKinematics(model, data, np.zeros(model.nq))
    placement = data.oMf[model.getFrameId("constraining_platform")]
    np.testing.assert_allclose(placement.translation, design_n.reference_pose.position, atol=1e-15)
