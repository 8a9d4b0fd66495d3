"""`pkmkit report`: every file it announces exists and holds what it should."""

from __future__ import annotations

import json

from pkmkit.cli import main


def test_report_writes_tables_maps_figures(tmp_path, capsys):
    out = tmp_path / "report"
    status = main(["report", "--out", str(out), "--no-html", "--resolution", "4"])
    printed = capsys.readouterr().out
    assert status == 0 and f"report written to {out}" in printed
    for name in ("rus6", "rus5p", "rus4p", "rus3p", "stewart", "hexaglide", "tricept"):
        folder = out / name
        table = json.loads((folder / "table.json").read_text())
        assert table["mechanism"] == name and len(table["rows"]) == 9
        markdown = (folder / "table.md").read_text()
        assert markdown.count("\n|") >= 10
        quantity = "compliance" if name in ("rus5p", "rus4p", "rus3p", "tricept") else "stiffness"
        for suffix in (".npz", ".csv", "_diagonal.png", "_eigenvalues.png"):
            assert (folder / f"map_{quantity}{suffix}").stat().st_size > 0
        assert (folder / "k_link_sweep.png").stat().st_size > 10_000
        assert str(folder / "table.md") in printed
    assert "7,724.76" in (out / "rus6" / "table.md").read_text()
    assert "discrepancy" in (out / "rus6" / "table.md").read_text()
    index = (out / "README.md").read_text()
    assert "rus3p/k_link_sweep.png" in index


def test_report_bad_resolution(capsys):
    assert main(["report", "--resolution", "1"]) == 2
    assert "--resolution" in capsys.readouterr().err
