"""Generated URDF models: committed files, structure, yourdfpy agreement, the CLI."""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from pkmkit import ModelFileError
from pkmkit.cli import main
from pkmkit.core.files import MANIFEST
from pkmkit.pinocchio import compare_parsers, load_sidecar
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
    written = sorted(p.name for p in folder.iterdir() if p.name != MANIFEST)  # MANIFEST: untracked
    assert written == sorted(files)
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
    assert len(written) == design.n_legs + 3 + (design.passive_leg is not None)  # + options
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


def test_yourdfpy_agrees_with_pinocchio(design):
    """Every generated URDF reads alike with yourdfpy and with Pinocchio (the check that
    model folders pass before use)."""
    for name, text in model_files(design).items():
        if name.endswith(".urdf"):
            robot = yourdfpy.URDF.load(io.StringIO(text), load_meshes=False)
            assert robot.validate(), name
            compare_parsers(pin.buildModelFromXML(text), text, name)


def test_second_parser_catches_disagreements(design6):
    """A model that is not the one the text describes is refused, naming what differs."""
    files = model_files(design6)
    leg1 = files["leg1.urdf"]
    with pytest.raises(ModelFileError, match="disagree on the joints"):
        compare_parsers(pin.buildModelFromXML(leg1), files["leg2.urdf"], "leg2.urdf")
    moved = leg1.replace('<origin xyz="0.46 0.0 0.0"', '<origin xyz="0.5 0.0 0.0"', 1)
    assert moved != leg1
    with pytest.raises(
        ModelFileError, match=r"leg1.urdf: link 'leg1_cross' is placed 0.0[0-9]+ apart"
    ):
        compare_parsers(pin.buildModelFromXML(leg1), moved, "leg1.urdf")
    prismatic = leg1.replace(
        'name="leg1_passive_hooke1" type="revolute"', 'name="leg1_passive_hooke1" type="prismatic"'
    )
    with pytest.raises(ModelFileError, match="'leg1_passive_hooke1' is prismatic for yourdfpy"):
        compare_parsers(pin.buildModelFromXML(leg1), prismatic, "leg1.urdf")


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


def test_every_link_has_a_physical_mass_and_inertia():
    """Links carry positive masses and positive definite inertias (solid aluminium shapes,
    or a 10 g bead), so that no tool merges massless concurrent joints."""
    import xml.etree.ElementTree as ET

    for path in sorted(REPO_MODELS.glob("*/*.urdf")):
        for link in ET.parse(path).getroot().iter("link"):
            inertial = link.find("inertial")
            assert inertial is not None, (path.name, link.get("name"))
            assert float(inertial.find("mass").get("value")) > 0
            i = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
            tensor = np.array(
                [
                    [i["ixx"], i["ixy"], i["ixz"]],
                    [i["ixy"], i["iyy"], i["iyz"]],
                    [i["ixz"], i["iyz"], i["izz"]],
                ]
            )
            assert np.all(np.linalg.eigvalsh(tensor) > 0), (path.name, link.get("name"))


def test_inertia_of_a_cylinder_and_a_pair():
    from pkmkit.urdf.xml import DENSITY, inertia_of

    r, h = 0.01, 0.3
    mass, centre, inertia = inertia_of(
        (("cylinder", (r, h), (0, 0, 0), (0, np.pi / 2, 0), "link1"),)
    )
    assert mass == pytest.approx(DENSITY * np.pi * r**2 * h)
    np.testing.assert_allclose(centre, 0)
    # Turned onto x: its own axis is x now.
    np.testing.assert_allclose(
        np.diag(inertia), [mass * r**2 / 2, *[mass * (3 * r**2 + h**2) / 12] * 2], rtol=1e-12
    )
    two, c2, I2 = inertia_of(
        (
            ("sphere", (r,), (0.1, 0, 0), (0, 0, 0), "j"),
            ("sphere", (r,), (-0.1, 0, 0), (0, 0, 0), "j"),
        )
    )
    one = DENSITY * 4 / 3 * np.pi * r**3
    assert two == pytest.approx(2 * one)
    np.testing.assert_allclose(c2, 0, atol=1e-15)
    np.testing.assert_allclose(
        np.diag(I2),
        [0.8 * one * r**2, 0.8 * one * r**2 + 2 * one * 0.01, 0.8 * one * r**2 + 2 * one * 0.01],
        rtol=1e-12,
    )
