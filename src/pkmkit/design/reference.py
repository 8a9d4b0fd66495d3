"""The design-format reference (``docs/design-format.md``), generated from the schema."""

from __future__ import annotations

from .schema import CHAIN_SCHEMA, SCHEMA, Key, Table

__all__ = ["format_reference"]

_NUMERIC = ("number", "vector", "numbers", "per-leg number", "range or value")


def _default(key: Key) -> str:
    if key.required:
        return "required"
    return "—" if key.default is None else f"`{key.default!r}`".replace("'", '"')


def _range(key: Key) -> str:
    if key.choices:
        return ", ".join(f"`{c}`" for c in key.choices)
    if key.range is None:
        return "finite" if key.kind in _NUMERIC else "—"
    low, high = key.range
    return f"{low:g} … {high:g}"


def _tables(schema: tuple[Table, ...], level: str) -> list[str]:
    lines = []
    for table in schema:
        if not table.name:
            title = "Top level"
        else:
            title = f"[[{table.name}]]" if table.array else f"[{table.name}]"
        needed = "Required." if table.required else "Optional."
        lines += [f"{level} {title}", "", f"{table.description} {needed}", ""]
        lines += ["| key | type | unit | range | default | meaning |", "|---|---|---|---|---|---|"]
        for key in table.keys:
            cells = (f"`{key.name}`", key.kind, key.unit or "—", _range(key), _default(key))
            lines.append("| " + " | ".join((*cells, key.description)) + " |")
        lines.append("")
    return lines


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
        *_tables(SCHEMA, "###"),
        "## Chain designs",
        "",
        "Each `[[leg]]` is a serial chain from the base to the platform: with every joint",
        "value at 0 its end frame is the platform frame at the reference pose. Every leg has",
        "six independent non-virtual joints, except at most one constraining leg with as many",
        "as the task coordinates (its free and virtual joints together six, no actuator).",
        "",
        *_tables(CHAIN_SCHEMA, "###"),
    ]
    return "\n".join(lines)
