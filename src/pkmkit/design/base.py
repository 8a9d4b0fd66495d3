"""What every design is: the :class:`Design` protocol that all four kinds implement.

The four kinds are R-U-S machines (:class:`~pkmkit.design.rus.RusDesign`), machines whose
legs are joint chains (:class:`~pkmkit.design.chain.ChainDesign`), serial arms
(:class:`~pkmkit.design.arm.ArmDesign`) and imported Extended-URDF models
(:class:`~pkmkit.design.imported.ImportedDesign`). Each names its kind in ``kind``;
:mod:`pkmkit.registry` chooses the routes from it, so that no other module asks which
class a design is.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal, Protocol, TypeVar, runtime_checkable

import numpy as np

from ..errors import InvalidParameter
from .inertia import PlatformMass
from .tool import Tool
from .workspace import Workspace

__all__ = [
    "DESIGN_KINDS",
    "KIND_FAMILIES",
    "Design",
    "DesignKind",
    "links_label",
    "require_kind",
]

DesignKind = Literal["rus", "chain", "arm", "imported"]
"""The kinds of design: R-U-S machines, chain designs, serial arms, imported models."""

DESIGN_KINDS: tuple[DesignKind, ...] = ("rus", "chain", "arm", "imported")

_KIND_NAMES: dict[str, str] = {
    "rus": "an R-U-S design",
    "chain": "a chain design",
    "arm": "a serial arm",
    "imported": "an imported Extended-URDF model",
}

KIND_FAMILIES: dict[str, str] = {
    "rus": "R-U-S designs",
    "chain": "chain designs",
    "arm": "serial arms",
    "imported": "imported models",
}
"""Each kind of design in the plural, for messages."""

D = TypeVar("D", bound="Design")


@runtime_checkable
class Design(Protocol):
    """A machine as pkmkit reads it: frozen, validated data (SI units).

    Attributes:
        kind: Which of the four kinds the design is (:data:`DesignKind`).
        name: Short name, used in file names and messages.
        description: Free text.
        source: The file the design was read from, if any.
        workspace: The region of task coordinates of maps and studies.
        task_coordinates: Names of the task coordinates, a subset of
            ``x y z roll pitch yaw`` in that order.
        dof: The number of task coordinates.
        constrained: True when a constraining leg sets the mobility (fewer than six
            task coordinates, and K exists only with flexible links).
        tool: The tool centre point and axis in the platform frame.
        platform_mass: The platform as a rigid body, if given.
        table_note: Text printed under the design's comparison table.
        actuator_unit: Unit of the actuators' stiffness.
        actuator_stiffnesses: Stiffness of every actuator, in ``actuator_unit``.
        lumped_links: Whether ``k_link`` acts on any joint of the design.
    """

    kind: ClassVar[DesignKind]

    @property
    def name(self) -> str:
        """Short name, used in file names and messages."""
        ...

    @property
    def description(self) -> str:
        """Free text."""
        ...

    @property
    def source(self) -> str | None:
        """The file the design was read from, if any."""
        ...

    @property
    def workspace(self) -> Workspace:
        """The region of task coordinates of maps and studies (SI)."""
        ...

    @property
    def task_coordinates(self) -> tuple[str, ...]:
        """Names of the task coordinates, in ``x y z roll pitch yaw`` order."""
        ...

    @property
    def dof(self) -> int:
        """The number of task coordinates."""
        ...

    @property
    def constrained(self) -> bool:
        """True when a constraining leg sets the mobility."""
        ...

    @property
    def tool(self) -> Tool:
        """The tool centre point and axis in the platform frame."""
        ...

    @property
    def platform_mass(self) -> PlatformMass | None:
        """The platform as a rigid body, if given."""
        ...

    @property
    def table_note(self) -> str:
        """Text printed under the design's comparison table."""
        ...

    @property
    def actuator_unit(self) -> str:
        """Unit of the actuators' stiffness."""
        ...

    @property
    def lumped_links(self) -> bool:
        """True when the design has lumped link springs whose stiffness is the run-time
        ``k_link`` (its virtual joints without a stiffness of their own)."""
        ...

    @property
    def actuator_stiffnesses(self) -> np.ndarray:
        """Stiffness of every actuator, in ``actuator_unit``."""
        ...

    def with_actuator_stiffness(self: D, k_act: float) -> D:
        """A copy whose actuators all have stiffness ``k_act`` (in ``actuator_unit``)."""
        ...


def require_kind(design: object, *kinds: DesignKind, what: str = "this route") -> Design:
    """``design`` itself if it is a design of one of ``kinds``.

    Args:
        design: Anything a caller passed as a design.
        kinds: The kinds that the caller handles.
        what: The caller, for the message.

    Raises:
        InvalidParameter: naming the kind found, and ``pkmkit.stiffness``, which takes
            every kind.
    """
    kind = getattr(type(design), "kind", None)
    if kind not in DESIGN_KINDS:
        raise InvalidParameter(
            "design", type(design).__name__, "must be a design (see pkmkit.load_design)"
        )
    if kind not in kinds:
        wanted = " and ".join(KIND_FAMILIES[k] for k in kinds)
        raise InvalidParameter(
            "design",
            getattr(design, "name", kind),
            f"{_KIND_NAMES[kind]}; {what} is for {wanted} (pkmkit.stiffness takes any design)",
        )
    return design  # type: ignore[return-value]  # its class declares a kind


def has_beams(design: Any) -> bool:
    """True when a leg of ``design`` has a link given as a beam (``[[leg.beams]]``).

    Args:
        design: Any design.
    """
    return any(getattr(leg, "beams", ()) for leg in getattr(design, "legs", ()))


def links_label(design: Design, k_link: float | None) -> str:
    """How a result treats the links, for headers and titles: ``rigid links``,
    ``k_link = … N·m/rad``, or, where no joint takes k_link, ``links as beams`` or
    ``rigid links (no lumped link stiffness)``.

    Args:
        design: Any design.
        k_link: The lumped link stiffness of the result (N·m/rad), or None.
    """
    if design.lumped_links:
        return "rigid links" if k_link is None else f"k_link = {k_link:g} N·m/rad"
    if has_beams(design):
        return "links as beams (no lumped link stiffness)"
    return "rigid links (no lumped link stiffness)"
