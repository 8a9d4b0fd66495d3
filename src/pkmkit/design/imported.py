"""Machines imported from an Extended-URDF model: a tree URDF and a YAML sidecar of loop
closures, in the convention of Gepetto's example-parallel-robots.

The sidecar names the closures (``closed_loop``: pairs of frames; or frames named
``closedloop<N>_A`` / ``closedloop<N>_B`` in the URDF), their ``type`` (``3d`` or
``6d``, in any case), and the actuated joints (``name_mot``); ``name_virtual`` (pkmkit's
own key) marks virtual joints, and every other joint is passive. The platform frame and
the joint stiffness come from options or from a small TOML beside the model
(``<model>.pkmkit.toml``: ``platform_frame``, ``[stiffness] k_act``, each joint's own
stiffness in ``[stiffness.joints]``, ``[tool]`` and ``[platform_mass]`` as in a design
file; ``pkmkit urdf`` writes it for its own designs, so that their models read back give
their numbers). Without a stiffness for the actuators the machine's stiffness is refused,
not guessed. Loops are closed from the URDF's neutral configuration
(:mod:`pkmkit.pinocchio.imported`).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import ClassVar

from ..core.schema import Checker
from ..core.validate import NAME_PATTERN, STIFFNESS_RANGE, in_range, is_real_number
from ..errors import InvalidDesign
from .base import DesignKind
from .inertia import PlatformMass
from .schema import CHAIN_SCHEMA
from .tool import Tool
from .workspace import Workspace

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["ImportedDesign", "imported_design"]


@dataclass(frozen=True)
class ImportedDesign:
    """An Extended-URDF machine.

    Attributes:
        name: The model's file stem.
        urdf, sidecar: The two files.
        platform_frame: The frame whose stiffness is computed (the end effector).
        k_act: Stiffness of actuated joints without their own (N·m/rad or N/m), or None
            where the model gives none (its stiffness is then refused).
        joint_stiffness: Joints' own stiffness, (URDF joint name, value) pairs.
        tool: The tool centre point and axis (platform frame).
        platform_mass: The platform's declared mass, if any.
    """

    kind: ClassVar[DesignKind] = "imported"

    name: str
    urdf: str
    sidecar: str
    platform_frame: str
    k_act: float | None = None
    description: str = ""
    workspace: Workspace = field(default_factory=Workspace)
    source: str | None = None
    joint_stiffness: tuple[tuple[str, float], ...] = ()
    tool: Tool = field(default_factory=Tool)
    platform_mass: PlatformMass | None = None

    task_coordinates = ("x", "y", "z", "roll", "pitch", "yaw")
    lumped_links = True  # its sidecar's name_virtual joints without their own take k_link
    constrained = False
    table_note = ""
    actuator_unit = "N·m/rad or N/m"

    def __post_init__(self) -> None:
        if self.k_act is not None and (
            not is_real_number(self.k_act) or not in_range(self.k_act, STIFFNESS_RANGE)
        ):
            raise InvalidDesign("k_act", self.k_act, "must lie in the stiffness range", self.source)
        for name, value in self.joint_stiffness:
            if not is_real_number(value) or not in_range(value, STIFFNESS_RANGE):
                raise InvalidDesign(
                    f"stiffness.joints.{name}",
                    value,
                    "must lie in the stiffness range",
                    self.source,
                )
        if not isinstance(self.platform_frame, str):
            raise InvalidDesign("platform_frame", self.platform_frame, "must be a frame name")

    def with_actuator_stiffness(self, k_act: float) -> ImportedDesign:
        """A copy with actuated joints of stiffness ``k_act``."""
        return replace(self, k_act=float(k_act))

    def with_platform(self, frame: str) -> ImportedDesign:
        """A copy whose platform (end-effector) frame is ``frame``."""
        return replace(self, platform_frame=frame)


def imported_design(path: Path, platform_frame: str | None = None) -> ImportedDesign:
    """The model ``path`` (a ``.urdf``) with its sidecar ``<stem>.yaml`` and, if there is
    one, its options ``<stem>.pkmkit.toml``.

    Raises:
        InvalidDesign: for a missing sidecar, or bad options.
    """
    sidecar = path.with_suffix(".yaml")
    if not sidecar.is_file():
        raise InvalidDesign(
            "<sidecar>", str(sidecar), "an Extended-URDF model needs its YAML sidecar", str(path)
        )
    options_path = path.with_name(f"{path.stem}.pkmkit.toml")
    options: dict = {}
    if options_path.is_file():
        try:
            options = tomllib.loads(options_path.read_text(encoding="utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError, OSError) as err:
            raise InvalidDesign(
                "<file>", str(options_path), f"not valid TOML: {err}", str(options_path)
            ) from err
        known = {"platform_frame", "stiffness", "description", "tool", "platform_mass"}
        unknown = set(options) - known
        if unknown:
            key = sorted(unknown)[0]
            raise InvalidDesign(
                key, options[key], f"unknown key ({', '.join(sorted(known))})", str(options_path)
            )
    stiffness = options.get("stiffness", {})
    if not isinstance(stiffness, dict) or set(stiffness) - {"k_act", "joints"}:
        raise InvalidDesign(
            "stiffness", stiffness, "a table of k_act and [stiffness.joints]", str(options_path)
        )
    joints = stiffness.get("joints", {})
    if not isinstance(joints, dict):
        raise InvalidDesign("stiffness.joints", joints, "a table of joint names", str(options_path))
    parts = _parts(options, str(options_path))
    name = path.stem if NAME_PATTERN.fullmatch(path.stem) else "imported"
    return ImportedDesign(
        name=name,
        urdf=str(path),
        sidecar=str(sidecar),
        platform_frame=platform_frame or options.get("platform_frame", ""),
        k_act=stiffness.get("k_act"),
        description=str(options.get("description", f"imported from {path.name}")),
        source=str(path),
        joint_stiffness=tuple(joints.items()),
        **parts,
    )


def _parts(options: dict, source: str) -> dict:
    """The tool and platform mass of the options, checked as in a design file."""
    tables = {table.name: table for table in CHAIN_SCHEMA}
    check = Checker(source, (tables["tool"], tables["platform_mass"]))
    found = {
        name: check.table(options[name], tables[name], name)
        for name in ("tool", "platform_mass")
        if name in options
    }
    return {
        "tool": Tool.from_table(found.get("tool")),
        "platform_mass": PlatformMass.from_table(found.get("platform_mass")),
    }
