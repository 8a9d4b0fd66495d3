"""What the 3-D viewer draws for each kind of design, and how it poses it.

A scene is a Pinocchio model with its visual geometry, the loop-closure frames to mark,
and three functions: the joint values at a pose (or at given joint values), the
stiffness there, and a path through the workspace for an animation.

* pkmkit's own designs (R-U-S and chains): the generated assembled URDF with its
  primitive visuals, posed by closing every leg on the platform pose and checked against
  Pinocchio's closures (:class:`~pkmkit.pinocchio.ConstraintMachine`);
* serial arms of example-robot-data: the arm's model, posed by its IK, drawn as a stick
  figure (:mod:`pkmkit.outputs.stick_figure`);
* imported Extended-URDF models: the model, its loops closed from the neutral
  configuration or from given actuated joint values; its own visuals if they are all
  primitives, a stick figure otherwise.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from ..analysis.workspace import workspace_ranges
from ..design.arm import ArmDesign
from ..design.base import Design
from ..design.chain import ChainDesign
from ..design.imported import ImportedDesign
from ..design.rus import RusDesign
from ..errors import InvalidParameter
from ..pinocchio import (
    ConstraintMachine,
    ImportedMachine,
    PinocchioChains,
    PinocchioMachine,
    SerialArm,
)
from ..pinocchio.models import read_model_file
from ..registry import reference_task, stiffness
from ..spatial.pose import PoseInput
from ..spatial.task_space import task_values
from ..statics.result import StiffnessResult
from ..urdf import assembled_model
from ..urdf.names import PLATFORM_FRAME
from .stick_figure import stick_figure

__all__ = ["Scene", "animation_path", "mode_number", "mode_path", "scene_for", "swept_mode"]


def animation_path(design: Design, frames: int = 60):
    """Task coordinates on an ellipse through the workspace ranges (a closed path)."""
    reference = dict(zip(design.task_coordinates, reference_task(design)))
    ranges = workspace_ranges(design)
    names = [n for n in design.task_coordinates if n in ranges][:2]
    path = []
    for t in np.linspace(0, 2 * np.pi, frames, endpoint=False):
        values = dict(reference)
        for name, phase in zip(names, (np.cos(t), np.sin(t))):
            low, high = ranges[name]
            values[name] = 0.5 * (low + high) + 0.4 * (high - low) * phase
        path.append(np.array([values[n] for n in design.task_coordinates]))
    return path


def mode_number(number: int, count: int) -> int:
    """``number`` (1 = lowest) as the index of one of ``count`` computed modes.

    Raises:
        InvalidParameter: for a mode that was not computed.
    """
    if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= count:
        raise InvalidParameter("mode", number, f"the machine has modes 1 … {count} here")
    return number - 1


def swept_mode(names, reference, shape, amplitude: float, frames: int, translations=()):
    """Task coordinates ``names`` of the poses through one period of the platform motion
    ``shape`` ([θ; δ] at its centre) about the Pose ``reference``, the factor of each
    frame, and the magnification: the largest rotation is ``amplitude`` rad or the
    largest translation (the platform's, or any in ``translations``, m per unit of
    shape) ``amplitude`` times the machine's size, whichever comes first."""
    size = max(float(np.linalg.norm(reference.position)), 1e-3)
    largest = max([np.abs(shape[3:]).max(), *(np.abs(t).max() for t in translations)])
    scale = amplitude / max(np.abs(shape[:3]).max(), largest / size, 1e-300)
    factors = scale * np.sin(np.linspace(0.0, 2 * np.pi, frames, endpoint=False))
    poses = []
    for factor in factors:
        moved = reference.moved(factor * shape)
        poses.append(moved.xyz_rpy() if len(names) == 6 else task_values(moved, names))
    return poses, factors, scale


def mode_path(design, modes, number: int, amplitude: float = 0.03, frames: int = 40):
    """Poses (task coordinates) through one period of mode ``number`` (1 = lowest) of
    ``modes`` (:func:`pkmkit.analysis.modes.natural_modes`), about its pose, scaled so that the
    largest rotation is ``amplitude`` rad or the largest translation ``amplitude`` times
    the machine's size, whichever comes first (:func:`swept_mode`).

    Raises:
        InvalidParameter: for a mode the machine does not have.
    """
    k = mode_number(number, modes.shapes.shape[1])
    shape = modes.shapes[:, k]
    return swept_mode(design.task_coordinates, modes.pose, shape, amplitude, frames)[0]


def _no_joints(design, joints) -> None:
    if joints is not None:
        raise InvalidParameter(
            "joints", list(joints), f"'{design.name}' is posed by --pose (joints: arms, imports)"
        )


class Scene:
    """A design's model, visuals and closures (see the module docstring)."""

    def __init__(self, design: Design, model: pin.Model, visual: pin.GeometryModel) -> None:
        self.design, self.name = design, design.name
        self.model, self.data, self.visual = model, model.createData(), visual
        self.closure_frames: list[str] = []
        self.platform_frame: str | None = None  # where the platform axes are drawn
        self.marker_radius = 0.0  # m: the loop closures' spheres (0: a share of the size)
        self.legend = _LEGENDS["stick"]

    def configuration(self, pose: PoseInput = None, joints: Sequence[float] | None = None):
        """Joint values of :attr:`model` at ``pose`` or ``joints``."""
        raise NotImplementedError

    def stiffness(
        self, pose: PoseInput = None, k_link: float | None = None, joints=None
    ) -> StiffnessResult:
        """The machine's stiffness at ``pose`` (or ``joints``)."""
        _no_joints(self.design, joints)
        return stiffness(self.design, pose, k_link=k_link)

    def path(self, frames: int = 60) -> list[np.ndarray]:
        """Task coordinates of an animation through the workspace."""
        return animation_path(self.design, frames)

    def camera(self, q: np.ndarray) -> tuple[np.ndarray, float]:
        """Where the camera looks (world, m) and the scene's size (m) at ``q``: the box
        around every joint and frame."""
        pin.framesForwardKinematics(self.model, self.data, q)
        points = np.array(
            [m.translation for m in self.data.oMi[1:]] + [m.translation for m in self.data.oMf]
        )
        low, high = points.min(axis=0), points.max(axis=0)
        return 0.5 * (low + high), max(float(np.max(high - low)), 0.05)


_LEGENDS = {
    "machine": [
        ((0.16, 0.40, 0.80), "first links (cranks)"),
        ((0.95, 0.55, 0.10), "second links (rods)"),
        ((0.55, 0.35, 0.70), "constraining leg"),
        ((0.20, 0.70, 0.35), "platform"),
        ((0.20, 0.20, 0.22), "actuators (cylinders) and passive joints (spheres)"),
        ((0.55, 0.57, 0.60), "base"),
        ((0.84, 0.15, 0.16), "loop closures"),
    ],
    "stick": [
        ((1.0, 0.5, 0.05), "actuated joints"),
        ((0.55, 0.55, 0.55), "passive joints"),
        ((0.12, 0.47, 0.71), "links"),
        ((0.17, 0.63, 0.17), "end effector / platform frame"),
        ((0.84, 0.15, 0.16), "loop closures"),
    ],
}


class MachineScene(Scene):
    """pkmkit's own designs: the assembled URDF, closed on the platform pose."""

    def __init__(self, design: RusDesign | ChainDesign) -> None:
        chain = design.kind == "chain"
        xml = assembled_model(design)[0]
        self.closures = ConstraintMachine(design, xml)
        model = self.closures.model
        super().__init__(
            design, model, pin.buildGeomFromUrdfString(model, xml, pin.GeometryType.VISUAL)
        )
        self.legs = PinocchioChains(design) if chain else PinocchioMachine(design)
        self.closure_frames = [first for first, _ in self.closures.sidecar.closed_loop]
        self.platform_frame = PLATFORM_FRAME
        self.marker_radius = 0.017
        first, second, constraining, platform, joints, base, closures = _LEGENDS["machine"]
        if chain:
            first = (first[0], "legs (joints at their ends and midpoints)")
        self.legend = [first, *([] if chain else [second])]
        drawn_apart = design.constraining_leg is not None if chain else design.constrained
        self.legend += [constraining] if drawn_apart else []  # a passive leg, in purple
        self.legend += [platform, *([] if chain else [joints]), base, closures]

    def configuration(self, pose: PoseInput = None, joints=None) -> np.ndarray:
        _no_joints(self.design, joints)
        return self.closures.closed_configuration(pose, self.legs)

    def camera(self, q: np.ndarray) -> tuple[np.ndarray, float]:
        height = float(self.design.reference_pose.position[2])
        return np.array([0.0, 0.0, 0.45 * height]), height


class ArmScene(Scene):
    """A serial arm of example-robot-data, posed by its IK, as a stick figure."""

    def __init__(self, design: ArmDesign) -> None:
        self.arm = SerialArm(design)
        model = self.arm.model
        names = list(model.names)[1:]
        super().__init__(design, model, stick_figure(model, design.frame, actuated=names))
        self.platform_frame = design.frame

    def configuration(self, pose: PoseInput = None, joints=None) -> np.ndarray:
        return self.arm.configuration(pose, None if joints is None else np.radians(joints))[0]

    def stiffness(self, pose: PoseInput = None, k_link=None, joints=None) -> StiffnessResult:
        return self.arm.stiffness(pose, k_link, None if joints is None else np.radians(joints))


class ImportedScene(Scene):
    """An imported Extended-URDF model, its loops closed from the neutral configuration."""

    def __init__(self, design: ImportedDesign) -> None:
        self.machine = machine = ImportedMachine(design)
        model = machine.model
        visual = pin.buildGeomFromUrdfString(
            model, read_model_file(design.urdf), pin.GeometryType.VISUAL
        )
        if visual.ngeoms == 0 or any(g.meshPath for g in visual.geometryObjects):
            by_index = {model.joints[j].idx_v: model.names[j] for j in range(1, model.njoints)}
            visual = stick_figure(
                model,
                design.platform_frame,
                actuated=[by_index[i] for i in machine.actuated],
                virtual=[by_index[i] for i in machine.virtual],
                reached_frames=[
                    model.frames[f].name for a, b, _ in machine.closures for f in (a, b)
                ],
            )
        super().__init__(design, model, visual)
        self.closure_frames = [model.frames[a].name for a, _, _ in machine.closures]
        self.platform_frame = design.platform_frame

    def _values(self, joints) -> np.ndarray | None:
        return None if joints is None else self.machine.actuated_in_model_units(joints)

    def configuration(self, pose: PoseInput = None, joints=None) -> np.ndarray:
        if pose is not None:
            raise InvalidParameter("pose", pose, "an imported model is posed by its joints")
        values = self._values(joints)
        machine = self.machine
        return machine.close(machine.neutral) if values is None else machine.configuration(values)

    def stiffness(self, pose: PoseInput = None, k_link=None, joints=None) -> StiffnessResult:
        return self.machine.stiffness(pose, k_link, self._values(joints))

    def path(self, frames: int = 60) -> list[np.ndarray]:
        raise InvalidParameter(
            "animate", self.name, "an imported model is driven by its joints: it has no task path"
        )


_SCENES: dict[str, type[Scene]] = {
    "rus": MachineScene,
    "chain": MachineScene,
    "arm": ArmScene,
    "imported": ImportedScene,
}
"""The scene of each kind of design."""


def scene_for(design: Design) -> Scene:
    """The scene of any design pkmkit loads."""
    return _SCENES[design.kind](design)
