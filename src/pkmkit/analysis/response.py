"""The tool-point frequency response of a design at one pose: its modes (the whole
structure where it has beams, else the rigid platform), their receptance with modal
damping, and the static compliance that completes it (:mod:`pkmkit.analysis.frf`)."""

from __future__ import annotations

import numpy as np

from ..core.validate import check_band, check_count, check_ratio
from ..design.base import Design
from ..design.inertia import platform_mass_of
from ..design.parts import mode_damping
from ..errors import InvalidParameter
from ..spatial.pose import PoseInput
from .frf import FrequencyResponse, platform_receptance, tool_participation, tool_receptance
from .modes import natural_modes

__all__ = ["DEFAULT_DAMPING", "PARTICIPATION", "frequency_response"]

PARTICIPATION = 0.03
"""A mode whose share of the tool's static compliance in x, y or z exceeds this
dominates that direction's response; the default band reaches 1.5 times the highest."""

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
    """The tool's receptance over ``band`` (Hz), on ``points`` log-spaced frequencies
    and at every mode's, from the modes of the design's default model (the same as
    ``pkmkit modes`` and :func:`~pkmkit.analysis.modes.natural_modes`: every declared
    mass counts).

    The default band runs from a tenth of the first mode to the larger of twice the
    twelfth mode and 1.5 times the highest mode that carries more than
    :data:`PARTICIPATION` of the tool's static compliance in x, y or z
    (:func:`~pkmkit.analysis.frf.tool_participation`), so that every mode that dominates
    a direction of the response lies inside it.

    Args:
        design: A design with a ``[platform_mass]``.
        pose: ``None`` (the reference pose), a Pose, or task coordinates (SI).
        k_link: Stiffness of virtual joints without their own (N·m/rad), or None.
        damping: Modal damping ratio ζ of every mode, in (0, 1); None: the design's
            ``[damping]`` (per mode), else :data:`DEFAULT_DAMPING`.
        band: The lowest and highest frequency (Hz), 0 < low < high, both finite.
        points: Frequencies of the band, 10 … 100000.

    Raises:
        InvalidParameter: for a damping ratio, band or number of points out of range.
    """
    if damping is not None:
        damping = check_ratio("damping", damping)
        if damping == 0:
            raise InvalidParameter(
                "damping", damping, "an undamped response is infinite at every mode: give ζ > 0"
            )
    points = check_count("points", points, 100_000, low=10)
    if band is not None:
        band = check_band("band", band)
    platform_mass_of(design)  # refused without one
    modes = natural_modes(design, pose, k_link, count=MODES)
    frequencies, shapes, pose_found = modes.frequencies, modes.shapes, modes.pose
    compliance = modes.compliance
    r = pose_found.rotation @ np.asarray(design.tool.point, dtype=float)
    if band is None:
        share = tool_participation(frequencies, shapes, compliance, r)
        strong = frequencies[(share > PARTICIPATION).any(axis=1)]
        high = 2.0 * frequencies[min(11, len(frequencies) - 1)]
        if strong.size:
            high = max(high, 1.5 * float(strong.max()))
        band = (0.1 * float(frequencies[0]), high)
    low, high = band
    grid = np.geomspace(low, high, points)
    inside = frequencies[(frequencies >= low) & (frequencies <= high)]
    grid = np.unique(np.concatenate([grid, inside]))
    ratios = (
        np.full(len(frequencies), damping)
        if damping is not None
        else np.array(mode_damping(design, len(frequencies), DEFAULT_DAMPING))
    )
    H = platform_receptance(frequencies, shapes, compliance, grid, ratios)
    return FrequencyResponse(
        design.name, grid, tool_receptance(H, r), frequencies, ratios, modes.model
    )
