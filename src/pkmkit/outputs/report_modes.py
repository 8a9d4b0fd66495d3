"""The report's dynamics of a design with masses: its modes table (the whole structure
where it has beams, else the rigid platform) and its tool-point frequency response."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..analysis.modes import MODE_TITLES, natural_modes
from .report_page import save_figure

__all__ = ["write_dynamic_map", "write_frf", "write_modes"]


def write_frf(section, folder: Path, design, k_link: float | None) -> None:
    """``frf.csv`` and ``frf.png``: the tool-point receptance at the reference pose."""
    from ..analysis.response import frequency_response
    from .response_figure import frf_figure

    response = frequency_response(design, k_link=k_link)
    section.add(folder / "frf.csv", response.csv_text())
    low = response.lowest_dynamic_stiffness()
    save_figure(
        section,
        frf_figure(response),
        folder / "frf.png",
        f"tool-point receptance at the reference pose (modal damping {response.damping_text}; "
        f"smallest dynamic stiffness {low:.4g} N/m)",
    )


def write_dynamic_map(section, folder: Path, design, k_link: float | None) -> None:
    """``map_dynamic_stiffness.png``: the minimum dynamic stiffness at the tool over a
    coarse grid of the workspace (:mod:`pkmkit.analysis.dynamic_map`)."""
    from ..analysis.dynamic_map import dynamic_stiffness_map
    from .figures import dynamic_stiffness_figure

    found = dynamic_stiffness_map(design, k_link)
    worst = float(np.nanmin(found.values)) if found.valid.any() else float("nan")
    save_figure(
        section,
        dynamic_stiffness_figure(found),
        folder / "map_dynamic_stiffness.png",
        f"minimum dynamic stiffness at the tool over the workspace (N/m; lowest {worst:.4g})",
    )


def write_modes(section, folder: Path, design, k_link: float | None) -> None:
    """``modes.md``: the natural modes at the reference pose in the design's default
    model (as ``pkmkit modes``), with the masses it counts and those it leaves out."""
    found = natural_modes(design, k_link=k_link, count=12)
    masses = ", ".join(f"{part} {kg:.4g} kg" for part, kg in found.masses)
    total = sum(kg for _, kg in found.masses)
    if found.model == "structure":
        what = "The whole structure: every beam with its consistent mass, the platform rigid, "
        what += "only declared mass"
    else:
        what = "Natural modes of " + MODE_TITLES[found.model]
    lines = [
        f"# {design.name}: natural modes at the reference pose",
        "",
        f"{what} ({total:.4g} kg in all: {masses}).",
    ]
    if found.left_out:
        left = ", ".join(f"{part} {kg:.4g} kg" for part, kg in found.left_out)
        lines.append(f"Left out by this model: {left}.")
    lines += [
        "",
        "| mode | frequency (Hz) | platform energy | most energy in |",
        "|---:|---:|---:|---|",
        *(
            f"| {i} | {f:.4g} | {100 * s:.1f} % | {d} |"
            for i, (f, s, d) in enumerate(
                zip(found.frequencies, found.platform_share, found.dominant), 1
            )
        ),
    ]
    frequencies = found.frequencies
    section.add(folder / "modes.md", "\n".join(lines) + "\n")
    section.modes = [float(f) for f in frequencies]
