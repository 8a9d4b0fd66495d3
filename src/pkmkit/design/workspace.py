"""The workspace of a design: the region of task coordinates that maps and studies cover."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import InvalidDesign
from .numbers import check_finite

__all__ = ["Workspace"]


@dataclass(frozen=True)
class Workspace:
    """A rectangular grid region of task coordinates for maps (SI units).

    ``ranges`` maps a task-coordinate name to ``(low, high)``; ``fixed`` maps the
    remaining coordinates to a value. A ``relative`` workspace gives its ranges as
    offsets from the reference pose (a serial arm's, whose end-effector pose is known
    only once its model is loaded).
    """

    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    fixed: dict[str, float] = field(default_factory=dict)
    relative: bool = False

    def __post_init__(self) -> None:
        for name, (low, high) in self.ranges.items():
            check_finite(f"workspace.{name}", low)
            check_finite(f"workspace.{name}", high)
            if not low < high:
                raise InvalidDesign(f"workspace.{name}", [low, high], "need low < high")
        for name, value in self.fixed.items():
            check_finite(f"workspace.{name}", value)

    def with_ranges(self, ranges: dict[str, tuple[float, float]]) -> Workspace:
        """This region with ``ranges`` (SI) replacing its own; a coordinate given a
        range is no longer fixed."""
        ranges = {name: (float(low), float(high)) for name, (low, high) in ranges.items()}
        fixed = {n: v for n, v in self.fixed.items() if n not in ranges}
        return Workspace(ranges, fixed, self.relative)
