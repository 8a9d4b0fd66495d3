"""``pkmkit report``: tables, maps, figures and a Meshcat page of each machine.

The report is what a designer looks at first. For every machine, bundled or a design
file, it writes the analog of the chapter's table (Markdown and JSON), the workspace
map of Fig. 6.4 (data, the diagonal terms and the engineering indices), the
link-stiffness sweep of Fig. 6.3, the tool's deflection under a cutting wrench and
under the platform's weight where those are given, the natural modes, and a static
Meshcat page; ``index.html`` shows it all on one page (:mod:`pkmkit.outputs.report_page`).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..analysis.deflection import LINEAR_LIMIT
from ..core.files import output_folder
from ..core.validate import check_stiffness
from ..design.loader import load_design
from ..design.rus import RusDesign
from ..errors import InvalidParameter
from ..registry import reference_task, stiffness
from ..spatial.pose import PoseInput
from ..spatial.task_space import task_text
from ..statics.result import DISPLAY_AXES, reported_quantity
from .maps import WorkspaceMap, compute_map, save_map
from .report_modes import write_dynamic_map, write_frf, write_modes
from .report_page import MachineSection, index_html, save_figure
from .tables import render_html, render_markdown, stiffness_table, table_json

__all__ = [
    "REPORT_MACHINES",
    "ReportSettings",
    "k_link_sweep",
    "tool_deflection_grid",
    "write_report",
]

REPORT_MACHINES = (
    "rus6",
    "rus5p",
    "rus4p",
    "rus3p",
    "stewart",
    "stewart_beams",
    "rus6_beams",
    "hexaglide",
    "tricept",
    "head3prs",
    "exechon",
)
SWEEP_K_LINKS = np.logspace(3, 10, 57)
DEFAULT_RESOLUTION = 61
"""Map points a side: 61 × 61 resolves the maps' features at 1 mm on the bundled machines."""


@dataclass(frozen=True)
class ReportSettings:
    """What ``pkmkit report`` varies from the designs' own values.

    Attributes:
        k_act: Actuator stiffness of every leg (N·m/rad, N/m for slides), or None.
        k_link: Link stiffness of the maps, the deflections, the modes and the pages
            (N·m/rad), or None for rigid links (but for a design's beams).
        workspace: Map ranges (SI) per task coordinate: two replace the design's, one
            replaces the range of its coordinate.
        wrench: The cutting load ``fx fy fz mx my mz`` (N, N·m) at the tool, world
            axes, for the deflection maps and pages, or None.
        resolution: Map points a side.
    """

    k_act: float | None = None
    k_link: float | None = None
    workspace: dict[str, tuple[float, float]] | None = None
    wrench: tuple[float, ...] | None = None
    resolution: int = DEFAULT_RESOLUTION

    def __post_init__(self) -> None:
        if self.k_act is not None:
            check_stiffness("k_act", self.k_act)
        if self.k_link is not None:
            check_stiffness("k_link", self.k_link)
        if self.wrench is not None:
            wrench = np.asarray(self.wrench, dtype=float)
            if wrench.shape != (6,) or not np.all(np.isfinite(wrench)):
                raise InvalidParameter("wrench", list(self.wrench), "need fx fy fz mx my mz")

    def applied(self, design: RusDesign) -> RusDesign:
        """``design`` with this actuator stiffness and workspace."""
        if self.k_act is not None:
            design = design.with_actuator_stiffness(self.k_act)
        if self.workspace:
            unknown = [n for n in self.workspace if n not in design.task_coordinates]
            if unknown:
                raise InvalidParameter(
                    "workspace",
                    unknown[0],
                    f"not a task coordinate of {design.name} ({' '.join(design.task_coordinates)})",
                )
            given = dict(self.workspace)
            ranges = given if len(given) >= 2 else {**design.workspace.ranges, **given}
            design = replace(design, workspace=design.workspace.with_ranges(ranges))
        return design


def k_link_sweep(
    design: RusDesign, k_links: np.ndarray = SWEEP_K_LINKS, pose: PoseInput = None
) -> tuple[np.ndarray, np.ndarray]:
    """The diagonal of the machine's quantity (K of a 6-dof machine, C of one with a
    passive leg, in its display order) for each k_link, and with rigid links.

    Args:
        design: A design with lumped link springs.
        k_links: The link stiffnesses of the sweep (N·m/rad).
        pose: The pose (``None``: the reference pose).
    """
    quantity = reported_quantity(design.constrained)
    axes = DISPLAY_AXES[quantity]

    def diagonal(result) -> np.ndarray:
        matrix = (
            result.stiffness_in(axes) if quantity == "stiffness" else result.compliance_in(axes)
        )
        return np.diag(matrix)

    diagonals = np.array([diagonal(stiffness(design, pose, k_link=k)) for k in k_links])
    return diagonals, diagonal(stiffness(design, pose))


def write_report(
    out: str | Path,
    machines: Sequence[str | Path] = REPORT_MACHINES,
    html: bool = True,
    resolution: int | None = None,
    show_progress: bool = True,
    force: bool = False,
    settings: ReportSettings | None = None,
) -> list[Path]:
    """Write the report into ``out`` whole, or nothing at all; return the files written
    (``index.html`` first).

    ``machines`` are bundled names or design files. A progress bar on stderr follows
    the steps. The files are staged and moved into ``out`` at the end
    (:func:`pkmkit.core.files.output_folder`), so that a failure leaves ``out`` as it was and
    a user's files are never overwritten unless ``force``.

    Args:
        out: The report's folder.
        machines: Bundled names or design files.
        html: Write the Meshcat pages too.
        resolution: Map grid points a side (default: the report's).
        show_progress: Show a progress bar on stderr.
        force: Replace files in ``out`` that pkmkit did not write.
        settings: k_link, workspace, wrench and flag settings of every output.
    """
    settings = settings or ReportSettings()
    if resolution is not None:
        settings = replace(settings, resolution=resolution)
    designs = [settings.applied(load_design(m)) for m in machines]  # all checked first
    names = [d.name for d in designs]
    if len(set(names)) != len(names):
        raise InvalidParameter("machines", names, "two designs have the same name")
    target = Path(out)
    with output_folder(target, force) as staging:
        paths = _write_into(staging, designs, html, settings, show_progress)
    return [target / path.relative_to(staging) for path in paths]


def _write_into(
    out: Path,
    designs: list[RusDesign],
    html: bool,
    settings: ReportSettings,
    show_progress: bool,
) -> list[Path]:
    from tqdm import tqdm

    bar = tqdm(
        total=(5 if html else 4) * len(designs)  # table, map, figures, sweep (and page)
        + 2 * sum(getattr(d, "platform_mass", None) is not None for d in designs),  # dynamics
        unit="step",
        disable=not show_progress,
        bar_format="{desc:<22} {bar} {n_fmt}/{total_fmt} [{elapsed}]",
    )

    @contextmanager
    def step(name: str, what: str):
        bar.set_description(f"{name}: {what}")
        yield
        bar.update()

    sections = []
    for design in designs:
        folder = out / design.name
        folder.mkdir(parents=True, exist_ok=True)
        section = MachineSection(design.name, design.description or "", folder.name)
        with step(design.name, "table"):
            table = stiffness_table(design, note=design.table_note)
            section.table_html = render_html(table)
            section.add(folder / "table.md", render_markdown(table))
            section.add(folder / "table.json", json.dumps(table_json(table), indent=1) + "\n")
        with step(design.name, "map"):
            loads = {}
            if settings.wrench is not None:
                loads["cutting"] = settings.wrench
            if getattr(design, "platform_mass", None) is not None:
                loads["weight"] = None
            workspace_map = compute_map(
                design, settings.k_link, settings.resolution, show_progress=False, loads=loads
            )
            section.files += save_map(workspace_map, folder / f"map_{workspace_map.quantity}")
        with step(design.name, "map figures"):
            _map_figures(section, folder, design, workspace_map, settings)
        with step(design.name, "k_link sweep"):
            _sweep(section, folder, design)
        if getattr(design, "platform_mass", None) is not None:
            write_modes(section, folder, design, settings.k_link)
            with step(design.name, "frequency response"):
                write_frf(section, folder, design, settings.k_link)
            with step(design.name, "dynamic stiffness map"):
                write_dynamic_map(section, folder, design, settings.k_link)
        if html:
            with step(design.name, "meshcat page"):
                _page(section, folder, design, settings)
        sections.append(section)
    bar.close()
    index = out / "index.html"
    index.write_text(index_html(sections, _settings_text(settings)), encoding="utf-8")
    return [index, *(path for section in sections for path in section.files)]


def _map_figures(section, folder: Path, design, workspace_map, settings) -> None:
    from .figures import deflection_figure, indices_figure, map_figure, parasitic_figure

    m = workspace_map
    quantity = m.quantity
    save_figure(
        section,
        map_figure(m),
        folder / f"map_{quantity}_diagonal.png",
        f"{quantity} diagonal terms over the workspace",
    )
    cutting, text = None, ""
    if settings.wrench is not None:
        cutting = tool_deflection_grid(m, "cutting", linear_only=True)
        text = "fx fy fz mx my mz = " + " ".join(f"{v:g}" for v in settings.wrench) + " N, N·m"
    save_figure(
        section,
        indices_figure(m, cutting, text),
        folder / "map_indices.png",
        "engineering indices over the workspace"
        + (": weakest stiffness, condition number, tool deflection" if cutting is not None else ""),
    )
    if m.parasitic:
        save_figure(
            section,
            parasitic_figure(m),
            folder / "map_parasitic_motion.png",
            "parasitic motion over the workspace (µm, µrad), set by the legs' constraints",
        )
    if getattr(design, "platform_mass", None) is not None:
        weight = f"its {design.platform_mass.mass:g} kg platform's weight"
        save_figure(
            section,
            deflection_figure(m, tool_deflection_grid(m, "weight"), weight),
            folder / "map_tool_self_weight_um.png",
            f"the tool's sag under {weight} (µm)",
        )


def tool_deflection_grid(
    workspace_map: WorkspaceMap, load: str, linear_only: bool = False
) -> np.ndarray:
    """|tool displacement| (µm) over the map's grid (nv, nu) under its named ``load``
    (:func:`pkmkit.outputs.maps.compute_map`); NaN at gaps and, with ``linear_only``,
    where the linear model does not hold (rotation or displacement per metre of
    machine above :data:`pkmkit.analysis.deflection.LINEAR_LIMIT`).

    Args:
        workspace_map: A map computed with ``loads``.
        load: The name of one of its loads.
        linear_only: Blank the points where the linear model does not hold.
    """
    values = workspace_map.tool_deflection_um[load]
    if linear_only:
        values = np.where(workspace_map.tool_nonlinearity[load] > LINEAR_LIMIT, np.nan, values)
    return values


def _sweep(section, folder: Path, design) -> None:
    from .figures import k_link_figure

    quantity = reported_quantity(design.constrained)
    diagonals, rigid = k_link_sweep(design) if design.lumped_links else (None, None)
    if diagonals is None or np.all(
        np.ptp(diagonals, axis=0) <= 1e-9 * np.abs(diagonals).max(axis=0)
    ):
        section.notes.append(
            "No k_link sweep: the lumped link stiffness acts on none of this design's "
            "joints (its links are rigid or modelled as beams)."
        )
        return
    pose = "reference pose: " + task_text(design.task_coordinates, reference_task(design))
    k_act = float(design.actuator_stiffnesses[0])
    figure = k_link_figure(
        design.name,
        SWEEP_K_LINKS,
        diagonals,
        rigid,
        DISPLAY_AXES[quantity],
        k_act,
        quantity,
        pose,
        design.actuator_unit,
    )
    save_figure(section, figure, folder / "k_link_sweep.png", f"{quantity} against k_link ({pose})")


def _page(section, folder: Path, design, settings: ReportSettings) -> None:
    from .viewer import MachineViewer

    with MachineViewer(design) as viewer:
        viewer.display()
        viewer.show_ellipsoid(k_link=settings.k_link)
        if settings.wrench is not None:
            viewer.show_deflection(settings.wrench, k_link=settings.k_link, at="tool")
        section.add(folder / "scene.html", viewer.html())
    section.page = folder / "scene.html"


def _settings_text(settings: ReportSettings) -> str:
    links = "rigid links" if settings.k_link is None else f"k_link = {settings.k_link:g} N·m/rad"
    parts = [links, f"maps of {settings.resolution} × {settings.resolution} points"]
    if settings.k_act is not None:
        parts.append(f"k_act = {settings.k_act:g}")
    if settings.wrench is not None:
        parts.append("cutting wrench " + " ".join(f"{v:g}" for v in settings.wrench) + " N, N·m")
    return "; ".join(parts)
