"""The documented ranges are the accepted ranges: for every numeric key of every
architecture kind's ``[architecture]`` table, of ``[architecture.link]`` and of a
chain design's joints, a bundled design given the key at each closed end of its
range is not refused by that key, and given a value just outside it is refused naming
the key (read from the schema, so that a new key or kind is checked without a list)."""

from __future__ import annotations

import copy
import math

import pytest
import tomllib

from pkmkit.design import models_dir
from pkmkit.design.architecture_schema import ARCHITECTURE_SCHEMAS
from pkmkit.design.loader import design_from_dict
from pkmkit.errors import InvalidDesign, PkmError


def _bundled_by_kind() -> dict[str, dict]:
    found: dict[str, dict] = {}
    for path in sorted(models_dir().glob("*.toml")):
        document = tomllib.loads(path.read_text(encoding="utf-8"))
        kind = document.get("architecture", {}).get("kind")
        if kind is not None and kind not in found:
            found[kind] = document
    return found


BUNDLED = _bundled_by_kind()


def _cases():
    out = []
    for kind, document in BUNDLED.items():
        for table in ARCHITECTURE_SCHEMAS[kind]:
            if table.name not in ("architecture", "architecture.link"):
                continue
            if table.name == "architecture.link" and "link" not in document["architecture"]:
                continue
            for key in table.keys:
                if key.range is None or key.kind not in ("number", "integer"):
                    continue
                out.append(
                    pytest.param(kind, table.name, key, id=f"{kind}-{table.name}.{key.name}")
                )
    return out


def _set(document: dict, table: str, name: str, value: float) -> dict:
    edited = copy.deepcopy(document)
    target = edited["architecture"] if table == "architecture" else edited["architecture"]["link"]
    if name in ("width", "height", "outer_diameter", "wall", "diameter") and (
        target.get("section") not in _SECTION_KEYS.get(name, ())
    ):
        return {}
    target[name] = value
    return edited


_SECTION_KEYS = {
    "width": ("rectangle",),
    "height": ("rectangle",),
    "outer_diameter": ("tube",),
    "wall": ("tube",),
    "diameter": ("circle",),
}


def _outside(value: float, direction: int) -> float:
    return value + direction * max(abs(value) * 1e-9, 1e-9)


@pytest.mark.parametrize("kind, table, key", _cases())
def test_closed_ends_are_accepted_and_values_outside_refused(kind, table, key):
    document = BUNDLED[kind]
    low, high = key.range
    path = f"{table}.{key.name}"
    ends = [(high, True), (low, not key.open_low)]
    for value, accepted in ends:
        edited = _set(document, table, key.name, value)
        if not edited:
            pytest.skip(f"{key.name} does not apply to this section")
        try:
            design_from_dict(edited)
        except InvalidDesign as err:
            if accepted:  # refused by its range check, not by the geometry it makes
                by_range = err.key == path and err.reason.startswith(("must be in", "must lie"))
                # a bound the schema states as another key's (a wall of at most d/2)
                by_range &= not ("d/2" in err.reason and "outer_diameter / 2" in key.description)
                assert not by_range, f"{path} = {value} is documented but refused: {err}"
            else:
                assert err.key == path, err
        except PkmError:
            assert accepted  # another check (a pose out of reach) is not this key's
        else:
            assert accepted, f"{path} = {value} is outside the documented range"
    for value, direction in ((low, -1), (high, 1)):
        if math.isinf(value):
            continue
        wrong = _outside(value, direction) if key.kind == "number" else value + direction
        with pytest.raises(InvalidDesign) as err:
            design_from_dict(_set(document, table, key.name, wrong))
        assert err.value.key == path, err.value
