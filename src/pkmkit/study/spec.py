"""A design study as a validated, frozen description, loaded from TOML.

:func:`load_study` checks every key against :mod:`pkmkit.study.schema` and builds the
base design with every parameter at the middle of its range, so that a parameter that is
not a key of the design, or a workspace the design does not have, is refused before any
work. :meth:`Study.design_for` gives the design of one row of parameter values.
"""

from __future__ import annotations

import copy
import math
import numbers
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from ..design.loader import design_from_dict, load_design, models_dir
from ..errors import InvalidStudy, PkmError
from .schema import INDICES, STUDY_TABLES

__all__ = ["Constraint", "Optimisation", "Parameter", "Study", "load_study"]

MAX_STUDY_BYTES = 1 << 20
MAX_RESOLUTION = 201


@dataclass(frozen=True)
class Parameter:
    """A varied key of the base design: ``key`` (dotted, in the design file's units)
    over ``(low, high)``, or one of ``values``."""

    key: str
    low: float | None = None
    high: float | None = None
    values: tuple[float, ...] = ()

    @property
    def middle(self) -> float:
        """The middle of the range, or the first of the values."""
        return 0.5 * (self.low + self.high) if self.values == () else self.values[0]


@dataclass(frozen=True)
class Constraint:
    """``min <= index <= max`` (either bound may be None)."""

    index: str
    min: float | None = None
    max: float | None = None

    def violation(self, value: float) -> float:
        """How far ``value`` is outside the bounds (0 inside; inf for NaN)."""
        if not math.isfinite(value):
            return math.inf
        low = 0.0 if self.min is None else max(self.min - value, 0.0)
        return low + (0.0 if self.max is None else max(value - self.max, 0.0))


@dataclass(frozen=True)
class Optimisation:
    """What ``pkmkit optimise`` searches: ``goal`` of ``objective`` by CMA-ES."""

    objective: str = "worst_translational_stiffness"
    goal: str = "maximise"
    generations: int = 20
    population: int = 12
    sigma: float = 0.3
    seed: int = 1


@dataclass(frozen=True, eq=False)
class Study:
    """A validated design study (see ``docs/study-format.md``).

    Attributes:
        name: The study's name.
        design: The base design as given (name or path).
        document: The base design's TOML document, with the study's workspace.
        parameters: The varied keys.
        sampling: ``"grid"``, ``"lhs"`` or ``"sobol"``.
        points, samples, seed: Of the sampling.
        resolution: Workspace grid points a side.
        k_link: Link stiffness (N·m/rad) or None (rigid).
        wrench: Cutting load at the tool (N, N·m) or None.
        chunk: Designs per task.
        indices: The indices computed.
        constraints: Bounds on indices.
        optimise: The optimiser's settings.
        source: The study file.
    """

    name: str
    design: str
    document: dict
    parameters: tuple[Parameter, ...]
    sampling: str = "grid"
    points: int = 5
    samples: int = 256
    seed: int = 0
    resolution: int = 21
    k_link: float | None = None
    wrench: tuple[float, ...] | None = None
    chunk: int = 16
    indices: tuple[str, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    optimise: Optimisation = field(default_factory=Optimisation)
    description: str = ""
    source: str | None = None

    def design_for(self, values):
        """The design with the parameters set to ``values`` (design-file units).

        Raises:
            InvalidDesign: when the values make an invalid design.
        """
        return design_from_dict(self.document_for(values), source=self.source)

    def document_for(self, values) -> dict:
        """The base design's document with the parameters set to ``values``."""
        document = copy.deepcopy(self.document)
        for parameter, value in zip(self.parameters, values, strict=True):
            _set(document, parameter.key, float(value))
        return document

    @property
    def base_values(self) -> tuple[float, ...]:
        """The base design's own values of the parameters."""
        return tuple(float(_get(self.document, p.key)) for p in self.parameters)


_STEP = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _steps(key: str) -> list[str | int]:
    """A dotted key with list indices (``"leg[2].joints[0].location[2]"``) as the table
    names and indices that lead to its value."""
    steps, end = [], 0
    for match in _STEP.finditer(key):
        if match.start() != end and key[end : match.start()] != ".":
            raise KeyError(key)
        name, index = match.groups()
        steps.append(name if name is not None else int(index))
        end = match.end()
    if end != len(key) or not steps or not isinstance(steps[0], str):
        raise KeyError(key)
    return steps


def _get(document: dict, key: str):
    """The value at ``key`` (see :func:`_steps`); KeyError, IndexError or TypeError if
    the document has none."""
    node = document
    for step in _steps(key):
        node = node[step]
    return node


def _set(document: dict, key: str, value: float) -> None:
    """Set the value at ``key``, which :func:`_get` found in the base document."""
    *path, last = _steps(key)
    node = document
    for step in path:
        node = node[step]
    node[last] = value


class _Checker:
    def __init__(self, source: str | None) -> None:
        self.source = source

    def fail(self, key: str, value: Any, reason: str) -> InvalidStudy:
        return InvalidStudy(key, value, reason, self.source)

    def keys(self, table: dict, name: str) -> dict:
        if not isinstance(table, dict):
            raise self.fail(name or "<document>", table, "must be a table")
        allowed = STUDY_TABLES[name]
        for key in table:
            if key not in allowed:
                close = [k for k in allowed if k[:3] == str(key)[:3]]
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                known = ", ".join(allowed)
                raise self.fail(
                    _dotted(name, key), table[key], f"unknown key{hint}; known: {known}"
                )
        for key, schema in allowed.items():
            if schema.required and key not in table:
                raise self.fail(_dotted(name, key), None, "missing")
        return {k: table.get(k, schema.default) for k, schema in allowed.items()}

    def number(self, key: str, value: Any, positive: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise self.fail(key, value, "must be a number")
        value = float(value)
        if not math.isfinite(value) or (positive and value <= 0):
            raise self.fail(key, value, "must be finite" + (" and positive" if positive else ""))
        return value

    def integer(self, key: str, value: Any, low: int, high: int) -> int:
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise self.fail(key, value, "must be an integer")
        if not low <= value <= high:
            raise self.fail(key, value, f"must be in {low} … {high}")
        return int(value)

    def option(self, key: str, value: Any, options: tuple[str, ...]) -> str:
        if value not in options:
            raise self.fail(key, value, f"must be one of {', '.join(options)}")
        return value


def _dotted(table: str, key: str) -> str:
    return f"{table}.{key}" if table else str(key)


def _base_document(check: _Checker, design: str, folder: Path) -> dict:
    """The TOML document of the base design (bundled name, or a file beside the study)."""
    bundled = models_dir() / f"{design}.toml"
    path = bundled if bundled.is_file() else folder / design
    if not path.is_file():
        raise check.fail("design", design, "neither a bundled design nor a file beside the study")
    try:
        document = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as err:
        raise check.fail("design", str(path), f"cannot read the design: {err}") from err
    document.pop("notes", None)  # they comment on the bundled numbers, not on variants
    load_design(path)  # the base design itself is valid, or its own error says why
    return document


def _parameters(check: _Checker, table: Any, document: dict) -> tuple[Parameter, ...]:
    if not isinstance(table, dict) or not table:
        raise check.fail("parameters", table, "need at least one parameter")
    found = []
    for key, spec in table.items():
        where = f"parameters.{key}"
        if not isinstance(spec, dict) or set(spec) - {"range", "values"} or len(spec) != 1:
            raise check.fail(
                where, spec, "need exactly one of range = [low, high] or values = [...]"
            )
        try:
            current = _get(document, key)
        except (KeyError, IndexError, TypeError) as err:
            raise check.fail(where, None, "not a key of the base design") from err
        if isinstance(current, bool) or not isinstance(current, numbers.Real):
            raise check.fail(where, current, "the design's value is not a single number")
        if "range" in spec:
            pair = spec["range"]
            if not isinstance(pair, list) or len(pair) != 2:
                raise check.fail(f"{where}.range", pair, "need [low, high]")
            low, high = (check.number(f"{where}.range", v) for v in pair)
            if not low < high:
                raise check.fail(f"{where}.range", pair, "need low < high")
            found.append(Parameter(key, low, high))
        else:
            values = spec["values"]
            if not isinstance(values, list) or not values:
                raise check.fail(f"{where}.values", values, "need a non-empty list of numbers")
            found.append(
                Parameter(key, values=tuple(check.number(f"{where}.values", v) for v in values))
            )
    return tuple(found)


def study_from_dict(data: dict, source: str | None = None, folder: Path | None = None) -> Study:
    """Build a validated study from a parsed TOML document."""
    check = _Checker(source)
    top = check.keys({k: v for k, v in data.items() if not isinstance(v, (dict, list))}, "")
    tables = {k for k, v in data.items() if isinstance(v, (dict, list))}
    unknown = tables - set(STUDY_TABLES)
    if unknown:
        name = sorted(unknown)[0]
        raise check.fail(
            name, None, f"unknown table; known: {', '.join(t for t in STUDY_TABLES if t)}"
        )
    name = top["name"]
    if not isinstance(name, str) or not name.isidentifier():
        raise check.fail("name", name, "must be a word (letters, digits, _)")
    document = _base_document(check, str(top["design"]), folder or Path.cwd())
    workspace = data.get("workspace")
    if workspace is not None:
        if not isinstance(workspace, dict):
            raise check.fail("workspace", workspace, "must be a table")
        document["workspace"] = dict(workspace)
    parameters = _parameters(check, data.get("parameters"), document)
    sampling = check.keys(data.get("sampling", {}), "sampling")
    evaluation = check.keys(data.get("evaluation", {}), "evaluation")
    optimise = check.keys(data.get("optimise", {}), "optimise")
    method = check.option(
        "sampling.method", sampling["method"], STUDY_TABLES["sampling"]["method"].options
    )
    points = check.integer("sampling.points", sampling["points"], 2, 1000)
    samples = check.integer("sampling.samples", sampling["samples"], 1, 10**7)
    if method == "sobol" and samples & (samples - 1):
        raise check.fail("sampling.samples", samples, "sobol needs a power of 2 (its balance)")
    seed = check.integer("sampling.seed", sampling["seed"], 0, 2**32 - 1)
    k_link = evaluation["k_link"]
    if k_link is not None:
        k_link = check.number("evaluation.k_link", k_link, positive=True)
    wrench = evaluation["wrench"]
    if wrench is not None:
        if not isinstance(wrench, list) or len(wrench) != 6:
            raise check.fail("evaluation.wrench", wrench, "need fx fy fz mx my mz")
        wrench = tuple(check.number("evaluation.wrench", v) for v in wrench)
    possible = tuple(i for i in INDICES if wrench is not None or i != "worst_tool_deflection")
    indices = evaluation["indices"]
    if indices is None:
        indices = possible
    elif not isinstance(indices, list) or not indices:
        raise check.fail("evaluation.indices", indices, "need a list of index names")
    for index in indices:
        check.option("evaluation.indices", index, possible)
    constraints = []
    rows = data.get("constraints", [])
    if not isinstance(rows, list):
        raise check.fail("constraints", rows, "must be an array of tables: [[constraints]]")
    for k, row in enumerate(rows):
        row = check.keys(row, "constraints")
        check.option(f"constraints[{k}].index", row["index"], tuple(indices))
        bounds = [
            None if row[b] is None else check.number(f"constraints[{k}].{b}", row[b])
            for b in ("min", "max")
        ]
        if bounds == [None, None]:
            raise check.fail(f"constraints[{k}]", row, "need min or max")
        constraints.append(Constraint(row["index"], *bounds))
    objective = check.option("optimise.objective", optimise["objective"], tuple(indices))
    goal = check.option("optimise.goal", optimise["goal"], ("maximise", "minimise"))
    sigma = check.number("optimise.sigma", optimise["sigma"], positive=True)
    if sigma > 1:
        raise check.fail("optimise.sigma", sigma, "a share of the range: at most 1")
    study = Study(
        name=name,
        design=str(top["design"]),
        document=document,
        parameters=parameters,
        sampling=method,
        points=points,
        samples=samples,
        seed=seed,
        resolution=check.integer(
            "evaluation.resolution", evaluation["resolution"], 2, MAX_RESOLUTION
        ),
        k_link=k_link,
        wrench=wrench,
        chunk=check.integer("evaluation.chunk", evaluation["chunk"], 1, 10**5),
        indices=tuple(indices),
        constraints=tuple(constraints),
        optimise=Optimisation(
            objective,
            goal,
            check.integer("optimise.generations", optimise["generations"], 1, 10**4),
            check.integer("optimise.population", optimise["population"], 2, 10**4),
            sigma,
            check.integer("optimise.seed", optimise["seed"], 0, 2**32 - 1),
        ),
        description=str(top["description"]),
        source=source,
    )
    try:  # the middle design: a parameter or a workspace the design refuses fails here
        from ..analysis.workspace import workspace_grid

        workspace_grid(study.design_for([p.middle for p in parameters]), study.resolution)
    except PkmError as err:
        raise check.fail("design", study.design, f"the middle design is refused: {err}") from err
    return study


def load_study(path: str | os.PathLike) -> Study:
    """Load and validate a study file.

    Raises:
        InvalidStudy: naming the key and the value at fault.
    """
    path = Path(path)
    check = _Checker(str(path))
    try:
        if path.stat().st_size > MAX_STUDY_BYTES:
            raise check.fail("<file>", str(path), f"larger than {MAX_STUDY_BYTES} bytes")
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as err:
        raise check.fail("<file>", str(path), f"cannot read: {err}") from err
    except tomllib.TOMLDecodeError as err:
        raise check.fail("<file>", str(path), f"not valid TOML: {err}") from err
    return study_from_dict(data, str(path), path.parent)
