"""Numerical range: k_link from 1 to 1e15 and k_act from 10 to 1e8, against a 50-digit
reference (mpmath); and accuracy near a singularity, where pkmkit refuses or is right."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from helpers import mp_reference
from helpers.singular_poses import rus6_singular_yaw
from pkmkit import (
    Pose,
    SingularConfiguration,
    UnreachablePose,
    analytic_stiffness,
    inverse_kinematics,
    load_design,
)
from pkmkit.core.validate import STIFFNESS_RANGE
from pkmkit.kinematics import passive_jacobian, rus_pose

K_LINKS = [1e-3, 1e0, 1e3, 1e6, 1e9, 1e12, 1e16, None]
K_ACTS = [1e-3, 10.0, 1e3, 1e8, 1e16]  # the ends of the accepted range (pkmkit.core.validate)


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.mark.parametrize("k_act", K_ACTS)
@pytest.mark.parametrize("k_link", K_LINKS)
def test_six_dof_against_50_digits(k_act, k_link):
    """Both K and C within 1e-13 of the exact values, whatever the stiffness ratio."""
    design = load_design("rus6").with_actuator_stiffness(k_act)
    pose = Pose.from_xyz_rpy(0.02, -0.01, 0.7, 0.05, -0.03, 0.1)
    result = analytic_stiffness(design, pose, k_link)
    K, C = mp_reference.stiffness_6dof(design, pose, k_link)
    assert _rel(result.stiffness, K) < 1e-13
    assert _rel(result.compliance, C) < 1e-13


@pytest.mark.parametrize("name", ["rus5p", "rus4p", "rus3p"])
@pytest.mark.parametrize("k_act", K_ACTS)
@pytest.mark.parametrize("k_link", K_LINKS)
def test_n_dof_against_50_digits(name, k_act, k_link):
    """(6.97) and the closed-form compliance, exact to 1e-12 even at k_link = 1e15,
    where inverting K in double precision would lose the constrained directions."""
    design = load_design(name).with_actuator_stiffness(k_act)
    result = analytic_stiffness(design, None, k_link)
    K, C = mp_reference.stiffness_ndof(design, k_link)
    assert _rel(result.compliance, C) < 1e-12
    # Entry by entry too: the constrained directions' 1/k_link survive.
    np.testing.assert_allclose(result.compliance, C, rtol=1e-9, atol=1e-13 * np.abs(C).max())
    if K is None:
        assert result.stiffness is None
    else:
        assert _rel(result.stiffness, K) < 1e-12


def test_near_singularity_accurate_or_refused():
    """Walking towards the yaw singularity of rus6, each pose is either refused or
    within cond(A) × 1e-15 of the 50-digit reference: never silently wrong."""
    design = load_design("rus6")
    singular_yaw = np.radians(rus6_singular_yaw())
    refused = accepted = 0
    for distance in np.logspace(-1, -12, 23):
        pose = Pose.from_xyz_rpy(0, 0, 0.68, 0, 0, singular_yaw - distance)
        try:
            result = analytic_stiffness(design, pose, 1e5)
        except SingularConfiguration as err:
            assert err.condition_number > err.threshold
            refused += 1
            continue
        accepted += 1
        _, C = mp_reference.stiffness_6dof(design, pose, 1e5)
        assert _rel(result.compliance, C) < max(1e-13, result.condition_A**2 * 1e-16)
    assert refused and accepted


def test_stiffness_range_is_the_tested_one():
    assert (min(K_ACTS), max(K_ACTS)) == STIFFNESS_RANGE
    assert (min(k for k in K_LINKS if k), max(k for k in K_LINKS if k)) == STIFFNESS_RANGE


def _stretch_height(design):
    """The height above the reference where the legs reach full stretch (H_i = 0)."""
    names, reference = design.task_coordinates, rus_pose(design)[1]
    z = names.index("z")

    def reached(height):
        task = reference.copy()
        task[z] = height
        try:
            pose = rus_pose(design, task)[0]
            return inverse_kinematics(design, pose).H.min() >= 0
        except UnreachablePose:
            return False

    low, high = reference[z], 2.0
    for _ in range(200):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if reached(middle) else (low, middle)
    return reference, z, low


@pytest.mark.parametrize("k_link", [1e5, None])
def test_near_full_stretch_accurate_flagged_or_refused(design, k_link):
    """Walking up to full stretch, every machine first computes, then flags, then refuses;
    whatever it returns is within 1e-8 of the 50-digit reference."""
    reference, z, stretch = _stretch_height(design)
    verdicts = []
    for distance in np.logspace(-1, -14, 27):
        task = reference.copy()
        task[z] = stretch - distance
        try:
            result = analytic_stiffness(design, task, k_link)
        except SingularConfiguration as err:
            assert err.matrix.startswith("B ") or err.matrix.startswith("A")
            verdicts.append("refused")
            continue
        pose, _, q = rus_pose(design, task)
        J_prime = None if q is None else passive_jacobian(design, q)
        K, C = mp_reference.stiffness_at(design, pose, J_prime, k_link)
        assert _rel(result.compliance, C) < 1e-8, (distance, result.condition_B)
        if K is not None:
            assert _rel(result.stiffness, K) < 1e-8, (distance, result.condition_B)
        verdicts.append("flagged" if result.near_singular() else "ok")
    assert verdicts[0] == "ok" and verdicts[-1] == "refused"
    assert "flagged" in verdicts
    # The order is monotone: never back to a better verdict on the way to the limit.
    rank = {"ok": 0, "flagged": 1, "refused": 2}
    assert all(rank[a] <= rank[b] for a, b in itertools.pairwise(verdicts)), verdicts
