"""Where a closed chain design may not go: joints outside their ranges, universal and
spherical joints tilted past their cones, and poses at or below the base plane.

The checks mark rows of a stack of poses (``marks``: per row the failing leg, what
fails, its value, whether it is a limit of a joint, and the limit), so that a batch
masks them with a status and a single pose raises the row's error
(:class:`~pkmkit.errors.JointOutOfRange` for a joint's limit,
:class:`~pkmkit.errors.UnreachablePose` below the base).

A joint's *reading* is its ``home`` reading plus its value in the chain (m, or degrees
for a revolute). A cone bounds the angle between the link's direction through a U or S
joint and its direction at the reference pose: with R_g the rotation of the joint's
revolutes (their product of exponentials about their common centre) and d the link's
direction there at the reference, the tilt is acos(d · R_g d).
"""

from __future__ import annotations

import numpy as np

from ..design.chain import ChainDesign
from ..errors import JointOutOfRange, UnreachablePose
from ..spatial.pose import rodrigues

__all__ = [
    "allowed_readings",
    "check_above_base",
    "check_ranges",
    "error_of",
    "limit_error",
    "new_marks",
    "platform_joints",
    "reading_unit",
]

_SLACK = 1e-9
"""Relative slack of a limit: a pose on the limit to rounding is within it."""


def new_marks(N: int):
    """Per row: failed leg, quantity, value, out of range, bound (all unset)."""
    return (
        np.full(N, "", dtype=object),
        np.full(N, "", dtype=object),
        np.full(N, np.nan),
        np.zeros(N, bool),
        np.full(N, np.nan),
    )


def error_of(marks, row: int) -> UnreachablePose | None:
    """The error of ``row`` of ``marks``, or None where nothing failed."""
    failed, quantity, value, out_of_range, bound = marks
    if failed[row] == "":
        return None
    leg = str(failed[row])
    if out_of_range[row]:
        joint, unit = str(quantity[row]).split("|")
        return JointOutOfRange(leg, joint, float(value[row]), float(bound[row]), unit)
    return UnreachablePose(leg, str(quantity[row]), float(value[row]), "the chain cannot close")


def _mark(marks, rows, leg: str, what: str, unit: str, values, limit: float) -> None:
    failed, quantity, value, out_of_range, bound = marks
    rows = rows & (failed == "")
    failed[rows], quantity[rows] = leg, f"{what}|{unit}"
    value[rows], bound[rows], out_of_range[rows] = values[rows], limit, True


def reading_unit(joint) -> tuple[float, str]:
    """The factor from a joint's SI reading to the unit it is shown in, and that unit."""
    return (float(np.degrees(1.0)), "deg") if joint.type == "revolute" else (1.0, "m")


def allowed_readings(joint) -> tuple[float, float]:
    """A ranged joint's lowest and highest reading (SI) that count as within its range:
    the range widened by :data:`_SLACK` of its larger bound in the unit it is shown in
    (at least 1 m or 1°)."""
    scale, _ = reading_unit(joint)
    low, high = joint.range
    slack = _SLACK * max(abs(low) * scale, abs(high) * scale, 1.0) / scale
    return low - slack, high + slack


def check_ranges(design: ChainDesign, q: list[np.ndarray], ok: np.ndarray, marks) -> None:
    """Mark the rows of ``ok`` where a joint leaves its range or a U or S joint its cone
    (the first such joint per row); ``q`` holds each leg's joint values (N, n_leg)."""
    for i, k in design.ranged_joints:
        leg, joint = design.legs[i], design.legs[i].joints[k]
        assert joint.range is not None  # ranged_joints lists only those
        scale, unit = reading_unit(joint)
        readings = joint.home + q[i][:, k]
        lowest, highest = allowed_readings(joint)
        shown = readings * scale
        low, high = (b * scale for b in joint.range)
        _mark(marks, ok & (readings < lowest), leg.name, joint.name, unit, shown, low)
        _mark(marks, ok & (readings > highest), leg.name, joint.name, unit, shown, high)
    for i, leg in enumerate(design.legs):
        for first, group, direction in leg.cones:
            rotation = np.eye(3)
            for k in group:
                rotation = rotation @ rodrigues(np.array(leg.joints[k].axis), q[i][:, k])
            cosine = np.clip(np.einsum("i,nij,j->n", direction, rotation, direction), -1, 1)
            tilt = np.degrees(np.arccos(cosine))
            limit = float(np.degrees(leg.joints[first].cone or 0.0))
            outside = ok & (tilt > limit * (1 + _SLACK))
            _mark(marks, outside, leg.name, f"{leg.joints[first].name}_tilt", "deg", tilt, limit)


def platform_joints(design: ChainDesign) -> np.ndarray:
    """Each leg's last joint (its platform joint) in the platform frame, (n_legs, 3)."""
    reference = design.reference_pose
    points = np.array([leg.joints[-1].location for leg in design.legs]) - reference.position
    return points @ reference.rotation


def check_above_base(design: ChainDesign, positions, rotations, marks) -> None:
    """Mark the rows where the platform centre, or a leg's platform joint, is not above
    the base plane (z = 0 of the base frame): never a result."""
    failed, quantity, value, _, _ = marks
    rows = (failed == "") & ~(positions[:, 2] > 0)
    failed[rows], quantity[rows], value[rows] = "platform", "z", positions[rows, 2]
    for leg, local in zip(design.legs, platform_joints(design)):
        z = (rotations @ local)[:, 2] + positions[:, 2]
        rows = (failed == "") & ~(z > 0)
        failed[rows], quantity[rows], value[rows] = leg.name, "z of its platform joint", z[rows]


def limit_error(
    design: ChainDesign, position: np.ndarray, rotation: np.ndarray, q: list[np.ndarray]
) -> UnreachablePose | None:
    """The error of one closed pose (position (3,), rotation (3, 3), each leg's joint
    values): below the base, or a joint past its limit; None where it is allowed."""
    marks = new_marks(1)
    check_above_base(design, np.asarray(position)[None], np.asarray(rotation)[None], marks)
    check_ranges(design, [np.asarray(v)[None] for v in q], marks[0] == "", marks)
    return error_of(marks, 0)
