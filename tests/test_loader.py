"""Design files: the bundled rus6 and every kind of bad file."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pkmkit import available_designs, load_design
from pkmkit.design import models_dir

RUS6_TEXT = (models_dir() / "rus6.toml").read_text(encoding="utf-8")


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


def test_design_format_doc_is_generated_from_the_schema():
    """docs/design-format.md is what the schema says (regenerate with
    scripts/generated_docs.py)."""
    from pkmkit.design.reference import format_reference
    from pkmkit.design.schema import SCHEMA

    doc = Path(__file__).resolve().parents[1] / "docs" / "design-format.md"
    assert doc.read_text(encoding="utf-8") == format_reference() + "\n"
    for table in SCHEMA:
        for key in table.keys:
            assert f"`{key.name}`" in doc.read_text(encoding="utf-8")
