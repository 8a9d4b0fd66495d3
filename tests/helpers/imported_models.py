"""Small machines in Gepetto's Extended-URDF convention, written by the tests: a planar
five-bar with a 3-D and with a 6-D closure, and a Delta-like 3-RUU."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pkmkit.urdf.legs import add_joint_chain
from pkmkit.urdf.xml import UrdfBuilder


class _Reference:
    position = np.zeros(3)
    rotation = np.eye(3)


def _tip(position):
    ref = _Reference()
    ref.position = np.asarray(position, dtype=float)
    return ref


def five_bar(folder: Path, closure: str) -> Path:
    """Motors at (∓0.1, 0, 0) about z, arms of 0.15 m along y, forearms of 0.2 m; leg 2's
    forearm is drawn 0.02 m off at the neutral configuration, so that closing the loop
    is Newton's work. The 6-D variant names its closure frames closedloop1_A/_B."""
    z = (0.0, 0.0, 1.0)
    b = UrdfBuilder(f"five_bar_{closure}")
    b.link("base")
    end = np.array([0.0, 0.15 + np.sqrt(0.04 - 0.01), 0.0])
    off = end + np.array([0.02, 0.0, 0.0])
    leg1 = [
        ("motor1", "revolute", z, (-0.1, 0, 0), 0.1),
        ("elbow1", "revolute", z, (-0.1, 0.15, 0), 0.1),
    ]
    leg2 = [
        ("motor2", "revolute", z, (0.1, 0, 0), 0.1),
        ("elbow2", "revolute", z, (0.1, 0.15, 0), 0.1),
    ]
    if closure == "6d":
        leg2.append(("tip2", "revolute", z, tuple(off), 0.1))
    names = ("closedloop1_A", "closedloop1_B") if closure == "6d" else ("tip_a", "tip_b")
    add_joint_chain(b, leg1, "a", names[0], _tip(end), "link1")
    add_joint_chain(b, leg2, "b", names[1], _tip(off), "link2")
    path = folder / f"five_bar_{closure}.urdf"
    path.write_text(b.text(), encoding="utf-8")
    closed = "" if closure == "6d" else f"closed_loop: [[{names[0]}, {names[1]}]]\n"
    sidecar = f"{closed}type: [{closure.upper()}]\nname_mot: [motor1, motor2]\n"
    path.with_suffix(".yaml").write_text(sidecar, encoding="utf-8")
    return path


def delta_like(folder: Path) -> Path:
    """A Delta-like 3-RUU translational machine: motors tangential at radius 0.2 m, arms
    radial, universal joints whose outer axes are parallel to the motor's."""
    b = UrdfBuilder("delta_like")
    b.link("base")
    height, lines = 0.3, []
    for i, phi in enumerate(np.radians([90.0, 210.0, 330.0])):
        radial = np.array([np.cos(phi), np.sin(phi), 0.0])
        a = np.array([-np.sin(phi), np.cos(phi), 0.0])
        base, elbow = 0.2 * radial, 0.35 * radial
        point = 0.05 * radial + np.array([0.0, 0.0, height])
        n = np.cross(a, point - elbow)
        n /= np.linalg.norm(n)
        joints = [
            (f"motor{i + 1}", "revolute", a, base, 0.1),
            (f"elbow{i + 1}_a", "revolute", a, elbow, 0.1),
            (f"elbow{i + 1}_n", "revolute", n, elbow, 0.1),
            (f"wrist{i + 1}_n", "revolute", n, point, 0.1),
            (f"wrist{i + 1}_a", "revolute", a, point, 0.1),
        ]
        add_joint_chain(b, joints, f"leg{i + 1}_", f"end{i + 1}", _tip([0, 0, height]), "link1")
        lines.append(f"end{i + 1}")
    b.link("tool")
    b.joint("tool_frame", "fixed", "end1", "tool")
    path = folder / "delta_like.urdf"
    path.write_text(b.text(), encoding="utf-8")
    pairs = ", ".join(f"[{lines[0]}, {other}]" for other in lines[1:])
    path.with_suffix(".yaml").write_text(
        f"closed_loop: [{pairs}]\ntype: [6D, 6d]\nname_mot: [motor1, motor2, motor3]\n",
        encoding="utf-8",
    )
    return path


def imported_models(tmp_path):
    return {
        "five_bar_3d": (five_bar(tmp_path, "3d"), "tip_a"),
        "five_bar_6d": (five_bar(tmp_path, "6d"), "closedloop1_A"),
        "delta_like": (delta_like(tmp_path), "tool"),
    }
