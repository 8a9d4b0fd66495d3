"""A design study as a validated, frozen description, loaded from TOML.

:func:`load_study` checks every key against :mod:`pkmkit.study.schema` and builds the
base design with every parameter at the middle of its range, so that a parameter that is
not a key of the design, or a workspace the design does not have, is refused before any
work. :meth:`Study.design_for` gives the design of one row of parameter values.
"""

from __future__ import annotations

import copy
import itertools
import math
import numbers
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.workspace import workspace_grid

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from ..core.schema import Checker
from ..core.validate import real_array
from ..design.loader import design_from_dict, load_design, models_dir
from ..errors import InvalidDesign, InvalidParameter, InvalidStudy, PkmError, shown
from .schema import INDICES, STUDY_SCHEMA

__all__ = ["Constraint", "Optimisation", "Parameter", "Study", "load_study"]

MAX_STUDY_BYTES = 1 << 20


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
        """The base design's document with the parameters set to ``values``.

        Raises:
            InvalidParameter: unless ``values`` are one finite number per parameter.
        """
        given = real_array("values", values, "design-file units").ravel()
        if len(given) != len(self.parameters) or not np.all(np.isfinite(given)):
            names = ", ".join(p.key for p in self.parameters)
            raise InvalidParameter(
                "values", list(values) if not isinstance(values, str) else values,
                f"need {len(self.parameters)} finite numbers, one per parameter ({names})",
            )  # fmt: skip
        values = given.tolist()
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


def _base_document(check: Checker, design: str, folder: Path) -> dict:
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


def _parameters(check: Checker, table: Any, document: dict) -> tuple[Parameter, ...]:
    if not isinstance(table, dict) or not table:
        raise check.fail("parameters", table, "need at least one parameter")
    found = []
    chain = "leg" in document or "architecture" in document
    for key, spec in table.items():
        where = f"parameters.{key}"
        if chain and str(key).split(".")[0].split("[")[0] == "reference_pose":
            hint = (
                "architecture.home_height, architecture.platform_radius, architecture.base_radius"
                if "architecture" in document
                else "the legs' joint locations, or give the design an [architecture]"
            )
            raise check.fail(
                where,
                None,
                "moves the platform frame, not the machine: a chain design's geometry is in "
                f"its legs; vary {hint}",
            )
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
            low, high = (_number(check, f"{where}.range", v) for v in pair)
            if not low < high:
                raise check.fail(f"{where}.range", pair, "need low < high")
            found.append(Parameter(key, low, high))
        else:
            values = spec["values"]
            if not isinstance(values, list) or not values:
                raise check.fail(f"{where}.values", values, "need a non-empty list of numbers")
            found.append(
                Parameter(key, values=tuple(_number(check, f"{where}.values", v) for v in values))
            )
    return tuple(found)


def _number(check: Checker, key: str, value: Any) -> float:
    """A finite number of a parameter's range or values."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise check.fail(key, value, "must be a number")
    if not math.isfinite(value):
        raise check.fail(key, value, "must be finite")
    return float(value)


MAX_DESIGNS = 10**6
"""Most designs in one study."""
MAX_DESIGN_POSES = 10**9
"""Most evaluated poses in one study (designs × workspace grid points): some minutes of
this machine's two cores at the batched routes' rates."""


def _check_size(check: Checker, study: Study) -> None:
    """Refuse a study too large to run, before anything is drawn or started."""
    if study.sampling == "grid":
        counts = [len(p.values) if p.values else study.points for p in study.parameters]
        designs = math.prod(counts)
        how = " × ".join(str(c) for c in counts) + " grid levels"
    else:
        designs, how = study.samples, f"{study.sampling} samples"
    poses = designs * study.resolution**2
    if designs > MAX_DESIGNS or poses > MAX_DESIGN_POSES:
        raise check.fail(
            "sampling",
            f"{designs:.3g} designs",
            f"the study has {designs:.3g} designs ({how}) of {study.resolution**2} poses each, "
            f"{poses:.3g} poses in all; at most {MAX_DESIGNS:.0e} designs and "
            f"{MAX_DESIGN_POSES:.0e} poses",
        )


def study_from_dict(data: dict, source: str | None = None, folder: Path | None = None) -> Study:
    """Build a validated study from a parsed TOML document.

    Args:
        data: The parsed study file.
        source: The file, for messages.
        folder: Where a design file named by the study is looked for (default: here).

    Raises:
        InvalidStudy: naming the key and the value at fault.
    """
    check = Checker(source, STUDY_SCHEMA, error=InvalidStudy)
    names, top = check.top_level(data)
    tables = check.tables(data, names)

    def section(name: str) -> dict:
        return tables.get(name) or check.table({}, check.by_name[name], name)

    name = top["name"]
    if not name.isidentifier():
        raise check.fail("name", name, "must be a word (letters, digits, _)")
    document = _base_document(check, top["design"], folder or Path.cwd())
    if "workspace" in tables:
        document["workspace"] = dict(tables["workspace"])
    parameters = _parameters(check, data.get("parameters"), document)
    sampling, evaluation, optimise = section("sampling"), section("evaluation"), section("optimise")
    method, samples = sampling["method"], sampling["samples"]
    if method == "sobol" and samples & (samples - 1):
        raise check.fail("sampling.samples", samples, "sobol needs a power of 2 (its balance)")
    wrench = evaluation["wrench"]
    possible = tuple(i for i in INDICES if wrench is not None or i != "worst_tool_deflection")
    indices = evaluation["indices"] or [i for i in possible if i != "min_dynamic_stiffness"]
    for index in indices:
        if index not in possible:
            raise check.fail("evaluation.indices", index, "needs [evaluation] wrench")
        if index == "min_dynamic_stiffness" and "platform_mass" not in document:
            raise check.fail("evaluation.indices", index, "needs the design's [platform_mass]")
    constraints = []
    for k, row in enumerate(tables.get("constraints", [])):
        if row["index"] not in indices:
            raise check.fail(
                f"constraints[{k}].index", row["index"], f"must be one of {', '.join(indices)}"
            )
        if row["min"] is None and row["max"] is None:
            raise check.fail(f"constraints[{k}]", row, "need min or max")
        constraints.append(Constraint(row["index"], row["min"], row["max"]))
    if "optimise" in tables and optimise["objective"] not in indices:
        raise check.fail(
            "optimise.objective", optimise["objective"], f"must be one of {', '.join(indices)}"
        )  # without an [optimise] table, pkmkit optimise checks its default objective
    study = Study(
        name=name,
        design=top["design"],
        document=document,
        parameters=parameters,
        sampling=method,
        points=sampling["points"],
        samples=samples,
        seed=sampling["seed"],
        resolution=evaluation["resolution"],
        k_link=evaluation["k_link"],
        wrench=None if wrench is None else tuple(wrench),
        chunk=evaluation["chunk"],
        indices=tuple(indices),
        constraints=tuple(constraints),
        optimise=Optimisation(**optimise),
        description=top["description"],
        source=source,
    )
    _check_size(check, study)
    try:  # the middle design: a parameter or a workspace the design refuses fails here
        workspace_grid(study.design_for([p.middle for p in parameters]), study.resolution)
    except PkmError as err:
        raise check.fail("design", study.design, f"the middle design is refused: {err}") from err
    _check_extremes(check, study)
    return study


MAX_CORNERS = 64
"""Most corners of the parameters' box checked when a study loads (six parameters)."""


def _check_extremes(check: Checker, study: Study) -> None:
    """Every design the study may evaluate at the edge of what it varies, against the
    schema: each parameter at each end of its range (or each of its values) with the
    others in the middle, then the corners of the ranges' box (up to
    :data:`MAX_CORNERS`). The first design refused names its parameter and value."""
    middle = [p.middle for p in study.parameters]
    levels = [p.values or (p.low, p.high) for p in study.parameters]
    for k, (parameter, ends) in enumerate(zip(study.parameters, levels)):
        for value in ends:
            values = [*middle[:k], value, *middle[k + 1 :]]
            _check_values(check, study, values, f"parameters.{parameter.key}", value)
    extremes = [(min(r), max(r)) for r in levels]
    if len(extremes) > 1 and 2 ** len(extremes) <= MAX_CORNERS:
        for corner in itertools.product(*extremes):
            _check_values(check, study, list(corner), "parameters", dict(zip(
                (p.key for p in study.parameters), corner
            )))  # fmt: skip


def _check_values(check: Checker, study: Study, values: list, key: str, given: Any) -> None:
    try:
        study.design_for(values)
    except InvalidDesign as err:
        raise check.fail(
            key,
            given,
            f"makes a design the schema refuses: {err.key} = {shown(err.value)}: {err.reason}",
        ) from err


def load_study(path: str | os.PathLike) -> Study:
    """Load and validate a study file.

    Args:
        path: The study file.

    Raises:
        InvalidStudy: naming the key and the value at fault.
    """
    path = Path(path)
    check = Checker(str(path), STUDY_SCHEMA, error=InvalidStudy)
    try:
        if path.stat().st_size > MAX_STUDY_BYTES:
            raise check.fail("<file>", str(path), f"larger than {MAX_STUDY_BYTES} bytes")
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as err:
        raise check.fail("<file>", str(path), f"cannot read: {err}") from err
    except tomllib.TOMLDecodeError as err:
        raise check.fail("<file>", str(path), f"not valid TOML: {err}") from err
    return study_from_dict(data, str(path), path.parent)
