"""Every example script runs (smoke test)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"
ARGUMENTS = {
    "table_6_1.py": [],
    "first_calls.py": ["--quick"],
    "machine_rates.py": ["--seconds", "0.2"],
    "compare_routes.py": ["--poses", "2"],
    "generate_models.py": ["--out", "{tmp}"],
    "benchmark.py": ["--poses", "200", "--map-poses", "2000", "--quick"],
    "generated_docs.py": ["--out", "{tmp}"],
    "benchmark_machines.py": ["--quick", "--json", "{tmp}/machines.json"],
    "performance_table.py": [],
    "profile_kernel.py": ["--poses", "2000"],
    "chain_models.py": ["--out", "{tmp}", "--fixtures", "{tmp}/fixtures"],
    "loaded_stiffness.py": ["--out", "{tmp}/loaded.png", "--levels", "3"],
    "closed_form_baseline.py": ["--poses", "2000"],
    "generated_kernels.py": ["--check"],
}


@pytest.mark.slow
@pytest.mark.parametrize("script", sorted(p.name for p in SCRIPTS.glob("*.py")))
def test_script_runs(script, tmp_path):
    assert script in ARGUMENTS, f"add {script} to the smoke test"
    args = [a.format(tmp=tmp_path) for a in ARGUMENTS[script]]
    proc = subprocess.run(
        [sys.executable, str(SCRIPTS / script), *args],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip()


@pytest.mark.parametrize(
    "page", ["README.md", "docs/getting-started.md", "docs/guide.md", "docs/own-machine.md"]
)
def test_python_examples_run(page):
    """The Python examples of the README and of the site's pages, as written, in order
    (later blocks build on the names of earlier ones, as a reader's session would); each
    page ends with a batch whose every pose was computed."""
    text = (SCRIPTS.parent / page).read_text(encoding="utf-8")
    blocks = text.split("```python\n")[1:]
    assert blocks
    namespace: dict = {}
    for block in blocks:
        exec(compile(block.split("```")[0], page, "exec"), namespace)
    assert (namespace["batch"].status == 0).all()


def test_every_subpackage_is_packaged():
    """A subpackage missing from pyproject's list installs nowhere but in editable mode."""
    import tomllib

    root = SCRIPTS.parent
    listed = set(
        tomllib.loads((root / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    found = {
        "pkmkit." + ".".join(path.parent.relative_to(root / "src" / "pkmkit").parts)
        for path in (root / "src" / "pkmkit").rglob("__init__.py")
    }
    found = {name.rstrip(".") for name in found}
    assert found <= listed, sorted(found - listed)


def test_the_performance_page_is_the_benchmarks():
    """The performance page's block is what scripts/performance_table.py makes of the
    benchmark's JSON in docs/ (regenerate both with scripts/benchmark.py --json
    docs/benchmark.json, then scripts/performance_table.py --page docs/performance.md)."""
    import json

    sys.path.insert(0, str(SCRIPTS))
    from performance_table import replaced

    root = SCRIPTS.parent
    readme = (root / "docs" / "performance.md").read_text(encoding="utf-8")
    figures = json.loads((root / "docs" / "benchmark.json").read_text(encoding="utf-8"))
    assert replaced(readme, figures) == readme
    assert set(figures["machines"]) >= {"rus6", "rus5p", "rus4p", "rus3p", "stewart"}
