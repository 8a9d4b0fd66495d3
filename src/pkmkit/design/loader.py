"""Read design TOML files into :class:`~pkmkit.design.rus.RusDesign` objects.

A mechanism is named either by a bundled design (``"rus6"``, a file in ``models/``) or
by the path of a TOML file: a name is a path when it contains a path separator or ends
in ``.toml``, so that a local folder called ``rus6`` never hides the bundled design.
Every key is checked against :mod:`pkmkit.design.schema`; every defect is reported as
:class:`~pkmkit.errors.InvalidDesign` naming the key and the value.
"""

from __future__ import annotations

import difflib
import math
import os
import stat
import sys
from importlib import resources
from pathlib import Path
from typing import Any

from ..core.schema import Checker
from ..errors import InvalidDesign, InvalidParameter, UnknownMechanism
from .architectures import architecture_key, expand_architecture
from .arm import ARMS, arm_design
from .base import Design
from .chain import ChainDesign
from .chain_loader import chain_design_from_dict
from .imported import imported_design
from .parts import common_parts
from .passive_leg import PassiveJoint, PassiveLeg
from .rus import LegDesign, RusDesign
from .schema import RUS_ONLY_TABLES, SCHEMA

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

__all__ = ["MAX_DESIGN_BYTES", "available_designs", "design_from_dict", "load_design", "models_dir"]

MAX_DESIGN_BYTES = 1_000_000
"""Largest accepted design file (bytes)."""

_TABLES = {table.name: table for table in SCHEMA}
_LEG_KEYS = (
    "link1_length",
    "link2_length",
    "beta_deg",
    "branch",
    "base_angle_deg",
    "platform_angle_deg",
)


def models_dir() -> Path:
    """The folder of bundled design files (``models/`` of the source tree)."""
    return Path(str(resources.files("pkmkit.models")))


def available_designs() -> list[str]:
    """Names of the bundled designs."""
    return sorted(path.stem for path in models_dir().glob("*.toml"))


def design_from_dict(
    data: dict[str, Any], source: str | None = None, bundled: bool = False
) -> RusDesign | ChainDesign:
    """Build a validated design from a parsed TOML document.

    ``bundled`` keeps the ``[notes]`` of the bundled designs, which comment on the
    chapter's numbers; in any other file they are checked, then left out, since they
    would be false of a changed copy (say where its numbers come from in
    ``description``).

    Args:
        data: The parsed design file.
        source: The file, for messages.
        bundled: Whether it is one of pkmkit's own files (which keep their notes).
    """
    check = Checker(source, SCHEMA, bundled=bundled)
    if not isinstance(data, dict):
        raise check.fail("<document>", type(data).__name__, "a design is a table of keys")
    if "architecture" in data:
        if "leg" in data:
            raise check.fail(
                "leg", "[[leg]]", "a design gives either an [architecture] or its [[leg]] chains"
            )
        expanded = expand_architecture(data, source)
        try:
            return chain_design_from_dict(expanded, source)
        except InvalidDesign as err:  # named by the key the user wrote
            key = architecture_key(err.key, data)
            if key == err.key:
                raise
            raise InvalidDesign(key, err.value, err.reason, err.source) from err
    if "leg" in data:
        both = sorted(set(data) & set(RUS_ONLY_TABLES))
        if both:
            raise check.fail(
                "leg",
                both,
                "a design gives its legs either as [[leg]] chains or as the R-U-S tables "
                "(geometry, layout, legs, passive_leg), not both",
            )
        return chain_design_from_dict(data, source)
    tops, top = check.top_level(data)
    tables = check.tables(data, tops)
    try:
        return _design(check, top, tables, data.get("passive_leg"))
    except InvalidDesign as err:
        if err.source is None and source is not None:
            raise InvalidDesign(err.key, err.value, err.reason, source) from err
        raise


def _leg_columns(check: Checker, tables: dict[str, dict]) -> dict[str, list]:
    """Expand [layout] and [legs] into one list per leg key, checking lengths."""
    legs, layout = tables["legs"], tables.get("layout")
    columns = {
        key: legs[key] if isinstance(legs[key], list) else [legs[key]]
        for key in _LEG_KEYS
        if legs[key] is not None
    }
    if layout is not None:
        if "base_angle_deg" in columns or "platform_angle_deg" in columns:
            raise check.fail(
                "layout", "[layout]", "give leg angles in [layout] or [legs], not both"
            )
        centres = layout["pair_centres_deg"]
        for key, offset in (("base", "base_offset_deg"), ("platform", "platform_offset_deg")):
            columns[f"{key}_angle_deg"] = [c + s * layout[offset] for c in centres for s in (-1, 1)]
    for key in ("base_angle_deg", "platform_angle_deg"):
        if key not in columns:
            raise check.fail(f"legs.{key}", None, "missing key (or give a [layout])")
    sizes = {key: len(v) for key, v in columns.items() if len(v) != 1}
    if len(set(sizes.values())) > 1:
        raise check.fail("legs", sizes, "leg arrays have inconsistent lengths")
    n_legs = next(iter(sizes.values()), 1)
    expanded = {key: v * n_legs if len(v) == 1 else v for key, v in columns.items()}
    expanded["number"] = list(range(1, n_legs + 1))
    return expanded


def _design(check: Checker, top: dict, tables: dict[str, dict], passive: Any) -> RusDesign:
    columns = _leg_columns(check, tables)
    numbers = columns["number"]
    select = (tables.get("layout") or {}).get("legs")
    if select is not None and (
        len(set(select)) != len(select) or not all(i in numbers for i in select)
    ):
        raise check.fail("layout.legs", select, f"must list distinct leg numbers from {numbers}")
    k_act = tables["stiffness"]["k_act"]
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
    geometry = tables["geometry"]
    return RusDesign(
        name=top["name"],
        base_radius=geometry["base_radius"],
        platform_radius=geometry["platform_radius"],
        legs=legs,
        description=top["description"],
        platform_offset=tuple(geometry["platform_offset"]),
        table_note=(tables.get("notes") or {}).get("table", ""),
        passive_leg=_passive_leg(check, tables, passive),
        source=check.source,
        **common_parts(tables),
    )


def _passive_leg(check: Checker, tables: dict[str, dict], raw: Any) -> PassiveLeg | None:
    if "passive_leg" not in tables:
        return None
    rows = raw.get("joints")
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise check.fail("passive_leg.joints", rows, "must be an array of tables")
    schema = _TABLES["passive_leg.joints"]
    joints = []
    for i, row in enumerate(rows):
        values = check.table(row, schema, f"passive_leg.joints[{i}]")
        values["length"] = 0.0 if values["length"] is None else values["length"]
        joints.append(
            PassiveJoint(**{k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})
        )
    return PassiveLeg(tuple(joints), tuple(tables["passive_leg"]["task_coordinates"]))


def _read(path: Path) -> str:
    """The text of a design file: a regular file of at most MAX_DESIGN_BYTES."""
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode):
            raise InvalidDesign("<file>", str(path), "not a regular file", str(path))
        if info.st_size > MAX_DESIGN_BYTES:
            raise InvalidDesign(
                "<file>", info.st_size, f"larger than {MAX_DESIGN_BYTES} bytes", str(path)
            )
        with path.open("rb") as handle:
            return handle.read(MAX_DESIGN_BYTES + 1).decode("utf-8")
    except UnicodeDecodeError as err:
        raise InvalidDesign(
            "<file>", str(path), f"not UTF-8 text: {err.reason}", str(path)
        ) from err
    except OSError as err:
        raise InvalidDesign("<file>", str(path), f"cannot read: {err.strerror}", str(path)) from err


def _unknown(name: str, is_path: bool) -> UnknownMechanism:
    """The error for a name that is no design: a missing file, a near miss of a bundled
    name, or a file named without its ``.toml``."""
    known = available_designs() + sorted(ARMS)
    shown = name[:200]
    if is_path:
        return UnknownMechanism(shown, known, f"no such file: '{shown}'")
    guess = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    if guess:
        return UnknownMechanism(
            shown, known, f"unknown mechanism '{shown}' (did you mean '{guess[0]}'?)"
        )
    try:
        beside = Path(f"{name}.toml").is_file()
    except OSError:  # a name too long for the file system
        beside = False
    if beside:
        return UnknownMechanism(
            shown,
            known,
            f"unknown mechanism '{shown}': there is a file '{shown}.toml' here; "
            "name a design file with its .toml",
        )
    return UnknownMechanism(shown, known)


def load_design(
    mechanism: str | os.PathLike,
) -> Design:
    """Load a design by bundled name (``"rus6"``), by the name of a serial arm of
    example-robot-data (``"ur5"``, ``"panda"``: :data:`pkmkit.design.arm.ARMS`), by the
    path of a TOML file, or by the path of an Extended-URDF model (``.urdf`` with its
    ``.yaml`` sidecar beside it: :mod:`pkmkit.design.imported`).

    Args:
        mechanism: The bundled name, arm name, or file path (a design file must end in
            ``.toml``).

    Raises:
        UnknownMechanism: for a name that is neither bundled nor a file.
        InvalidDesign: for a file that is not a valid design, naming the key.
    """
    if not isinstance(mechanism, (str, os.PathLike)):
        raise InvalidParameter("mechanism", mechanism, "must be a design name or a file path")
    name = os.fspath(mechanism)
    if not isinstance(name, str) or "\0" in name:
        raise InvalidParameter("mechanism", mechanism, "must be a design name or a file path")
    is_path = (
        isinstance(mechanism, os.PathLike)
        or os.sep in name
        or "/" in name
        or name.endswith(".toml")
    )
    bundled = not is_path and name in available_designs()
    if not is_path and not bundled and name in ARMS:
        return arm_design(name)
    path = models_dir() / f"{name}.toml" if bundled else Path(name)
    if is_path and path.suffix == ".urdf" and path.is_file():
        return imported_design(path)
    try:
        found = bundled or (is_path and path.exists())
    except OSError:  # a name too long for the file system, for one
        found = False
    if not found:
        raise _unknown(name, is_path)
    try:
        data = tomllib.loads(_read(path))
    except (tomllib.TOMLDecodeError, RecursionError) as err:
        reason = str(err).splitlines()[0] if str(err) else "nested too deeply"
        raise InvalidDesign("<file>", str(path), f"not valid TOML: {reason}", str(path)) from err
    return design_from_dict(data, source=str(path), bundled=bundled)
