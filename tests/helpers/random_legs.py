"""Random machines of six legs, each a U-P-S or S-P-U strut, a P-U-S or P-S-U carriage
leg or an R-U-S crank leg (in random order and orientation, with springs on links,
carriages and cranks and ranges on the actuators): the closed-form legs of the chain
kernel against its generic Newton on machines nobody drew."""

from __future__ import annotations

import numpy as np

from pkmkit import Pose
from pkmkit.design.chain import Chain, ChainDesign, ChainJoint

LEG_KINDS = ("UPS", "SPU", "PUS", "PSU", "RUS")


def _unit(v):
    return v / np.linalg.norm(v)


def _across(rng, direction):
    """A random unit vector at least 30° away from ``direction``."""
    while True:
        v = _unit(rng.normal(size=3))
        if np.linalg.norm(np.cross(v, direction)) > 0.5:
            return v


def _revolute(name, axis, at, role="passive", **extra):
    return ChainJoint(
        name, "revolute", tuple(map(float, axis)), tuple(map(float, at)), role, **extra
    )


def _prismatic(name, axis, at, role, **extra):
    return ChainJoint(
        name, "prismatic", tuple(map(float, axis)), tuple(map(float, at)), role, **extra
    )


def _u(rng, at, line, outer_first):
    """A U at ``at``: outer axis random, link-side axis across it and the line."""
    outer = _across(rng, line)
    inner = _unit(np.cross(outer, line)) * rng.choice([-1.0, 1.0])
    axes = (outer, inner) if outer_first else (inner, outer)
    return [_revolute(f"u{k}", a, at) for k, a in enumerate(axes)]


def _s(rng, at, outer_first):
    """An S at ``at``: its middle axis across the two others (at any angle to each other)."""
    frame = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    angle = rng.uniform(0.4, np.pi - 0.4)
    outer, middle = frame[:, 0], frame[:, 1]
    inner = np.cos(angle) * frame[:, 0] + np.sin(angle) * frame[:, 2]
    axes = (outer, middle, inner) if outer_first else (inner, middle, outer)
    return [_revolute(f"s{k}", a, at) for k, a in enumerate(axes)]


def _link_springs(rng, a, b, tag):
    """A beam's six springs at a point of the link, and a revolute spring off the line."""
    frame = np.linalg.qr(np.column_stack([b - a, rng.normal(size=(3, 2))]))[0]
    at = a + rng.uniform(0.2, 0.8) * (b - a)
    out = [
        _prismatic(f"{tag}p{k}", frame[:, k], at, "virtual", stiffness=float(k_))
        for k, k_ in enumerate(rng.uniform(1e7, 1e9, 3))
    ]
    out += [
        _revolute(f"{tag}r{k}", frame[:, k], at, "virtual", stiffness=float(k_))
        for k, k_ in enumerate(rng.uniform(1e4, 1e6, 3))
    ]
    off = at + 0.05 * frame[:, 1]
    out.append(_revolute(f"{tag}off", _unit(rng.normal(size=3)), off, "virtual"))
    return out


def random_leg(rng, kind: str, name: str, a, b) -> Chain:
    """One leg of ``kind`` from its base-side centre ``a`` to its platform joint ``b``."""
    line = _unit(b - a)
    length = float(np.linalg.norm(b - a))
    stroke = (0.7 * length, 1.3 * length)
    if kind in ("UPS", "SPU"):
        first = _u(rng, a, line, True) if kind == "UPS" else _s(rng, a, True)
        last = _s(rng, b, False) if kind == "UPS" else _u(rng, b, line, False)
        mid = [
            *_link_springs(rng, a, a + 0.4 * (b - a), "c"),
            _prismatic("slide", line, a, "actuated", home=length, range=stroke),
            *_link_springs(rng, a + 0.5 * (b - a), b, "r"),
        ]
        joints = first + mid + last
    else:
        if kind == "RUS":
            z = _across(rng, line)
            o = a + 0.2 * _across(rng, z) * rng.uniform(0.5, 1.5)
            drive = _revolute("crank", z, o, "actuated", home=0.1, range=(-1.0, 1.2))
            carried = [_revolute("crank_v", _unit(rng.normal(size=3)), (o + a) / 2, "virtual")]
        else:
            d = _unit(rng.normal(size=3))
            while abs(d @ line) < 0.3:  # a slide well away from across the link
                d = _unit(rng.normal(size=3))
            drive = _prismatic("carriage", d, a - 0.3 * d, "actuated", home=0.0, range=(-0.4, 0.4))
            carried = [_revolute("carriage_v", _unit(rng.normal(size=3)), a + 0.02, "virtual")]
        u_first = kind in ("PUS", "RUS")
        first = _u(rng, a, line, True) if u_first else _s(rng, a, True)
        last = _s(rng, b, False) if u_first else _u(rng, b, line, False)
        joints = [drive, *carried, *first, *_link_springs(rng, a, b, "l"), *last]
    return Chain(name, tuple(joints))


def random_machine(seed: int, kinds: tuple[str, ...] | None = None) -> ChainDesign:
    """Six random legs between a base circle and a platform circle (0.3–0.5 m apart)."""
    rng = np.random.default_rng(seed)
    kinds = kinds or tuple(rng.choice(LEG_KINDS, 6))
    centre = np.array([0.0, 0.0, rng.uniform(0.5, 0.8)])
    tilt = np.linalg.qr(np.eye(3) + 0.1 * rng.normal(size=(3, 3)))[0]
    tilt *= np.sign(np.diag(tilt))  # a small rotation
    if np.linalg.det(tilt) < 0:
        tilt[:, 2] *= -1
    legs = []
    for i, kind in enumerate(kinds):
        angle = 2 * np.pi * i / 6 + rng.uniform(-0.3, 0.3)
        a = np.array([0.5 * np.cos(angle), 0.5 * np.sin(angle), rng.uniform(0.0, 0.1)])
        back = angle + rng.choice([-1, 1]) * rng.uniform(0.6, 1.2)
        b = centre + tilt @ np.array([0.2 * np.cos(back), 0.2 * np.sin(back), 0.0])
        legs.append(random_leg(rng, str(kind), f"leg{i}", a, b))
    return ChainDesign(
        name=f"random{seed}",
        task_coordinates=("x", "y", "z", "roll", "pitch", "yaw"),
        reference_pose=Pose(centre, tilt),
        k_act=float(rng.uniform(1e7, 1e8)),
        legs=tuple(legs),
    )
