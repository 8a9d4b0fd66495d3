"""The chapter's comparison tables (Table 6.1 and its analogs) as data and as text.

:func:`stiffness_table` computes the rows; :func:`render_table` and
:func:`table_json` only format them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from html import escape

import numpy as np

from ..design.base import has_beams
from ..design.rus import RusDesign
from ..registry import batch_stiffness, reference_task, stiffness
from ..statics.result import DISPLAY_AXES, QUANTITY_UNITS, diagonal_in, reported_quantity

__all__ = [
    "TABLE_K_LINKS",
    "StiffnessTable",
    "render_html",
    "render_markdown",
    "render_table",
    "stiffness_table",
    "table_cells",
    "table_json",
]

TABLE_K_LINKS: tuple[float | None, ...] = (*(10.0**e for e in range(3, 11)), None)
"""Rows of Table 6.1: K_link = 10³ … 10¹⁰ N·m/rad, then rigid links (None)."""

_LABELS = {
    "stiffness": {"x": "Kx", "y": "Ky", "z": "Kz", "rx": "Kθx", "ry": "Kθy", "rz": "Kθz"},
    "compliance": {"x": "κx", "y": "κy", "z": "κz", "rx": "κθx", "ry": "κθy", "rz": "κθz"},
}


@dataclass(frozen=True, eq=False)
class StiffnessTable:
    """Diagonal stiffness terms at the reference pose for a list of link stiffnesses.

    Attributes:
        mechanism: Design name.
        quantity: ``"stiffness"`` (this table) or ``"compliance"``.
        axes: Column order (labels from ``x y z rx ry rz``).
        k_act: Actuator stiffness of every leg (N·m/rad).
        k_links: One entry per row, ``None`` for rigid links.
        diagonals: Array (rows, 6) in the order ``axes``.
        note: Text printed under the table (from the design), may be empty.
        actuator_unit: Unit of ``k_act``.
        pose: The reference pose's task coordinates (SI), in the design's order.
        links: How the row without k_link treats the links: ``rigid``, or ``beams``
            (links that are beams, with a stiffness of their own).
    """

    mechanism: str
    quantity: str
    axes: tuple[str, ...]
    k_act: float
    k_links: tuple[float | None, ...]
    diagonals: np.ndarray
    note: str = ""
    actuator_unit: str = "N·m/rad"
    pose: tuple[float, ...] = ()
    links: str = "rigid"


def stiffness_table(
    design: RusDesign,
    k_links: Sequence[float | None] = TABLE_K_LINKS,
    note: str = "",
) -> StiffnessTable:
    """The analog of Tables 6.1–6.4 for ``design`` at its reference pose.

    A 6-dof machine gets the stiffness diagonal in the order of Table 6.1 (x y z rx ry
    rz); a machine with a passive leg, whose rigid stiffness is infinite in the
    constrained directions, the compliance diagonal in the order of Tables 6.2–6.4
    (rx ry rz x y z).
    """
    quantity = reported_quantity(design.constrained)
    axes = DISPLAY_AXES[quantity]
    reference = reference_task(design)[None, :]
    if not design.lumped_links:
        k_links = (None,)  # k_link acts on no joint: one row
    rows = []
    for k_link in k_links:
        batch = batch_stiffness(design, reference, k_link)
        if not batch.valid.all():  # the reference pose itself is bad: say why
            stiffness(design, None, k_link=k_link)
        matrix = batch.stiffness if quantity == "stiffness" else batch.compliance
        rows.append(diagonal_in(matrix[0], axes))
    k_act = design.actuator_stiffnesses
    return StiffnessTable(
        mechanism=design.name,
        quantity=quantity,
        axes=tuple(axes),
        k_act=float(k_act[0]) if np.all(k_act == k_act[0]) else float("nan"),
        actuator_unit=design.actuator_unit,
        k_links=tuple(k_links),
        diagonals=np.array(rows),
        note=note,
        pose=tuple(float(v) for v in reference[0]),
        links="beams" if has_beams(design) and not design.lumped_links else "rigid",
    )


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _number(value: float, scale: float | None = None) -> str:
    """Six significant digits with thousands separators, as the chapter prints them;
    a value at the rounding level of ``scale`` (below 1e-12 of it) prints as 0, and
    no value prints as -0."""
    value = float(value)
    if scale is not None and abs(value) <= 1e-12 * scale:
        value = 0.0
    return format(value + 0.0, ",.6g")


def _power(value: float) -> str:
    """One rule for stiffness labels: 10ⁿ for a power of ten, else m·10ⁿ (6 digits)."""
    exponent = int(np.floor(np.log10(value)))
    mantissa = value / 10.0**exponent
    power = "10" + str(exponent).translate(_SUPERSCRIPT)
    if np.isclose(mantissa, 1.0, rtol=1e-12):
        return power
    return f"{mantissa:.6g}·{power}"


def _k_link_label(k_link: float | None, links: str = "rigid") -> str:
    """``rigid`` (or ``beams``, links that are beams) for no lumped link stiffness."""
    return links if k_link is None else _power(k_link)


def table_cells(table: StiffnessTable) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the table as strings, in the chapter's layout: K_link in
    N·m/rad and as a multiple of K_actuator, both by one rule."""
    labels, units = _LABELS[table.quantity], QUANTITY_UNITS[table.quantity]
    header = ["K_actuator", "K_link", "K_link/K_actuator"] + [
        f"{labels[a]} ({units[a]})" for a in table.axes
    ]
    rows = []
    for k, row in zip(table.k_links, table.diagonals):
        ratio = "—" if k is None or not np.isfinite(table.k_act) else _power(k / table.k_act)
        scale = float(np.abs(row).max())
        rows.append(
            [_number(table.k_act), _k_link_label(k, table.links), ratio]
            + [_number(v, scale) for v in row]
        )
    return header, rows


def render_table(table: StiffnessTable) -> str:
    """Plain-text table in the chapter's layout, with units in the header."""
    header, body = table_cells(table)
    widths = [max(len(r[i]) for r in [header, *body]) for i in range(len(header))]
    lines = [
        f"{table.mechanism}: {table.quantity} at the reference pose "
        f"(K_actuator in {table.actuator_unit}, K_link in N·m/rad)",
        "  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(),
        "  ".join("-" * w for w in widths),
    ]
    lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths)) for row in body]
    if table.note:
        lines += ["", *table.note.strip().splitlines()]
    return "\n".join(lines)


def render_markdown(table: StiffnessTable) -> str:
    """The table as Markdown, with its note under it."""
    header, body = table_cells(table)
    lines = [
        f"### {table.mechanism}: {table.quantity} at the reference pose",
        "",
        "| " + " | ".join(header) + " |",
        "|" + "---:|" * len(header),
        *("| " + " | ".join(row) + " |" for row in body),
    ]
    if table.note:
        lines += ["", " ".join(table.note.split())]
    return "\n".join(lines) + "\n"


def render_html(table: StiffnessTable) -> str:
    """The table as an HTML ``<table>`` with its caption and note (for report pages)."""
    header, body = table_cells(table)
    head = "".join(f"<th>{escape(h)}</th>" for h in header)
    rows = "".join("<tr>" + "".join(f"<td>{escape(c)}</td>" for c in row) + "</tr>" for row in body)
    caption = escape(f"{table.mechanism}: {table.quantity} at the reference pose")
    note = f'<p class="note">{escape(" ".join(table.note.split()))}</p>' if table.note else ""
    return (
        f"<table><caption>{caption}</caption><thead><tr>{head}</tr></thead>"
        f"<tbody>{rows}</tbody></table>{note}"
    )


def table_json(table: StiffnessTable) -> dict:
    """The JSON document of ``pkmkit table --json``: the table with its actuator
    stiffness, pose (SI task coordinates) and units."""
    units = QUANTITY_UNITS[table.quantity]
    return {
        "mechanism": table.mechanism,
        "quantity": table.quantity,
        "axes": list(table.axes),
        "units": [units[a] for a in table.axes],
        "k_act": None if not np.isfinite(table.k_act) else table.k_act,
        "k_act_unit": table.actuator_unit,
        "k_link_unit": "N·m/rad",
        "pose": [float(v) + 0.0 for v in table.pose],
        "rows": [
            {"k_link": k, "diagonal": [float(v) for v in row]}
            for k, row in zip(table.k_links, table.diagonals)
        ],
    }
