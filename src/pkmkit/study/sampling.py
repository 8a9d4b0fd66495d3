"""The designs of a study: its parameter space sampled by a grid, a Latin hypercube or
a scrambled Sobol sequence (:mod:`scipy.stats.qmc`), reproducibly from the seed."""

from __future__ import annotations

import itertools

import numpy as np

from .spec import Study

__all__ = ["sample_parameters"]


def _levels(parameter, points: int) -> np.ndarray:
    if parameter.values:
        return np.array(parameter.values)
    return np.linspace(parameter.low, parameter.high, points)


def sample_parameters(study: Study) -> np.ndarray:
    """The parameter values (N, P) of every design, in the design-file units.

    A grid takes ``points`` levels of each range and every listed value; a Latin
    hypercube or Sobol draw takes ``samples`` points of the unit cube, scaled to the
    ranges, and maps each listed parameter to one of its values by equal shares.

    Args:
        study: The study.
    """
    if study.sampling == "grid":
        levels = [_levels(p, study.points) for p in study.parameters]
        return np.array(list(itertools.product(*levels)), dtype=float)
    from scipy.stats import qmc

    dimension = len(study.parameters)
    if study.sampling == "lhs":
        unit = qmc.LatinHypercube(d=dimension, seed=study.seed).random(study.samples)
    else:
        exponent = int(np.log2(study.samples))
        unit = qmc.Sobol(d=dimension, scramble=True, seed=study.seed).random_base2(exponent)
    columns = []
    for k, parameter in enumerate(study.parameters):
        if parameter.values:
            index = np.minimum(
                (unit[:, k] * len(parameter.values)).astype(int), len(parameter.values) - 1
            )
            columns.append(np.asarray(parameter.values)[index])
        else:
            columns.append(parameter.low + unit[:, k] * (parameter.high - parameter.low))
    return np.stack(columns, axis=1)
