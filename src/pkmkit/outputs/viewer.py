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
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..errors import InvalidParameter, PkmError
from ..files import write_text
from ..kinematics.platform import PoseInput
from ..pose import BOOK_AXES, CARTESIAN_AXES, reorder
from .legend import legend_html, with_overlay
from .scenes import Design, Scene, animation_path, scene_for

__all__ = ["MachineViewer", "animation_path"]

_CLOSURE_COLOUR = 0xD62728
_ELLIPSOID_COLOUR = 0x9467BD
_DEFLECTION_COLOUR = 0xE377C2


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
        # In the camera's frame y is up: 1.55 scene sizes away, elevation 40°.
        self.viewer["/Cameras/default/rotated/<object>"].set_property(
            "position", [0.9 * size, 1.0 * size, 0.75 * size]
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
        return q

    def show_ellipsoid(
        self,
        pose: PoseInput = None,
        k_link: float | None = None,
        size: float = 0.05,
        joints: Sequence[float] | None = None,
    ) -> np.ndarray:
        """Draw the translational compliance ellipsoid at the platform centre.

        Its semi-axes are the square roots of the eigenvalues of the 3×3 translational
        block of C (m/N), scaled so that the largest is ``size`` (m). Returns the radii
        before scaling, in √(m/N).
        """
        _, geometry, _, _ = _meshcat()
        result = self.scene.stiffness(pose, k_link, joints)
        block = result.compliance[3:, 3:]
        values, vectors = np.linalg.eigh(block)
        radii = np.sqrt(np.clip(values, 0.0, None))
        scale = size / radii.max()
        transform = np.eye(4)
        transform[:3, :3] = vectors * np.sign(np.linalg.det(vectors))
        transform[:3, 3] = result.pose.position
        node = self.viewer["stiffness/ellipsoid"]
        node.set_object(
            geometry.Ellipsoid(np.maximum(radii * scale, 1e-4)),
            geometry.MeshLambertMaterial(color=_ELLIPSOID_COLOUR, opacity=0.45, transparent=True),
        )
        node.set_transform(transform)
        self.notes.append(
            f"purple ellipsoid: translational compliance at the platform centre, semi-axes "
            f"√λ of C_tt (√(m/N)), the longest drawn {100 * size:.3g} cm: along it, the "
            f"weakest direction, 1 kN moves the centre {radii.max() ** 2 * 1e9:.3g} µm"
        )
        return radii

    def show_deflection(
        self,
        wrench: Sequence[float],
        pose: PoseInput = None,
        k_link: float | None = None,
        scale: float | None = None,
        joints: Sequence[float] | None = None,
    ) -> np.ndarray:
        """Draw the platform centre's displacement under ``wrench`` (N, N·m).

        ``wrench`` is ``fx fy fz mx my mz`` (world axes, moment about the platform
        centre). The displacement C w is drawn as a line, magnified ``scale`` times
        (None: by the round factor 1, 2 or 5 × 10ⁿ that draws it about 15 % of the
        machine's size), the factor written on the page. Returns the small displacement
        ``dx dy dz dθx dθy dθz`` (m, rad).
        """
        _, geometry, _, _ = _meshcat()
        wrench = np.asarray(wrench, dtype=float)
        if wrench.shape != (6,) or not np.all(np.isfinite(wrench)):
            raise InvalidParameter("wrench", wrench.tolist(), "need 6 finite values")
        result = self.scene.stiffness(pose, k_link, joints)
        displacement = result.compliance @ reorder(wrench, CARTESIAN_AXES, BOOK_AXES)
        if scale is None:
            length = float(np.linalg.norm(displacement[3:]))
            wanted = 0.15 * self.scene.camera(self.scene.configuration(pose, joints))[1]
            scale = _round_factor(wanted / length) if length > 0 else 1.0
        start = result.pose.position
        end = start + scale * displacement[3:]
        points = np.stack([start, end], axis=1).astype(np.float32)
        self.viewer["stiffness/deflection"].set_object(
            geometry.Line(
                geometry.PointsGeometry(points),
                geometry.LineBasicMaterial(color=_DEFLECTION_COLOUR, linewidth=4),
            )
        )
        tip = self.viewer["stiffness/deflection_tip"]
        tip.set_object(
            geometry.Sphere(0.008), geometry.MeshLambertMaterial(color=_DEFLECTION_COLOUR)
        )
        tip.set_transform(
            np.block([[np.eye(3), end[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]])
        )
        self.notes.append(
            f"pink line: the platform centre's displacement under fx fy fz mx my mz = "
            f"{' '.join(f'{v:g}' for v in wrench)} (N, N·m), "
            f"{np.linalg.norm(displacement[3:]) * 1e6:.3g} µm, drawn ×{scale:g}"
        )
        return reorder(displacement, BOOK_AXES, CARTESIAN_AXES)

    def _pose_text(self, pose, joints) -> str:
        if joints is not None:
            return "joints " + " ".join(f"{v:g}" for v in joints) + " (degrees, m)"
        if pose is None:
            return "reference pose"
        values = pose.xyz_rpy() if hasattr(pose, "xyz_rpy") else np.asarray(pose, dtype=float)
        names = getattr(self.design, "task_coordinates", ("x", "y", "z", "roll", "pitch", "yaw"))
        return ", ".join(
            f"{n} = {np.degrees(v) + 0.0:.4g}°"
            if n in ("roll", "pitch", "yaw")
            else f"{n} = {v + 0.0:.4g} m"
            for n, v in zip(names, values)
        )

    def animate(self, path: Sequence[PoseInput], fps: float = 20.0) -> int:
        """Sweep the machine along ``path`` as a meshcat animation; return frames kept.

        Poses that cannot be reached are skipped.
        """
        import meshcat.animation

        animation = meshcat.animation.Animation(default_framerate=fps)
        model, data = self.scene.model, self.scene.data
        visual_model = self.visualizer.visual_model
        visual_data = visual_model.createData()
        kept = 0
        for pose in path:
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
            kept += 1
        self.viewer.set_animation(animation, play=True, repetitions=0)
        return kept

    def html(self) -> str:
        """The scene as a self-contained HTML page (three.js inlined), with its title,
        legend and notes (:mod:`pkmkit.outputs.legend`)."""
        overlay = legend_html(self.title, self.scene.legend, self.notes)
        return with_overlay(self.viewer.static_html(), overlay)

    def save_html(self, path: str | Path, force: bool = False) -> Path:
        """Write :meth:`html` to ``path``, whole; a file that pkmkit did not write is not
        overwritten unless ``force``."""
        return write_text(path, self.html(), force)
