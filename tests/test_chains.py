"""Chain designs: the chapter's machines as joint chains, a Gough–Stewart platform
against its closed form, closed-loop forward kinematics, and the bundled files."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import tomllib

import pkmkit
from helpers.machines import assert_same_text_but_rounding, k_link_of, random_reachable_tasks
from pkmkit import Pose, load_design
from pkmkit.design.chain import ChainDesign
from pkmkit.kinematics.chains import chain_pose, close_chains, forward_kinematics
from pkmkit.screw import screw_stiffness
from pkmkit.spatial.pose import rodrigues, rotation_log

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures" / "chains"
CHAPTER = ["rus6", "rus5p", "rus4p", "rus3p"]
OTHERS = ["stewart", "stewart_beams", "rus6_beams", "hexaglide", "tricept", "head3prs", "exechon"]


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.mark.parametrize("name", CHAPTER)
@pytest.mark.parametrize("k_link", [None, 1e3, 1e5, 1e9])
def test_chapter_machines_as_chains_equal_the_analytic_route(name, k_link):
    """The same machines written as chains give the analytic K and C to 1e-12 relative,
    at the reference and at random poses, rigid and flexible."""
    design, chains = load_design(name), load_design(f"{name}_chain")
    assert isinstance(chains, ChainDesign) and chains.task_coordinates == design.task_coordinates
    tasks = [pkmkit.platform_pose(design)[1], *random_reachable_tasks(design, 4, seed=11)]
    for task in tasks:
        book = pkmkit.analytic_stiffness(design, task, k_link)
        ours = screw_stiffness(chains, task, k_link)
        assert _rel(ours.compliance, book.compliance) < 1e-12
        if book.stiffness is None:
            assert ours.stiffness is None
        else:
            assert _rel(ours.stiffness, book.stiffness) < 1e-12
        np.testing.assert_allclose(ours.pose.position, book.pose.position, atol=1e-12)
        assert ours.condition_A == pytest.approx(book.condition_A, rel=1e-9)


def _stewart_reference_K(design, pose: Pose) -> np.ndarray:
    """K = Jᵀ diag(k) J, rows of J the unit leg vectors u_i and their moments
    (p_i − P) × u_i about the platform centre (book order [m; f])."""
    reference = design.reference_pose
    rows = []
    for leg in design.legs:
        base = np.array(leg.joints[0].location)  # the universal joint
        tip = np.array(leg.joints[-1].location)  # the spherical joint, reference pose
        local = reference.rotation.T @ (tip - reference.position)
        point = pose.position + pose.rotation @ local
        u = (point - base) / np.linalg.norm(point - base)
        rows.append(np.concatenate([np.cross(point - pose.position, u), u]))
    J = np.array(rows)
    return J.T @ (design.k_act * J)


@pytest.mark.parametrize(
    "offset",
    [(0, 0, 0, 0, 0, 0), (0.03, -0.02, 0.05, 4, -3, 6), (-0.04, 0.01, -0.06, -5, 2, -8)],
    ids=["reference", "displaced", "tilted"],
)
def test_gough_stewart_equals_its_closed_form(offset):
    design = load_design("stewart")
    x, y, z, roll, pitch, yaw = offset
    pose = Pose.from_xyz_rpy(
        x, y, design.reference_pose.position[2] + z, *np.radians([roll, pitch, yaw])
    )
    result = screw_stiffness(design, pose)
    expected = _stewart_reference_K(design, pose)
    assert _rel(result.stiffness, expected) < 1e-12
    np.testing.assert_allclose(result.compliance @ result.stiffness, np.eye(6), atol=1e-9)


@pytest.mark.parametrize("name", OTHERS)
def test_closed_loop_forward_kinematics_inverts_the_inverse(name):
    """IK then FK returns the pose, with a residual under 1e-12 (m, rad)."""
    design = load_design(name)
    rng = np.random.default_rng(5)
    reference = pkmkit.platform_pose(design)[1]
    for _ in range(3):
        task = reference + rng.uniform(-0.02, 0.02, reference.size)
        pose, _, solution = chain_pose(design, task)
        actuated = np.concatenate(
            [q[0, leg.indices("actuated")] for leg, q in zip(design.legs, solution.q)]
        )
        found, residual = forward_kinematics(design, actuated)
        assert residual <= 1e-12
        np.testing.assert_allclose(found.position, pose.position, atol=1e-10)
        np.testing.assert_allclose(found.rotation, pose.rotation, atol=1e-10)


def _closed_loop_jacobian_fd(design, actuated, h=1e-6):
    """d(platform twist)/d(actuated joints), by central differences of the FK."""
    columns = []
    for k in range(actuated.size):
        step = np.zeros_like(actuated)
        step[k] = h
        ahead, _ = forward_kinematics(design, actuated + step)
        behind, _ = forward_kinematics(design, actuated - step)
        rotation = rotation_log(ahead.rotation @ behind.rotation.T) / (2 * h)
        columns.append(np.concatenate([rotation, (ahead.position - behind.position) / (2 * h)]))
    return np.array(columns).T


@pytest.mark.parametrize("name", ["stewart", "hexaglide"])
def test_compliance_equals_finite_differences_of_the_forward_kinematics(name):
    """With rigid links each actuator's compliance 1/k maps through the closed-loop
    Jacobian: C = J_c diag(1/k) J_cᵀ, J_c from central differences of the FK."""
    design = load_design(name)
    task = pkmkit.platform_pose(design)[1] + np.array([0.01, -0.01, 0.02, 0.03, -0.02, 0.04])
    pose, _, solution = chain_pose(design, task)
    actuated = np.concatenate(
        [q[0, leg.indices("actuated")] for leg, q in zip(design.legs, solution.q)]
    )
    J_c = _closed_loop_jacobian_fd(design, actuated)
    expected = J_c @ np.diag(1.0 / design.actuator_stiffnesses) @ J_c.T
    assert _rel(screw_stiffness(design, pose).compliance, expected) < 1e-6


def test_tricept_is_rigid_in_its_constrained_directions():
    """Three task coordinates: with rigid links the compliance has rank 3 and no finite
    stiffness; flexible links make it full rank."""
    design = load_design("tricept")
    rigid = screw_stiffness(design)
    assert rigid.stiffness is None
    singular = np.linalg.svd(rigid.compliance, compute_uv=False)
    assert np.sum(singular > 1e-12 * singular[0]) == 3
    flexible = screw_stiffness(design, None, 1e6)
    np.testing.assert_allclose(flexible.compliance @ flexible.stiffness, np.eye(6), atol=1e-8)


@pytest.mark.slow
def test_batched_screw_route_equals_single_poses():
    design = load_design("hexaglide")
    tasks = pkmkit.platform_pose(design)[1] + np.random.default_rng(2).uniform(-0.02, 0.02, (6, 6))
    tasks[3, 2] = 5.0  # out of reach
    batch = pkmkit.batch_stiffness(design, tasks)
    assert batch.status.tolist() == [0, 0, 0, 1, 0, 0]
    for row in (0, 5):
        single = screw_stiffness(design, tasks[row])
        assert _rel(batch.stiffness[row], single.stiffness) < 1e-12
    assert close_chains(design, tasks).reached.tolist() == [True] * 3 + [False] + [True] * 2


def test_rotation_log_inverts_rodrigues():
    rng = np.random.default_rng(0)
    for angle in (0.0, 1e-9, 0.3, 2.0, 3.0, np.pi - 1e-9, np.pi):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        vector = rotation_log(rodrigues(axis, angle))
        norm = np.linalg.norm(vector)
        back = np.eye(3) if norm == 0 else rodrigues(vector / norm, norm)
        np.testing.assert_allclose(back, rodrigues(axis, angle), atol=1e-14)


def test_committed_chain_designs_are_the_generator_output(tmp_path):
    """models/*_chain.toml, rus6_beams and the fixtures of the designs that became
    architectures are scripts/chain_models.py's."""
    out, fixtures = tmp_path / "models", tmp_path / "fixtures"
    subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "chain_models.py"),
            *("--out", str(out), "--fixtures", str(fixtures)),
        ],
        check=True,
        capture_output=True,
    )
    for made, committed in ((out, ROOT / "models"), (fixtures, FIXTURES)):
        for path in sorted(made.glob("*.toml")):
            text = (committed / path.name).read_text()
            _assert_same_document(tomllib.loads(path.read_text()), tomllib.loads(text), path.name)
    assert {p.name for p in fixtures.glob("*.toml")} == {p.name for p in FIXTURES.glob("*.toml")}


def _assert_same_document(made, committed, where: str) -> None:
    """The same keys, strings and structure; floats equal to a few ulp (the generator's
    norms and cross products may round differently with another numpy build)."""
    assert type(made) is type(committed), where
    if isinstance(made, dict):
        assert made.keys() == committed.keys(), where
        for key in made:
            _assert_same_document(made[key], committed[key], f"{where}.{key}")
    elif isinstance(made, list):
        assert len(made) == len(committed), where
        for i, (a, b) in enumerate(zip(made, committed)):
            _assert_same_document(a, b, f"{where}[{i}]")
    elif isinstance(made, float):
        assert made == pytest.approx(committed, rel=1e-14, abs=1e-300), where
    else:
        assert made == committed, where


CHAIN_DESIGNS = OTHERS + [f"{name}_chain" for name in CHAPTER]


@pytest.mark.parametrize("name", CHAIN_DESIGNS)
def test_pinocchio_route_on_chains_equals_the_screw_route(name):
    """The legs' URDF models in Pinocchio give the screw route's K and C to 1e-12."""
    from pkmkit.pinocchio import PinocchioChains

    design = load_design(name)
    machine = PinocchioChains(design)
    reference = pkmkit.platform_pose(design)[1]
    rng = np.random.default_rng(8)
    for task in (reference, reference + rng.uniform(-0.01, 0.01, reference.size)):
        for k_link in (None, 1e5):
            ours, screw = machine.stiffness(task, k_link), screw_stiffness(design, task, k_link)
            assert _rel(ours.compliance, screw.compliance) < 1e-12
            if screw.stiffness is not None:
                assert _rel(ours.stiffness, screw.stiffness) < 1e-12


@pytest.mark.parametrize("name", OTHERS)
def test_constraint_route_equals_finite_differences_of_the_fk(name):
    """Pinocchio's loop-closure constraints on the assembled tree give the closed-loop
    Jacobian t = J_c q̇_a, equal to central differences of the closed-loop FK."""
    from pkmkit.pinocchio import ConstraintMachine

    design = load_design(name)
    task = pkmkit.platform_pose(design)[1] + 0.01
    _, _, solution = chain_pose(design, task)
    actuated = np.concatenate(
        [q[0, leg.indices("actuated")] for leg, q in zip(design.legs, solution.q)]
    )
    J_c = ConstraintMachine(design).closed_loop_jacobian(task)
    assert _rel(J_c, _closed_loop_jacobian_fd(design, actuated)) < 1e-6


@pytest.mark.parametrize("name", CHAIN_DESIGNS)
def test_committed_chain_models_are_the_writer_output_and_check(name, capsys):
    from pkmkit.cli import main
    from pkmkit.urdf import model_files

    for file, text in model_files(load_design(name)).items():
        assert_same_text_but_rounding(text, (ROOT / "models" / name / file).read_text(), file)
    assert main(["check", name, "--models", str(ROOT / "models" / name)]) == 0
    assert "Pinocchio vs screw compliance" in capsys.readouterr().out


@pytest.mark.slow
@pytest.mark.parametrize("name", ["stewart", "stewart_beams", "hexaglide", "rus6_chain"])
def test_compiled_chain_kernel_equals_the_screw_route(name):
    """The compiled kernel: the single-pose screw route's K and C to 1e-12, and the NumPy
    route's status codes and condition numbers, unreachable and singular poses included."""
    from pkmkit.batch.kernel import kernel_available

    if not kernel_available():
        pytest.skip("numba is not installed")
    design = load_design(name)
    rng = np.random.default_rng(9)
    tasks = pkmkit.platform_pose(design)[1] + rng.uniform(-0.02, 0.02, (40, 6))
    tasks[3, 2] += 3.0  # beyond reach (or a singular stretch)
    for k_link in {None, k_link_of(design)}:
        fast = pkmkit.batch_stiffness(design, tasks, k_link, engine="kernel")
        slow = pkmkit.batch_stiffness(design, tasks, k_link, engine="numpy")
        assert fast.status.tolist() == slow.status.tolist()
        assert fast.status[3] != 0 or name.startswith("stewart")  # its slides reach anywhere
        np.testing.assert_allclose(fast.condition, slow.condition, rtol=1e-9)
        for row in np.flatnonzero(fast.valid)[:10]:
            single = screw_stiffness(design, tasks[row], k_link)
            assert _rel(fast.stiffness[row], single.stiffness) < 1e-12
            assert _rel(fast.compliance[row], single.compliance) < 1e-12


def test_chain_kernel_refuses_what_it_does_not_handle():
    from pkmkit import InvalidParameter

    with pytest.raises(InvalidParameter, match="chain kernel"):
        pkmkit.batch_stiffness(load_design("tricept"), np.array([[0.0, 0.0, 0.8]]), engine="kernel")
