"""Imported Extended-URDF models: our own small machines in Gepetto's convention (a
planar five-bar with a 3-D and with a 6-D closure, a Delta-like 3-RUU), and pkmkit's
own assembled models read back through the import route."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import pkmkit
from helpers.imported_models import five_bar, imported_models
from pkmkit.cli import main
from pkmkit.pinocchio import ImportedMachine
from pkmkit.screw import screw_stiffness
from pkmkit.spatial.pose import rotation_log

ROOT = Path(__file__).resolve().parents[1]


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


def _jacobian_fd(machine: ImportedMachine, q_act: np.ndarray, h: float = 1e-6) -> np.ndarray:
    columns = []
    for k in range(q_act.size):
        step = np.zeros_like(q_act)
        step[k] = h
        ahead, _ = machine.forward(q_act + step)
        behind, _ = machine.forward(q_act - step)
        rotation = rotation_log(ahead.rotation @ behind.rotation.T) / (2 * h)
        columns.append(np.concatenate([rotation, (ahead.position - behind.position) / (2 * h)]))
    return np.array(columns).T


@pytest.mark.parametrize("name", ["five_bar_3d", "five_bar_6d", "delta_like"])
def test_imported_models_close_and_match_finite_differences(name, tmp_path):
    path, frame = imported_models(tmp_path)[name]
    design = pkmkit.load_design(path).with_platform(frame).with_actuator_stiffness(1000.0)
    machine = ImportedMachine(design)
    closed = machine.close(machine.neutral)  # from the neutral configuration
    error, _ = machine.residual(closed)
    assert np.abs(error).max() <= 1e-10
    q_act = closed[machine.actuated] + 0.05
    _, residual = machine.forward(q_act)
    assert residual <= 1e-10
    J_c = machine.input_jacobian(machine.actuated, machine.configuration(q_act))
    assert _rel(J_c, _jacobian_fd(machine, q_act)) < 1e-6
    # The compliance of rigid links: the energy of the actuators through J_c.
    result = machine.stiffness(None, None, q_act)
    expected = J_c @ J_c.T / design.k_act
    assert _rel(result.compliance, expected) < 1e-10
    assert result.stiffness is None  # fewer than six actuators: rigid in the other directions


@pytest.mark.parametrize(
    ("name", "frame", "route"),
    [
        ("rus6", "platform", "analytic"),
        ("rus3p", "platform", "analytic"),
        ("stewart", "platform", "screw"),
        ("tricept", "platform", "screw"),
    ],
)
@pytest.mark.parametrize("k_link", [None, 1e5])
def test_our_assembled_models_imported_equal_their_routes(name, frame, route, k_link):
    """pkmkit's own assembled URDF and sidecar (3-D closures for R-U-S designs, 6-D for
    chains), read back as Extended-URDF models, give the stiffness of the design's routes
    (the virtual-joint method on the same model)."""
    design = pkmkit.load_design(name)
    imported = pkmkit.load_design(ROOT / "models" / name / f"{name}.urdf").with_platform(frame)
    imported = imported.with_actuator_stiffness(float(design.actuator_stiffnesses[0]))
    machine = ImportedMachine(imported)
    # At the reference pose every passive joint is 0; the actuated ones read the design's
    # values (θ_i1 for R-U-S legs, 0 for chains).
    joints = np.zeros(len(machine.actuated))
    if route == "analytic":
        joints = pkmkit.inverse_kinematics(design, design.reference_pose).theta1
    ours = machine.stiffness(None, k_link, joints)
    book = (
        pkmkit.analytic_stiffness(design, None, k_link)
        if route == "analytic"
        else screw_stiffness(design, None, k_link)
    )
    assert _rel(ours.compliance, book.compliance) < 1e-10
    if book.stiffness is not None:
        assert _rel(ours.stiffness, book.stiffness) < 1e-10


def test_imported_through_the_cli(tmp_path, capsys):
    path = five_bar(tmp_path, "3d")
    (tmp_path / "five_bar_3d.pkmkit.toml").write_text(
        'platform_frame = "tip_a"\n[stiffness]\nk_act = 500.0\n'
    )
    assert main(["fk", str(path), "--joints", "2", "-3", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["residual"] <= 1e-10
    assert main(["stiffness", str(path), "--joints", "2", "-3", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["stiffness"] is None and document["method"] == "pinocchio"
    assert main(["stiffness", str(path), "--joints", "0", "0", "--platform", "nowhere"]) == 2
    assert "nowhere" in capsys.readouterr().err
    assert main(["stiffness", str(path), "--joints", "0", "0", "--method", "screw"]) == 2
    assert "imported models run on the pinocchio route" in capsys.readouterr().err
    assert main(["stiffness", str(path), "--joints", "0", "0", "--models", str(tmp_path)]) == 2
    assert "--models" in capsys.readouterr().err


_ROUND_TRIP = list(pkmkit.available_designs())


@pytest.mark.parametrize("name", _ROUND_TRIP)
def test_written_models_keep_the_physics(name, tmp_path):
    """``pkmkit urdf`` writes the model's options beside it (platform frame, k_act, every
    joint's own stiffness, tool, platform mass), so that every bundled design's model read
    back gives the design's stiffness, its tool and its mass, rigid and with k_link where
    joints take it; the overconstrained Exechon too, whose closures are redundant.

    K to 1e-12 relative (Frobenius; the worst seen is 4.7e-14, rus6_beams); where K does
    not exist (rigid links and a constraining leg) C to 1e-12 (worst 2.2e-14). Where K
    exists, C = K⁻¹ carries K's rounding times its condition (up to 6e4 here): C then
    agrees to 1e-11 (worst 2.9e-12, rus5p_chain, k_link = 1e5), and so does the energy
    norm ‖Lᵀ ΔC L‖ (K = L Lᵀ). Closing the loops to 1e-15 instead of 1e-12 changes
    none of these gaps: they are rounding, not the closures' tolerance."""
    design = pkmkit.load_design(name)
    assert main(["urdf", name, "--out", str(tmp_path / name)]) == 0
    imported = pkmkit.load_design(tmp_path / name / f"{name}.urdf")
    assert imported.tool == design.tool and imported.platform_mass == design.platform_mass
    machine = ImportedMachine(imported)
    joints = None
    if design.kind == "rus":  # its tree's zero is not the reference: the actuators' angles
        joints = pkmkit.inverse_kinematics(design, design.reference_pose).theta1
    for k_link in (None, 1e5) if design.lumped_links else (None,):
        ours = machine.stiffness(None, k_link, joints)
        theirs = pkmkit.stiffness(design, k_link=k_link)
        assert (ours.stiffness is None) == (theirs.stiffness is None), k_link
        if theirs.stiffness is None:
            assert _rel(ours.compliance, theirs.compliance) < 1e-12, k_link
            continue
        assert _rel(ours.stiffness, theirs.stiffness) < 1e-12, k_link
        assert _rel(ours.compliance, theirs.compliance) < 1e-11, k_link
        L = np.linalg.cholesky(theirs.stiffness)
        assert np.linalg.norm(L.T @ (ours.compliance - theirs.compliance) @ L, 2) < 1e-11


def test_a_model_without_actuator_stiffness_is_refused(tmp_path, capsys):
    """No stiffness is guessed: a model with no k_act is refused, naming the joint and
    the two ways to give it; --k-act gives it."""
    path = five_bar(tmp_path, "3d")
    (tmp_path / "five_bar_3d.pkmkit.toml").write_text('platform_frame = "tip_a"\n')
    assert main(["stiffness", str(path), "--joints", "2", "-3"]) == 2
    err = capsys.readouterr().err
    assert "no stiffness for its actuated joint" in err and "--k-act" in err
    assert main(["stiffness", str(path), "--joints", "2", "-3", "--k-act", "500"]) == 0


def test_a_platform_frame_fixed_to_the_base_is_refused(tmp_path):
    """A platform frame that no joint moves (the base's own) is refused by name."""
    design = pkmkit.load_design(ROOT / "models" / "stewart" / "stewart.urdf").with_platform("base")
    with pytest.raises(pkmkit.InvalidDesign, match="fixed to the base"):
        ImportedMachine(design)
