"""Figures exist and carry their labels (read back from the figure objects)."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit.outputs.figures import k_link_figure, map_figure
from pkmkit.outputs.maps import compute_map
from pkmkit.outputs.report import k_link_sweep


@pytest.mark.parametrize("values", ["diagonal", "eigenvalues"])
def test_map_figure_labels(design, values, tmp_path):
    m = compute_map(design, resolution=5, show_progress=False)
    figure = map_figure(m, values)
    panels = [ax for ax in figure.axes if ax.get_label() != "<colorbar>"]
    maps = panels[:6]
    u, v = m.grid_names
    for ax in maps:
        assert ax.get_xlabel() == f"{u} (m)" and ax.get_ylabel().startswith(f"{v} (")
    colorbars = figure.axes[6:]
    assert len(colorbars) == 6 and all(c.get_ylabel() for c in colorbars)
    titles = [ax.get_title() for ax in maps]
    if values == "diagonal":
        assert titles[0].startswith("Kx (N/m)" if m.quantity == "stiffness" else "κθx (rad/(N·m))")
    path = tmp_path / "map.png"
    figure.savefig(path)
    assert path.stat().st_size > 10_000


def test_constrained_panels_are_drawn_as_zero():
    """rus4p's leg stays in the xz-plane: y and θz are blocked over the whole map, and
    those panels show 0 rather than colour-mapped rounding noise."""
    from pkmkit import load_design

    m = compute_map(load_design("rus4p"), resolution=5, show_progress=False)
    titles = [ax.get_title() for ax in map_figure(m).axes[:6]]
    marked = [m.axes[k] for k, t in enumerate(titles) if "≡ 0 (constrained)" in t]
    assert marked == ["rz", "y"]


def test_k_link_figure(design):
    k_links = np.logspace(3, 10, 8)
    diagonals, rigid = k_link_sweep(design, k_links)
    figure = k_link_figure(
        design.name, k_links, diagonals, rigid, ("x", "y", "z", "rx", "ry", "rz"), 1000.0
    )
    for ax in figure.axes:
        assert ax.get_xlabel() == "k_link (N·m/rad)" and ax.get_xscale() == "log"
        assert ax.get_ylabel().endswith(("(N/m)", "(N·m/rad)"))
    assert (rigid is None) == (design.passive_leg is not None)
    # The sweep rises with k_link towards the rigid value.
    assert np.all(np.diff(diagonals, axis=0) > 0)
    if rigid is not None:
        np.testing.assert_allclose(diagonals[-1], rigid, rtol=1e-5)
