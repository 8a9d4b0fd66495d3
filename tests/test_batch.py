"""The batched route (NumPy stacks and the compiled kernel) against single poses."""

from __future__ import annotations

import numpy as np
import pytest

from helpers.machines import random_reachable_tasks
from helpers.singular_poses import rus6_singular_yaw
from pkmkit import PinocchioMachine, analytic_stiffness, batch_stiffness, load_design, platform_pose
from pkmkit.batch.kernel import kernel_available
from pkmkit.statics.result import FREE_MOTION, UNREACHABLE

ENGINES = ["numpy", "kernel"]


def _engines(design):
    return ENGINES


def _rel(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.slow
@pytest.mark.parametrize("k_link", [None, 1e3, 1e6])
def test_batch_equals_single_pose(design, k_link):
    """Both engines equal the single-pose analytic route to 1e-12 relative, pose by pose."""
    tasks = np.array(random_reachable_tasks(design, 40, seed=4))
    for engine in _engines(design):
        batch = batch_stiffness(design, tasks, k_link, engine=engine, chunk_size=16)
        assert batch.valid.all()
        for i, task in enumerate(tasks):
            single = analytic_stiffness(design, task, k_link)
            assert _rel(batch.compliance[i], single.compliance) < 1e-12
            if single.stiffness is None:
                assert batch.stiffness is None
            else:
                assert _rel(batch.stiffness[i], single.stiffness) < 1e-12


def test_kernel_is_compiled():
    assert kernel_available(), "numba is a dependency: the compiled kernel must be there"


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
def test_bad_poses_are_masked_not_spread(engine):
    design = load_design("rus6")
    tasks = np.array(random_reachable_tasks(design, 6, seed=2))
    tasks[1] = [0, 0, 1.5, 0, 0, 0]  # unreachable
    tasks[3] = [0, 0, 0.68, 0, 0, np.radians(rus6_singular_yaw())]  # singular A
    tasks[4, 2] = np.nan  # not a pose
    batch = batch_stiffness(design, tasks, 1e5, engine=engine)
    assert batch.status.tolist() == [0, UNREACHABLE, 0, FREE_MOTION, UNREACHABLE, 0]
    assert batch.failures() == {"unreachable": 2, "free motion": 1}
    assert np.isnan(batch.compliance[~batch.valid]).all()
    assert np.isnan(batch.stiffness[~batch.valid]).all()
    for i in np.flatnonzero(batch.valid):
        single = analytic_stiffness(design, tasks[i], 1e5)
        assert _rel(batch.stiffness[i], single.stiffness) < 1e-12


@pytest.mark.slow
def test_passive_leg_masks(design_n):
    tasks = np.array(random_reachable_tasks(design_n, 3, seed=8))
    tasks[0, design_n.task_coordinates.index("z")] = -0.2
    batch = batch_stiffness(design_n, tasks, 1e4)
    assert batch.status.tolist() == [UNREACHABLE, 0, 0]
    single = analytic_stiffness(design_n, tasks[2], 1e4)
    assert _rel(batch.compliance[2], single.compliance) < 1e-12


def test_pinocchio_route_on_benchmark_poses():
    """The Pinocchio route, as the benchmark times it, equals the analytic one to 1e-12."""
    design = load_design("rus6")
    machine = PinocchioMachine(design)
    for task in random_reachable_tasks(design, 10, seed=9):
        ours = machine.stiffness(task, 1e5)
        book = analytic_stiffness(design, task, 1e5)
        assert _rel(ours.stiffness, book.stiffness) < 1e-12


@pytest.mark.parametrize("k_link", [None, 1e5])
def test_batched_pinocchio_route(design, k_link):
    """The batched Pinocchio route (exact seeds, rank-1 VJM, the passive leg closed on
    its URDF model for all poses at once) equals the analytic route, and masks a pose
    that a leg cannot reach."""
    from pkmkit.batch.pinocchio import PinocchioBatch

    tasks = np.array(random_reachable_tasks(design, 30, seed=12))
    tasks[5, design.task_coordinates.index("z")] = 1.5
    result = PinocchioBatch(PinocchioMachine(design)).stiffness(tasks, k_link)
    assert result.status[5] == UNREACHABLE and result.valid.sum() == 29
    for i in np.flatnonzero(result.valid):
        single = analytic_stiffness(design, tasks[i], k_link)
        assert _rel(result.compliance[i], single.compliance) < 1e-12
        # The checks see the same machine: B's transmission (through link 2, found
        # where the joints' axes meet) and the condition of A (or A·J_{n+1}).
        assert result.condition_B[i] == pytest.approx(single.condition_B, rel=1e-9)
        assert result.condition[i] == pytest.approx(single.condition_A, rel=1e-9)
        if single.stiffness is None:
            assert result.stiffness is None
        else:
            assert _rel(result.stiffness[i], single.stiffness) < 1e-12
        assert _rel(result.compliance[i], single.compliance) < 1e-12


def test_vjm_closed_form_equals_block_form():
    """With five passive columns, K = w wᵀ / (wᵀ S w) is the block method's answer."""
    from pkmkit.statics.vjm import virtual_joint_stiffness

    rng = np.random.default_rng(1)
    springs, passive = rng.normal(size=(6, 3)), rng.normal(size=(6, 5))
    compliances = np.array([1e-3, 2e-5, 3e-5])
    fast = virtual_joint_stiffness(springs, compliances, passive)
    block = virtual_joint_stiffness(springs, compliances, passive, method="block")
    assert _rel(fast, block) < 1e-10
    assert np.abs(fast @ passive).max() < 1e-12 * np.abs(fast).max()


@pytest.mark.slow
def test_engine_options_are_checked(design_n):
    """A wrong engine, or the kernel on a machine it does not handle, is a PkmError."""
    from pkmkit import InvalidParameter

    tasks = platform_pose(design_n)[1][None, :]
    with pytest.raises(InvalidParameter, match="engine"):
        batch_stiffness(design_n, tasks, engine="fortran")
    tricept = load_design("tricept")
    with pytest.raises(InvalidParameter, match="not a design the chain kernel handles"):
        batch_stiffness(tricept, platform_pose(tricept)[1][None, :], engine="kernel")
    assert batch_stiffness(design_n, tasks, engine="kernel").valid.all()


@pytest.mark.slow
@pytest.mark.parametrize("k_link", [None, 1e5])
def test_kernel_codes_equal_the_numpy_routes(design, k_link):
    """On poses around and beyond the workspace (unreachable, singular, NaN rows), the
    compiled kernel gives the NumPy route's status codes and condition numbers, and
    its matrices to 1e-12."""
    rng = np.random.default_rng(21)
    reference = platform_pose(design)[1]
    spread = np.array([0.2 if n in "xyz" else 0.6 for n in design.task_coordinates])
    tasks = reference + rng.uniform(-1, 1, (400, design.dof)) * spread
    tasks[7] = np.nan
    tasks[8, 0] = np.inf
    numpy = batch_stiffness(design, tasks, k_link, engine="numpy")
    assert numpy.valid.sum() > 100  # most poses are computed and compared
    kernel = batch_stiffness(design, tasks, k_link, engine="kernel")
    assert len(set(numpy.status.tolist())) >= 2  # the poses are not all alike
    np.testing.assert_array_equal(kernel.status, numpy.status)
    ok = numpy.valid
    for name in ("condition", "condition_B"):
        a, b = getattr(kernel, name), getattr(numpy, name)
        assert np.array_equal(np.isnan(a), np.isnan(b)) and np.array_equal(np.isinf(a), np.isinf(b))
        finite = np.isfinite(b)
        np.testing.assert_allclose(a[finite], b[finite], rtol=1e-9)
    for i in np.flatnonzero(ok):
        # Two roundings of an inverse differ by up to (condition number) × ε, and the
        # passive leg's Newton stops anywhere below 1e-15 of task residual: near a
        # singularity both grow with the condition number.
        tolerance = 1e-12 + 1e-14 * max(numpy.condition[i], numpy.condition_B[i])
        assert _rel(kernel.compliance[i], numpy.compliance[i]) < tolerance
        if numpy.stiffness is not None:
            assert _rel(kernel.stiffness[i], numpy.stiffness[i]) < tolerance
    assert np.isnan(kernel.compliance[~ok]).all()


def _pose_coordinates(rotation, position, reference):
    from pkmkit.spatial.pose import rotation_log

    return np.concatenate(
        [rotation_log(rotation @ reference.rotation.T), position - reference.position]
    )


@pytest.mark.parametrize("name", ["stewart", "hexaglide"])
def test_chain_kernel_second_order_first_step(name):
    """The chain kernel's first Newton step J⁻¹ψ − ½ J⁻¹ H(·,·) is of order two: for a
    pose offset halved, each leg's miss shrinks about 8 times (order three), where the
    linear step's shrinks 4 times; and it misses less than the linear step does."""
    from pkmkit.batch.chain_kernel import _first_steps
    from pkmkit.kinematics.screws import chain_forward_batch
    from pkmkit.spatial.pose import rotation_rpy

    design = load_design(name)
    reference = design.reference_pose
    first, curvature = _first_steps(design)
    assert _first_steps(design) is _first_steps(design)  # once per design object
    pairs = [(a, b) for a in range(6) for b in range(a, 6)]
    start = platform_pose(design)[1]

    def misses(task, i, leg):
        target = _pose_coordinates(rotation_rpy(*task[3:]), np.asarray(task[:3]), reference)
        linear = first[i] @ target
        bend = sum(curvature[i, k] * linear[a] * linear[b] for k, (a, b) in enumerate(pairs))
        found = []
        for step in (linear, linear - bend):
            q = np.zeros(len(leg.joints))
            q[list(leg.closing)] = step
            position, rotation, _ = chain_forward_batch(leg, q, reference)
            found.append(np.abs(_pose_coordinates(rotation, position, reference) - target).max())
        return np.array(found)

    for task in random_reachable_tasks(design, 4, seed=12):
        half = start + 0.5 * (np.asarray(task) - start)
        for i, leg in enumerate(design.legs):
            (linear, quadratic), (linear_half, quadratic_half) = (
                misses(task, i, leg),
                misses(half, i, leg),
            )
            assert quadratic < linear / 3
            assert 3 < linear / linear_half < 5.5 and quadratic / quadratic_half > 6


@pytest.mark.parametrize("name", ["rus5p", "rus4p", "rus3p"])
def test_passive_kernel_second_order_first_step(name):
    """The passive leg's second-order first step is of order two in the task offset
    (its miss shrinks about 8 times for an offset halved) and misses less than the
    linear step."""
    from pkmkit.batch.passive_kernel import _first_step
    from pkmkit.kinematics.screws import chain_forward_batch
    from pkmkit.spatial.task_space import task_values_batch

    design = load_design(name)
    leg, names = design.passive_leg, design.task_coordinates
    inverse, curvature, reference = _first_step(design)

    def misses(task):
        linear = inverse @ (task - reference)
        found = []
        pairs = [(a, b) for a in range(len(linear)) for b in range(a, len(linear))]
        bend = sum(curvature[k] * linear[a] * linear[b] for k, (a, b) in enumerate(pairs))
        for step in (linear, linear - bend):
            q = np.zeros(6)
            q[list(leg.real)] = step
            position, rotation, _ = chain_forward_batch(leg, q, design.reference_pose)
            found.append(np.abs(task_values_batch(position, rotation, names) - task).max())
        return np.array(found)

    for task in random_reachable_tasks(design, 4, seed=13):
        task = np.asarray(task)
        (linear, quadratic), (_, quadratic_half) = misses(task), misses(0.5 * (task + reference))
        assert quadratic < linear / 3 and quadratic / quadratic_half > 6


def test_pinocchio_batch_in_chunks_equals_one_chunk(monkeypatch):
    """The Pinocchio route split into chunks gives the same rows as in one go."""
    import pkmkit.batch.pinocchio as module

    design = load_design("rus5p")
    tasks = np.array(random_reachable_tasks(design, 7, seed=14))
    batch = module.PinocchioBatch(PinocchioMachine(design))
    whole = batch.stiffness(tasks, 1e5)
    monkeypatch.setattr(module, "CHUNK", 3)
    parts = batch.stiffness(tasks, 1e5)
    for name in ("stiffness", "compliance", "status", "condition", "condition_B", "tasks"):
        np.testing.assert_array_equal(getattr(parts, name), getattr(whole, name))


def test_second_order_step_applies_the_packed_curvature():
    """The compiled first step is M⁻¹δ − ½ M⁻¹ H(M⁻¹δ, M⁻¹δ) from the packed curvature,
    and the linear step alone where the correction exceeds half of it."""
    from pkmkit.batch.first_step import packed_curvature, second_order_step

    rng = np.random.default_rng(15)
    n = 5
    inverse, H = rng.normal(size=(n, n)), rng.normal(size=(n, n, n))
    H = 0.5 * (H + np.swapaxes(H, 1, 2))
    curvature = packed_curvature(inverse, H)
    assert curvature.shape == (15, n)
    for scale, expect_bend in ((1e-2, True), (1e2, False)):
        delta = scale * rng.normal(size=n)
        linear = inverse @ delta
        expected = linear - 0.5 * inverse @ np.einsum("kab,a,b->k", H, linear, linear)
        out = np.empty(n)
        second_order_step(inverse, curvature, delta, n, np.empty(n), out)
        np.testing.assert_allclose(out, expected if expect_bend else linear, rtol=1e-12)
