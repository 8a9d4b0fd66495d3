"""``show --mode N`` on the whole structure: the machine posed by the mode's platform
motion (its legs follow by the loop closures) and every beam's deformed centre line,
drawn as a chain of thin cylinders through its element nodes, both swept through one
period of the mode (:class:`~pkmkit.msa.structure.StructureModes`), magnified.

The magnification makes the largest translation of any node ``amplitude`` times the
machine's size, or the platform's largest rotation ``amplitude`` rad, whichever comes
first; the page says so.
"""

from __future__ import annotations

import numpy as np

from .scenes import mode_number, swept_mode
from .viewer import _on_top, _placement, _rotation_onto

__all__ = ["animate_structure_mode", "structure_mode_frames"]

_BEAM_COLOUR = 0xFF7F0E
_Y = np.array([0.0, 1.0, 0.0])


AMPLITUDE = 0.08
"""The largest drawn excursion, as a share of the machine's size (or in rad): a beam's
bending must show beside the drawn struts."""


def structure_mode_frames(
    names: tuple[str, ...], found, number: int, amplitude: float = AMPLITUDE, frames: int = 40
):
    """The platform poses (the task coordinates ``names``) and each beam's node points
    (label → k × 3, m, world) through one period of mode ``number`` (1 = lowest) of
    ``found``, and the magnification (m per m/√kg of the unit-modal-mass shape).

    Raises:
        InvalidParameter: for a mode that was not computed.
    """
    k = mode_number(number, len(found.frequencies))
    poses, factors, scale = swept_mode(
        names,
        found.pose,
        found.shapes[:, k],
        amplitude,
        frames,
        [shifts[k] for _, _, shifts in found.beams],
    )
    lines = [
        {label: points + factor * shifts[k] for label, points, shifts in found.beams}
        for factor in factors
    ]
    return poses, lines, scale


def animate_structure_mode(viewer, found, number: int, fps: float = 20.0) -> int:
    """Add mode ``number`` of ``found`` to ``viewer`` (:class:`pkmkit.outputs.viewer.Viewer`)
    as an animation of the posed machine and its beams' centre lines; return the
    frames kept (poses the loops cannot close are skipped)."""
    import meshcat.geometry as geometry

    poses, lines, scale = structure_mode_frames(viewer.design.task_coordinates, found, number)
    size = max(float(np.linalg.norm(found.pose.position)), 1e-3)
    radius = 0.008 * size
    material = _on_top(geometry, _BEAM_COLOUR)  # over the struts' own (rigid) drawing
    for label, points in lines[0].items():
        for e in range(len(points) - 1):
            viewer.viewer[f"structure/{label}/{e}"].set_object(
                geometry.Cylinder(1.0, radius), material
            )

    def beams(frame, i: int) -> None:
        for label, points in lines[i].items():
            for e in range(len(points) - 1):
                frame[f"structure/{label}/{e}"].set_transform(
                    segment_transform(points[e], points[e + 1])
                )

    kept = viewer.animate(poses, fps, beams)
    viewer.notes.append(
        f"orange: the beams' centre lines in mode {number} "
        f"({found.frequencies[number - 1]:.4g} Hz), the whole structure's mode drawn "
        f"×{scale:.3g} (m per m/√kg of the unit-modal-mass shape)"
    )
    viewer.legend.append(((1.0, 0.5, 0.05), "beams' deformed centre lines (magnified)"))
    return kept


def segment_transform(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """The 4×4 transform that takes meshcat's unit cylinder (along y, centred) onto the
    segment from ``start`` to ``end``."""
    axis = end - start
    length = float(np.linalg.norm(axis))
    direction = axis / length if length > 0 else _Y
    transform = _placement(_rotation_onto(_Y, direction), 0.5 * (start + end))
    transform[:3, :3] = transform[:3, :3] @ np.diag([1.0, length, 1.0])
    return transform
