"""Malformed URDF and sidecar files are refused with the file and the defect named."""

from __future__ import annotations

import pytest

from pkmkit import ModelFileError
from pkmkit.assembly import loop_closure_sidecar
from pkmkit.constraint_route import ConstraintMachine
from pkmkit.pinocchio_models import leg_model, load_sidecar, parse_sidecar
from pkmkit.pinocchio_route import PinocchioMachine
from pkmkit.urdf import leg_urdf

BAD_URDFS = {
    "not-xml": (lambda t: "robot name=x", "no XML"),
    "truncated": (lambda t: t[: len(t) // 2], "rejected by Pinocchio"),
    "missing-joint": (lambda t: t.replace("leg1_passive_sph2", "leg1_sph2"), "leg1_passive_sph2"),
    "prismatic": (
        lambda t: t.replace(
            'name="leg1_passive_hooke1" type="revolute"',
            'name="leg1_passive_hooke1" type="prismatic"',
        ),
        "must be a 1-dof revolute",
    ),
    "missing-frame": (lambda t: t.replace('"leg1_platform"', '"leg1_tip"'), "leg1_platform"),
}


@pytest.mark.parametrize(("edit", "needle"), BAD_URDFS.values(), ids=BAD_URDFS.keys())
def test_bad_leg_urdf(design6, edit, needle):
    with pytest.raises(ModelFileError) as info:
        leg_model(edit(leg_urdf(design6, 1)), 1, "models/x/leg1.urdf")
    assert info.value.path == "models/x/leg1.urdf" and needle in str(info.value)


def test_bad_leg_file_from_folder(design6, tmp_path):
    for leg in design6.legs:
        (tmp_path / f"leg{leg.number}.urdf").write_text(leg_urdf(design6, leg.number), "utf-8")
    (tmp_path / "leg1.urdf").write_text("<robot", encoding="utf-8")
    with pytest.raises(ModelFileError) as info:
        PinocchioMachine.from_folder(design6, tmp_path)
    assert str(tmp_path / "leg1.urdf") in str(info.value)


BAD_SIDECARS = {
    "yaml-syntax": ("closed_loop: [[a, b]\n", "not valid YAML"),
    "not-mapping": ("- 1\n- 2\n", "mapping"),
    "missing-key": ("closed_loop: [[a, b]]\ntype: [3d]\n", "name_mot"),
    "bad-pair": ("closed_loop: [[a]]\ntype: [3d]\nname_mot: [m]\n", "pair of frame names"),
    "type-count": ("closed_loop: [[a, b]]\ntype: [3d, 6d]\nname_mot: [m]\n", "'3d' or '6d'"),
    "type-kind": ("closed_loop: [[a, b]]\ntype: [2d]\nname_mot: [m]\n", "'3d' or '6d'"),
}


@pytest.mark.parametrize(("text", "needle"), BAD_SIDECARS.values(), ids=BAD_SIDECARS.keys())
def test_bad_sidecar(tmp_path, text, needle):
    path = tmp_path / "m.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ModelFileError) as info:
        load_sidecar(path)
    assert str(path) in str(info.value) and needle in str(info.value)


def test_sidecar_naming_unknown_frame(design6):
    text = loop_closure_sidecar(design6).replace("platform_anchor_3", "platform_anchor_9")
    with pytest.raises(ModelFileError) as info:
        ConstraintMachine(design6, sidecar=parse_sidecar(text), source="rus6.urdf")
    assert "platform_anchor_9" in str(info.value) and "rus6.urdf" in str(info.value)


def test_missing_sidecar_file(design6, tmp_path):
    with pytest.raises(ModelFileError) as info:
        load_sidecar(tmp_path / "none.yaml")
    assert "none.yaml" in str(info.value)
