"""Checks of a parsed design document against a schema table (pkmkit.design.schema)."""

from __future__ import annotations

import difflib
from typing import Any

from ..core.validate import NAME_PATTERN, in_range, is_real_number
from ..errors import InvalidDesign
from .schema import SCHEMA, Key, Table

__all__ = ["Checker", "unknown_key"]


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def unknown_key(path: str, key: str, known: list[str]) -> str:
    """The message for an unknown key at ``path``, with the nearest known key."""
    guess = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    hint = f"did you mean '{guess[0]}'?" if guess else f"known here: {', '.join(sorted(known))}"
    return f"unknown key '{path}' ({hint})"


class Checker:
    """Checks a parsed document against the schema, raising InvalidDesign with key paths."""

    def __init__(
        self, source: str | None, bundled: bool, schema: tuple[Table, ...] = SCHEMA
    ) -> None:
        self.source, self.bundled, self.schema = source, bundled, schema

    def fail(self, key: str, value: Any, reason: str) -> InvalidDesign:
        """The error for ``key`` = ``value``, naming the file."""
        return InvalidDesign(key, value, reason, self.source)

    def top_level(self, data: dict) -> tuple[list[str], dict[str, Any]]:
        """The schema's table names, and the checked top-level keys of ``data``; an
        unknown key or table is refused."""
        tables = [t.name for t in self.schema if t.name and "." not in t.name]
        top = next(t for t in self.schema if not t.name)
        known = tables + [k.name for k in top.keys]
        for key in data:
            if key not in known:
                raise self.fail(key, data[key], unknown_key(key, key, known))
        return tables, self.table({k: v for k, v in data.items() if k not in tables}, top, "")

    def table(self, data: dict, table: Table, path: str) -> dict[str, Any]:
        """The keys of ``table`` in ``data`` (defaults filled in), unknown keys refused."""
        if not isinstance(data, dict):
            raise self.fail(path, data, "must be a table")
        known = [k.name for k in table.keys]
        known += [
            t.name.split(".")[-1]
            for t in self.schema
            if table.name and t.name.startswith(f"{table.name}.")
        ]
        for key in data:
            if key not in known:
                raise self.fail(
                    _join(path, key), data[key], unknown_key(_join(path, key), key, known)
                )
        out = {}
        for key in table.keys:
            where = _join(path, key.name)
            if key.name not in data:
                if key.required:
                    raise self.fail(where, None, "missing key")
                if not table.open_keys:
                    out[key.name] = key.default
                continue
            out[key.name] = self.value(data[key.name], key, where)
        return out

    def number(self, value: Any, key: Key, where: str, whole: Any) -> float:
        """``value`` as a finite number within the key's range."""
        if not is_real_number(value):
            raise self.fail(where, whole, f"must be a number, not {type(value).__name__}")
        if not in_range(float(value), key.range):
            span = "finite" if key.range is None else f"in {key.range[0]:g} … {key.range[1]:g}"
            raise self.fail(where, whole, f"must be {span} {key.unit}".rstrip())
        return float(value)

    def value(self, value: Any, key: Key, where: str) -> Any:
        """``value`` checked and converted as the key's kind says."""
        kind = key.kind
        if kind in ("string", "name"):
            if not isinstance(value, str):
                raise self.fail(where, value, "must be a string")
            if kind == "name" and not NAME_PATTERN.fullmatch(value):
                raise self.fail(where, value, f"must match {NAME_PATTERN.pattern}")
            if key.choices and value not in key.choices:
                raise self.fail(where, value, f"must be one of {', '.join(key.choices)}")
            return value
        scalar = not isinstance(value, list)
        if kind == "integer" or (kind == "per-leg integer" and scalar):
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.fail(where, value, "must be an integer")
            return value if kind == "integer" else [value]
        if kind == "number" or (kind in ("per-leg number", "range or value") and scalar):
            number = self.number(value, key, where, value)
            return number if kind != "per-leg number" else [number]
        if not isinstance(value, list) or not value:
            raise self.fail(where, value, "must be a non-empty array")
        if kind == "strings":
            if not all(isinstance(v, str) for v in value):
                raise self.fail(where, value, "must be an array of strings")
            if len(set(value)) != len(value) or not set(value) <= set(key.choices or value):
                raise self.fail(
                    where, value, f"must be distinct names from {', '.join(key.choices)}"
                )
            return list(value)
        if kind in ("integers", "per-leg integer"):
            if not all(isinstance(v, int) and not isinstance(v, bool) for v in value):
                raise self.fail(where, value, "must be an array of integers")
            return list(value)
        numbers = [self.number(v, key, where, value) for v in value]
        size = {"vector": 3, "range or value": 2}.get(kind)
        if size is not None and len(numbers) != size:
            raise self.fail(where, value, f"must have {size} entries, has {len(numbers)}")
        if kind == "range or value" and not numbers[0] < numbers[1]:
            raise self.fail(where, value, "need low < high")
        return numbers
