"""The minimum dynamic stiffness at the tool over the workspace: at every point of a
(coarse) grid, the tool's frequency response (:func:`~pkmkit.analysis.response.frequency_response`,
the whole structure where the design has beams) and min over ω of |1/H_ii(ω)| in x, y
and z (N/m), the chatter-limiting number of a machine tool.

Each point costs a modal analysis of the whole structure (0.1–1 s on 2 cores for the
bundled machines), so the grid is coarser than the static maps' (5 × 5 by default).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..design.base import Design
from ..errors import SingularConfiguration, UnreachablePose
from ..statics.result import OK, refusal_status
from .frf import AXES
from .response import frequency_response
from .workspace import workspace_grid

__all__ = ["DEFAULT_DYNAMIC_RESOLUTION", "DynamicStiffnessMap", "dynamic_stiffness_map"]

DEFAULT_DYNAMIC_RESOLUTION = 5
"""Grid points along each range of a dynamic-stiffness map."""


@dataclass(frozen=True, eq=False)
class DynamicStiffnessMap:
    """The minimum dynamic stiffness at the tool over a workspace grid.

    Attributes:
        mechanism: Design name.
        grid_names: The two task coordinates of the grid (first varies along columns).
        u, v: Their values (SI), shapes (nu,) and (nv,).
        reference: The reference pose's values of the two (SI).
        values: min over ω of |1/H_ii(ω)| (N/m) for i = x, y, z, shape (nv, nu, 3);
            NaN at gaps.
        frequencies: The frequency (Hz) of each minimum, shape (nv, nu, 3).
        status: :data:`pkmkit.statics.result.STATUS_NAMES` code of each point.
        model: The modal model (``structure`` or ``platform``).
        damping_text: The modal damping used, in words
            (:attr:`~pkmkit.analysis.frf.FrequencyResponse.damping_text`).
    """

    mechanism: str
    grid_names: tuple[str, str]
    u: np.ndarray
    v: np.ndarray
    reference: tuple[float, float]
    values: np.ndarray
    frequencies: np.ndarray
    status: np.ndarray
    model: str
    damping_text: str

    @property
    def valid(self) -> np.ndarray:
        """Points that were computed."""
        return self.status == OK

    @property
    def flag_limit(self) -> float:
        """No condition limit flags a point here (the static maps flag them)."""
        return float("inf")

    @property
    def flagged(self) -> np.ndarray:
        """No point is flagged here: the static maps flag the near-singular poses."""
        return np.zeros(self.status.shape, bool)


def dynamic_stiffness_map(
    design: Design,
    k_link: float | None = None,
    resolution: int = DEFAULT_DYNAMIC_RESOLUTION,
    damping: float | None = None,
    points: int = 400,
) -> DynamicStiffnessMap:
    """The minimum dynamic stiffness at the tool at every point of the design's
    workspace grid (module docstring).

    Args:
        design: A design with a ``[platform_mass]`` and a workspace of two ranges.
        k_link: Stiffness of virtual joints without their own (N·m/rad), or None.
        resolution: Points along each range, 2 … 1001.
        damping: Modal damping ratio of every mode (None: the design's ``[damping]``).
        points: Frequencies of each response's band (the modes' own are added).

    Raises:
        InvalidDesign: without ``[platform_mass]`` or a workspace of two ranges.
    """
    names, u, v, _, reference, tasks = workspace_grid(design, resolution)
    values = np.full((len(tasks), 3), np.nan)
    at = np.full((len(tasks), 3), np.nan)
    status = np.full(len(tasks), OK, np.int8)
    model, damping_text = "", ""
    for row, task in enumerate(tasks):
        try:
            response = frequency_response(design, task, k_link, damping, points=points)
        except (SingularConfiguration, UnreachablePose) as err:
            status[row] = refusal_status(err)
            continue
        model, damping_text = response.model, response.damping_text
        minimum = response.minimum_dynamic_stiffness()
        values[row] = [minimum[axis][0] for axis in AXES]
        at[row] = [minimum[axis][1] for axis in AXES]
    shape = (len(v), len(u))
    return DynamicStiffnessMap(
        design.name,
        (names[0], names[1]),
        u,
        v,
        (float(reference[0]), float(reference[1])),
        values.reshape(*shape, 3),
        at.reshape(*shape, 3),
        status.reshape(shape),
        model,
        damping_text,
    )
