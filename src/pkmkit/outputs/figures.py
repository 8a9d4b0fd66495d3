"""Figures of maps and of the link-stiffness sweep (matplotlib, imported lazily).

Each function returns a matplotlib Figure; nothing is shown or saved here, so that a
test can read the labels back. Every map panel is drawn by
:func:`pkmkit.outputs.panels.draw_panel` (robust colour scale, hatched gaps, outlined
flags, the reference pose marked), with one legend under the figure. Titles name the
quantity; its unit is on the colour bar (maps) or the axis (sweeps), never both.

A machine shows one quantity everywhere, as its table does: the stiffness of a 6-dof
machine, the compliance of a machine with a passive leg.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Literal

import numpy as np

from ..analysis.parasitic import PARASITIC_UNITS
from ..core.validate import check_option
from ..spatial.task_space import task_text
from ..statics.result import QUANTITY_UNITS
from .maps import WorkspaceMap
from .panels import draw_panel, legend_handles

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["deflection_figure", "indices_figure", "k_link_figure", "map_figure"]

_SYMBOL = {"x": "x", "y": "y", "z": "z", "rx": "θx", "ry": "θy", "rz": "θz"}


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as err:  # pragma: no cover - matplotlib is a dependency
        raise ImportError("pkmkit figures need matplotlib: pip install matplotlib") from err
    return plt


def _symbol(quantity: str, axis: str) -> str:
    return ("K" if quantity == "stiffness" else "κ") + _SYMBOL[axis]


def _label(quantity: str, axis: str) -> str:
    return f"{_symbol(quantity, axis)} ({QUANTITY_UNITS[quantity][axis]})"


def map_setting(m: WorkspaceMap) -> str:
    """The map's links, the fixed task coordinates and the dependent ones, for titles."""
    links = m.links or ("rigid links" if m.k_link is None else f"k_link = {m.k_link:g} N·m/rad")
    fixed = task_text(tuple(m.fixed), tuple(m.fixed.values()))
    parts = [links] + ([fixed] if fixed else [])
    if m.dependent:
        parts.append(f"{', '.join(m.dependent)} set by the legs' constraints")
    return "; ".join(parts)


def _finish(fig, m: WorkspaceMap, title: str) -> None:
    fig.suptitle(f"{m.mechanism}: {title}\n{map_setting(m)}")
    fig.legend(handles=legend_handles(m), loc="outside lower center", ncols=4, fontsize=9)


def _held(quantity: str, axis: str) -> str:
    what = "translation" if axis in ("x", "y", "z") else "rotation"
    value = "0" if quantity == "compliance" else "∞"
    return f"{_symbol(quantity, axis)} ≡ {value}:\nthe legs' constraints hold\nthis {what} rigidly"


MapValues = Literal["diagonal"]


def map_figure(workspace_map: WorkspaceMap, values: MapValues = "diagonal") -> Figure:
    """Six panels over the grid: the diagonal terms of K or C (as Fig. 6.4)."""
    check_option("values", values, ("diagonal",))
    plt = _pyplot()
    m = workspace_map
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.2), layout="constrained")
    finite = m.diagonal[np.isfinite(m.diagonal)]
    scale = float(np.abs(finite).max()) if finite.size else 0.0
    for k, ax in enumerate(axes.flat):
        axis = m.axes[k]
        draw_panel(
            fig,
            ax,
            m,
            m.diagonal[:, :, k],
            _symbol(m.quantity, axis),
            QUANTITY_UNITS[m.quantity][axis],
            _held(m.quantity, axis),
            scale,
        )
    _finish(fig, m, f"{m.quantity} diagonal terms at the platform centre")
    return fig


def index_panels(m: WorkspaceMap) -> list[tuple[str, str, np.ndarray, str]]:
    """(title, unit, values, note if held) of the engineering indices of a map: the
    weakest translational and rotational stiffness (6-dof machines) or the largest
    compliance (machines with a passive leg), and the condition number."""
    with np.errstate(divide="ignore"):
        if m.quantity == "stiffness":
            panels = [
                ("weakest translational stiffness", "N/m", m.translational[:, :, 0], ""),
                ("weakest rotational stiffness", "N·m/rad", m.rotational[:, :, 0], ""),
            ]
        else:
            held = "≡ 0: the legs' constraints hold every {} rigidly"
            panels = [
                (
                    "largest translational compliance",
                    "m/N",
                    1.0 / m.translational[:, :, 0],
                    held.format("translation"),
                ),
                (
                    "largest rotational compliance",
                    "rad/(N·m)",
                    1.0 / m.rotational[:, :, 0],
                    held.format("rotation"),
                ),
            ]
    panels.append(("condition number of the Jacobian", "dimensionless", m.condition, ""))
    return panels


def indices_figure(
    workspace_map: WorkspaceMap,
    deflection_um: np.ndarray | None = None,
    wrench_text: str = "",
) -> Figure:
    """The engineering indices over the grid (:func:`index_panels`) and, given
    ``deflection_um`` (nv, nu), the tool deflection under the wrench ``wrench_text``."""
    plt = _pyplot()
    m = workspace_map
    panels = index_panels(m)
    if deflection_um is not None:
        beyond = int(np.sum(m.valid & ~np.isfinite(deflection_um)))
        title = "tool deflection" + (
            f" ({beyond} points beyond\nthe linear model left blank)" if beyond else ""
        )
        everywhere = (
            "beyond the linear model at every point\n(rotation or strain > 10⁻³):\n"
            "pkmkit deflection gives the loaded equilibrium"
        )
        panels.append((title, "µm", deflection_um, everywhere))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 5.0), layout="constrained")
    for ax, (title, unit, values, held) in zip(np.atleast_1d(axes), panels):
        values = np.where(np.isfinite(values), values, np.nan) if not held else values
        draw_panel(fig, ax, m, values, title, unit, held, 0.0)
    what = "engineering indices"
    if deflection_um is not None:
        what += f"; tool deflection under {wrench_text} (linear model)"
    _finish(fig, m, what)
    return fig


def deflection_figure(workspace_map: WorkspaceMap, microns: np.ndarray, what: str) -> Figure:
    """The tool's displacement (µm, magnitude) over a map's grid, ``microns`` shaped
    (nv, nu) with NaN at gaps, under the load ``what`` (for the title)."""
    plt = _pyplot()
    m = workspace_map
    fig, ax = plt.subplots(figsize=(6.4, 5.6), layout="constrained")
    draw_panel(fig, ax, m, microns, "|tool displacement|", "µm", "", 0.0)
    fig.suptitle(f"{m.mechanism}: tool deflection under {what}\n{map_setting(m)}", fontsize=10)
    fig.legend(handles=legend_handles(m), loc="outside lower center", ncols=2, fontsize=8)
    return fig


def parasitic_figure(workspace_map: WorkspaceMap) -> Figure:
    """The parasitic motions of a machine of lower mobility over a map's grid: one panel
    per motion that its legs' constraints set, from the reference pose (µm, µrad)."""
    plt = _pyplot()
    m = workspace_map
    names = list(m.parasitic)
    fig, axes = plt.subplots(
        1, len(names), figsize=(4.6 * len(names), 5.0), layout="constrained", squeeze=False
    )
    for ax, name in zip(axes[0], names):
        unit = PARASITIC_UNITS[name]
        zero = f"parasitic {name} ≡ 0 over the map"
        draw_panel(fig, ax, m, m.parasitic[name] * 1e6, f"parasitic {name}", unit, zero, 0.0)
    fig.suptitle(
        f"{m.mechanism}: parasitic motion from the reference pose\n{map_setting(m)}",
        fontsize=10,
    )
    fig.legend(handles=legend_handles(m), loc="outside lower center", ncols=3, fontsize=8)
    return fig


def dynamic_stiffness_figure(dynamic_map) -> Figure:
    """The minimum dynamic stiffness at the tool (N/m) over a coarse workspace grid, one
    panel per direction x, y, z (:mod:`pkmkit.analysis.dynamic_map`)."""
    plt = _pyplot()
    m = dynamic_map
    fig, axes = plt.subplots(1, 3, figsize=(13.8, 5.0), layout="constrained", squeeze=False)
    for k, (ax, axis) in enumerate(zip(axes[0], "xyz")):
        draw_panel(fig, ax, m, m.values[..., k], f"min |1/H_{axis}{axis}|", "N/m", "", 0.0)
    fig.suptitle(
        f"{m.mechanism}: minimum dynamic stiffness at the tool ({m.model} model, "
        f"{m.damping_text}; {len(m.u)} × {len(m.v)} points)",
        fontsize=10,
    )
    handles = [h for h in legend_handles(m) if not h.get_label().startswith("flagged")]
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=8)
    return fig


def k_link_figure(
    mechanism: str,
    k_links: np.ndarray,
    diagonals: np.ndarray,
    rigid: np.ndarray,
    axes: Sequence[str],
    k_act: float,
    quantity: str = "stiffness",
    pose: str = "reference pose",
    k_act_unit: str = "N·m/rad",
) -> Figure:
    """Each diagonal term of K (or C) against k_link on log axes (as Fig. 6.3), with the
    rigid-link value as a dashed asymptote.

    Args:
        mechanism: The design's name, for the title.
        k_links: The lumped link stiffnesses of the sweep (N·m/rad).
        diagonals: Shape (len(k_links), 6), in the order ``axes``.
        rigid: The rigid-link diagonal; a term that is 0 (C) or ``inf`` (K) there is
            held by the passive leg, and the panel says so.
        axes: The axis order of ``diagonals``.
        k_act: The actuator stiffness of the sweep, in ``k_act_unit``.
        quantity: ``"stiffness"`` (K) or ``"compliance"`` (C).
        pose: The pose of the sweep, for the title.
        k_act_unit: Unit of ``k_act``.
    """
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    plt = _pyplot()
    fig, panels = plt.subplots(2, 3, figsize=(13, 7.8), layout="constrained")
    fig.suptitle(
        f"{mechanism}: {quantity} against the lumped link stiffness k_link\n"
        f"{pose}; k_act = {k_act:g} {k_act_unit}"
    )
    for k, ax in enumerate(panels.flat):
        unit = QUANTITY_UNITS[quantity][axes[k]]
        ax.loglog(k_links, diagonals[:, k], color="tab:blue", label="flexible links")
        held = not np.isfinite(rigid[k]) or rigid[k] <= 1e-12 * np.abs(diagonals).max()
        if held:
            limit = "0" if quantity == "compliance" else "∞"
            ax.plot([], [], " ", label=f"rigid links: {limit} (held by the passive leg)")
        else:
            label = f"rigid links: {rigid[k]:.4g} {unit}"
            ax.axhline(rigid[k], color="tab:orange", linestyle="--", label=label)
        column = diagonals[:, k]
        constant = np.ptp(column) <= 1e-9 * np.abs(column).max()
        ax.set_title(_symbol(quantity, axes[k]) + (" (independent of k_link)" if constant else ""))
        if constant and column[0] > 0:
            ax.set_ylim(column[0] / 1.5, column[0] * 1.5)
        ax.set_xlabel("k_link (N·m/rad)")
        ax.set_ylabel(f"{_symbol(quantity, axes[k])} ({unit})")
        low, high = ax.get_ylim()
        if high / low < 30:  # a plateau: label every 1…9 × 10ⁿ tick, in plain numbers
            plain = FuncFormatter(lambda value, _: f"{value:.3g}")
            ax.yaxis.set_major_locator(LogLocator(subs=tuple(range(1, 10))))
            ax.yaxis.set_major_formatter(plain)
            ax.yaxis.set_minor_formatter(NullFormatter())
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    return fig
