"""The report's ``index.html``: every machine's table, figures and files on one page.

The page is plain HTML with relative links (it works from a file system, a web server
or a zip), one section per machine: its table, its figures inline, its natural
frequencies, a link to its 3-D page and to every data file. Nothing is computed here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from html import escape
from pathlib import Path

__all__ = [
    "MachineSection",
    "index_html",
    "save_figure",
]


@dataclass(eq=False)
class MachineSection:
    """What the report wrote for one machine (paths inside the report's folder).

    Attributes:
        name: Design name.
        description: The design's description.
        folder: Its folder name, relative to ``index.html``.
        table_html: Its table as HTML (:func:`pkmkit.outputs.tables.render_html`).
        figures: (PNG path, caption), in order.
        files: Every file written for the machine.
        page: Its Meshcat page, if written.
        modes: Its natural frequencies (Hz), if it has a platform mass.
        notes: Sentences about what was not drawn, and why.
    """

    name: str
    description: str
    folder: str
    table_html: str = ""
    figures: list[tuple[Path, str]] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)
    page: Path | None = None
    modes: list[float] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def add(self, path: Path, text: str) -> None:
        """Write ``text`` to ``path`` and list it among the machine's files."""
        path.write_text(text, encoding="utf-8")
        self.files.append(path)


def save_figure(section: MachineSection, figure, path: Path, caption: str) -> None:
    """Write ``figure`` to ``path`` (PNG), close it, and list it with its caption."""
    import matplotlib.pyplot as plt

    figure.savefig(path, dpi=100)
    plt.close(figure)
    section.figures.append((path, caption))
    section.files.append(path)


_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1400px;
       padding: 0 1em; color: #222; }
nav a { margin-right: 1em; }
section { border-top: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
caption { font-weight: bold; text-align: left; padding: 0.3em 0; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.6em; text-align: right; }
th { background: #f3f3f3; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { color: #555; font-size: 0.9em; }
.note { color: #555; font-size: 0.9em; max-width: 60em; }
ul.files { columns: 3; font-size: 0.9em; }
"""


def _relative(path: Path, section: MachineSection) -> str:
    return f"{section.folder}/{path.name}"


def _section(section: MachineSection) -> str:
    parts = [f'<section id="{escape(section.name)}"><h2>{escape(section.name)}</h2>']
    if section.description:
        parts.append(f'<p class="note">{escape(section.description)}</p>')
    if section.page is not None:
        href = escape(_relative(section.page, section))
        parts.append(
            f'<p><a href="{href}">3-D page</a>: the machine at its reference pose in '
            "Meshcat (drag to turn, scroll to zoom), with its compliance ellipsoid.</p>"
        )
    parts.append(section.table_html)
    if section.modes:
        frequencies = ", ".join(f"{f:.4g}" for f in section.modes)
        parts.append(f"<p>Natural frequencies at the reference pose (Hz): {frequencies}.</p>")
    parts += [f'<p class="note">{escape(note)}</p>' for note in section.notes]
    for path, caption in section.figures:
        src = escape(_relative(path, section))
        parts.append(
            f'<figure><img src="{src}" alt="{escape(caption)}" loading="lazy">'
            f"<figcaption>{escape(caption)}</figcaption></figure>"
        )
    links = "".join(
        f'<li><a href="{escape(_relative(p, section))}">{escape(p.name)}</a></li>'
        for p in section.files
    )
    parts.append(f'<h3>Files</h3><ul class="files">{links}</ul></section>')
    return "\n".join(parts)


def index_html(sections: list[MachineSection], settings: str) -> str:
    """The page: a title, the settings of the run, a menu and one section a machine."""
    menu = " ".join(f'<a href="#{escape(s.name)}">{escape(s.name)}</a>' for s in sections)
    body = "\n".join(_section(s) for s in sections)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>pkmkit report</title><style>{_STYLE}</style></head><body>"
        "<h1>pkmkit report</h1>"
        f"<p>Units: SI (m, rad, N, N·m); angles in titles in degrees. {escape(settings)}. "
        "Maps: colours span the 2nd to 98th percentile of the valid points (log scale "
        "where they span decades); hatched points are unreachable or singular, red "
        "outlines enclose flagged points, the star is the reference pose.</p>"
        f"<nav>{menu}</nav>\n{body}\n</body></html>\n"
    )
