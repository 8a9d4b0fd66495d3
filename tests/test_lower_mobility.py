"""Legs that drive and constrain (3-PRS, 3-RPS, Exechon), the parasitic motions they
set, joint ranges and poses below the base.

The checks are independent of the routes' own algebra: a closed form of the rigid
3-PRS built from its geometry alone, the constraint that each spherical joint of a
3-PRS or 3-RPS stays in its leg's vertical radial plane, the matrix-structural-analysis
route and the Pinocchio models, and the general network formula against the
passive-leg formula of the chapter's machines.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import tomllib

import pkmkit
from pkmkit.cli import main
from pkmkit.design import models_dir
from pkmkit.design.loader import design_from_dict
from pkmkit.errors import JointOutOfRange, SingularConfiguration, UnreachablePose
from pkmkit.kinematics.chains import close_chains
from pkmkit.statics.kinetostatics import leg_terms, machine_stiffness, network_stiffness
from pkmkit.statics.result import OK, OUT_OF_RANGE, UNREACHABLE

HEADS = ["head3prs", "head3rps", "exechon"]
TRIAD = np.radians([90.0, 210.0, 330.0])


def _document(name: str) -> dict:
    return tomllib.loads((models_dir() / f"{name}.toml").read_text(encoding="utf-8"))


def _rigid_prs(rng: np.random.Generator) -> dict:
    document = _document("head3prs")
    del document["architecture"]["link"]
    spec = document["architecture"]
    spec.update(
        column_radius=rng.uniform(0.25, 0.5),
        platform_radius=rng.uniform(0.08, 0.2),
        link_length=rng.uniform(0.45, 0.7),
        home_height=rng.uniform(0.7, 0.9),
        stroke=[0.0, 0.9],
    )
    document["stiffness"]["k_act"] = rng.uniform(5e6, 5e7)
    return document


@pytest.mark.parametrize("seed", range(5))
def test_the_rigid_3prs_compliance_is_its_closed_form(seed):
    """With rigid links, at home, C = W⁻ᵀ G W⁻¹ with W the three link forces through the
    S centres and the three constraint forces along the R axes through them (world
    geometry only), G = diag((u_z)²/k_act, 0): to 1e-12. A load along a constraint
    force moves nothing, and K does not exist."""
    document = _rigid_prs(np.random.default_rng(seed))
    spec, k_act = document["architecture"], document["stiffness"]["k_act"]
    design = design_from_dict(document)
    result = pkmkit.stiffness(design)
    centre = np.array([0.0, 0.0, spec["home_height"]])
    columns, forces, constraints = [], [], []
    for angle in TRIAD:
        radial = np.array([math.cos(angle), math.sin(angle), 0.0])
        tip = spec["platform_radius"] * radial + centre
        horizontal = spec["column_radius"] - spec["platform_radius"]
        hinge = spec["column_radius"] * radial + np.array(
            [0, 0, spec["home_height"] - math.sqrt(spec["link_length"] ** 2 - horizontal**2)]
        )
        u = (tip - hinge) / np.linalg.norm(tip - hinge)
        tangent = np.cross([0.0, 0.0, 1.0], radial)
        forces.append(np.concatenate([np.cross(tip - centre, u), u]))
        constraints.append(np.concatenate([np.cross(tip - centre, tangent), tangent]))
        columns.append(u[2] ** 2 / k_act)
    W = np.array(forces + constraints).T
    G = np.diag([*columns, 0.0, 0.0, 0.0])
    W_inv = np.linalg.inv(W)
    expected = W_inv.T @ G @ W_inv
    assert result.stiffness is None
    assert np.abs(result.compliance - expected).max() <= 1e-12 * np.abs(expected).max()
    for wrench in constraints:
        assert np.abs(result.compliance @ wrench).max() <= 1e-12 * np.abs(expected).max()


def _in_radial_planes(design, pose) -> float:
    """Largest distance (m) of a spherical joint's centre from its leg's vertical radial
    plane at ``pose``."""
    reference = design.reference_pose
    gaps = []
    for leg, angle in zip(design.legs, TRIAD):
        local = reference.rotation.T @ (np.array(leg.joints[-1].location) - reference.position)
        centre = pose.rotation @ local + pose.position
        gaps.append(abs(np.dot([-math.sin(angle), math.cos(angle), 0.0], centre)))
    return max(gaps)


@pytest.mark.parametrize("name", ["head3prs", "head3rps"])
def test_parasitic_motions_keep_every_spherical_joint_in_its_radial_plane(name):
    """For random z, roll, pitch the solved pose has those task coordinates, and its
    spherical joints stay in their legs' radial planes (the only constraint of a P-R-S
    or R-P-S leg) to 1e-12 m; both heads, whose S centres are alike, give the same
    parasitic motion, which is of second order in the tilt (µm for a few degrees)."""
    rng = np.random.default_rng(3)
    design = pkmkit.load_design(name)
    twin = pkmkit.load_design("head3rps" if name == "head3prs" else "head3prs")
    for _ in range(6):
        task = np.array([0.5 + rng.uniform(-0.03, 0.03), *rng.uniform(-0.2, 0.2, 2)])
        pose, solved = pkmkit.platform_pose(design, task)
        assert np.allclose(solved, task, atol=1e-12, rtol=0)
        assert _in_radial_planes(design, pose) < 1e-12
        other, _ = pkmkit.platform_pose(twin, task)
        assert np.abs(other.xyz_rpy() - pose.xyz_rpy()).max() < 1e-12
        tilt = np.hypot(*task[1:])
        assert 0 < np.hypot(*pose.position[:2]) < 0.2 * tilt**2


@pytest.mark.parametrize("name", ["head3prs", "exechon"])
def test_flexible_heads_agree_with_msa_and_pinocchio(name):
    """The screw route's compliance of the beam-linked heads equals the matrix structural
    analysis and the Pinocchio models' to 1e-9, at home and at tilted poses."""
    design = pkmkit.load_design(name)
    for task in (None, [0.5 if name == "head3prs" else 0.6, 0.1, -0.05]):
        screw = pkmkit.stiffness(design, task, method="screw")
        assert screw.stiffness is not None
        for method in ("msa", "pinocchio"):
            other = pkmkit.stiffness(design, task, method=method)
            gap = np.abs(other.compliance - screw.compliance).max()
            assert gap <= 1e-9 * np.abs(screw.compliance).max(), (method, gap)


def test_an_overconstrained_machine_needs_flexible_links():
    """The Exechon's two U-P-R legs constrain the same two directions: with beams its
    compliance is well defined (above); with rigid links the command says why it has
    none, in one line."""
    document = _document("exechon")
    del document["architecture"]["link"]
    design = design_from_dict(document)
    with pytest.raises(SingularConfiguration, match="overconstrained legs with rigid links"):
        pkmkit.stiffness(design)
    constraints = sum(6 - len(leg.closing) for leg in design.legs)
    assert constraints == 5 > 6 - design.dof


@pytest.mark.parametrize("name", ["tricept", "rus5p_chain", "rus3p_chain"])
@pytest.mark.parametrize("k_link", [None, 1e5])
def test_the_network_formula_is_the_passive_leg_formula(name, k_link):
    """For the machines with one passive constraining leg the general network formula
    gives the chapter's passive-leg compliance to 1e-12 (two formulas, one answer)."""
    design = pkmkit.load_design(name)
    solution = close_chains(design, np.array(pkmkit.reference_task(design))[None])
    legs = leg_terms(design, [J[0] for J in solution.jacobians], k_link)
    K, C, _, _ = machine_stiffness(design, legs, 1e12)
    K_net, C_net, _ = network_stiffness(design, legs, 1e12)
    assert np.abs(C_net - C).max() <= 1e-12 * np.abs(C).max()
    assert (K is None) == (K_net is None)
    if K is not None:
        assert np.abs(K_net - K).max() <= 1e-9 * np.abs(K).max()


def test_a_pose_outside_a_range_is_refused_and_counted(capfd):
    """Beyond the stroke a pose is refused in one line naming the leg, the joint and the
    limit; a batch marks it out of range (kernel and NumPy alike), apart from a pose
    below the base, which is unreachable."""
    design = pkmkit.load_design("hexapod")
    with pytest.raises(JointOutOfRange, match=r"out of range: leg\d slide = [\d.]+ m > 0\.95"):
        pkmkit.stiffness(design, [0, 0, 1.2, 0, 0, 0])
    capfd.readouterr()
    assert main(["stiffness", "hexapod", "--pose", "0", "0", "1.2", "0", "0", "0"]) == 2
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and "out of range: leg" in err and "> 0.95" in err
    slides = [j.home for leg in design.legs for j in leg.joints if j.name == "slide"]
    assert main(["fk", "hexapod", "--joints", *map(str, [1.0] * 6)]) == 2
    assert "out of range" in capfd.readouterr().err
    assert main(["fk", "hexapod", "--joints", *map(str, slides)]) == 0
    tasks = np.array(
        [[0, 0, 0.6, 0, 0, 0], [0, 0, 1.2, 0, 0, 0], [0, 0, -0.6, 0, 0, 0], [0, 0, 0.3, 0, 0, 0]]
    )
    with pytest.raises(UnreachablePose, match="z"):
        pkmkit.stiffness(design, tasks[2])
    for engine in ("numpy", "kernel"):
        batch = pkmkit.batch_stiffness(design, tasks, engine=engine)
        assert batch.status.tolist() == [OK, OUT_OF_RANGE, UNREACHABLE, OUT_OF_RANGE]


def test_joint_ranges_in_files_are_checked(tmp_path):
    """A range that does not hold the reference pose, or is reversed, is refused by key;
    a revolute's range is in degrees."""
    text = (models_dir() / "rus6_chain.toml").read_text()
    marker = 'role = "actuated"\n'
    for extra, needle in (
        ("range = [10.0, 20.0]\n", "reference pose"),
        ("range = [5.0, -5.0]\n", "low < high"),
    ):
        path = tmp_path / "ranged.toml"
        path.write_text(text.replace(marker, marker + extra, 1))
        with pytest.raises(pkmkit.errors.InvalidDesign, match=needle) as info:
            pkmkit.load_design(path)
        assert "joints[" in info.value.key and info.value.key.endswith(".range")
    path.write_text(text.replace(marker, marker + "range = [-5.0, 5.0]\n", 1))
    design = pkmkit.load_design(path)
    joint = next(j for j in design.legs[0].joints if j.range is not None)
    assert joint.range == pytest.approx(np.radians([-5.0, 5.0]))


def test_fk_reports_the_parasitic_motion(capsys):
    """fk of a 3-PRS head returns the pose and its parasitic x, y and yaw, which are
    those the IK solver gives for the same pose's task coordinates."""
    import json

    design = pkmkit.load_design("head3prs")
    slides = [j.home for leg in design.legs for j in leg.joints if j.name == "slide"]
    joints = [slides[0] + 0.02, slides[1] - 0.01, slides[2]]
    assert main(["fk", "head3prs", "--joints", *map(str, joints), "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert set(document["parasitic_motion"]) == {"x_m", "y_m", "yaw_rad"}
    pose = pkmkit.Pose.from_xyz_rpy(*document["pose"])
    from pkmkit.spatial.task_space import task_values

    again, _ = pkmkit.platform_pose(design, task_values(pose, design.task_coordinates))
    assert np.abs(again.xyz_rpy() - pose.xyz_rpy()).max() < 1e-10
    assert document["parasitic_motion"]["x_m"] == pytest.approx(pose.position[0], abs=1e-15)


@pytest.mark.parametrize("name", HEADS)
def test_heads_take_the_commands(name, tmp_path):
    """Every command a user starts with runs on the heads (deflection and modes where
    they have links and masses)."""
    task = {"head3prs": "0.5", "head3rps": "0.5", "exechon": "0.6"}[name]
    pose = ["--pose", task, "3", "-2"]
    assert main(["stiffness", name, *pose, "--json"]) == 0
    assert main(["table", name]) == 0
    if name != "head3rps":
        assert main(["deflection", name, *pose, "--wrench", "0", "0", "-500", "0", "0", "0"]) == 0
        assert main(["modes", name, *pose]) == 0
    assert main(["check", name, "--models", str(models_dir() / name)]) == 0


def test_a_redundantly_actuated_tricept_is_accepted():
    """Driving the Tricept's central strut too (four actuators for three freedoms) is
    redundant actuation, not an error: its compliance is no larger than the machine's
    with the strut free, in every direction (an added spring can only stiffen)."""
    document = tomllib.loads((models_dir() / "tricept.toml").read_text())
    base = pkmkit.load_design("tricept")
    legs = list(base.legs)
    strut = legs[-1]
    joints = [replace(j, role="actuated") if j.name == "slide" else j for j in strut.joints]
    legs[-1] = replace(strut, joints=tuple(joints))
    driven = replace(base, legs=tuple(legs))
    assert document["architecture"]["kind"] == "tricept"
    free = pkmkit.stiffness(base, k_link=1e6).compliance
    both = pkmkit.stiffness(driven, k_link=1e6).compliance
    assert np.linalg.eigvalsh(free - both).min() >= -1e-12 * np.abs(free).max()


def test_a_cone_bounds_the_tilt_of_its_link():
    """A U joint's tilt by the cone formula (its revolutes' rotation applied to the
    strut's home direction) is the angle between the strut's directions at home and at
    the pose, from the geometry alone; past the cone a pose is refused (every route),
    and a batch marks it out of range (the compiled kernel steps aside for cones)."""
    document = _document("hexapod")
    document["architecture"]["joint_cone_deg"] = 20.0
    design = design_from_dict(document)
    task = np.array([[0.1, 0.0, 0.6, 0.0, 0.0, 0.0]])
    solution = close_chains(design, task)
    leg = design.legs[0]
    home = np.array(leg.joints[-1].location) - np.array(leg.joints[0].location)
    reference = design.reference_pose
    tip = solution.rotations[0] @ (np.array(leg.joints[-1].location) - reference.position)
    now = tip + solution.positions[0] - np.array(leg.joints[0].location)
    geometric = np.degrees(np.arccos(home @ now / np.linalg.norm(home) / np.linalg.norm(now)))
    _, group, direction = leg.cones[0]
    rotation = np.eye(3)
    for k in group:
        rotation = rotation @ pkmkit.spatial.pose.rodrigues(
            np.array(leg.joints[k].axis), solution.q[0][0, k]
        )
    assert np.degrees(np.arccos(direction @ rotation @ direction)) == pytest.approx(
        geometric, abs=1e-9
    )
    tilted = [0.0, 0.0, 0.6, np.radians(25.0), 0.0, 0.0]
    for method in ("screw", "msa", "pinocchio"):
        with pytest.raises(JointOutOfRange, match=r"tilt = [\d.]+ deg > 20"):
            pkmkit.stiffness(design, tilted, method=method)
    batch = pkmkit.batch_stiffness(design, np.array([[0, 0, 0.6, 0, 0, 0], tilted]))
    assert batch.status.tolist() == [OK, OUT_OF_RANGE]


def test_maps_hatch_poses_out_of_range_and_studies_leave_them_out(tmp_path):
    """A map of the hexapod whose workspace reaches past the stroke counts those poses
    as out of range (its own hatching and legend entry), not unreachable; a study's
    workspace share is the share of poses within every range."""
    from pkmkit.outputs.maps import compute_map
    from pkmkit.outputs.panels import legend_handles
    from pkmkit.study import load_study
    from pkmkit.study.evaluate import evaluate_design

    document = _document("hexapod")
    document["workspace"] = {"x": [-0.05, 0.05], "z": [0.5, 0.95]}
    design = design_from_dict(document)
    m = compute_map(design, resolution=9, show_progress=False)
    out = int(np.sum(m.status == OUT_OF_RANGE))
    assert out > 0 and m.gaps["out of range"] == out and "unreachable" not in m.gaps
    labels = [handle.get_label() for handle in legend_handles(m)]
    assert f"joint out of range: {out} points" in labels
    path = tmp_path / "design.toml"
    text = (models_dir() / "hexapod.toml").read_text(encoding="utf-8")
    head, tail = text.split("[workspace]", 1)
    path.write_text(
        head
        + "[workspace]\nx = [-0.05, 0.05]\nz = [0.5, 0.95]\n\n[tool]"
        + tail.split("[tool]", 1)[1]
    )
    study_path = tmp_path / "study.toml"
    study_path.write_text(
        f'name = "s"\ndesign = "{path}"\n[parameters]\n'
        '"architecture.home_height" = { values = [0.6] }\n[evaluation]\nresolution = 9\n'
    )
    row = evaluate_design(load_study(study_path), 0, [0.6])
    assert row["workspace_share"] == pytest.approx(1 - out / 81)


@pytest.mark.parametrize("name", ["head3prs", "head3rps", "exechon", "hexaglide"])
def test_heads_are_drawn_written_and_reported(name, tmp_path):
    """show (a Meshcat page), urdf and report accept the new architectures."""
    assert main(["show", name, "--html", str(tmp_path / "scene.html")]) == 0
    assert main(["urdf", name, "--out", str(tmp_path / "urdf")]) == 0
    assert (tmp_path / "urdf" / f"{name}.urdf").exists()
    assert main(["report", name, "--out", str(tmp_path / "report"), "--resolution", "5"]) == 0
    assert (tmp_path / "report" / name / "table.md").exists()


def test_maps_show_the_parasitic_motion():
    """The map of a 3-PRS head holds its parasitic x, y and yaw at every grid point: zero
    at the reference pose, and each the pose solver's value at a corner."""
    from pkmkit.outputs.maps import compute_map

    design = pkmkit.load_design("head3rps")
    m = compute_map(design, resolution=5, show_progress=False)
    assert set(m.parasitic) == {"x", "y", "yaw"}
    centre = (2, 2)
    assert all(abs(values[centre]) < 1e-12 for values in m.parasitic.values())
    pose, _ = pkmkit.platform_pose(design, m.task_at(0, 4, design))
    x, y, _, _, _, yaw = pose.xyz_rpy()
    assert m.parasitic["x"][0, 4] == pytest.approx(x, abs=1e-12)
    assert m.parasitic["y"][0, 4] == pytest.approx(y, abs=1e-12)
    assert m.parasitic["yaw"][0, 4] == pytest.approx(yaw, abs=1e-12)
    assert abs(m.parasitic["yaw"][0, 4]) > 1e-4  # of second order in the tilt, not zero
