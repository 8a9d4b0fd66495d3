"""Free motions at a pose (#24): where the actuated and constraint wrenches do not hold
the platform, every route refuses with FreeMotion naming the twist, batches and maps
mark the pose FREE_MOTION (not SINGULAR, which stays for a leg's own singularities),
and the named twist is checked against the struts' lines from the geometry alone."""

from __future__ import annotations

import numpy as np
import pytest

from helpers.singular_poses import rus4p_singular_height, rus6_singular_yaw
from pkmkit import PinocchioMachine, analytic_stiffness, batch_stiffness, load_design, stiffness
from pkmkit.batch.kernel import kernel_available
from pkmkit.cli import main
from pkmkit.errors import FreeMotion, SingularConfiguration
from pkmkit.spatial.pose import Pose
from pkmkit.spatial.twists import describe_twist, free_twist
from pkmkit.statics.result import FREE_MOTION, OK, STATUS_NAMES

STEWART_SINGULAR_YAW = np.pi / 2
"""The bundled stewart's (paired layout) classic singularity: a screw about z at 90°."""


@pytest.fixture(scope="module")
def stewart():
    return load_design("stewart")


def _strut_lines(design, yaw: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each strut's line (point, unit direction) at the reference pose turned by
    ``yaw``, from the design's U and S centres only (no Jacobian of any route)."""
    centre = design.reference_pose.position
    turn = Pose.from_xyz_rpy(0, 0, 0, 0, 0, yaw).rotation
    lines = []
    for leg in design.legs:
        base = np.array(leg.joints[0].location)
        sphere = np.array(next(j.location for j in leg.joints if j.name == "s1"))
        moved = centre + turn @ (sphere - centre)
        direction = (moved - base) / np.linalg.norm(moved - base)
        lines.append((base, direction))
    return lines


def _works(lines, twist: np.ndarray) -> np.ndarray:
    """The power of a unit force along each line on the twist [ω; v of the origin]."""
    return np.array([np.cross(p, s) @ twist[:3] + s @ twist[3:] for p, s in lines])


@pytest.mark.parametrize("method", ["screw", "pinocchio"])
def test_the_stewart_yaw_singularity_names_a_twist_that_no_strut_resists(stewart, method):
    """At yaw 90° both single-pose routes raise FreeMotion; the twist it names does no
    work on any strut's line of force (1e-9 of a unit twist, the lines from the joint
    centres alone), and its words say the screw about z through the centre."""
    task = [0, 0, 0.7, 0, 0, STEWART_SINGULAR_YAW]
    with pytest.raises(FreeMotion) as info:
        stiffness(stewart, task, method=method)
    err = info.value
    assert isinstance(err, SingularConfiguration) and err.condition_number > 1e6
    assert np.abs(_works(_strut_lines(stewart, STEWART_SINGULAR_YAW), err.twist)).max() < 1e-9
    assert str(err).startswith("free motion at this pose: rotation about (0.00 0.00 1.00)")
    assert "through (0, 0, 0.7)" in str(err) and "\n" not in str(err)


def test_near_the_singularity_the_softest_direction_is_the_free_twist(stewart):
    """0.1° before it, the compliance's largest principal direction is the screw that
    the singular pose names: same axis, pitch within 1 %."""
    with pytest.raises(FreeMotion) as info:
        stiffness(stewart, [0, 0, 0.7, 0, 0, STEWART_SINGULAR_YAW], method="screw")
    twist = info.value.twist
    near = stiffness(stewart, [0, 0, 0.7, 0, 0, STEWART_SINGULAR_YAW - 1e-3 * np.pi / 1.8])
    assert near.condition_A > 1e3  # flagged, not refused
    soft = np.linalg.eigh(near.compliance)[1][:, -1]  # [ω; v of the centre], book order
    pitch_soft = soft[5] / soft[2]
    omega, v_origin = twist[:3], twist[3:]
    v_centre = v_origin + np.cross(omega, stewart.reference_pose.position)
    assert abs(soft[2]) > 0.99 * np.linalg.norm(soft[:3]) / np.linalg.norm(soft)
    assert pitch_soft == pytest.approx(v_centre[2] / omega[2], rel=1e-2)


def test_batches_mark_a_free_motion_with_a_status_of_its_own(stewart):
    """A yaw sweep through ±90°: every engine marks exactly the two singular poses
    FREE_MOTION, named "free motion", and computes the rest."""
    yaws = np.radians(np.linspace(-120.0, 120.0, 49))
    tasks = np.tile([0.0, 0.0, 0.7, 0.0, 0.0, 0.0], (len(yaws), 1))
    tasks[:, 5] = yaws
    singular = np.isclose(np.abs(yaws), np.pi / 2)
    assert singular.sum() == 2
    engines = ["numpy"] + (["kernel"] if kernel_available() else [])
    for engine in engines:
        result = batch_stiffness(stewart, tasks, engine=engine)
        assert np.array_equal(result.status == FREE_MOTION, singular), engine
        assert np.all(result.status[~singular] == OK), engine
        assert result.failures() == {"free motion": 2}, engine
        assert np.all(np.isnan(result.compliance[singular])), engine
    assert STATUS_NAMES[FREE_MOTION] == "free motion"


def test_the_cli_refuses_a_free_motion_in_one_line(capsys):
    """`pkmkit stiffness` at the singular pose: exit 2 and one line naming the screw."""
    code = main(["stiffness", "stewart", "--pose", "0", "0", "0.7", "0", "0", "90"])
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    assert err.count("\n") == 1
    assert "free motion at this pose: rotation about (0.00 0.00 1.00) through (0, 0, 0.7)" in err
    assert "pitch -0.122 m/rad" in err


def test_rus6s_a_singularity_is_a_free_motion_and_b_stays_singular():
    """rus6 at the yaw where det A changes sign: the analytic and the Pinocchio routes
    raise FreeMotion with the same twist (1e-6, a different factorisation of the same
    A), and the batched engines mark it FREE_MOTION; the full-stretch (B) refusal of
    tests/test_singular.py stays SINGULAR there."""
    design = load_design("rus6")
    task = [0.0, 0.0, 0.68, 0.0, 0.0, np.radians(rus6_singular_yaw())]
    twists = []
    for route in (analytic_stiffness, lambda d, t: PinocchioMachine(d).stiffness(t)):
        with pytest.raises(FreeMotion) as info:
            route(design, task)
        twists.append(info.value.twist)
        assert info.value.matrix == "A of (6.4)"
    assert np.allclose(twists[0], twists[1], atol=1e-6)
    engines = ["numpy"] + (["kernel"] if kernel_available() else [])
    for engine in engines:
        assert batch_stiffness(design, np.array([task]), engine=engine).status[0] == FREE_MOTION


def test_rus4ps_passive_leg_singularity_is_a_free_motion_inside_the_legs_motions():
    """rus4p lowered to where det(A·J_{n+1}) changes sign: the free twist lies in the
    passive leg's motions (its A·J_{n+1} null vector mapped by J_{n+1}); both batched
    engines mark the pose FREE_MOTION."""
    design = load_design("rus4p")
    task = [0.0, rus4p_singular_height(), 0.0, 0.0]
    with pytest.raises(FreeMotion) as info:
        analytic_stiffness(design, task)
    assert info.value.matrix == "A·J_{n+1}" and info.value.description
    engines = ["numpy"] + (["kernel"] if kernel_available() else [])
    for engine in engines:
        assert batch_stiffness(design, np.array([task]), engine=engine).status[0] == FREE_MOTION


def test_free_twist_of_known_wrench_systems():
    """A closed form: three forces along z through three points of the plane z = 0
    and three horizontal forces through the origin leave only the rotation about z
    through the origin; moving the reference point and working in mm (moments in
    N·mm) name the same axis."""
    points = np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, -1.0, 0]])
    rows = [np.r_[np.cross(p, [0, 0, 1.0]), [0, 0, 1.0]] for p in points]
    rows += [np.r_[[0, 0, 0], f] for f in ([1.0, 0, 0], [0, 1.0, 0], [1.0, 1.0, 0])]
    W = np.array(rows)
    twist = free_twist(W, np.zeros(3), 1.0)
    assert np.allclose(twist, [0, 0, 1, 0, 0, 0], atol=1e-12)
    assert describe_twist(twist) == "rotation about (0.00 0.00 1.00) through (0, 0, 0)"
    # the same system about the point (0, 0, 2), moments moved by r × f, lengths in mm
    r = np.array([0, 0, 2.0])
    moved = np.array([np.r_[w[:3] - np.cross(r, w[3:]), w[3:]] for w in W])
    mm = moved.copy()
    mm[:, :3] *= 1e3
    twist_mm = free_twist(mm, r * 1e3, 1e3)
    assert np.allclose(twist_mm[:3] / np.linalg.norm(twist_mm[:3]), [0, 0, 1], atol=1e-12)
    assert describe_twist(twist_mm, r * 1e3) == (
        "rotation about (0.00 0.00 1.00) through (0, 0, 2e+03)"
    )
    assert describe_twist([0, 0, 0, 0, 0, 2.0]) == "translation along (0.00 0.00 1.00)"
    assert describe_twist([0, 0, 1.0, 0, 0, 0.5]).endswith("pitch 0.5 m/rad")


@pytest.mark.parametrize(
    "argv",
    [
        ["modes", "stewart_beams"],
        ["modes", "stewart_beams", "--model", "platform"],
        ["modes", "stewart_beams", "--model", "rigid-legs"],
        ["frf", "stewart_beams"],
        ["deflection", "stewart", "--wrench", "0", "0", "100", "0", "0", "0"],
    ],
)
def test_modes_frf_and_deflection_refuse_a_free_motion(capsys, argv):
    """No zero frequency is printed and no deflection is divided by zero: every
    dynamic and static command refuses the singular pose in one line, exit 2."""
    code = main([*argv, "--pose", "0", "0", "0.7", "0", "0", "90"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "free motion at this pose: rotation about (0.00 0.00 1.00)" in err


def test_the_structure_model_finds_the_same_free_motion():
    """The assembled beam structure of stewart_beams at yaw 90° (matrix structural
    analysis, with no use of the legs' wrenches) has a singular stiffness whose
    softest motion moves the platform by the kinetostatic route's free twist (1e-6)."""
    from pkmkit.kinematics.chains import chain_pose
    from pkmkit.msa.assembly import Assembly, add_leg
    from pkmkit.msa.structure import _mechanism, modes_of_system, reduced_system

    design = load_design("stewart_beams")
    task = [0, 0, 0.7, 0, 0, STEWART_SINGULAR_YAW]
    with pytest.raises(FreeMotion) as info:
        stiffness(design, task, method="screw")
    solved, _, solution = chain_pose(design, task)
    assembly = Assembly(elements=2, masses=True)
    for leg, q, J in zip(design.legs, solution.q, solution.jacobians):
        add_leg(assembly, design, leg, q[0], J[0], None)
    assembly.rigid_body(0, np.eye(6), "platform")
    Z, K_r, M_r = reduced_system(assembly)
    with pytest.raises(SingularConfiguration):
        modes_of_system(K_r, M_r)
    found = _mechanism(Z, K_r, solved.position)
    assert isinstance(found, FreeMotion)
    expected = info.value.twist / np.linalg.norm(info.value.twist)
    assert abs(found.twist @ expected) == pytest.approx(1.0, abs=1e-6)
