"""Parametric architectures: a machine given by the few numbers a designer draws it with
(``[architecture]``), expanded into the joint chains of the ``[[leg]]`` format.

The expansion works on the parsed document: it checks the architecture's tables against
:data:`ARCHITECTURE_SCHEMA`, then writes the chain document (legs, their joints and the
beams of ``[architecture.link]``, the task coordinates and the reference pose), which
the chain loader checks and builds as if a user had written it joint by joint. So every
route, command, output and study takes an architecture design as it takes any chain
design, and a study may vary ``architecture.*`` keys: each variant is expanded anew.

Kinds (lengths in m, angles in degrees):

* ``hexapod``: a 6-U-P-S Gough–Stewart platform in the paired layout. The base U
  centres lie on a circle of ``base_radius``, in pairs centred at 0°, 120°, 240°, the two
  joints of a pair ``base_gap_deg`` apart; the platform S centres on a circle of
  ``platform_radius`` in the plane of the platform frame, in pairs centred at 60°, 180°,
  300°, ``platform_gap_deg`` apart. Each leg joins a base joint to the nearest platform
  joint. The platform frame is ``home_height`` above the base frame at the reference
  pose (the home pose); ``stroke`` bounds the leg length, U centre to S centre, and the
  home pose must lie within it.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..core.schema import Checker, Key, Table
from .schema import CHAIN_SCHEMA

__all__ = ["ARCHITECTURE_KINDS", "ARCHITECTURE_SCHEMAS", "expand_architecture"]

ARCHITECTURE_KINDS = ("hexapod", "tricept")
"""The kinds of ``[architecture]``."""

_TABLES = {table.name: table for table in CHAIN_SCHEMA}
_RADIUS = (1e-3, 50.0)
_GAP = (0.0, 119.0)
_BEAM_PLACEMENT = ("name", "after", "start", "end")

_KIND = Key("kind", "string", "", "The architecture.", choices=ARCHITECTURE_KINDS)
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


def _radius(name: str, what: str) -> Key:
    return Key(name, "number", "m", what, range=_RADIUS)


_PARAMETERS: dict[str, tuple[Key, ...]] = {
    "hexapod": (
        _KIND,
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
        _KIND,
        _radius("base_radius", "Circle of the three base U centres, at 90°, 210°, 330°."),
        _radius("platform_radius", "Circle of the three platform S centres, same azimuths."),
        _HOME,
        _STROKE,
    ),
}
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
            "`[[leg.beams]]` entry but its placement: each strut is two beams of this "
            "section, the body from the U joint and the rod to the S joint, meeting at the "
            "strut's middle at the home pose. Without it the links are rigid.",
            tuple(k for k in _TABLES["leg.beams"].keys if k.name not in _BEAM_PLACEMENT),
            required=False,
        ),
        _TABLES["stiffness"],
        _TABLES["workspace"],
        _TABLES["tool"],
        _TABLES["platform_mass"],
    )


_KIND_DOCS = {
    "hexapod": "a 6-U-P-S Gough–Stewart platform in the paired layout; each leg joins a "
    "base joint to the nearest platform joint.",
    "tricept": "a Tricept type: three U-P-S legs and a central strut (a U joint at the "
    "base, a passive slide, its bending and torsion as virtual joints at the platform, of "
    "stiffness k_link) that holds the platform to x y z.",
}

ARCHITECTURE_SCHEMAS: dict[str, tuple[Table, ...]] = {
    kind: _schema(kind) for kind in ARCHITECTURE_KINDS
}
"""The tables of an architecture design file, for each kind."""


def _unit(vector: np.ndarray) -> list[float]:
    return [float(v) for v in vector / np.linalg.norm(vector)]


def _point(vector: np.ndarray) -> list[float]:
    return [float(v) + 0.0 for v in vector]


def _ring(radius: float, centres_deg: tuple[float, ...], gap_deg: float, z: float) -> np.ndarray:
    angles = [math.radians(c + s * gap_deg / 2) for c in centres_deg for s in (-1, 1)]
    return np.array([[radius * math.cos(t), radius * math.sin(t), z] for t in angles])


def _revolute(name: str, axis: np.ndarray, at: np.ndarray) -> dict[str, Any]:
    return {
        "name": name,
        "type": "revolute",
        "axis": _unit(axis),
        "location": _point(at),
        "role": "passive",
    }


def _ups_joints(base: np.ndarray, tip: np.ndarray) -> list[dict[str, Any]]:
    """A U-P-S leg: the universal joint's two axes at the base (the first across the
    vertical plane of the strut), the actuated slide, the spherical joint's three axes."""
    d = (tip - base) / np.linalg.norm(tip - base)
    across = np.cross([0.0, 0.0, 1.0], d)
    if np.linalg.norm(across) < 1e-6:  # a vertical strut
        across = np.cross([1.0, 0.0, 0.0], d)
    u1 = across / np.linalg.norm(across)
    u2 = np.cross(d, u1)
    s2 = u1
    s3 = np.cross(d, s2)
    slide = {
        "name": "slide",
        "type": "prismatic",
        "axis": _unit(d),
        "location": _point(base),
        "role": "actuated",
    }
    return [
        _revolute("u1", u1, base),
        _revolute("u2", u2, base),
        slide,
        _revolute("s1", d, tip),
        _revolute("s2", s2, tip),
        _revolute("s3", s3, tip),
    ]


def _strut_beams(link: dict[str, Any], base: np.ndarray, tip: np.ndarray) -> list[dict]:
    middle = base + 0.5 * (tip - base)
    given = {k: v for k, v in link.items() if v is not None}
    return [
        {"name": "body", "after": "u2", "start": _point(base), "end": _point(middle), **given},
        {"name": "rod", "after": "slide", "start": _point(middle), "end": _point(tip), **given},
    ]


def _ups_legs(
    check: Checker, spec: dict[str, Any], link: dict | None, base: np.ndarray, tips: np.ndarray
) -> list[dict]:
    """U-P-S legs from ``base`` to ``tips`` (rows), each checked against the stroke."""
    low, high = spec["stroke"]
    if not 0.0 < low < high:
        raise check.fail("architecture.stroke", spec["stroke"], "need 0 < shortest < longest")
    legs = []
    for i, (start, tip) in enumerate(zip(base, tips)):
        length = float(np.linalg.norm(tip - start))
        if not low <= length <= high:
            raise check.fail(
                "architecture.stroke",
                spec["stroke"],
                f"leg{i + 1} is {length:.4g} m long at the home pose, outside the stroke",
            )
        leg: dict[str, Any] = {"name": f"leg{i + 1}", "joints": _ups_joints(start, tip)}
        if link is not None:
            leg["beams"] = _strut_beams(link, start, tip)
        legs.append(leg)
    return legs


def _hexapod_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    height = spec["home_height"]
    base = _ring(spec["base_radius"], (0.0, 120.0, 240.0), spec["base_gap_deg"], 0.0)
    platform = _ring(
        spec["platform_radius"], (60.0, 180.0, 300.0), spec["platform_gap_deg"], height
    )
    distance = np.linalg.norm(base[:, None, :] - platform[None, :, :], axis=2)
    nearest = np.argmin(distance, axis=1)
    if len(set(nearest.tolist())) != 6:
        raise check.fail(
            "architecture.platform_gap_deg",
            spec["platform_gap_deg"],
            "two legs would end at the same platform joint: the layout is not paired",
        )
    return _ups_legs(check, spec, link, base, platform[nearest])


def _tricept_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    height = spec["home_height"]
    base = _ring(spec["base_radius"], (90.0, 210.0, 330.0), 0.0, 0.0)[::2]
    tips = _ring(spec["platform_radius"], (90.0, 210.0, 330.0), 0.0, height)[::2]
    legs = _ups_legs(check, spec, link, base, tips)
    centre, top = np.zeros(3), np.array([0.0, 0.0, height])
    x, y, z = np.eye(3)
    strut = [
        _revolute("base_rx", x, centre),
        _revolute("base_ry", y, centre),
        {
            "name": "slide",
            "type": "prismatic",
            "axis": _unit(z),
            "location": _point(centre),
            "role": "passive",
        },
        {**_revolute("bend_rx", x, top), "role": "virtual"},
        {**_revolute("bend_ry", y, top), "role": "virtual"},
        {**_revolute("torsion", z, top), "role": "virtual"},
    ]
    return [*legs, {"name": "strut", "joints": strut}]


_EXPANSIONS = {"hexapod": _hexapod_legs, "tricept": _tricept_legs}
_TASKS = {"hexapod": ["x", "y", "z", "roll", "pitch", "yaw"], "tricept": ["x", "y", "z"]}


def expand_architecture(data: dict[str, Any], source: str | None = None) -> dict[str, Any]:
    """The ``[[leg]]`` chain document of an architecture design document.

    Args:
        data: The parsed design file, with an ``[architecture]`` table.
        source: The file, for messages.

    Raises:
        InvalidDesign: naming the key of the architecture (or of its other tables) and
            the value at fault.
    """
    architecture = data.get("architecture")
    kinds = Checker(source, (Table("architecture", "", (_KIND,)),))
    if not isinstance(architecture, dict):
        raise kinds.fail("architecture", architecture, "must be a table")
    kind = kinds.value(architecture.get("kind"), _KIND, "architecture.kind")
    check = Checker(source, ARCHITECTURE_SCHEMAS[kind])
    names, top = check.top_level(data)
    spec = check.tables(data, names)["architecture"]
    link = None
    if isinstance(data["architecture"], dict) and "link" in data["architecture"]:
        link = check.table(
            data["architecture"]["link"], check.by_name["architecture.link"], "architecture.link"
        )
    kept = ("stiffness", "workspace", "tool", "platform_mass")
    document = {key: data[key] for key in kept if key in data}
    document.update(
        name=top["name"],
        description=top["description"],
        task_coordinates=_TASKS[kind],
        reference_pose={"position": [0.0, 0.0, spec["home_height"]], "rpy_deg": [0.0, 0.0, 0.0]},
        leg=_EXPANSIONS[kind](check, spec, link),
    )
    return document
