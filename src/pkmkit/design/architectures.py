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
* ``tricept``: three U-P-S legs from a base circle to a platform circle at 90°, 210°,
  330°, and a central passive strut (a U joint at the base, a slide, its bending and
  torsion as virtual joints at the platform) that holds the platform to x y z.
* ``hexaglide``: a 6-P-U-S Hexaglide: three parallel rails along x on the base plane
  (y = −rail_spacing, 0, rail_spacing), two slides on each; struts of fixed length from
  the slides to platform joints in pairs centred at 90°, 210°, 330° (``platform_gap_deg``
  apart); the two joints highest in y go to the rail at +rail_spacing, the next two to
  the middle rail, the last two to the third, each strut leaning outward along x. (A
  regular hexagon, gap 60°, is a mechanism at home: the check at loading says so.)
* ``3-PRS``: three vertical slides at 90°, 210°, 330° on a circle of
  ``column_radius``; on each a revolute tangent to that circle, and a link of
  ``link_length`` rising to a spherical joint on the platform circle. Task coordinates
  z, roll, pitch; x, y and yaw are parasitic.
* ``3-RPS``: three revolutes on a base circle at 90°, 210°, 330° (axes tangent to it),
  actuated struts, spherical joints on the platform circle. Task coordinates z, roll,
  pitch; x, y and yaw are parasitic.
* ``exechon``: an Exechon type: two U-P-R legs in the xz-plane (base joints at x =
  ±base_span/2, platform joints at ±platform_span/2; their U joints' first axes along x,
  so that the legs' common plane turns about the base line; the second U axis and the
  platform revolute normal to that plane) and an S-P-R leg from (0, third_base_y, 0) to
  (0, third_platform_y, home_height) whose platform revolute is along x. Task
  coordinates z, roll, pitch. The two U-P-R legs constrain the same two directions, so
  the machine is overconstrained: give ``[architecture.link]`` (with rigid links its
  constraint forces are indeterminate, and its stiffness is refused).

Every actuated slide reads its length (a strut, U or R centre to S centre), its
height (3-PRS) or its coordinate along its rail (Hexaglide), with the range set by
``stroke`` (or ``rail_length``).
"""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np

from ..core.schema import Checker, Table
from . import architecture_legs as legs
from .architecture_schema import ARCHITECTURE_KINDS, ARCHITECTURE_SCHEMAS, KIND_KEY

__all__ = ["ARCHITECTURE_KINDS", "ARCHITECTURE_SCHEMAS", "expand_architecture"]


def _ring(radius: float, centres_deg: tuple[float, ...], gap_deg: float, z: float) -> np.ndarray:
    angles = [math.radians(c + s * gap_deg / 2) for c in centres_deg for s in (-1, 1)]
    return np.array([[radius * math.cos(t), radius * math.sin(t), z] for t in angles])


_TRIAD = (90.0, 210.0, 330.0)


def _triad(radius: float, z: float) -> np.ndarray:
    return _ring(radius, _TRIAD, 0.0, z)[::2]


def _check_stroke(check: Checker, spec: dict[str, Any], low_may_be_zero: bool = False) -> None:
    low, high = spec["stroke"]
    if not (low >= 0.0 if low_may_be_zero else low > 0.0) or not low < high:
        raise check.fail("architecture.stroke", spec["stroke"], "need 0 < shortest < longest")


def _within(check: Checker, key: str, value: Any, reading: float, leg: str, limits) -> None:
    """Refuse a home pose outside a range."""
    if not limits[0] <= reading <= limits[1]:
        raise check.fail(
            f"architecture.{key}",
            value,
            f"{leg} reads {reading:.4g} m at the home pose, outside [{limits[0]:g}, {limits[1]:g}]",
        )


def _struts(check, spec, link, base, tips, build=legs.ups_leg) -> list[dict]:
    """Struts from ``base`` to ``tips`` (rows), each within the stroke at home."""
    _check_stroke(check, spec)
    out = []
    for i, (start, tip) in enumerate(zip(base, tips)):
        name = f"leg{i + 1}"
        length = float(np.linalg.norm(tip - start))
        _within(check, "stroke", spec["stroke"], length, name, spec["stroke"])
        out.append(build(name, start, tip, spec["stroke"], link))
    return out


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
    return _struts(check, spec, link, base, platform[nearest])


def _tricept_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    height = spec["home_height"]
    base, tips = _triad(spec["base_radius"], 0.0), _triad(spec["platform_radius"], height)
    out = _struts(check, spec, link, base, tips)
    centre, top = np.zeros(3), np.array([0.0, 0.0, height])
    x, y, z = np.eye(3)
    strut = [
        legs.revolute("base_rx", x, centre),
        legs.revolute("base_ry", y, centre),
        legs.prismatic("slide", z, centre, "passive"),
        legs.revolute("bend_rx", x, top, "virtual"),
        legs.revolute("bend_ry", y, top, "virtual"),
        legs.revolute("torsion", z, top, "virtual"),
    ]
    return [*out, {"name": "strut", "joints": strut}]


def _hexaglide_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    height, length = spec["home_height"], spec["strut_length"]
    spacing, radius = spec["rail_spacing"], spec["platform_radius"]
    limits = (-spec["rail_length"] / 2, spec["rail_length"] / 2)
    corners = _ring(radius, _TRIAD, spec["platform_gap_deg"], height)
    corners = corners[np.argsort(-corners[:, 1], kind="stable")]  # by y, highest first
    out = []
    for i, corner in enumerate(corners):
        rail_y = spacing * (1 - i // 2)
        side = 1.0 if corner[0] > 1e-9 else -1.0
        reach = length**2 - (rail_y - corner[1]) ** 2 - height**2
        if not reach > 0:
            raise check.fail(
                "architecture.strut_length",
                length,
                f"leg{i + 1}: too short to reach the platform from its rail at home",
            )
        slider = np.array([corner[0] + side * math.sqrt(reach), rail_y, 0.0])
        _within(check, "rail_length", spec["rail_length"], slider[0], f"leg{i + 1}", limits)
        out.append(legs.pus_leg(f"leg{i + 1}", slider, [1.0, 0.0, 0.0], corner, limits, link))
    return out


def _prs_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    _check_stroke(check, spec, low_may_be_zero=True)
    height, length = spec["home_height"], spec["link_length"]
    columns = _triad(spec["column_radius"], 0.0)
    tips = _triad(spec["platform_radius"], height)
    out = []
    for i, (column, tip) in enumerate(zip(columns, tips)):
        horizontal = float(np.linalg.norm(tip[:2] - column[:2]))
        if not length > horizontal:
            raise check.fail(
                "architecture.link_length",
                length,
                f"shorter than the {horizontal:.4g} m between column and platform joint",
            )
        hinge = height - math.sqrt(length**2 - horizontal**2)
        _within(check, "stroke", spec["stroke"], hinge, f"leg{i + 1}", spec["stroke"])
        out.append(legs.prs_leg(f"leg{i + 1}", column, hinge, tip, spec["stroke"], link))
    return out


def _rps_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    base = _triad(spec["base_radius"], 0.0)
    tips = _triad(spec["platform_radius"], spec["home_height"])
    return _struts(check, spec, link, base, tips, legs.rps_leg)


def _exechon_legs(check: Checker, spec: dict[str, Any], link: dict | None) -> list[dict]:
    _check_stroke(check, spec)
    height = spec["home_height"]
    x, y = np.eye(3)[0], np.eye(3)[1]
    b, p = spec["base_span"] / 2, spec["platform_span"] / 2
    ends = [
        (np.array([-b, 0.0, 0.0]), np.array([-p, 0.0, height])),
        (np.array([b, 0.0, 0.0]), np.array([p, 0.0, height])),
        (
            np.array([0.0, spec["third_base_y"], 0.0]),
            np.array([0.0, spec["third_platform_y"], height]),
        ),
    ]
    for i, (start, tip) in enumerate(ends):
        reading = float(np.linalg.norm(tip - start))
        _within(check, "stroke", spec["stroke"], reading, f"leg{i + 1}", spec["stroke"])
    stroke = spec["stroke"]
    return [
        legs.upr_leg("leg1", *ends[0], y, x, stroke, link),
        legs.upr_leg("leg2", *ends[1], y, x, stroke, link),
        legs.spr_leg("leg3", *ends[2], x, stroke, link),
    ]


_EXPANSIONS = {
    "hexapod": _hexapod_legs,
    "tricept": _tricept_legs,
    "hexaglide": _hexaglide_legs,
    "3-PRS": _prs_legs,
    "3-RPS": _rps_legs,
    "exechon": _exechon_legs,
}
_SIX = ["x", "y", "z", "roll", "pitch", "yaw"]
_TASKS = {
    "hexapod": _SIX,
    "hexaglide": _SIX,
    "tricept": ["x", "y", "z"],
    "3-PRS": ["z", "roll", "pitch"],
    "3-RPS": ["z", "roll", "pitch"],
    "exechon": ["z", "roll", "pitch"],
}


FIXED_LINK_KINDS = ("3-PRS", "hexaglide")
"""Kinds whose links have a fixed length (one beam each, no slide in the link): a
``[architecture.link.rod]`` has nothing to describe on them."""


_LEG_KEY = re.compile(r"^leg\[(\d+)\]\.(beams|joints)\[([^\]]+)\]\.(\w+)")
_JOINT_KEYS = {
    "mass": "architecture.actuator.mass",
    "inertia": "architecture.actuator.inertia",
    "range": "architecture.stroke",
    "cone": "architecture.joint_cone_deg",
}


def architecture_key(key: str, data: dict[str, Any]) -> str:
    """The key of an architecture's design file behind ``key`` of the legs it expands
    into, so that a refusal names what the user wrote: a beam's section key is
    ``architecture.link.<key>`` (``architecture.link.rod.<key>`` for a strut's rod where
    the file gives one), a joint's ``mass``, ``inertia``, ``range`` and ``cone`` are
    ``architecture.actuator.*``, ``architecture.stroke`` and
    ``architecture.joint_cone_deg``; any other key is kept.

    Args:
        key: A key of the expanded legs (``leg[0].beams[body].wall``).
        data: The design file as parsed.
    """
    found = _LEG_KEY.match(key)
    if found is None:
        return key
    _, table, item, name = found.groups()
    if table == "beams":
        link = data.get("architecture", {}).get("link")
        rod = isinstance(link, dict) and isinstance(link.get("rod"), dict)
        return (
            f"architecture.link.rod.{name}"
            if rod and item == "rod"
            else f"architecture.link.{name}"
        )
    return _JOINT_KEYS.get(name, key)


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
    kinds = Checker(source, (Table("architecture", "", (KIND_KEY,)),))
    if not isinstance(architecture, dict):
        raise kinds.fail("architecture", architecture, "must be a table")
    kind = kinds.value(architecture.get("kind"), KIND_KEY, "architecture.kind")
    check = Checker(source, ARCHITECTURE_SCHEMAS[kind])
    names, top = check.top_level(data)
    spec = check.tables(data, names)["architecture"]
    link = None
    if isinstance(data["architecture"], dict) and "link" in data["architecture"]:
        link = check.table(
            {k: v for k, v in data["architecture"]["link"].items() if k != "rod"}
            if isinstance(data["architecture"]["link"], dict)
            else data["architecture"]["link"],
            check.by_name["architecture.link"],
            "architecture.link",
        )
        rod = data["architecture"]["link"].get("rod")
        if rod is not None and kind in FIXED_LINK_KINDS:
            raise check.fail(
                "architecture.link.rod",
                rod,
                f"a {kind} has links of fixed length, one beam each, with no rod: "
                "give the link's section in [architecture.link] alone",
            )
        if rod is not None:
            link["rod"] = check.table(
                rod, check.by_name["architecture.link.rod"], "architecture.link.rod"
            )
    built = _EXPANSIONS[kind](check, spec, link)
    actuator = data["architecture"].get("actuator")
    if actuator is not None:
        body = check.table(
            actuator, check.by_name["architecture.actuator"], "architecture.actuator"
        )
        for leg in built:
            for joint in leg["joints"]:
                if joint.get("role") == "actuated":
                    joint.update({k: v for k, v in body.items() if v is not None})
    if spec.get("joint_cone_deg") is not None:
        for leg in built:
            for joint in leg["joints"]:
                if joint["name"] in ("u1", "s1"):  # the first revolute of a U or S joint
                    joint["cone"] = spec["joint_cone_deg"]
    kept = ("stiffness", "workspace", "tool", "platform_mass", "damping")
    document = {key: data[key] for key in kept if key in data}
    document.update(
        name=top["name"],
        description=top["description"],
        task_coordinates=_TASKS[kind],
        reference_pose={"position": [0.0, 0.0, spec["home_height"]], "rpy_deg": [0.0, 0.0, 0.0]},
        leg=built,
    )
    return document
