"""Write the generated chain designs: into models/, the chapter's machines as joint
chains (rus6_chain … rus3p_chain, for cross-validation) and rus6_beams; into
tests/fixtures/chains/, the joint-by-joint files that stewart, stewart_beams, hexaglide
and tricept were before they became architectures (stewart in its old, unpaired layout),
which the tests hold to their earlier numbers.

Usage: python scripts/chain_models.py [--out models] [--fixtures tests/fixtures/chains]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

import pkmkit
from pkmkit.kinematics import inverse_kinematics


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _fmt(values) -> str:
    return "[" + ", ".join(repr(float(v) + 0.0) for v in values) + "]"


def _joint(name, kind, axis, location, role, stiffness=None) -> str:
    text = (
        f'[[leg.joints]]\nname = "{name}"\ntype = "{kind}"\naxis = {_fmt(_unit(axis))}\n'
        f'location = {_fmt(location)}\nrole = "{role}"\n'
    )
    return text + (f"stiffness = {stiffness!r}\n" if stiffness is not None else "")


def _spherical(prefix: str, centre, first) -> list[str]:
    """Three concurrent revolutes at ``centre``, the first along ``first``."""
    a = _unit(first)
    b = _unit(np.cross(a, [0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 else np.cross(a, [1.0, 0, 0]))
    c = np.cross(a, b)
    return [
        _joint(f"{prefix}{k + 1}", "revolute", axis, centre, "passive")
        for k, axis in enumerate((a, b, c))
    ]


def _header(name, description, tasks, pose, k_act, workspace) -> str:
    position, rpy = pose
    lines = [
        f"# {name}: written by scripts/chain_models.py; do not edit by hand.",
        "# Units: m, degrees; stiffness in N·m/rad (revolute) or N/m (prismatic).",
        "",
        f'name = "{name}"',
        f"description = {json.dumps(description, ensure_ascii=False)}",
        "task_coordinates = [" + ", ".join(f'"{t}"' for t in tasks) + "]",
        "",
        "[reference_pose]",
        f"position = {_fmt(position)}",
        f"rpy_deg = {_fmt(rpy)}",
        "",
        "[stiffness]",
        f"k_act = {k_act!r}",
        "",
        "[workspace]",
        *[f"{k} = {_fmt(v) if isinstance(v, tuple) else repr(v)}" for k, v in workspace.items()],
        "",
    ]
    return "\n".join(lines) + "\n"


def rus_as_chains(design) -> str:
    """A bundled R-U-S design written as chains: same joints, same geometry."""
    reference = design.reference_pose
    kin = inverse_kinematics(design, reference)
    tasks = design.task_coordinates
    task_values = pkmkit.platform_pose(design)[1]
    workspace = {
        **{k: tuple(v) for k, v in design.workspace.ranges.items()},
        **design.workspace.fixed,
    }
    rpy = np.degrees(reference.rpy())
    text = _header(
        f"{design.name}_chain",
        f"{design.name} written as joint chains, for cross-validation of the chain routes",
        tasks,
        (reference.position, rpy),
        float(design.actuator_stiffnesses[0]),
        workspace,
    )
    del task_values
    for i, leg in enumerate(design.legs):
        base, knee, sphere = kin.base_points[i], kin.knee_points[i], kin.platform_points[i]
        a = design.actuator_axes[i]
        link1, link2 = _unit(knee - base), _unit(sphere - knee)
        joints = [
            _joint("actuated", "revolute", a, base, "actuated"),
            _joint("virtual_inplane", "revolute", a, base, "virtual"),
            _joint("virtual_outofplane", "revolute", np.cross(link1, a), base, "virtual"),
            _joint("hooke1", "revolute", a, knee, "passive"),
            _joint("hooke2", "revolute", np.cross(a, link2), knee, "passive"),
            *_spherical("sph", sphere, link2),
        ]
        text += f'[[leg]]\nname = "leg{leg.number}"\n\n' + "\n".join(joints) + "\n"
    if design.passive_leg is not None:
        text += '[[leg]]\nname = "constraining"\n\n'
        text += "\n".join(
            _joint(j.name, j.type, j.axis, j.location, "passive" if j.role == "real" else "virtual")
            for j in design.passive_leg.joints
        )
    return text


def _ring(radius, centres_deg, offset_deg, z=0.0) -> list[np.ndarray]:
    angles = [math.radians(c + s * offset_deg) for c in centres_deg for s in (-1, 1)]
    return [np.array([radius * math.cos(t), radius * math.sin(t), z]) for t in angles]


def _ups_leg(name, base, platform_point, k_act=None) -> str:
    """A U-P-S leg: universal joint at the base, actuated slide, spherical joint."""
    d = _unit(platform_point - base)
    u1 = _unit(np.cross([0.0, 0.0, 1.0], d))
    u2 = _unit(np.cross(d, u1))
    joints = [
        _joint("u1", "revolute", u1, base, "passive"),
        _joint("u2", "revolute", u2, base, "passive"),
        _joint("slide", "prismatic", d, base, "actuated", k_act),
        *_spherical("s", platform_point, d),
    ]
    return f'[[leg]]\nname = "{name}"\n\n' + "\n".join(joints) + "\n"


def _six_dof_workspace(height: float) -> dict:
    """±5 cm in x and y at ``height``, no rotation."""
    return {
        "x": (-0.05, 0.05),
        "y": (-0.05, 0.05),
        "z": height,
        "roll": 0.0,
        "pitch": 0.0,
        "yaw": 0.0,
    }


def stewart() -> str:
    """A 6-6 Gough–Stewart platform with paired attachments, of machine-tool size."""
    height = 0.7
    base = _ring(0.45, (0.0, 120.0, 240.0), 12.0)
    platform = _ring(0.22, (60.0, 180.0, 300.0), 18.0, height)
    # Each leg joins a base point to the nearest platform point of the next pair.
    order = [1, 2, 3, 4, 5, 0]
    text = _header(
        "stewart",
        "Gough–Stewart platform, 6 U-P-S legs: base radius 0.45 m (pairs at 0/120/240° ± 12°), "
        "platform radius 0.22 m (pairs at 60/180/300° ± 18°), 0.7 m high; pkmkit's own "
        "geometry, sized like a machine-tool hexapod; k_act of a ball-screw strut",
        ("x", "y", "z", "roll", "pitch", "yaw"),
        ((0.0, 0.0, height), (0.0, 0.0, 0.0)),
        2.0e7,
        _six_dof_workspace(height),
    )
    for i, j in enumerate(order):
        text += _ups_leg(f"leg{i + 1}", base[i], platform[j])
    return text


STEEL = {"E": 210e9, "nu": 0.3, "density": 7850.0}
"""Structural steel (Pa, kg/m³)."""


def _beam(name, after, start, end, section: dict, material: dict = STEEL) -> str:
    values = {"name": f'"{name}"', "after": f'"{after}"', "start": _fmt(start), "end": _fmt(end)}
    values.update({k: repr(v) for k, v in material.items()})
    values.update({k: f'"{v}"' if isinstance(v, str) else repr(v) for k, v in section.items()})
    return "[[leg.beams]]\n" + "".join(f"{k} = {v}\n" for k, v in values.items())


def stewart_beams() -> str:
    """The Stewart platform with its struts as steel beams and a spindle nose below the
    platform: each strut is a cylinder tube (after the universal joint) and a rod (after
    the slide), meeting at 45 % of the strut."""
    text = stewart().replace('name = "stewart"', 'name = "stewart_beams"', 1)
    text = text.replace(
        "k_act of a ball-screw strut",
        "k_act of a ball-screw strut; struts as steel tubes (cylinder 60 × 5 mm, rod 40 × 6 "
        "mm, Timoshenko), tool centre point 0.15 m below the platform, platform and spindle "
        "of 60 kg",
        1,
    )
    head, *legs = text.split("[[leg]]\n")
    head += "[tool]\npoint = [0.0, 0.0, -0.15]\naxis = [0.0, 0.0, 1.0]\n\n"
    # A 25 kg aluminium plate (r = 0.25 m) and a 35 kg spindle centred 0.1 m below it.
    plate, spindle, drop = 25.0, 35.0, -0.1
    m = plate + spindle
    c = spindle * drop / m
    ixx = plate * (0.25**2 / 4 + c**2) + spindle * (0.06**2 / 4 + 0.3**2 / 12 + (drop - c) ** 2)
    izz = plate * 0.25**2 / 2 + spindle * 0.06**2 / 2
    head += (
        f"[platform_mass]\nmass = {m!r}\ncentre = [0.0, 0.0, {c!r}]\n"
        f"inertia = [{ixx!r}, {ixx!r}, {izz!r}, 0.0, 0.0, 0.0]\n\n"
    )
    out = []
    for leg in legs:
        locations = [
            np.array([float(v) for v in line.split("=")[1].strip(" []").split(",")])
            for line in leg.splitlines()
            if line.startswith("location")
        ]
        base, tip = locations[0], locations[-1]
        middle = base + 0.45 * (tip - base)
        cylinder = {
            "section": "tube",
            "outer_diameter": 0.06,
            "wall": 0.005,
            "theory": "timoshenko",
        }
        rod = {"section": "tube", "outer_diameter": 0.04, "wall": 0.006, "theory": "timoshenko"}
        out.append(
            leg
            + "\n"
            + _beam("cylinder", "u2", base, middle, cylinder)
            + "\n"
            + _beam("rod", "slide", middle, tip, rod)
        )
    return head + "".join("[[leg]]\n" + leg + "\n" for leg in out).rstrip("\n") + "\n"


def rus6_beams() -> str:
    """rus6 with its links as steel tubes instead of the chapter's lumped springs,
    machine-tool actuators, a tool and a platform mass."""
    design = pkmkit.load_design("rus6")
    kin = inverse_kinematics(design, design.reference_pose)
    workspace = {
        **{k: tuple(v) for k, v in design.workspace.ranges.items()},
        **design.workspace.fixed,
    }
    text = _header(
        "rus6_beams",
        "rus6 (the chapter's 6-R-U-S geometry) with its cranks and rods as steel tubes "
        "(80 × 8 mm and 40 × 4 mm, Timoshenko) in place of the lumped link springs, geared "
        "servos of 5e6 N·m/rad, a tool 0.1 m below the platform and a 15 kg spindle "
        "platform; pkmkit's own variant",
        design.task_coordinates,
        (design.reference_pose.position, np.degrees(design.reference_pose.rpy())),
        5.0e6,
        workspace,
    )
    mass, drop = 15.0, -0.05
    ixx = mass * (0.08**2 / 4 + 0.2**2 / 12)
    text += "[tool]\npoint = [0.0, 0.0, -0.1]\naxis = [0.0, 0.0, 1.0]\n\n"
    text += (
        f"[platform_mass]\nmass = {mass!r}\ncentre = [0.0, 0.0, {drop!r}]\n"
        f"inertia = [{ixx!r}, {ixx!r}, {mass * 0.08**2 / 2!r}, 0.0, 0.0, 0.0]\n\n"
    )
    crank = {"section": "tube", "outer_diameter": 0.08, "wall": 0.008, "theory": "timoshenko"}
    rod = {"section": "tube", "outer_diameter": 0.04, "wall": 0.004, "theory": "timoshenko"}
    for i, leg in enumerate(design.legs):
        base, knee, sphere = kin.base_points[i], kin.knee_points[i], kin.platform_points[i]
        a = design.actuator_axes[i]
        link2 = _unit(sphere - knee)
        joints = [
            _joint("actuated", "revolute", a, base, "actuated"),
            _joint("hooke1", "revolute", a, knee, "passive"),
            _joint("hooke2", "revolute", np.cross(a, link2), knee, "passive"),
            *_spherical("sph", sphere, link2),
        ]
        text += f'[[leg]]\nname = "leg{leg.number}"\n\n' + "\n".join(joints) + "\n"
        text += _beam("crank", "actuated", base, knee, crank) + "\n"
        text += _beam("rod", "hooke2", knee, sphere, rod) + "\n"
    return text.rstrip("\n") + "\n"


def hexaglide() -> str:
    """A Hexaglide: six P-U-S legs whose slides run on parallel rails along x."""
    height = 0.5
    rails = [(-0.35, 0.0), (-0.35, 0.0), (0.0, 0.1), (0.0, 0.1), (0.35, 0.0), (0.35, 0.0)]
    starts = [-0.45, 0.45, -0.45, 0.45, -0.45, 0.45]
    corners = _ring(0.15, (90.0, 210.0, 330.0), 20.0, height)
    order = [4, 3, 0, 5, 2, 1]
    text = _header(
        "hexaglide",
        "Hexaglide, 6 P-U-S legs: actuated slides on three pairs of parallel rails along x "
        "(y = -0.35, 0, 0.35 m), fixed struts to a 0.15 m platform 0.5 m up; pkmkit's own "
        "geometry after the ETH Hexaglide's layout",
        ("x", "y", "z", "roll", "pitch", "yaw"),
        ((0.0, 0.0, height), (0.0, 0.0, 0.0)),
        2.0e7,
        _six_dof_workspace(height),
    )
    for i, ((y, z), x) in enumerate(zip(rails, starts)):
        slider = np.array([x, y, z])
        tip = corners[order[i]]
        strut = _unit(tip - slider)
        u1 = _unit(np.cross([1.0, 0.0, 0.0], strut))
        u2 = _unit(np.cross(strut, u1))
        joints = [
            _joint("slide", "prismatic", [1.0, 0.0, 0.0], slider, "actuated"),
            _joint("u1", "revolute", u1, slider, "passive"),
            _joint("u2", "revolute", u2, slider, "passive"),
            *_spherical("s", tip, strut),
        ]
        text += f'[[leg]]\nname = "leg{i + 1}"\n\n' + "\n".join(joints) + "\n"
    return text


def tricept() -> str:
    """A Tricept-like machine: three U-P-S legs and a central passive strut."""
    height = 0.8
    base = _ring(0.35, (90.0, 210.0, 330.0), 0.0)[::2]
    platform = _ring(0.12, (90.0, 210.0, 330.0), 0.0, height)[::2]
    text = _header(
        "tricept",
        "Tricept-like machine: three U-P-S legs (base radius 0.35 m, platform radius "
        "0.12 m, 0.8 m high) and a central strut (U joint at the base, passive slide, its "
        "bending and torsion as virtual joints at the platform); pkmkit's own geometry",
        ("x", "y", "z"),
        ((0.0, 0.0, height), (0.0, 0.0, 0.0)),
        2.0e7,
        {"x": (-0.06, 0.06), "y": (-0.06, 0.06), "z": height},
    )
    for i in range(3):
        text += _ups_leg(f"leg{i + 1}", base[i], platform[i])
    centre, top = np.zeros(3), np.array([0.0, 0.0, height])
    text += '[[leg]]\nname = "strut"\n\n' + "\n".join(
        [
            _joint("base_rx", "revolute", [1, 0, 0], centre, "passive"),
            _joint("base_ry", "revolute", [0, 1, 0], centre, "passive"),
            _joint("slide", "prismatic", [0, 0, 1], centre, "passive"),
            _joint("bend_rx", "revolute", [1, 0, 0], top, "virtual"),
            _joint("bend_ry", "revolute", [0, 1, 0], top, "virtual"),
            _joint("torsion", "revolute", [0, 0, 1], top, "virtual"),
        ]
    )
    return text


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = Path(__file__).resolve().parents[1]
    parser.add_argument("--out", type=Path, default=root / "models")
    parser.add_argument("--fixtures", type=Path, default=root / "tests" / "fixtures" / "chains")
    args = parser.parse_args()
    files = {
        args.out / f"{name}_chain.toml": rus_as_chains(pkmkit.load_design(name))
        for name in ("rus6", "rus5p", "rus4p", "rus3p")
    }
    files[args.out / "rus6_beams.toml"] = rus6_beams()
    for name, text in (
        ("stewart", stewart()),
        ("stewart_beams", stewart_beams()),
        ("hexaglide", hexaglide()),
        ("tricept", tricept()),
    ):
        files[args.fixtures / f"{name}.toml"] = text
    for path, text in files.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        pkmkit.load_design(path)  # every written file loads
        print(path)


if __name__ == "__main__":
    main()
