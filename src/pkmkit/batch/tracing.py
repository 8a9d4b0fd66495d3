"""Formulas written once in plain Python, turned into straight-line numba source.

The closed-form legs and the per-pose tail of the chain kernel are written as ordinary
Python functions of numbers (:mod:`pkmkit.batch.closed_legs`,
:mod:`pkmkit.batch.lane_tail`). Called on floats they compute; called on the
:class:`Value` placeholders of a :class:`Tape` they record each operation once, as one
assignment, and the tape becomes the body of a loop over poses in lanes
(:func:`lane_loop`). The loop has no call and no branch on the pose (:func:`where` is a
selection), so LLVM turns it into SIMD instructions, and numba compiles it in seconds:
it has nothing to inline.

``scripts/generated_kernels.py`` writes the source to
:mod:`pkmkit.batch.lanes_generated`; a test checks that it is current.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = [
    "Rows",
    "Tape",
    "Value",
    "acos",
    "atan2",
    "cos",
    "fabs",
    "lane_loop",
    "negation",
    "reciprocal",
    "sin",
    "sqrt",
    "where",
]


@dataclass
class Tape:
    """The assignments recorded so far, and the loads hoisted out of the loop."""

    lines: list[str] = field(default_factory=list)
    hoisted: dict[str, str] = field(default_factory=dict)
    count: int = 0

    def emit(self, expression: str) -> Value:
        """A new value, ``expression`` of earlier ones."""
        self.count += 1
        name = f"t{self.count}"
        self.lines.append(f"{name} = {expression}")
        return Value(name)


_ACTIVE: list[Tape] = []


def _text(x: Any) -> str:
    if isinstance(x, Value):
        return x.name
    if isinstance(x, bool):
        return "True" if x else "False"
    if isinstance(x, int):
        return repr(x)
    if math.isinf(x):
        return "math.inf" if x > 0 else "-math.inf"
    if math.isnan(x):
        return "math.nan"
    return repr(float(x))


def _binary(op: str, a: Any, b: Any) -> Value:
    return _ACTIVE[-1].emit(f"{_text(a)} {op} {_text(b)}")


class Value:
    """A number of one lane, recorded on a tape: arithmetic and comparisons emit
    assignments; it has no truth value (use :func:`where`)."""

    __slots__ = ("name",)

    def __init__(self, name: str) -> None:
        self.name = name

    def __add__(self, o: Any) -> Value:
        return _binary("+", self, o)

    def __radd__(self, o: Any) -> Value:
        return _binary("+", o, self)

    def __sub__(self, o: Any) -> Value:
        return _binary("-", self, o)

    def __rsub__(self, o: Any) -> Value:
        return _binary("-", o, self)

    def __mul__(self, o: Any) -> Value:
        return _binary("*", self, o)

    def __rmul__(self, o: Any) -> Value:
        return _binary("*", o, self)

    def __truediv__(self, o: Any) -> Value:
        return _binary("/", self, o)

    def __rtruediv__(self, o: Any) -> Value:
        return _binary("/", o, self)

    def __neg__(self) -> Value:
        return _ACTIVE[-1].emit(f"-{self.name}")

    def __lt__(self, o: Any) -> Value:
        return _binary("<", self, o)

    def __le__(self, o: Any) -> Value:
        return _binary("<=", self, o)

    def __gt__(self, o: Any) -> Value:
        return _binary(">", self, o)

    def __ge__(self, o: Any) -> Value:
        return _binary(">=", self, o)

    def __eq__(self, o: Any) -> Value:  # type: ignore[override]
        return _binary("==", self, o)

    def __ne__(self, o: Any) -> Value:  # type: ignore[override]
        return _binary("!=", self, o)

    def __and__(self, o: Any) -> Value:
        return _binary("&", self, o)

    def __rand__(self, o: Any) -> Value:
        return _binary("&", o, self)

    def __or__(self, o: Any) -> Value:
        return _binary("|", self, o)

    def __ror__(self, o: Any) -> Value:
        return _binary("|", o, self)

    def __bool__(self) -> bool:
        raise TypeError("a traced value has no truth value: use where()")

    __hash__ = None  # type: ignore[assignment]


def _call(function: str, exact: Callable[..., float], *args: Any) -> Any:
    if not any(isinstance(a, Value) for a in args):
        return exact(*args)
    return _ACTIVE[-1].emit(f"{function}({', '.join(_text(a) for a in args)})")


def where(flag: Any, a: Any, b: Any) -> Any:
    """a where ``flag``, else b: a selection of two computed values, not a branch."""
    if not isinstance(flag, Value):
        return a if flag else b
    a, b = (x if isinstance(x, Value) else float(x) for x in (a, b))
    return _ACTIVE[-1].emit(f"select({flag.name}, {_text(a)}, {_text(b)})")


def negation(flag: Any) -> Any:
    """not ``flag`` (a comparison's result), without a branch."""
    if not isinstance(flag, Value):
        return not flag
    return _ACTIVE[-1].emit(f"not {flag.name}")


def _ieee_reciprocal(x: float) -> float:
    if x == 0.0:
        return math.copysign(math.inf, x)
    return 1.0 / x if x == x else math.nan


def reciprocal(x: Any) -> Any:
    """1 / x, inf at 0 as compiled code gives it (Python raises)."""
    return 1.0 / x if isinstance(x, Value) else _ieee_reciprocal(x)


def sqrt(x: Any) -> Any:
    """√x (NaN below 0, as numba's error model gives it)."""
    return _call("math.sqrt", lambda v: math.sqrt(v) if v >= 0 else math.nan, x)


def fabs(x: Any) -> Any:
    """|x|."""
    return _call("math.fabs", math.fabs, x)


def atan2(y: Any, x: Any) -> Any:
    """The angle of (x, y)."""
    return _call("math.atan2", math.atan2, y, x)


def acos(x: Any) -> Any:
    """acos x (NaN outside [-1, 1])."""
    return _call("math.acos", lambda v: math.acos(v) if abs(v) <= 1 else math.nan, x)


def cos(x: Any) -> Any:
    """cos x."""
    return _call("math.cos", math.cos, x)


def sin(x: Any) -> Any:
    """sin x."""
    return _call("math.sin", math.sin, x)


@dataclass(frozen=True)
class Rows:
    """An array argument of a lane loop. ``lanes``: row k of lane j is
    ``array[offset + k * LANES + j]``, read in the loop; otherwise ``array[k]`` is one
    number for every lane, read once before the loop."""

    name: str
    lanes: bool
    offset: str = "0"


def _view(rows: Rows) -> str:
    """The array's name in the loop: a view from its offset (indices from an unknown
    offset could be negative, and numba's wraparound of them keeps LLVM from
    vectorising)."""
    return rows.name if rows.offset == "0" else f"{rows.name}_from_{rows.offset}"


class _Reader:
    def __init__(self, rows: Rows, tape: Tape) -> None:
        self.rows, self.tape = rows, tape
        self.loaded: dict[int, Value] = {}

    def __getitem__(self, k: int) -> Value:
        if k not in self.loaded:
            rows = self.rows
            if rows.lanes:
                self.loaded[k] = self.tape.emit(f"{_view(rows)}[{k} * LANES + lane]")
            else:
                name = f"{rows.name}_{k}"
                self.tape.hoisted[name] = f"{rows.name}[{k}]"
                self.loaded[k] = Value(name)
        return self.loaded[k]


_NAME = re.compile(r"\b[A-Za-z_][A-Za-z_0-9]*\b")


def _live(tape: Tape, results: list[str]) -> tuple[list[str], dict[str, str]]:
    """The tape's assignments and hoisted loads that the results depend on, in order."""
    needed = set(results)
    kept = []
    for line in reversed(tape.lines):
        name, expression = line.split(" = ", 1)
        if name in needed:
            kept.append(line)
            needed.update(_NAME.findall(expression))
    hoisted = {k: v for k, v in tape.hoisted.items() if k in needed}
    return kept[::-1], hoisted


def lane_loop(
    name: str,
    body: Callable[..., dict[tuple[str, int], Any]],
    arguments: Sequence[Rows],
    outputs: Sequence[Rows],
    doc: str,
) -> str:
    """numba source of ``name(<arguments>, <outputs>, n)``: for lane in range(n), the
    formulas of ``body(*readers)`` (one reader per argument, indexed by row), whose
    result maps (output name, row) to the value stored there."""
    tape = Tape()
    _ACTIVE.append(tape)
    try:
        stores = body(*[_Reader(rows, tape) for rows in arguments])
    finally:
        _ACTIVE.pop()
    lines, hoisted = _live(tape, [_text(v) for v in stores.values()])
    where_to = {rows.name: rows for rows in outputs}
    params = [*dict.fromkeys(rows.name for rows in (*arguments, *outputs)), "n"]
    offsets = sorted({r.offset for r in (*arguments, *outputs) if r.offset != "0"})
    head = f"def {name}({', '.join(params + offsets)}):  # noqa: C901 - generated, compiled"
    out = ["@jit", head, f'    """{doc}"""']
    out += [f"    {k} = {v}" for k, v in hoisted.items()]
    for rows in {_view(r): r for r in (*arguments, *outputs) if r.lanes}.values():
        if rows.offset != "0":
            out.append(f"    {_view(rows)} = {rows.name}[{rows.offset}:]")
    out.append("    for lane in range(n):")
    out += [f"        {line}" for line in lines]
    for (array, k), value in stores.items():
        rows = where_to[array]
        out.append(f"        {_view(rows)}[{k} * LANES + lane] = {_text(value)}")
    return "\n".join(out) + "\n"
