"""Design files: the bundled rus6 and every kind of bad file."""

from __future__ import annotations

import math

import pytest

from pkmkit import InvalidDesign, UnknownMechanism, available_designs, load_design
from pkmkit.loader import models_dir

RUS6_TEXT = (models_dir() / "rus6.toml").read_text(encoding="utf-8")

# (case id, text to replace in rus6.toml, replacement, key named in the error, value shown)
BAD_DESIGNS = [
    ("missing-key", "base_radius = 0.15", "", "geometry.base_radius", "None"),
    ("missing-table", "[stiffness]\nk_act = 1000.0", "", "stiffness", "None"),
    ("wrong-type", "base_radius = 0.15", 'base_radius = "wide"', "geometry.base_radius", "wide"),
    (
        "zero-radius",
        "platform_radius = 0.06",
        "platform_radius = 0.0",
        "geometry.platform_radius",
        "0.0",
    ),
    ("negative-length", "link1_length = 0.46", "link1_length = -0.46", "link1_length", "-0.46"),
    ("infinite-length", "link2_length = 0.36", "link2_length = inf", "legs.link2_length", "inf"),
    ("nan-stiffness", "k_act = 1000.0", "k_act = nan", "stiffness.k_act", "nan"),
    ("negative-stiffness", "k_act = 1000.0", "k_act = -1000.0", "stiffness.k_act", "-1000.0"),
    ("branch-2", "branch = 1 ", "branch = 2 ", "branch", "2"),
    ("branch-float", "branch = 1 ", "branch = 1.0 ", "legs.branch", "1.0"),
    (
        "inconsistent-arrays",
        "link1_length = 0.46",
        "link1_length = [0.46, 0.46, 0.46]",
        "legs",
        "link1_length",
    ),
    (
        "pose-length",
        "position = [0.0, 0.0, 0.68]",
        "position = [0.0, 0.68]",
        "reference_pose.position",
        "0.68",
    ),
    ("unknown-leg-key", "branch = 1 ", "branch = 1\nbranchh = 1 ", "legs.branchh", "1"),
    ("malformed-toml", 'name = "rus6"', "name = ", "<file>", "not valid TOML"),
]


def _write(tmp_path, old, new):
    assert old in RUS6_TEXT, old
    path = tmp_path / "bad.toml"
    path.write_text(RUS6_TEXT.replace(old, new, 1), encoding="utf-8")
    return path


def test_bundled_designs_load():
    assert "rus6" in available_designs()
    design = load_design("rus6")
    assert design.n_legs == 6
    assert [leg.number for leg in design.legs] == [1, 2, 3, 4, 5, 6]
    degrees = [math.degrees(leg.base_angle) for leg in design.legs]
    assert degrees == pytest.approx([-42.883, 42.883, 77.117, 162.883, 197.117, 282.883])
    assert math.degrees(design.legs[3].platform_angle) == pytest.approx(142.34)
    assert design.reference_pose.position.tolist() == [0.0, 0.0, 0.68]
    assert design.actuator_stiffnesses.tolist() == [1000.0] * 6


def test_design_is_frozen():
    design = load_design("rus6")
    with pytest.raises(AttributeError):
        design.base_radius = 1.0  # type: ignore[misc]
    with pytest.raises(ValueError):
        design.base_points[0, 0] = 1.0


def test_load_by_path(tmp_path):
    path = tmp_path / "copy.toml"
    path.write_text(RUS6_TEXT, encoding="utf-8")
    assert load_design(str(path)).source == str(path)


@pytest.mark.parametrize(
    ("old", "new", "key", "shown"), [c[1:] for c in BAD_DESIGNS], ids=[c[0] for c in BAD_DESIGNS]
)
def test_bad_design_names_key_and_value(tmp_path, old, new, key, shown):
    path = _write(tmp_path, old, new)
    with pytest.raises(InvalidDesign) as info:
        load_design(path)
    message = str(info.value)
    assert key in info.value.key and shown in message and str(path) in message


def test_unknown_mechanism():
    with pytest.raises(UnknownMechanism) as info:
        load_design("rus7")
    assert "rus7" in str(info.value) and "rus6" in str(info.value)
    with pytest.raises(UnknownMechanism):
        load_design("/no/such/file.toml")
