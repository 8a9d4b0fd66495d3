"""Tool centre point and tool deflection: the exact change of reference point, checked
by moving wrenches and twists by hand, and the `deflection` command."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

import pkmkit
from helpers.machines import k_link_of
from pkmkit.analysis.deflection import LINEAR_LIMIT, deflection
from pkmkit.cli import main
from pkmkit.design.loader import models_dir
from pkmkit.errors import InvalidDesign, InvalidParameter
from pkmkit.registry import reference_task, stiffness
from pkmkit.spatial.reference_point import compliance_at, stiffness_at

MACHINES = ["rus6", "rus3p", "stewart", "tricept"]


def _tool_design(name: str, tmp_path, point, axis=(0.0, 0.0, 1.0)):
    """A copy of a bundled design file with a [tool] table."""
    text = (models_dir() / f"{name}.toml").read_text()
    text += f"\n[tool]\npoint = {list(point)}\naxis = {list(axis)}\n"
    path = tmp_path / f"{name}_tool.toml"
    path.write_text(text)
    return pkmkit.load_design(path)


@pytest.mark.parametrize("name", MACHINES)
def test_change_of_reference_point_is_the_rigid_body_transfer(name):
    """A wrench at the tool, moved to the centre by hand (m + r × f), deflects the centre
    by C w; the tool then moves by v + ω × r. compliance_at gives the same, and
    stiffness_at is its inverse, for K from every route family."""
    design = pkmkit.load_design(name)
    result = stiffness(design, None, k_link=k_link_of(design))
    rng = np.random.default_rng(4)
    r = rng.uniform(-0.2, 0.2, 3)
    C_tool = compliance_at(result.compliance, r)
    for _ in range(5):
        m, f = rng.normal(size=3), rng.normal(size=3) * 100
        at_centre = np.concatenate([m + np.cross(r, f), f])
        twist = result.compliance @ at_centre
        by_hand = np.concatenate([twist[:3], twist[3:] + np.cross(twist[:3], r)])
        by_transfer = C_tool @ np.concatenate([m, f])
        np.testing.assert_allclose(
            by_transfer, by_hand, rtol=1e-12, atol=1e-12 * abs(by_hand).max()
        )
    K_tool = stiffness_at(result.stiffness, r)
    if K_tool is None:
        assert design.constrained
    else:
        np.testing.assert_allclose(K_tool @ C_tool, np.eye(6), atol=1e-9)
        scale = np.abs(result.stiffness).max()
        np.testing.assert_allclose(stiffness_at(K_tool, -r), result.stiffness, atol=1e-12 * scale)
    scale = np.abs(result.compliance).max()
    np.testing.assert_allclose(compliance_at(C_tool, -r), result.compliance, atol=1e-12 * scale)


@pytest.mark.parametrize("name", ["rus6", "stewart"])
def test_tool_deflection_from_a_design_file(name, tmp_path):
    """[tool] point in platform axes: at a tilted pose the tool's displacement is the
    centre's plus ω × (R p_tool) under the same wrench moved to the centre."""
    tool = (0.01, -0.02, -0.12)
    design = _tool_design(name, tmp_path, tool)
    task = reference_task(design) + np.array([0.01, -0.01, 0.0, 0.05, -0.03, 0.02])
    wrench = np.array([30.0, -20.0, -500.0, 1.0, 2.0, -3.0])  # fx fy fz mx my mz at the tool
    moved = deflection(design, task, wrench, "tool", k_link_of(design))
    centre = deflection(design, task, wrench, "platform", k_link_of(design))
    r = moved.pose.rotation @ np.array(tool)
    np.testing.assert_allclose(moved.point, moved.pose.position + r, atol=1e-15)
    result = stiffness(design, task, k_link=k_link_of(design))
    from pkmkit.spatial.pose import BOOK_AXES, CARTESIAN_AXES, reorder

    book = reorder(wrench, CARTESIAN_AXES, BOOK_AXES)
    twist = result.compliance @ np.concatenate([book[:3] + np.cross(r, book[3:]), book[3:]])
    np.testing.assert_allclose(moved.rotation, twist[:3], rtol=1e-12)
    np.testing.assert_allclose(moved.translation, twist[3:] + np.cross(twist[:3], r), rtol=1e-11)
    np.testing.assert_allclose(centre.translation, (result.compliance @ book)[3:], rtol=1e-12)
    assert moved.linear == (moved.nonlinearity <= LINEAR_LIMIT)


@pytest.mark.slow
def test_deflection_cli_json_and_text(tmp_path, capsys):
    pose = ["--pose", "0.01", "0", "0.7", "0", "0", "0"]
    wrench = ["--wrench", "0", "0", "-50", "0", "0", "0"]
    assert main(["deflection", "stewart", *pose, *wrench, "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert list(document) == [
        "mechanism",
        "pose",
        "wrench",
        "at",
        "point",
        "translation",
        "rotation",
        "linear",
        "condition_A",
        "condition_B",
        "flag_limit",
        "flagged",
        "warnings",
    ]
    assert document["at"] == "tool" and document["linear"] is True
    design = pkmkit.load_design("stewart")
    expected = deflection(design, [0.01, 0, 0.7, 0, 0, 0], [0, 0, -50, 0, 0, 0])
    np.testing.assert_allclose(document["translation"], expected.translation, rtol=1e-12)
    assert main(["deflection", "stewart", *pose, *wrench, "--at", "platform"]) == 0
    out = capsys.readouterr().out
    assert "µm" in out and "µrad" in out and "platform centre" in out and "holds" in out
    big = ["--wrench", "0", "0", "-1e9", "0", "0", "0"]  # far beyond what it holds
    assert main(["deflection", "stewart", *pose, *big, "--json"]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1 and "load" in captured.err


def test_deflection_bad_inputs(tmp_path, capsys):
    pose = ["--pose", "0.01", "0", "0.7", "0", "0", "0"]
    for command, message in {
        ("deflection", "stewart", *pose, "--wrench", "1", "2"): "--wrench",
        ("deflection", "stewart", *pose, "--wrench", *["0"] * 6, "--at", "tip"): "--at",
        ("deflection", "stewart", *pose, "--wrench", "nan", *["0"] * 5): "wrench",
    }.items():
        assert main(list(command)) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and message in err, err
    with pytest.raises(InvalidParameter, match="at"):
        deflection(pkmkit.load_design("rus6"), None, np.zeros(6), "tip")
    with pytest.raises(InvalidDesign, match=r"tool\.axis"):
        _tool_design("rus6", tmp_path, (0, 0, 0), axis=(0, 0, 2))
    path = tmp_path / "typo.toml"
    path.write_text((models_dir() / "stewart.toml").read_text() + "\n[tool]\npoynt = [0, 0, 0]\n")
    with pytest.raises(InvalidDesign, match="poynt"):
        pkmkit.load_design(path)


@pytest.mark.slow
def test_beyond_the_linear_model_the_loaded_equilibrium_is_reported(capsys):
    """A soft Stewart platform under a large load at its tool: flagged, and the reported
    displacement is the tool's at the loaded equilibrium; the linear and loaded answers
    agree to the order of the nonlinearity for a load at the limit."""
    from pkmkit.analysis.loaded import loaded_equilibrium

    design = pkmkit.load_design("stewart_beams").with_actuator_stiffness(1e6)
    task = [0.0, 0.0, 0.7, 0.0, 0.0, 0.0]
    wrench = np.array([300.0, -150.0, -20000.0, 30.0, -20.0, 10.0])
    moved = deflection(design, task, wrench, "tool")
    assert not moved.linear and moved.equilibrium is not None
    found = loaded_equilibrium(design, task, wrench, None, design.tool.point)
    r = np.array(design.tool.point)
    tool_moved = found.pose.position + found.pose.rotation @ r - (found.unloaded.position + r)
    np.testing.assert_allclose(moved.translation, tool_moved, rtol=1e-9)
    small = deflection(design, task, wrench * 1e-3, "tool")
    assert small.linear and small.equilibrium is None
    edge = deflection(design, task, wrench * 1e-2, "tool")  # nonlinearity about 1e-3
    from pkmkit.analysis.deflection import with_equilibrium

    forced = with_equilibrium(replace(edge, linear=False), design, None, design.tool.point)
    gap = np.linalg.norm(forced.translation - edge.translation) / np.linalg.norm(edge.translation)
    assert gap < 10 * edge.nonlinearity
    pose = ["--pose", "0", "0", "0.7", "0", "0", "0", "--k-act", "1e6"]
    load = ["--wrench", *map(str, wrench), "--json"]
    assert main(["deflection", "stewart_beams", *pose, *load]) == 0
    captured = capsys.readouterr()
    document = json.loads(captured.out)
    assert document["linear"] is False and "loaded equilibrium" in captured.err
    np.testing.assert_allclose(document["translation"], moved.translation, rtol=1e-9)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["stewart_beams", "rus3p", "tricept"])
def test_batched_tool_deflection_and_self_weight(name, tmp_path):
    """Over a batch of poses the tool deflections equal the single-pose ones, under a
    cutting wrench and under the platform's weight (m g at its centre of mass)."""
    from pkmkit.analysis.deflection import self_weight, tool_deflections

    design = pkmkit.load_design(name)
    if design.platform_mass is None:
        text = (models_dir() / f"{name}.toml").read_text()
        text += "\n[tool]\npoint = [0.0, 0.02, -0.1]\n"
        text += "\n[platform_mass]\nmass = 20.0\ncentre = [0.0, 0.0, -0.04]\n"
        text += "inertia = [0.3, 0.3, 0.4, 0.0, 0.0, 0.0]\n"
        path = tmp_path / f"{name}.toml"
        path.write_text(text)
        design = pkmkit.load_design(path)
    tasks = reference_task(design)[None] + np.random.default_rng(6).uniform(
        -0.01, 0.01, (4, design.dof)
    )
    batch = pkmkit.batch_stiffness(design, tasks, k_link_of(design))
    wrench = np.array([50.0, -20.0, -300.0, 2.0, 1.0, -1.0])
    translations, rotations = tool_deflections(design, batch, wrench)
    weight_t, _ = tool_deflections(design, batch, None)
    for row, task in enumerate(tasks):
        single = deflection(design, task, wrench, "tool", k_link_of(design))
        np.testing.assert_allclose(translations[row], single.translation, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(rotations[row], single.rotation, rtol=1e-9, atol=1e-15)
        sag = self_weight(design, task, k_link_of(design))
        np.testing.assert_allclose(weight_t[row], sag.translation, rtol=1e-9, atol=1e-15)
        mass = design.platform_mass
        assert sag.wrench[2] == pytest.approx(-mass.mass * 9.80665)
    with pytest.raises(InvalidDesign, match="platform_mass"):
        self_weight(pkmkit.load_design("stewart"))
