"""The joint chains of the parametric architectures' legs, as ``[[leg]]`` tables.

Each builder takes the leg's end points at the home pose (world frame, m) and writes
its joints (axes, locations, roles, the actuated joint's reading at home and its
range) and, where ``[architecture.link]`` gives a section, the beams of its links.
Universal and spherical joints are two or three revolutes at one centre, with axes
chosen away from their own singularity at home (the first and last axis of a
spherical joint are never parallel there).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = [
    "prismatic",
    "prs_leg",
    "pus_leg",
    "revolute",
    "rps_leg",
    "spr_leg",
    "upr_leg",
    "ups_leg",
]

Joint = dict[str, Any]
_Z = np.array([0.0, 0.0, 1.0])


def _unit(vector) -> list[float]:
    vector = np.asarray(vector, dtype=float)
    return [float(v) + 0.0 for v in vector / np.linalg.norm(vector)]


def _point(vector) -> list[float]:
    return [float(v) + 0.0 for v in vector]


def revolute(name: str, axis, at, role: str = "passive") -> Joint:
    """A revolute joint's table."""
    return {
        "name": name,
        "type": "revolute",
        "axis": _unit(axis),
        "location": _point(at),
        "role": role,
    }


def prismatic(
    name: str, axis, at, role: str = "actuated", home: float | None = None, limits=None
) -> Joint:
    """A prismatic joint's table, with its reading at home (m) and its range."""
    joint: Joint = {"name": name, "type": "prismatic", "axis": _unit(axis), "location": _point(at)}
    joint["role"] = role
    if home is not None:
        joint["home"] = float(home)
    if limits is not None:
        joint["range"] = [float(limits[0]), float(limits[1])]
    return joint


def _across(direction: np.ndarray) -> np.ndarray:
    """A unit vector across ``direction``, horizontal where it can be."""
    across = np.cross(_Z, direction)
    if np.linalg.norm(across) < 1e-6:
        across = np.cross([1.0, 0.0, 0.0], direction)
    return across / np.linalg.norm(across)


def _spherical(centre: np.ndarray, direction: np.ndarray, first=None) -> list[Joint]:
    """Three revolutes at ``centre``: along the link, across it, and the third axis."""
    d = direction / np.linalg.norm(direction)
    a = _across(d) if first is None else np.asarray(first, dtype=float)
    return [
        revolute("s1", d, centre),
        revolute("s2", a, centre),
        revolute("s3", np.cross(d, a), centre),
    ]


def _beams(link: dict | None, pieces: list[tuple]) -> dict:
    """``{"beams": [...]}`` for the pieces (name, after, start, end[, section]), each of
    the link's section unless it gives its own, if a link is given."""
    if link is None:
        return {}
    beams = []
    for name, after, a, b, *own in pieces:
        section = own[0] if own else link
        given = {k: v for k, v in section.items() if v is not None and k != "rod"}
        beams.append({"name": name, "after": after, "start": _point(a), "end": _point(b), **given})
    return {"beams": beams}


def _strut(link, first: str, base: np.ndarray, tip: np.ndarray) -> dict:
    """A strut with a slide: the body from the base joint to its middle at home, the
    rod from there to the platform joint (of the link's ``rod`` section, if it has one)."""
    middle = base + 0.5 * (tip - base)
    rod = (link or {}).get("rod") or link
    return _beams(link, [("body", first, base, middle), ("rod", "slide", middle, tip, rod)])


def ups_leg(name: str, base, tip, limits, link=None, actuated: bool = True) -> dict:
    """U-P-S: a universal joint at the base (first axis across the strut's vertical
    plane), the slide along the strut (reading: U centre to S centre), a spherical
    joint at the platform."""
    base, tip = np.asarray(base, float), np.asarray(tip, float)
    d = (tip - base) / np.linalg.norm(tip - base)
    u1 = _across(d)
    role = "actuated" if actuated else "passive"
    joints = [
        revolute("u1", u1, base),
        revolute("u2", np.cross(d, u1), base),
        prismatic("slide", d, base, role, float(np.linalg.norm(tip - base)), limits),
        *_spherical(tip, d, u1),
    ]
    return {"name": name, "joints": joints, **_strut(link, "u2", base, tip)}


def rps_leg(name: str, base, tip, limits, link=None) -> dict:
    """R-P-S: a revolute at the base across the leg's radial plane, the slide along
    the leg, a spherical joint at the platform."""
    base, tip = np.asarray(base, float), np.asarray(tip, float)
    d = (tip - base) / np.linalg.norm(tip - base)
    axis = _across(d)
    joints = [
        revolute("r", axis, base),
        prismatic("slide", d, base, "actuated", float(np.linalg.norm(tip - base)), limits),
        *_spherical(tip, d, axis),
    ]
    return {"name": name, "joints": joints, **_strut(link, "r", base, tip)}


def prs_leg(name: str, column, joint_height: float, tip, limits, link=None) -> dict:
    """P-R-S: a vertical slide at ``column`` (reading: height of the R axis above the
    base plane), a revolute tangent to the column circle, a link to the spherical
    joint at the platform."""
    column, tip = np.asarray(column, float), np.asarray(tip, float)
    hinge = column + joint_height * _Z
    tangent = np.cross(_Z, column / np.linalg.norm(column))
    joints = [
        prismatic("slide", _Z, column, "actuated", joint_height, limits),
        revolute("r", tangent, hinge),
        *_spherical(tip, tip - hinge, tangent),
    ]
    return {"name": name, "joints": joints, **_beams(link, [("link", "r", hinge, tip)])}


def pus_leg(name: str, slider, rail, tip, limits, link=None) -> dict:
    """P-U-S: a slide along ``rail`` (reading: the slider's coordinate along the rail
    from the base origin), a universal joint on the slider, a strut of fixed length to
    the spherical joint at the platform."""
    slider, tip = np.asarray(slider, float), np.asarray(tip, float)
    rail = np.asarray(rail, float) / np.linalg.norm(rail)
    d = (tip - slider) / np.linalg.norm(tip - slider)
    u1 = np.cross(rail, d)
    u1 = u1 / np.linalg.norm(u1)
    joints = [
        prismatic("slide", rail, slider, "actuated", float(slider @ rail), limits),
        revolute("u1", u1, slider),
        revolute("u2", np.cross(d, u1), slider),
        *_spherical(tip, d, u1),
    ]
    return {"name": name, "joints": joints, **_beams(link, [("strut", "u2", slider, tip)])}


def upr_leg(name: str, base, tip, plane_normal, hinge_axis, limits, link=None) -> dict:
    """U-P-R: a universal joint at the base whose first axis is ``hinge_axis`` (fixed
    to the base) and second the normal of the legs' plane, the slide, and a revolute
    at the platform parallel to that normal."""
    base, tip = np.asarray(base, float), np.asarray(tip, float)
    d = (tip - base) / np.linalg.norm(tip - base)
    joints = [
        revolute("u1", hinge_axis, base),
        revolute("u2", plane_normal, base),
        prismatic("slide", d, base, "actuated", float(np.linalg.norm(tip - base)), limits),
        revolute("r", plane_normal, tip),
    ]
    return {"name": name, "joints": joints, **_strut(link, "u2", base, tip)}


def spr_leg(name: str, base, tip, hinge_axis, limits, link=None) -> dict:
    """S-P-R: a spherical joint at the base, the slide, a revolute at the platform
    along ``hinge_axis``."""
    base, tip = np.asarray(base, float), np.asarray(tip, float)
    d = (tip - base) / np.linalg.norm(tip - base)
    sphere = _spherical(base, d, hinge_axis)
    joints = [
        *sphere,
        prismatic("slide", d, base, "actuated", float(np.linalg.norm(tip - base)), limits),
        revolute("r", hinge_axis, tip),
    ]
    return {"name": name, "joints": joints, **_strut(link, "s3", base, tip)}
