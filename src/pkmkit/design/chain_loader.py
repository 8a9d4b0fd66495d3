"""Chain designs from parsed design files (the ``[[leg]]`` format of
:data:`pkmkit.design.schema.CHAIN_SCHEMA`)."""

from __future__ import annotations

import math
from typing import Any

from ..core.schema import Checker
from ..errors import InvalidDesign
from .beam import Beam
from .chain import Chain, ChainDesign, ChainJoint
from .parts import common_parts
from .schema import CHAIN_SCHEMA, RUS_ONLY_TABLES

__all__ = ["chain_design_from_dict"]

_TABLES = {table.name: table for table in CHAIN_SCHEMA}


def _rows(check: Checker, value: Any, path: str) -> list[dict]:
    if not isinstance(value, list) or not value or not all(isinstance(r, dict) for r in value):
        raise check.fail(path, value, "must be a non-empty array of tables")
    return value


def chain_design_from_dict(data: dict[str, Any], source: str | None = None) -> ChainDesign:
    """Build a validated chain design from a parsed TOML document."""
    check = Checker(source, CHAIN_SCHEMA)
    for key in RUS_ONLY_TABLES:
        if key in data:
            raise check.fail(
                key, "…", "belongs to the R-U-S family; a chain design gives its legs as [[leg]]"
            )
    names, top = check.top_level(data)
    tables = check.tables(data, [name for name in names if name != "leg"])
    legs = []
    for i, row in enumerate(_rows(check, data.get("leg"), "leg")):
        path = f"leg[{i}]"
        head = check.table(
            {k: v for k, v in row.items() if k not in ("joints", "beams")}, _TABLES["leg"], path
        )
        joints = []
        for k, joint in enumerate(_rows(check, row.get("joints"), f"{path}.joints")):
            where = f"{path}.joints[{k}]"
            values = check.table(joint, _TABLES["leg.joints"], where)
            if values["type"] == "revolute":  # readings in degrees in the file
                values["home"] = math.radians(values["home"])
                if values["range"] is not None:
                    values["range"] = [math.radians(v) for v in values["range"]]
            if values["cone"] is not None:
                values["cone"] = math.radians(values["cone"])

            try:
                joints.append(
                    ChainJoint(
                        **{n: tuple(v) if isinstance(v, list) else v for n, v in values.items()}
                    )
                )
            except InvalidDesign as err:
                key = err.key.rsplit(".", 1)[-1]
                raise check.fail(f"{where}.{key}", joint.get(key), err.reason) from err
        beams = _beams(check, row.get("beams", []), path)
        legs.append(Chain(head["name"], with_beam_joints(joints, beams, path), beams))
    return ChainDesign(
        name=top["name"],
        task_coordinates=tuple(top["task_coordinates"]),
        k_act=tables["stiffness"]["k_act"],
        legs=tuple(legs),
        description=top["description"],
        source=source,
        **common_parts(tables),
    )


def _beams(check: Checker, rows: Any, path: str) -> tuple[Beam, ...]:
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise check.fail(f"{path}.beams", rows, "must be an array of tables")
    beams = []
    for b, row in enumerate(rows):
        where = f"{path}.beams[{b}]"
        values = check.table(row, _TABLES["leg.beams"], where)
        if (values["G"] is None) == (values["nu"] is None):
            raise check.fail(f"{where}.G", values["G"], "give the shear modulus G or nu, once")
        G = values["G"] or values["E"] / (2 * (1 + values["nu"]))
        dimensions = tuple(
            (n, values[n])
            for n in ("outer_diameter", "wall", "diameter", "width", "height", "A", "Iy", "Iz", "J")
            if values[n] is not None
        )
        try:
            beams.append(
                Beam(
                    name=values["name"],
                    after=values["after"],
                    start=tuple(values["start"]),
                    end=tuple(values["end"]),
                    E=values["E"],
                    G=G,
                    density=values["density"],
                    section=values["section"],
                    dimensions=dimensions,
                    y_axis=None if values["y_axis"] is None else tuple(values["y_axis"]),
                    theory=values["theory"],
                )
            )
        except InvalidDesign as err:
            raise check.fail(
                err.key.replace("beams[", f"{path}.beams["), err.value, err.reason
            ) from err
    return tuple(beams)


def with_beam_joints(
    joints: list[ChainJoint], beams: tuple[Beam, ...], path: str = "leg"
) -> tuple[ChainJoint, ...]:
    """``joints`` with each beam's six midpoint springs (virtual joints named
    ``<beam>_tx`` … ``<beam>_rz``) inserted after the joint it follows."""
    names = [j.name for j in joints]
    out = list(joints)
    for beam in beams:
        if beam.after not in names:
            raise InvalidDesign(
                f"{path}.beams[{beam.name}].after", beam.after, f"not a joint of the leg: {names}"
            )
        springs = [
            ChainJoint(
                f"{beam.name}_{suffix}", kind, tuple(axis), tuple(location), "virtual", stiffness
            )
            for suffix, kind, axis, location, stiffness in beam.midpoint_springs()
        ]
        at = next(i for i, j in enumerate(out) if j.name == beam.after) + 1
        while at < len(out) and out[at].name.rsplit("_", 1)[0] in {b.name for b in beams}:
            at += 1  # after the springs of an earlier beam on the same joint
        out[at:at] = springs
    return tuple(out)
