"""Checks of user-given numbers and options, shared by every layer.

Each check returns the value in its canonical type or raises
:class:`~pkmkit.errors.InvalidParameter` naming the parameter and the value. NumPy
scalars are accepted wherever Python numbers are.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any

from .errors import InvalidParameter

__all__ = ["check_option", "check_stiffness", "is_real_number"]


def is_real_number(value: Any) -> bool:
    """True for int, float and NumPy real scalars; False for bool and anything else."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def check_stiffness(
    name: str, value: float | None, allow_none: bool = False, unit: str = "N·m/rad"
) -> float | None:
    """Return ``value`` as a float if it is a positive finite stiffness, else raise.

    ``None`` (rigid) is accepted only when ``allow_none``.
    """
    if value is None and allow_none:
        return None
    if not is_real_number(value):
        raise InvalidParameter(name, value, f"must be a number ({unit})")
    if not math.isfinite(value) or value <= 0:
        raise InvalidParameter(name, value, f"stiffness must be positive and finite ({unit})")
    return float(value)


def check_option(name: str, value: Any, options: Sequence[str]) -> str:
    """Return ``value`` if it is one of ``options`` (the values of a ``Literal``)."""
    if not isinstance(value, str) or value not in options:
        raise InvalidParameter(name, value, f"must be one of {', '.join(options)}")
    return value
