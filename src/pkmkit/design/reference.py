"""The design-format reference (``docs/design-format.md``), generated from the schema."""

from __future__ import annotations

from ..core.schema import reference_tables
from .architectures import ARCHITECTURE_KINDS, ARCHITECTURE_SCHEMAS
from .schema import CHAIN_SCHEMA, SCHEMA

__all__ = ["format_reference"]


def format_reference() -> str:
    """The design-format reference in Markdown (``docs/design-format.md``)."""
    lines = [
        "# The design file format",
        "",
        "<!-- Generated from pkmkit.design.schema by scripts/generated_docs.py; do not edit. -->",
        "",
        "A design is a TOML file, in one of two forms: the R-U-S family of the chapter",
        "(`[geometry]`, `[layout]`, `[legs]`, an optional `[passive_leg]`), or legs as joint",
        "chains (`[[leg]]`). Every table and key is listed here; any other key or table is an",
        "error (with a suggestion when it looks like a misspelling). Lengths are in m, angles",
        "in degrees (except the workspace, in SI), stiffness in N·m/rad (N/m for slides).",
        "",
        "## R-U-S designs",
        "",
        *reference_tables(SCHEMA, "###"),
        "## Chain designs",
        "",
        "Each `[[leg]]` is a serial chain from the base to the platform: with every joint",
        "value at 0 its end frame is the platform frame at the reference pose. Every leg has",
        "six independent non-virtual joints, except at most one constraining leg with as many",
        "as the task coordinates (its free and virtual joints together six, no actuator).",
        "The actuated legs' free wrenches and the constraining leg's constraint wrenches",
        "must span all six directions at the reference pose: a design whose platform moves",
        "with every actuator held (a mechanism) is refused, with that motion named.",
        "",
        *reference_tables(CHAIN_SCHEMA, "###"),
        "## Architectures",
        "",
        "A design may give its machine by its architecture, in an `[architecture]` table,",
        "instead of its legs: pkmkit expands it into `[[leg]]` chains, which every route,",
        "command and output then uses, and a study may vary its keys",
        "(`architecture.home_height`). Such a file holds only the tables below and the",
        "name, description, `[stiffness]`, `[workspace]`, `[tool]`, `[platform_mass]` and `[damping]` of",
        "a chain design: the architecture sets the legs, the task coordinates and the",
        "reference pose (`home_height` above the base frame). Each kind has its own keys;",
        "`stroke` is checked at the home pose.",
        "",
        *[
            line
            for kind in ARCHITECTURE_KINDS
            for line in [
                f'### kind = "{kind}"',
                "",
                *reference_tables(ARCHITECTURE_SCHEMAS[kind][1:2], "####"),
            ]
        ],
        *reference_tables(ARCHITECTURE_SCHEMAS[ARCHITECTURE_KINDS[0]][2:5], "###"),
    ]
    return "\n".join(lines)
