"""The figure of a tool-point frequency response: magnitude and phase of the direct
receptances, with the modes marked."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..analysis.frf import AXES, FrequencyResponse
from .figures import _pyplot

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["frf_figure"]


def frf_figure(response: FrequencyResponse) -> Figure:
    """|H_xx|, |H_yy|, |H_zz| (m/N, log axes) and their phases (degrees) against the
    frequency (Hz, log axis); dotted lines at the modes inside the band."""
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(8.4, 6.6), sharex=True, layout="constrained", height_ratios=(2, 1)
    )
    f = response.frequencies_hz
    for i, axis in enumerate(AXES):
        h = response.H[:, i, i]
        top.loglog(f, np.abs(h), label=f"H_{axis}{axis}")
        bottom.semilogx(f, np.degrees(np.angle(h)), label=f"H_{axis}{axis}")
    for mode in response.mode_frequencies_hz:
        if f[0] <= mode <= f[-1]:
            for ax in (top, bottom):
                ax.axvline(mode, color="0.6", linestyle=":", linewidth=0.8)
    top.set_ylabel("|receptance| (m/N)")
    bottom.set_ylabel("phase (°)")
    bottom.set_xlabel("frequency (Hz); dotted: natural modes")
    bottom.set_yticks([-180, -90, 0])
    top.legend(loc="lower left")
    top.grid(True, which="both", alpha=0.3)
    bottom.grid(True, alpha=0.3)
    fig.suptitle(
        f"{response.mechanism}: tool-point receptance (direct terms, force and displacement "
        f"at the tool, world axes)\nmodal damping {response.damping_text}; "
        f"{response.model} model"
    )
    return fig
