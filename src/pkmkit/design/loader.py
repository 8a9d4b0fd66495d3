"""Read design TOML files into :class:`~pkmkit.design.machine.MachineDesign` objects.

A mechanism is named either by a bundled design (``"rus6"``, a file in ``models/``)
or by the path of a TOML file. Every defect of the file is reported as
:class:`~pkmkit.errors.InvalidDesign` naming the key and the value.
"""

from __future__ import annotations

import math
import sys
from importlib import resources
from pathlib import Path
from typing import Any

from ..errors import InvalidDesign, UnknownMechanism
from ..pose import Pose
from .machine import LegDesign, MachineDesign, Workspace
from .passive_leg import PassiveJoint, PassiveLeg

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

__all__ = ["available_designs", "design_from_dict", "load_design", "models_dir"]

_LEG_KEYS = {
    "link1_length": float,
    "link2_length": float,
    "beta_deg": float,
    "branch": int,
    "base_angle_deg": float,
    "platform_angle_deg": float,
}


def models_dir() -> Path:
    """The folder of bundled design files (``models/`` of the source tree)."""
    return Path(str(resources.files("pkmkit.models")))


def available_designs() -> list[str]:
    """Names of the bundled designs."""
    return sorted(path.stem for path in models_dir().glob("*.toml"))


class _Reader:
    """Typed access to a parsed TOML document, raising InvalidDesign with key paths."""

    def __init__(self, data: dict[str, Any], source: str | None) -> None:
        self.data = data
        self.source = source

    def fail(self, key: str, value: Any, reason: str) -> InvalidDesign:
        return InvalidDesign(key, value, reason, self.source)

    def table(self, key: str, required: bool = True) -> dict[str, Any]:
        value = self.data.get(key)
        if value is None:
            if required:
                raise self.fail(key, None, "missing table")
            return {}
        if not isinstance(value, dict):
            raise self.fail(key, value, "must be a table")
        return value

    def number(self, table: dict[str, Any], key: str, path: str) -> float:
        if key not in table:
            raise self.fail(path, None, "missing key")
        value = table[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(path, value, f"must be a number, not {type(value).__name__}")
        if not math.isfinite(value):
            raise self.fail(path, value, "must be finite")
        return float(value)

    def positive(self, table: dict[str, Any], key: str, path: str) -> float:
        value = self.number(table, key, path)
        if value <= 0:
            raise self.fail(path, value, "must be positive and finite")
        return value

    def numbers(self, table: dict[str, Any], key: str, path: str, size: int | None) -> list:
        if key not in table:
            raise self.fail(path, None, "missing key")
        value = table[key]
        if not isinstance(value, list):
            raise self.fail(path, value, "must be an array of numbers")
        for item in value:
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                raise self.fail(path, value, "must be an array of numbers")
            if not math.isfinite(item):
                raise self.fail(path, value, "entries must be finite")
        if size is not None and len(value) != size:
            raise self.fail(path, value, f"must have {size} entries, has {len(value)}")
        return [float(item) for item in value]


def _leg_columns(reader: _Reader) -> dict[str, list]:
    """Expand [layout] and [legs] into one list per leg key, checking lengths."""
    legs = reader.table("legs")
    layout = reader.table("layout", required=False)
    columns: dict[str, list] = {}
    if layout:
        if "base_angle_deg" in legs or "platform_angle_deg" in legs:
            raise reader.fail("layout", layout, "give leg angles in [layout] or [legs], not both")
        centres = reader.numbers(layout, "pair_centres_deg", "layout.pair_centres_deg", None)
        base_offset = reader.number(layout, "base_offset_deg", "layout.base_offset_deg")
        platform_offset = reader.number(layout, "platform_offset_deg", "layout.platform_offset_deg")
        # Leg 2j+1 sits at c - offset and leg 2j+2 at c + offset (docs/design-notes.md).
        columns["base_angle_deg"] = [c + s * base_offset for c in centres for s in (-1, 1)]
        columns["platform_angle_deg"] = [c + s * platform_offset for c in centres for s in (-1, 1)]
    unknown = set(legs) - set(_LEG_KEYS) - {"number"}
    if unknown:
        raise reader.fail(f"legs.{sorted(unknown)[0]}", legs[sorted(unknown)[0]], "unknown key")
    for key, kind in _LEG_KEYS.items():
        if key not in legs:
            if key in columns:
                continue
            if key == "beta_deg":
                columns[key] = [0.0]
                continue
            raise reader.fail(f"legs.{key}", None, "missing key")
        value = legs[key]
        items = value if isinstance(value, list) else [value]
        for item in items:
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                raise reader.fail(f"legs.{key}", value, f"must be a {kind.__name__} or an array")
            if kind is int and not isinstance(item, int):
                raise reader.fail(f"legs.{key}", value, "must be an integer (+1 or -1)")
            if not math.isfinite(item):
                raise reader.fail(f"legs.{key}", value, "must be finite")
        columns[key] = items
    sizes = {key: len(v) for key, v in columns.items() if len(v) != 1}
    if len(set(sizes.values())) > 1:
        raise reader.fail("legs", sizes, "leg arrays have inconsistent lengths")
    n_legs = next(iter(sizes.values()), 1)
    expanded = {key: v * n_legs if len(v) == 1 else v for key, v in columns.items()}
    expanded["number"] = list(range(1, n_legs + 1))
    return expanded


def design_from_dict(data: dict[str, Any], source: str | None = None) -> MachineDesign:
    """Build a validated design from a parsed TOML document."""
    reader = _Reader(data, source)
    try:
        return _design(reader)
    except InvalidDesign as err:
        if err.source is None and source is not None:
            raise InvalidDesign(err.key, err.value, err.reason, source) from err
        raise


def _design(reader: _Reader) -> MachineDesign:
    data = reader.data
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise reader.fail("name", name, "must be a non-empty string")
    geometry = reader.table("geometry")
    base_radius = reader.positive(geometry, "base_radius", "geometry.base_radius")
    platform_radius = reader.positive(geometry, "platform_radius", "geometry.platform_radius")
    offset = (0.0, 0.0, 0.0)
    if "platform_offset" in geometry:
        offset = tuple(reader.numbers(geometry, "platform_offset", "geometry.platform_offset", 3))
    stiffness = reader.table("stiffness")
    k_act = reader.positive(stiffness, "k_act", "stiffness.k_act")
    columns = _leg_columns(reader)
    select = reader.table("layout", required=False).get("legs")
    numbers = columns["number"]
    valid = isinstance(select, list) and all(
        isinstance(i, int) and not isinstance(i, bool) and i in numbers for i in select
    )
    if select is not None and not valid:
        raise reader.fail("layout.legs", select, f"must list leg numbers from {numbers}")
    legs = tuple(
        LegDesign(
            number=numbers[i],
            base_angle=math.radians(columns["base_angle_deg"][i]),
            platform_angle=math.radians(columns["platform_angle_deg"][i]),
            beta=math.radians(columns["beta_deg"][i]),
            branch=columns["branch"][i],
            link1_length=columns["link1_length"][i],
            link2_length=columns["link2_length"][i],
            actuator_stiffness=k_act,
        )
        for i in [n - 1 for n in (select or numbers)]
    )
    pose_table = reader.table("reference_pose")
    position = reader.numbers(pose_table, "position", "reference_pose.position", 3)
    rpy = reader.numbers(pose_table, "rpy_deg", "reference_pose.rpy_deg", 3)
    pose = Pose.from_xyz_rpy(*position, *(math.radians(a) for a in rpy))
    return MachineDesign(
        name=name,
        base_radius=base_radius,
        platform_radius=platform_radius,
        legs=legs,
        reference_pose=pose,
        description=str(data.get("description", "")),
        workspace=_workspace(reader),
        platform_offset=offset,
        table_note=_note(reader),
        passive_leg=_passive_leg(reader),
        source=reader.source,
    )


def _workspace(reader: _Reader) -> Workspace:
    table = reader.table("workspace", required=False)
    ranges, fixed = {}, {}
    for key, value in table.items():
        if isinstance(value, list):
            ranges[key] = tuple(reader.numbers(table, key, f"workspace.{key}", 2))
        else:
            fixed[key] = reader.number(table, key, f"workspace.{key}")
    return Workspace(ranges=ranges, fixed=fixed)


_JOINT_KEYS = {"name", "type", "axis", "location", "role", "length"}


def _passive_leg(reader: _Reader) -> PassiveLeg | None:
    table = reader.table("passive_leg", required=False)
    if not table:
        return None
    tasks = table.get("task_coordinates")
    if not isinstance(tasks, list) or not all(isinstance(t, str) for t in tasks):
        raise reader.fail("passive_leg.task_coordinates", tasks, "must be an array of names")
    rows = table.get("joints")
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise reader.fail("passive_leg.joints", rows, "must be an array of tables")
    joints = []
    for i, row in enumerate(rows):
        path = f"passive_leg.joints[{i}]"
        unknown = set(row) - _JOINT_KEYS
        if unknown:
            raise reader.fail(
                f"{path}.{sorted(unknown)[0]}", row[sorted(unknown)[0]], "unknown key"
            )
        for key in ("name", "type", "role"):
            if not isinstance(row.get(key), str):
                raise reader.fail(f"{path}.{key}", row.get(key), "missing or not a string")
        axis = reader.numbers(row, "axis", f"{path}.axis", 3)
        location = reader.numbers(row, "location", f"{path}.location", 3)
        length = reader.positive(row, "length", f"{path}.length") if "length" in row else 0.0
        joints.append(
            PassiveJoint(
                row["name"], row["type"], tuple(axis), tuple(location), row["role"], length
            )
        )
    return PassiveLeg(tuple(joints), tuple(tasks))


def _note(reader: _Reader) -> str:
    notes = reader.table("notes", required=False)
    note = notes.get("table", "")
    if not isinstance(note, str):
        raise reader.fail("notes.table", note, "must be a string")
    return note


def load_design(mechanism: str | Path) -> MachineDesign:
    """Load a design by bundled name (``"rus6"``) or by the path of a TOML file."""
    path = Path(mechanism)
    if path.suffix != ".toml" and not path.exists():
        candidate = models_dir() / f"{mechanism}.toml"
        if not candidate.is_file():
            raise UnknownMechanism(str(mechanism), available_designs())
        path = candidate
    if not path.is_file():
        raise UnknownMechanism(str(mechanism), available_designs())
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as err:
        raise InvalidDesign("<file>", str(path), f"not valid TOML: {err}", str(path)) from err
    return design_from_dict(data, source=str(path))
