"""The per-design memo of the kernels' constants."""

from __future__ import annotations

import gc

from pkmkit import load_design
from pkmkit.batch.memo import per_design


def test_per_design_memo_is_by_identity_and_weak():
    calls = []

    @per_design
    def constant(design):
        calls.append(design.name)
        return object()

    first, second = load_design("rus5p"), load_design("rus5p")
    assert constant(first) is constant(first)
    assert constant(second) is not constant(first)  # equal designs, other objects
    assert calls == ["rus5p", "rus5p"] and len(constant.known) == 2
    del first, second
    gc.collect()
    assert constant.known == {}
