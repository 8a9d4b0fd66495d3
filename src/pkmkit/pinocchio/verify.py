"""Model folders are verified before use: their geometry and their sidecar must be the
design's.

A folder written by ``pkmkit urdf`` (or edited by a user) is read by Pinocchio and by
yourdfpy, then compared with the design at its reference pose:

* every leg, closed onto the reference pose, has its actuator at B_i, its Hooke centre
  at B'_i and its spherical centre at P_i, and its actuated and virtual joints move
  B'_i by d_i1, d_i1 and d_i2 of (6.55), (6.66): within :data:`GEOMETRY_TOLERANCE`;
* the passive leg's joint screws and platform frame at q = 0 are the design's;
* the sidecar names the actuated joints as ``name_mot``, the virtual joints as
  ``name_virtual`` and the legs' spherical centres as closures, each once; the assembled
  tree closes on the reference pose, with the platform and anchors where the design
  puts them.

A mismatch is a :class:`~pkmkit.errors.ModelFileError` naming the file, the joint or
frame, and the two values.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from ..core.validate import check_path
from ..design.chain import ChainDesign
from ..design.rus import RusDesign
from ..errors import ModelFileError, PkmError
from ..kinematics.legs import inverse_kinematics
from ..kinematics.screws import chain_forward_batch
from ..urdf.assembly import assembled_model
from ..urdf.names import (
    PLATFORM_FRAME,
    anchor_frame,
    assembled_files,
    chain_platform_frame,
    leg_joint_names,
    sphere_centre_frame,
)
from .chains import PinocchioChains
from .constraints import ConstraintMachine
from .legs import PinocchioMachine
from .sidecar import parse_sidecar

__all__ = ["GEOMETRY_TOLERANCE", "load_model_folder", "verify_legs", "verify_sidecar"]

GEOMETRY_TOLERANCE = 1e-9
"""Largest accepted gap between a model's geometry and the design's (m, m/rad, and
dimensionless for directions)."""


def _compare(source: str, what: str, model_value, design_value, unit: str = "m") -> None:
    model_value, design_value = np.asarray(model_value), np.asarray(design_value)
    gap = float(np.abs(model_value - design_value).max())
    if not gap <= GEOMETRY_TOLERANCE:
        shown = np.array2string(model_value, precision=6, separator=", ")
        expected = np.array2string(design_value, precision=6, separator=", ")
        raise ModelFileError(
            source,
            f"{what} is {shown} {unit} in the model, {expected} {unit} in the design "
            f"(gap {gap:.3g}, tolerance {GEOMETRY_TOLERANCE:g})",
        )


def verify_legs(machine: PinocchioMachine) -> None:
    """Check every leg model (and the passive leg's) against the design (module doc)."""
    design = machine.design
    pose = design.reference_pose
    kin = inverse_kinematics(design, pose)
    for i, leg in enumerate(machine.legs):
        try:
            solution = machine.solve_leg(leg, pose, kin.theta1[i], sphere=kin.platform_points[i])
        except PkmError as err:
            raise ModelFileError(
                leg.source, f"the leg does not reach the design's reference pose ({err})"
            ) from err
        model, data = leg.model, leg.data
        pin.computeJointJacobians(model, data, solution.q)
        names = leg_joint_names(leg.number)
        actuated = model.getJointId(names["actuated"][0])
        _compare(
            leg.source,
            f"joint '{names['actuated'][0]}'",
            data.oMi[actuated].translation,
            kin.base_points[i],
        )
        _compare(
            leg.source,
            f"joint '{names['passive'][0]}' (B'_i)",
            data.oMi[leg.hooke_joint].translation,
            kin.knee_points[i],
        )
        _compare(
            leg.source,
            f"joint '{names['passive'][2]}' (P_i)",
            data.oMi[leg.sphere_joint].translation,
            kin.platform_points[i],
        )
        knee = pin.getJointJacobian(model, data, leg.hooke_joint, pin.LOCAL_WORLD_ALIGNED)[:3]
        rates = (kin.actuator_rates[i], kin.actuator_rates[i], kin.bending_rates[i])
        for name, column, rate in zip(
            names["actuated"] + names["virtual"], leg.actuated + leg.virtual, rates
        ):
            _compare(
                leg.source,
                f"the motion of B'_i per unit of '{name}'",
                knee[:, column],
                rate,
                "m/rad",
            )
    if machine.passive is not None:
        leg, source = design.passive_leg, machine.passive.model.source
        placed, J = machine.passive.forward(np.zeros(6))
        _compare(source, "the platform frame at q = 0", placed.position, pose.position)
        _compare(
            source, "the platform frame's rotation at q = 0", placed.rotation, pose.rotation, ""
        )
        expected = leg.screws_at(pose.position)
        for k, joint in enumerate(leg.joints):
            _compare(source, f"the screw of joint '{joint.name}'", J[:, k], expected[:, k], "")


def verify_sidecar(closures: ConstraintMachine, source: str) -> None:
    """Check the sidecar's meaning, and the assembled tree's geometry (module doc)."""
    design = closures.design
    expected = parse_sidecar(assembled_model(design)[1], "<design>")
    found = closures.sidecar
    for what, theirs, ours in (
        ("name_mot (the actuated joints)", found.motors, expected.motors),
        ("name_virtual (the virtual joints)", found.virtual, expected.virtual),
        ("closed_loop (the spherical centres)", found.closed_loop, expected.closed_loop),
    ):
        if len(set(theirs)) != len(theirs):
            raise ModelFileError(source, f"{what} lists an entry twice: {list(theirs)}")
        if {tuple(sorted(e)) if isinstance(e, tuple) else e for e in theirs} != {
            tuple(sorted(e)) if isinstance(e, tuple) else e for e in ours
        }:
            extra = sorted(set(map(str, theirs)) - set(map(str, ours)))
            missing = sorted(set(map(str, ours)) - set(map(str, theirs)))
            raise ModelFileError(source, f"{what}: unexpected {extra[:3]}, missing {missing[:3]}")
    if list(found.types) != list(expected.types):
        kind = "points ('3d')" if set(expected.types) == {"3d"} else "frames ('6d')"
        raise ModelFileError(source, f"type: the legs close at {kind}, not {list(found.types)}")


def _verify_assembly(closures: ConstraintMachine, legs: PinocchioMachine, source: str) -> None:
    design = closures.design
    pose, _, passive_q = legs.platform(None)
    solutions = dict(zip((g.number for g in legs.legs), legs.solve(pose)))
    q = closures.configuration(solutions, legs, passive_q)
    model, data = closures.model, closures.data
    pin.framesForwardKinematics(model, data, q)
    kin = inverse_kinematics(design, pose)
    platform = data.oMf[model.getFrameId(PLATFORM_FRAME)]
    _compare(source, f"frame '{PLATFORM_FRAME}'", platform.translation, pose.position)
    _compare(source, f"frame '{PLATFORM_FRAME}' (rotation)", platform.rotation, pose.rotation, "")
    for i, leg in enumerate(design.legs):
        anchor = anchor_frame(leg.number)
        _compare(
            source,
            f"frame '{anchor}'",
            data.oMf[model.getFrameId(anchor)].translation,
            kin.platform_points[i],
        )
        centre = sphere_centre_frame(leg.number)
        if model.existFrame(centre):
            _compare(
                source,
                f"frame '{centre}'",
                data.oMf[model.getFrameId(centre)].translation,
                kin.platform_points[i],
            )


def load_model_folder(
    design: RusDesign, folder: str | Path
) -> tuple[PinocchioMachine, ConstraintMachine]:
    """The leg models and the assembled machine of ``folder``, verified against ``design``.

    Raises:
        ModelFileError: for a missing, unreadable, malformed or mismatched file.
    """
    folder = check_path("folder", folder)
    if not folder.is_dir():
        raise ModelFileError(str(folder), "not a folder of model files")
    if design.kind == "chain":
        return _load_chain_folder(design, folder)
    legs = PinocchioMachine.from_folder(design, folder)
    verify_legs(legs)
    closures = ConstraintMachine.from_folder(design, folder)
    urdf, sidecar = assembled_files(design)
    verify_sidecar(closures, str(folder / sidecar))
    _verify_assembly(closures, legs, str(folder / urdf))
    return legs, closures


def verify_chains(machine: PinocchioChains) -> None:
    """Each leg model of a chain design, at every joint value 0: its platform frame at the
    reference pose and its joint screws the design's."""
    design = machine.design
    pose = design.reference_pose
    for model in machine.legs:
        position, rotation, J = model.forward_batch(np.zeros(len(model.leg.joints)))
        _compare(
            model.source,
            f"frame '{chain_platform_frame(model.leg.name)}'",
            position[0],
            pose.position,
        )
        _compare(model.source, "the platform frame's rotation", rotation[0], pose.rotation, "")
        expected = chain_forward_batch(model.leg, np.zeros(len(model.leg.joints)), pose)[2]
        for k, joint in enumerate(model.leg.joints):
            _compare(
                model.source, f"the screw of joint '{joint.name}'", J[0][:, k], expected[:, k], ""
            )


def _load_chain_folder(
    design: ChainDesign, folder: Path
) -> tuple[PinocchioChains, ConstraintMachine]:
    legs = PinocchioChains.from_folder(design, folder)
    verify_chains(legs)
    closures = ConstraintMachine.from_folder(design, folder)
    urdf, sidecar = assembled_files(design)
    verify_sidecar(closures, str(folder / sidecar))
    zero = closures.named_configuration({})
    if closures.residual(zero) > GEOMETRY_TOLERANCE:
        raise ModelFileError(
            str(folder / urdf), "its legs do not meet the platform at the reference pose"
        )
    model, data = closures.model, closures.data
    pin.framesForwardKinematics(model, data, zero)
    platform = data.oMf[model.getFrameId(PLATFORM_FRAME)]
    _compare(
        str(folder / urdf),
        f"frame '{PLATFORM_FRAME}'",
        platform.translation,
        design.reference_pose.position,
    )
    return legs, closures
