"""Checks of user-given numbers and options, shared by every layer.

Each check returns the value in its canonical type or raises
:class:`~pkmkit.errors.InvalidParameter` naming the parameter and the value. NumPy
scalars are accepted wherever Python numbers are.
"""

from __future__ import annotations

import math
import numbers
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InvalidParameter

__all__ = [
    "ANGLE_LIMIT_DEG",
    "LENGTH_RANGE",
    "NAME_PATTERN",
    "STIFFNESS_RANGE",
    "check_band",
    "check_count",
    "check_flag_limit",
    "check_option",
    "check_path",
    "check_point",
    "check_ratio",
    "check_stiffness",
    "finite_vector3",
    "in_range",
    "is_real_number",
    "real_array",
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
"""Condition-number limits, to flag a result or to refuse a pose as singular: (1, 1e12].
Every condition number is at least 1, and past 1e12 a dimensionless condition number
leaves fewer than four digits of a double."""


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


def check_count(name: str, value: Any, high: int = 10**6, low: int = 1) -> int:
    """``value`` as a count: an integer in ``low`` … ``high`` (a bool, a float such as
    3.0 or a string is refused, not rounded).

    Args:
        name: The option or argument, for the message.
        value: The count.
        high: The largest accepted count.
        low: The smallest accepted count.

    Raises:
        InvalidParameter: for anything else.
    """
    integer = isinstance(value, numbers.Integral) and not isinstance(value, bool)
    if not integer or not low <= value <= high:
        raise InvalidParameter(name, value, f"must be an integer in {low} … {high}")
    return int(value)


def check_band(name: str, value: Any, unit: str = "Hz") -> tuple[float, float]:
    """``value`` as a band (low, high): two finite real numbers with 0 < low < high.

    Args:
        name: The option or argument, for the message.
        value: A pair of numbers.
        unit: Their unit, for the message.

    Raises:
        InvalidParameter: for anything else.
    """
    pair = value.tolist() if isinstance(value, np.ndarray) else value
    if (
        isinstance(pair, (str, bytes))
        or not isinstance(pair, Sequence)
        or len(pair) != 2
        or not all(is_real_number(v) for v in pair)
    ):
        raise InvalidParameter(name, value, f"must be two numbers (low, high) in {unit}")
    low, high = float(pair[0]), float(pair[1])
    if not (math.isfinite(low) and math.isfinite(high) and 0 < low < high):
        raise InvalidParameter(name, value, f"need two finite numbers 0 < low < high ({unit})")
    return low, high


def check_ratio(name: str, value: Any, what: str = "damping ratio") -> float:
    """``value`` as a ratio in [0, 1), such as a modal damping ratio ζ.

    Args:
        name: The option or argument, for the message.
        value: The ratio.
        what: What it is, for the message.

    Raises:
        InvalidParameter: for anything else (a string, NaN, negative, 1 or more).
    """
    if not is_real_number(value) or not 0 <= value < 1:
        raise InvalidParameter(name, value, f"a {what} must be a number in [0, 1)")
    return float(value)


def check_point(name: str, value: Any, unit: str = "m") -> np.ndarray:
    """``value`` as a point: three finite real numbers (float array of shape (3,)).

    Args:
        name: The option or argument, for the message.
        value: Three numbers.
        unit: Their unit, for the message.

    Raises:
        InvalidParameter: for anything else (a string, two numbers, NaN).
    """
    if isinstance(value, (str, bytes)):
        raise InvalidParameter(name, value, f"must be three finite numbers ({unit})")
    array = real_array(name, value, unit)
    if array.shape != (3,) or not np.all(np.isfinite(array)):
        raise InvalidParameter(name, value, f"must be three finite numbers ({unit})")
    return array


def check_path(name: str, value: Any) -> Path:
    """``value`` as a file or folder path: a non-empty string or ``os.PathLike``.

    Args:
        name: The argument, for the message.
        value: The path.

    Raises:
        InvalidParameter: for anything else (None, a number).
    """
    if not isinstance(value, (str, os.PathLike)) or not str(value).strip():
        raise InvalidParameter(name, value, "must be a path (a non-empty string or a Path)")
    return Path(value)
