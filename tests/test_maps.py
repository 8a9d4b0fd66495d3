"""Workspace maps: values against single poses, gaps, flags, files."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from pkmkit import analytic_stiffness
from pkmkit.design import Workspace
from pkmkit.outputs.maps import compute_map, save_map
from pkmkit.statics.result import DISPLAY_AXES


@pytest.fixture(scope="module")
def maps():
    from pkmkit import load_design

    return {
        name: compute_map(load_design(name), resolution=9, show_progress=False, eigenvalues=True)
        for name in ("rus6", "rus5p", "rus4p", "rus3p")
    }


def test_map_values_equal_single_pose_results(design, maps):
    m = maps[design.name]
    assert m.valid.all() and m.diagonal.shape == (9, 9, 6)
    for row, column in [(0, 0), (4, 4), (8, 2), (3, 7)]:
        result = analytic_stiffness(design, m.task_at(row, column, design))
        matrix = result.matrix_in(m.quantity, DISPLAY_AXES[m.quantity])
        np.testing.assert_allclose(
            m.diagonal[row, column],
            np.diag(matrix),
            rtol=1e-12,
            atol=1e-15 * np.abs(matrix).max(),  # a held direction: 0 against its rounding
        )
        np.testing.assert_allclose(
            m.eigenvalues[row, column],
            np.linalg.eigvalsh(matrix),
            rtol=1e-12,
            atol=1e-15 * np.abs(matrix).max(),
        )


def test_fig_6_4_setting(maps):
    m = maps["rus6"]
    assert m.grid_names == ("x", "y") and m.quantity == "stiffness"
    assert (m.u[0], m.u[-1], m.v[0], m.v[-1]) == (-0.03, 0.03, -0.03, 0.03)
    assert m.fixed == {"z": 0.68, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
    # Kz is smallest at the centre of the workspace (§6.2.3 on Fig. 6.4).
    kz = m.diagonal[:, :, 2]
    assert np.unravel_index(np.argmin(kz), kz.shape) == (4, 4)


def test_unreachable_points_are_gaps(tmp_path):
    from pkmkit import load_design

    design = load_design("rus6")
    wide = replace(design, workspace=Workspace({"x": (-0.5, 0.5), "y": (-0.03, 0.03)}, {"z": 0.68}))
    m = compute_map(wide, resolution=11, show_progress=False)
    assert 0 < m.valid.sum() < m.valid.size
    assert np.isnan(m.diagonal[~m.valid]).all() and np.isfinite(m.diagonal[m.valid]).all()
    assert sum(m.gaps.values()) == (~m.valid).sum() and "unreachable" in m.gaps
    npz, csv = save_map(m, tmp_path / "wide")
    data = np.load(npz)
    assert json.loads(str(data["metadata"]))["gaps"] == m.gaps
    np.testing.assert_array_equal(data["valid"], m.valid)
    rows = csv.read_text().splitlines()
    assert rows[0].startswith("x (m),y (m),valid,flagged,condition,K_x (N/m)")
    assert len(rows) == 1 + m.valid.size
    gap_row = next(r for r in rows[1:] if r.split(",")[2] == "0")
    assert gap_row.split(",")[5] == ""  # a gap is empty, never 0
    assert "weakest translational stiffness (N/m)" in rows[0]
    np.testing.assert_array_equal(data["translational"], m.translational)
    assert np.isnan(m.eigenvalues).all()  # not asked for: they mix N/m and N·m/rad


def test_flags_mark_near_singular_points(maps):
    from pkmkit import load_design

    design = load_design("rus6")
    limit = float(np.median(compute_map(design, resolution=5, show_progress=False).condition))
    m = compute_map(design, resolution=5, flag_limit=limit, show_progress=False)
    assert m.flagged.any() and not m.flagged.all()
    np.testing.assert_array_equal(m.flagged, m.condition > limit)
