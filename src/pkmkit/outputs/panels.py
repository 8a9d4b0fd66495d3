"""One map panel drawn honestly: a robust colour scale, gaps hatched, flags outlined.

:func:`draw_panel` draws one quantity of a :class:`~pkmkit.outputs.maps.WorkspaceMap`
on a matplotlib axis:

* the colour scale spans the 2nd to 98th percentile of the valid points, so that a
  few points near a singular boundary do not flatten the interior into one colour; the
  colour bar's ends are arrows where values were clipped. Positive data spanning more
  than :data:`LOG_SPAN` is drawn on a log scale. The colour bar says which;
* unreachable points are hatched ``///`` on grey, singular (refused) points ``xx`` on
  pink; flagged points (condition number above the map's limit) are outlined in red;
  the reference pose is a star. :func:`legend_handles` gives the matching legend;
* a panel that is zero (or infinite) by construction, a direction the passive leg holds
  rigidly, is not coloured: it is replaced by a sentence saying so.

Nothing is saved or shown here.
"""

from __future__ import annotations

import numpy as np

from ..spatial.task_space import TASK_UNITS
from ..statics.result import FREE_MOTION, OUT_OF_RANGE, SINGULAR, UNREACHABLE
from .maps import WorkspaceMap

__all__ = ["LOG_SPAN", "colour_scale", "draw_panel", "legend_handles"]

LOG_SPAN = 30.0
"""Ratio of the 98th to the 2nd percentile above which positive data is drawn in log."""

NEAR_CONSTANT = 1e-6
"""Relative spread of the 2–98th percentiles below which a field is drawn as constant
(its colour bar would otherwise show rounding noise around an offset)."""

PERCENTILES = (2.0, 98.0)
"""The colour scale's ends, as percentiles of the valid points."""

_GAP_STYLES = {
    UNREACHABLE: ("unreachable", (0.85, 0.85, 0.85), "///"),
    SINGULAR: ("singular (refused)", (0.98, 0.80, 0.84), "xx"),
    OUT_OF_RANGE: ("joint out of range", (0.80, 0.88, 0.98), "\\\\"),
    FREE_MOTION: ("free motion (refused)", (0.99, 0.88, 0.70), "++"),
}
_SHOWN_WHEN_PRESENT = (OUT_OF_RANGE, FREE_MOTION)
_FLAG_COLOUR = "red"


def colour_scale(values: np.ndarray):
    """The matplotlib norm of ``values`` (finite ones), and what the colour bar should
    say about it: ``(norm, note, extend)``."""
    from matplotlib.colors import LogNorm, Normalize

    finite = values[np.isfinite(values)]
    low, high = np.percentile(finite, PERCENTILES)
    extend = {
        (False, False): "neither",
        (True, False): "min",
        (False, True): "max",
        (True, True): "both",
    }[(bool(finite.min() < low), bool(finite.max() > high))]
    if not high - low > NEAR_CONSTANT * max(abs(low), abs(high)):  # constant to rounding
        centre = 0.5 * (low + high)
        pad = max(abs(centre) * 1e-3, 1e-300)
        return (
            Normalize(centre - pad, centre + pad),
            f"constant over the map: {centre:.6g}",
            "neither",
        )
    if low > 0 and high / low > LOG_SPAN:
        return LogNorm(low, high), "log scale, 2–98th percentile", extend
    return Normalize(low, high), "2–98th percentile", extend


def _status(m: WorkspaceMap) -> np.ndarray:
    """The map's status codes (maps built without them: valid or unreachable)."""
    return m.status if m.status is not None else np.where(m.valid, 0, UNREACHABLE)


def _gaps(ax, m: WorkspaceMap) -> None:
    from matplotlib.colors import ListedColormap

    status = _status(m)
    for code, (_, colour, hatch) in _GAP_STYLES.items():
        mask = status == code
        if not mask.any():
            continue
        cells = np.ma.masked_where(~mask, np.ones(mask.shape))
        ax.pcolormesh(m.u, m.v, cells, cmap=ListedColormap([colour]), shading="nearest")
        if min(mask.shape) >= 2:
            ax.contourf(
                m.u, m.v, mask.astype(float), levels=[0.5, 1.5], colors="none", hatches=[hatch]
            )


def draw_panel(
    fig,
    ax,
    m: WorkspaceMap,
    values: np.ndarray,
    title: str,
    unit: str,
    zero: str,
    scale: float = 0.0,
):
    """Draw ``values`` (nv, nu; NaN at gaps) of map ``m`` on ``ax`` with its colour bar in
    ``unit``. Where they are zero by construction (at most 1e-12 ``scale``: rounding
    noise of a matrix whose entries are of size ``scale``), write the sentence ``zero``
    instead (which direction, and why). Returns the image, or None for a note."""
    import matplotlib.pyplot as plt

    ax.set_title(title)
    u_name, v_name = m.grid_names
    finite = values[np.isfinite(values) & m.valid]
    held = m.valid.any() and (finite.size == 0 or np.abs(finite).max() <= 1e-12 * scale)
    if held:
        ax.set_axis_off()
        ax.text(0.5, 0.5, zero, ha="center", va="center", wrap=True, transform=ax.transAxes)
        return None
    if finite.size == 0:  # nothing reachable: the hatching says why
        _gaps(ax, m)
        _decorate(ax, m)
        return None
    from matplotlib.colors import LogNorm, Normalize
    from matplotlib.ticker import ScalarFormatter

    norm, note, extend = colour_scale(finite)
    cmap = plt.get_cmap("viridis").with_extremes(bad=(0.0, 0.0, 0.0, 0.0))
    shown = np.ma.masked_where(~(m.valid & np.isfinite(values)), values)
    image = ax.pcolormesh(m.u, m.v, shown, cmap=cmap, norm=norm, shading="nearest")
    _gaps(ax, m)
    _decorate(ax, m)
    colorbar = fig.colorbar(image, ax=ax, extend=extend)
    if isinstance(norm, Normalize) and not isinstance(norm, LogNorm):
        colorbar.formatter = ScalarFormatter(useOffset=False)  # no "1e7 + 9.4e12" offsets
        colorbar.formatter.set_powerlimits((-3, 4))
        colorbar.update_ticks()
    colorbar.set_label(f"{unit} ({note})")
    ax.set_xlabel(f"{u_name} ({_unit(u_name)})")
    ax.set_ylabel(f"{v_name} ({_unit(v_name)})")
    return image


def _unit(name: str) -> str:

    return TASK_UNITS[name]


def _decorate(ax, m: WorkspaceMap) -> None:
    """Flagged outline and the reference pose's star."""
    if m.flagged.any() and min(m.flagged.shape) >= 2:
        ax.contour(
            m.u, m.v, m.flagged.astype(float), levels=[0.5], colors=_FLAG_COLOUR, linewidths=1.2
        )
    if m.reference is not None:
        u, v = m.reference
        if m.u[0] <= u <= m.u[-1] and m.v[0] <= v <= m.v[-1]:
            ax.plot(u, v, marker="*", markersize=13, color="white", markeredgecolor="black")
    ax.set_xlim(m.u[0] - _half(m.u), m.u[-1] + _half(m.u))
    ax.set_ylim(m.v[0] - _half(m.v), m.v[-1] + _half(m.v))


def _half(axis: np.ndarray) -> float:
    return 0.5 * float(axis[1] - axis[0]) if len(axis) > 1 else 0.0


def legend_handles(m: WorkspaceMap) -> list:
    """Legend entries for the hatching, the flag outline and the star, with counts."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    status = _status(m)
    handles = [
        Patch(
            facecolor=colour,
            hatch=hatch,
            edgecolor="0.3",
            label=f"{label}: {int(np.sum(status == code))} points",
        )
        for code, (label, colour, hatch) in _GAP_STYLES.items()
        if code not in _SHOWN_WHEN_PRESENT or np.any(status == code)
    ]
    handles.append(
        Line2D(
            [],
            [],
            color=_FLAG_COLOUR,
            label=f"flagged (condition number > {m.flag_limit:g}): {int(m.flagged.sum())} points",
        )
    )
    handles.append(
        Line2D(
            [],
            [],
            marker="*",
            linestyle="none",
            markersize=12,
            color="white",
            markeredgecolor="black",
            label="reference pose",
        )
    )
    return handles
