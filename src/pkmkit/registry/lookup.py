"""The registry's entry points: the route of a design, and stiffness by it for one pose
or many."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from .. import batch as _batch
from ..core.validate import check_option
from ..design.base import DESIGN_KINDS, KIND_FAMILIES, Design, require_kind
from ..errors import InvalidParameter
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import Pose, PoseInput
from ..statics.result import BatchResult, StiffnessResult
from .families import FAMILIES
from .route import METHODS, Method, RegisteredRoute, Route, RouteName

__all__ = [
    "batch_stiffness",
    "iter_batches",
    "platform_pose",
    "reference_task",
    "route",
    "routes_of",
    "stiffness",
]


def routes_of(design: Design) -> tuple[RouteName, ...]:
    """The routes that evaluate ``design``, its ``"auto"`` route first.

    Args:
        design: Any design.

    Raises:
        InvalidParameter: for anything that is not a design.
    """
    family = FAMILIES[require_kind(design, *DESIGN_KINDS).kind]
    return (family.auto, *(name for name in family.single if name != family.auto))


def route(design: Design, method: Method = "auto") -> Route:
    """The route ``method`` of ``design`` (``"auto"``: the design's usual route).

    Args:
        design: Any design (see :func:`pkmkit.load_design`).
        method: ``"auto"``, ``"analytic"``, ``"pinocchio"``, ``"screw"`` or ``"msa"``.

    Raises:
        InvalidParameter: for an unknown method, or one that does not handle the design
            (the message lists those that do).
    """
    check_option("method", method, METHODS)
    names = routes_of(design)
    family = FAMILIES[design.kind]
    if method == "auto":
        return RegisteredRoute(family.auto, design, family)
    if method not in names:
        routes = ", ".join(names[:-1]) + f" or {names[-1]}" if len(names) > 1 else names[0]
        family_name = KIND_FAMILIES[design.kind]
        raise InvalidParameter("method", method, f"{family_name} run on the {routes} route")
    return RegisteredRoute(method, design, family)


def stiffness(
    design: Design,
    pose: PoseInput = None,
    *,
    k_link: float | None = None,
    method: Method = "auto",
) -> StiffnessResult:
    """Stiffness K and compliance C of any design at one pose.

    Args:
        design: Any design (see :func:`pkmkit.load_design`).
        pose: ``None`` (the reference pose), a :class:`~pkmkit.Pose`, or the task
            coordinates (m, rad; ``design.task_coordinates`` names them).
        k_link: Stiffness of the lumped link springs (N·m/rad), or None for rigid links.
        method: The route (:func:`route`).

    Returns:
        The result: K (N/m, N·m/rad; None where a direction is rigid), C, the pose and
        the condition numbers, in the book's axis order at the platform centre.

    Raises:
        InvalidParameter: for a bad method, pose or stiffness.
        UnreachablePose, SingularConfiguration: where the pose has no result.
    """
    return route(design, method).stiffness(pose, k_link)


def iter_batches(
    design: Design,
    tasks: np.ndarray,
    k_link: float | None = None,
    *,
    method: Method = "auto",
    engine: _batch.Engine = "auto",
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int | None = None,
    show_progress: bool = False,
    reuse: bool = False,
) -> Iterator[BatchResult]:
    """K and C of many poses, chunk by chunk (bounded memory for maps of 10⁶ poses).

    Args:
        design: Any design that has task coordinates.
        tasks: Task-coordinate rows (N, dof), SI.
        k_link: Lumped link stiffness (N·m/rad), or None for rigid links.
        method: The route (:func:`route`).
        engine: ``"kernel"``, ``"numpy"`` or ``"auto"`` (routes that have both).
        limit: Condition number above which a pose is singular.
        chunk_size: Poses per chunk (default: the route's).
        show_progress: Show a progress bar on stderr.
        reuse: For a consumer that is done with each chunk before it asks for the next
            (a map's reductions): the compiled chain kernel then writes every chunk
            into the same arrays, which saves it the fresh memory (about a third of
            its time on a chunk of 16,384 poses); a chunk's arrays are overwritten by
            the next.

    Raises:
        InvalidParameter: for bad arguments; a pose that has no result is marked in
            ``status`` instead.
    """
    return route(design, method).batches(
        tasks,
        k_link,
        limit=limit,
        chunk_size=chunk_size,
        show_progress=show_progress,
        engine=engine,
        reuse=reuse,
    )


def batch_stiffness(
    design: Design,
    tasks: np.ndarray,
    k_link: float | None = None,
    *,
    method: Method = "auto",
    engine: _batch.Engine = "auto",
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int | None = None,
) -> BatchResult:
    """All of :func:`iter_batches` in one BatchResult (N 6×6 matrices in memory).

    Args:
        design: Any design that has task coordinates.
        tasks: Task-coordinate rows (N, dof), SI.
        k_link: Lumped link stiffness (N·m/rad), or None for rigid links.
        method: The route (:func:`route`).
        engine: ``"kernel"``, ``"numpy"`` or ``"auto"``.
        limit: Condition number above which a pose is singular.
        chunk_size: Poses per chunk.

    Raises:
        InvalidParameter: as :func:`iter_batches`.
    """
    parts = list(
        iter_batches(
            design, tasks, k_link, method=method, engine=engine, limit=limit, chunk_size=chunk_size
        )
    )
    return BatchResult.joined(parts) if parts else _batch.empty_result(design, k_link)


def platform_pose(design: Design, pose: PoseInput = None) -> tuple[Pose, np.ndarray]:
    """The platform pose of any design and its task coordinates (SI).

    Args:
        design: Any design.
        pose: ``None`` (the reference pose), a :class:`~pkmkit.Pose`, or task coordinates.

    Raises:
        InvalidParameter: for bad task coordinates.
        UnreachablePose: where a constraining leg cannot close.
    """
    return route(design).platform_pose(pose)


def reference_task(design: Design) -> np.ndarray:
    """The task coordinates of a design's reference pose (SI): for a serial arm, the end
    effector at its ready configuration.

    Args:
        design: Any design.
    """
    return route(design).reference_task()
