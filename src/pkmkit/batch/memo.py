"""Constants that a kernel derives from a design (first Newton steps, their curvature),
computed once per design object rather than once per chunk of poses: a map calls its
kernel for every chunk, and a design study for every design's workspace.

Designs are frozen but not hashable (they hold dicts and arrays), so the memo is keyed
by the object's identity and holds it weakly: an entry goes when its design does.
"""

from __future__ import annotations

import functools
import weakref
from collections.abc import Callable
from typing import TypeVar

__all__ = ["per_design"]

T = TypeVar("T")
D = TypeVar("D")


def per_design(function: Callable[[D], T]) -> Callable[[D], T]:
    """``function(design)``, memoised by the design's identity (module docstring)."""
    known: dict[int, tuple[weakref.ref, T]] = {}

    @functools.wraps(function)
    def memoised(design):
        entry = known.get(id(design))
        if entry is not None and entry[0]() is design:
            return entry[1]
        key, value = id(design), function(design)
        known[key] = (weakref.ref(design, lambda _: known.pop(key, None)), value)
        return value

    memoised.known = known
    return memoised
