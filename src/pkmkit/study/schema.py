"""The schema of a design-study file: every table and key, its type, default and meaning.

One source for the loader (:mod:`pkmkit.study.spec`), which checks a study against it
key by key, and for the reference of the format (:func:`format_study_reference`,
``docs/study-format.md``).
"""

from __future__ import annotations

from ..core.schema import Key, Table, reference_tables
from ..core.validate import STIFFNESS_RANGE

__all__ = ["BETTER", "INDICES", "MAX_STUDY_RESOLUTION", "STUDY_SCHEMA", "format_study_reference"]

MAX_STUDY_RESOLUTION = 201
"""Largest workspace grid of a study, points a side."""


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
    "min_dynamic_stiffness": (
        "N/m",
        "the smallest dynamic stiffness min |1/H_ii| of the tool's receptance in x, y or z at "
        "the reference pose (modal damping of the design's [damping], else 0.02; the whole "
        "structure where the design has beams); needs a [platform_mass], and is computed "
        "only when asked for",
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
    "min_dynamic_stiffness": "higher",
}
"""Which way each index is better (for Pareto fronts)."""

_DEFAULT_OBJECTIVE = "worst_translational_stiffness"

STUDY_SCHEMA: tuple[Table, ...] = (
    Table(
        "",
        "The study's name, its base design and a description.",
        (
            Key("name", "string", "", "Name of the study (a word: letters, digits, _)."),
            Key(
                "design",
                "string",
                "",
                "The base design: a bundled name (rus6) or a design file, relative to the study.",
            ),
            Key("description", "string", "", "Free text.", False, ""),
        ),
    ),
    Table(
        "parameters",
        "The varied keys of the base design, each with `range = [low, high]` or `values = [...]`.",
        (
            Key(
                "<design key>",
                "table",
                "design file's",
                "A dotted key of the base design, with list indices where it has lists (for "
                'example "geometry.base_radius", "legs.link1_length[2]" or '
                '"leg[0].joints[1].location[2]"), whose value there is a number; its range '
                "or values are in the design file's units (m, degrees).",
            ),
        ),
        free_keys=True,
    ),
    Table(
        "sampling",
        "How designs are drawn from the parameters' ranges (scipy.stats.qmc).",
        (
            Key(
                "method",
                "string",
                "",
                "A full grid, a Latin hypercube or a scrambled Sobol sequence.",
                False,
                "grid",
                choices=("grid", "lhs", "sobol"),
            ),
            Key("points", "integer", "", "grid: points along each range.", False, 5, (2, 1000)),
            Key(
                "samples",
                "integer",
                "",
                "lhs and sobol: number of designs (a power of 2 for sobol).",
                False,
                256,
                (1, 10**7),
            ),
            Key(
                "seed", "integer", "", "Seed of the lhs and sobol draws.", False, 0, (0, 2**32 - 1)
            ),
        ),
        required=False,
    ),
    Table(
        "workspace",
        "Replaces the base design's [workspace]: two ranges and fixed values.",
        (
            Key(
                "<task coordinate>",
                "range or value",
                "m, rad",
                "`x = [low, high]` for a range, `z = 0.6` for a fixed value.",
                False,
            ),
        ),
        required=False,
        free_keys=True,
    ),
    Table(
        "evaluation",
        "How each design is evaluated over its workspace.",
        (
            Key(
                "resolution",
                "integer",
                "",
                "Workspace grid points a side.",
                False,
                21,
                (2, MAX_STUDY_RESOLUTION),
            ),
            Key(
                "k_link",
                "number",
                "N·m/rad",
                "Lumped link stiffness; absent: rigid links.",
                False,
                None,
                STIFFNESS_RANGE,
            ),
            Key(
                "wrench",
                "numbers",
                "N, N·m",
                "Cutting load fx fy fz mx my mz at the tool (world axes), for "
                "worst_tool_deflection.",
                False,
                length=6,
            ),
            Key(
                "chunk", "integer", "", "Designs per task sent to a worker.", False, 16, (1, 10**5)
            ),
            Key(
                "indices",
                "strings",
                "",
                "The indices to compute (default: every one the study can: "
                "worst_tool_deflection needs a wrench).",
                False,
                choices=tuple(INDICES),
            ),
        ),
        required=False,
    ),
    Table(
        "constraints",
        "Bounds on indices that a design must meet.",
        (
            Key("index", "string", "", "An index of [evaluation] indices.", choices=tuple(INDICES)),
            Key("min", "number", "index's", "Smallest acceptable value.", False),
            Key("max", "number", "index's", "Largest acceptable value.", False),
        ),
        required=False,
        array=True,
    ),
    Table(
        "optimise",
        "What `pkmkit optimise` searches for, by CMA-ES.",
        (
            Key(
                "objective",
                "string",
                "",
                "The index to optimise.",
                False,
                _DEFAULT_OBJECTIVE,
                choices=tuple(INDICES),
            ),
            Key(
                "goal",
                "string",
                "",
                "Whether to maximise or minimise it.",
                False,
                "maximise",
                choices=("maximise", "minimise"),
            ),
            Key("generations", "integer", "", "CMA-ES generations.", False, 20, (1, 10**4)),
            Key("population", "integer", "", "Designs per generation.", False, 12, (2, 10**4)),
            Key(
                "sigma",
                "number",
                "",
                "Initial step, as a share of each parameter's range.",
                False,
                0.3,
                (1e-6, 1.0),
            ),
            Key("seed", "integer", "", "Seed of CMA-ES.", False, 1, (0, 2**32 - 1)),
        ),
        required=False,
    ),
)
"""The tables of a study file (the top level first), in the schema engine of
:mod:`pkmkit.core.schema`; ``<…>`` keys stand for names the user chooses."""


def format_study_reference() -> str:
    """The Markdown reference of the study format, from :data:`STUDY_SCHEMA`."""
    lines = [
        "# Design-study files",
        "",
        "<!-- Generated from pkmkit.study.schema by scripts/generated_docs.py; do not edit. -->",
        "",
        "A study varies parameters of a base design, evaluates every design over its "
        "workspace and tabulates engineering indices (`pkmkit sweep`), or searches for the "
        "best design (`pkmkit optimise`). This page is generated from the schema, in the "
        "same engine as the design format; the loader rejects any other key, with the "
        "nearest known one.",
        "",
        *reference_tables(STUDY_SCHEMA, "##"),
        "## Indices",
        "",
        "| index | unit | meaning |",
        "|---|---|---|",
    ]
    lines += [f"| `{name}` | {unit} | {doc} |" for name, (unit, doc) in INDICES.items()]
    return "\n".join(lines) + "\n"
