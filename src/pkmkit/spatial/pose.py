"""Platform poses and the axis conventions of pkmkit.

Conventions:

* SI units: m, rad, N, N·m.
* World frame ``O-xyz`` at the base centre, z up; the pose is that of the platform
  frame ``P-x'y'z'`` at the platform centre.
* Orientation ``Q = Rz(yaw) Ry(pitch) Rx(roll)``.
* The book's twist is ``t = [ω; ṗ]`` (6.3), so every matrix that pkmkit computes is in
  the *book order* ``rx ry rz x y z``. Pinocchio's order ``x y z rx ry rz`` and the
  display order of Table 6.1 are reached with :func:`reorder`, the one place where
  axes are permuted.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..errors import InvalidParameter

__all__ = [
    "BOOK_AXES",
    "BOOK_FROM_PINOCCHIO",
    "CARTESIAN_AXES",
    "Pose",
    "PoseInput",
    "reorder",
    "rodrigues",
    "rodrigues_batch",
    "rotation_about",
    "rotation_log",
    "rotation_rpy",
    "rpy_from_rotation",
    "skew",
]

BOOK_AXES: tuple[str, ...] = ("rx", "ry", "rz", "x", "y", "z")
"""Axis order of the book's twist (6.3) and of every pkmkit matrix."""

CARTESIAN_AXES: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")
"""Axis order of Pinocchio's spatial vectors and of Table 6.1."""

BOOK_FROM_PINOCCHIO: list[int] = [CARTESIAN_AXES.index(axis) for axis in BOOK_AXES]
"""Row index that takes a Pinocchio Jacobian ([v; ω]) to the book order ([ω; v])."""


def rotation_rpy(roll, pitch, yaw) -> np.ndarray:
    """Rotation ``Rz(yaw) Ry(pitch) Rx(roll)`` (angles in rad): 3×3, or (..., 3, 3) for
    arrays of angles."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    R = np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp + 0 * cy, cp * sr, cp * cr],
        ]
    )
    return np.moveaxis(R, (0, 1), (-2, -1))


def skew(v: np.ndarray) -> np.ndarray:
    """The matrix [v]× with [v]× u = v × u, for v (3,)."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def rodrigues(axis: np.ndarray, angle) -> np.ndarray:
    """Rotation by ``angle`` (rad; scalar or array (...)) about the unit ``axis`` (3,):
    I + sin θ [a]× + (1 − cos θ) [a]×², shape (3, 3) or (..., 3, 3)."""
    W = skew(np.asarray(axis, dtype=float))
    angle = np.asarray(angle, dtype=float)[..., None, None]
    return np.eye(3) + np.sin(angle) * W + (1 - np.cos(angle)) * (W @ W)


def rodrigues_batch(rotation_vectors: np.ndarray) -> np.ndarray:
    """exp([φ]×) of rotation vectors φ (..., 3) (rad), shape (..., 3, 3)."""
    phi = np.asarray(rotation_vectors, dtype=float)
    angle = np.linalg.norm(phi, axis=-1)[..., None, None]
    W = np.zeros((*phi.shape[:-1], 3, 3))
    W[..., 0, 1], W[..., 0, 2], W[..., 1, 2] = -phi[..., 2], phi[..., 1], -phi[..., 0]
    W = W - np.swapaxes(W, -1, -2)
    small = angle < 1e-8
    with np.errstate(invalid="ignore", divide="ignore"):
        a = np.where(small, 1.0 - angle**2 / 6, np.sin(angle) / angle)
        b = np.where(small, 0.5 - angle**2 / 24, (1 - np.cos(angle)) / angle**2)
    return np.eye(3) + a * W + b * (W @ W)


def rotation_about(axis: int, angle) -> np.ndarray:
    """Rotations about the coordinate axis ``axis`` (0: x, 1: y, 2: z), (..., 3, 3),
    written out (cos and sin exactly in place, no rounding of 1 − (1 − cos θ))."""
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(angle), np.zeros_like(angle)
    rows = {
        0: [[one, zero, zero], [zero, c, -s], [zero, s, c]],
        1: [[c, zero, s], [zero, one, zero], [-s, zero, c]],
        2: [[c, -s, zero], [s, c, zero], [zero, zero, one]],
    }[axis]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector (axis × angle, rad) of rotation matrices (..., 3, 3): the
    inverse of :func:`rodrigues`, through the unit quaternion (robust at every angle)."""
    R = np.asarray(R, dtype=float)
    trace = R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2]
    vee = np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )
    # Near angle π the skew part vanishes: take the axis from R + Rᵀ − (tr R − 1) I,
    # which is 2 (1 − cos θ) a aᵀ, oriented by the skew part.
    outer = R + np.swapaxes(R, -1, -2) - (trace - 1.0)[..., None, None] * np.eye(3)
    column = np.argmax(np.stack([outer[..., k, k] for k in range(3)], axis=-1), axis=-1)
    from_outer = np.take_along_axis(outer, column[..., None, None], -1)[..., 0]
    sign = np.where(np.einsum("...i,...i->...", from_outer, vee) < 0, -1.0, 1.0)
    axis = np.where((trace < -0.9)[..., None], from_outer * sign[..., None], vee)
    norm = np.linalg.norm(axis, axis=-1, keepdims=True)
    sine = 0.5 * np.linalg.norm(vee, axis=-1)
    angle = np.arctan2(sine, 0.5 * (trace - 1.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(norm > 0, axis / norm, 0.0)
    small = angle < 1e-6  # first order: the skew part itself
    return np.where(small[..., None], 0.5 * vee, unit * angle[..., None])


def rpy_from_rotation(R: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (rad) of a rotation matrix (or of (..., 3, 3) matrices, giving
    (..., 3)): the inverse of :func:`rotation_rpy`."""
    R = np.asarray(R)
    pitch = np.arctan2(-R[..., 2, 0], np.hypot(R[..., 0, 0], R[..., 1, 0]))
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)


def _as_axes(axes: Sequence[str]) -> tuple[str, ...]:
    axes = tuple(axes)
    if sorted(axes) != sorted(BOOK_AXES):
        raise InvalidParameter("axes", axes, f"must be a permutation of {BOOK_AXES}")
    return axes


def reorder(array: np.ndarray, source: Sequence[str], target: Sequence[str]) -> np.ndarray:
    """Permute a 6-vector or a 6×6 matrix from axis order ``source`` to ``target``.

    Works on the last axis of a vector and on both axes of a matrix (stacked arrays
    of shape (..., 6) or (..., 6, 6) are accepted).
    """
    source, target = _as_axes(source), _as_axes(target)
    index = [source.index(label) for label in target]
    array = np.asarray(array)
    if array.shape[-2:] == (6, 6):
        return array[..., index, :][..., :, index]
    if array.shape[-1:] == (6,):
        return array[..., index]
    raise InvalidParameter("array shape", array.shape, "expected (..., 6) or (..., 6, 6)")


@dataclass(frozen=True, eq=False)
class Pose:
    """A platform pose: the position of P (m) and the orientation Q, in world axes.

    Two poses are equal when their arrays are equal entry by entry.
    """

    position: np.ndarray
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self) -> None:
        try:
            position = np.asarray(self.position, dtype=float)
            rotation = np.asarray(self.rotation, dtype=float)
        except (TypeError, ValueError) as err:
            raise InvalidParameter(
                "pose", (self.position, self.rotation), "must be numbers"
            ) from err
        if position.shape != (3,) or not np.all(np.isfinite(position)):
            raise InvalidParameter("pose position", self.position, "need 3 finite values (m)")
        if rotation.shape != (3, 3) or not np.all(np.isfinite(rotation)):
            raise InvalidParameter("pose rotation", self.rotation, "need a finite 3x3 matrix")
        if not np.allclose(rotation.T @ rotation, np.eye(3), atol=1e-9) or (
            np.linalg.det(rotation) < 0
        ):
            raise InvalidParameter("pose rotation", self.rotation, "not a rotation matrix")
        position.setflags(write=False)
        rotation.setflags(write=False)
        object.__setattr__(self, "position", position)
        object.__setattr__(self, "rotation", rotation)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Pose):
            return NotImplemented
        return bool(
            np.array_equal(self.position, other.position)
            and np.array_equal(self.rotation, other.rotation)
        )

    def __hash__(self) -> int:
        return hash((self.position.tobytes(), self.rotation.tobytes()))

    @classmethod
    def from_xyz_rpy(
        cls,
        x: float,
        y: float,
        z: float,
        roll: float = 0.0,
        pitch: float = 0.0,
        yaw: float = 0.0,
    ) -> Pose:
        """Pose from a position (m) and roll, pitch, yaw angles (rad)."""
        try:
            values = np.array([x, y, z, roll, pitch, yaw], dtype=float)
        except (TypeError, ValueError) as err:
            raise InvalidParameter("pose", [x, y, z, roll, pitch, yaw], "must be numbers") from err
        if not np.all(np.isfinite(values)):
            raise InvalidParameter("pose", values.tolist(), "values must be finite")
        return cls(values[:3], rotation_rpy(*values[3:]))

    def rpy(self) -> np.ndarray:
        """Roll, pitch, yaw (rad) of the orientation (see :func:`rpy_from_rotation`)."""
        return rpy_from_rotation(self.rotation)

    def xyz_rpy(self) -> np.ndarray:
        """The six numbers ``x y z roll pitch yaw`` (m, rad)."""
        return np.concatenate([self.position, self.rpy()])

    def moved(self, twist) -> Pose:
        """This pose moved by the displacement [θ; δ] (rad, m; world axes): turned by the
        rotation vector θ about its own position, then shifted by δ."""
        twist = np.asarray(twist, dtype=float)
        angle = float(np.linalg.norm(twist[:3]))
        R = np.eye(3) if angle == 0 else rodrigues(twist[:3] / angle, angle)
        return Pose(self.position + twist[3:], R @ self.rotation)

    def displaced(self, twist_book: np.ndarray) -> Pose:
        """The pose moved by a small twist ``[δθ; δp]`` (rad, m; book order, world axes).

        The rotation vector δθ is applied on the left (world axes) through the
        exponential map, and the translation is that of the platform centre.
        """
        twist_book = np.asarray(twist_book, dtype=float)
        rotvec, dp = twist_book[:3], twist_book[3:]
        angle = np.linalg.norm(rotvec)
        R = np.eye(3) if angle < 1e-300 else rodrigues(rotvec / angle, angle)
        return Pose(self.position + dp, R @ self.rotation)


PoseInput = Pose | Sequence[float] | np.ndarray | None
"""A platform pose: ``None`` (the reference pose), a :class:`Pose`, or the task
coordinates in SI units."""
