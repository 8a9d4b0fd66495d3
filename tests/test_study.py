"""Design studies: the study file is validated like a design file; sampling is
reproducible; each design's row is the batched route's reduction; a real Dask
LocalCluster (two workers on loopback) gives exactly the serial rows, also when a worker
is killed mid-study and when a stopped study is resumed; CMA-ES finds the optimum that an
exhaustive grid search finds."""

from __future__ import annotations

import math
import os
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import tomllib

from pkmkit.cli import main
from pkmkit.design import available_designs, models_dir
from pkmkit.errors import InvalidStudy
from pkmkit.study import (
    evaluate_chunk,
    evaluate_design,
    load_study,
    read_results,
    run_optimise,
    run_sweep,
    sample_parameters,
)
from pkmkit.study.toml_text import toml_text

SMALL = """
name = "small"
design = "rus6"

[parameters]
"geometry.base_radius" = { range = [0.13, 0.18] }
"geometry.platform_radius" = { range = [0.05, 0.07] }

[sampling]
method = "grid"
points = 3

[workspace]
x = [-0.12, 0.12]
y = [-0.12, 0.12]
z = 0.68

[evaluation]
resolution = 7
chunk = 2
wrench = [10.0, 0.0, -20.0, 0.0, 0.0, 0.0]

[[constraints]]
index = "workspace_share"
min = 0.5
"""


def _study(tmp_path: Path, text: str = SMALL, name: str = "study.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def cluster():
    """A real dask.distributed LocalCluster: two worker processes on loopback, started
    for this module's tests and stopped after them."""
    from dask.distributed import LocalCluster

    local = LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
    )
    yield local
    local.close()


@pytest.mark.parametrize(
    "edit, key",
    [
        (('method = "grid"', 'method = "random"'), "sampling.method"),
        (("points = 3", "pionts = 3"), "sampling.pionts"),
        (("[sampling]", "[samplings]"), "samplings"),
        (('"geometry.base_radius"', '"geometry.base_radus"'), "parameters.geometry.base_radus"),
        (("range = [0.13, 0.18]", "range = [0.18, 0.13]"), "parameters.geometry.base_radius.range"),
        (('method = "grid"', 'method = "sobol"\nsamples = 100'), "sampling.samples"),
        (('index = "workspace_share"', 'index = "stiffness"'), "constraints[0].index"),
        (("resolution = 7", "resolution = 1"), "evaluation.resolution"),
        (('design = "rus6"', 'design = "nothing"'), "design"),
        (("x = [-0.12, 0.12]", "q = [-0.12, 0.12]"), "design"),
    ],
)
def test_study_file_is_validated(tmp_path, edit, key):
    text = SMALL.replace(*edit)
    assert text != SMALL
    with pytest.raises(InvalidStudy) as raised:
        load_study(_study(tmp_path, text))
    assert raised.value.key == key, raised.value


def test_sampling_is_reproducible_and_in_range(tmp_path):
    grid = sample_parameters(load_study(_study(tmp_path)))
    assert grid.shape == (9, 2) and len({tuple(r) for r in grid}) == 9
    for method, extra in (("lhs", "samples = 40\nseed = 3"), ("sobol", "samples = 64\nseed = 3")):
        text = SMALL.replace('method = "grid"\npoints = 3', f'method = "{method}"\n{extra}')
        study = load_study(_study(tmp_path, text))
        first, again = sample_parameters(study), sample_parameters(study)
        np.testing.assert_array_equal(first, again)
        assert first.shape[0] in (40, 64)
        assert np.all(first[:, 0] >= 0.13) and np.all(first[:, 0] <= 0.18)
        assert np.all(first[:, 1] >= 0.05) and np.all(first[:, 1] <= 0.07)
    listed = SMALL.replace("{ range = [0.05, 0.07] }", "{ values = [0.05, 0.06] }")
    listed = listed.replace('method = "grid"\npoints = 3', 'method = "lhs"\nsamples = 30')
    values = sample_parameters(load_study(_study(tmp_path, listed)))[:, 1]
    assert set(values) == {0.05, 0.06}


@pytest.mark.parametrize("name", available_designs())
def test_written_design_files_read_back_the_same(name):
    document = tomllib.loads((models_dir() / f"{name}.toml").read_text(encoding="utf-8"))
    assert tomllib.loads(toml_text(document, "a header\nof two lines")) == document


def test_a_row_is_the_batched_routes_reduction(tmp_path):
    """The indices of one design equal the reductions of the map of the same design
    over the same grid, computed here through the maps module."""
    from pkmkit.outputs.maps import compute_map

    study = load_study(_study(tmp_path))
    values = sample_parameters(study)[4]
    row = evaluate_design(study, 4, values)
    m = compute_map(study.design_for(values), resolution=study.resolution, show_progress=False)
    usable = m.valid & ~m.flagged
    assert row["workspace_share"] == usable.mean()
    assert row["worst_translational_stiffness"] == np.min(m.translational[usable][:, 0])
    assert row["worst_rotational_stiffness"] == np.min(m.rotational[usable][:, 0])
    assert row["worst_condition"] == np.max(m.condition[usable])
    assert row["status"] == "ok" and row["feasible"] == (row["workspace_share"] >= 0.5)


def test_failed_designs_are_rows(tmp_path):
    """A design the values make invalid, and one that reaches no point of its
    workspace, are rows with a status and a reason."""
    study = load_study(_study(tmp_path, SMALL))  # its ranges' ends load; -0.1 does not
    bad = evaluate_design(study, 0, [-0.1, 0.06])
    assert bad["status"] == "invalid" and "base_radius" in bad["reason"]
    assert not bad["feasible"] and math.isnan(bad["worst_condition"])
    high = load_study(
        _study(tmp_path, SMALL.replace("x = [-0.12, 0.12]", "x = [0.9, 1.0]"), "high.toml")
    )
    row = evaluate_design(high, 2, [0.15, 0.06])
    assert row["status"] == "unreachable" and "reachable" in row["reason"]
    assert row["workspace_share"] == 0.0


def _serial(study) -> dict[str, np.ndarray]:
    samples = sample_parameters(study)
    rows = evaluate_chunk(study, 0, samples)
    return {key: np.array([r[key] for r in rows]) for key in rows[0]}


def _same(table: dict, serial: dict) -> None:
    assert set(table) == set(serial)
    for key in serial:
        np.testing.assert_array_equal(table[key], serial[key], err_msg=key)


@pytest.mark.slow
def test_local_cluster_equals_serial(tmp_path, cluster):
    study = load_study(_study(tmp_path))
    result = run_sweep(
        study, tmp_path / "out", scheduler=cluster.scheduler_address, show_progress=False
    )
    assert result.designs == result.computed == 9
    _same(read_results(result.table), _serial(study))
    assert result.csv.read_text().count("\n") == 10


@pytest.mark.slow
def test_a_killed_worker_does_not_change_the_results(tmp_path, cluster):
    """One worker process is killed once the first chunk is written; its tasks are
    computed again elsewhere and the table is the serial one."""
    from dask.distributed import Client

    text = SMALL.replace("points = 3", "points = 8").replace("resolution = 7", "resolution = 41")
    text = text.replace("chunk = 2", "chunk = 1")
    study = load_study(_study(tmp_path, text))
    out = tmp_path / "out"
    killed = {}

    def kill_one() -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not list((out / "parts").glob("part-*.parquet")):
            time.sleep(0.01)
        with Client(cluster.scheduler_address) as client:
            pids = client.run(os.getpid)
            killed["parts"] = len(list((out / "parts").glob("part-*.parquet")))
            os.kill(next(iter(pids.values())), 9)

    thread = threading.Thread(target=kill_one)
    thread.start()
    result = run_sweep(study, out, scheduler=cluster.scheduler_address, show_progress=False)
    thread.join()
    assert 0 < killed["parts"] < 64, killed  # killed in the middle of the study
    _same(read_results(result.table), _serial(study))


def test_a_resumed_study_equals_an_uninterrupted_one(tmp_path, cluster):
    study = load_study(_study(tmp_path))
    whole = run_sweep(
        study, tmp_path / "whole", scheduler=cluster.scheduler_address, show_progress=False
    )
    out = tmp_path / "stopped"
    run_sweep(study, out, scheduler=cluster.scheduler_address, show_progress=False)
    for name in ("part-000001.parquet", "part-000003.parquet"):
        (out / "parts" / name).unlink()  # a study stopped before these chunks
    (out / "results.parquet").unlink()
    resumed = run_sweep(
        study, out, scheduler=cluster.scheduler_address, resume=True, show_progress=False
    )
    assert resumed.computed == 4  # two chunks of two designs, nothing else
    _same(read_results(resumed.table), read_results(whole.table))
    changed = load_study(
        _study(tmp_path, SMALL.replace("points = 3", "points = 4"), "changed.toml")
    )
    with pytest.raises(Exception, match="another study"):
        run_sweep(
            changed, out, scheduler=cluster.scheduler_address, resume=True, show_progress=False
        )
    with pytest.raises(Exception, match="--resume continues it"):
        run_sweep(study, out, scheduler=cluster.scheduler_address, show_progress=False)


@pytest.mark.slow
def test_optimiser_finds_the_grid_optimum(tmp_path, cluster):
    """Maximise the weakest rotational stiffness over two radii: CMA-ES on the cluster
    reaches the best value of an exhaustive 9 × 9 grid search of the same ranges."""
    from dask.distributed import Client

    text = SMALL.replace("points = 3", "points = 9") + (
        '\n[optimise]\nobjective = "worst_rotational_stiffness"\ngoal = "maximise"\n'
        "generations = 25\npopulation = 10\nseed = 2\n"
    )
    study = load_study(_study(tmp_path, text))
    grid = _serial(study)
    feasible = grid["feasible"]
    best_grid = np.max(grid["worst_rotational_stiffness"][feasible])
    with Client(cluster.scheduler_address) as client:
        found = run_optimise(study, client, show_progress=False)
    assert found.best is not None and found.best["feasible"]
    assert found.best["worst_rotational_stiffness"] >= best_grid * (1 - 1e-3)
    spacing = np.array([(0.18 - 0.13) / 8, (0.07 - 0.05) / 8])
    at = np.argmax(np.where(feasible, grid["worst_rotational_stiffness"], -np.inf))
    where = np.array([grid["geometry.base_radius"][at], grid["geometry.platform_radius"][at]])
    assert np.all(np.abs(np.array(found.values) - where) <= spacing + 1e-12)


@pytest.mark.slow
def test_sweep_and_optimise_cli(tmp_path, capsys):
    """`pkmkit sweep` on its own local cluster writes the table and the figures; a bad
    study is one line and status 2; `pkmkit optimise` writes a design file that
    `pkmkit report` accepts."""
    study = _study(tmp_path, SMALL.replace("points = 3", "points = 2"))
    out = tmp_path / "sweep"
    assert main(["sweep", str(study), "--out", str(out), "--workers", "1"]) == 0
    printed = capsys.readouterr().out
    assert "4 designs" in printed and "design-poses/s" in printed
    for name in ("results.parquet", "results.csv", "pareto.png", "sensitivity.png"):
        assert (out / name).stat().st_size > 100
    bad = _study(tmp_path, SMALL.replace('method = "grid"', 'method = "x"'), "bad.toml")
    assert main(["sweep", str(bad), "--out", str(tmp_path / "b")]) == 2
    error = capsys.readouterr().err
    assert "sampling.method" in error and error.count("\n") == 1
    text = SMALL + "\n[optimise]\ngenerations = 3\npopulation = 4\n"
    best = tmp_path / "best.toml"
    argv = [
        "optimise",
        str(_study(tmp_path, text, "opt.toml")),
        "--out",
        str(best),
        "--workers",
        "1",
    ]
    assert main(argv) == 0, capsys.readouterr().err
    assert "best worst_translational_stiffness" in capsys.readouterr().out
    assert (
        main(["report", str(best), "--out", str(tmp_path / "r"), "--no-html", "--resolution", "3"])
        == 0
    )
    assert (tmp_path / "r" / "small_best" / "table.json").exists()
    assert main(argv) == 2  # the file exists now: not replaced without --force


def test_local_cluster_is_on_loopback_and_stops():
    from pkmkit.study.cluster import dask_client

    with dask_client(workers=2) as client:
        info = client.scheduler_info()
        addresses = [client.scheduler.address, *info["workers"]]
        assert len(info["workers"]) == 2
        assert all(a.startswith("tcp://127.0.0.1:") for a in addresses), addresses
        cluster = client.cluster
    assert client.status == "closed" and cluster.status.name == "closed"


def test_study_format_doc_is_generated_from_the_schema():
    """docs/study-format.md is what the schema says (regenerate with
    scripts/generated_docs.py), and the bundled study loads."""
    from pkmkit.study.schema import format_study_reference

    root = Path(__file__).resolve().parents[1]
    doc = (root / "docs" / "study-format.md").read_text(encoding="utf-8")
    assert doc == format_study_reference() and "worst_tool_deflection" in doc
    study = load_study(root / "studies" / "rus6-radii.toml")
    assert len(sample_parameters(study)) == 1024 and study.resolution == 21


CHAIN = """
name = "tool_length"
design = "stewart_beams"

[parameters]
"tool.point[2]" = { range = [-0.3, -0.05] }
"platform_mass.mass" = { values = [40.0, 80.0] }

[evaluation]
resolution = 3
wrench = [200.0, 0.0, -500.0, 0.0, 0.0, 0.0]
"""


def test_parameters_reach_into_lists_of_any_design(tmp_path):
    """A parameter is any numeric value of the design file, list items included: the
    tool point's z of a chain design. A longer tool deflects more under the same load."""
    study = load_study(_study(tmp_path, CHAIN))
    short = evaluate_design(study, 0, [-0.05, 40.0])
    long = evaluate_design(study, 1, [-0.3, 40.0])
    assert short["status"] == long["status"] == "ok"
    assert long["worst_tool_deflection"] > short["worst_tool_deflection"]
    assert study.design_for([-0.3, 80.0]).tool.point[2] == -0.3
    for key in ('"tool.point[5]"', '"tool.pint[2]"', '"tool.point[2]x"'):
        with pytest.raises(InvalidStudy, match="not a key of the base design"):
            load_study(_study(tmp_path, CHAIN.replace('"tool.point[2]"', key), "bad.toml"))
