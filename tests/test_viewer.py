"""Meshcat pages rendered in a real browser (headless Chromium), and the `show` CLI."""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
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
    """Render ``page`` headless (WebGL by SwiftShader) and return the RGB pixels of the
    3-D drawing: the page's legend box (its text is tested on its own) is hidden."""
    import matplotlib.image

    marker = '<div id="pkmkit-legend" style="'
    text = page.read_text(encoding="utf-8")
    if marker in text:
        page = png.with_suffix(".drawing.html")
        page.write_text(text.replace(marker, marker + "display:none;"), encoding="utf-8")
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
    pixels = matplotlib.image.imread(png)[:, :, :3].copy()
    # The legend box (top left, pkmkit.outputs.legend) is not the machine: blank it.
    height, width = pixels.shape[:2]
    pixels[: int(0.35 * height), : int(0.37 * width)] = 1.0
    return pixels


def _colour_counts(pixels: np.ndarray) -> dict[str, int]:
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    return {
        "link1 blue": int(np.sum((b > 0.45) & (b > r + 0.25) & (b > g + 0.1))),
        "link2 orange": int(np.sum((r > 0.6) & (g > 0.25) & (g < 0.75) & (b < 0.35))),
        "platform green": int(np.sum((g > r + 0.15) & (g > b + 0.1))),
    }


@pytest.mark.slow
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


def _listening(port: int) -> set[str]:
    """IPv4 addresses listening on ``port`` (from /proc/net/tcp)."""
    addresses = set()
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        local, state = line.split()[1], line.split()[3]
        host, hex_port = local.split(":")
        if state == "0A" and int(hex_port, 16) == port:
            addresses.add(".".join(str(int(host[i : i + 2], 16)) for i in (6, 4, 2, 0)))
    return addresses


def _servers_of(parent: int) -> list[int]:
    """Processes running pkmkit's meshcat server whose parent is ``parent``."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ")
            ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if b"pkmkit.outputs.meshcat_server" in command and ppid == parent:
            found.append(int(entry.name))
    return found


@pytest.mark.slow
@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_live_viewer_is_local_and_stops_with_its_command(stop):
    """`pkmkit show` serves on 127.0.0.1 only, and a signal stops its meshcat server."""
    command = [sys.executable, "-m", "pkmkit.cli", "show", "rus3p", "--seconds", "120"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = ""
        deadline = time.monotonic() + 60
        while "meshcat viewer:" not in url and time.monotonic() < deadline:
            url = process.stdout.readline()
            assert url or process.poll() is None, process.stderr.read()
        port = int(url.rsplit(":", 1)[1].split("/")[0])
        assert _listening(port) == {"127.0.0.1"}
        servers = _servers_of(process.pid)
        assert len(servers) == 1
        process.send_signal(stop)
        assert process.wait(timeout=30) == 0
        deadline = time.monotonic() + 10
        while any(Path(f"/proc/{pid}").exists() for pid in servers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(Path(f"/proc/{pid}/cmdline").exists() for pid in servers), "orphan server"
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


CHAIN_POSES = {"stewart": ["0.01", "0", "0.7", "0", "0", "0"], "tricept": ["0.01", "0", "0.8"]}


@pytest.mark.slow
@pytest.mark.parametrize("name", ["stewart", "hexaglide", "tricept"])
def test_chain_design_pages_show_their_legs(name, tmp_path, chromium):
    """`show` on chain designs: the assembled tree posed by Pinocchio's closures, drawn."""
    page = tmp_path / f"{name}.html"
    pose = ["--pose", *CHAIN_POSES[name]] if name in CHAIN_POSES else []
    assert main(["show", name, "--ellipsoid", *pose, "--html", str(page)]) == 0
    pixels = screenshot(chromium, page, tmp_path / f"{name}.png")
    assert _colour_counts(pixels)["link1 blue"] > 200


def _colour_fractions(pixels: np.ndarray) -> dict[str, int]:
    """Pixels of the stick figure's colours: links blue, actuated joints orange, end green,
    loop closures red."""
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    return {
        "links": int(np.sum((b > 0.45) & (b > r + 0.25) & (b > g + 0.1))),
        "actuated joints": int(np.sum((r > 0.7) & (g > 0.3) & (g < 0.65) & (b < 0.25))),
        "end": int(np.sum((g > r + 0.15) & (g > b + 0.1))),
        "closures": int(np.sum((r > 0.6) & (g < 0.22) & (b > 0.08) & (b < 0.25))),
    }


def _centre_of_drawing(pixels: np.ndarray) -> np.ndarray:
    """Centroid (row, column fractions) of the pixels that are not background."""
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    drawn = (np.abs(r - g) > 0.12) | (np.abs(g - b) > 0.12) | (np.abs(r - b) > 0.12)
    rows, columns = np.nonzero(drawn)
    return np.array([rows.mean() / pixels.shape[0], columns.mean() / pixels.shape[1]])


@pytest.mark.slow
@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_arm_pages_show_the_stick_figure(name, tmp_path, chromium):
    """A serial arm of example-robot-data: its own model, posed by IK at a pose beside
    the ready one, drawn as a stick figure in the middle of the view, with its
    compliance ellipsoid."""
    from pkmkit import load_design
    from pkmkit.outputs.viewer import MachineViewer
    from pkmkit.registry import reference_task

    design = load_design(name)
    task = reference_task(design) + np.array([0.03, -0.02, 0.02, 0.0, 0.0, 0.0])
    with MachineViewer(design) as viewer:
        q = viewer.display(task)
        np.testing.assert_allclose(viewer.scene.arm.forward(q).xyz_rpy(), task, atol=1e-9)
        viewer.show_ellipsoid(task)
        page = viewer.save_html(tmp_path / f"{name}.html")
    pixels = screenshot(chromium, page, tmp_path / f"{name}.png")
    counts = _colour_fractions(pixels)
    assert counts["links"] > 1000 and counts["actuated joints"] > 300, counts
    assert counts["end"] > 200 and counts["closures"] == 0, counts
    assert np.all(np.abs(_centre_of_drawing(pixels) - 0.5) < 0.15)


@pytest.mark.slow
def test_imported_page_marks_its_closures(tmp_path, chromium, capsys):
    """An imported five-bar through `pkmkit show FILE --joints`: the stick figure with its
    motors and its closure, posed by closing the loop at those joint values."""
    from helpers.imported_models import five_bar

    path = five_bar(tmp_path, "3d")
    (tmp_path / "five_bar_3d.pkmkit.toml").write_text('platform_frame = "tip_a"\n')
    page = tmp_path / "five_bar.html"
    command = ["show", str(path), "--joints", "5", "-5", "--html", str(page)]
    assert main(command) == 0, capsys.readouterr().err
    pixels = screenshot(chromium, page, tmp_path / "five_bar.png")
    counts = _colour_fractions(pixels)
    assert counts["links"] > 500 and counts["actuated joints"] > 100, counts
    assert counts["closures"] > 30 and counts["end"] > 30, counts
    assert np.all(np.abs(_centre_of_drawing(pixels) - 0.5) < 0.15)


def test_show_on_arms_and_imports_cli(tmp_path, capsys):
    """`show` takes --joints for an arm (degrees) and an imported model, and refuses what
    does not apply, in one line each."""
    from helpers.imported_models import five_bar

    page = tmp_path / "ur5.html"
    joints = ["--joints", "10", "-80", "70", "-80", "-90", "20"]
    arguments = ["--ellipsoid", "--wrench", "0", "0", "-50", "0", "0", "0", "--animate"]
    assert main(["show", "ur5", *joints, *arguments, "--html", str(page)]) == 0
    out = capsys.readouterr().out
    assert "deflection" in out and "animation: 60 frames" in out and page.exists()
    path = five_bar(tmp_path, "3d")
    (tmp_path / "five_bar_3d.pkmkit.toml").write_text('platform_frame = "tip_a"\n')
    refused = {
        ("show", "rus6", *joints, "--html", "x.html"): "--joints",
        ("show", str(path), "--pose", "0", "0", "0", "--html", "x.html"): "--joints",
        ("show", str(path), "--animate", "--html", "x.html"): "driven by its joints",
        ("show", str(path), "--joints", "1", "--html", "x.html"): "need 2",
    }
    for command, message in refused.items():
        assert main(list(command)) == 2, command
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and message in err, (command, err)
    assert not (tmp_path / "x.html").exists()


@pytest.mark.slow
def test_show_animates_a_mode(tmp_path, capsys):
    """`show --mode N` on a design without beams animates the rigid platform's mode N
    about the pose: its frames follow the mode shape with the largest excursion the
    amplitude asked for (a design with beams animates its whole structure:
    tests/test_structure_modes.py)."""
    import pkmkit
    from pkmkit.analysis.modes import natural_modes
    from pkmkit.outputs.scenes import mode_path
    from pkmkit.spatial.pose import Pose, rotation_log

    design_file = tmp_path / "stewart_mass.toml"
    mass = (pkmkit.design.models_dir() / "stewart_beams.toml").read_text().split("[platform_mass]")
    design_file.write_text(
        (pkmkit.design.models_dir() / "stewart.toml").read_text()
        + "\n[platform_mass]"
        + mass[1].split("\n[")[0]
    )
    page = tmp_path / "mode.html"
    assert main(["show", str(design_file), "--mode", "2", "--html", str(page)]) == 0
    out = capsys.readouterr().out
    assert "mode 2:" in out and "(the rigid platform)" in out and page.stat().st_size > 500_000
    design = pkmkit.load_design(design_file)
    modes = natural_modes(design)
    path = mode_path(design, modes, 1, amplitude=0.02, frames=8)
    reference = Pose.from_xyz_rpy(*modes.task)
    quarter = Pose.from_xyz_rpy(*path[2])  # sin = 1
    turned = rotation_log(quarter.rotation @ reference.rotation.T)
    moved = quarter.position - reference.position
    size = float(np.linalg.norm(reference.position))
    assert max(np.abs(turned).max(), np.abs(moved).max() / size) == pytest.approx(0.02, rel=1e-6)
    shape = modes.shapes[:, 0]
    np.testing.assert_allclose(np.cross(turned, shape[:3]), 0.0, atol=1e-9)
    for command in (["--mode", "7"], ["--mode", "1", "--animate"]):
        assert main(["show", str(design_file), *command, "--html", str(tmp_path / "x.html")]) == 2
        assert capsys.readouterr().err.count("\n") == 1


def test_pages_explain_themselves(tmp_path):
    """Every page carries its title (machine and pose), a legend of the colours it uses
    and, when drawn, what the ellipsoid and the deflection mean and their scale."""
    page = tmp_path / "p.html"
    arguments = ["--pose", "0.01", "0", "0.7", "0", "0", "5", "--ellipsoid"]
    load = ["--wrench", "0", "0", "-1000", "0", "0", "0"]
    assert main(["show", "stewart_beams", *arguments, *load, "--html", str(page)]) == 0
    text = page.read_text()
    assert 'id="pkmkit-legend"' in text and "stewart_beams: x = 0.01 m" in text
    assert "yaw = 5°" in text and "legs (joints" in text and "second links" not in text
    assert "purple ellipsoid" in text and "µm" in text and "drawn ×" in text
    assert main(["show", "rus6", "--html", str(page), "--force"]) == 0
    text = page.read_text()
    assert "first links (cranks)" in text and "second links (rods)" in text
    assert "reference pose" in text and "purple ellipsoid" not in text
    assert "<title>pkmkit: rus6: reference pose, x = 0 m" in text
    assert "axes x, y, z in red, green, blue" in text


BUNDLED = [
    "rus6",
    "rus5p",
    "rus4p",
    "rus3p",
    "rus6_chain",
    "rus5p_chain",
    "rus4p_chain",
    "rus3p_chain",
    "stewart",
    "stewart_beams",
    "rus6_beams",
    "hexaglide",
    "tricept",
]


def _drawn(pixels: np.ndarray) -> np.ndarray:
    """Pixels that are not the page's background (a white-to-grey-blue gradient):
    coloured ones, or darker than it (the grey base plate, the joints)."""
    pixels = pixels.copy()
    height, width = pixels.shape[:2]
    pixels[: int(0.035 * height), int(0.74 * width) :] = 1.0  # meshcat's "Open Controls" bar
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    coloured = (np.abs(r - g) > 0.12) | (np.abs(g - b) > 0.12) | (np.abs(r - b) > 0.12)
    return coloured | ((r + g + b) / 3 < 0.7)


@pytest.mark.slow
@pytest.mark.parametrize("name", BUNDLED)
def test_every_bundled_machine_is_drawn_centred(name, tmp_path, chromium):
    """The page of each bundled machine, as the report writes it (ellipsoid included),
    in headless Chromium: the bounding box of the drawing covers the middle of the
    frame, is centred on it and fills a good part of it."""
    page = tmp_path / f"{name}.html"
    assert main(["show", name, "--ellipsoid", "--html", str(page)]) == 0
    pixels = screenshot(chromium, page, tmp_path / f"{name}.png")
    rows, columns = np.nonzero(_drawn(pixels))
    height, width = pixels.shape[:2]
    top, bottom = rows.min() / height, rows.max() / height
    left, right = columns.min() / width, columns.max() / width
    assert top < 0.45 and bottom > 0.55 and left < 0.45 and right > 0.55, (top, bottom, left, right)
    assert abs((top + bottom) / 2 - 0.5) < 0.15 and abs((left + right) / 2 - 0.5) < 0.15
    assert bottom - top > 0.35, "the machine is drawn too small"


def _difference(a: np.ndarray, b: np.ndarray) -> int:
    return int(np.sum(np.abs(a - b).max(axis=-1) > 0.1))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["rus5p", "rus4p"])
def test_ellipsoid_is_visible_on_machines_with_a_passive_leg(name, tmp_path, chromium):
    """Where the translational compliance is nearly flat (the leg holds a direction),
    the ellipsoid is still drawn large enough to see: thousands of pixels change."""
    plain, with_ellipsoid = tmp_path / "plain.html", tmp_path / "ellipsoid.html"
    assert main(["show", name, "--html", str(plain)]) == 0
    assert main(["show", name, "--ellipsoid", "--html", str(with_ellipsoid)]) == 0
    a = screenshot(chromium, plain, tmp_path / "a.png")
    b = screenshot(chromium, with_ellipsoid, tmp_path / "b.png")
    assert _difference(a, b) > 1500
    assert "semi-axis drawn at 10 % of the longest" in with_ellipsoid.read_text() or name == "rus5p"


@pytest.mark.slow
def test_wrench_draws_a_force_arrow_and_a_fitted_deflection(tmp_path, chromium):
    """A wrench on the Stewart platform with beam struts: a cyan force arrow at the
    platform, a pink deflection line drawn to fit, its factor on the page."""
    page = tmp_path / "load.html"
    load = ["--wrench", "2000", "0", "-3000", "0", "0", "0"]
    assert main(["show", "stewart_beams", *load, "--html", str(page)]) == 0
    text = page.read_text()
    assert "cyan arrow: the force" in text and "drawn ×" in text
    pixels = screenshot(chromium, page, tmp_path / "load.png")
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    cyan = (g > 0.55) & (b > 0.6) & (r < 0.35)
    pink = (r > 0.75) & (g < 0.6) & (b > 0.6)
    assert cyan.sum() > 300 and pink.sum() > 50, (cyan.sum(), pink.sum())
    factor = float(re.search(r"drawn ×([0-9.e+]+)", text).group(1))
    mantissa = factor / 10 ** np.floor(np.log10(factor))
    assert np.isclose(mantissa, [1, 2, 5]).any()
