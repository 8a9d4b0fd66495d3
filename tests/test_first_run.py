"""First runs: a compile is announced in one line where it happens (to a terminal), and
the kernels compile once per kind, not per structure."""

from __future__ import annotations

import io
import types

import numpy as np
import pytest

import pkmkit
from pkmkit.batch.compiled import numba_available
from pkmkit.batch.scaffold import announce_compile

pytestmark = pytest.mark.skipif(not numba_available(), reason="needs numba")


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _fake(index, signatures=()):
    cache = types.SimpleNamespace(_cache_file=types.SimpleNamespace(_index_path=str(index)))
    return types.SimpleNamespace(
        signatures=list(signatures), _cache=cache, pkmkit_what="chain", pkmkit_seconds=9.0
    )


def test_a_compile_is_announced_once_to_a_terminal(tmp_path, monkeypatch):
    """No compiled version and no cache file: one line, to a terminal only."""
    terminal = _Terminal()
    monkeypatch.setattr("sys.stderr", terminal)
    announce_compile(_fake(tmp_path / "kernel.nbi"))
    assert terminal.getvalue().count("\n") == 1
    assert terminal.getvalue().startswith("pkmkit: compiling the chain kernel, once")
    (tmp_path / "kernel.nbi").write_bytes(b"")
    announce_compile(_fake(tmp_path / "kernel.nbi"))  # cached on disk: silent
    announce_compile(_fake(tmp_path / "other.nbi", ["(float64,)"]))  # compiled: silent
    assert terminal.getvalue().count("\n") == 1
    piped = io.StringIO()
    monkeypatch.setattr("sys.stderr", piped)
    announce_compile(_fake(tmp_path / "other.nbi"))
    assert piped.getvalue() == ""


def test_the_kernels_cache_where_the_announcement_looks():
    """After a batch, each kernel has a compiled version and numba's index file is where
    announce_compile looks for it; one compiled version serves two structures of leg
    (stewart and hexaglide: different joints, one kernel of closed-form legs)."""
    from pkmkit.batch import closed_lanes

    for name in ("stewart", "hexaglide"):
        design = pkmkit.load_design(name)
        tasks = np.tile(pkmkit.reference_task(design), (4, 1))
        pkmkit.batch_stiffness(design, tasks, engine="kernel")
    compiled = closed_lanes.lanes_kernel
    assert len(compiled.signatures) == 1
    from pathlib import Path

    assert Path(compiled._cache._cache_file._index_path).exists()
