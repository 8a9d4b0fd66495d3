"""Checks of user-given numbers and options, shared by every layer.

Each check returns the value in its canonical type or raises
:class:`~pkmkit.errors.InvalidParameter` naming the parameter and the value. NumPy
scalars are accepted wherever Python numbers are.
"""

from __future__ import annotations

import math
import numbers
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import InvalidParameter

__all__ = [
    "ANGLE_LIMIT_DEG",
    "LENGTH_RANGE",
    "NAME_PATTERN",
    "STIFFNESS_RANGE",
    "check_option",
    "check_stiffness",
    "finite_vector3",
    "in_range",
    "is_real_number",
]

LENGTH_RANGE = (1e-4, 1e3)
"""Accepted lengths and radii (m): from 0.1 mm to 1 km."""

STIFFNESS_RANGE = (1e-3, 1e16)
"""Accepted joint stiffness (N·m/rad, or N/m): the range over which the results are
checked against a 50-digit reference (tests/test_precision.py)."""

ANGLE_LIMIT_DEG = 1e4
"""Largest accepted magnitude of an angle given in degrees."""

NAME_PATTERN = re.compile(r"[A-Za-z0-9_-]{1,64}")
"""Design names: they become file and folder names."""


def in_range(value: float, bounds: tuple[float, float] | None) -> bool:
    """True when ``value`` is finite and within the closed interval ``bounds``."""
    if not math.isfinite(value):
        return False
    return bounds is None or bounds[0] <= value <= bounds[1]


def is_real_number(value: Any) -> bool:
    """True for int, float and NumPy real scalars; False for bool and anything else."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def finite_vector3(value: Any) -> np.ndarray | None:
    """``value`` as a float array of shape (3,) if it is 3 finite numbers, else None."""
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return None
    return array if array.shape == (3,) and np.all(np.isfinite(array)) else None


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
    low, high = STIFFNESS_RANGE
    if not in_range(value, STIFFNESS_RANGE):
        raise InvalidParameter(name, value, f"stiffness must lie in {low:g} … {high:g} {unit}")
    return float(value)


def check_option(name: str, value: Any, options: Sequence[str]) -> str:
    """Return ``value`` if it is one of ``options`` (the values of a ``Literal``)."""
    if not isinstance(value, str) or value not in options:
        raise InvalidParameter(name, value, f"must be one of {', '.join(options)}")
    return value


FLAG_LIMIT_RANGE = (1.0, 1e12)
"""Condition numbers above which a result may be flagged: (1, 1e12]. Every condition
number is at least 1, and past 1e12 a result is refused as singular."""


def check_flag_limit(name: str, value: Any) -> float:
    """``value`` as a condition-number limit in (1, 1e12].

    Args:
        name: The option or argument, for the message.
        value: The limit.

    Raises:
        InvalidParameter: for anything else (NaN, 0, negative, past 1e12).
    """
    low, high = FLAG_LIMIT_RANGE
    if not is_real_number(value) or not (low < value <= high):
        raise InvalidParameter(
            name, value, f"a condition-number limit must lie in ({low:g}, {high:g}]"
        )
    return float(value)


def real_array(name: str, values: Any, unit: str) -> np.ndarray:
    """``values`` as a float array, if they are real numbers (Python or NumPy): strings,
    booleans and complex numbers are refused rather than converted.

    Args:
        name: The argument, for the message.
        values: A number, or nested sequences or an array of them.
        unit: Their unit, for the message.

    Raises:
        InvalidParameter: for anything but real numbers.
    """
    raw = values if isinstance(values, np.ndarray) else np.asarray(values, dtype=object)
    if raw.dtype.kind in "bcSUO" and not all(is_real_number(v) for v in raw.ravel().tolist()):
        raise InvalidParameter(name, values, f"must be real numbers ({unit})")
    try:
        return np.asarray(values, dtype=float)
    except (TypeError, ValueError) as err:
        raise InvalidParameter(
            name, type(values).__name__, f"must be real numbers ({unit})"
        ) from err
