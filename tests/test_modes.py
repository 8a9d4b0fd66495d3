"""Natural frequencies of the rigid-platform model against independent solutions."""

from __future__ import annotations

import json

import numpy as np
import pytest
import scipy.linalg

import pkmkit
from helpers.machines import k_link_of
from pkmkit.analysis.modes import modes_of, natural_modes
from pkmkit.cli import main
from pkmkit.design.inertia import PlatformMass
from pkmkit.design.loader import models_dir
from pkmkit.errors import InvalidDesign
from pkmkit.msa.structure import structure_modes
from pkmkit.registry import stiffness
from pkmkit.spatial.pose import rotation_log

MASS = "\n[platform_mass]\nmass = 40.0\ncentre = [0.01, -0.02, -0.05]\ninertia = [0.9, 1.1, 1.4, 0.05, -0.02, 0.03]\n"


def _with_mass(name: str, tmp_path, table: str = MASS):
    path = tmp_path / f"{name}_mass.toml"
    path.write_text((models_dir() / f"{name}.toml").read_text() + table)
    return pkmkit.load_design(path)


@pytest.mark.parametrize("name", ["rus6", "stewart", "hexaglide"])
def test_frequencies_are_the_generalised_eigenvalues_of_K_and_M(name, tmp_path):
    """A rigid platform on massless legs: √eig(K, M) by scipy's generalised solver on K,
    against pkmkit's from C; shapes M-orthonormal, K φ = ω² M φ, and no trial motion has
    a Rayleigh quotient below the lowest ω²."""
    design = _with_mass(name, tmp_path)
    result = stiffness(design, None, k_link=k_link_of(design))
    found = natural_modes(design, None, k_link_of(design), model="platform")
    M = found.mass_matrix
    expected = np.sqrt(scipy.linalg.eigh(result.stiffness, M, eigvals_only=True)) / (2 * np.pi)
    np.testing.assert_allclose(found.frequencies, expected, rtol=1e-9)
    phi = found.shapes
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(6), atol=1e-9)
    omega2 = (2 * np.pi * found.frequencies) ** 2
    residual = result.stiffness @ phi - M @ phi * omega2
    assert np.abs(residual).max() <= 1e-8 * np.abs(result.stiffness @ phi).max()
    trials = np.random.default_rng(3).normal(size=(6, 500))
    quotients = np.einsum("ik,ij,jk->k", trials, result.stiffness, trials) / np.einsum(
        "ik,ij,jk->k", trials, M, trials
    )
    assert quotients.min() >= omega2[0] * (1 - 1e-9)


@pytest.mark.parametrize("name", ["rus3p", "rus4p", "tricept"])
def test_machines_held_by_a_constraining_leg(name, tmp_path):
    """Rigid links: K is infinite where the constraining leg holds the platform, and the
    modes live in the motions it allows, C = V Λ Vᵀ: scipy's eig(Λ⁻¹, Vᵀ M V) on that
    subspace gives the same frequencies, one per allowed motion."""
    design = _with_mass(name, tmp_path)
    result = stiffness(design)
    assert result.stiffness is None
    found = natural_modes(design)
    values, vectors = np.linalg.eigh(result.compliance)
    keep = values > 1e-12 * values.max()
    V, Lam = vectors[:, keep], values[keep]
    reduced = scipy.linalg.eigh(np.diag(1 / Lam), V.T @ found.mass_matrix @ V, eigvals_only=True)
    assert len(found.frequencies) == design.dof == keep.sum()
    np.testing.assert_allclose(found.frequencies, np.sqrt(reduced) / (2 * np.pi), rtol=1e-9)
    residual = result.compliance @ found.mass_matrix @ found.shapes
    np.testing.assert_allclose(
        residual * (2 * np.pi * found.frequencies) ** 2, found.shapes, atol=1e-9
    )


def test_spatial_inertia_is_the_kinetic_energy():
    """½ tᵀ M t equals ½ m |v_G|² + ½ ωᵀ I ω with v_G = v + ω × c, at a turned pose."""
    body = PlatformMass(7.0, (0.1, -0.05, 0.2), (0.3, 0.4, 0.5, 0.01, 0.02, -0.03))
    pose = pkmkit.Pose.from_xyz_rpy(0.1, 0.2, 0.5, 0.3, -0.2, 0.7)
    M = body.spatial_inertia(pose)
    rng = np.random.default_rng(0)
    for _ in range(5):
        omega, v = rng.normal(size=3), rng.normal(size=3)
        c = pose.rotation @ np.array(body.centre)
        inertia = pose.rotation @ body.inertia_matrix @ pose.rotation.T
        v_G = v + np.cross(omega, c)
        energy = 0.5 * 7.0 * v_G @ v_G + 0.5 * omega @ inertia @ omega
        t = np.concatenate([omega, v])
        assert 0.5 * t @ M @ t == pytest.approx(energy, rel=1e-12)


def test_modes_cli(tmp_path, capsys):
    pose = ["--pose", "0", "0", "0.7", "0", "0", "0"]
    assert main(["modes", "stewart_beams", *pose, "--model", "platform", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert list(document) == [
        "mechanism",
        "pose",
        "model",
        "axes",
        "modes",
        "frequencies_hz",
        "shapes",
        "masses",
        "total_mass_kg",
        "left_out",
    ]
    found = natural_modes(
        pkmkit.load_design("stewart_beams"), [0, 0, 0.7, 0, 0, 0], model="platform"
    )
    np.testing.assert_allclose(document["frequencies_hz"], found.frequencies, rtol=1e-12)
    assert main(["modes", "stewart_beams", *pose]) == 0
    assert "Hz" in capsys.readouterr().out
    assert main(["modes", "stewart", *pose]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "platform_mass" in err


def test_bad_platform_mass(tmp_path):
    for table, key in (
        ("\n[platform_mass]\nmass = -1.0\ninertia = [1, 1, 1, 0, 0, 0]\n", "mass"),
        ("\n[platform_mass]\nmass = 1.0\ninertia = [1, 1, -1, 0, 0, 0]\n", "inertia"),
        ("\n[platform_mass]\nmass = 1.0\ninertia = [1, 1, 1]\n", "inertia"),
        ("\n[platform_mass]\nmas = 1.0\ninertia = [1, 1, 1, 0, 0, 0]\n", "mas"),
    ):
        with pytest.raises(InvalidDesign, match=key):
            _with_mass("stewart", tmp_path, table)
    with pytest.raises(pkmkit.InvalidParameter, match="mass"):
        modes_of(np.eye(6), np.zeros((6, 6)))


@pytest.mark.parametrize("name", ["stewart_beams", "rus6_beams"])
def test_closed_loop_mass_matrix_is_the_kinetic_energy_of_every_link(name):
    """M_y = Nᵀ M N (Pinocchio's CRBA on the closed-loop motions) against the kinetic
    energy of every body, Σ ½ m |v_G|² + ½ ωᵀ I ω, from central differences of the
    bodies' placements along the same motion; the legs' mass lowers the frequencies.
    The bodies carry the declared masses only: their sum is that of the parts the
    structure model lists (1e-12), and below the written URDF's (drawing shapes)."""
    import pinocchio as pin

    from pkmkit.pinocchio import ConstraintMachine

    design = pkmkit.load_design(name)
    machine = ConstraintMachine(design)
    q = machine.closed_configuration(None)
    M_y, _ = machine.closed_mass_matrix(q)
    columns, null, _ = machine._closed_motions(q)
    model = machine.mass_model
    data = model.createData()
    rng = np.random.default_rng(8)
    for _ in range(3):
        y = rng.normal(size=null.shape[1])
        v = np.zeros(model.nv)
        v[columns] = null @ y
        h = 1e-6
        placements = []
        for sign in (1.0, -1.0):
            pin.forwardKinematics(model, data, pin.integrate(model, q, sign * h * v))
            placements.append([data.oMi[j].copy() for j in range(model.njoints)])
        energy = 0.0
        for j in range(1, model.njoints):
            ahead, behind = placements[0][j], placements[1][j]
            inertia = model.inertias[j]
            omega = rotation_log(ahead.rotation @ behind.rotation.T) / (2 * h)
            centre = [p.rotation @ inertia.lever + p.translation for p in (ahead, behind)]
            velocity = (centre[0] - centre[1]) / (2 * h)
            R = 0.5 * (ahead.rotation + behind.rotation)
            spin = R @ inertia.inertia @ R.T
            energy += 0.5 * inertia.mass * velocity @ velocity + 0.5 * omega @ spin @ omega
        assert 0.5 * y @ M_y @ y == pytest.approx(energy, rel=1e-6)
    rigid = natural_modes(design, model="platform").frequencies
    with_legs = natural_modes(design, legs=True).frequencies
    assert np.all(with_legs < rigid)
    declared = sum(inertia.mass for inertia in model.inertias)
    parts = structure_modes(design, count=1).total_mass
    assert declared == pytest.approx(parts, rel=1e-12)
    assert declared < sum(inertia.mass for inertia in machine.model.inertias)


def test_actuator_masses_of_an_architecture_count_in_every_mass_model(tmp_path, capsys):
    """`[architecture.actuator] mass` puts a body on every actuated joint: the structure
    model lists it part by part and its total is the sum of the declared parts; the
    rigid-legs model's Pinocchio bodies carry the same total (1e-12); the platform-first
    frequencies fall. A misspelt key is refused by name."""
    from pkmkit.pinocchio import ConstraintMachine

    text = (models_dir() / "stewart_beams.toml").read_text()
    path = tmp_path / "heavy.toml"
    path.write_text(
        text.replace('name = "stewart_beams"', 'name = "heavy"')
        + ("\n[architecture.actuator]\nmass = 3.0\ninertia = [0.01, 0.01, 0.002, 0, 0, 0]\n")
    )
    light, heavy = pkmkit.load_design("stewart_beams"), pkmkit.load_design(path)
    assert main(["modes", str(path), "--pose", "0", "0", "0.7", "0", "0", "0", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    slides = [m for m in document["masses"] if m["part"].endswith(".slide")]
    assert [m["kg"] for m in slides] == [3.0] * 6
    parts = sum(m["kg"] for m in document["masses"])
    assert document["total_mass_kg"] == pytest.approx(parts, rel=1e-12)
    assert parts == pytest.approx(structure_modes(light, count=1).total_mass + 18.0, rel=1e-12)
    pinocchio_total = sum(i.mass for i in ConstraintMachine(heavy).mass_model.inertias)
    assert pinocchio_total == pytest.approx(parts, rel=1e-12)
    assert document["modes"][0]["frequency_hz"] < structure_modes(light, count=1).frequencies[0]
    path.write_text(text + "\n[architecture.actuator]\nmas = 3.0\n")
    with pytest.raises(InvalidDesign, match=r"architecture\.actuator\.mas"):
        pkmkit.load_design(path)
