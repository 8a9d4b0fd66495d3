"""Checks of the numbers in a design: each refusal names the key and the value."""

from __future__ import annotations

import math

from ..core.validate import LENGTH_RANGE, in_range, is_real_number
from ..errors import InvalidDesign

__all__ = ["check_finite", "check_positive"]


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
