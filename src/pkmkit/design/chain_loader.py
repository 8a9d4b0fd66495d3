"""Chain designs from parsed design files (the ``[[leg]]`` format of
:data:`pkmkit.design.schema.CHAIN_SCHEMA`)."""

from __future__ import annotations

import math
from typing import Any

from ..pose import Pose
from .chain import Chain, ChainDesign, ChainJoint
from .checker import Checker
from .machine import Workspace
from .schema import CHAIN_SCHEMA, RUS_ONLY_TABLES
from .tool import Tool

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
    legs = []
    for i, row in enumerate(_rows(check, data.get("leg"), "leg")):
        path = f"leg[{i}]"
        head = check.table({k: v for k, v in row.items() if k != "joints"}, _TABLES["leg"], path)
        joints = []
        for k, joint in enumerate(_rows(check, row.get("joints"), f"{path}.joints")):
            values = check.table(joint, _TABLES["leg.joints"], f"{path}.joints[{k}]")
            joints.append(
                ChainJoint(**{n: tuple(v) if isinstance(v, list) else v for n, v in values.items()})
            )
        legs.append(Chain(head["name"], tuple(joints)))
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
        source=source,
    )


def _missing(check: Checker, table: str):
    raise check.fail(table, None, "missing table")
