"""Never silently wrong, round 3 (first part): the command line's basics, numbers that are
refused rather than converted, NumPy scalars that are accepted as the numbers they are,
options spelt exactly, and rigid bodies that can exist."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import pkmkit
from pkmkit.cli import main
from pkmkit.design.beam import Beam
from pkmkit.design.inertia import PlatformMass
from pkmkit.errors import InvalidDesign, InvalidParameter, InvalidStudy
from pkmkit.study import load_study


def test_version_and_usage(capsys):
    """``pkmkit --version`` names the installed version; ``pkmkit`` alone prints the usage
    and the list of commands, and exits 2."""
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"pkmkit {pkmkit.__version__}"
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: pkmkit") and "stiffness" in err and "sweep" in err
    bare = subprocess.run(
        [sys.executable, "-m", "pkmkit.cli"], capture_output=True, text=True, timeout=120
    )
    assert bare.returncode == 2 and "usage: pkmkit" in bare.stderr


@pytest.mark.parametrize(
    "name, needle",
    [
        ("/no/such/design.toml", "no such file: '/no/such/design.toml'"),
        ("stewrt", "did you mean 'stewart'?"),
        ("hexapd", "did you mean 'hexapod'?"),
        ("qwertyuiop", "unknown mechanism 'qwertyuiop': not a design file"),
    ],
)
def test_names_that_are_no_design(name, needle, capsys):
    assert main(["table", name]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1


def test_a_file_named_without_its_toml_is_suggested(tmp_path, monkeypatch, capsys):
    (tmp_path / "my_machine.toml").write_text(
        (pkmkit.design.models_dir() / "rus6.toml").read_text()
    )
    monkeypatch.chdir(tmp_path)
    assert main(["table", "my_machine"]) == 2
    assert "there is a file 'my_machine.toml' here" in capsys.readouterr().err


@pytest.mark.parametrize("value", ["nan", "-1", "0", "1", "1e13", "inf"])
def test_flag_limit_must_lie_above_one_and_at_most_1e12(value, capsys):
    args = ["stiffness", "rus6", "--pose", "0", "0", "0.68", "0", "0", "0", "--flag-limit", value]
    assert main(args) == 2
    assert "--flag-limit" in capsys.readouterr().err
    assert main([*args[:-1], "1e12"]) == 0


@pytest.mark.parametrize(
    "task",
    [
        [0, 0, 0.68j, 0, 0, 0],
        ["0", "0", "0.68", "0", "0", "0"],
        [True, 0, 0.68, 0, 0, 0],
        np.array([0, 0, 0.68, 0, 0, 0], dtype=complex),
        np.ones(6, dtype=bool),
    ],
    ids=["complex", "strings", "bool", "complex-array", "bool-array"],
)
def test_task_coordinates_must_be_real_numbers(task):
    design = pkmkit.load_design("rus6")
    with pytest.raises(InvalidParameter, match="must be real numbers"):
        pkmkit.stiffness(design, task)
    with pytest.raises(InvalidParameter, match="must be real numbers"):
        pkmkit.batch_stiffness(design, [task])


def test_numpy_scalars_are_the_numbers_they_hold():
    """np.float32 and np.int64 pass where a Python number does, with the same result."""
    design = pkmkit.load_design("rus6")
    plain = pkmkit.stiffness(design, [0.0, 0.0, 0.68, 0.0, 0.0, 0.0]).compliance
    scalars = [np.float64(0), np.int64(0), np.float64(0.68), np.float32(0), 0, np.int32(0)]
    assert np.array_equal(pkmkit.stiffness(design, scalars).compliance, plain)
    beam = dict(
        name="b",
        after="u2",
        start=(0, 0, 0),
        end=(0, 0, 1),
        G=80e9,
        section="tube",
        dimensions=(("outer_diameter", 0.05), ("wall", 0.005)),
    )
    one = Beam(**beam, E=np.float64(210e9), density=np.int64(7850))
    other = Beam(**beam, E=210e9, density=7850.0)
    assert one.section_properties == other.section_properties and one.E == 210e9
    assert PlatformMass(np.float32(40), (0, 0, 0), (0.5, 0.5, 0.8, 0, 0, 0)).mass == 40.0


@pytest.mark.parametrize(
    "change, key",
    [({"theory": "Timoshenko"}, "theory"), ({"section": "Tube"}, "section"), ({"E": True}, "E")],
)
def test_beam_options_are_exact_and_moduli_are_numbers(change, key):
    beam = dict(
        name="b",
        after="u2",
        start=(0, 0, 0),
        end=(0, 0, 1),
        E=210e9,
        G=80e9,
        density=7850.0,
        section="tube",
        dimensions=(("outer_diameter", 0.05), ("wall", 0.005)),
    )
    with pytest.raises(InvalidDesign) as info:
        Beam(**{**beam, **change})
    assert info.value.key == f"beams[b].{key}"


def test_an_inertia_no_body_has_is_refused():
    """Positive definite is not enough: the principal moments of a rigid body obey the
    triangle inequality (a thin rod along z is the limit I_z → 0, I_x = I_y)."""
    with pytest.raises(InvalidDesign, match="the two smallest must sum"):
        PlatformMass(40.0, (0, 0, 0), (0.1, 0.1, 0.8, 0, 0, 0))
    PlatformMass(40.0, (0, 0, 0), (0.4, 0.4, 0.8, 0, 0, 0))  # a flat disc: the limit
    PlatformMass(40.0, (0, 0, 0), (0.5, 0.5, 1e-9, 0, 0, 0))  # a thin rod


def test_a_study_link_stiffness_out_of_range_is_refused_when_it_loads(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(
        'name = "s"\ndesign = "rus6"\n[parameters]\n"geometry.base_radius" = '
        "{ range = [0.4, 0.6] }\n[evaluation]\nk_link = 1e-9\n"
    )
    with pytest.raises(InvalidStudy, match=r"evaluation\.k_link"):
        load_study(path)
