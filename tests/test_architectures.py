"""Parametric architectures: a hexapod given by its radii, gaps, height and stroke is
expanded into six U-P-S legs that every route takes, and its stiffness at the home pose
is the closed form of six two-force struts."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import tomllib

import pkmkit
from helpers.machines import CHAIN_FIXTURES
from pkmkit import InvalidDesign
from pkmkit.design import design_from_dict, models_dir
from pkmkit.errors import InvalidStudy
from pkmkit.study import load_study

HEXAPOD = tomllib.loads((models_dir() / "hexapod.toml").read_text(encoding="utf-8"))


def _ring(radius, centres, gap, z):
    angles = [math.radians(c + s * gap / 2) for c in centres for s in (-1, 1)]
    return np.array([[radius * math.cos(t), radius * math.sin(t), z] for t in angles])


def _closed_form(spec: dict, k_act: float, link: dict | None) -> np.ndarray:
    """K (book order, about the platform centre) of six struts, each a spring k_eff along
    its line: K = Σ k_eff j jᵀ with j = [r × u; u] (r from the platform centre to the S
    centre, u the strut's unit vector), k_eff the actuator in series with the axial
    compliance of the two tube halves, L/(E A)."""
    height = spec["home_height"]
    base = _ring(spec["base_radius"], (0, 120, 240), spec["base_gap_deg"], 0.0)
    tips = _ring(spec["platform_radius"], (60, 180, 300), spec["platform_gap_deg"], height)
    K = np.zeros((6, 6))
    centre = np.array([0.0, 0.0, height])
    for b in base:
        tip = tips[np.argmin(np.linalg.norm(tips - b, axis=1))]
        length = np.linalg.norm(tip - b)
        u = (tip - b) / length
        compliance = 1.0 / k_act
        if link is not None:
            inner = link["outer_diameter"] - 2 * link["wall"]
            area = math.pi / 4 * (link["outer_diameter"] ** 2 - inner**2)
            compliance += length / (link["E"] * area)
        j = np.concatenate([np.cross(tip - centre, u), u])
        K += np.outer(j, j) / compliance
    return K


def _random_hexapod(rng: np.random.Generator, with_link: bool) -> dict:
    document = copy.deepcopy(HEXAPOD)
    spec = document["architecture"]
    spec.update(
        base_radius=rng.uniform(0.3, 0.6),
        platform_radius=rng.uniform(0.1, 0.28),
        base_gap_deg=rng.uniform(6.0, 40.0),
        platform_gap_deg=rng.uniform(6.0, 40.0),
        home_height=rng.uniform(0.4, 0.9),
        stroke=[0.1, 3.0],
    )
    document["stiffness"]["k_act"] = rng.uniform(5e6, 5e7)
    if with_link:
        diameter = rng.uniform(0.03, 0.08)
        spec["link"].update(outer_diameter=diameter, wall=rng.uniform(0.002, diameter / 4))
    else:
        del spec["link"]
    return document


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("with_link", [False, True], ids=["rigid", "tubes"])
def test_hexapod_stiffness_is_the_closed_form_of_its_struts(seed, with_link):
    """For random architecture parameters, K at the home pose equals Σ k_eff j jᵀ to
    1e-12 (relative, Frobenius), by the screw route and by matrix structural analysis."""
    document = _random_hexapod(np.random.default_rng(seed), with_link)
    design = design_from_dict(document)
    expected = _closed_form(
        document["architecture"],
        document["stiffness"]["k_act"],
        document["architecture"].get("link"),
    )
    for method in ("screw", "msa"):
        K = pkmkit.stiffness(design, method=method).stiffness
        gap = np.linalg.norm(K - expected) / np.linalg.norm(expected)
        assert gap < 1e-12, (method, gap)


def test_the_bundled_hexapod_takes_every_route_and_command(tmp_path, capsys):
    """The bundled architecture design loads as a chain design of six U-P-S legs, and the
    commands take it: stiffness, deflection, modes, fk at its home strut lengths."""
    from pkmkit.cli import main

    design = pkmkit.load_design("hexapod")
    assert design.kind == "chain" and len(design.legs) == 6
    real = [j.name for j in design.legs[0].joints if j.role != "virtual"]
    assert real == ["u1", "u2", "slide", "s1", "s2", "s3"]
    assert design.reference_pose.position[2] == pytest.approx(0.6)
    pose = ["--pose", "0.01", "0", "0.6", "0", "0", "1"]
    assert main(["stiffness", "hexapod", *pose, "--json"]) == 0
    assert main(["deflection", "hexapod", *pose, "--wrench", "0", "0", "-500", "0", "0", "0"]) == 0
    assert main(["modes", "hexapod", *pose]) == 0
    home = [str(j.home) for leg in design.legs for j in leg.joints if j.name == "slide"]
    assert main(["fk", "hexapod", "--joints", *home, "--json"]) == 0
    out = capsys.readouterr().out
    assert '"pose": [0.0, 0.0, 0.6' in out.replace("6000000000000001", "6")


@pytest.mark.parametrize(
    "change, key, needle",
    [
        ({"base_raduis": 0.4}, "architecture.base_raduis", "did you mean 'base_radius'"),
        ({"kind": "octopod"}, "architecture.kind", "must be one of hexapod"),
        ({"stroke": [0.45, 0.5]}, "architecture.stroke", "at the home pose, outside"),
        ({"stroke": [0.9, 0.5]}, "architecture.stroke", "need 0 < shortest < longest"),
        ({"platform_gap_deg": 0.0}, "architecture.platform_gap_deg", "same platform joint"),
        ({"home_height": -0.6}, "architecture.home_height", "must be in"),
    ],
)
def test_bad_architectures_are_refused_by_key(change, key, needle):
    document = copy.deepcopy(HEXAPOD)
    document["architecture"].update(change)
    with pytest.raises(InvalidDesign, match=needle) as info:
        design_from_dict(document)
    assert info.value.key == key


def test_an_architecture_and_legs_together_are_refused():
    document = copy.deepcopy(HEXAPOD)
    document["leg"] = [{"name": "extra"}]
    with pytest.raises(InvalidDesign, match="either an \\[architecture\\]"):
        design_from_dict(document)


STUDY = """
name = "heights"
design = "{design}"

[parameters]
"{key}" = {{ values = [0.5, 0.7] }}

[evaluation]
resolution = 3
"""


def test_a_study_of_the_home_height_follows_the_redesigned_machines(tmp_path):
    """Varying architecture.home_height in a study gives the machines redesigned at those
    heights (the same K at their home poses), so the study's trend is theirs; and
    reference_pose.* is refused on chain designs, naming the architecture keys."""
    from pkmkit.study import evaluate_design

    path = tmp_path / "heights.toml"
    path.write_text(STUDY.format(design="hexapod", key="architecture.home_height"))
    study = load_study(path)
    stiffness = []
    for row, height in enumerate((0.5, 0.7)):
        redesigned = copy.deepcopy(HEXAPOD)
        redesigned["architecture"]["home_height"] = height
        by_hand = pkmkit.stiffness(design_from_dict(redesigned)).compliance
        varied = pkmkit.stiffness(study.design_for([height])).compliance
        assert np.array_equal(varied, by_hand)
        stiffness.append(1.0 / np.linalg.eigvalsh(by_hand[3:, 3:]).max())
        assert evaluate_design(study, row, [height])["status"] == "ok"
    rows = [evaluate_design(study, row, [h]) for row, h in enumerate((0.5, 0.7))]
    study_trend = np.sign(
        rows[1]["worst_translational_stiffness"] - rows[0]["worst_translational_stiffness"]
    )
    assert study_trend == np.sign(stiffness[1] - stiffness[0])
    for design in ("hexapod", "stewart"):
        path.write_text(STUDY.format(design=design, key="reference_pose.position[2]"))
        with pytest.raises(InvalidStudy, match="moves the platform frame, not the machine"):
            load_study(path)
    path.write_text(STUDY.format(design="hexapod", key="reference_pose.position[2]"))
    with pytest.raises(InvalidStudy, match=r"architecture\.home_height"):
        load_study(path)


def test_the_readme_hexapod_is_a_design():
    """The README's "your own hexapod" file loads, and equals the bundled hexapod but for
    its name, description, links, tool and masses."""
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    block = readme.split("## Your own hexapod", 1)[1].split("```toml\n", 1)[1].split("```")[0]
    design = design_from_dict(tomllib.loads(block))
    bundled = copy.deepcopy(HEXAPOD)
    for key in ("tool", "platform_mass"):
        del bundled[key]
    del bundled["architecture"]["link"]
    rigid = design_from_dict(bundled)
    assert np.array_equal(pkmkit.stiffness(design).compliance, pkmkit.stiffness(rigid).compliance)


TRICEPT = {
    "name": "tricept_by_architecture",
    "description": "the bundled tricept's numbers, given by its architecture",
    "architecture": {
        "kind": "tricept",
        "base_radius": 0.35,
        "platform_radius": 0.12,
        "home_height": 0.8,
        "stroke": [0.5, 1.2],
    },
    "stiffness": {"k_act": 2e7},
    "workspace": {"x": [-0.06, 0.06], "y": [-0.06, 0.06]},
}


@pytest.mark.parametrize("k_link", [None, 1e6])
def test_the_tricept_architecture_is_the_bundled_tricept(k_link):
    """The tricept kind with the bundled tricept's parameters gives the old chain file's
    K and C to 1e-12 at poses across its workspace, and its three task coordinates."""
    design = design_from_dict(copy.deepcopy(TRICEPT))
    old = pkmkit.load_design(CHAIN_FIXTURES / "tricept.toml")
    assert design.task_coordinates == old.task_coordinates == ("x", "y", "z")
    tasks = [None, [0.03, -0.02, 0.78], [-0.05, 0.04, 0.82]]
    for task in tasks:
        new, same = (
            pkmkit.stiffness(design, task, k_link=k_link),
            pkmkit.stiffness(old, task, k_link=k_link),
        )
        gap = np.linalg.norm(new.compliance - same.compliance) / np.linalg.norm(same.compliance)
        assert gap < 1e-12, (task, gap)
    with pytest.raises(InvalidDesign, match="did you mean 'tricept'"):
        design_from_dict(
            {**TRICEPT, "architecture": {**TRICEPT["architecture"], "kind": "tricpet"}}
        )


def test_a_study_of_the_platform_radius_is_the_redesigned_machines(tmp_path):
    """architecture.platform_radius in a study gives the machines redesigned with those
    radii: the same compliance at their home poses, and the study's trend of the weakest
    rotational stiffness is theirs (a wider platform holds rotations better)."""
    from pkmkit.study import evaluate_design

    path = tmp_path / "radii.toml"
    path.write_text(
        STUDY.format(design="hexapod", key="architecture.platform_radius").replace(
            "[0.5, 0.7]", "[0.15, 0.25]"
        )
    )
    study = load_study(path)
    weakest = []
    for radius in (0.15, 0.25):
        redesigned = copy.deepcopy(HEXAPOD)
        redesigned["architecture"]["platform_radius"] = radius
        by_hand = pkmkit.stiffness(design_from_dict(redesigned)).compliance
        assert np.array_equal(pkmkit.stiffness(study.design_for([radius])).compliance, by_hand)
        weakest.append(1.0 / np.linalg.eigvalsh(by_hand[:3, :3]).max())
    rows = [evaluate_design(study, row, [r]) for row, r in enumerate((0.15, 0.25))]
    trend = rows[1]["worst_rotational_stiffness"] - rows[0]["worst_rotational_stiffness"]
    assert np.sign(trend) == np.sign(weakest[1] - weakest[0]) == 1


def test_the_bundled_hexapod_study_varies_the_architecture():
    """studies/hexapod-layout.toml loads, has 16 designs, and each is the hexapod
    redesigned with its platform radius and home height."""
    from pkmkit.study.sampling import sample_parameters

    root = Path(__file__).resolve().parents[1]
    study = load_study(root / "studies" / "hexapod-layout.toml")
    rows = sample_parameters(study)
    assert len(rows) == 16
    radius, height = rows[5]
    redesigned = copy.deepcopy(HEXAPOD)
    redesigned["architecture"].update(platform_radius=radius, home_height=height)
    expected = pkmkit.stiffness(design_from_dict(redesigned)).compliance
    assert np.array_equal(pkmkit.stiffness(study.design_for([radius, height])).compliance, expected)
