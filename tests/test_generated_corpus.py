"""A hostile corpus generated at run time (seeded, so that a failure names its case):
machines, poses, loads and bad inputs drawn at random, each held to a truth that does
not come from the route under test.

* Struts: a 6-U-P-S hexapod of random architecture at a random pose has
  K = Σ k_eff j jᵀ, j = [r × u; u] of each strut's current line (its legs are two-force
  members), k_eff the actuator in series with the tubes' axial compliance.
* Cantilevers: a random beam's six midpoint springs give its tip compliance, written out
  from the section (Euler–Bernoulli).
* Deflection: the tool's displacement under a random wrench is C·w moved to the tool
  point by hand (δ_tool = δ + θ × r, with the wrench moved to the centre).
* Invariance: a chain design with its legs renamed and reordered, or with the whole
  machine translated, has the same K and C about the platform centre.
* Bad values: a random key of a design file given a random bad value is refused naming
  that key; a misspelt key is refused with the right suggestion.
"""

from __future__ import annotations

import copy
import math
from dataclasses import replace

import numpy as np
import pytest
import tomllib

import pkmkit
from pkmkit.design import models_dir
from pkmkit.design.beam import Beam
from pkmkit.design.loader import design_from_dict
from pkmkit.errors import InvalidDesign
from pkmkit.kinematics.chains import close_chains

HEXAPOD = tomllib.loads((models_dir() / "hexapod.toml").read_text(encoding="utf-8"))
STEEL = {"E": 210e9, "G": 80.8e9, "density": 7850.0}


def _random_hexapod(seed: int) -> tuple[dict, np.ndarray]:
    rng = np.random.default_rng(seed)
    document = copy.deepcopy(HEXAPOD)
    spec = document["architecture"]
    spec.update(
        base_radius=rng.uniform(0.3, 0.6),
        platform_radius=rng.uniform(0.1, 0.28),
        base_gap_deg=rng.uniform(8.0, 40.0),
        platform_gap_deg=rng.uniform(8.0, 40.0),
        home_height=rng.uniform(0.45, 0.9),
        stroke=[0.1, 3.0],
    )
    diameter = rng.uniform(0.03, 0.08)
    spec["link"].update(outer_diameter=diameter, wall=rng.uniform(0.002, diameter / 4))
    document["stiffness"]["k_act"] = rng.uniform(5e6, 5e7)
    task = np.array(
        [
            *rng.uniform(-0.04, 0.04, 2),
            spec["home_height"] + rng.uniform(-0.05, 0.05),
            *np.radians(rng.uniform(-6, 6, 3)),
        ]
    )
    return document, task


@pytest.mark.parametrize("seed", range(40))
def test_struts_at_random_poses_are_their_closed_form(seed):
    document, task = _random_hexapod(seed)
    design = design_from_dict(document)
    link, k_act = document["architecture"]["link"], document["stiffness"]["k_act"]
    inner = link["outer_diameter"] - 2 * link["wall"]
    area = math.pi / 4 * (link["outer_diameter"] ** 2 - inner**2)
    solution = close_chains(design, task[None])
    centre, rotation = solution.positions[0], solution.rotations[0]
    reference = design.reference_pose
    K = np.zeros((6, 6))
    for leg in design.legs:
        base = np.array(leg.joints[0].location)
        tip = rotation @ (np.array(leg.joints[-1].location) - reference.position) + centre
        home = np.linalg.norm(np.array(leg.joints[-1].location) - base)
        u = (tip - base) / np.linalg.norm(tip - base)
        compliance = 1 / k_act + home / (link["E"] * area)  # the tubes keep their length
        j = np.concatenate([np.cross(tip - centre, u), u])
        K += np.outer(j, j) / compliance
    result = pkmkit.stiffness(design, task)
    assert np.abs(result.stiffness - K).max() <= 1e-10 * np.abs(K).max()


@pytest.mark.parametrize("seed", range(30))
def test_random_cantilevers_are_their_closed_form(seed):
    rng = np.random.default_rng(100 + seed)
    length, width, height = rng.uniform(0.2, 1.5), rng.uniform(0.01, 0.08), rng.uniform(0.01, 0.08)
    start = rng.uniform(-0.5, 0.5, 3)
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    beam = Beam(
        "b", "j", tuple(start), tuple(start + length * direction), **STEEL,
        section="rectangle", dimensions=(("width", width), ("height", height)),
    )  # fmt: skip
    E, A = STEEL["E"], width * height
    Iy, Iz = width * height**3 / 12, height * width**3 / 12
    C = beam.compliance()  # at the free end, local axes [θ; δ]
    tip = np.array(beam.end)
    springs = np.zeros((6, 6))
    for _, kind, axis, location, stiffness in beam.midpoint_springs():
        twist = (
            np.concatenate([axis, np.cross(axis, tip - location)])
            if kind == "revolute"
            else np.concatenate([np.zeros(3), axis])
        )
        local = np.concatenate([beam.axes.T @ twist[:3], beam.axes.T @ twist[3:]])
        springs += np.outer(local, local) / stiffness
    assert springs[3, 3] == pytest.approx(length / (E * A), rel=1e-12)
    assert springs[4, 4] == pytest.approx(length**3 / (3 * E * Iz), rel=1e-12)
    assert springs[5, 5] == pytest.approx(length**3 / (3 * E * Iy), rel=1e-12)
    assert np.abs(springs - C).max() <= 1e-12 * np.abs(C).max()


@pytest.mark.parametrize("seed", range(30))
def test_deflection_is_the_compliance_times_the_wrench(seed):
    """δ at a random tool point under a random wrench there, against C·w by hand."""
    from pkmkit.analysis.deflection import deflection_of

    rng = np.random.default_rng(200 + seed)
    name = ["stewart_beams", "head3prs", "exechon", "rus6"][seed % 4]
    design = pkmkit.load_design(name)
    k_link = 1e5 if name == "rus6" else None
    result = pkmkit.stiffness(design, k_link=k_link)
    point = rng.uniform(-0.2, 0.2, 3)  # platform frame
    wrench = rng.uniform(-100, 100, 6)  # fx fy fz mx my mz at the tool, world axes
    moved = deflection_of(result, wrench, point, 1.0, "tool")
    r = result.pose.rotation @ point  # centre → tool, world axes
    force, moment = wrench[:3], wrench[3:]
    book = np.concatenate([moment + np.cross(r, force), force])  # [m; f] at the centre
    twist = result.compliance @ book  # [θ; δ] at the centre
    expected = twist[3:] + np.cross(twist[:3], r)
    assert np.abs(moved.translation - expected).max() <= 1e-12 * np.abs(expected).max()
    assert np.abs(moved.rotation - twist[:3]).max() <= 1e-12 * np.abs(twist[:3]).max()


INVARIANT = ["stewart_beams", "head3prs", "exechon", "tricept", "hexaglide"]


@pytest.mark.parametrize("seed", range(20))
def test_renamed_and_reordered_legs_change_nothing(seed):
    rng = np.random.default_rng(300 + seed)
    design = pkmkit.load_design(INVARIANT[seed % len(INVARIANT)])
    order = rng.permutation(len(design.legs))
    legs = tuple(replace(design.legs[i], name=f"x{k}_{i}") for k, i in enumerate(order))
    shuffled = replace(design, legs=legs)
    k_link = 1e6 if design.name == "tricept" else None
    a, b = pkmkit.stiffness(design, k_link=k_link), pkmkit.stiffness(shuffled, k_link=k_link)
    assert np.abs(a.compliance - b.compliance).max() <= 1e-12 * np.abs(a.compliance).max()


def _translated(design, offset: np.ndarray):
    def moved(joint):
        return replace(joint, location=tuple(np.array(joint.location) + offset))

    legs = tuple(
        replace(
            leg,
            joints=tuple(moved(j) for j in leg.joints),
            beams=tuple(
                replace(
                    b, start=tuple(np.array(b.start) + offset), end=tuple(np.array(b.end) + offset)
                )
                for b in leg.beams
            ),
        )
        for leg in design.legs
    )
    pose = pkmkit.Pose(design.reference_pose.position + offset, design.reference_pose.rotation)
    return replace(design, legs=legs, reference_pose=pose)


@pytest.mark.parametrize("seed", range(20))
def test_a_translated_machine_has_the_same_stiffness(seed):
    """Moving every joint, beam and the reference pose by one offset (the base frame's
    origin elsewhere, upward so that the platform stays above the base plane) leaves K
    and C about the platform centre unchanged."""
    rng = np.random.default_rng(400 + seed)
    design = pkmkit.load_design(INVARIANT[seed % len(INVARIANT)])
    offset = np.array([*rng.uniform(-1, 1, 2), rng.uniform(0, 1)])
    k_link = 1e6 if design.name == "tricept" else None
    a = pkmkit.stiffness(design, k_link=k_link).compliance
    b = pkmkit.stiffness(_translated(design, offset), k_link=k_link).compliance
    assert np.abs(a - b).max() <= 1e-10 * np.abs(a).max()


_BAD = [float("nan"), float("inf"), -1.0, 0.0, "x", True, [1.0, 2.0], 1e9]
_KEYS = ["base_radius", "platform_radius", "home_height", "base_gap_deg", "platform_gap_deg"]


@pytest.mark.parametrize("seed", range(20))
def test_a_random_bad_value_is_refused_by_its_key(seed):
    rng = np.random.default_rng(500 + seed)
    document = copy.deepcopy(HEXAPOD)
    key = _KEYS[int(rng.integers(len(_KEYS)))]
    value = _BAD[int(rng.integers(len(_BAD)))]
    if key.endswith("_deg") and value in (0.0,):
        value = -1.0  # 0° is a valid gap
    document["architecture"][key] = value
    with pytest.raises(InvalidDesign) as info:
        design_from_dict(document)
    assert f"architecture.{key}" in str(info.value)


@pytest.mark.parametrize("seed", range(10))
def test_a_misspelt_key_gets_its_suggestion(seed):
    rng = np.random.default_rng(600 + seed)
    key = _KEYS[seed % len(_KEYS)]
    letters = list(key)
    i = int(rng.integers(1, len(letters) - 1))
    letters[i], letters[i + 1] = letters[i + 1], letters[i]  # a transposition
    typo = "".join(letters)
    if typo == key:
        typo = key + "s"
    document = copy.deepcopy(HEXAPOD)
    document["architecture"][typo] = document["architecture"].pop(key)
    with pytest.raises(InvalidDesign, match=f"did you mean '{key}'"):
        design_from_dict(document)
