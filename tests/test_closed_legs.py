"""The chain kernel's closed-form legs (U-P-S, S-P-U, P-U-S, P-S-U, R-U-S) against its
generic Newton: the same statuses, conditions and matrices on every bundled design it
handles and on random machines, legs of both kinds mixed."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import pkmkit
from helpers.machines import k_link_of
from helpers.random_legs import random_machine
from pkmkit.batch.chain_kernel import chain_kernel_applies, chain_kernel_evaluate
from pkmkit.batch.kernel import kernel_available
from pkmkit.batch.leg_classes import LEG_CRANK, LEG_GENERIC, LEG_SLIDE, LEG_STRUT, closed_form_legs
from pkmkit.design.chain import ChainDesign
from pkmkit.kinematics.chains import close_leg
from pkmkit.spatial.pose import rotation_rpy
from pkmkit.statics.result import OK, SINGULAR

pytestmark = pytest.mark.skipif(not kernel_available(), reason="numba is not installed")

EPS = np.finfo(float).eps
KERNEL_DESIGNS = [
    name
    for name in pkmkit.available_designs()
    if isinstance(d := pkmkit.load_design(name), ChainDesign) and chain_kernel_applies(d)
]


def _tasks(design, spread, count=600, seed=3):
    rng = np.random.default_rng(seed)
    reference = pkmkit.platform_pose(design)[1]
    return reference + rng.uniform(-1, 1, (count, 6)) * np.array([spread] * 3 + [3 * spread] * 3)


def _both(design, tasks, k_link, limit=1e6):
    return (
        chain_kernel_evaluate(design, tasks, k_link, limit, closed_forms=True),
        chain_kernel_evaluate(design, tasks, k_link, limit, closed_forms=False),
    )


def _assert_same_matrices(closed, newton, rows, their_rows=None):
    """K and C to 1e-12, or to 4 ε κ(K) where K is ill-conditioned: two roundings of an
    inverse differ by about κ ε (measured: at most 1.05 κ ε)."""
    for i, j in zip(rows, rows if their_rows is None else their_rows):
        K, C = newton[0][j], newton[1][j]
        tolerance = 1e-12 + 4 * EPS * np.linalg.cond(K)
        assert np.abs(closed[0][i] - K).max() <= tolerance * np.abs(K).max()
        assert np.abs(closed[1][i] - C).max() <= tolerance * np.abs(C).max()


def test_bundled_legs_are_recognised():
    expected = {"stewart": LEG_STRUT, "hexapod": LEG_STRUT, "stewart_beams": LEG_STRUT}
    expected |= {"hexaglide": LEG_SLIDE, "rus6_chain": LEG_CRANK}
    for name, kind in expected.items():
        assert closed_form_legs(pkmkit.load_design(name))[0].tolist() == [kind] * 6, name


@pytest.mark.parametrize("name", KERNEL_DESIGNS)
@pytest.mark.parametrize("spread", [0.02, 0.2])
def test_closed_forms_equal_newton_on_bundled_designs(name, spread):
    """Inside the workspace and far beyond it (0.2 m, 0.6 rad: unreachable, out of range
    and singular poses), every status and condition is Newton's, K and C too."""
    design = pkmkit.load_design(name)
    tasks = _tasks(design, spread)
    for k_link in (None, k_link_of(design)):
        closed, newton = _both(design, tasks, k_link)
        np.testing.assert_array_equal(closed[2], newton[2])
        if spread > 0.1:
            assert len(set(newton[2].tolist())) >= 2  # not all poses alike
        for index in (3, 4):
            np.testing.assert_allclose(closed[index], newton[index], rtol=1e-9)
        _assert_same_matrices(closed, newton, np.flatnonzero(newton[2] == OK)[::7])
    # and the NumPy screw route, which shares none of the kernel's code
    rows = np.flatnonzero(newton[2] == OK)[:40]
    numpy = pkmkit.batch_stiffness(design, tasks[rows], k_link_of(design), engine="numpy")
    assert numpy.valid.all()
    _assert_same_matrices(closed, (numpy.stiffness, numpy.compliance), rows, np.arange(len(rows)))


@pytest.mark.parametrize("name", ["stewart", "hexaglide", "rus6_chain"])
def test_closing_condition_of_the_dual_basis_is_the_inverse(name):
    """Below 6 (the least Frobenius condition of six unit rows) every leg's closing check
    fails, so the kernel reports the first leg's value: from the dual basis, equal to
    Newton's LU inverse. Turning the legs round puts each leg first."""
    design = pkmkit.load_design(name)
    tasks = _tasks(design, 0.03, count=200)
    for turn in range(len(design.legs)):
        legs = design.legs[turn:] + design.legs[:turn]
        turned = dataclasses.replace(design, legs=legs)
        closed, newton = _both(turned, tasks, None, limit=5.99)
        assert (closed[2] == SINGULAR).all() and (newton[2] == SINGULAR).all()
        np.testing.assert_allclose(closed[3], newton[3], rtol=1e-12)
        assert (closed[3] >= 6 - 1e-9).all()


def _reached_by_continuation(design, task, leg_index) -> bool:
    """The leg closes on ``task`` when walked there from the reference in small steps."""
    leg, reference = design.legs[leg_index], pkmkit.platform_pose(design)[1]
    q = None
    for t in np.linspace(0.05, 1.0, 20):
        step = reference + t * (task - reference)
        q, residual, _ = close_leg(
            leg, design.reference_pose, step[None, :3], rotation_rpy(*step[3:])[None], q
        )
        if not residual[0] < 1e-12:
            return False
    return True


@pytest.mark.parametrize("seed", range(6))
def test_closed_forms_equal_newton_on_random_machines(seed):
    """Random machines of the five leg kinds. Where Newton from the reference fails
    (a crank that turns 0.6 rad, say), the closed form still reaches the pose; a walk from
    the reference in small steps confirms it is the same assembly mode."""
    design = random_machine(seed)
    tasks = _tasks(design, 0.01, count=400, seed=seed)
    closed, newton = _both(design, tasks, 1e5)
    same = closed[2] == newton[2]
    assert same.mean() > 0.9
    for i in np.flatnonzero(~same)[:3]:
        assert closed[2][i] == OK and newton[2][i] != OK
        failing = [k for k in range(6) if not _reached_by_continuation(design, tasks[i], k)]
        assert not failing, f"pose {i}: legs {failing} do not reach it"
    for index in (3, 4):
        np.testing.assert_allclose(closed[index][same], newton[index][same], rtol=1e-9)
    _assert_same_matrices(closed, newton, np.flatnonzero(same & (newton[2] == OK))[::5])


def test_a_machine_mixes_closed_form_and_newton_legs():
    """A leg whose U axes are not square keeps Newton; the rest are closed forms, and the
    machine's results are Newton's throughout."""
    design = random_machine(11, ("UPS", "PUS", "RUS", "SPU", "PSU", "UPS"))
    leg = design.legs[0]
    outer, inner = np.array(leg.joints[0].axis), np.array(leg.joints[1].axis)
    skewed = inner + 0.2 * outer  # 79° from the outer axis
    joint = dataclasses.replace(leg.joints[1], axis=tuple(skewed / np.linalg.norm(skewed)))
    leg = dataclasses.replace(leg, joints=(leg.joints[0], joint, *leg.joints[2:]))
    design = dataclasses.replace(design, legs=(leg, *design.legs[1:]))
    kinds = closed_form_legs(design)[0].tolist()
    assert kinds == [LEG_GENERIC, LEG_SLIDE, LEG_CRANK, LEG_STRUT, LEG_SLIDE, LEG_STRUT]
    tasks = _tasks(design, 0.01, count=300, seed=11)
    closed, newton = _both(design, tasks, None)
    np.testing.assert_array_equal(closed[2], newton[2])
    assert (newton[2] == OK).mean() > 0.5
    _assert_same_matrices(closed, newton, np.flatnonzero(newton[2] == OK)[::5])
