"""The :class:`Route` protocol, and the one class that implements it for every kind of
design from the kind's :class:`Family` (what the registry knows of that kind)."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np

from .. import batch as _batch
from ..core.validate import check_flag_limit, check_option, check_stiffness, real_array
from ..design.base import Design, has_beams
from ..errors import InvalidParameter
from ..kinematics.constraining import PassiveSolution
from ..kinematics.lower_mobility import ConstrainedSolution
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import Pose, PoseInput, rotation_rpy
from ..statics.result import BatchResult, StiffnessResult

__all__ = ["METHODS", "Family", "Method", "RegisteredRoute", "Route", "RouteName", "task_rows"]

RouteName = Literal["analytic", "pinocchio", "screw", "msa"]
Method = Literal["auto", "analytic", "pinocchio", "screw", "msa"]
METHODS: tuple[Method, ...] = ("auto", "analytic", "pinocchio", "screw", "msa")

Single = Callable[[Any, PoseInput, "float | None"], StiffnessResult]
Chooser = Callable[[Any, _batch.Engine, int], "tuple[_batch.Evaluator, bool]"]


@runtime_checkable
class Route(Protocol):
    """One way of computing a design's stiffness, for one pose or many.

    Attributes:
        name: The route (``"analytic"``, ``"pinocchio"``, ``"screw"`` or ``"msa"``).
        design: The design it evaluates.
    """

    @property
    def name(self) -> RouteName:
        """The route."""
        ...

    @property
    def design(self) -> Design:
        """The design it evaluates."""
        ...

    def stiffness(self, pose: PoseInput = None, k_link: float | None = None) -> StiffnessResult:
        """K and C at one pose (``None``: the reference pose; SI task coordinates)."""
        ...

    def batches(
        self,
        tasks: np.ndarray,
        k_link: float | None = None,
        *,
        limit: float = DEFAULT_CONDITION_LIMIT,
        chunk_size: int | None = None,
        show_progress: bool = False,
        engine: _batch.Engine = "auto",
        reuse: bool = False,
    ) -> Iterator[BatchResult]:
        """K and C of task rows (N, dof), one BatchResult per chunk (``reuse``: each
        chunk's arrays may be overwritten by the next)."""
        ...

    def platform_pose(self, pose: PoseInput = None) -> tuple[Pose, np.ndarray]:
        """The platform pose and its task coordinates (SI)."""
        ...

    def reference_task(self) -> np.ndarray:
        """The task coordinates of the reference pose (SI)."""
        ...

    def complete_poses(self, tasks: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Platform positions (N, 3), rotations (N, 3, 3) and whether each row was
        reached (N,), for task rows (N, dof) of a design of lower mobility (its
        constraining leg's batched Newton)."""
        ...

    def forward_kinematics(self, joints: Sequence[float]) -> tuple[Pose, float]:
        """The platform pose for actuated joint values (degrees and m) and the closure
        residual (m and rad)."""
        ...

    def stiffness_at_joints(
        self, joints: Sequence[float], k_link: float | None = None
    ) -> StiffnessResult:
        """K and C with the joints at ``joints`` (degrees and m): serial arms (every
        joint) and imported models (the actuated joints)."""
        ...

    @property
    def generated_models(self) -> bool:
        """True where pkmkit writes the design's URDF models (so that a folder of them
        can be read back)."""
        ...

    @property
    def takes_joints(self) -> bool:
        """True where a pose may be given by joint values (:meth:`stiffness_at_joints`)."""
        ...

    @property
    def takes_poses(self) -> bool:
        """True where a pose may be given by task coordinates (an imported model is posed
        by its joints only)."""
        ...


@dataclass(frozen=True)
class Family:
    """What the registry knows of one kind of design."""

    auto: RouteName
    single: dict[RouteName, Single]
    batched: dict[RouteName, Chooser]
    pose: Callable[[Any, PoseInput], tuple[Pose, np.ndarray]]
    forward: Callable[[Any, Sequence[float]], tuple[Pose, float]] | None = None
    at_joints: Callable[[Any, Sequence[float], float | None], StiffnessResult] | None = None
    complete: Callable[[Any, np.ndarray], PassiveSolution | ConstrainedSolution] | None = None
    generated_models: bool = False
    takes_poses: bool = True


@dataclass(frozen=True)
class RegisteredRoute:
    """A route of the registry: the design, the route's name and its kind's family."""

    name: RouteName
    design: Any
    family: Family

    def stiffness(self, pose: PoseInput = None, k_link: float | None = None) -> StiffnessResult:
        """K and C at one pose (:meth:`Route.stiffness`)."""
        k_link = link_stiffness("k_link", k_link, self.design)
        return self.family.single[self.name](self.design, pose, k_link)

    def batches(
        self,
        tasks: np.ndarray,
        k_link: float | None = None,
        *,
        limit: float = DEFAULT_CONDITION_LIMIT,
        chunk_size: int | None = None,
        show_progress: bool = False,
        engine: _batch.Engine = "auto",
        reuse: bool = False,
    ) -> Iterator[BatchResult]:
        """K and C of task rows, chunk by chunk (:meth:`Route.batches`)."""
        design = self.design
        k_link = link_stiffness("k_link", k_link, design)
        limit = check_flag_limit("limit", limit)
        tasks = task_rows(tasks, design.dof)
        choose = self.family.batched.get(self.name)
        if choose is None:
            check_option("engine", engine, _batch.ENGINES)
            single = self.family.single[self.name]
            evaluate, compiled = _batch.pose_by_pose(single), False
        else:
            evaluate, compiled = choose(design, engine, len(tasks))
        return _batch.run_chunks(
            design, tasks, evaluate, compiled, k_link, limit, chunk_size, show_progress, reuse
        )

    def platform_pose(self, pose: PoseInput = None) -> tuple[Pose, np.ndarray]:
        """The platform pose and its task coordinates (:meth:`Route.platform_pose`)."""
        return self.family.pose(self.design, pose)

    def reference_task(self) -> np.ndarray:
        """The reference pose's task coordinates (:meth:`Route.reference_task`)."""
        return self.family.pose(self.design, None)[1]

    def complete_poses(self, tasks: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Full platform poses of task rows (:meth:`Route.complete_poses`)."""
        rows = task_rows(tasks, self.design.dof)
        if self.design.dof == 6:
            return (
                rows[:, :3],
                rotation_rpy(rows[:, 3], rows[:, 4], rows[:, 5]),
                np.ones(len(rows), bool),
            )
        if self.family.complete is None:
            raise InvalidParameter("design", self.design.name, "has no constraining leg to solve")
        solution = self.family.complete(self.design, rows)
        return solution.positions, solution.rotations, solution.reached

    def forward_kinematics(self, joints: Sequence[float]) -> tuple[Pose, float]:
        """The pose for actuated joints (:meth:`Route.forward_kinematics`)."""
        if self.family.forward is None:
            raise InvalidParameter(
                "design",
                self.design.name,
                "fk is for chain designs, serial arms and imported models "
                "(an R-U-S design has its _chain twin)",
            )
        return self.family.forward(self.design, joints)

    def stiffness_at_joints(
        self, joints: Sequence[float], k_link: float | None = None
    ) -> StiffnessResult:
        """K and C at joint values (:meth:`Route.stiffness_at_joints`)."""
        if self.family.at_joints is None:
            raise InvalidParameter(
                "joints", list(joints), "joint values are for serial arms and imported models"
            )
        return self.family.at_joints(self.design, joints, k_link)

    @property
    def generated_models(self) -> bool:
        """Whether pkmkit writes the design's models (:attr:`Route.generated_models`)."""
        return self.family.generated_models

    @property
    def takes_joints(self) -> bool:
        """Whether poses may be joint values (:attr:`Route.takes_joints`)."""
        return self.family.at_joints is not None

    @property
    def takes_poses(self) -> bool:
        """Whether poses may be task coordinates (:attr:`Route.takes_poses`)."""
        return self.family.takes_poses


def link_stiffness(name: str, k_link: object, design: Any) -> float | None:
    """``k_link`` checked (:func:`~pkmkit.core.validate.check_stiffness`), and refused for
    a design none of whose joints it sets: the one rule of the CLI's ``--k-link`` and
    the API's ``k_link``.

    Args:
        name: The option or argument, for the message.
        k_link: Lumped link stiffness (N·m/rad), or None for rigid links.
        design: The design it is for.

    Raises:
        InvalidParameter: for a bad stiffness, or one the design would ignore.
    """
    value = check_stiffness(name, k_link, allow_none=True)  # type: ignore[arg-type]
    if value is not None and not design.lumped_links:
        has = (
            "links as beams, with a stiffness of their own" if has_beams(design) else "rigid links"
        )
        raise InvalidParameter(
            name,
            value,
            f"{design.name} has no lumped link springs ({has}): it would change nothing",
        )
    return value


def task_rows(tasks: object, dof: int) -> np.ndarray:
    """``tasks`` as an (N, dof) array of floats.

    Args:
        tasks: Task-coordinate rows.
        dof: The design's number of task coordinates.

    Raises:
        InvalidParameter: for anything else.
    """
    rows = real_array("tasks", tasks, "m, rad")
    if rows.ndim != 2 or rows.shape[1] != dof:
        raise InvalidParameter("tasks", rows.shape, f"need shape (N, {dof})")
    return rows
