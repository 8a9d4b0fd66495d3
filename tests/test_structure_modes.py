"""Modes of the whole structure (matrix structural analysis with consistent beam masses)
against closed forms, against the rigid-platform model, and against the frame model of
stewart_beams that issue #25 quotes; and the ``modes`` command's outputs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import pkmkit
from helpers.machines import CHAIN_FIXTURES
from pkmkit.analysis.modes import natural_modes
from pkmkit.cli import main
from pkmkit.design.beam import Beam
from pkmkit.msa.assembly import Assembly
from pkmkit.msa.structure import modes_of_system, reduced_system, structure_modes

E, G, RHO, D, L = 210e9, 80e9, 7850.0, 0.03, 1.2
A, I_AREA = math.pi * D**2 / 4, math.pi * D**4 / 64
BETA_L = (1.8751040687, 4.6940911330, 7.8547574382)  # clamped-free bending roots


def _rod(start=(0.1, -0.2, 0.3), direction=(0.48, -0.6, 0.64)) -> Beam:
    end = np.array(start) + L * np.array(direction)
    return Beam(
        "b", "j", tuple(start), tuple(end), E=E, G=G, density=RHO,
        section="solid", dimensions=(("diameter", D),),
    )  # fmt: skip


def _frequencies(assembly: Assembly) -> np.ndarray:
    _, K_r, M_r = reduced_system(assembly)
    return modes_of_system(K_r, M_r)[0]


def _near(found: np.ndarray, target: float) -> float:
    return float(np.min(np.abs(found / target - 1)))


@pytest.mark.parametrize("elements", [8, 16])
def test_a_clamped_free_beam_has_its_closed_form_frequencies(elements):
    """Bending (βL = 1.8751, 4.6941, 7.8548; each twice, a round section), axial
    (c/4L) and torsional (√(G/ρ)/4L) frequencies of a cantilever in a slanted direction:
    bending within 0.1 % with eight elements (cubic shapes), axial and torsion within
    0.2 % (linear shapes: an error of about (πh/2L)²/12 of element length h), and four
    times closer with sixteen."""
    beam = _rod()
    assembly = Assembly(elements=elements, masses=True)
    centre = np.array(beam.end)
    assembly.beam(None, 0, beam, "b", beam.axes, np.array(beam.start), centre, centre)
    found = _frequencies(assembly)
    tolerance = 1e-3 if elements == 8 else 2e-4
    for root in BETA_L:
        bending = root**2 / (2 * math.pi * L**2) * math.sqrt(E * I_AREA / (RHO * A))
        assert _near(found, bending) < tolerance
        assert np.sum(np.abs(found / bending - 1) < tolerance) == 2  # two planes
    linear = 2e-3 if elements == 8 else 5e-4
    assert _near(found, math.sqrt(E / RHO) / (4 * L)) < linear
    assert _near(found, math.sqrt(G / RHO) / (4 * L)) < linear


def test_a_pinned_pinned_strut_has_its_closed_form_frequencies():
    """f_k = k² π / (2 L²) √(EI / ρA) for a strut pinned at both ends (its end points
    held, one end's spin about the axis held)."""
    beam = _rod()
    start, end = np.array(beam.start), np.array(beam.end)
    assembly = Assembly(elements=16, masses=True)
    first = assembly.node()
    assembly.beam(first, 0, beam, "b", beam.axes, start, end, end)
    for node, point in ((first, start), (0, end)):
        r = point - end  # from P (the end) to the pinned point
        rows = np.hstack(
            [-np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]]), np.eye(3)]
        )
        assembly.constraints.append(([node], rows))
    assembly.constraints.append(([first], np.concatenate([beam.axes[:, 0], np.zeros(3)])[None]))
    found = _frequencies(assembly)
    for k in (1, 2, 3):
        pinned = k**2 * math.pi / (2 * L**2) * math.sqrt(E * I_AREA / (RHO * A))
        assert _near(found, pinned) < 1e-3


@pytest.mark.parametrize("name", ["stewart_beams", "head3prs", "exechon", "hexapod"])
def test_the_platform_on_massless_legs_is_the_rigid_platform_model(name):
    """Without the beams' mass, the structure's modes are the platform's on the
    machine's compliance (the rigid-platform model): to 1e-9."""
    design = pkmkit.load_design(name)
    massless = structure_modes(design, count=6, leg_masses=False)
    platform = natural_modes(design, model="platform")
    assert np.abs(massless.frequencies / platform.frequencies[:6] - 1).max() < 1e-9


@pytest.mark.parametrize("name", ["stewart_beams", "head3prs", "exechon"])
def test_modes_are_mass_orthogonal_and_shares_add_up(name):
    """Yᵀ M Y = I and Yᵀ K Y = diag(ω²) to 1e-9; each mode's energy shares sum to one;
    the total mass is the sum of the declared parts (beams ρAL and the platform)."""
    design = pkmkit.load_design(name)
    found = structure_modes(design, count=12)
    Y, K_r, M_r, _ = found.reduced
    assert np.abs(Y.T @ M_r @ Y - np.eye(len(found.frequencies))).max() < 1e-9
    omega2 = (2 * np.pi * found.frequencies) ** 2
    assert np.abs(Y.T @ K_r @ Y / omega2[None, :] - np.eye(len(omega2))).max() < 1e-9
    declared = design.platform_mass.mass + sum(
        b.density * b.section_properties["A"] * b.length for leg in design.legs for b in leg.beams
    )
    assert found.total_mass == pytest.approx(declared, rel=1e-12)
    assert np.all((found.platform_share >= -1e-12) & (found.platform_share <= 1 + 1e-12))


def test_the_old_stewart_beams_matches_the_frame_model():
    """Issue #25 quotes an independent finite-element frame model of the (old) bundled
    stewart_beams: first mode 30.24 Hz, twelve strut bending modes from 119.6 to 155 Hz,
    a platform mode of 190.0 Hz next. The structure model gives them within 1 %."""
    design = pkmkit.load_design(CHAIN_FIXTURES / "stewart_beams.toml")
    found = structure_modes(design, count=20)
    f = found.frequencies
    assert f[0] == pytest.approx(30.24, rel=0.01)
    struts = f[(f > 110) & (f < 160)]
    assert len(struts) == 12 and struts[0] == pytest.approx(119.6, rel=0.01)
    assert struts[-1] == pytest.approx(155.0, rel=0.01)
    assert all(found.platform_share[(f > 110) & (f < 160)] < 0.2)
    platform = f[(f > 160) & (f < 260)]
    assert platform[0] == pytest.approx(190.0, rel=0.01)


def test_the_modes_command_lists_modes_masses_and_shares(capsys):
    pose = ["--pose", "0", "0", "0.7", "0", "0", "0"]
    assert main(["modes", "stewart_beams", *pose, "--json", "--below", "200"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["model"] == "structure"
    assert all(m["frequency_hz"] < 200 for m in document["modes"])
    assert {"frequency_hz", "platform_energy_share", "dominant", "shape"} <= set(
        document["modes"][0]
    )
    parts = {m["part"] for m in document["masses"]}
    assert "platform" in parts and "leg1.rod" in parts
    assert document["total_mass_kg"] == pytest.approx(sum(m["kg"] for m in document["masses"]))
    assert main(["modes", "stewart_beams", *pose, "--count", "3"]) == 0
    out = capsys.readouterr().out
    assert "kg in all" in out and out.count("platform ") >= 3
    assert main(["modes", "stewart_beams", *pose, "--model", "platform", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["masses"] == [{"part": "platform", "kg": 60.0}]
    assert main(["modes", "stewart_beams", *pose, "--below", "-3"]) == 2


@pytest.mark.parametrize("name", ["stewart_beams", "head3prs"])
def test_the_undamped_frf_is_the_direct_dynamic_solve(name):
    """With ζ → 0 the modal receptance (every finite mode plus the static residual)
    equals the platform block of Z (K − ω² M)⁻¹ Zᵀ solved directly, to 1e-9, off
    resonance; at ω → 0 it is the screw route's compliance, to 1e-9."""
    from pkmkit.analysis.frf import platform_receptance

    design = pkmkit.load_design(name)
    found = structure_modes(design, count=1000)
    _, K_r, M_r, Z_p = found.reduced
    C = found.static_compliance()
    for f in (0.37 * found.frequencies[0], 0.5 * (found.frequencies[2] + found.frequencies[3])):
        omega = 2 * np.pi * f
        direct = Z_p @ np.linalg.solve(K_r - omega**2 * M_r, Z_p.T)
        modal = platform_receptance(found.frequencies, found.shapes, C, [f], 1e-12)[0]
        assert np.abs(modal - direct).max() <= 1e-9 * np.abs(direct).max()
    static = platform_receptance(found.frequencies, found.shapes, C, [1e-9], 0.02)[0]
    screw = pkmkit.stiffness(design).compliance
    assert np.abs(static - screw).max() <= 1e-9 * np.abs(screw).max()


def test_the_frf_at_the_tool_is_the_deflection_at_zero_frequency():
    """The tool's receptance at ω → 0 is the deflection of ``deflection`` per newton in
    each direction, to 1e-9; it is symmetric (reciprocity)."""
    from pkmkit.analysis.deflection import deflection
    from pkmkit.analysis.response import frequency_response

    design = pkmkit.load_design("stewart_beams")
    response = frequency_response(design, band=(1e-6, 1.0), points=10)
    H0 = response.H[0]
    for j in range(3):
        wrench = np.zeros(6)
        wrench[j] = 1.0
        moved = deflection(design, None, wrench)
        assert np.abs(H0[:, j].real - moved.translation).max() <= 1e-9 * np.abs(H0).max()
    assert np.abs(H0 - H0.T).max() <= 1e-12 * np.abs(H0).max()


def test_the_frf_command_writes_its_csv_and_figure(tmp_path, capsys):
    out = tmp_path / "frf"
    assert main(["frf", "head3prs", "--out", str(out), "--damping", "0.03", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["model"] == "structure" and set(document["damping"]) == {0.03}
    header = (out / "frf.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "frequency_hz" and header[1:3] == ["H_xx_re", "H_xx_im"]
    assert len(header) == 19 and (out / "frf.png").stat().st_size > 10_000
    assert set(document["minimum_dynamic_stiffness_N_per_m"]) == {"x", "y", "z"}
    for bad in (["--band", "10:5"], ["--band", "x"], ["--damping", "1.5"]):
        assert main(["frf", "head3prs", "--out", str(tmp_path / "b"), *bad]) == 2
    assert main(["frf", "rus6", "--out", str(tmp_path / "c")]) == 2  # no platform mass


def test_masses_declared_on_joints_count_and_are_listed(tmp_path):
    """Point masses declared on the spherical joints' first revolute (their crosses, which
    translate with the platform's joint centres) of a rigid-link hexapod give the modes
    of the platform with those masses added at those points (modes_of on C and the
    summed spatial inertia, 1e-9), and are listed with the total."""
    from pkmkit.analysis.modes import modes_of
    from pkmkit.spatial.pose import skew

    text = (pkmkit.design.models_dir() / "hexapod.toml").read_text()
    head, tail = text.split("[architecture.link]", 1)
    path = tmp_path / "massive.toml"
    path.write_text(head + "[stiffness]" + tail.split("[stiffness]", 1)[1])
    base = pkmkit.load_design(path)
    from dataclasses import replace

    legs = tuple(
        replace(
            leg,
            joints=tuple(replace(j, mass=2.5) if j.name == "s1" else j for j in leg.joints),
        )
        for leg in base.legs
    )
    design = replace(base, legs=legs)
    found = structure_modes(design, count=6)
    M = base.platform_mass.spatial_inertia(base.reference_pose)
    centre = base.reference_pose.position
    for leg in base.legs:
        c = skew(np.array(leg.joints[-1].location) - centre)
        M = M + np.block([[-2.5 * c @ c, 2.5 * c], [-2.5 * c, 2.5 * np.eye(3)]])
    expected, _ = modes_of(pkmkit.stiffness(base).compliance, M)
    assert np.abs(found.frequencies / expected - 1).max() < 1e-9
    assert found.total_mass == pytest.approx(base.platform_mass.mass + 6 * 2.5)
    assert sum(1 for part, _ in found.masses if part.endswith(".s1")) == 6


def test_the_minimum_dynamic_stiffness_is_a_study_index(tmp_path):
    """A study may ask for min_dynamic_stiffness (only asked for, and only of a design
    with masses): each row is the frequency response's own minimum for that design."""
    from pkmkit.analysis.response import frequency_response
    from pkmkit.errors import InvalidStudy
    from pkmkit.study import evaluate_design, load_study

    text = (
        'name = "s"\ndesign = "head3prs"\n[parameters]\n'
        '"architecture.link_length" = { values = [0.4, 0.45] }\n'
        '[evaluation]\nresolution = 3\nindices = ["min_dynamic_stiffness", "workspace_share"]\n'
    )
    path = tmp_path / "s.toml"
    path.write_text(text)
    study = load_study(path)
    row = evaluate_design(study, 1, [0.45])
    expected = frequency_response(study.design_for([0.45])).minimum_dynamic_stiffness()
    assert row["min_dynamic_stiffness"] == pytest.approx(min(v for v, _ in expected.values()))
    path.write_text(
        text.replace("head3prs", "rus6")
        .replace("architecture.link_length", "geometry.base_radius")
        .replace("[0.4, 0.45]", "[0.15, 0.16]")
    )
    with pytest.raises(InvalidStudy, match="platform_mass"):
        load_study(path)


def test_a_damping_table_sets_each_mode(tmp_path):
    """[damping] gives ζ of the lowest modes and of the rest, an out-of-range ratio is
    refused by key, and an explicit damping overrides the table."""
    from pkmkit.analysis.response import frequency_response

    text = (pkmkit.design.models_dir() / "head3prs.toml").read_text()
    path = tmp_path / "damped.toml"
    path.write_text(text + "\n[damping]\nratio = 0.05\nmodes = [0.01, 0.02]\n")
    design = pkmkit.load_design(path)
    assert design.damping == (0.05, (0.01, 0.02))
    response = frequency_response(design)
    assert list(response.damping[:3]) == [0.01, 0.02, 0.05]
    assert set(frequency_response(design, damping=0.03).damping) == {0.03}
    with pytest.raises(pkmkit.InvalidDesign, match=r"damping\.ratio"):
        path.write_text(text + "\n[damping]\nratio = 1.5\n")
        pkmkit.load_design(path)


def test_beam_shapes_pin_the_struts_at_their_joints():
    """Each beam's nodes move as its element nodes' [θ; δ] say: at the U centre a strut
    body starts from, every mode moves it by nothing (a U joint turns about its centre,
    1e-12 of the largest motion); at the S centre a rod ends on, it moves with the
    platform (δ + θ × (s − c)); and the struts' bending modes bow the middle most."""
    design = pkmkit.load_design("stewart_beams")
    found = structure_modes(design, count=12)
    beams = {label: (points, moved) for label, points, moved in found.beams}
    assert len(beams) == 12
    largest = max(np.abs(moved).max() for _, moved in beams.values())
    centre = found.pose.position
    for leg in design.legs:
        _, body = beams[f"{leg.name}.body"]
        rod_points, rod = beams[f"{leg.name}.rod"]
        assert np.abs(body[:, 0]).max() < 1e-12 * largest
        theta, delta = found.shapes[:3], found.shapes[3:]
        expected = delta + np.cross(theta.T, rod_points[-1] - centre).T
        np.testing.assert_allclose(rod[:, -1], expected.T, atol=1e-12 * largest)
    bending = int(np.argmax(found.platform_share < 0.01))  # the first strut mode
    middle = np.abs(beams["leg1.rod"][1][bending, 0]).max()
    assert middle > np.abs(beams["leg1.rod"][1][bending, -1]).max()


def test_show_mode_bends_the_beams(tmp_path, capsys):
    """`show --mode N` on a design with beams animates the whole structure: it says so,
    and the magnified frames reach the amplitude on the largest node motion."""
    from pkmkit.cli import main
    from pkmkit.outputs.mode_animation import AMPLITUDE, structure_mode_frames

    page = tmp_path / "mode.html"
    assert main(["show", "stewart_beams", "--mode", "7", "--html", str(page)]) == 0
    assert "(the whole structure)" in capsys.readouterr().out
    design = pkmkit.load_design("stewart_beams")
    found = structure_modes(design, count=12)
    assert f"centre lines in mode 7 ({found.frequencies[6]:.4g} Hz)" in page.read_text("utf-8")
    _, lines, _ = structure_mode_frames(design.task_coordinates, found, 7, frames=8)
    rest = {label: points for label, points, _ in found.beams}
    reach = max(np.abs(lines[2][label] - rest[label]).max() for label in rest)  # sin = 1
    size = float(np.linalg.norm(found.pose.position))
    assert reach == pytest.approx(AMPLITUDE * size, rel=1e-9)
    assert main(["show", "stewart_beams", "--mode", "0", "--html", str(page)]) == 2
