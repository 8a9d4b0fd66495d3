"""The design-format reference (``docs/design-format.md``), generated from the schema."""

from __future__ import annotations

from ..core.schema import reference_tables
from .architectures import ARCHITECTURE_SCHEMA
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
        "",
        *reference_tables(CHAIN_SCHEMA, "###"),
        "## Architectures",
        "",
        "A design may give its machine by its architecture, in an `[architecture]` table,",
        "instead of its legs: pkmkit expands it into `[[leg]]` chains, which every route,",
        "command and output then uses, and a study may vary its keys",
        "(`architecture.home_height`). Such a file holds only the tables below (the",
        "architecture sets the task coordinates, x y z roll pitch yaw, and the reference",
        "pose, `home_height` above the base frame). The one kind so far, `hexapod`, is a",
        "6-U-P-S platform in the paired layout: base U centres in pairs centred at 0°, 120°,",
        "240°, platform S centres in pairs centred at 60°, 180°, 300°, each leg from a base",
        "joint to the nearest platform joint. Its `stroke` is checked at the home pose.",
        "",
        *reference_tables(
            tuple(t for t in ARCHITECTURE_SCHEMA if t.name.startswith("architecture")), "###"
        ),
    ]
    return "\n".join(lines)
