"""Parasitic motions of a machine of lower mobility: the pose coordinates that are not
task coordinates, which the legs' constraints set (x, y and yaw of a 3-PRS head, say).

Each is given from the reference pose: translations in m, rotations (roll, pitch, yaw
of the platform frame) in rad. A 6-dof machine has none.
"""

from __future__ import annotations

import numpy as np

from ..design.base import Design
from ..registry import route
from ..spatial.pose import Pose, rpy_from_rotation

__all__ = ["PARASITIC_UNITS", "parasitic_batch", "parasitic_motion", "parasitic_names"]

_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")
PARASITIC_UNITS = {"x": "µm", "y": "µm", "z": "µm", "roll": "µrad", "pitch": "µrad", "yaw": "µrad"}
"""The unit each parasitic motion is shown in (values are SI; ×1e6 to show)."""


def parasitic_names(design: Design) -> tuple[str, ...]:
    """The pose coordinates of ``design`` that are not task coordinates."""
    if not design.constrained:
        return ()
    return tuple(name for name in _NAMES if name not in design.task_coordinates)


def _reference(design: Design) -> np.ndarray:
    return route(design).platform_pose(None)[0].xyz_rpy()


def parasitic_motion(design: Design, pose: Pose) -> dict[str, float]:
    """The parasitic motions of ``pose`` from the reference pose (m, rad), by name."""
    names = parasitic_names(design)
    if not names:
        return {}
    change = pose.xyz_rpy() - _reference(design)
    return {name: float(change[_NAMES.index(name)]) + 0.0 for name in names}


def parasitic_batch(
    design: Design, positions: np.ndarray, rotations: np.ndarray
) -> dict[str, np.ndarray]:
    """:func:`parasitic_motion` of stacked poses (N, 3), (N, 3, 3), by name (N,)."""
    names = parasitic_names(design)
    if not names:
        return {}
    pose = np.concatenate([positions, rpy_from_rotation(rotations)], axis=-1)
    change = pose - _reference(design)
    return {name: change[:, _NAMES.index(name)] for name in names}
