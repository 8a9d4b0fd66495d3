"""The schema of a design-study file: every table and key, its type, default and meaning.

One source for the loader (:mod:`pkmkit.study.spec`), which checks a study against it
key by key, and for the reference of the format (:func:`format_study_reference`,
``docs/study-format.md``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["BETTER", "INDICES", "STUDY_TABLES", "StudyKey", "format_study_reference"]


@dataclass(frozen=True)
class StudyKey:
    """One key of a study table: its TOML type, whether it is required, its default,
    the options it may take, and what it means (with its unit)."""

    kind: str
    doc: str
    required: bool = False
    default: Any = None
    options: tuple[str, ...] = ()


INDICES = {
    "worst_translational_stiffness": (
        "N/m",
        "the weakest translational stiffness over the workspace: the smallest, over the "
        "evaluated points, of 1/λ_max of the translational block of the compliance at the platform centre",
    ),
    "worst_rotational_stiffness": (
        "N·m/rad",
        "the weakest rotational stiffness over the workspace (1/λ_max of the rotational block)",
    ),
    "worst_tool_deflection": (
        "µm",
        "the largest displacement of the tool under [evaluation] wrench over the workspace "
        "(linear model); needs a wrench",
    ),
    "workspace_share": (
        "1",
        "the share of the workspace grid that is reachable and not near a singularity "
        "(condition number at most 1000), over which the other indices are taken (0 … 1)",
    ),
    "worst_condition": (
        "1",
        "the largest condition number of the dimensionless Jacobian over the evaluated points",
    ),
}
"""Index name → (unit, meaning). A design is evaluated on every point of its workspace
grid; an index is NaN when no point could be evaluated."""

BETTER = {
    "worst_translational_stiffness": "higher",
    "worst_rotational_stiffness": "higher",
    "worst_tool_deflection": "lower",
    "workspace_share": "higher",
    "worst_condition": "lower",
}
"""Which way each index is better (for Pareto fronts)."""

STUDY_TABLES: dict[str, dict[str, StudyKey]] = {
    "": {
        "name": StudyKey("string", "name of the study (a word)", required=True),
        "design": StudyKey(
            "string",
            "the base design: a bundled name (rus6) or a design file, relative to the study",
            required=True,
        ),
        "description": StudyKey("string", "free text", default=""),
    },
    "parameters": {
        "<design key>": StudyKey(
            "table",
            "a dotted key of the base design, with list indices where it has lists (for "
            'example "geometry.base_radius", "legs.link1_length[2]" or '
            '"leg[0].joints[1].location[2]"), in the design file\'s units (m, degrees), '
            "whose value there is a number; with `range = [low, high]` or `values = [...]`",
            required=True,
        ),
    },
    "sampling": {
        "method": StudyKey(
            "string",
            "how designs are drawn: a full grid, a Latin hypercube or a scrambled Sobol "
            "sequence (scipy.stats.qmc)",
            default="grid",
            options=("grid", "lhs", "sobol"),
        ),
        "points": StudyKey("integer", "grid: points along each range (2 …)", default=5),
        "samples": StudyKey(
            "integer", "lhs and sobol: number of designs (a power of 2 for sobol)", default=256
        ),
        "seed": StudyKey("integer", "seed of the lhs and sobol draws", default=0),
    },
    "workspace": {
        "<task coordinate>": StudyKey(
            "array or float",
            "replaces the base design's [workspace]: `x = [low, high]` ranges (two of them) "
            "and fixed values, in the design file's units",
        ),
    },
    "evaluation": {
        "resolution": StudyKey("integer", "workspace grid points a side (2 … 201)", default=21),
        "k_link": StudyKey("float", "lumped link stiffness (N·m/rad); absent: rigid links"),
        "wrench": StudyKey(
            "array",
            "cutting load fx fy fz mx my mz at the tool (N, N·m, world axes), for "
            "worst_tool_deflection",
        ),
        "chunk": StudyKey("integer", "designs per task sent to a worker", default=16),
        "indices": StudyKey(
            "array",
            "the indices to compute (default: every one the study can: "
            "worst_tool_deflection needs a wrench)",
            options=tuple(INDICES),
        ),
    },
    "constraints": {
        "index": StudyKey(
            "string", "an index of [evaluation] indices", required=True, options=tuple(INDICES)
        ),
        "min": StudyKey("float", "smallest acceptable value, in the index's unit"),
        "max": StudyKey("float", "largest acceptable value, in the index's unit"),
    },
    "optimise": {
        "objective": StudyKey(
            "string", "the index to optimise", default="worst_translational_stiffness"
        ),
        "goal": StudyKey(
            "string",
            "whether to maximise or minimise it",
            default="maximise",
            options=("maximise", "minimise"),
        ),
        "generations": StudyKey("integer", "CMA-ES generations", default=20),
        "population": StudyKey("integer", "designs per generation", default=12),
        "sigma": StudyKey(
            "float", "initial step, as a share of each parameter's range (0 … 1)", default=0.3
        ),
        "seed": StudyKey("integer", "seed of CMA-ES", default=1),
    },
}
"""Table name ("" for the top level) → key → its schema. ``[[constraints]]`` is an array
of tables; ``<…>`` keys stand for names the user chooses."""


def format_study_reference() -> str:
    """The Markdown reference of the study format, from :data:`STUDY_TABLES`."""
    lines = [
        "# Design-study files",
        "",
        "A study varies parameters of a base design, evaluates every design over its "
        "workspace and tabulates engineering indices (`pkmkit sweep`), or searches for the "
        "best design (`pkmkit optimise`). This page is generated from the schema "
        "(`pkmkit.study.schema`); the loader rejects any other key.",
    ]
    for table, keys in STUDY_TABLES.items():
        heading = (
            "top level" if not table else f"[[{table}]]" if table == "constraints" else f"[{table}]"
        )
        lines += [
            "",
            f"## {heading}",
            "",
            "| key | type | default | meaning |",
            "|---|---|---|---|",
        ]
        for name, key in keys.items():
            shown = f'"{key.default}"' if isinstance(key.default, str) else key.default
            default = "required" if key.required else "" if key.default is None else f"`{shown}`"
            options = f" One of: {', '.join(f'`{o}`' for o in key.options)}." if key.options else ""
            lines.append(f"| `{name}` | {key.kind} | {default} | {key.doc}.{options} |")
    lines += ["", "## Indices", "", "| index | unit | meaning |", "|---|---|---|"]
    lines += [f"| `{name}` | {unit} | {doc} |" for name, (unit, doc) in INDICES.items()]
    return "\n".join(lines) + "\n"
