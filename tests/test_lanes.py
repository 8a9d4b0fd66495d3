"""The chain kernel's lane loops: generated from formulas that also run on floats, so
the compiled loops are held to those formulas evaluated in plain Python; the tail's
pivoted inverse against NumPy's; non-finite task rows; and the loops compiled to SIMD
instructions (the kernels against Newton are in test_closed_legs.py)."""

from __future__ import annotations

import platform
import re
from pathlib import Path

import numpy as np
import pytest

import pkmkit
from pkmkit.batch.chain_kernel import chain_kernel_evaluate
from pkmkit.batch.kernel import kernel_available
from pkmkit.batch.lane_source import LANES, generated_source
from pkmkit.batch.lane_tail import POSE_ROWS, RES, inverse_frobenius
from pkmkit.batch.leg_classes import LEG_CRANK, closed_form_legs, leg_springs
from pkmkit.spatial.pose import rotation_rpy
from pkmkit.statics.result import OK, UNREACHABLE

pytestmark = pytest.mark.skipif(not kernel_available(), reason="numba is not installed")
numba = pytest.importorskip("numba")

ROOT = Path(__file__).parents[1]
CLOSED = ["stewart", "hexapod", "stewart_beams", "hexaglide", "rus6_chain", "rus6_beams"]


def test_the_generated_loops_are_current():
    path = ROOT / "src" / "pkmkit" / "batch" / "lanes_generated.py"
    assert path.read_text(encoding="utf-8") == generated_source(), (
        "run scripts/generated_kernels.py"
    )


def _block(design, seed=0, spread=0.03):
    """A block of poses near the reference (flat rows, as the kernel fills them)."""
    rng = np.random.default_rng(seed)
    tasks = pkmkit.platform_pose(design)[1] + rng.uniform(-1, 1, (LANES, 6)) * (
        [spread] * 3 + [3 * spread] * 3
    )
    poses = np.zeros(POSE_ROWS * LANES)
    for lane, task in enumerate(tasks):
        R = rotation_rpy(*task[3:])
        poses[lane : 9 * LANES : LANES] = R.ravel()
        poses[9 * LANES + lane : 12 * LANES : LANES] = task[:3]
        poses[12 * LANES + lane], poses[13 * LANES + lane] = design.length_scale, 1.0
    return tasks, poses


@pytest.mark.parametrize("name", CLOSED)
def test_compiled_legs_equal_their_formulas_on_floats(name):
    """The compiled loop does, lane by lane, the operations of the formulas run on
    Python floats, in the same order and without contraction: the same numbers, to
    the last bit (the libm functions are the same)."""
    from pkmkit.batch.closed_lanes import closed_block
    from pkmkit.batch.closed_legs import closed_leg, crank_angle, moving_work
    from pkmkit.batch.leg_classes import DIR, ORG

    design = pkmkit.load_design(name)
    kinds, pars, _ = closed_form_legs(design)
    c_line, moving, n_moving = leg_springs(design, 2e5)
    _, poses = _block(design)
    res = np.zeros(RES * LANES)
    compared = 0
    for leg, kind in enumerate(kinds):
        closed_block(
            kind, pars[leg], c_line[leg : leg + 1], moving[leg], n_moving[leg], poses, LANES, res, 0
        )
        par = [float(x) for x in pars[leg]]
        for lane in range(LANES):
            R = tuple(float(x) for x in poses[lane : 9 * LANES : LANES])
            p = tuple(float(x) for x in poses[9 * LANES + lane : 12 * LANES : LANES])
            crank = crank_angle(par, R, p) if kind == LEG_CRANK else (OK, 0.0, 1.0, 0.0)
            code, value, value_B, m, u, pS, q, cq, sq = closed_leg(
                kind, par, R, p, float(design.length_scale), crank
            )
            compliance = float(c_line[leg])
            d, o = tuple(par[DIR : DIR + 3]), tuple(par[ORG : ORG + 3])
            for s in range(n_moving[leg]):
                spring = [float(x) for x in moving[leg, s]]
                work = moving_work(kind, spring, u, pS, d, o, q, cq, sq)
                compliance = compliance + spring[8] * work * work
            expected = [code, value, value_B, compliance, *m, *u, *pS, q, cq, sq]
            got = res[lane::LANES][: len(expected)]
            assert got.tolist() == expected, (name, leg, lane)
            compared += 1
    assert compared == len(kinds) * LANES


def test_the_tails_inverse_is_the_inverse():
    """Gauss–Jordan in place, pivots chosen by selections, run on floats: X = (P M)⁻¹
    and P g, so X diag(P g) Xᵀ = M⁻¹ diag(g) M⁻ᵀ (what C needs) and ‖X‖_F = ‖M⁻¹‖_F,
    to κ ε against NumPy, on matrices that need row exchanges (a zero leading entry, a
    tiny one) and on random ones; inf for a singular matrix."""
    rng = np.random.default_rng(4)
    cases = [rng.normal(size=(6, 6)) for _ in range(20)]
    permuted = np.eye(6)[[3, 0, 5, 1, 4, 2]] + 1e-3 * rng.normal(size=(6, 6))
    permuted[0, 0] = 0.0
    tiny = rng.normal(size=(6, 6))
    tiny[0, 0] = 1e-14
    cases += [permuted, tiny]
    for M in cases:
        g = rng.uniform(0.5, 2.0, 6)
        value, X, Pg = inverse_frobenius(M.tolist(), g.tolist())
        X, Pg = np.array(X), np.array(Pg)
        inverse = np.linalg.inv(M)
        expected = inverse @ np.diag(g) @ inverse.T
        bound = 20 * np.linalg.cond(M) * np.finfo(float).eps
        got = X @ np.diag(Pg) @ X.T
        assert np.abs(got - expected).max() <= bound * np.abs(expected).max()
        assert sorted(Pg) == sorted(g)
        frobenius = np.linalg.norm(M) * np.linalg.norm(inverse)
        assert abs(value - frobenius) <= bound * frobenius
    singular = rng.normal(size=(6, 6))
    singular[5] = singular[0] + singular[1]
    singular[:, 5] = 0.0
    assert inverse_frobenius(singular.tolist(), [1.0] * 6)[0] == np.inf


def test_the_polynomial_sines_are_libms_to_two_units_in_the_last_place():
    """sin_cos against math.sin and math.cos on floats: angles of a platform, angles of
    many turns up to LARGE_ANGLE, multiples of π/4 (the quadrants' edges) and tiny ones."""
    import math

    from pkmkit.batch.lane_pose import LARGE_ANGLE, sin_cos

    rng = np.random.default_rng(6)
    angles = np.concatenate(
        [
            rng.uniform(-4.0, 4.0, 20_000),
            rng.uniform(-LARGE_ANGLE, LARGE_ANGLE, 5_000),
            np.arange(-64, 65) * math.pi / 4,
            [0.0, -0.0, 1e-300, 5e-324, -1e-8],
        ]
    )
    for x in angles:
        for got, exact in zip(sin_cos(float(x)), (math.sin(x), math.cos(x))):
            assert abs(got - exact) <= 2 * math.ulp(max(abs(exact), 1e-300)), x


def test_angles_past_the_polynomials_range_take_libm():
    """Rows with an angle of many turns (above LARGE_ANGLE) are rotated by libm, as the
    NumPy route rotates them: the same results, to rounding."""
    from pkmkit.batch.lane_pose import LARGE_ANGLE

    design = pkmkit.load_design("stewart")
    rng = np.random.default_rng(8)
    tasks = pkmkit.platform_pose(design)[1] + rng.uniform(-0.02, 0.02, (64, 6))
    turns = 2 * np.pi * np.round(4 * LARGE_ANGLE / (2 * np.pi))
    tasks[::2, 3] += turns  # every other row: roll + many whole turns
    _, C, status, *_ = chain_kernel_evaluate(design, tasks, None, 1e6)
    numpy = pkmkit.batch_stiffness(design, tasks, engine="numpy")
    assert (status == numpy.status).all() and (status == OK).all()
    assert np.abs(C - numpy.compliance).max() <= 1e-12 * np.abs(C).max()


@pytest.mark.parametrize("closed_forms", [True, False])
def test_non_finite_task_rows_are_refused_by_the_kernel(closed_forms):
    """The kernel marks non-finite rows itself (the batch runner leaves it to it): they
    are unreachable with NaN results, and the other rows are as without them."""
    design = pkmkit.load_design("stewart")
    rng = np.random.default_rng(2)
    tasks = pkmkit.platform_pose(design)[1] + rng.uniform(-0.02, 0.02, (40, 6))
    bad = tasks.copy()
    bad[[1, 17, 33], [0, 4, 5]] = [np.nan, np.inf, -np.inf]
    K, C, status, condition, cond_B = chain_kernel_evaluate(design, bad, None, 1e6, closed_forms)
    K0, C0, status0, *_ = chain_kernel_evaluate(design, tasks, None, 1e6, closed_forms)
    rows = [1, 17, 33]
    assert (status[rows] == UNREACHABLE).all()
    assert np.isnan(K[rows]).all() and np.isnan(C[rows]).all()
    assert np.isnan(condition[rows]).all() and np.isnan(cond_B[rows]).all()
    keep = np.setdiff1d(np.arange(40), rows)
    assert (status[keep] == status0[keep]).all() and (status0[keep] == OK).all()
    assert np.array_equal(K[keep], K0[keep]) and np.array_equal(C[keep], C0[keep])


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"), reason="x86 assembly")
def test_the_lane_loops_are_compiled_to_simd_instructions():
    """Packed double multiplies and square roots (SSE2's mulpd, sqrtpd, or their AVX
    forms) in the compiled loops of the rotations, the struts and the tail's inverse: a
    branch or a call on the pose in a loop body would leave them scalar."""
    from pkmkit.batch import lanes_generated as generated
    from pkmkit.batch.lane_tail import WORK

    par, line, poses = np.ones(40), np.ones(1), np.ones(POSE_ROWS * LANES)
    res, work = np.ones(6 * RES * LANES), np.ones(WORK * LANES)
    calls = {  # (each compiled again here, uncached: the three that show most)
        generated.pose_lanes: (poses, LANES),
        generated.strut_lanes: (par, line, poses, res, LANES, 0),
        generated.tail_inverse_lanes: (work, LANES),
    }
    for cached, args in calls.items():
        loop = numba.njit(error_model="numpy")(cached.py_func)  # not from the cache: its code
        loop(*args)
        assembly = loop.inspect_asm(loop.signatures[0])
        assert re.search(r"\bv?mulpd\b", assembly), cached.__name__
        if cached is not generated.pose_lanes:  # no √ in it
            assert re.search(r"\bv?sqrtpd\b", assembly), cached.__name__


def test_a_stream_that_reuses_its_arrays_gives_the_same_results():
    """iter_batches(reuse=True): the chain kernel writes every chunk into one set of
    arrays (the next chunk overwrites them), and the numbers are those of a batch."""
    design = pkmkit.load_design("stewart")
    rng = np.random.default_rng(9)
    tasks = pkmkit.platform_pose(design)[1] + rng.uniform(-0.03, 0.03, (25_000, 6))
    tasks[7] = np.nan
    whole = pkmkit.batch_stiffness(design, tasks, engine="kernel")
    parts = pkmkit.iter_batches(design, tasks, engine="kernel", chunk_size=10_000, reuse=True)
    seen, arrays = [], []
    for part in parts:
        seen.append((part.compliance.copy(), part.status.copy(), part.condition.copy()))
        arrays.append(part.compliance)
    assert np.shares_memory(arrays[0], arrays[1]) and np.shares_memory(arrays[1], arrays[2])
    C, status, condition = (np.concatenate(column) for column in zip(*seen))
    assert np.array_equal(C, whole.compliance, equal_nan=True)
    assert np.array_equal(status, whole.status) and status[7] == UNREACHABLE
    assert np.array_equal(condition, whole.condition, equal_nan=True)
    fresh = pkmkit.iter_batches(design, tasks, engine="kernel", chunk_size=10_000)
    first, second = next(fresh).compliance, next(fresh).compliance
    assert not np.shares_memory(first, second)
