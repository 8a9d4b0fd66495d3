"""Chain designs from parsed design files (the ``[[leg]]`` format of
:data:`pkmkit.design.schema.CHAIN_SCHEMA`)."""

from __future__ import annotations

import math
from typing import Any

from ..errors import InvalidDesign
from ..spatial.pose import Pose
from .beam import Beam
from .chain import Chain, ChainDesign, ChainJoint
from .checker import Checker
from .inertia import PlatformMass
from .schema import CHAIN_SCHEMA, RUS_ONLY_TABLES
from .tool import Tool
from .workspace import Workspace

__all__ = ["chain_design_from_dict"]

_TABLES = {table.name: table for table in CHAIN_SCHEMA}


def _rows(check: Checker, value: Any, path: str) -> list[dict]:
    if not isinstance(value, list) or not value or not all(isinstance(r, dict) for r in value):
        raise check.fail(path, value, "must be a non-empty array of tables")
    return value


def chain_design_from_dict(data: dict[str, Any], source: str | None = None) -> ChainDesign:
    """Build a validated chain design from a parsed TOML document."""
    check = Checker(source, False, CHAIN_SCHEMA)
    for key in RUS_ONLY_TABLES:
        if key in data:
            raise check.fail(
                key, "…", "belongs to the R-U-S family; a chain design gives its legs as [[leg]]"
            )
    _, top = check.top_level(data)
    pose = check.table(
        data.get("reference_pose") or _missing(check, "reference_pose"),
        _TABLES["reference_pose"],
        "reference_pose",
    )
    stiffness = check.table(
        data.get("stiffness") or _missing(check, "stiffness"), _TABLES["stiffness"], "stiffness"
    )
    workspace = check.table(data.get("workspace", {}), _TABLES["workspace"], "workspace")
    tool = check.table(data["tool"], _TABLES["tool"], "tool") if "tool" in data else None
    mass = None
    if "platform_mass" in data:
        mass = check.table(data["platform_mass"], _TABLES["platform_mass"], "platform_mass")
    legs = []
    for i, row in enumerate(_rows(check, data.get("leg"), "leg")):
        path = f"leg[{i}]"
        head = check.table(
            {k: v for k, v in row.items() if k not in ("joints", "beams")}, _TABLES["leg"], path
        )
        joints = []
        for k, joint in enumerate(_rows(check, row.get("joints"), f"{path}.joints")):
            values = check.table(joint, _TABLES["leg.joints"], f"{path}.joints[{k}]")
            joints.append(
                ChainJoint(**{n: tuple(v) if isinstance(v, list) else v for n, v in values.items()})
            )
        beams = _beams(check, row.get("beams", []), path)
        legs.append(Chain(head["name"], with_beam_joints(joints, beams, path), beams))
    return ChainDesign(
        name=top["name"],
        task_coordinates=tuple(top["task_coordinates"]),
        reference_pose=Pose.from_xyz_rpy(*pose["position"], *map(math.radians, pose["rpy_deg"])),
        k_act=stiffness["k_act"],
        legs=tuple(legs),
        description=top["description"],
        workspace=Workspace(
            ranges={k: tuple(v) for k, v in workspace.items() if isinstance(v, list)},
            fixed={k: v for k, v in workspace.items() if not isinstance(v, list)},
        ),
        tool=Tool.from_table(tool),
        platform_mass=PlatformMass.from_table(mass),
        source=source,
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


def _missing(check: Checker, table: str):
    raise check.fail(table, None, "missing table")
