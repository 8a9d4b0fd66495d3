"""Links as beams: the six midpoint springs against the cantilever's closed forms, the
section formulas, and a machine whose beams enter in a known way."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helpers.machines import CHAIN_FIXTURES
from pkmkit import Pose, load_design
from pkmkit.design.beam import Beam
from pkmkit.errors import InvalidDesign
from pkmkit.screw import screw_stiffness

STEEL = {"E": 210e9, "G": 210e9 / 2.6, "density": 7850.0}


def _beam(section: str, dimensions: dict, theory="euler-bernoulli", start=(0.1, -0.2, 0.3)):
    end = np.array(start) + 0.7 * np.array([0.48, -0.6, 0.64])
    return Beam(
        "b", "j", tuple(start), tuple(end), **STEEL, section=section,
        dimensions=tuple(dimensions.items()), y_axis=(0.0, 0.0, 1.0), theory=theory,
    )  # fmt: skip


def _at_tip(beam: Beam) -> np.ndarray:
    """C at the free end, local axes, from the six midpoint springs: Σ c t tᵀ with each
    spring's unit twist moved to the tip."""
    tip, R = np.array(beam.end), beam.axes
    C = np.zeros((6, 6))
    for _, kind, axis, location, stiffness in beam.midpoint_springs():
        if kind == "revolute":
            twist = np.concatenate([axis, np.cross(axis, tip - location)])
        else:
            twist = np.concatenate([np.zeros(3), axis])
        local = np.concatenate([R.T @ twist[:3], R.T @ twist[3:]])
        C += np.outer(local, local) / stiffness
    return C


@pytest.mark.parametrize("theory", ["euler-bernoulli", "timoshenko"])
@pytest.mark.parametrize(
    "section, dimensions",
    [
        ("tube", {"outer_diameter": 0.06, "wall": 0.005}),
        ("solid", {"diameter": 0.03}),
        ("rectangle", {"width": 0.04, "height": 0.025}),
        ("properties", {"A": 3e-4, "Iy": 2e-8, "Iz": 5e-8, "J": 4e-8}),
    ],
)
def test_midpoint_springs_give_the_cantilever(section, dimensions, theory):
    """L/EA, L³/3EI, L²/2EI, L/GJ, L/EI (and L/κGA with shear) at the free end, each
    written out here from the section's own formulas."""
    beam = _beam(section, dimensions, theory)
    L, E, G = 0.7, STEEL["E"], STEEL["G"]
    if section == "tube":
        D, d = 0.06, 0.05
        A, Iy = math.pi * (D**2 - d**2) / 4, math.pi * (D**4 - d**4) / 64
        Iz, J = Iy, 2 * Iy
    elif section == "solid":
        A, Iy = math.pi * 0.03**2 / 4, math.pi * 0.03**4 / 64
        Iz, J = Iy, 2 * Iy
    elif section == "rectangle":
        A, Iy, Iz = 0.04 * 0.025, 0.04 * 0.025**3 / 12, 0.025 * 0.04**3 / 12
        J = beam.section_properties["J"]  # Roark's series, checked below on its own
    else:
        A, Iy, Iz, J = 3e-4, 2e-8, 5e-8, 4e-8
    shear = L / (beam.section_properties["kappa"] * G * A) if theory == "timoshenko" else 0.0
    C = _at_tip(beam)
    expected = {
        (3, 3): L / (E * A),
        (0, 0): L / (G * J),
        (1, 1): L / (E * Iy),
        (2, 2): L / (E * Iz),
        (4, 4): L**3 / (3 * E * Iz) + shear,
        (5, 5): L**3 / (3 * E * Iy) + shear,
        (2, 4): L**2 / (2 * E * Iz),
        (1, 5): -(L**2) / (2 * E * Iy),
    }
    for (i, j), value in expected.items():
        assert C[i, j] == pytest.approx(value, rel=1e-12)
        assert C[j, i] == pytest.approx(value, rel=1e-12)
    mask = np.ones((6, 6), bool)
    for i, j in expected:
        mask[i, j] = mask[j, i] = False
    assert np.abs(C[mask]).max() <= 1e-12 * np.abs(C).max()
    np.testing.assert_allclose(C, beam.compliance(), rtol=1e-12, atol=1e-12 * np.abs(C).max())


def test_section_formulas():
    """The rectangle's torsion constant tends to b h³/3 for a thin strip, and to
    0.1406 a⁴ for a square (Roark); Cowper's shear factors of a circle and a thin tube."""
    thin = _beam("rectangle", {"width": 0.1, "height": 0.001}).section_properties
    assert thin["J"] == pytest.approx(0.1 * 0.001**3 / 3, rel=1e-2)
    square = _beam("rectangle", {"width": 0.02, "height": 0.02}).section_properties
    assert square["J"] == pytest.approx(0.1406 * 0.02**4, rel=2e-3)
    nu = STEEL["E"] / (2 * STEEL["G"]) - 1
    solid = _beam("solid", {"diameter": 0.03}).section_properties
    assert solid["kappa"] == pytest.approx(6 * (1 + nu) / (7 + 6 * nu), rel=1e-12)
    tube = _beam("tube", {"outer_diameter": 0.1, "wall": 1e-4}).section_properties
    assert tube["kappa"] == pytest.approx(2 * (1 + nu) / (4 + 3 * nu), rel=1e-3)
    assert _beam("tube", {"outer_diameter": 0.06, "wall": 0.005}).mass == pytest.approx(
        7850 * math.pi * (0.06**2 - 0.05**2) / 4 * 0.7, rel=1e-12
    )


@pytest.mark.parametrize(
    "offset",
    [(0, 0, 0, 0, 0, 0), (0.03, -0.02, 0.05, 4, -3, 6), (-0.04, 0.01, -0.06, -5, 2, -8)],
    ids=["reference", "displaced", "tilted"],
)
def test_beam_struts_of_a_stewart_platform_add_their_axial_compliance(offset):
    """Each U-P-S leg transmits a force along its line, on which its beams lie: only
    their axial compliance L/EA counts, in series with the actuator, so that
    K = Jᵀ diag(k_eff) J with 1/k_eff = 1/k_act + Σ L/EA, at any pose."""
    design = load_design("stewart_beams")
    x, y, z, roll, pitch, yaw = offset
    pose = Pose.from_xyz_rpy(
        x, y, design.reference_pose.position[2] + z, *np.radians([roll, pitch, yaw])
    )
    rows, k_eff = [], []
    reference = design.reference_pose
    for leg in design.legs:
        base = np.array(leg.joints[0].location)
        tip = np.array(leg.joints[-1].location)
        point = pose.position + pose.rotation @ (reference.rotation.T @ (tip - reference.position))
        u = (point - base) / np.linalg.norm(point - base)
        rows.append(np.concatenate([np.cross(point - pose.position, u), u]))
        axial = sum(b.length / (b.E * b.section_properties["A"]) for b in leg.beams)
        k_eff.append(1.0 / (1.0 / design.k_act + axial))
    J = np.array(rows)
    expected = J.T @ (np.array(k_eff)[:, None] * J)
    result = screw_stiffness(design, pose)
    assert np.linalg.norm(result.stiffness - expected) / np.linalg.norm(expected) < 1e-12
    rigid = screw_stiffness(load_design("stewart"), pose).stiffness
    assert np.all(np.diag(result.stiffness) < np.diag(rigid))


def test_bad_beams(tmp_path):

    source = (CHAIN_FIXTURES / "stewart_beams.toml").read_text()
    cases = {
        'after = "u2"': ('after = "u7"', "after"),
        "wall = 0.005": ("wal = 0.005", "wal"),
        'nu = 0.3\ndensity = 7850.0\nsection = "tube"\nouter_diameter = 0.06': (
            'nu = 0.3\ndensity = 7850.0\nsection = "tube"\nouter_diameter = 0.006',
            "wall",
        ),
        'theory = "timoshenko"': ('theory = "bernoulli"', "theory"),
        "E = 210000000000.0\nnu = 0.3": ("E = 210000000000.0\nnu = 0.3\nG = 8e10", "G"),
    }
    for old, (new, key) in cases.items():
        assert old in source, old
        path = tmp_path / "bad.toml"
        path.write_text(source.replace(old, new, 1))
        with pytest.raises(InvalidDesign, match=key):
            load_design(path)
    with pytest.raises(InvalidDesign, match="distinct end points"):
        Beam(
            "b",
            "j",
            (0, 0, 0),
            (0, 0, 0),
            **STEEL,
            section="solid",
            dimensions=(("diameter", 0.01),),
        )


def test_beams_and_the_platform_carry_their_mass_in_the_urdf():
    """The generated assembled URDF puts each beam's ρAL (with its inertia) on the link
    after its midpoint springs, and [platform_mass] on the platform link: the links
    weigh that much more than those of the same joints without beams or payload."""
    import io
    from dataclasses import replace

    import yourdfpy

    from pkmkit.urdf.chains import chain_assembled_urdf

    design = load_design("stewart_beams")
    bare = replace(
        design, legs=tuple(replace(leg, beams=()) for leg in design.legs), platform_mass=None
    )

    def links(d):
        text = chain_assembled_urdf(d)
        return yourdfpy.URDF.load(io.StringIO(text), load_meshes=False).link_map

    loaded, empty = links(design), links(bare)
    for leg in design.legs:
        names = [j.name for j in leg.joints]
        for beam in leg.beams:
            link = f"{leg.name}_body{names.index(beam.spring_names[-1]) + 1}"
            added = loaded[link].inertial.mass - empty[link].inertial.mass
            assert added == pytest.approx(beam.mass, rel=1e-12)
            m, _, inertia = beam.inertia()
            outer, wall = dict(beam.dimensions)["outer_diameter"], dict(beam.dimensions)["wall"]
            inner = outer - 2 * wall
            axial = beam.x_axis @ inertia @ beam.x_axis  # a tube: m (D² + d²) / 8
            assert axial == pytest.approx(m * (outer**2 + inner**2) / 8, rel=1e-9)
    added = loaded["platform"].inertial.mass - empty["platform"].inertial.mass
    assert added == pytest.approx(design.platform_mass.mass, rel=1e-12)


def test_the_lumped_spring_is_the_limit_of_a_beam():
    """A beam whose other five compliances vanish is a lumped 1-dof spring: with only its
    axial compliance L/EA left, each strut rod of the Stewart platform equals one
    virtual slide along the rod, by the virtual-joint method and by matrix structural
    analysis (which models a 12×12 beam element, not springs). (A beam cannot leave a
    single bending spring: L³/12EI and L/EI share EI.)"""
    from dataclasses import replace

    from pkmkit.design.chain import ChainJoint
    from pkmkit.design.chain_loader import with_beam_joints
    from pkmkit.msa import msa_stiffness

    design = load_design("stewart")
    E, G, rigid_I = 210e9, 81e9, 1.0  # m⁴: rigid in bending and torsion
    beam_legs, lumped_legs = [], []
    for leg in design.legs:
        slide = next(j for j in leg.joints if j.name == "slide")
        base, tip = np.array(slide.location), np.array(leg.joints[-1].location)
        start = base + 0.5 * (tip - base)
        length = float(np.linalg.norm(tip - start))
        dims = (("A", 2e-4), ("Iy", rigid_I), ("Iz", rigid_I), ("J", rigid_I))
        beam = Beam("rod", "slide", tuple(start), tuple(tip), E, G, 7850.0, "properties", dims)
        joints = with_beam_joints(list(leg.joints), (beam,))
        beam_legs.append(replace(leg, joints=joints, beams=(beam,)))
        axis = tuple((tip - base) / np.linalg.norm(tip - base))
        spring = ChainJoint("lumped", "prismatic", axis, tuple(base), "virtual", E * 2e-4 / length)
        at = [j.name for j in leg.joints].index("slide") + 1
        lumped_legs.append(replace(leg, joints=(*leg.joints[:at], spring, *leg.joints[at:])))
    with_beams = replace(design, legs=tuple(beam_legs))
    lumped = replace(design, legs=tuple(lumped_legs))
    task = [0.02, -0.01, 0.72, 0.03, -0.02, 0.05]
    expected = screw_stiffness(lumped, task).stiffness
    for route in (screw_stiffness, msa_stiffness):
        K = route(with_beams, task).stiffness
        assert np.linalg.norm(K - expected) / np.linalg.norm(expected) < 1e-9
    rigid = screw_stiffness(design, task).stiffness
    assert np.linalg.norm(rigid - expected) / np.linalg.norm(expected) > 1e-2
