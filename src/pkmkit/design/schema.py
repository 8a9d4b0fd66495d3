"""The design-file schema: every table and key, with its type, unit, range and default.

This is the one source of truth for the design format, in the schema engine of
:mod:`pkmkit.core.schema`. The loaders (:mod:`pkmkit.design.loader`,
:mod:`pkmkit.design.chain_loader`) check files against it, rejecting unknown keys with
a suggestion, and ``docs/design-format.md`` is generated from it
(:func:`pkmkit.design.reference.format_reference`); a test fails when the two differ.
"""

from __future__ import annotations

from ..core.schema import Key, Table
from ..core.validate import ANGLE_LIMIT_DEG, LENGTH_RANGE, NAME_PATTERN, STIFFNESS_RANGE

__all__ = ["CHAIN_SCHEMA", "RUS_ONLY_TABLES", "SCHEMA", "TASK_NAMES", "Key", "Table"]

TASK_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")


_ANGLE = (-ANGLE_LIMIT_DEG, ANGLE_LIMIT_DEG)
_MODULUS = (1e6, 1e13)  # Pa: from soft polymers to beyond diamond
_SIZE = (1e-6, 10.0)  # m: section dimensions
_INERTIA = (1e-24, 10.0)  # m⁴
_COORDINATE = (-LENGTH_RANGE[1], LENGTH_RANGE[1])

_TOOL = Table(
    "tool",
    "The tool centre point (TCP) and tool axis, fixed to the platform; deflections and "
    "the stiffness at the tool are taken there.",
    (
        Key(
            "point",
            "vector",
            "m",
            "The tool centre point in the platform frame.",
            False,
            [0.0, 0.0, 0.0],
            _COORDINATE,
        ),
        Key("axis", "vector", "", "The tool axis in platform axes (unit).", False, [0.0, 0.0, 1.0]),
    ),
    required=False,
)

_PLATFORM_MASS = Table(
    "platform_mass",
    "The moving platform with what it carries (spindle, tool) as a rigid body, for the "
    "natural frequencies of the rigid-platform model.",
    (
        Key("mass", "number", "kg", "Its mass.", range=(1e-6, 1e6)),
        Key(
            "centre",
            "vector",
            "m",
            "Its centre of mass in the platform frame.",
            False,
            [0.0, 0.0, 0.0],
            _COORDINATE,
        ),
        Key(
            "inertia",
            "numbers",
            "kg·m²",
            "ixx, iyy, izz, ixy, ixz, iyz about the centre of mass, platform axes.",
            range=(-1e6, 1e6),
        ),
    ),
    required=False,
)

_DAMPING = Table(
    "damping",
    "Modal damping of the machine, for its frequency response (pkmkit frf, the report). "
    "Without it every mode takes 0.02.",
    (
        Key("ratio", "number", "", "The damping ratio ζ of every mode.", False, 0.02, (1e-6, 0.99)),
        Key(
            "modes",
            "numbers",
            "",
            "ζ of the lowest modes, lowest first; the others take ratio.",
            False,
            None,
            (1e-6, 0.99),
        ),
    ),
    required=False,
)

SCHEMA: tuple[Table, ...] = (
    Table(
        "",
        "The top level of the file.",
        (
            Key("name", "name", "", f"Short name of the design ({NAME_PATTERN.pattern})."),
            Key("description", "string", "", "Free text.", False, ""),
        ),
    ),
    Table(
        "geometry",
        "Circles of the base and platform attachment points.",
        (
            Key(
                "base_radius",
                "number",
                "m",
                "R_b, radius of the base points B_i.",
                range=LENGTH_RANGE,
            ),
            Key(
                "platform_radius",
                "number",
                "m",
                "R_p, radius of the platform points P_i.",
                range=LENGTH_RANGE,
            ),
            Key(
                "platform_offset",
                "vector",
                "m",
                "Centre of the platform points in the platform frame; moving it moves the "
                "frame in which stiffness is given (a tool centre point).",
                False,
                [0.0, 0.0, 0.0],
                _COORDINATE,
            ),
        ),
    ),
    Table(
        "layout",
        "Paired attachment angles (leg 2j+1 at centre − offset, leg 2j+2 at centre + offset), "
        "and an optional selection of the legs.",
        (
            Key("pair_centres_deg", "numbers", "deg", "Centres of the pairs.", range=_ANGLE),
            Key(
                "base_offset_deg", "number", "deg", "θ_b, offset of the base points.", range=_ANGLE
            ),
            Key(
                "platform_offset_deg",
                "number",
                "deg",
                "θ_p, offset of the platform points.",
                range=_ANGLE,
            ),
            Key("legs", "integers", "", "The legs to keep, by number (all if absent).", False),
        ),
        required=False,
    ),
    Table(
        "legs",
        "The R-U-S legs: each value is a scalar (every leg) or an array (one per leg).",
        (
            Key(
                "link1_length",
                "per-leg number",
                "m",
                "l_i1, actuator to Hooke joint.",
                range=LENGTH_RANGE,
            ),
            Key(
                "link2_length",
                "per-leg number",
                "m",
                "l_i2, Hooke to spherical joint.",
                range=LENGTH_RANGE,
            ),
            Key(
                "beta_deg",
                "per-leg number",
                "deg",
                "β_i of (6.25)–(6.26): actuator axis from O→B_i.",
                False,
                0.0,
                _ANGLE,
            ),
            Key("branch", "per-leg integer", "", "K_i of (6.33)–(6.34): +1 or −1.", range=(-1, 1)),
            Key(
                "base_angle_deg",
                "per-leg number",
                "deg",
                "θ_bi (required without [layout]).",
                False,
                None,
                _ANGLE,
            ),
            Key(
                "platform_angle_deg",
                "per-leg number",
                "deg",
                "θ_pi (required without [layout]).",
                False,
                None,
                _ANGLE,
            ),
        ),
    ),
    Table(
        "stiffness",
        "Joint stiffness (the link stiffness k_link is given at run time).",
        (
            Key(
                "k_act",
                "number",
                "N·m/rad",
                "Actuator stiffness of every leg.",
                range=STIFFNESS_RANGE,
            ),
        ),
    ),
    Table(
        "reference_pose",
        "The pose of the tables, and where the passive leg's joints are 0.",
        (
            Key("position", "vector", "m", "Platform centre.", range=_COORDINATE),
            Key(
                "rpy_deg",
                "vector",
                "deg",
                "Roll, pitch, yaw: Q = Rz(yaw) Ry(pitch) Rx(roll).",
                range=_ANGLE,
            ),
        ),
    ),
    Table(
        "workspace",
        "Region of the maps: a task coordinate of the machine with [low, high], or a "
        "fixed value (m, rad).",
        tuple(
            Key(
                n,
                "range or value",
                "m" if n in "xyz" else "rad",
                f"Range or value of {n}.",
                False,
                range=_COORDINATE,
            )
            for n in TASK_NAMES
        ),
        required=False,
        open_keys=TASK_NAMES,
    ),
    Table(
        "passive_leg",
        "The passive constraining leg of an n-dof machine (§6.3).",
        (
            Key(
                "task_coordinates",
                "strings",
                "",
                "The machine's task coordinates, one per real joint.",
                choices=TASK_NAMES[:5],
            ),
        ),
        required=False,
    ),
    Table(
        "passive_leg.joints",
        "Its six joints, base to platform (world axes at the reference pose).",
        (
            Key("name", "string", "", "Joint name (an identifier, unique)."),
            Key("type", "string", "", "Joint type.", choices=("revolute", "prismatic")),
            Key("axis", "vector", "", "Joint axis (normalised on loading).", range=_COORDINATE),
            Key(
                "location",
                "vector",
                "m",
                "A point of the axis; the start of a slide.",
                range=_COORDINATE,
            ),
            Key(
                "role",
                "string",
                "",
                "A free joint, or a lumped link compliance (k_link).",
                choices=("real", "virtual"),
            ),
            Key(
                "length",
                "number",
                "m",
                "Extent of a slide at the reference pose (prismatic only).",
                False,
                None,
                LENGTH_RANGE,
            ),
        ),
        required=False,
        array=True,
    ),
    _TOOL,
    _PLATFORM_MASS,
    _DAMPING,
    Table(
        "notes",
        "Notes of the bundled designs on the chapter's numbers; in any other file they "
        "are checked but not printed, since they would be false of a changed copy.",
        (Key("table", "string", "", "Printed under the design's table.", False, ""),),
        required=False,
        bundled_only=True,
    ),
)


_POSE_TABLE = next(t for t in SCHEMA if t.name == "reference_pose")
_WORKSPACE_TABLE = next(t for t in SCHEMA if t.name == "workspace")

RUS_ONLY_TABLES = ("geometry", "layout", "legs", "passive_leg", "notes")
"""Tables of the R-U-S family, which a chain design does not have."""

CHAIN_SCHEMA: tuple[Table, ...] = (
    Table(
        "",
        "The top level of a chain design (legs as joint chains).",
        (
            Key("name", "name", "", f"Short name of the design ({NAME_PATTERN.pattern})."),
            Key(
                "description",
                "string",
                "",
                "Free text: say where the numbers come from.",
                False,
                "",
            ),
            Key(
                "task_coordinates",
                "strings",
                "",
                "All six, or a subset of x y z roll pitch (roll and pitch then define the "
                "tool axis) set by the constraining leg.",
                False,
                list(TASK_NAMES),
                choices=TASK_NAMES,
            ),
        ),
    ),
    _POSE_TABLE,
    Table(
        "stiffness",
        "Default joint stiffness (virtual joints without their own take k_link at run time).",
        (
            Key(
                "k_act",
                "number",
                "N·m/rad or N/m",
                "Stiffness of actuated joints without their own.",
                range=STIFFNESS_RANGE,
            ),
        ),
    ),
    _WORKSPACE_TABLE,
    _TOOL,
    _PLATFORM_MASS,
    _DAMPING,
    Table(
        "leg",
        "A leg: a serial chain from the base to the platform; with every joint value at "
        "0 its end frame is the platform frame at the reference pose.",
        (Key("name", "name", "", "Leg name (unique)."),),
        array=True,
    ),
    Table(
        "leg.joints",
        "Its joints, base to platform (world axes at the reference pose). Universal and "
        "spherical joints are 2 or 3 revolutes at one location.",
        (
            Key("name", "string", "", "Joint name (an identifier, unique in the leg)."),
            Key("type", "string", "", "Joint type.", choices=("revolute", "prismatic")),
            Key("axis", "vector", "", "Unit axis.", range=_COORDINATE),
            Key("location", "vector", "m", "A point of the axis.", range=_COORDINATE),
            Key("role", "string", "", "Its role.", choices=("actuated", "passive", "virtual")),
            Key(
                "stiffness",
                "number",
                "N·m/rad or N/m",
                "Its own stiffness (actuated default k_act, virtual default k_link).",
                False,
                None,
                STIFFNESS_RANGE,
            ),
            Key(
                "home",
                "number",
                "m or deg",
                "Its reading at the reference pose (a slide's length there, say); the "
                "chain's kinematics count from it.",
                False,
                0.0,
                _COORDINATE,
            ),
            Key(
                "range",
                "numbers",
                "m or deg",
                "Allowed readings [low, high]; a pose that needs a reading outside is "
                "refused as out of range. Default: no limit.",
                False,
                None,
                _COORDINATE,
                length=2,
            ),
            Key(
                "cone",
                "number",
                "deg",
                "On the first revolute of a U or S joint: the largest tilt of the link "
                "through the joint from its direction at the reference pose (the cone "
                "half-angle of the joint); 180 (or no key) sets no limit.",
                False,
                None,
                (0.0, 180.0),
                open_low=True,
            ),
            Key(
                "mass",
                "number",
                "kg",
                "A body on the link after the joint (a motor, a carriage, a housing) at "
                "the joint's location; it counts in the modes and the frequency response.",
                False,
                None,
                (1e-9, 1e6),
            ),
            Key(
                "inertia",
                "numbers",
                "kg·m²",
                "That body's inertia about the joint's location, world axes at the "
                "reference pose: ixx, iyy, izz, ixy, ixz, iyz. Default: a point mass.",
                False,
                None,
                (-1e6, 1e6),
                length=6,
            ),
        ),
        array=True,
    ),
    Table(
        "leg.beams",
        "Links of the leg as beams: each becomes six virtual joints at its midpoint that "
        "give its cantilever compliance exactly (Euler–Bernoulli, or Timoshenko).",
        (
            Key("name", "string", "", "Beam name (an identifier, unique in the leg)."),
            Key("after", "string", "", "The joint after which the beam sits in the chain."),
            Key(
                "start",
                "vector",
                "m",
                "One end, world frame at the reference pose.",
                range=_COORDINATE,
            ),
            Key("end", "vector", "m", "The other end.", range=_COORDINATE),
            Key("E", "number", "Pa", "Young's modulus.", range=_MODULUS),
            Key("G", "number", "Pa", "Shear modulus (or give nu).", False, None, _MODULUS),
            Key("nu", "number", "", "Poisson's ratio: G = E / 2(1 + ν).", False, None, (0.0, 0.5)),
            Key("density", "number", "kg/m³", "Density.", False, 7850.0, (1.0, 1e5)),
            Key(
                "section",
                "string",
                "",
                "Cross-section.",
                choices=("tube", "solid", "rectangle", "properties"),
            ),
            Key("outer_diameter", "number", "m", "Tube: outer diameter.", False, None, _SIZE),
            Key(
                "wall",
                "number",
                "m",
                "Tube: wall thickness, at most outer_diameter / 2.",
                False,
                None,
                _SIZE,
            ),
            Key("diameter", "number", "m", "Solid circle: diameter.", False, None, _SIZE),
            Key("width", "number", "m", "Rectangle: side along y_axis.", False, None, _SIZE),
            Key("height", "number", "m", "Rectangle: the other side.", False, None, _SIZE),
            Key("A", "number", "m²", "Properties: area.", False, None, (1e-12, 10.0)),
            Key("Iy", "number", "m⁴", "Properties: second moment about y.", False, None, _INERTIA),
            Key("Iz", "number", "m⁴", "Properties: second moment about z.", False, None, _INERTIA),
            Key("J", "number", "m⁴", "Properties: torsion constant.", False, None, _INERTIA),
            Key(
                "y_axis",
                "vector",
                "",
                "A direction fixing the section's y axis (default: the world axis least "
                "aligned with the beam).",
                False,
                None,
                _COORDINATE,
            ),
            Key(
                "theory",
                "string",
                "",
                "Beam theory: Timoshenko adds shear deflection.",
                False,
                "euler-bernoulli",
                choices=("euler-bernoulli", "timoshenko"),
            ),
        ),
        required=False,
        array=True,
    ),
)
