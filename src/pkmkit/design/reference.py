"""The design-format reference (``docs/design-format.md``), generated from the schema."""

from __future__ import annotations

from .schema import SCHEMA, Key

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


def format_reference() -> str:
    """The design-format reference in Markdown (``docs/design-format.md``)."""
    lines = [
        "# The design file format",
        "",
        "<!-- Generated from pkmkit.design.schema by scripts/design_format.py; do not edit. -->",
        "",
        "A design is a TOML file. Every table and key is listed here; any other key or table",
        "is an error (with a suggestion when it looks like a misspelling). Lengths are in m,",
        "angles in degrees (except the workspace, in SI), stiffness in N·m/rad.",
        "",
    ]
    for table in SCHEMA:
        title = (
            "Top level"
            if not table.name
            else f"[[{table.name}]]"
            if table.array
            else f"[{table.name}]"
        )
        needed = "Required." if table.required else "Optional."
        lines += [f"## {title}", "", f"{table.description} {needed}", ""]
        lines += ["| key | type | unit | range | default | meaning |", "|---|---|---|---|---|---|"]
        for key in table.keys:
            cells = (f"`{key.name}`", key.kind, key.unit or "—", _range(key), _default(key))
            lines.append("| " + " | ".join((*cells, key.description)) + " |")
        lines.append("")
    return "\n".join(lines)
