"""`pkmkit report`: every file it announces exists and holds what it should; the
settings reach every output; ``index.html`` resolves in a real browser."""

from __future__ import annotations

import functools
import http.server
import json
import re
import subprocess
import tempfile
import threading

import numpy as np
import pytest

from pkmkit import load_design
from pkmkit.cli import main
from pkmkit.design import models_dir


@pytest.mark.slow
def test_report_writes_tables_maps_figures(tmp_path, capsys):
    out = tmp_path / "report"
    status = main(["report", "--out", str(out), "--no-html", "--resolution", "4"])
    printed = capsys.readouterr().out
    assert status == 0 and f"report written to {out}" in printed
    index = (out / "index.html").read_text()
    for name in ("rus6", "rus5p", "rus4p", "rus3p", "stewart", "hexaglide", "tricept"):
        folder = out / name
        table = json.loads((folder / "table.json").read_text())
        # Designs whose links take no k_link (stewart, hexaglide) get one row, not nine
        # identical ones.
        rows = 9 if load_design(name).lumped_links else 1
        assert table["mechanism"] == name and len(table["rows"]) == rows
        assert table["units"] and table["pose"] and table["k_act"] > 0
        markdown = (folder / "table.md").read_text()
        assert markdown.count("\n|") >= rows + 1
        quantity = "compliance" if name in ("rus5p", "rus4p", "rus3p", "tricept") else "stiffness"
        for suffix in (".npz", ".csv", "_diagonal.png"):
            assert (folder / f"map_{quantity}{suffix}").stat().st_size > 0
        assert (folder / "map_indices.png").stat().st_size > 10_000
        assert not list(folder.glob("*eigenvalues*"))  # mixed units: not drawn
        # Every figure of the machine is inline in index.html.
        for png in folder.glob("*.png"):
            assert f'src="{name}/{png.name}"' in index
        assert str(folder / "table.md") in printed
        assert f'id="{name}"' in index
    # k_link acts on the chapter's machines (a sweep) and on none of the Stewart's joints.
    assert (out / "rus3p" / "k_link_sweep.png").stat().st_size > 10_000
    assert not (out / "stewart" / "k_link_sweep.png").exists()
    assert "No k_link sweep" in index
    assert "7,724.76" in (out / "rus6" / "table.md").read_text()
    assert "discrepancy" in (out / "rus6" / "table.md").read_text()


def test_report_bad_resolution(capsys):
    assert main(["report", "--resolution", "1"]) == 2
    assert "--resolution" in capsys.readouterr().err


@pytest.mark.parametrize(
    "argv, key",
    [
        (["--workspace", "q=0:1"], "--workspace"),
        (["--workspace", "x=0.1:-0.1"], "--workspace"),
        (["--workspace", "x=a:b"], "--workspace"),
        (["--workspace", "x=0:1", "x=0:2"], "--workspace"),
        (["--workspace", "yaw=-5:5"], "workspace"),  # rus4p has no yaw coordinate
        (["--k-link", "-1"], "--k-link"),
        (["--k-act", "0"], "--k-act"),
        (["--wrench", "1", "2", "nan", "0", "0", "0"], "--wrench"),
        (["--wrench", "1", "2"], "--wrench"),
    ],
)
def test_report_bad_settings(argv, key, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["report", "rus4p", "--out", str(out), "--no-html", *argv]) == 2
    error = capsys.readouterr().err
    assert key in error and len(error.strip().splitlines()) == 1
    assert not out.exists()  # written whole or not at all


@pytest.mark.slow
def test_report_settings_reach_every_output(tmp_path, capsys):
    """A user's design file with its own actuator and link stiffness, an x-z workspace
    and a cutting load: the table, the map data and the index say so."""
    text = (models_dir() / "stewart_beams.toml").read_text(encoding="utf-8")
    design = tmp_path / "my.toml"
    design.write_text(text.replace('name = "stewart_beams"', 'name = "mine"'), encoding="utf-8")
    out = tmp_path / "report"
    argv = [
        "report",
        str(design),
        "--out",
        str(out),
        "--no-html",
        "--resolution",
        "5",
        "--k-act",
        "3e7",
        "--workspace",
        "x=-0.02:0.02",
        "z=0.66:0.72",
        "--wrench",
        "100",
        "0",
        "-300",
        "0",
        "0",
        "0",
    ]
    assert main(argv) == 0, capsys.readouterr().err
    table = json.loads((out / "mine" / "table.json").read_text())
    assert table["k_act"] == 3e7 and table["k_act_unit"] == "N/m"
    data = np.load(out / "mine" / "map_stiffness.npz")
    meta = json.loads(str(data["metadata"]))
    assert meta["grid"] == ["x", "z"] and "y" in meta["fixed"]
    np.testing.assert_allclose(data["u"][[0, -1]], [-0.02, 0.02])
    np.testing.assert_allclose(data["v"][[0, -1]], [0.66, 0.72])
    index = (out / "mine" / ".." / "index.html").read_text()
    assert "cutting wrench 100 0 -300 0 0 0 N, N·m" in index and "k_act = 3e+07" in index
    assert (out / "mine" / "map_tool_self_weight_um.png").exists()
    assert "Natural frequencies" in index


def _chromium() -> str:
    from test_viewer import _chromium as find

    return find()


_CHECK = """<!DOCTYPE html><html><body><pre id="result">pending</pre><script>
async function check() {
  const page = await (await fetch('index.html')).text();
  const doc = new DOMParser().parseFromString(page, 'text/html');
  const bad = [];
  const images = [...doc.querySelectorAll('img')].map(i => i.getAttribute('src'));
  for (const src of images) {
    const ok = await new Promise(done => {
      const image = new Image();
      image.onload = () => done(image.naturalWidth > 100);
      image.onerror = () => done(false);
      image.src = src;
    });
    if (!ok) bad.push('img ' + src);
  }
  const links = [...doc.querySelectorAll('a')].map(a => a.getAttribute('href'));
  for (const href of links) {
    if (href.startsWith('#')) {
      if (!doc.getElementById(href.slice(1))) bad.push('anchor ' + href);
      continue;
    }
    const response = await fetch(href, {method: 'HEAD'});
    if (!response.ok) bad.push('link ' + href);
  }
  document.getElementById('result').textContent =
    JSON.stringify({images: images.length, links: links.length, bad: bad});
}
check();
</script></body></html>
"""


@pytest.mark.slow
def test_index_page_resolves_in_chromium(tmp_path):
    """index.html served on loopback and read by headless Chromium: every image loads
    (and is a real figure), every link and anchor resolves."""
    browser = _chromium()
    out = tmp_path / "report"
    argv = ["report", "rus4p", "stewart_beams", "--out", str(out), "--resolution", "5"]
    assert main(argv) == 0
    (out / "check.html").write_text(_CHECK, encoding="utf-8")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(out))
    handler.log_message = lambda *args: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        with tempfile.TemporaryDirectory() as profile:
            dom = subprocess.run(
                [
                    browser,
                    "--headless",
                    "--no-sandbox",
                    "--disable-gpu",
                    "--no-first-run",
                    f"--user-data-dir={profile}",
                    "--virtual-time-budget=20000",
                    "--dump-dom",
                    f"http://127.0.0.1:{server.server_address[1]}/check.html",
                ],
                capture_output=True,
                text=True,
                timeout=120,
                check=True,
            ).stdout
    finally:
        server.shutdown()
        server.server_close()
    found = re.search(r'<pre id="result">(.*?)</pre>', dom, re.S)
    assert found, dom[-2000:]
    result = json.loads(found.group(1).replace("&quot;", '"'))
    assert result["bad"] == [] and result["images"] >= 6 and result["links"] >= 20, result
