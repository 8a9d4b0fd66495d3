"""Table 6.1 reproduced from the model, against the numbers printed in the chapter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pkmkit import load_design
from pkmkit.outputs.tables import TABLE_K_LINKS, render_table, stiffness_table, table_json
from pkmkit.registry import reference_task

# Table 6.1 as printed (K_actuator = 1000 N·m/rad). Columns Kx Ky Kz (N/m), Kθx Kθy
# (N·m/rad); rows K_link = 10^3 ... 10^10 and rigid. Typed in from the chapter.
TABLE_6_1 = [
    ("3700.65", "3700.65", "10082.1", "18.1478", "18.1478"),
    ("6967.15", "6967.15", "18981.4", "34.1665", "34.1665"),
    ("7641.67", "7641.67", "20819.1", "37.4743", "37.4743"),
    ("7716.37", "7716.37", "21022.6", "37.8406", "37.8406"),
    ("7723.92", "7723.92", "21043.2", "37.8777", "37.8777"),
    ("7724.68", "7724.68", "21045.2", "37.8814", "37.8814"),
    ("7724.76", "7724.76", "21045.4", "37.8818", "37.8818"),
    ("7724.76", "7724.76", "21045.4", "37.8818", "37.8818"),
    ("7724.76", "7724.76", "21045.4", "37.8818", "37.8818"),
]
# The Kθz column as printed, which the stated geometry does not reproduce.
TABLE_6_1_KTHETA_Z = [
    "20.633",
    "38.8454",
    "42.6062",
    "43.0227",
    "43.0648",
    "43.069",
    "43.0694",
    "43.0695",
    "43.0695",
]


def _half_unit_of_last_digit(printed: str) -> float:
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    return 0.5 * 10.0**-decimals


@pytest.fixture(scope="module")
def table():
    return stiffness_table(load_design("rus6"))


def test_rows_are_table_6_1_rows(table):
    assert table.k_links == TABLE_K_LINKS
    assert table.k_links[0] == 1e3 and table.k_links[-2] == 1e10 and table.k_links[-1] is None
    assert table.axes == ("x", "y", "z", "rx", "ry", "rz")


@pytest.mark.parametrize("row", range(9))
@pytest.mark.parametrize("column", range(5))
def test_reproduces_printed_entry(table, row, column):
    """Each of the 45 numbers rounds to the printed digits."""
    printed = TABLE_6_1[row][column]
    ours = table.diagonals[row, column]
    assert abs(ours - float(printed)) <= _half_unit_of_last_digit(printed), (ours, printed)


def test_ktheta_z_differs_by_a_constant_ratio(table):
    """Kθz: our value, and the constant ratio of the printed column to it."""
    ours = table.diagonals[:, 5]
    # Our rigid value, from the geometry of the chapter (see docs/design-notes.md).
    assert ours[-1] == pytest.approx(42.5735, abs=5e-5)
    ratios = np.array([float(p) for p in TABLE_6_1_KTHETA_Z]) / ours
    # Each printed value has at least 5 significant digits: the rounding moves the
    # ratio by at most 2.5e-5 relative, so equal ratios agree to 5e-5.
    assert np.ptp(ratios) < 5e-5
    assert ratios.mean() == pytest.approx(1.0117, abs=5e-5)


def test_text_layout_and_note(table):
    design = load_design("rus6")
    text = render_table(stiffness_table(design, note=design.table_note))
    lines = text.splitlines()
    assert "Kx (N/m)" in lines[1] and "Kθz (N·m/rad)" in lines[1]
    assert lines[3].split()[:4] == ["1,000", "10³", "10⁰", "3,700.65"]
    assert lines[4].split()[1:3] == ["10⁴", "10¹"]
    assert lines[11].split()[1:3] == ["rigid", "—"]
    assert "-0" not in text and "e-" not in text  # noise prints as 0
    assert "discrepancy" in text and "Kθz" in text


def test_json_schema(table):
    document = table_json(table)
    assert set(document) == {
        "mechanism",
        "quantity",
        "axes",
        "units",
        "k_act",
        "k_act_unit",
        "k_link_unit",
        "pose",
        "rows",
    }
    assert document["k_act"] == 1000.0 and document["units"][0] == "N/m"
    assert document["pose"] == pytest.approx(list(reference_task(load_design("rus6"))))
    assert document["quantity"] == "stiffness"
    assert document["rows"][-1]["k_link"] is None
    assert all(len(r["diagonal"]) == 6 for r in document["rows"])
    assert all(math.isfinite(v) for r in document["rows"] for v in r["diagonal"])
