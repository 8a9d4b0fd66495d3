"""Meshcat inspection of any machine pkmkit loads, posed by its closed-loop solve.

The scene (:mod:`pkmkit.outputs.scenes`) is the model with its visuals: pkmkit's own
assembled URDF, or a stick figure of a serial arm or an imported model. Loop closures are
marked with red spheres. Optionally the translational compliance ellipsoid and the
deflection under a wrench are drawn at the platform centre (the end effector of an arm).
A scene can be served live or written as a self-contained HTML page.

meshcat is imported lazily, with a message that says how to install it.
"""

from __future__ import annotations

import atexit
import contextlib
import io
import os
import select
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from ..analysis.deflection import At, deflection_of, machine_size, tool_point
from ..core.files import write_text
from ..errors import InvalidParameter, PkmError
from ..registry import reference_task, route
from ..spatial.pose import PoseInput
from ..spatial.task_space import task_text
from .legend import legend_html, with_overlay
from .scenes import Design, Scene, animation_path, scene_for

__all__ = ["MachineViewer", "animation_path"]

_CLOSURE_COLOUR = 0xD62728
_ELLIPSOID_COLOUR = 0x9467BD
_DEFLECTION_COLOUR = 0xE377C2
_FORCE_COLOUR = 0x17BECF
_X_AXIS_COLOUR = 0xF03C00  # an orange red, apart from the loop closures' red


def _on_top(geometry, colour: int, opacity: float = 0.95):
    """A material drawn over the machine (after it, without depth test): annotations
    inside the platform plate or behind a leg stay visible."""
    return geometry.MeshLambertMaterial(
        color=colour, opacity=opacity, transparent=True, depthTest=False
    )


def _placement(rotation: np.ndarray, position: np.ndarray) -> np.ndarray:
    """The 4×4 homogeneous transform of ``rotation`` and ``position``."""
    transform = np.eye(4)
    transform[:3, :3], transform[:3, 3] = rotation, position
    return transform


def _rotation_onto(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """A rotation taking the unit vector ``a`` onto the unit vector ``b``."""
    axis = np.cross(a, b)
    sine, cosine = float(np.linalg.norm(axis)), float(a @ b)
    if sine < 1e-12:
        return np.eye(3) if cosine > 0 else np.diag([1.0, -1.0, -1.0])
    return pin.exp3(axis / sine * np.arctan2(sine, cosine))


def _round_factor(value: float) -> float:
    """The largest of 1, 2, 5 × 10ⁿ not above ``value``."""
    exponent = np.floor(np.log10(value))
    mantissa = value / 10**exponent
    return float(max(m for m in (1.0, 2.0, 5.0) if m <= mantissa) * 10**exponent)


def _meshcat():
    try:
        import meshcat
        import meshcat.geometry as geometry
        import meshcat.transformations as transformations
        from pinocchio.visualize import MeshcatVisualizer
    except ImportError as err:  # pragma: no cover - meshcat is a dependency
        raise ImportError("pkmkit's viewer needs meshcat: pip install meshcat") from err
    return meshcat, geometry, transformations, MeshcatVisualizer


SERVER_START_SECONDS = 60.0
"""How long the viewer waits for its meshcat server to start."""


def _start_server(host: str) -> tuple[subprocess.Popen, str]:
    """Start :mod:`pkmkit.outputs.meshcat_server` on ``host``; its process and ZMQ URL."""
    process = subprocess.Popen(
        [sys.executable, "-u", "-m", "pkmkit.outputs.meshcat_server", "--host", host],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    atexit.register(_stop_server, process)
    deadline = time.monotonic() + SERVER_START_SECONDS
    while time.monotonic() < deadline:
        ready, _, _ = select.select([process.stdout], [], [], 0.5)
        line = process.stdout.readline().decode("utf-8", "replace").strip() if ready else ""
        if line.startswith("zmq_url="):
            process.stdout.readline()  # web_url=…: asked of the server later
            return process, line.split("=", 1)[1]
        if process.poll() is not None:
            break
    _stop_server(process)
    raise InvalidParameter("--host", host, "the meshcat server did not start on this address")


def _stop_server(process: subprocess.Popen) -> None:
    """Stop a meshcat server (and anything it started)."""
    if process.poll() is None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait()
    if process.stdout is not None:
        process.stdout.close()


class MachineViewer:
    """A Meshcat scene of ``design``; it starts a meshcat server on ``host`` (this
    machine only, by default), which :meth:`close` stops (also at exit). Use it as a
    context manager to stop the server on any error."""

    def __init__(self, design: Design | Scene, host: str = "127.0.0.1") -> None:
        meshcat, _, _, MeshcatVisualizer = _meshcat()
        self.scene = design if isinstance(design, Scene) else scene_for(design)
        self.design = self.scene.design
        model, visual = self.scene.model, self.scene.visual
        self.visualizer = MeshcatVisualizer(model, visual, visual)
        self._server, zmq_url = _start_server(host)
        try:
            with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its URL
                self.visualizer.initViewer(viewer=meshcat.Visualizer(zmq_url=zmq_url))
        except Exception:
            self.close()
            raise
        self.visualizer.loadViewerModel(rootNodeName=self.design.name)
        self.title, self.notes = self.design.name, []
        self.legend: list[tuple[tuple, str]] = []
        viewer = self.viewer
        viewer["/Grid"].set_property("visible", False)
        viewer["/Axes"].set_property("visible", False)
        viewer["/Background"].set_property("top_color", [1.0, 1.0, 1.0])
        viewer["/Background"].set_property("bottom_color", [0.86, 0.88, 0.92])

    def _aim(self, q: np.ndarray) -> None:
        """Centre the scene posed at ``q`` and look at it from the front right, 40° above.

        Meshcat's camera always orbits the origin, so the whole scene (every node under
        the root) is moved to put the scene's centre there."""
        _, _, transformations, _ = _meshcat()
        target, size = self.scene.camera(q)
        self.viewer.set_transform(transformations.translation_matrix(-np.asarray(target)))
        # In the camera's frame y is up: 1.25 scene sizes away, elevation 40°, azimuth
        # 50° (a three-quarter view).
        self.viewer["/Cameras/default/rotated/<object>"].set_property(
            "position", [0.72 * size, 0.8 * size, 0.6 * size]
        )

    def close(self) -> None:
        """Stop the meshcat server."""
        _stop_server(self._server)

    def __enter__(self) -> MachineViewer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def viewer(self):
        """The underlying ``meshcat.Visualizer``."""
        return self.visualizer.viewer

    @property
    def url(self) -> str:
        """Address of the live viewer."""
        return self.viewer.url()

    def configuration(
        self, pose: PoseInput = None, joints: Sequence[float] | None = None
    ) -> np.ndarray:
        """Joint values of the scene's model with every loop closed on ``pose`` (or at
        the actuated ``joints`` of an arm or an imported model: degrees, m for slides)."""
        return self.scene.configuration(pose, joints)

    def display(self, pose: PoseInput = None, joints: Sequence[float] | None = None) -> np.ndarray:
        """Pose the machine, aim the camera and mark its loop closures; return the joint
        values."""
        _, geometry, transformations, _ = _meshcat()
        q = self.configuration(pose, joints)
        self.visualizer.display(q)
        self._aim(q)
        self.title = f"{self.design.name}: {self._pose_text(pose, joints)}"
        model, data = self.scene.model, self.scene.data
        pin.framesForwardKinematics(model, data, q)
        radius = self.scene.marker_radius or 0.035 * self.scene.camera(q)[1]
        for index, frame in enumerate(self.scene.closure_frames):
            node = self.viewer[f"closures/{index}"]
            node.set_object(
                geometry.Sphere(radius), geometry.MeshLambertMaterial(color=_CLOSURE_COLOUR)
            )
            position = data.oMf[model.getFrameId(frame)].translation
            node.set_transform(transformations.translation_matrix(position))
        self._axes(q)
        return q

    def _axes(self, q: np.ndarray) -> None:
        """World axes at the base origin and platform axes at the platform centre
        (x red, y green, z blue; a fifth and an eighth of the scene's size)."""
        size = self.scene.camera(q)[1]
        self._triad("axes/world", np.eye(4), 0.2 * size)
        frame = self.scene.platform_frame
        if frame is not None:
            model, data = self.scene.model, self.scene.data
            pin.framesForwardKinematics(model, data, q)
            placement = data.oMf[model.getFrameId(frame)].homogeneous
            self._triad("axes/platform", placement, 0.125 * size)
        note = (
            "axes x, y, z in red, green, blue: the world's at the base origin, the "
            "platform's (shorter) at the platform centre"
        )
        if note not in self.notes:
            self.notes.append(note)

    def _triad(self, name: str, placement: np.ndarray, length: float) -> None:
        """Three thin cylinders of ``length`` (m) along the axes of ``placement``."""
        _, geometry, _, _ = _meshcat()
        for axis, colour in zip(np.eye(3), (_X_AXIS_COLOUR, 0x2CA02C, 0x1F77B4)):
            node = self.viewer[f"{name}/{'xyz'[int(np.argmax(axis))]}"]
            node.set_object(
                geometry.Cylinder(length, 0.012 * length / 0.2),
                geometry.MeshLambertMaterial(color=colour),
            )
            turn = _rotation_onto(np.array([0.0, 1.0, 0.0]), axis)
            node.set_transform(placement @ _placement(turn, 0.5 * length * axis))

    def show_ellipsoid(
        self,
        pose: PoseInput = None,
        k_link: float | None = None,
        size: float | None = None,
        joints: Sequence[float] | None = None,
    ) -> np.ndarray:
        """Draw the translational compliance ellipsoid at the platform centre.

        Its semi-axes are the square roots of the eigenvalues of the 3×3 translational
        block of C (m/N), scaled so that the largest is ``size`` (m; None: 20 % of the
        scene's size). A semi-axis below 10 % of the largest (a direction held rigidly,
        or nearly) is drawn at 10 %, and the page says so. Returns the radii before
        scaling, in √(m/N).
        """
        _, geometry, _, _ = _meshcat()
        result = self.scene.stiffness(pose, k_link, joints)
        if size is None:
            size = 0.2 * self.scene.camera(self.scene.configuration(pose, joints))[1]
        block = result.compliance[3:, 3:]
        values, vectors = np.linalg.eigh(block)
        radii = np.sqrt(np.clip(values, 0.0, None))
        scale = size / radii.max()
        thin = int(np.sum(radii < 0.1 * radii.max()))
        transform = np.eye(4)
        transform[:3, :3] = vectors * np.sign(np.linalg.det(vectors))
        transform[:3, 3] = result.pose.position
        node = self.viewer["stiffness/ellipsoid"]
        node.set_object(
            geometry.Ellipsoid(np.maximum(radii * scale, 0.1 * size)),
            _on_top(geometry, _ELLIPSOID_COLOUR, opacity=0.45),
        )
        node.set_transform(transform)
        self.notes.append(
            f"purple ellipsoid: translational compliance at the platform centre, semi-axes "
            f"√λ of C_tt (√(m/N)), the longest drawn {100 * size:.3g} cm: along it, the "
            f"weakest direction, 1 kN moves the centre {radii.max() ** 2 * 1e9:.3g} µm"
            + (
                f"; {thin} semi-axis drawn at 10 % of the longest (held rigidly or nearly)"
                if thin
                else ""
            )
        )
        self.legend.append(((0.58, 0.40, 0.74), "compliance ellipsoid (see below)"))
        return radii

    def show_deflection(
        self,
        wrench: Sequence[float],
        pose: PoseInput = None,
        k_link: float | None = None,
        scale: float | None = None,
        joints: Sequence[float] | None = None,
        at: At = "tool",
    ) -> np.ndarray:
        """Draw a force arrow and the displacement of the loaded point under ``wrench``.

        ``wrench`` is ``fx fy fz mx my mz`` (N, N·m; world axes) applied at the design's
        tool point or, with ``at="platform"``, at the platform centre (as
        :func:`pkmkit.analysis.deflection.deflection` takes it). The arrow (green, a
        fifth of the machine's size) points along the force to that point. The
        displacement (:func:`pkmkit.analysis.deflection.deflection_of`, linear model) is drawn
        as a line magnified ``scale`` times (None: by the round factor 1, 2 or 5 × 10ⁿ
        that draws it about 15 % of the machine's size), the factor written on the
        page. Returns the small displacement ``dx dy dz dθx dθy dθz`` (m, rad) there.
        """
        _, geometry, _, _ = _meshcat()
        wrench = np.asarray(wrench, dtype=float)
        if wrench.shape != (6,) or not np.all(np.isfinite(wrench)):
            raise InvalidParameter("wrench", wrench.tolist(), "need 6 finite values")
        result = self.scene.stiffness(pose, k_link, joints)
        size = self.scene.camera(self.scene.configuration(pose, joints))[1]
        machine = machine_size(self.design, result)
        moved = deflection_of(result, wrench, tool_point(self.design), machine, at)
        length = float(np.linalg.norm(moved.translation))
        if scale is None:
            scale = _round_factor(0.15 * size / length) if length > 0 else 1.0
        start = moved.point
        end = start + scale * moved.translation
        material = _on_top(geometry, _DEFLECTION_COLOUR)
        drawn = float(np.linalg.norm(end - start))
        if drawn > 0:
            # WebGL draws lines one pixel wide: a thin cylinder from start to end.
            line = self.viewer["stiffness/deflection"]
            line.set_object(geometry.Cylinder(drawn, 0.006 * size), material)
            turn = _rotation_onto(np.array([0.0, 1.0, 0.0]), (end - start) / drawn)
            line.set_transform(_placement(turn, 0.5 * (start + end)))
        tip = self.viewer["stiffness/deflection_tip"]
        tip.set_object(geometry.Sphere(0.015 * size), material)
        tip.set_transform(_placement(np.eye(3), end))
        self._force_arrow(wrench[:3], start, 0.2 * size)
        where = "tool point" if at == "tool" else "platform centre"
        self.notes.append(
            f"pink line: the {where}'s displacement under fx fy fz mx my mz = "
            f"{' '.join(f'{v:g}' for v in wrench)} (N, N·m; cyan arrow: the force), "
            f"{length * 1e6:.3g} µm, drawn ×{scale:g}"
            + ("" if moved.linear else "; beyond the linear model (strain or rotation > 1e-3)")
        )
        self.legend.append(((0.09, 0.75, 0.81), "force arrow"))
        self.legend.append(((0.89, 0.47, 0.76), "deflection (magnified, see below)"))
        return np.concatenate([moved.translation, moved.rotation])

    def _force_arrow(self, force: np.ndarray, point: np.ndarray, length: float) -> None:
        """A shaft and a cone of total ``length`` (m) along ``force``, tip at ``point``."""
        _, geometry, _, _ = _meshcat()
        magnitude = float(np.linalg.norm(force))
        if magnitude == 0.0:
            return
        direction = force / magnitude
        # Meshcat's cylinders lie along their y axis: turn y onto the force.
        rotation = _rotation_onto(np.array([0.0, 1.0, 0.0]), direction)
        material = _on_top(geometry, _FORCE_COLOUR)
        shaft, head = self.viewer["stiffness/force_shaft"], self.viewer["stiffness/force_head"]
        shaft.set_object(geometry.Cylinder(0.7 * length, 0.04 * length), material)
        shaft.set_transform(_placement(rotation, point - 0.65 * length * direction))
        head.set_object(
            geometry.Cylinder(0.3 * length, radiusTop=0.0, radiusBottom=0.1 * length), material
        )
        head.set_transform(_placement(rotation, point - 0.15 * length * direction))

    def _pose_text(self, pose, joints) -> str:
        if joints is not None:
            return "joints " + " ".join(f"{v:g}" for v in joints) + " (degrees, m)"
        if pose is None and route(self.design).takes_poses:
            values = reference_task(self.design)
            return "reference pose, " + task_text(self.design.task_coordinates, values)
        if pose is None:
            return "neutral configuration"
        values = pose.xyz_rpy() if hasattr(pose, "xyz_rpy") else np.asarray(pose, dtype=float)
        names = getattr(self.design, "task_coordinates", ("x", "y", "z", "roll", "pitch", "yaw"))
        return task_text(names, values)

    def animate(
        self,
        path: Sequence[PoseInput],
        fps: float = 20.0,
        also: Callable[[Any, int], None] | None = None,
    ) -> int:
        """Sweep the machine along ``path`` as a meshcat animation; return frames kept.

        Poses that cannot be reached are skipped. ``also(frame, i)`` adds to the frame
        of the path's pose ``i`` what else moves (a beam's deformed centre line).
        """
        import meshcat.animation

        animation = meshcat.animation.Animation(default_framerate=fps)
        model, data = self.scene.model, self.scene.data
        visual_model = self.visualizer.visual_model
        visual_data = visual_model.createData()
        kept = 0
        for i, pose in enumerate(path):
            try:
                q = self.configuration(pose)
            except PkmError:
                continue
            pin.forwardKinematics(model, data, q)
            pin.updateGeometryPlacements(model, data, visual_model, visual_data)
            with animation.at_frame(self.viewer, kept) as frame:
                for geometry_object, placement in zip(
                    visual_model.geometryObjects, visual_data.oMg
                ):
                    name = self.visualizer.getViewerNodeName(
                        geometry_object, pin.GeometryType.VISUAL
                    )
                    frame[name].set_transform(placement.homogeneous)
                if also is not None:
                    also(frame, i)
            kept += 1
        self.viewer.set_animation(animation, play=True, repetitions=0)
        return kept

    def html(self) -> str:
        """The scene as a self-contained HTML page (three.js inlined), with its title,
        legend and notes (:mod:`pkmkit.outputs.legend`)."""
        overlay = legend_html(self.title, [*self.scene.legend, *self.legend], self.notes)
        return with_overlay(self.viewer.static_html(), overlay, f"pkmkit: {self.title}")

    def save_html(self, path: str | Path, force: bool = False) -> Path:
        """Write :meth:`html` to ``path``, whole; a file that pkmkit did not write is not
        overwritten unless ``force``."""
        return write_text(path, self.html(), force)
