"""The minimum dynamic stiffness map: each point is the frequency response of its pose,
below the static stiffness at the tool, and the report draws it."""

from __future__ import annotations

import numpy as np
import pytest

import pkmkit
from pkmkit.analysis.dynamic_map import dynamic_stiffness_map
from pkmkit.analysis.frf import AXES
from pkmkit.analysis.response import frequency_response
from pkmkit.analysis.workspace import workspace_grid
from pkmkit.spatial.reference_point import compliance_at


@pytest.fixture(scope="module")
def head():
    design = pkmkit.load_design("head3prs")
    return design, dynamic_stiffness_map(design, resolution=3, points=200)


def test_each_point_is_the_frequency_response_of_its_pose(head):
    """The map at the grid's centre and a corner equals frequency_response there (the
    same computation, 1e-12), every point is computed, and the model is the structure."""
    design, found = head
    tasks = workspace_grid(design, 3)[5]
    assert found.valid.all() and found.model == "structure"
    for row in (0, 4):
        response = frequency_response(design, tasks[row], points=200)
        minimum = response.minimum_dynamic_stiffness()
        expected = [minimum[axis][0] for axis in AXES]
        np.testing.assert_allclose(found.values.reshape(-1, 3)[row], expected, rtol=1e-12)


def test_the_dynamic_stiffness_lies_below_the_static_one(head):
    """min over ω of 1/|H_ii| ≤ 1/|H_ii(0)| = 1/C_ii at the tool (the response's static
    limit is the compliance: tests/test_structure_modes.py), at every point."""
    design, found = head
    tasks = workspace_grid(design, 3)[5]
    for row, task in enumerate(tasks):
        result = pkmkit.stiffness(design, task)
        r = result.pose.rotation @ np.asarray(design.tool.point)
        C = compliance_at(result.compliance, r)[3:, 3:]  # translational block, x y z
        static = 1.0 / np.diag(C)
        assert np.all(found.values.reshape(-1, 3)[row] <= static * (1 + 1e-9)), row
        assert np.all(found.values.reshape(-1, 3)[row] > 0)
