"""The tool-point frequency response of a design at one pose: its modes (the whole
structure where it has beams, else the rigid platform), their receptance with modal
damping, and the static compliance that completes it (:mod:`pkmkit.analysis.frf`)."""

from __future__ import annotations

import numpy as np

from ..design.base import Design
from ..design.inertia import platform_mass_of
from ..design.parts import mode_damping
from ..errors import InvalidParameter
from ..registry import stiffness
from ..spatial.pose import PoseInput
from .frf import FrequencyResponse, platform_receptance, tool_receptance
from .modes import default_mode_model, natural_modes

__all__ = ["DEFAULT_DAMPING", "frequency_response"]

DEFAULT_DAMPING = 0.02
"""Modal damping ratio when none is given: a bolted steel machine structure."""

MODES = 48
"""Modes of the whole structure in its frequency response: the lowest 48, the others'
static part kept by the residual compliance (:func:`pkmkit.analysis.frf.platform_receptance`),
which is exact at ω = 0 and leaves an error of order (f / f₄₉)² below f₄₉."""


def frequency_response(
    design: Design,
    pose: PoseInput = None,
    k_link: float | None = None,
    damping: float | None = None,
    band: tuple[float, float] | None = None,
    points: int = 1500,
) -> FrequencyResponse:
    """The tool's receptance over ``band`` (Hz; default from a tenth of the first mode
    to twice the twelfth), on ``points`` log-spaced frequencies and at every mode's.

    Args:
        design: A design with a ``[platform_mass]``.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        k_link: Stiffness of virtual joints without their own (N·m/rad), or None.
        damping: Modal damping ratio ζ of every mode, in (0, 1); None: the design's
            ``[damping]`` (per mode), else :data:`DEFAULT_DAMPING`.
        band: The lowest and highest frequency (Hz).
        points: Frequencies of the band.

    Raises:
        InvalidParameter: for a damping ratio or band out of range.
    """
    if damping is not None and not 0 < damping < 1:
        raise InvalidParameter("damping", damping, "must lie in (0, 1)")
    if not isinstance(points, int) or not 10 <= points <= 100_000:
        raise InvalidParameter("points", points, "must be an integer in 10 … 100000")
    platform_mass_of(design)  # refused without one
    model = default_mode_model(design)
    if model == "structure":
        from ..msa.structure import structure_modes

        found = structure_modes(design, pose, k_link, count=MODES)  # type: ignore[arg-type]
        frequencies, shapes, compliance = found.frequencies, found.shapes, found.static_compliance()
        pose_found = found.pose
    else:
        result = stiffness(design, pose, k_link=k_link)
        modes = natural_modes(design, result=result)
        frequencies, shapes, pose_found = modes.frequencies, modes.shapes, modes.pose
        compliance = np.asarray(result.compliance)
    if band is None:
        band = (0.1 * frequencies[0], 2.0 * frequencies[min(11, len(frequencies) - 1)])
    low, high = (float(v) for v in band)
    if not 0 < low < high:
        raise InvalidParameter("band", list(band), "need 0 < low < high (Hz)")
    grid = np.geomspace(low, high, points)
    inside = frequencies[(frequencies >= low) & (frequencies <= high)]
    grid = np.unique(np.concatenate([grid, inside]))
    ratios = (
        np.full(len(frequencies), damping)
        if damping is not None
        else np.array(mode_damping(design, len(frequencies), DEFAULT_DAMPING))
    )
    H = platform_receptance(frequencies, shapes, compliance, grid, ratios)
    r = pose_found.rotation @ np.asarray(design.tool.point, dtype=float)
    return FrequencyResponse(design.name, grid, tool_receptance(H, r), frequencies, ratios, model)
