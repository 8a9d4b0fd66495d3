"""Stiffness indices in their own units: directional stiffness from the compliance
blocks, checked against loads applied to the machine."""

from __future__ import annotations

import json

import numpy as np
import pytest

import pkmkit
from helpers.machines import k_link_of
from pkmkit.analysis.deflection import deflection
from pkmkit.analysis.indices import stiffness_indices, stiffness_indices_batch
from pkmkit.cli import main
from pkmkit.registry import reference_task, stiffness

MACHINES = ["rus6", "rus5p", "rus4p", "rus3p", "stewart_beams", "tricept"]


@pytest.mark.slow
@pytest.mark.parametrize("name", MACHINES)
def test_indices_are_the_extremes_of_directional_stiffness(name):
    """A force f along u moves the platform centre by C_tt f: the stiffness along u is
    |f| over the displacement's component along u. Sampled directions fall between the
    weakest and the stiffest index, and the weakest direction realises it, under a real
    load through `deflection`."""
    design = pkmkit.load_design(name)
    result = stiffness(design, None, k_link=k_link_of(design))
    found = stiffness_indices(result.compliance)
    rng = np.random.default_rng(2)
    weak, stiff = found.translational
    for u in rng.normal(size=(200, 3)):
        u /= np.linalg.norm(u)
        moved = deflection(
            design, None, np.concatenate([100.0 * u, np.zeros(3)]), "platform", k_link_of(design)
        )
        k = 100.0 / (moved.translation @ u)
        assert weak * (1 - 1e-9) <= k <= stiff * (1 + 1e-9)
    u = found.translational_directions[:, 0]
    moved = deflection(
        design, None, np.concatenate([100.0 * u, np.zeros(3)]), "platform", k_link_of(design)
    )
    assert 100.0 / (moved.translation @ u) == pytest.approx(weak, rel=1e-9)
    axis = found.rotational_directions[:, 0]
    turned = deflection(
        design, None, np.concatenate([np.zeros(3), 10.0 * axis]), "platform", k_link_of(design)
    )
    assert 10.0 / (turned.rotation @ axis) == pytest.approx(found.rotational[0], rel=1e-9)


def test_rotational_indices_do_not_depend_on_the_point():
    result = stiffness(pkmkit.load_design("stewart_beams"))
    here = stiffness_indices(result.compliance)
    there = stiffness_indices(result.about([0.0, 0.05, -0.15])[1])
    np.testing.assert_allclose(there.rotational, here.rotational, rtol=1e-12)
    assert abs(there.translational[0] / here.translational[0] - 1) > 1e-3  # they do


def test_a_rigidly_held_direction_is_infinitely_stiff(capsys):
    """rus4p (x z roll pitch) holds y rigidly with rigid links: its stiffest translational
    index is inf (JSON null); with flexible links it is finite."""
    design = pkmkit.load_design("rus4p")
    rigid = stiffness_indices(stiffness(design).compliance)
    assert np.isinf(rigid.translational[1]) and np.isfinite(rigid.translational[0])
    assert abs(rigid.translational_directions[1, -1]) > 1 - 1e-9  # the stiffest is y
    assert np.isfinite(
        stiffness_indices(stiffness(design, None, k_link=1e5).compliance).translational[1]
    )
    task = [str(v) for v in reference_task(design)]
    task[2:] = [str(np.degrees(float(v))) for v in task[2:]]
    assert main(["stiffness", "rus4p", "--pose", *task, "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["indices"]["translational_N_per_m"][1] is None


@pytest.mark.parametrize("name", ["rus6", "rus3p", "stewart"])
def test_batched_and_map_indices_equal_the_single_pose_ones(name):
    design = pkmkit.load_design(name)
    tasks = reference_task(design)[None] + np.random.default_rng(1).uniform(
        -0.01, 0.01, (5, design.dof)
    )
    batch = pkmkit.batch_stiffness(design, tasks, k_link_of(design))
    found = stiffness_indices_batch(batch.compliance)
    from pkmkit.outputs.maps import map_values

    mapped = map_values(design, tasks, k_link_of(design), show_progress=False)
    for row, task in enumerate(tasks):
        single = stiffness_indices(stiffness(design, task, k_link=k_link_of(design)).compliance)
        np.testing.assert_allclose(found["translational"][row], single.translational, rtol=1e-9)
        np.testing.assert_allclose(found["rotational"][row], single.rotational, rtol=1e-9)
        np.testing.assert_allclose(mapped["translational"][row], single.translational, rtol=1e-9)
    nan = stiffness_indices_batch(np.full((2, 6, 6), np.nan))
    assert np.all(np.isnan(nan["translational"]))


def test_block_eigenvalue_extremes_against_lapack():
    """The compiled Jacobi extremes of both diagonal blocks equal LAPACK's on random
    symmetric matrices; a rank-2 block gives 0 at rounding level (a held direction); a
    block with a NaN is NaN and leaves the other block alone; stack shapes are kept."""
    from pkmkit.numerics.eigen3 import block_eigenvalue_extremes

    rng = np.random.default_rng(3)
    M = rng.normal(size=(4, 50, 6, 6))
    M = M @ np.swapaxes(M, -1, -2)
    found = block_eigenvalue_extremes(M)
    assert found.shape == (4, 50, 2, 2)
    for b, block in enumerate((M[..., :3, :3], M[..., 3:, 3:])):
        values = np.linalg.eigvalsh(block)
        scale = np.abs(values).max(axis=-1)
        for k, column in enumerate((0, 2)):
            assert np.all(np.abs(found[..., b, k] - values[..., column]) <= 1e-14 * scale)
    u = rng.normal(size=(3, 2))
    held = np.zeros((2, 6, 6))
    held[:, 3:, 3:] = u @ u.T
    held[:, :3, :3] = np.eye(3)
    held[1, 0, 1] = np.nan
    found = block_eigenvalue_extremes(held)
    top = np.linalg.eigvalsh(u @ u.T)[-1]
    assert abs(found[0, 1, 0]) <= 1e-15 * top and abs(found[0, 1, 1] - top) <= 1e-14 * top
    assert np.all(np.isnan(found[1, 0])) and np.allclose(found[1, 1], found[0, 1])
    np.testing.assert_array_equal(found[0, 0], [1.0, 1.0])
