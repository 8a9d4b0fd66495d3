"""Task coordinates of a machine: their values and rates for a platform pose.

Task coordinates are named ``x y z roll pitch yaw`` (m, rad):

* ``x y z`` is the platform centre;
* for a 6-dof machine, ``roll pitch yaw`` give ``Q = rpy(roll, pitch, yaw)``;
* for a machine with a passive leg, ``roll`` and ``pitch`` define the tool axis
  ``Q e_z = rpy(roll, pitch, 0) e_z``, and the rest of Q is what the leg allows
  (:mod:`pkmkit.kinematics.platform`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..core.validate import real_array
from ..errors import InvalidParameter
from ..spatial.pose import Pose

__all__ = [
    "TASK_UNITS",
    "task_array",
    "task_jacobian",
    "task_jacobian_batch",
    "task_text",
    "task_values",
    "task_values_batch",
]

TASK_UNITS = {"x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
"""Unit of each task coordinate (SI)."""


def _tidy(value: float, digits: int) -> float:
    """``value`` rounded to ``digits`` significant digits, with -0 and values below
    1e-12 (rounding noise of a pose at the origin) turned into 0."""
    value = float(value)
    return 0.0 if abs(value) < 1e-12 else float(f"{value:.{digits}g}") + 0.0


def task_text(names: Sequence[str], values, digits: int = 4, si: bool = False) -> str:
    """Task coordinates as people read them: ``x = 0.01 m, roll = 5°`` (angles in degrees;
    with ``si`` also in rad), ``digits`` significant digits, never ``-0``."""
    parts = []
    for name, value in zip(names, np.asarray(values, dtype=float).ravel()):
        if TASK_UNITS[name] == "rad":
            text = f"{name} = {_tidy(np.degrees(value), digits):.{digits}g}°"
            parts.append(text + (f" ({_tidy(value, digits):.{digits}g} rad)" if si else ""))
        else:
            parts.append(f"{name} = {_tidy(value, digits):.{digits}g} m")
    return ", ".join(parts)


def task_array(values, names: Sequence[str]) -> np.ndarray:
    """Check and convert task-coordinate values (SI) given for the coordinates ``names``.

    Real numbers only (Python or NumPy): strings, booleans and complex numbers are
    refused rather than converted.
    """
    array = real_array("task coordinates", values, "m, rad").ravel()
    if array.size != len(names):
        raise InvalidParameter(
            "task coordinates", array.tolist(), f"need {len(names)} values ({' '.join(names)})"
        )
    if not np.all(np.isfinite(array)):
        raise InvalidParameter("task coordinates", array.tolist(), "values must be finite")
    return array


def _tool_angles(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Roll and pitch of the tool axis a = rpy(roll, pitch, 0) e_z (last axis of ``axis``)."""
    roll = np.arctan2(-axis[..., 1], np.hypot(axis[..., 0], axis[..., 2]))
    return roll, np.arctan2(axis[..., 0], axis[..., 2])


def task_values_batch(
    positions: np.ndarray, rotations: np.ndarray, names: Sequence[str]
) -> np.ndarray:
    """Task coordinates ``names`` of poses (..., 3), (..., 3, 3) → (..., len(names))."""
    if "yaw" in names:
        raise InvalidParameter("task coordinates", list(names), "yaw is not a passive-leg task")
    roll, pitch = _tool_angles(rotations[..., :, 2])
    values = {
        "x": positions[..., 0],
        "y": positions[..., 1],
        "z": positions[..., 2],
        "roll": roll,
        "pitch": pitch,
    }
    return np.stack([values[name] for name in names], axis=-1)


def task_values(pose: Pose, names: Sequence[str]) -> np.ndarray:
    """The task coordinates ``names`` of ``pose`` (tool-axis roll and pitch)."""
    return task_values_batch(pose.position, pose.rotation, names)


def task_jacobian_batch(rotations: np.ndarray, names: Sequence[str]) -> np.ndarray:
    """d(task)/dt for twists t = [ω; ṗ] (book order, world axes), shape (..., n, 6)."""
    a = rotations[..., :, 2]
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    rho = np.hypot(ax, az)
    zero, one = np.zeros_like(ax), np.ones_like(ax)
    # ȧ = ω × a, and the gradients of roll and pitch with respect to a (|a| = 1).
    d_roll = np.stack([ay * ax / rho, -rho, ay * az / rho], axis=-1)
    d_pitch = np.stack([az, zero, -ax], axis=-1) / (rho**2)[..., None]
    cross = np.stack(
        [
            np.stack([zero, az, -ay], -1),
            np.stack([-az, zero, ax], -1),
            np.stack([ay, -ax, zero], -1),
        ],
        axis=-2,
    )  # ȧ = cross @ ω
    rows = {
        "x": np.stack([zero, zero, zero, one, zero, zero], -1),
        "y": np.stack([zero, zero, zero, zero, one, zero], -1),
        "z": np.stack([zero, zero, zero, zero, zero, one], -1),
    }
    for name, gradient in (("roll", d_roll), ("pitch", d_pitch)):
        angular = np.einsum("...i,...ij->...j", gradient, cross)
        rows[name] = np.concatenate([angular, np.zeros_like(angular)], axis=-1)
    return np.stack([rows[name] for name in names], axis=-2)


def task_jacobian(pose: Pose, names: Sequence[str]) -> np.ndarray:
    """d(task)/dt for a twist t = [ω; ṗ] (book order, world axes), shape (n, 6)."""
    return task_jacobian_batch(pose.rotation, names)
