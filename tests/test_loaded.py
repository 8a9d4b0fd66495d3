"""The loaded equilibrium and the loaded stiffness, against finite differences of the
equilibrium itself and the Hessian of the potential energy."""

from __future__ import annotations

import numpy as np
import pytest

import pkmkit
from pkmkit.analysis.loaded import _Leg, loaded_equilibrium
from pkmkit.screw import screw_stiffness
from pkmkit.spatial.pose import BOOK_AXES, CARTESIAN_AXES, Pose, rotation_log

CASES = [("stewart", None), ("stewart_beams", None), ("hexaglide", None), ("tricept", 1e6)]
LOAD = np.array([300.0, -150.0, -4000.0, 30.0, -20.0, 10.0])  # N, N·m at the centre


def _design(name):
    return pkmkit.load_design(name).with_actuator_stiffness(1e6)


def _difference(a: Pose, b: Pose) -> np.ndarray:
    """The twist [θ; δ] from b to a (rotation about the centre, world axes)."""
    return np.concatenate([rotation_log(a.rotation @ b.rotation.T), a.position - b.position])


@pytest.mark.parametrize("name, k_link", CASES)
def test_unloaded_it_is_the_virtual_joint_method(name, k_link):
    design = _design(name)
    found = loaded_equilibrium(design, None, np.zeros(6), k_link)
    K = screw_stiffness(design, None, k_link).stiffness
    assert np.linalg.norm(found.stiffness - K) / np.linalg.norm(K) < 1e-10
    assert np.abs(found.displacement).max() == 0.0


@pytest.mark.slow
@pytest.mark.parametrize("name, k_link", [("hexaglide", None), ("tricept", 1e6)])
def test_loaded_stiffness_is_the_derivative_of_the_equilibrium(name, k_link):
    """Central differences of the equilibrium pose under load increments along each
    axis give K_loaded⁻¹ to 1e-6; the load changes K measurably."""
    design = _design(name)
    base = loaded_equilibrium(design, None, LOAD, k_link)
    unloaded = screw_stiffness(design, None, k_link).stiffness
    assert np.linalg.norm(base.stiffness - unloaded) / np.linalg.norm(unloaded) > 1e-4
    scale = np.abs(LOAD).max() * 1e-4
    columns = []
    for axis in range(6):
        step = np.zeros(6)
        step[axis] = scale
        ahead = loaded_equilibrium(design, None, LOAD + step, k_link).pose
        behind = loaded_equilibrium(design, None, LOAD - step, k_link).pose
        columns.append(_difference(ahead, behind) / (2 * scale))
    measured = np.array(columns).T  # d pose / d load (cartesian load order)
    columns_in_book = [BOOK_AXES.index(axis) for axis in CARTESIAN_AXES]
    expected = np.linalg.inv(base.stiffness)[:, columns_in_book]
    assert np.linalg.norm(measured - expected) / np.linalg.norm(expected) < 1e-6


@pytest.mark.slow
def test_loaded_stiffness_is_the_hessian_of_the_energy():
    """A force at the platform centre is conservative: Π = Σ E_legs − f·p is stationary
    at the equilibrium, and its Hessian (central differences over small twists, which at
    a stationary point do not depend on the coordinates) is the loaded stiffness."""
    design = _design("stewart")
    force = np.array([400.0, -300.0, -5000.0])
    found = loaded_equilibrium(design, None, np.concatenate([force, np.zeros(3)]))
    _, _, solution = pkmkit.kinematics.chains.chain_pose(design, found.unloaded)
    legs = [_Leg(design, leg, q[0], None) for leg, q in zip(design.legs, solution.q)]

    def energy(pose: Pose) -> float:
        total = 0.0
        for item in legs:
            item.solve(pose)
            stretch = item.q[item.free] - item.q_rest[item.free]
            total += 0.5 * float(np.sum(item.k * stretch**2))
        return total - float(force @ pose.position)

    h = 2e-5
    H = np.zeros((6, 6))
    for i in range(6):
        for j in range(i, 6):
            values = []
            for si, sj in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                twist = np.zeros(6)
                twist[i] += si * h
                twist[j] += sj * h
                values.append(energy(found.pose.moved(twist)))
            H[i, j] = H[j, i] = (values[0] - values[1] - values[2] + values[3]) / (4 * h * h)
    K = 0.5 * (found.stiffness + found.stiffness.T)
    assert np.linalg.norm(H - K) / np.linalg.norm(K) < 1e-4
    assert np.linalg.norm(found.stiffness - found.stiffness.T) / np.linalg.norm(K) < 1e-8


@pytest.mark.slow
def test_loads_beyond_the_machine_are_refused():
    design = _design("rus6_chain")
    with pytest.raises(pkmkit.UnreachablePose, match="load"):
        loaded_equilibrium(design, None, LOAD * 10, 1e6)
    with pytest.raises(pkmkit.InvalidParameter, match="rigid"):
        loaded_equilibrium(pkmkit.load_design("tricept"), None, LOAD, None)
    with pytest.raises(pkmkit.InvalidParameter, match="chain designs"):
        loaded_equilibrium(pkmkit.load_design("rus6"), None, LOAD)
