"""Output folders that are written whole or not at all, and never clobber a user's files.

:func:`output_folder` gives a staging folder beside the target. Everything is written
there; only when the block ends without an error are the files moved into the target
(the whole folder at once when the target does not exist yet). A failure leaves the
target as it was. The target keeps a manifest of the files pkmkit wrote in it
(:data:`MANIFEST`): a file that is not in it is never overwritten unless ``force``.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ..errors import OutputError

__all__ = ["MANIFEST", "output_folder", "write_text"]

MANIFEST = ".pkmkit-manifest.json"
"""File in an output folder listing what pkmkit wrote there."""


def _written_before(target: Path) -> set[str]:
    try:
        names = json.loads((target / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return set()
    return {n for n in names if isinstance(n, str)} if isinstance(names, list) else set()


def _files(folder: Path) -> list[str]:
    return sorted(str(path.relative_to(folder)) for path in folder.rglob("*") if not path.is_dir())


def _check_target(target: Path) -> Path:
    """The nearest existing folder at or above ``target``, which must be writable."""
    try:
        return _writable_anchor(target)
    except OSError as err:  # a name too long, a folder one may not look into
        raise OutputError(str(target), f"cannot write there: {err.strerror or err}") from err


def _writable_anchor(target: Path) -> Path:
    if target.exists() and not target.is_dir():
        raise OutputError(str(target), "exists and is not a folder")
    anchor = target if target.exists() else target.parent
    while not anchor.exists() and anchor != anchor.parent:
        anchor = anchor.parent
    if not anchor.is_dir():
        raise OutputError(str(target), f"{anchor} is not a folder")
    if not os.access(anchor, os.W_OK | os.X_OK):
        raise OutputError(str(target), f"cannot write in {anchor}")
    return anchor


@contextlib.contextmanager
def output_folder(target: str | Path, force: bool = False, own: bool = True) -> Iterator[Path]:
    """Stage the files of ``target`` and move them in when the block succeeds.

    ``own`` marks a folder that pkmkit fills (a report, a model folder): it must be new,
    empty or pkmkit's own (every file in its manifest), which is checked before any work
    is done. Otherwise only the files written are checked, when they are moved in.

    Raises:
        OutputError: if ``target`` is not a folder, is not writable, or holds a file of
            the same name that pkmkit did not write (without ``force``).
    """
    target = Path(target)
    anchor = _check_target(target)
    if own and not force and target.is_dir():
        ours = _written_before(target)
        foreign = [n for n in _files(target) if n not in ours and n != MANIFEST]
        if foreign:
            raise OutputError(
                str(target / foreign[0]),
                "exists and was not written by pkmkit (use --force to overwrite it, or "
                "choose a new folder)",
            )
    try:
        staging = Path(tempfile.mkdtemp(prefix=".pkmkit-staging-", dir=anchor))
    except OSError as err:
        raise OutputError(str(target), f"cannot create it: {err.strerror or err}") from err
    try:
        try:
            yield staging
        except OSError as err:  # the block's own writes: a file name too long, a full disk
            name = Path(err.filename).name if err.filename else ""
            where = str(target / name) if name else str(target)
            raise OutputError(where[:300], f"cannot write it: {err.strerror or err}") from err
        _move_in(staging, target, force)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _move_in(staging: Path, target: Path, force: bool) -> None:
    new = _files(staging)
    ours = _written_before(target) if target.exists() else set()
    clobbered = [n for n in new if (target / n).exists() and n not in ours]
    if clobbered and not force:
        raise OutputError(
            str(target / clobbered[0]),
            "exists and was not written by pkmkit (use --force to overwrite it)",
        )
    try:
        (staging / MANIFEST).write_text(json.dumps(sorted(ours | set(new)), indent=1), "utf-8")
        if not target.exists():
            target.parent.mkdir(parents=True, exist_ok=True)
            os.replace(staging, target)
            return
        for name in [*new, MANIFEST]:
            destination = target / name
            destination.parent.mkdir(parents=True, exist_ok=True)
            os.replace(staging / name, destination)
    except OSError as err:
        raise OutputError(str(target), f"cannot write into it: {err.strerror or err}") from err


def write_text(path: str | Path, text: str, force: bool = False) -> Path:
    """Write one file whole (through :func:`output_folder` on its folder)."""
    path = Path(path)
    if not path.name or path.name in (".", ".."):
        raise OutputError(str(path), "needs a file name")
    with output_folder(path.parent, force, own=False) as staging:
        (staging / path.name).write_text(text, encoding="utf-8")
    return path
