"""The pkmkit command line: output formats and one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from helpers.machines import STIFFNESS_JSON_KEYS
from pkmkit import analytic_stiffness, load_design
from pkmkit.cli import main
from pkmkit.design import models_dir
from pkmkit.spatial.pose import CARTESIAN_AXES


def run(capsys, *argv):
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def test_table_json_matches_api(capsys):
    status, out, _ = run(capsys, "table", "rus6", "--json")
    assert status == 0
    document = json.loads(out)
    assert document["mechanism"] == "rus6" and document["axes"] == list(CARTESIAN_AXES)
    assert [r["k_link"] for r in document["rows"]] == [10.0**e for e in range(3, 11)] + [None]
    rigid = analytic_stiffness(load_design("rus6")).stiffness_in(CARTESIAN_AXES)
    assert document["rows"][-1]["diagonal"] == pytest.approx(np.diag(rigid), rel=1e-15)


def test_table_text(capsys):
    status, out, _ = run(capsys, "table", "rus6", "--k-act", "2000")
    assert status == 0
    assert "2,000" in out and "rigid" in out and "15,449.5" in out  # 2 × 7,724.76


def test_stiffness_json_schema(capsys):
    status, out, _ = run(
        capsys,
        "stiffness",
        "rus6",
        "--pose",
        "0.01",
        "-0.02",
        "0.7",
        "3",
        "-2",
        "5",
        "--k-link",
        "1e5",
        "--json",
    )
    assert status == 0
    document = json.loads(out)
    assert set(document) == STIFFNESS_JSON_KEYS
    assert set(document["indices"]) == {
        "at",
        "translational_N_per_m",
        "rotational_Nm_per_rad",
        "translational_directions",
        "rotational_directions",
    }
    assert document["method"] == "analytic"
    assert document["pose"] == pytest.approx([0.01, -0.02, 0.7, *np.radians([3, -2, 5])])
    K, C = np.array(document["stiffness"]), np.array(document["compliance"])
    np.testing.assert_allclose(K @ C, np.eye(6), atol=1e-10)


def test_stiffness_text_is_rigid_by_default(capsys):
    status, out, _ = run(capsys, "stiffness", "rus6", "--pose", "0", "0", "0.68", "0", "0", "0")
    assert status == 0 and "rigid links" in out and "7724.76" in out


def _assert_one_line(err, needle):
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert err.startswith("pkmkit") and needle in err and "Traceback" not in err


def test_bad_design_file_through_the_console_script(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "x"\n[geometry]\nbase_radius = -1\n', encoding="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "pkmkit.cli", "table", str(path)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2 and proc.stdout == ""
    _assert_one_line(proc.stderr, "geometry.base_radius")


def test_negative_values_and_numpy_scalars_are_accepted(capsys):
    """Valid inputs that used to be refused: a negative pose value in exponent notation
    after --pose, and NumPy scalars as stiffness."""
    import numpy as np

    from pkmkit import analytic_stiffness, load_design

    assert main(["stiffness", "rus6", "--pose", "-1e-3", "0", "0.68", "0", "-.5", "0"]) == 0
    out = capsys.readouterr().out
    assert "x = -0.001 m" in out and "pitch = -0.5° (-0.00872665 rad)" in out
    assert "-0 " not in out and "=-0°" not in out
    design = load_design("rus6")
    same = analytic_stiffness(design, None, np.int64(100000))
    assert same.k_link == 1e5 and isinstance(same.k_link, float)


def test_bundled_name_beside_a_local_folder(tmp_path, monkeypatch, capsys):
    """A folder called rus6 in the working folder does not hide the bundled design; a
    path to a design file is a path."""
    (tmp_path / "rus6").mkdir()
    monkeypatch.chdir(tmp_path)
    assert main(["table", "rus6", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mechanism"] == "rus6"


@pytest.mark.slow
def test_report_of_a_user_design(tmp_path, capsys):
    """`pkmkit report my.toml` works end to end on a user's design file, twice (the
    second run replaces its own files), and refuses a folder holding a user's file."""
    text = (models_dir() / "rus3p.toml").read_text(encoding="utf-8")
    design = tmp_path / "my.toml"
    design.write_text(text.replace('name = "rus3p"', 'name = "mine"'), encoding="utf-8")
    out = tmp_path / "report"
    argv = ["report", str(design), "--out", str(out), "--no-html", "--resolution", "4"]
    assert main(argv) == 0 and main(argv) == 0
    assert (out / "mine" / "table.md").exists() and (out / "index.html").exists()
    table = (out / "mine" / "table.md").read_text(encoding="utf-8")
    assert "Known discrepancy" not in table  # the bundled notes stay with the bundled file
    (out / "notes.txt").write_text("mine", encoding="utf-8")
    capsys.readouterr()
    assert main(argv) == 2
    assert "notes.txt: exists and was not written by pkmkit" in capsys.readouterr().err
    assert main([*argv, "--force"]) == 0


def test_urdf_folder_is_the_models_folder(tmp_path, capsys):
    """`urdf --out DIR` writes the folder that `--models DIR` reads."""
    assert main(["urdf", "rus4p", "--out", str(tmp_path / "m")]) == 0
    assert main(["check", "rus4p", "--models", str(tmp_path / "m")]) == 0
    assert (
        main(
            [
                "stiffness",
                "rus4p",
                "--pose",
                "0",
                "0.68",
                "0",
                "0",
                "--method",
                "pinocchio",
                "--models",
                str(tmp_path / "m"),
            ]
        )
        == 0
    )


def test_pose_errors_name_the_pose_as_typed(capsys):
    """An unreachable or singular pose: the error names the leg, the quantity crossed,
    and the pose as typed (m, degrees)."""
    assert main(["stiffness", "rus6", "--pose", "0", "0", "1.5", "0", "0", "10"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "leg 1" in err and "H = " in err
    assert "--pose 0 0 1.5 0 0 10 (m, degrees)" in err


def test_every_option_has_help():
    """`pkmkit --help` and every command's help say what each option is."""
    import argparse

    from pkmkit.cli.parser import build_parser

    parser = build_parser()
    assert "Kinetostatics" in parser.description and "``" not in parser.format_help()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, sub in commands.choices.items():
        assert sub.description or any(c.dest == name for c in commands._choices_actions)
        for action in sub._actions:
            assert action.help and action.help.strip(), (name, action.option_strings)


def test_cli_reference_is_generated_from_the_parser():
    """docs/cli.md is what the parser prints (regenerate with scripts/generated_docs.py)."""
    from pathlib import Path

    from pkmkit.cli.parser import cli_reference

    doc = Path(__file__).resolve().parents[1] / "docs" / "cli.md"
    assert doc.read_text(encoding="utf-8") == cli_reference()
    assert "## pkmkit report" in doc.read_text(encoding="utf-8")
