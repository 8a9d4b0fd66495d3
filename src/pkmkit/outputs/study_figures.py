"""Figures of a design study's table (matplotlib, imported lazily): the Pareto front of
two indices and the sensitivity of every index to every parameter. Nothing is saved
here."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..study.schema import BETTER, INDICES

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["pareto_figure", "pareto_front", "sensitivity", "sensitivity_figure"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def pareto_front(x: np.ndarray, y: np.ndarray, better_x: str, better_y: str) -> np.ndarray:
    """Indices of the points that no other point beats in both coordinates, sorted by
    x (``better_*`` is ``"higher"`` or ``"lower"``)."""
    sx = 1.0 if better_x == "higher" else -1.0
    sy = 1.0 if better_y == "higher" else -1.0
    order = np.lexsort((-sy * y, -sx * x))  # best x first, ties by best y
    front, best_y = [], -np.inf
    for k in order:
        if sy * y[k] > best_y:
            front.append(k)
            best_y = sy * y[k]
    return np.array(sorted(front, key=lambda k: x[k]), dtype=int)


def _label(index: str) -> str:
    unit = INDICES[index][0]
    return index.replace("_", " ") + ("" if unit == "1" else f" ({unit})")


def pareto_figure(
    table: dict,
    x_index: str,
    y_index: str,
    base: dict | None,
    title: str,
    base_name: str = "base design",
) -> Figure:
    """Every evaluated design in the plane of two indices, the feasible ones coloured,
    their Pareto front drawn, and the base design (``base``, a row) marked with its name
    (``base_name``)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5.8), layout="constrained")
    ok = table["status"] == "ok"
    feasible = ok & table["feasible"]
    x, y = table[x_index].astype(float), table[y_index].astype(float)
    ax.scatter(x[ok & ~feasible], y[ok & ~feasible], s=8, color="0.7", label="breaks a constraint")
    ax.scatter(x[feasible], y[feasible], s=10, color="tab:blue", label="feasible")
    if feasible.any():
        chosen = np.flatnonzero(feasible)
        front = chosen[pareto_front(x[chosen], y[chosen], BETTER[x_index], BETTER[y_index])]
        ax.plot(
            x[front],
            y[front],
            "-o",
            color="tab:red",
            markersize=4,
            label=f"Pareto front ({len(front)} designs)",
        )
    if base is not None and base["status"] == "ok":
        ax.plot(
            base[x_index],
            base[y_index],
            marker="*",
            markersize=16,
            color="gold",
            markeredgecolor="black",
            linestyle="none",
            label=f"{base_name} (the base design)",
        )
    ax.set_xlabel(_label(x_index) + f", {BETTER[x_index]} is better")
    ax.set_ylabel(_label(y_index) + f", {BETTER[y_index]} is better")
    counts = {
        s: int(np.sum(table["status"] == s)) for s in ("ok", "invalid", "unreachable", "error")
    }
    ax.set_title(
        f"{title}\n{len(x)} designs: " + ", ".join(f"{n} {s}" for s, n in counts.items() if n),
        fontsize=10,
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def sensitivity(table: dict, parameters: list[str], indices: list[str]) -> np.ndarray:
    """Spearman's rank correlation of each index (rows) with each parameter (columns)
    over the evaluated designs; NaN where an index or a parameter does not vary."""
    from scipy.stats import spearmanr

    ok = table["status"] == "ok"
    rho = np.full((len(indices), len(parameters)), np.nan)
    for i, index in enumerate(indices):
        for j, parameter in enumerate(parameters):
            a, b = table[parameter][ok].astype(float), table[index][ok].astype(float)
            keep = np.isfinite(a) & np.isfinite(b)
            if keep.sum() > 2 and np.ptp(a[keep]) > 0 and np.ptp(b[keep]) > 0:
                rho[i, j] = spearmanr(a[keep], b[keep]).statistic
    return rho


def sensitivity_figure(
    table: dict, parameters: list[str], indices: list[str], title: str
) -> Figure:
    """A heat map of :func:`sensitivity`, each cell written."""
    plt = _pyplot()
    rho = sensitivity(table, parameters, indices)
    fig, ax = plt.subplots(
        figsize=(2.0 + 1.9 * len(parameters), 1.6 + 0.6 * len(indices)), layout="constrained"
    )
    image = ax.imshow(rho, cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    ax.set_xticks(range(len(parameters)), parameters, rotation=20, ha="right", fontsize=8)
    ax.set_yticks(range(len(indices)), [i.replace("_", " ") for i in indices], fontsize=8)
    for i in range(len(indices)):
        for j in range(len(parameters)):
            text = "—" if np.isnan(rho[i, j]) else f"{rho[i, j]:+.2f}"
            dark = not np.isnan(rho[i, j]) and abs(rho[i, j]) > 0.6
            ax.text(
                j, i, text, ha="center", va="center", fontsize=9, color="white" if dark else "black"
            )
    fig.colorbar(image, ax=ax, label="Spearman's rank correlation (1)")
    ax.set_title(f"{title}: sensitivity of each index to each parameter", fontsize=10)
    return fig
