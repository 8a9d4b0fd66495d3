"""TOML text of a design document (tables, arrays of tables, inline arrays, strings,
numbers, booleans), for the design files a study writes. ``tomllib`` reads it back to
the same document."""

from __future__ import annotations

import json
import math

__all__ = ["toml_text"]


def _value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value + 0.0)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a TOML basic string
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"no TOML form for {type(value).__name__}")


def _key(key: str) -> str:
    bare = key.replace("_", "").replace("-", "").isalnum() and key.isascii()
    return key if bare else json.dumps(key)


def _is_tables(value) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def _table(lines: list[str], path: str, table: dict) -> None:
    scalars = {k: v for k, v in table.items() if not isinstance(v, dict) and not _is_tables(v)}
    lines += [f"{_key(k)} = {_value(v)}" for k, v in scalars.items()]
    for key, value in table.items():
        name = f"{path}.{_key(key)}" if path else _key(key)
        if isinstance(value, dict):
            lines += ["", f"[{name}]"]
            _table(lines, name, value)
        elif _is_tables(value):
            for item in value:
                lines += ["", f"[[{name}]]"]
                _table(lines, name, item)


def toml_text(document: dict, header: str = "") -> str:
    """``document`` as TOML, after the comment lines ``header``."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    _table(lines, "", document)
    return "\n".join(lines).lstrip("\n") + "\n"
