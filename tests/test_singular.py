"""Every route refuses and flags the same singular poses: the checks of pkmkit.numerics.linalg
are the only ones, whichever route (single-pose, batched, compiled) calls them."""

from __future__ import annotations

import numpy as np
import pytest

from helpers.singular_poses import rus6_boundary_height, rus6_singular_yaw
from pkmkit import (
    PinocchioMachine,
    SingularConfiguration,
    analytic_stiffness,
    batch_stiffness,
    load_design,
)
from pkmkit.batch.kernel import kernel_available
from pkmkit.batch.pinocchio import PinocchioBatch
from pkmkit.errors import FreeMotion
from pkmkit.statics.result import DEFAULT_FLAG_LIMIT, FREE_MOTION, SINGULAR

K_LINK = 1e5


@pytest.fixture(scope="module")
def rus6():
    design = load_design("rus6")
    return design, PinocchioMachine(design)


def _batched(design, machine, tasks):
    """The three batched routes on the same task rows."""
    routes = {"numpy": batch_stiffness(design, tasks, K_LINK, engine="numpy")}
    if kernel_available():
        routes["kernel"] = batch_stiffness(design, tasks, K_LINK, engine="kernel")
    routes["pinocchio batch"] = PinocchioBatch(machine).stiffness(tasks, K_LINK)
    return routes


def test_b_singular_pose_is_refused_by_all_five_routes(rus6):
    """At rus6's full-stretch height (b_i1 → 0 for every leg), each route refuses: the
    single-pose routes with the same exception, matrix, leg and condition number (to
    rounding), the batched ones with status SINGULAR and the same condition of B."""
    design, machine = rus6
    task = [0.0, 0.0, rus6_boundary_height(), 0.0, 0.0, 0.0]
    refusals = []
    for route in (analytic_stiffness, lambda d, t, k: machine.stiffness(t, k)):
        with pytest.raises(SingularConfiguration) as info:
            route(design, task, K_LINK)
        refusals.append(info.value)
    first, second = refusals
    assert (first.matrix, first.leg, first.threshold) == (second.matrix, second.leg, 1e6)
    assert first.matrix.startswith("B ")
    assert second.condition_number == pytest.approx(first.condition_number, rel=1e-6)
    batched = _batched(design, machine, np.array([task]))
    assert len(batched) == 3 or not kernel_available()
    for name, result in batched.items():
        assert result.status.tolist() == [SINGULAR], name
        assert result.condition_B[0] == pytest.approx(first.condition_number, rel=1e-6), name
        assert np.all(np.isnan(result.compliance)), name


def _paths():
    """Poses walking to the full-stretch boundary and to the yaw singularity of A."""
    stretch = rus6_boundary_height() - np.logspace(-1, -13, 40)
    yaw = np.radians(rus6_singular_yaw()) - np.logspace(-1, -13, 40)
    rows = [[0, 0, z, 0, 0, 0] for z in stretch] + [[0, 0, 0.68, 0, 0, y] for y in yaw]
    return np.array(rows, dtype=float)


def test_all_routes_flag_and_refuse_the_same_poses(rus6):
    """Along paths into B and A singularities, the single-pose analytic and Pinocchio
    routes and the three batched routes agree pose by pose on refused (a leg's
    singularity: SINGULAR; A's: FREE_MOTION) and flagged (condition numbers above 10³),
    except where a measure is within 10⁻⁶ of a limit."""
    design, machine = rus6
    tasks = _paths()
    verdicts = {}
    margin = np.zeros(len(tasks), bool)
    for name, route in (
        ("analytic", lambda t: analytic_stiffness(design, t, K_LINK)),
        ("pinocchio", lambda t: machine.stiffness(t, K_LINK)),
    ):
        verdict = []
        for row, task in enumerate(tasks):
            try:
                result = route(task)
            except SingularConfiguration as err:
                verdict.append("free motion" if isinstance(err, FreeMotion) else "refused")
                margin[row] |= abs(err.condition_number / err.threshold - 1) < 1e-6
                continue
            verdict.append("flagged" if result.near_singular(DEFAULT_FLAG_LIMIT) else "ok")
            for value in (result.condition_A, result.condition_B):
                margin[row] |= abs(value / DEFAULT_FLAG_LIMIT - 1) < 1e-6
        verdicts[name] = verdict
    for name, result in _batched(design, machine, tasks).items():
        flagged = result.flagged(DEFAULT_FLAG_LIMIT)
        verdicts[name] = [
            "refused"
            if s == SINGULAR
            else "free motion"
            if s == FREE_MOTION
            else "flagged"
            if f
            else "ok"
            for s, f in zip(result.status, flagged)
        ]
    reference = verdicts["analytic"]
    assert set(reference) == {"ok", "flagged", "refused", "free motion"}
    for name, verdict in verdicts.items():
        disagree = [r for r in range(len(tasks)) if verdict[r] != reference[r] and not margin[r]]
        assert not disagree, (
            name,
            [(tasks[r].tolist(), verdict[r], reference[r]) for r in disagree],
        )
