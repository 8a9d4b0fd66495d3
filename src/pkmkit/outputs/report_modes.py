"""The report's dynamics of a design with masses: its modes table (the whole structure
where it has beams, else the rigid platform) and its tool-point frequency response."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..analysis.modes import default_mode_model, natural_modes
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
    """``modes.md``: the natural modes at the reference pose, with the masses used."""
    if default_mode_model(design) == "structure":
        from ..msa.structure import structure_modes

        found = structure_modes(design, k_link=k_link, count=12)
        masses = ", ".join(f"{part} {kg:.4g} kg" for part, kg in found.masses)
        lines = [
            f"# {design.name}: natural modes at the reference pose",
            "",
            "The whole structure: every beam with its consistent mass, the platform rigid, "
            f"only declared mass ({found.total_mass:.4g} kg in all: {masses}).",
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
    else:
        modes = natural_modes(design, k_link=k_link)
        lines = [
            f"# {design.name}: natural modes at the reference pose",
            "",
            f"Rigid platform of {design.platform_mass.mass:g} kg on the machine's stiffness "
            "(legs massless; the only declared mass).",
            "",
            "| mode | frequency (Hz) |",
            "|---:|---:|",
            *(f"| {i} | {f:.4g} |" for i, f in enumerate(modes.frequencies, 1)),
        ]
        frequencies = modes.frequencies
    section.add(folder / "modes.md", "\n".join(lines) + "\n")
    section.modes = [float(f) for f in frequencies]
