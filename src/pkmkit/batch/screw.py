"""The batched screw route for chain designs.

The legs are closed for all poses at once (:func:`~pkmkit.kinematics.chains.
close_chains`, stacked Newton); the stiffness of each pose is then the screw route's
(:func:`~pkmkit.statics.kinetostatics.machine_stiffness`). Unreachable and singular poses are masked
with the status codes of :mod:`pkmkit.statics.result`.
"""

from __future__ import annotations

import numpy as np

from ..design.chain import ChainDesign
from ..errors import SingularConfiguration
from ..kinematics.chains import close_chains
from ..statics.kinetostatics import leg_terms, machine_stiffness
from ..statics.result import OUT_OF_RANGE, UNREACHABLE, refusal_status

__all__ = ["screw_evaluate"]


def screw_evaluate(design: ChainDesign, tasks: np.ndarray, k_link: float | None, limit: float):
    """K (or None), C, status, condition of A and of B of a chunk of task rows."""
    N = len(tasks)
    solution = close_chains(design, tasks)
    K = np.full((N, 6, 6), np.nan)
    C = np.full((N, 6, 6), np.nan)
    status = np.where(solution.reached, 0, UNREACHABLE).astype(np.int8)
    status[solution.out_of_range] = OUT_OF_RANGE
    condition, cond_B = np.full(N, np.nan), np.full(N, np.nan)
    rigid = False
    for row in np.flatnonzero(solution.reached):
        try:
            K_row, C[row], condition[row], cond_B[row] = machine_stiffness(
                design, leg_terms(design, [J[row] for J in solution.jacobians], k_link), limit
            )
        except SingularConfiguration as err:
            status[row], condition[row] = refusal_status(err), err.condition_number
            continue
        if K_row is None:
            rigid = True
        else:
            K[row] = K_row
    return (None if rigid else K), C, status, condition, cond_B
