"""``pkmkit report``: tables, maps, figures and a Meshcat page for every bundled machine.

The report is what a designer looks at first: for each reference machine it writes the
analog of the chapter's table (Markdown and JSON), the workspace map of Fig. 6.4 (data
and figures), the link-stiffness sweep of Fig. 6.3, and a static Meshcat page.
"""

from __future__ import annotations

import json
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..batch import batch_stiffness
from ..design.loader import load_design
from ..design.machine import MachineDesign
from ..errors import InvalidParameter
from ..files import output_folder
from ..pose import CARTESIAN_AXES
from ..routes import stiffness
from .maps import compute_map, save_map
from .tables import render_markdown, stiffness_table, table_json

__all__ = ["REPORT_MACHINES", "k_link_sweep", "write_report"]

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
)
SWEEP_K_LINKS = np.logspace(3, 10, 57)


def k_link_sweep(
    design: MachineDesign, k_links: np.ndarray = SWEEP_K_LINKS
) -> tuple[np.ndarray, np.ndarray | None]:
    """Stiffness diagonal (x y z rx ry rz) for each k_link, and the rigid one (or None)."""
    diagonals = np.array(
        [np.diag(stiffness(design, None, k).stiffness_in(CARTESIAN_AXES)) for k in k_links]
    )
    rigid = None
    if not design.constrained:
        rigid = np.diag(stiffness(design).stiffness_in(CARTESIAN_AXES))
    return diagonals, rigid


def write_report(
    out: str | Path,
    machines: tuple[str | Path, ...] = REPORT_MACHINES,
    html: bool = True,
    resolution: int = 31,
    show_progress: bool = True,
    force: bool = False,
) -> list[Path]:
    """Write the report into ``out`` whole, or nothing at all; return the files written.

    A progress bar on stderr follows the steps (table, map, figures, sweep, page). The
    files are staged and moved into ``out`` at the end (:func:`pkmkit.files.output_folder`),
    so that a failure leaves ``out`` as it was and a user's files are never overwritten
    unless ``force``.
    """
    designs = [load_design(m) for m in machines]  # every name checked before any work
    names = [d.name for d in designs]
    if len(set(names)) != len(names):
        raise InvalidParameter("machines", names, "two designs have the same name")
    target = Path(out)
    with output_folder(target, force) as staging:
        paths = _write_into(staging, designs, html, resolution, show_progress)
    return [target / path.relative_to(staging) for path in paths]


def _write_into(
    out: Path, designs: list[MachineDesign], html: bool, resolution: int, show_progress: bool
) -> list[Path]:
    import matplotlib.pyplot as plt
    from tqdm import tqdm

    from .figures import k_link_figure, map_figure

    written: list[Path] = []
    steps = 5 if html else 4
    bar = tqdm(
        total=steps * len(designs),
        unit="step",
        disable=not show_progress,
        bar_format="{desc:<22} {bar} {n_fmt}/{total_fmt} [{elapsed}]",
    )

    @contextmanager
    def step(name: str, what: str):
        bar.set_description(f"{name}: {what}")
        yield
        bar.update()

    for design in designs:
        name = design.name
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        with step(name, "table"):
            table = stiffness_table(design, note=design.table_note)
            (folder / "table.md").write_text(render_markdown(table), encoding="utf-8")
            document = json.dumps(table_json(table), indent=1, allow_nan=False)
            (folder / "table.json").write_text(document + "\n", encoding="utf-8")
            written += [folder / "table.md", folder / "table.json"]
        with step(name, "map"):
            workspace_map = compute_map(design, resolution=resolution, show_progress=False)
            written += save_map(workspace_map, folder / f"map_{workspace_map.quantity}")
        with step(name, "map figures"):
            for values in ("diagonal", "eigenvalues"):
                figure = map_figure(workspace_map, values)
                path = folder / f"map_{workspace_map.quantity}_{values}.png"
                figure.savefig(path, dpi=110)
                plt.close(figure)
                written.append(path)
        with step(name, "k_link sweep"):
            diagonals, rigid = k_link_sweep(design)
            k_act = float(design.actuator_stiffnesses[0])
            figure = k_link_figure(name, SWEEP_K_LINKS, diagonals, rigid, CARTESIAN_AXES, k_act)
            figure.savefig(folder / "k_link_sweep.png", dpi=110)
            plt.close(figure)
            written.append(folder / "k_link_sweep.png")
        if getattr(design, "platform_mass", None) is not None:
            written += _deflection_and_modes(folder, design, workspace_map)
        if html:
            with step(name, "meshcat page"):
                from .viewer import MachineViewer

                with MachineViewer(design) as viewer:
                    viewer.display()
                    viewer.show_ellipsoid()
                    (folder / "scene.html").write_text(viewer.html(), encoding="utf-8")
                    written.append(folder / "scene.html")
    bar.close()
    index = out / "README.md"
    index.write_text(_index(out, written), encoding="utf-8")
    return [index, *written]


def _deflection_and_modes(folder: Path, design, workspace_map) -> list[Path]:
    """The tool's sag under the platform's weight over the map's grid (µm), and the
    rigid-platform modes at the reference pose, of a design with a platform mass."""
    import matplotlib.pyplot as plt

    from ..deflection import tool_deflections
    from ..modes import natural_modes
    from .figures import deflection_figure

    m = workspace_map
    tasks = np.array([m.task_at(r, c, design) for r in range(len(m.v)) for c in range(len(m.u))])
    batch = batch_stiffness(design, tasks)
    translations, _ = tool_deflections(design, batch, None)
    microns = (np.linalg.norm(translations, axis=1) * 1e6).reshape(len(m.v), len(m.u))
    weight = f"its {design.platform_mass.mass:g} kg platform's weight"
    figure = deflection_figure(m, microns, weight)
    path = folder / "map_tool_self_weight_um.png"
    figure.savefig(path, dpi=110)
    plt.close(figure)
    modes = natural_modes(design)
    lines = [
        f"# {design.name}: natural modes at the reference pose",
        "",
        f"Rigid platform of {design.platform_mass.mass:g} kg on the machine's stiffness "
        "(rigid links but for the design's beams; legs massless).",
        "",
        "| mode | frequency (Hz) |",
        "|---:|---:|",
        *(f"| {i} | {f:.4g} |" for i, f in enumerate(modes.frequencies, 1)),
    ]
    table = folder / "modes.md"
    table.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [path, table]


def _index(out: Path, written: list[Path]) -> str:
    lines = ["# pkmkit report", "", "Generated by `pkmkit report`. Units: SI (m, rad, N, N·m).", ""]
    for path in written:
        lines.append(f"- [{path.relative_to(out)}]({path.relative_to(out)})")
    return "\n".join(lines) + "\n"
