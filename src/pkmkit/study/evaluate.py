"""Evaluation of a study's designs: each design over its workspace grid, by the batched
route, reduced to the study's indices (:data:`pkmkit.study.schema.INDICES`).

Pure functions of a :class:`~pkmkit.study.spec.Study` and parameter values, so that a
Dask worker, a thread or a plain loop gives the same rows. A design that cannot be
built, or that reaches no point of its workspace, is a row with a status and a reason,
never an exception.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..analysis.deflection import tool_deflections
from ..analysis.indices import stiffness_indices_batch
from ..analysis.response import frequency_response
from ..analysis.workspace import workspace_grid
from ..errors import PkmError
from ..registry import iter_batches
from ..statics.result import DEFAULT_FLAG_LIMIT
from .spec import Study

__all__ = ["STATUSES", "columns", "evaluate_chunk", "evaluate_design", "workspace_indices"]

STATUSES = ("ok", "invalid", "unreachable", "error")
"""A row's status: evaluated; the values make no valid design; no point of the
workspace is reachable and non-singular; an unexpected error (its type in the reason)."""


def columns(study: Study) -> list[str]:
    """The study table's columns, in order."""
    return [
        "design",
        *(p.key for p in study.parameters),
        *study.indices,
        "feasible",
        "status",
        "reason",
    ]


def workspace_indices(design, tasks: np.ndarray, study: Study) -> tuple[dict[str, float], float]:
    """The indices of ``design`` over the task rows ``tasks`` that are reachable and not
    near a singularity (condition number at most :data:`pkmkit.statics.result.DEFAULT_FLAG_LIMIT`),
    NaN when there is none, and the share of such rows."""
    weakest_t, weakest_r, deflection, condition = math.inf, math.inf, 0.0, 0.0
    evaluated = 0
    wrench = None if study.wrench is None else np.asarray(study.wrench)
    for part in iter_batches(design, tasks, study.k_link, show_progress=False):
        valid = part.valid & ~part.flagged(DEFAULT_FLAG_LIMIT)  # reachable, not near-singular
        if not valid.any():
            continue
        evaluated += int(valid.sum())
        found = stiffness_indices_batch(part.compliance[valid])
        weakest_t = min(weakest_t, float(np.min(found["translational"][:, 0])))
        weakest_r = min(weakest_r, float(np.min(found["rotational"][:, 0])))
        condition = max(condition, float(np.max(part.condition[valid])))
        if wrench is not None and "worst_tool_deflection" in study.indices:
            translations, _ = tool_deflections(design, part, wrench)
            moved = np.linalg.norm(translations[valid], axis=1) * 1e6
            deflection = max(deflection, float(np.max(moved)))
    values = {
        "worst_translational_stiffness": weakest_t,
        "worst_rotational_stiffness": weakest_r,
        "worst_tool_deflection": deflection,
        "workspace_share": evaluated / len(tasks),
        "worst_condition": condition,
    }
    if evaluated == 0:
        values = {name: (0.0 if name == "workspace_share" else math.nan) for name in values}
    return {name: values[name] for name in study.indices if name in values}, evaluated / len(tasks)


def _row(study: Study, number: int, values, indices: dict, status: str, reason: str) -> dict:
    row = {"design": number}
    row.update({p.key: float(v) for p, v in zip(study.parameters, values)})
    row.update({name: indices.get(name, math.nan) for name in study.indices})
    feasible = status == "ok" and all(c.violation(row[c.index]) == 0.0 for c in study.constraints)
    row.update(feasible=feasible, status=status, reason=reason)
    return row


def evaluate_design(study: Study, number: int, values: Sequence[float]) -> dict:
    """The table row of design ``number`` with parameter ``values`` (design-file units).

    Args:
        study: The study.
        number: The design's number in the study.
        values: Its parameter values (design-file units).
    """
    try:
        design = study.design_for(values)
        tasks = workspace_grid(design, study.resolution)[5]
    except PkmError as err:
        return _row(study, number, values, {}, "invalid", str(err))
    try:
        indices, share = workspace_indices(design, tasks, study)
        if "min_dynamic_stiffness" in study.indices:
            response = frequency_response(design, k_link=study.k_link)
            indices["min_dynamic_stiffness"] = response.lowest_dynamic_stiffness()
    except PkmError as err:
        return _row(study, number, values, {}, "invalid", str(err))
    except Exception as err:  # a bug must not stop a study of 10⁵ designs: it is a row
        return _row(study, number, values, {}, "error", f"{type(err).__name__}: {err}")
    if share == 0.0:
        reason = "no point of the workspace is reachable and non-singular"
        return _row(study, number, values, indices, "unreachable", reason)
    return _row(study, number, values, indices, "ok", "")


def evaluate_chunk(
    study: Study, start: int, rows: Sequence[Sequence[float]] | np.ndarray
) -> list[dict]:
    """The rows of designs ``start``, ``start + 1``, … with parameter ``rows``.

    Args:
        study: The study.
        start: The number of the first design.
        rows: Parameter values, one row per design (design-file units).
    """
    return [evaluate_design(study, start + k, values) for k, values in enumerate(rows)]
