"""A stick figure of any Pinocchio model, for models whose own visuals the viewer cannot
draw (the meshes of example-robot-data lose parts or render black in Meshcat's page).

Every joint is a sphere at its axis, coloured by its role; every link is a cylinder from
its parent joint to the next joint; the end-effector (or platform) frame is a cube on a
stub from its joint. Sizes follow the model's own reach.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np
import pinocchio as pin

__all__ = ["JOINT_COLOURS", "stick_figure"]

LINK_COLOUR = (0.12, 0.47, 0.71, 1.0)
"""Links: blue, as link 1 of pkmkit's own models."""
END_COLOUR = (0.17, 0.63, 0.17, 1.0)
"""The end-effector or platform frame: green, as pkmkit's platforms."""
JOINT_COLOURS = {
    "actuated": (1.0, 0.5, 0.05, 1.0),
    "passive": (0.55, 0.55, 0.55, 1.0),
    "virtual": (0.85, 0.85, 0.85, 1.0),
}
"""Joints by role: actuated orange, passive grey, virtual light grey."""


def _shapes():
    try:
        import coal as fcl
    except ImportError:  # pragma: no cover - Pinocchio before 3.4
        import hppfcl as fcl
    return fcl


def _along(vector: np.ndarray) -> pin.SE3:
    """A placement at the middle of ``vector`` whose z axis runs along it."""
    length = float(np.linalg.norm(vector))
    z = vector / length
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return pin.SE3(np.column_stack([x, np.cross(z, x), z]), 0.5 * vector)


def stick_figure(
    model: pin.Model,
    end_frame: str,
    actuated: Collection[str] = (),
    virtual: Collection[str] = (),
    reached_frames: Collection[str] = (),
) -> pin.GeometryModel:
    """Visual geometry of ``model`` as a stick figure, its ``end_frame`` marked; joints
    named in ``actuated`` and ``virtual`` are coloured by role, the others passive (all
    joints of a serial arm are actuated: pass them all). ``reached_frames`` (the loop
    closures' frames) get a link from their joint, so that a closed loop is drawn closed."""
    fcl = _shapes()
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    reach = max(
        [np.linalg.norm(data.oMi[j].translation) for j in range(1, model.njoints)]
        + [np.linalg.norm(data.oMf[f].translation) for f in range(model.nframes)]
        + [0.1]
    )
    radius = 0.025 * reach
    geometry = pin.GeometryModel()

    def add(name: str, joint: int, placement: pin.SE3, shape, colour) -> None:
        item = pin.GeometryObject(name, joint, placement, shape)
        item.meshColor = np.array(colour)
        item.overrideMaterial = True
        geometry.addGeometryObject(item)

    for j in range(1, model.njoints):
        name = model.names[j]
        role = "actuated" if name in actuated else "virtual" if name in virtual else "passive"
        add(f"joint_{name}", j, pin.SE3.Identity(), fcl.Sphere(radius), JOINT_COLOURS[role])
        offset = model.jointPlacements[j].translation
        if np.linalg.norm(offset) > 1e-6 * reach:
            shape = fcl.Cylinder(0.5 * radius, float(np.linalg.norm(offset)))
            add(f"link_to_{name}", int(model.parents[j]), _along(offset), shape, LINK_COLOUR)
    for name in dict.fromkeys([end_frame, *reached_frames]):
        frame = model.frames[model.getFrameId(name)]
        offset = frame.placement.translation
        if np.linalg.norm(offset) > 1e-6 * reach:
            shape = fcl.Cylinder(0.5 * radius, float(np.linalg.norm(offset)))
            add(f"link_to_{name}", int(frame.parentJoint), _along(offset), shape, LINK_COLOUR)
    frame = model.frames[model.getFrameId(end_frame)]
    cube = fcl.Box(*(3 * [2.2 * radius]))
    add("end_effector", int(frame.parentJoint), frame.placement, cube, END_COLOUR)
    return geometry
