"""The loop-closure sidecar of an assembled model, in the YAML convention of Gepetto's
example-parallel-robots: ``closed_loop`` (pairs of frames), ``type`` (``3d``/``6d``),
``name_mot`` (the actuated joints), plus ``name_virtual`` (pkmkit's virtual joints)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from ..errors import ModelFileError
from .models import read_model_file

__all__ = [
    "Sidecar",
    "check_sidecar",
    "joint_velocity_indices",
    "load_sidecar",
    "parse_sidecar",
]


@dataclass(frozen=True)
class Sidecar:
    """Loop closures of an assembled model (example-parallel-robots' YAML convention)."""

    closed_loop: tuple[tuple[str, str], ...]
    types: tuple[str, ...]
    motors: tuple[str, ...]
    virtual: tuple[str, ...] = ()


MAX_SIDECAR_BYTES = 1_000_000
"""Largest accepted sidecar (bytes)."""


def plain_yaml(text: str, source: str):
    """The YAML document, parsed safely: anchors and aliases (the "billion laughs"
    expansion) are refused before anything is built."""
    if len(text) > MAX_SIDECAR_BYTES:
        raise ModelFileError(source, f"sidecar larger than {MAX_SIDECAR_BYTES} bytes")
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                raise ModelFileError(source, "YAML anchors and aliases are not accepted")
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise ModelFileError(source, f"not valid YAML: {str(err).splitlines()[0]}") from err
    except RecursionError as err:
        raise ModelFileError(source, "not valid YAML: nested too deeply") from err


def _names(data: dict, key: str, source: str) -> list:
    """The optional list of joint names under ``key`` (absent or empty: none)."""
    value = data.get(key) or []
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ModelFileError(source, f"key '{key}' must be a list of joint names, not {value!r}")
    return value


def parse_sidecar(text: str, source: str = "<string>") -> Sidecar:
    """Parse and check a sidecar: ``closed_loop`` pairs, one ``type`` each, ``name_mot``."""
    data = plain_yaml(text, source)
    if not isinstance(data, dict):
        raise ModelFileError(source, "sidecar must be a mapping")
    for key in ("closed_loop", "type", "name_mot"):
        if not isinstance(data.get(key), list):
            raise ModelFileError(source, f"key '{key}' missing or not a list")
    pairs = data["closed_loop"]
    if not all(
        isinstance(p, list) and len(p) == 2 and all(isinstance(n, str) for n in p) for p in pairs
    ):
        raise ModelFileError(source, "each 'closed_loop' entry must be a pair of frame names")
    types = [str(t).lower() for t in data["type"]]
    if len(types) != len(pairs) or any(t not in ("3d", "6d") for t in types):
        raise ModelFileError(
            source,
            f"'type' must give '3d' or '6d' for each of the "
            f"{len(pairs)} closures, got {data['type']!r}",
        )
    return Sidecar(
        closed_loop=tuple((a, b) for a, b in pairs),
        types=tuple(types),
        motors=tuple(str(m) for m in data["name_mot"]),
        virtual=tuple(str(m) for m in _names(data, "name_virtual", source)),
    )


def load_sidecar(path: str | Path) -> Sidecar:
    """Read a sidecar file (see :func:`parse_sidecar`)."""
    return parse_sidecar(read_model_file(path, MAX_SIDECAR_BYTES), str(path))


def check_sidecar(model: pin.Model, sidecar: Sidecar, source: str = "<string>") -> None:
    """Check that every frame and motor the sidecar names exists in ``model``."""
    for pair in sidecar.closed_loop:
        for name in pair:
            if not model.existFrame(name):
                raise ModelFileError(source, f"closure frame '{name}' is not in the model")
    for name in (*sidecar.motors, *sidecar.virtual):
        if not model.existJointName(name):
            raise ModelFileError(source, f"joint '{name}' is not in the model")


def joint_velocity_indices(model: pin.Model, names: list[str]) -> np.ndarray:
    """Velocity indices of the named 1-dof joints."""
    return np.array([model.joints[model.getJointId(n)].idx_v for n in names], dtype=int)
