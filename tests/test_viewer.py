"""Meshcat pages rendered in a real browser (headless Chromium), and the `show` CLI."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

from pkmkit.cli import main


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    if os.environ.get("CI"):
        pytest.fail("Chromium is required in CI (.ci/run installs it) but was not found")
    pytest.skip("no Chromium on this machine")


@pytest.fixture
def chromium() -> str:
    """The browser, found (or the test skipped, outside CI) before any page is built."""
    return _chromium()


def screenshot(browser: str, page: Path, png: Path) -> np.ndarray:
    """Render ``page`` headless (WebGL by SwiftShader) and return the RGB pixels."""
    import matplotlib.image

    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [
                browser,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={profile}",
                "--window-size=1024,768",
                "--virtual-time-budget=5000",
                "--enable-unsafe-swiftshader",
                f"--screenshot={png}",
                page.resolve().as_uri(),
            ],
            check=True,
            capture_output=True,
            timeout=120,
        )
    return matplotlib.image.imread(png)[:, :, :3]


def _colour_counts(pixels: np.ndarray) -> dict[str, int]:
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    return {
        "link1 blue": int(np.sum((b > 0.45) & (b > r + 0.25) & (b > g + 0.1))),
        "link2 orange": int(np.sum((r > 0.6) & (g > 0.25) & (g < 0.75) & (b < 0.35))),
        "platform green": int(np.sum((g > r + 0.15) & (g > b + 0.1))),
    }


def test_static_page_shows_the_machine(design, tmp_path, chromium):
    from pkmkit.outputs.viewer import MachineViewer

    viewer = MachineViewer(design)
    viewer.display()
    viewer.show_ellipsoid()
    page = viewer.save_html(tmp_path / f"{design.name}.html")
    assert page.stat().st_size > 500_000  # three.js is inlined: the page stands alone
    pixels = screenshot(chromium, page, tmp_path / f"{design.name}.png")
    assert pixels.std() > 0.02, "blank screenshot"
    height, width = pixels.shape[:2]
    centre = pixels[height // 10 : 9 * height // 10, width // 4 : 3 * width // 4]
    counts = _colour_counts(centre)
    assert all(n > 30 for n in counts.values()), counts
    # Nothing of the machine lies outside the central region.
    outside = _colour_counts(pixels)
    assert all(outside[k] - counts[k] < 0.05 * outside[k] for k in counts), (outside, counts)


def test_show_cli_writes_a_page(tmp_path, capsys):
    page = tmp_path / "rus3p.html"
    status = main(
        [
            "show",
            "rus3p",
            "--pose",
            "0.01",
            "0",
            "0.69",
            "--ellipsoid",
            "--wrench",
            "0",
            "0",
            "-100",
            "0",
            "0",
            "0",
            "--animate",
            "--html",
            str(page),
        ]
    )
    out = capsys.readouterr().out
    assert status == 0 and page.exists()
    assert "deflection" in out and "animation: 60 frames" in out


def test_show_cli_bad_input(capsys):
    assert main(["show", "rus3p", "--pose", "0", "0", "-1", "--html", "x.html"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "passive leg" in err
    assert main(["show", "rus6", "--wrench", "1", "2", "--html", "x.html"]) == 2
    assert "--wrench" in capsys.readouterr().err
