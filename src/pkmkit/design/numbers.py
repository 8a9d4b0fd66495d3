"""Checks of the numbers in a design: each refusal names the key and the value."""

from __future__ import annotations

import math

from ..core.validate import LENGTH_RANGE, in_range, is_real_number
from ..errors import InvalidDesign

__all__ = [
    "MAX_MACHINE_SPAN",
    "MIN_MACHINE_SPAN",
    "check_finite",
    "check_positive",
    "size_warning",
]


def check_positive(
    key: str, value: float, source: str | None = None, bounds: tuple[float, float] = LENGTH_RANGE
) -> None:
    """Refuse anything but a positive finite number within ``bounds`` (lengths by default).

    Raises:
        InvalidDesign: naming ``key`` and the value.
    """
    if not is_real_number(value):
        raise InvalidDesign(key, value, "must be a number", source)
    if not math.isfinite(value) or value <= 0.0:
        raise InvalidDesign(key, value, "must be positive and finite", source)
    if not in_range(value, bounds):
        raise InvalidDesign(key, value, f"must lie in {bounds[0]:g} … {bounds[1]:g}", source)


def check_finite(key: str, value: float, source: str | None = None) -> None:
    """Refuse anything but a finite real number.

    Raises:
        InvalidDesign: naming ``key`` and the value.
    """
    if not is_real_number(value):
        raise InvalidDesign(key, value, "must be a number", source)
    if not math.isfinite(value):
        raise InvalidDesign(key, value, "must be finite", source)


MAX_MACHINE_SPAN = 50.0
"""Above this span (m) a machine is implausible: parallel machines of every kind, the
largest telescope hexapods included, are smaller, and a design written in millimetres is
1000 times too large."""
MIN_MACHINE_SPAN = 5e-3
"""Below this span (m) a machine is implausible too (a design written in km, or a
micro-positioner given in the wrong unit)."""


def size_warning(span: float, tool_point) -> str | None:
    """One line on an implausible size, or None: a machine spanning more than
    :data:`MAX_MACHINE_SPAN` or less than :data:`MIN_MACHINE_SPAN`, or a tool point
    farther from the platform centre than the machine is wide (``span``, m)."""
    if not MIN_MACHINE_SPAN <= span <= MAX_MACHINE_SPAN:
        return (
            f"implausible size: the machine spans {span:.4g} m (lengths are in metres; "
            f"written in {'millimetres' if span > MAX_MACHINE_SPAN else 'another unit'}?)"
        )
    reach = math.sqrt(sum(float(v) ** 2 for v in tool_point))
    if reach > span:
        return (
            f"implausible tool: its point is {reach:.4g} m from the platform centre, "
            f"farther than the machine is wide ({span:.4g} m; lengths are in metres)"
        )
    return None
