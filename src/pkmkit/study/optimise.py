"""``pkmkit optimise``: the best design of a study's parameter space under its
constraints, by CMA-ES (the ``cma`` package), each population evaluated on Dask.

The search runs in the unit cube of the parameters' ranges (bounds handled by ``cma``).
A design's fitness is its objective (negated to maximise); a design that breaks a
constraint, or is invalid or unreachable, ranks after every feasible one, ordered by how
far it is from feasibility, so that CMA-ES (which uses only ranks) is led back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import InvalidStudy
from .cluster import on_worker
from .evaluate import evaluate_design
from .spec import Study
from .toml_text import toml_text

__all__ = ["OptimiseResult", "design_text", "run_optimise"]

INFEASIBLE = 1e30
"""Fitness added to designs that break a constraint (ranked after feasible ones)."""


@dataclass(frozen=True, eq=False)
class OptimiseResult:
    """The search's outcome.

    Attributes:
        best: The best feasible design's row (None if no design was feasible).
        values: Its parameter values (design-file units).
        history: Per generation, the best objective found so far (NaN before any).
        evaluations: Designs evaluated.
    """

    best: dict | None
    values: tuple[float, ...] | None
    history: tuple[float, ...]
    evaluations: int


def fitness(study: Study, row: dict) -> float:
    """The value CMA-ES minimises for ``row``."""
    if row["status"] != "ok":
        return INFEASIBLE * 10
    violation = sum(c.violation(row[c.index]) for c in study.constraints)
    value = row[study.optimise.objective]
    if violation > 0 or not math.isfinite(value):
        return INFEASIBLE + min(violation, 1e29)
    return -value if study.optimise.goal == "maximise" else value


def _check_ranges(study: Study) -> None:
    for parameter in study.parameters:
        if parameter.values:
            raise InvalidStudy(
                f"parameters.{parameter.key}",
                list(parameter.values),
                "optimise searches ranges: give range = [low, high]",
                study.source,
            )


def run_optimise(study: Study, client: Any = None, show_progress: bool = True) -> OptimiseResult:
    """Search ``study``'s ranges for the best design (see the module docstring); each
    population is evaluated on the Dask ``client`` (or in this process without one).

    Args:
        study: The study (ranges only).
        client: A Dask client, or None to evaluate in this process.
        show_progress: Show a progress bar on stderr.

    Raises:
        InvalidStudy: for a parameter given as a list of values.
    """
    import cma
    from tqdm import tqdm

    _check_ranges(study)
    settings = study.optimise
    if settings.objective not in study.indices:
        raise InvalidStudy(
            "optimise.objective",
            settings.objective,
            f"is not among the study's [evaluation] indices ({', '.join(study.indices)})",
            study.source,
        )
    low = np.array([p.low for p in study.parameters])
    span = np.array([p.high for p in study.parameters]) - low
    if len(study.parameters) == 1:  # CMA-ES needs two dimensions: a bounded line search
        return _line_search(study, low[0], span[0], client, show_progress)
    start = np.clip((np.array(study.base_values) - low) / span, 0.0, 1.0)
    options = {
        "bounds": [0.0, 1.0],
        "popsize": settings.population,
        "seed": settings.seed,
        "maxiter": settings.generations,
        "verbose": -9,
        "tolfun": 0.0,
        "tolx": 1e-9,
    }
    strategy = cma.CMAEvolutionStrategy(start.tolist(), settings.sigma, options)
    best, best_f, best_values, history, number = None, math.inf, None, [], 0
    with tqdm(total=settings.generations, unit="generation", disable=not show_progress) as bar:
        while not strategy.stop():
            candidates = strategy.ask()
            values = [tuple(low + span * np.asarray(x)) for x in candidates]
            numbers = list(range(number, number + len(values)))
            number += len(values)
            if client is None:
                rows = [evaluate_design(study, n, v) for n, v in zip(numbers, values)]
            else:
                functions = [evaluate_design] * len(values)
                futures = client.map(
                    on_worker, functions, [study] * len(values), numbers, values, pure=False
                )
                rows = client.gather(futures)
            scores = [fitness(study, row) for row in rows]
            for row, score, value in zip(rows, scores, values):
                if score < INFEASIBLE and score < best_f:
                    best, best_f, best_values = row, score, value
            strategy.tell(candidates, scores)
            history.append(math.nan if best is None else best[settings.objective])
            bar.update()
    return OptimiseResult(best, best_values, tuple(history), number)


def _line_search(
    study: Study, low: float, span: float, client, show_progress: bool
) -> OptimiseResult:
    """A one-parameter study's optimum by a bounded scalar search (Brent's method on the
    parameter's range, scipy's ``minimize_scalar``), with as many evaluations as CMA-ES
    would make; one history entry per ``population`` evaluations."""
    from scipy.optimize import minimize_scalar
    from tqdm import tqdm

    settings = study.optimise
    budget = settings.generations * settings.population
    found: dict = {"best": None, "score": math.inf, "value": None, "number": 0}
    history: list[float] = []

    def score(x: float) -> float:
        value = (low + span * float(x),)
        number = found["number"]
        found["number"] += 1
        if client is None:
            row = evaluate_design(study, number, value)
        else:
            row = client.submit(on_worker, evaluate_design, study, number, value, pure=False)
            row = row.result()
        result = fitness(study, row)
        if result < INFEASIBLE and result < found["score"]:
            found.update(best=row, score=result, value=value)
        if found["number"] % settings.population == 0:
            best = found["best"]
            history.append(math.nan if best is None else best[settings.objective])
            bar.update()
        return result

    with tqdm(total=settings.generations, unit="generation", disable=not show_progress) as bar:
        minimize_scalar(
            score,
            bounds=(0.0, 1.0),
            method="bounded",
            options={"maxiter": budget, "xatol": 1e-9},
        )
    return OptimiseResult(found["best"], found["value"], tuple(history), found["number"])


def design_text(study: Study, values, row: dict | None = None) -> str:
    """The design of ``values`` as the text of a design file (``pkmkit report`` reads
    it), named ``<study>_best``, with its parameters and indices in its header."""
    document = study.document_for(values)
    document["name"] = f"{study.name}_best"
    settings = study.optimise
    document["description"] = (
        f"best design of study {study.name} ({settings.goal} {settings.objective})"
    )
    header = [f"The best design of study {study.name}, found by pkmkit optimise (CMA-ES)."]
    header += [f"{p.key} = {v:.6g}" for p, v in zip(study.parameters, values)]
    if row is not None:
        header += [f"{name} = {row[name]:.6g}" for name in study.indices]
    return toml_text(document, "\n".join(header))
