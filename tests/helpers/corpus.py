"""Helpers of the bad-input corpus (tests/test_bad_inputs.py): one Case per input, with
the exception the API must raise and the argv of the same input for the CLI."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pkmkit import InvalidDesign, ModelFileError, analytic_stiffness, load_design, platform_pose
from pkmkit.design import models_dir
from pkmkit.pinocchio import load_model_folder

REPO_MODELS = Path(__file__).resolve().parents[2] / "models"
REFERENCE_POSE = ["0", "0", "0.68", "0", "0", "0"]


@dataclass(frozen=True)
class Case:
    """A bad input: ``api`` must raise ``error``; ``cli`` gives the argv of the same input."""

    id: str
    error: type[Exception]
    needle: str
    api: Callable[[Path], object]
    cli: Callable[[Path], list[str]]
    cli_needle: str | None = None  # where the CLI names the input by its flag instead


def _edited(base: str, old: str, new: str | None, tmp: Path) -> Path:
    """A copy of a bundled design with ``old`` replaced by ``new`` (None: cut from
    ``old`` to the end of the file); of its joint-by-joint fixture where it has one (the
    designs that became architectures)."""
    fixture = Path(__file__).resolve().parents[1] / "fixtures" / "chains" / f"{base}.toml"
    source = fixture if fixture.exists() else models_dir() / f"{base}.toml"
    text = source.read_text(encoding="utf-8")
    assert old in text, old
    path = tmp / f"bad_{base}.toml"
    edited = text[: text.index(old)] if new is None else text.replace(old, new, 1)
    path.write_text(edited, encoding="utf-8")
    return path


def design_case(id_, base, old, new, needle, error=InvalidDesign):
    return Case(
        id_,
        error,
        needle,
        lambda tmp: load_design(_edited(base, old, new, tmp)),
        lambda tmp: ["table", str(_edited(base, old, new, tmp))],
    )


def stiffness_case(id_, error, needle, mechanism, task, k_link=None, extra=(), flag=None):
    """A stiffness request; ``task`` is in CLI units (m, degrees) or a callable giving it."""

    def values():
        return task() if callable(task) else task

    def api(tmp):
        design = load_design(mechanism)
        raw = [float(v) for v in values()]
        si = [
            np.radians(v) if n in ("roll", "pitch", "yaw") else v
            for n, v in zip(design.task_coordinates, raw)
        ] + raw[len(design.task_coordinates) :]
        if "--k-act" in extra:
            design = design.with_actuator_stiffness(float(extra[extra.index("--k-act") + 1]))
        return analytic_stiffness(design, si, None if k_link is None else float(k_link))

    def cli(tmp):
        argv = ["stiffness", mechanism, "--pose", *[str(v) for v in values()], *extra]
        return [*argv, "--k-link", str(k_link)] if k_link is not None else argv

    return Case(id_, error, needle, api, cli, flag)


def _broken_folder(mechanism: str, file: str, edit: Callable[[str], str], tmp: Path) -> Path:
    folder = tmp / f"models_{mechanism}"
    if not folder.exists():
        shutil.copytree(REPO_MODELS / mechanism, folder)
    path = folder / file
    if edit is None:
        path.unlink()
    else:
        path.write_text(edit(path.read_text(encoding="utf-8")), encoding="utf-8")
    return folder


def model_case(id_, mechanism, file, edit, needle, command="check"):
    """A broken model folder, read by ``check`` or by ``stiffness --method pinocchio``."""

    def api(tmp):
        return load_model_folder(load_design(mechanism), _broken_folder(mechanism, file, edit, tmp))

    def cli(tmp):
        folder = str(_broken_folder(mechanism, file, edit, tmp))
        if command == "check":
            return ["check", mechanism, "--models", folder]
        pose = [str(v) for v in platform_pose(load_design(mechanism))[1]]
        return [
            "stiffness",
            mechanism,
            "--method",
            "pinocchio",
            "--models",
            folder,
            "--pose",
            *pose,
        ]

    return Case(id_, ModelFileError, needle, api, cli)
