"""Figures of maps and of the link-stiffness sweep (matplotlib, imported lazily).

Each function returns a matplotlib Figure; nothing is shown or saved here, so that a
test can read the labels back. Gaps (unreachable or singular points) stay blank: the
colour map's "bad" colour is transparent and the colour range ignores them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Literal

import numpy as np

from ..kinematics.task_space import TASK_UNITS
from ..result import QUANTITY_UNITS
from ..validate import check_option
from .maps import WorkspaceMap

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["deflection_figure", "k_link_figure", "map_figure"]

_SYMBOL = {"x": "x", "y": "y", "z": "z", "rx": "θx", "ry": "θy", "rz": "θz"}


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as err:  # pragma: no cover - matplotlib is a dependency
        raise ImportError("pkmkit figures need matplotlib: pip install matplotlib") from err
    return plt


def _label(quantity: str, axis: str) -> str:
    letter = "K" if quantity == "stiffness" else "κ"
    return f"{letter}{_SYMBOL[axis]} ({QUANTITY_UNITS[quantity][axis]})"


MapValues = Literal["diagonal", "eigenvalues"]


def map_figure(workspace_map: WorkspaceMap, values: MapValues = "diagonal") -> Figure:
    """Six panels over the grid: the diagonal terms (as Fig. 6.4) or the eigenvalues."""
    check_option("values", values, ("diagonal", "eigenvalues"))
    plt = _pyplot()
    m = workspace_map
    data = m.diagonal if values == "diagonal" else m.eigenvalues
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    u_name, v_name = m.grid_names
    links = "rigid links" if m.k_link is None else f"k_link = {m.k_link:g} N·m/rad"
    what = "diagonal terms" if values == "diagonal" else "eigenvalues"
    fixed = ", ".join(f"{n} = {v:g} {TASK_UNITS[n]}" for n, v in m.fixed.items())
    fig.suptitle(f"{m.mechanism}: {m.quantity} {what}, {links}; {fixed}")
    cmap = plt.get_cmap("viridis").with_extremes(bad=(0.0, 0.0, 0.0, 0.0))
    scale = np.nanmax(np.abs(data)) if np.isfinite(data).any() else 1.0
    for k, ax in enumerate(axes.flat):
        panel = np.ma.masked_invalid(data[:, :, k])
        # Entries at rounding level (constrained directions of a rigid passive leg) are
        # zero: drawn as zero, not as colourful noise.
        zero = panel.count() > 0 and np.abs(panel).max() <= 1e-12 * scale
        if zero:
            panel = np.ma.where(panel.mask, panel, 0.0)
        constant = panel.count() > 0 and np.ptp(panel.compressed()) <= 1e-12 * scale
        image = ax.pcolormesh(m.u, m.v, panel, cmap=cmap, shading="nearest")
        if m.flagged.any():
            ax.contour(
                m.u, m.v, m.flagged.astype(float), levels=[0.5], colors="red", linewidths=1.0
            )
        if values == "diagonal":
            title = _label(m.quantity, m.axes[k])
            unit = QUANTITY_UNITS[m.quantity][m.axes[k]]
        else:
            title, unit = f"eigenvalue {k + 1}", "mixed units"
        ax.set_title(title + (" ≡ 0 (constrained)" if zero else " (constant)" if constant else ""))
        ax.set_xlabel(f"{u_name} ({TASK_UNITS[u_name]})")
        ax.set_ylabel(f"{v_name} ({TASK_UNITS[v_name]})")
        ax.set_aspect("auto")
        fig.colorbar(image, ax=ax, label=unit)
    return fig


def k_link_figure(
    mechanism: str,
    k_links: np.ndarray,
    diagonals: np.ndarray,
    rigid: np.ndarray | None,
    axes: Sequence[str],
    k_act: float,
) -> Figure:
    """Each stiffness term against k_link on log axes (as Fig. 6.3).

    Args:
        diagonals: Shape (len(k_links), 6), stiffness diagonal in the order ``axes``.
        rigid: The rigid-link diagonal (``inf`` where the passive leg constrains), or None.
    """
    plt = _pyplot()
    fig, panels = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    fig.suptitle(
        f"{mechanism}: stiffness against the lumped link stiffness (k_act = {k_act:g} N·m/rad)"
    )
    for k, ax in enumerate(panels.flat):
        ax.loglog(k_links, diagonals[:, k], color="tab:blue", label="flexible links")
        if rigid is not None and np.isfinite(rigid[k]):
            ax.axhline(rigid[k], color="tab:orange", linestyle="--", label="rigid links")
        ax.set_title(_label("stiffness", axes[k]))
        ax.set_xlabel("k_link (N·m/rad)")
        ax.set_ylabel(_label("stiffness", axes[k]))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def deflection_figure(workspace_map: WorkspaceMap, microns: np.ndarray, what: str) -> Figure:
    """The tool's displacement (µm, magnitude) over a map's grid, ``microns`` shaped
    (nv, nu) with NaN at gaps, under the load ``what`` (for the title)."""
    plt = _pyplot()
    m = workspace_map
    fig, ax = plt.subplots(figsize=(5.6, 4.4), layout="constrained")
    image = ax.pcolormesh(m.u, m.v, microns, cmap="magma", shading="nearest")
    colorbar = fig.colorbar(image, ax=ax)
    colorbar.set_label("|tool displacement| (µm)")
    first, second = m.grid_names
    ax.set_xlabel(f"{first} ({'m' if first in 'xyz' else 'rad'})")
    ax.set_ylabel(f"{second} ({'m' if second in 'xyz' else 'rad'})")
    ax.set_title(f"{m.mechanism}: tool deflection under {what}", fontsize=10)
    return fig
