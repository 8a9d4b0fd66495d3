"""The one schema engine of pkmkit's files: design files and design-study files.

A schema is a tuple of :class:`Table`, each a tuple of :class:`Key` with its type, unit,
range, default and meaning. :class:`Checker` checks a parsed TOML document against it
(an unknown key is refused with the nearest known one; a missing required key, a value
of the wrong type or out of its range is refused naming the key path and the value),
and :func:`reference_tables` writes the Markdown reference of the format from the same
tables, so that the documentation cannot drift from what the loaders accept.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Any, Literal

from ..errors import InvalidDesign, _InvalidKey
from .validate import NAME_PATTERN, in_range, is_real_number

__all__ = ["Checker", "Key", "Kind", "Table", "reference_tables", "unknown_key"]

Kind = Literal[
    "string",
    "name",
    "number",
    "integer",
    "vector",
    "numbers",
    "integers",
    "strings",
    "per-leg number",
    "per-leg integer",
    "range or value",
    "table",
]
"""The types of a key: ``"vector"`` is 3 numbers; ``"per-leg …"`` a scalar for every leg
or an array of one value per leg; ``"range or value"`` [low, high] or one number;
``"table"`` a table whose keys the user names (checked by its loader)."""

_NUMERIC = ("number", "integer", "vector", "numbers", "per-leg number", "range or value")


@dataclass(frozen=True)
class Key:
    """One key of a table.

    Attributes:
        name: The key (``<…>`` for keys the user names).
        kind: Its type (:data:`Kind`).
        unit: Its unit, or ``""``.
        description: What it means.
        required: Whether it must be given (else ``default`` applies).
        default: The value used when it is absent.
        range: Closed interval of accepted values (numbers and integers), or None for
            any finite value.
        choices: Accepted strings, for string keys and string arrays.
        length: The number of entries of an array, if fixed.
        open_low: The range excludes its low end ("(0 … 180]").
    """

    name: str
    kind: Kind
    unit: str
    description: str
    required: bool = True
    default: Any = None
    range: tuple[float, float] | None = None
    choices: tuple[str, ...] = ()
    length: int | None = None
    open_low: bool = False

    @property
    def span(self) -> str:
        """The accepted range in words: ``0.001 … 50``, ``(0 … 180]``, or ``finite``."""
        if self.range is None:
            return "finite"
        low, high = (str(v) if isinstance(v, int) else f"{v:g}" for v in self.range)
        return f"({low} … {high}]" if self.open_low else f"{low} … {high}"

    def accepts(self, value: float) -> bool:
        """True when the number ``value`` lies in the key's range (finite, at least)."""
        if not in_range(value, self.range):
            return False
        return not (self.open_low and self.range is not None and value == self.range[0])


@dataclass(frozen=True)
class Table:
    """A table of a file (``name`` empty for the top level).

    Attributes:
        name: Its dotted name (``"leg.joints"`` for a table inside ``[[leg]]``).
        description: What it holds.
        keys: Its keys.
        required: Whether the file must have it.
        array: An array of tables (``[[passive_leg.joints]]``).
        open_keys: Names its keys may take (the workspace's task coordinates); every key
            is then optional and absent keys get no default.
        bundled_only: Kept only in the bundled files (their notes).
        free_keys: Its keys are named by the user (a study's parameters); the loader
            checks them, the reference shows the single key that stands for them.
    """

    name: str
    description: str
    keys: tuple[Key, ...]
    required: bool = True
    array: bool = False
    open_keys: tuple[str, ...] = ()
    bundled_only: bool = False
    free_keys: bool = False

    def key(self, name: str) -> Key:
        """The key called ``name``."""
        return next(k for k in self.keys if k.name == name)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else str(key)


def unknown_key(path: str, key: str, known: list[str]) -> str:
    """The message for an unknown key at ``path``, with the nearest known key.

    Args:
        path: The key's dotted path, for the message.
        key: The unknown key.
        known: The keys of its table.
    """
    guess = difflib.get_close_matches(str(key), known, n=1, cutoff=0.6)
    hint = f"did you mean '{guess[0]}'?" if guess else f"known here: {', '.join(sorted(known))}"
    return f"unknown key '{path}' ({hint})"


class Checker:
    """Checks a parsed document against a schema, raising ``error`` with key paths.

    Args:
        source: The file, for messages.
        schema: The tables of the format.
        bundled: Whether the file is one of pkmkit's own (it keeps its notes).
        error: The error class raised (:class:`~pkmkit.errors.InvalidDesign` or
            :class:`~pkmkit.errors.InvalidStudy`).
    """

    def __init__(
        self,
        source: str | None,
        schema: tuple[Table, ...],
        *,
        bundled: bool = False,
        error: type[_InvalidKey] = InvalidDesign,
    ) -> None:
        self.source, self.schema, self.bundled, self.error = source, schema, bundled, error
        self.by_name = {table.name: table for table in schema}

    def fail(self, key: str, value: Any, reason: str) -> _InvalidKey:
        """The error for ``key`` = ``value``, naming the file."""
        return self.error(key, value, reason, self.source)

    def top_level(self, data: Any) -> tuple[list[str], dict[str, Any]]:
        """The schema's top-level table names, and the checked top-level keys of
        ``data``; an unknown key or table is refused."""
        if not isinstance(data, dict):
            raise self.fail("<document>", type(data).__name__, "must be a table of keys")
        tables = [t.name for t in self.schema if t.name and "." not in t.name]
        top = self.by_name[""]
        known = tables + [k.name for k in top.keys]
        for key in data:
            if key not in known:
                raise self.fail(key, data[key], unknown_key(key, key, known))
        return tables, self.table({k: v for k, v in data.items() if k not in tables}, top, "")

    def tables(self, data: dict[str, Any], names: list[str]) -> dict[str, Any]:
        """The checked tables ``names`` of ``data`` that it has (arrays of tables as
        lists); a missing required table is refused, and the bundled-only ones are
        dropped from a user's file.

        Args:
            data: The document.
            names: The top-level tables to check (arrays of tables are checked row by
                row by the caller's format).
        """
        out: dict[str, Any] = {}
        for name in names:
            table = self.by_name[name]
            if name not in data:
                if table.required:
                    raise self.fail(name, None, "missing table")
                continue
            if table.array:
                rows = data[name]
                if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
                    raise self.fail(name, rows, f"must be an array of tables: [[{name}]]")
                out[name] = [self.table(r, table, f"{name}[{i}]") for i, r in enumerate(rows)]
            else:
                out[name] = self.table(data[name], table, name)
            if table.bundled_only and not self.bundled:
                del out[name]  # notes comment on pkmkit's own numbers, not on this file's
        return out

    def table(self, data: Any, table: Table, path: str) -> dict[str, Any]:
        """The keys of ``table`` in ``data`` (defaults filled in), unknown keys refused."""
        if not isinstance(data, dict):
            raise self.fail(path, data, "must be a table")
        if table.free_keys:
            return dict(data)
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
        if not key.accepts(float(value)):
            span = "finite" if key.range is None else f"in {key.span}"
            raise self.fail(where, whole, f"must be {span} {key.unit}".rstrip())
        return float(value)

    def integer(self, value: Any, key: Key, where: str, whole: Any) -> int:
        """``value`` as an integer within the key's range."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(where, whole, "must be an integer")
        if key.range is not None and not key.range[0] <= value <= key.range[1]:
            raise self.fail(where, whole, f"must be in {key.range[0]:g} … {key.range[1]:g}")
        return value

    def value(self, value: Any, key: Key, where: str) -> Any:
        """``value`` checked and converted as the key's kind says."""
        kind = key.kind
        if kind in ("string", "name"):
            return self._string(value, key, where)
        if kind == "table":
            if not isinstance(value, dict):
                raise self.fail(where, value, "must be a table")
            return dict(value)
        scalar = not isinstance(value, list)
        if kind == "integer":
            return self.integer(value, key, where, value)
        if kind == "per-leg integer" and scalar:  # its values are checked by the design
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.fail(where, value, "must be an integer")
            return [value]
        if kind == "number" or (kind in ("per-leg number", "range or value") and scalar):
            real = self.number(value, key, where, value)
            return real if kind != "per-leg number" else [real]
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
        size = {"vector": 3, "range or value": 2}.get(kind, key.length)
        if size is not None and len(numbers) != size:
            raise self.fail(where, value, f"must have {size} entries, has {len(numbers)}")
        if kind == "range or value" and not numbers[0] < numbers[1]:
            raise self.fail(where, value, "need low < high")
        return numbers

    def _string(self, value: Any, key: Key, where: str) -> str:
        if not isinstance(value, str):
            raise self.fail(where, value, "must be a string")
        if key.kind == "name" and not NAME_PATTERN.fullmatch(value):
            raise self.fail(where, value, f"must match {NAME_PATTERN.pattern}")
        if key.choices and value not in key.choices:
            guess = difflib.get_close_matches(value, key.choices, n=1, cutoff=0.6)
            hint = f" (did you mean '{guess[0]}'?)" if guess else ""
            raise self.fail(where, value, f"must be one of {', '.join(key.choices)}{hint}")
        return value


def _default(key: Key) -> str:
    if key.required:
        return "required"
    return "—" if key.default is None else f"`{key.default!r}`".replace("'", '"')


def _range(key: Key) -> str:
    if key.choices:
        return ", ".join(f"`{c}`" for c in key.choices)
    if key.range is None:
        return "finite" if key.kind in _NUMERIC else "—"
    return key.span


def reference_tables(schema: tuple[Table, ...], level: str) -> list[str]:
    """The Markdown reference of every table of ``schema``, one section each.

    Args:
        schema: The tables.
        level: The Markdown heading of each table (``"###"``).
    """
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
