"""A second, independent reading of every URDF: yourdfpy against Pinocchio's urdfdom.

``pkmkit check`` and model folders read by the Pinocchio route go through both parsers.
The two must agree on the movable joints (names and types) and on the placement of
every link, at the zero configuration and at a few fixed random ones; a file that one
parser reads differently from the other is refused, since neither reading can then be
trusted.
"""

from __future__ import annotations

import contextlib
import io
import logging
from collections.abc import Iterator

import numpy as np
import pinocchio as pin

from ..errors import ModelFileError
from .models import PRISMATIC_JOINTS, REVOLUTE_JOINTS

__all__ = ["PLACEMENT_TOLERANCE", "compare_parsers"]

PLACEMENT_TOLERANCE = 1e-12
"""Largest accepted gap between the two parsers' link placements (m, and rotation
matrix entries)."""

_TYPES = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}


def _pinocchio_type(shortname: str) -> str:
    if shortname in REVOLUTE_JOINTS:
        return "revolute"
    return "prismatic" if shortname in PRISMATIC_JOINTS else shortname


@contextlib.contextmanager
def _quiet(logger: str) -> Iterator[None]:
    """A third-party logger's messages held back while it runs: its failures reach the
    user as one line of pkmkit's, from the exception."""
    log = logging.getLogger(logger)
    level, log.level = log.level, logging.CRITICAL + 1
    try:
        yield
    finally:
        log.setLevel(level)


def _yourdfpy_robot(urdf: str, source: str):
    import yourdfpy

    try:
        with _quiet("yourdfpy"):  # it logs its own complaints on stderr
            robot = yourdfpy.URDF.load(io.BytesIO(urdf.encode("utf-8")), load_meshes=False)
    except Exception as err:  # yourdfpy raises many kinds on malformed files
        raise ModelFileError(source, f"yourdfpy cannot read it: {err}") from err
    if not robot.validate():
        raise ModelFileError(source, "yourdfpy finds it invalid")
    return robot


def compare_parsers(model: pin.Model, urdf: str, source: str = "<string>", samples: int = 3):
    """Check that yourdfpy reads ``urdf`` as the Pinocchio ``model`` built from it.

    Raises:
        ModelFileError: naming the file, and the joint or link and the two readings
            where they differ.
    """
    robot = _yourdfpy_robot(urdf, source)
    movable = {
        name: _TYPES.get(joint.type, joint.type)
        for name, joint in robot.joint_map.items()
        if joint.type not in ("fixed", "floating", "planar")
    }
    ours = {
        model.names[j]: _pinocchio_type(model.joints[j].shortname())
        for j in range(1, model.njoints)
    }
    if set(movable) != set(ours):
        theirs_only, ours_only = sorted(set(movable) - set(ours)), sorted(set(ours) - set(movable))
        raise ModelFileError(
            source,
            f"the parsers disagree on the joints: only yourdfpy reads {theirs_only[:3]}, "
            f"only Pinocchio reads {ours_only[:3]}",
        )
    for name, kind in movable.items():
        if kind != ours[name]:
            raise ModelFileError(
                source, f"joint '{name}' is {kind} for yourdfpy and {ours[name]} for Pinocchio"
            )
    data = model.createData()
    rng = np.random.default_rng(20261214)
    root = robot.base_link
    for sample in range(samples + 1):
        q = np.zeros(model.nq) if sample == 0 else rng.uniform(-0.5, 0.5, model.nq)
        robot.update_cfg(
            {model.names[j]: q[model.joints[j].idx_q] for j in range(1, model.njoints)}
        )
        pin.framesForwardKinematics(model, data, q)
        for link in robot.link_map:
            if not model.existFrame(link, pin.FrameType.BODY):
                raise ModelFileError(source, f"link '{link}' is not a body of Pinocchio's model")
            theirs = robot.get_transform(link, root)
            mine = data.oMf[model.getFrameId(link, pin.FrameType.BODY)].homogeneous
            gap = float(np.abs(theirs - mine).max())
            if not gap <= PLACEMENT_TOLERANCE:
                raise ModelFileError(
                    source,
                    f"link '{link}' is placed {gap:.3g} apart by yourdfpy and Pinocchio "
                    f"(tolerance {PLACEMENT_TOLERANCE:g})",
                )
