"""The schema of ``[architecture]`` design files: the keys of each kind (lengths in m,
angles in degrees) and the tables such a file may hold; the kinds' geometry is in
:mod:`pkmkit.design.architectures`."""

from __future__ import annotations

from dataclasses import replace

from ..core.schema import Key, Table
from .schema import CHAIN_SCHEMA

__all__ = ["ARCHITECTURE_KINDS", "ARCHITECTURE_SCHEMAS", "KIND_KEY"]

ARCHITECTURE_KINDS = ("hexapod", "tricept", "hexaglide", "3-PRS", "3-RPS", "exechon")
"""The kinds of ``[architecture]``."""

_TABLES = {table.name: table for table in CHAIN_SCHEMA}
_RADIUS = (1e-3, 50.0)
_GAP = (0.0, 119.0)
_BEAM_PLACEMENT = ("name", "after", "start", "end")

KIND_KEY = Key("kind", "string", "", "The architecture.", choices=ARCHITECTURE_KINDS)
_HOME = Key(
    "home_height",
    "number",
    "m",
    "Platform frame above the base frame at the reference (home) pose.",
    range=_RADIUS,
)
_STROKE = Key(
    "stroke",
    "numbers",
    "m",
    "Allowed length of an actuated leg [shortest, longest], U centre to S centre; the "
    "home pose must lie within it.",
    range=(0.0, 100.0),
    length=2,
)


_CONE = Key(
    "joint_cone_deg",
    "number",
    "deg",
    "The cone half-angle of every U and S joint: the largest tilt of a link through it "
    "from its direction at the home pose; 180 (or no key) sets no limit.",
    False,
    None,
    (0.0, 180.0),
    open_low=True,
)


def _radius(name: str, what: str) -> Key:
    return Key(name, "number", "m", what, range=_RADIUS)


_PARAMETERS: dict[str, tuple[Key, ...]] = {
    "hexapod": (
        KIND_KEY,
        _radius("base_radius", "Circle of the base U centres."),
        _radius("platform_radius", "Circle of the platform S centres, in the platform plane."),
        Key(
            "base_gap_deg",
            "number",
            "deg",
            "Angle between the two base joints of a pair; pairs centred at 0°, 120°, 240°.",
            range=_GAP,
        ),
        Key(
            "platform_gap_deg",
            "number",
            "deg",
            "The same on the platform; platform pairs centred at 60°, 180°, 300°.",
            range=_GAP,
        ),
        _HOME,
        _STROKE,
    ),
    "tricept": (
        KIND_KEY,
        _radius("base_radius", "Circle of the three base U centres, at 90°, 210°, 330°."),
        _radius("platform_radius", "Circle of the three platform S centres, same azimuths."),
        _HOME,
        _STROKE,
    ),
    "hexaglide": (
        KIND_KEY,
        _radius("rail_spacing", "Distance in y between neighbouring rails (three rails along x)."),
        _radius("rail_length", "Length of each rail, centred on x = 0: the slides' range."),
        _radius("platform_radius", "Circle of the platform S centres."),
        Key(
            "platform_gap_deg",
            "number",
            "deg",
            "Angle between the two platform joints of a pair; pairs centred at 90°, 210°, "
            "330°. The two joints highest in y go to the rail at +rail_spacing, the next "
            "two to the middle rail, the last two to the rail at −rail_spacing.",
            range=(0.0, 119.0),
        ),
        _radius("strut_length", "Length of every strut, U centre to S centre."),
        _HOME,
    ),
    "3-PRS": (
        KIND_KEY,
        _radius("column_radius", "Radius of the three vertical slide axes (90°, 210°, 330°)."),
        _radius("platform_radius", "Radius of the platform S centres, same azimuths."),
        _radius("link_length", "From the R axis to the S centre."),
        _HOME,
        Key(
            "stroke",
            "numbers",
            "m",
            "Allowed height of the R axis above the base plane [lowest, highest].",
            range=(0.0, 100.0),
            length=2,
        ),
    ),
    "3-RPS": (
        KIND_KEY,
        _radius("base_radius", "Circle of the base R joints, at 90°, 210°, 330°."),
        _radius("platform_radius", "Circle of the platform S centres, same azimuths."),
        _HOME,
        _STROKE,
    ),
    "exechon": (
        KIND_KEY,
        _radius("base_span", "Distance between the two U-P-R legs' base joints (along x)."),
        _radius("platform_span", "Distance between their platform revolutes (along x)."),
        Key("third_base_y", "number", "m", "y of the S-P-R leg's base joint.", range=(-50, 50)),
        Key(
            "third_platform_y",
            "number",
            "m",
            "y of its platform revolute, in the platform plane.",
            range=(-50, 50),
        ),
        _HOME,
        _STROKE,
    ),
}
_PARAMETERS = {kind: (*keys, _CONE) for kind, keys in _PARAMETERS.items()}
"""The keys of ``[architecture]`` for each kind."""


def _schema(kind: str) -> tuple[Table, ...]:
    """The tables of an architecture design file of ``kind``."""
    return (
        Table(
            "",
            "The design's name and description; the architecture generates the rest.",
            tuple(k for k in _TABLES[""].keys if k.name in ("name", "description")),
        ),
        Table(
            "architecture",
            f'kind = "{kind}": {_KIND_DOCS[kind]}',
            _PARAMETERS[kind],
        ),
        Table(
            "architecture.link",
            "The section and material of every actuated leg's link, with the keys of a "
            "`[[leg.beams]]` entry but its placement: a strut with a slide is two beams of "
            "this section, the body from its base joint and the rod to its platform joint, "
            "meeting at the strut's middle at the home pose; a link of fixed length (3-PRS, "
            "Hexaglide) is one beam. Without it the links are rigid.",
            tuple(k for k in _TABLES["leg.beams"].keys if k.name not in _BEAM_PLACEMENT),
            required=False,
        ),
        Table(
            "architecture.link.rod",
            "The rod of a strut with a slide, where its section differs from the body's: "
            "the keys of `[architecture.link]`, all of them.",
            tuple(k for k in _TABLES["leg.beams"].keys if k.name not in _BEAM_PLACEMENT),
            required=False,
        ),
        Table(
            "architecture.actuator",
            "A body on every actuated joint (a motor, a carriage, a slide's moving part): "
            "on the link after the joint, at its location, as a joint's `mass` and "
            "`inertia` of a `[[leg.joints]]` entry; it counts in the modes and the "
            "frequency response. Without it the actuators are massless.",
            tuple(
                replace(k, required=k.name == "mass")
                for k in _TABLES["leg.joints"].keys
                if k.name in ("mass", "inertia")
            ),
            required=False,
        ),
        _TABLES["stiffness"],
        _TABLES["workspace"],
        _TABLES["tool"],
        _TABLES["platform_mass"],
        _TABLES["damping"],
    )


_KIND_DOCS = {
    "hexapod": "a 6-U-P-S Gough–Stewart platform in the paired layout; each leg joins a "
    "base joint to the nearest platform joint.",
    "tricept": "a Tricept type: three U-P-S legs and a central strut (a U joint at the "
    "base, a passive slide, its bending and torsion as virtual joints at the platform, of "
    "stiffness k_link) that holds the platform to x y z.",
    "hexaglide": "a 6-P-U-S Hexaglide: slides on three parallel rails along x, struts of "
    "fixed length to a hexagonal platform.",
    "3-PRS": "three vertical slides, each with a revolute and a link to a spherical joint "
    "on the platform (a Sprint Z3-type head); x, y and yaw are parasitic.",
    "3-RPS": "three actuated struts, each on a revolute at the base and a spherical joint "
    "at the platform; x, y and yaw are parasitic.",
    "exechon": "an Exechon type: two U-P-R legs in a common plane and one S-P-R leg, "
    "overconstrained (give [architecture.link]).",
}

ARCHITECTURE_SCHEMAS: dict[str, tuple[Table, ...]] = {
    kind: _schema(kind) for kind in ARCHITECTURE_KINDS
}
"""The tables of an architecture design file, for each kind."""
