"""Figures say what they show: labels, units once, robust colour scales, hatched gaps,
outlined flags, the reference pose, notes instead of empty panels (read back from the
figure objects)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from matplotlib.colors import LogNorm

from helpers.machines import k_link_of
from pkmkit import load_design
from pkmkit.outputs.figures import index_panels, indices_figure, k_link_figure, map_figure
from pkmkit.outputs.maps import compute_map
from pkmkit.outputs.panels import colour_scale
from pkmkit.outputs.report import k_link_sweep, tool_deflection_grid
from pkmkit.statics.result import DISPLAY_AXES, QUANTITY_UNITS, reported_quantity


def _maps(figure):
    return [ax for ax in figure.axes if ax.get_label() != "<colorbar>"]


def _colorbars(figure):
    return [ax for ax in figure.axes if ax.get_label() == "<colorbar>"]


def _legend_texts(figure) -> list[str]:
    return [t.get_text() for legend in figure.legends for t in legend.get_texts()]


@pytest.mark.slow
def test_map_figure_labels(design, tmp_path):
    m = compute_map(design, resolution=5, show_progress=False)
    figure = map_figure(m)
    panels = _maps(figure)[:6]
    u, v = m.grid_names
    units = QUANTITY_UNITS[m.quantity]
    drawn = [ax for ax in panels if ax.axison]
    for ax in drawn:
        assert ax.get_xlabel() == f"{u} (m)" and ax.get_ylabel().startswith(f"{v} (")
    # Units on the colour bar only, never in the panel's title.
    for ax in panels:
        assert "(" not in ax.get_title() and "/" not in ax.get_title()
    labels = [c.get_ylabel() for c in _colorbars(figure)]
    assert len(labels) == len(drawn)
    drawn_axes = [m.axes[k] for k, ax in enumerate(panels) if ax.axison]
    for axis, label in zip(drawn_axes, labels):
        assert label.startswith(units[axis]) and ("percentile" in label or "constant" in label)
    title = figure.get_suptitle()
    assert m.mechanism in title and "-0" not in title
    for name in m.fixed:
        assert f"{name} = " in title
    legend = " ".join(_legend_texts(figure))
    for entry in ("unreachable", "singular", "flagged (condition number > 1000)", "reference"):
        assert entry in legend
    path = tmp_path / "map.png"
    figure.savefig(path)
    assert path.stat().st_size > 10_000


@pytest.mark.slow
def test_constrained_panels_are_replaced_by_a_note():
    """rus4p's leg stays in the xz-plane: y and θz are blocked over the whole map. Those
    panels carry a sentence, not a colour-mapped field of rounding noise; the title
    says that y and yaw follow the passive leg."""
    m = compute_map(load_design("rus4p"), resolution=5, show_progress=False)
    figure = map_figure(m)
    panels = _maps(figure)[:6]
    noted = [m.axes[k] for k, ax in enumerate(panels) if not ax.axison]
    assert noted == ["rz", "y"]
    for ax in panels:
        if not ax.axison:
            text = " ".join(t.get_text() for t in ax.texts)
            assert "≡ 0" in text and "constraints hold" in text
    assert len(_colorbars(figure)) == 4
    assert "y, yaw set by the legs' constraints" in figure.get_suptitle()


def test_colour_scale_is_robust():
    """A few boundary values do not set the scale; decades go to log; constant data
    says so."""
    rng = np.random.default_rng(1)
    interior = rng.uniform(1.0, 2.0, 1000)
    spiky = np.concatenate([interior, [1e6, 2e6]])
    norm, note, extend = colour_scale(spiky)
    assert norm.vmax < 2.0 and extend in ("max", "both") and "percentile" in note
    decades = np.logspace(0, 5, 1000)
    norm, note, _ = colour_scale(decades)
    assert isinstance(norm, LogNorm) and "log" in note
    _, note, _ = colour_scale(np.full(50, 3.0))
    assert note.startswith("constant over the map")


@pytest.mark.slow
def test_gaps_are_hatched_and_counted():
    """On a workspace larger than the machine reaches, the unreachable points are
    hatched and the legend counts them as the map does; the star marks the reference."""
    design = load_design("rus6")
    wide = replace(
        design, workspace=design.workspace.with_ranges({"x": (-0.35, 0.35), "y": (-0.35, 0.35)})
    )
    m = compute_map(wide, resolution=15, show_progress=False)
    assert m.gaps.get("unreachable", 0) > 0
    figure = map_figure(m)
    ax = _maps(figure)[0]
    hatches = [h for c in ax.collections for h in (getattr(c, "hatches", None) or []) if h]
    assert "///" in hatches
    legend = _legend_texts(figure)
    assert f"unreachable: {m.gaps['unreachable']} points" in legend
    stars = [line for line in ax.lines if line.get_marker() == "*"]
    assert len(stars) == 1 and stars[0].get_xdata()[0] == 0.0


def test_indices_are_the_machines_quantity(design):
    """6-dof machines map their weakest stiffness, machines with a passive leg their
    largest compliance; with the condition number, in their own units."""
    m = compute_map(design, resolution=4, show_progress=False)
    titles = [title for title, *_ in index_panels(m)]
    word = "stiffness" if m.quantity == "stiffness" else "compliance"
    assert all(word in t for t in titles[:2]) and "condition" in titles[2]
    figure = indices_figure(m)
    assert len(_maps(figure)) == 3


@pytest.mark.slow
def test_deflection_grid_equals_single_pose_deflections():
    """The cutting-load map is the single-pose deflection at each grid point; points
    beyond the linear model are blank, not plotted."""
    from pkmkit.analysis.deflection import deflection

    design = load_design("stewart_beams")
    wrench = np.array([200.0, -100.0, -500.0, 5.0, 0.0, 0.0])
    m = compute_map(design, resolution=3, show_progress=False, loads={"cutting": wrench})
    grid = tool_deflection_grid(m, "cutting", linear_only=True)
    for row, column in [(0, 0), (1, 2), (2, 1)]:
        task = m.task_at(row, column, design)
        single = deflection(design, task, wrench, at="tool")
        assert single.linear
        assert grid[row, column] == pytest.approx(
            np.linalg.norm(single.translation) * 1e6, rel=1e-9
        )
    soft = load_design("rus6")
    m = compute_map(soft, resolution=3, show_progress=False, loads={"cutting": wrench})
    grid = tool_deflection_grid(m, "cutting", linear_only=True)
    assert np.isnan(grid).all()  # the book's drives: 0.1 m under 500 N, beyond 1e-3
    figure = indices_figure(m, grid, "500 N")
    assert not _maps(figure)[3].axison  # replaced by the sentence saying why


@pytest.mark.parametrize("name", ["rus6", "rus5p", "rus4p", "rus3p", "tricept"])
def test_k_link_figure_shows_the_rigid_asymptote(name):
    design = load_design(name)
    quantity = reported_quantity(design.constrained)
    k_links = np.logspace(3, 10, 15)
    diagonals, rigid = k_link_sweep(design, k_links)
    axes = DISPLAY_AXES[quantity]
    figure = k_link_figure(
        name, k_links, diagonals, rigid, axes, 1000.0, quantity, "reference pose: x = 0 m"
    )
    assert "reference pose" in figure.get_suptitle() and quantity in figure.get_suptitle()
    scale = np.abs(diagonals).max()
    for k, ax in enumerate(figure.axes):
        assert ax.get_xlabel() == "k_link (N·m/rad)" and ax.get_xscale() == "log"
        texts = [t.get_text() for t in ax.get_legend().get_texts()]
        if rigid[k] <= 1e-12 * scale:
            assert any("held by the passive leg" in t for t in texts)
            assert quantity == "compliance"
        else:
            dashed = [line for line in ax.lines if line.get_linestyle() == "--"]
            assert len(dashed) == 1 and dashed[0].get_ydata()[0] == pytest.approx(rigid[k])
            # The flexible curve tends to the asymptote.
            assert diagonals[-1, k] == pytest.approx(rigid[k], rel=1e-3)
        # At least two labelled ticks inside the axis: a plateau is readable.
        low, high = ax.get_ylim()
        ticks = [t for t in ax.get_yticks() if low <= t <= high]
        labels = [label.get_text() for label in ax.get_yticklabels() if label.get_text()]
        assert len(ticks) >= 2 and labels, (name, k)
    # Stiffness rises and compliance falls with k_link.
    sign = 1.0 if quantity == "stiffness" else -1.0
    moving = np.ptp(diagonals, axis=0) > 1e-9 * np.abs(diagonals).max(axis=0)
    assert np.all(sign * np.diff(diagonals[:, moving], axis=0) > 0)


@pytest.mark.parametrize("name", ["rus5p", "stewart_beams"])
def test_streamed_map_deflections_equal_the_whole_batch(name):
    """A map's tool deflections, computed chunk by chunk as the map streams, equal
    :func:`pkmkit.analysis.deflection.tool_deflections` over the whole grid's batch; the
    platform's weight (None) and a wrench side by side."""
    from pkmkit import batch_stiffness
    from pkmkit.analysis.deflection import tool_deflections
    from pkmkit.analysis.workspace import workspace_grid
    from pkmkit.outputs.maps import map_values

    design = load_design(name)
    tasks = workspace_grid(design, 7)[-1]
    wrench = [0.0, 300.0, -800.0, 0.0, 4.0, 0.0]
    loads = {"cutting": wrench}
    if design.platform_mass is not None:
        loads["weight"] = None
    values = map_values(
        design, tasks, k_link_of(design), show_progress=False, chunk_size=5, loads=loads
    )
    batch = batch_stiffness(design, tasks, k_link_of(design))
    for label, load in loads.items():
        translations, _ = tool_deflections(design, batch, load)
        expected = np.linalg.norm(translations, axis=1) * 1e6
        np.testing.assert_array_equal(np.isnan(values[f"deflection:{label}"]), np.isnan(expected))
        np.testing.assert_allclose(values[f"deflection:{label}"], expected, rtol=1e-12)
        assert np.nanmin(values[f"nonlinearity:{label}"]) > 0
