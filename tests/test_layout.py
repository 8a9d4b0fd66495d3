"""The shape of the package: one Design protocol and one route registry, a small top
level, no import cycles, functions of a readable size, and documented exports."""

from __future__ import annotations

import ast
import inspect
import re
import sys
import warnings
from pathlib import Path

import grimp
import numpy as np
import pytest

import pkmkit
from helpers.machines import k_link_of
from pkmkit.design.base import DESIGN_KINDS, Design

SRC = Path(pkmkit.__file__).resolve().parent
ROOT = Path(__file__).resolve().parents[1]
"""The repository (the package may be installed elsewhere, as CI installs it)."""
MAX_FUNCTION_LINES = 150


def _python_files():
    return sorted(SRC.rglob("*.py"))


def test_only_the_registry_and_the_loaders_ask_which_class_a_design_is():
    """No ``isinstance(design, …Design)`` outside the registry and the loaders: every
    other module asks the registry, or the design's protocol."""
    allowed = {"registry", "design/loader.py", "design/chain_loader.py"}
    found = []
    for path in _python_files():
        relative = path.relative_to(SRC).as_posix()
        if any(relative.startswith(a) for a in allowed):
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if re.search(r"isinstance\(.*Design", line):
                found.append(f"{relative}:{number}: {line.strip()}")
    assert not found, found


def test_the_top_level_is_small():
    """At most three modules beside the subpackages: __init__, the registry's package
    aside, and errors."""
    modules = sorted(p.name for p in SRC.glob("*.py"))
    assert len(modules) <= 3 and "errors.py" in modules, modules


def test_no_import_cycles():
    """No module imports one that imports it back, however far round (grimp counts the
    imports inside functions too)."""
    graph = grimp.build_graph("pkmkit")
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    cycles = []
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))

    def visit(module: str) -> None:  # Tarjan's strongly connected components
        index[module] = low[module] = len(index)
        stack.append(module)
        for imported in graph.find_modules_directly_imported_by(module):
            if imported not in index:
                visit(imported)
                low[module] = min(low[module], low[imported])
            elif imported in stack:
                low[module] = min(low[module], index[imported])
        if low[module] == index[module]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == module:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for module in sorted(graph.modules):
        if module not in index:
            visit(module)
    assert not cycles, cycles


def _marked_as_kernel(lines: list[str], node: ast.AST) -> bool:
    """A compiled kernel says why it is one function (a ``noqa: C901`` with a reason)."""
    head = "\n".join(lines[max(node.lineno - 3, 0) : node.lineno])
    return "noqa: C901" in head


def test_functions_are_of_a_readable_size():
    """No function over 150 lines, but the compiled kernels that say why."""
    long = []
    for path in _python_files():
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                size = node.end_lineno - node.lineno + 1
                if size > MAX_FUNCTION_LINES and not _marked_as_kernel(lines, node):
                    long.append(f"{path.relative_to(SRC)}:{node.lineno} {node.name} ({size})")
    assert not long, long


DOCUMENTED = (
    "pkmkit",
    "pkmkit.registry",
    "pkmkit.registry.route",
    "pkmkit.design",
    "pkmkit.design.base",
    "pkmkit.statics.result",
    "pkmkit.analysis.deflection",
    "pkmkit.analysis.indices",
    "pkmkit.analysis.modes",
    "pkmkit.analysis.dynamic_map",
    "pkmkit.analysis.loaded",
    "pkmkit.analysis.workspace",
    "pkmkit.batch",
    "pkmkit.outputs.maps",
    "pkmkit.outputs.report",
    "pkmkit.study",
    "pkmkit.core.schema",
)
"""The modules of the API reference (docs/api.md): what a user is shown as the API."""


def test_the_documented_modules_are_those_of_the_api_reference():
    page = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    shown = set(re.findall(r"^::: (\S+)", page, re.M))
    assert shown <= set(DOCUMENTED), shown - set(DOCUMENTED)


def _exported_functions():
    import importlib

    seen = set()
    for module in DOCUMENTED:
        namespace = importlib.import_module(module)
        for name in namespace.__all__:
            value = getattr(namespace, name)
            if inspect.isfunction(value) and value not in seen:
                seen.add(value)
                yield f"{module}.{name}", value


@pytest.mark.parametrize("name, function", list(_exported_functions()))
def test_exported_functions_document_their_arguments(name, function):
    """Every exported function with arguments has an Args section naming each."""
    params = [p for p in inspect.signature(function).parameters if p not in ("self", "cls")]
    if not params:
        return
    doc = inspect.getdoc(function) or ""
    assert "Args:" in doc, name
    args = doc.split("Args:", 1)[1]
    for param in params:
        assert re.search(rf"^\s+\**{param}\b", args, re.M), f"{name}: {param}"


@pytest.mark.parametrize("name", [*pkmkit.available_designs(), "ur5"])
def test_stiffness_works_on_every_bundled_design(name):
    """``pkmkit.stiffness`` takes every bundled design (and a serial arm) and gives the
    result of the design's usual route: the same numbers as that route's own function."""
    design = pkmkit.load_design(name)
    assert isinstance(design, Design) and design.kind in DESIGN_KINDS
    k_link = None if design.kind == "arm" else k_link_of(design)
    result = pkmkit.stiffness(design, k_link=k_link)
    direct = pkmkit.route(design).stiffness(None, k_link)
    assert result.method == pkmkit.route(design).name
    assert np.array_equal(result.compliance, direct.compliance)
    if design.kind == "rus":
        book = pkmkit.analytic_stiffness(design, None, k_link)
        assert np.array_equal(result.compliance, book.compliance)
    assert np.all(np.isfinite(result.compliance))
    scale = np.abs(result.compliance).max()
    assert np.abs(result.compliance - result.compliance.T).max() <= 1e-12 * scale


@pytest.mark.parametrize("name", ["stewart", "rus6", "rus5p"])
def test_every_route_of_a_design_gives_one_answer(name):
    """The routes the registry lists for a design agree at its reference pose (1e-9 of
    the compliance), one pose and batched, and a route it does not list is refused
    with the list."""
    design = pkmkit.load_design(name)
    k_link = k_link_of(design)
    names = pkmkit.registry.routes_of(design)
    results = {m: pkmkit.stiffness(design, k_link=k_link, method=m) for m in names}
    first = results[names[0]].compliance
    for method, result in results.items():
        gap = np.linalg.norm(result.compliance - first) / np.linalg.norm(first)
        assert gap < 1e-9, (method, gap)
        batch = pkmkit.batch_stiffness(
            design, pkmkit.reference_task(design)[None], k_link, method=method
        )
        assert batch.status.tolist() == [0]
        assert np.linalg.norm(batch.compliance[0] - result.compliance) <= 1e-12 * np.linalg.norm(
            first
        )
    other = next(m for m in ("analytic", "screw") if m not in names)
    with pytest.raises(pkmkit.InvalidParameter, match=" or ".join(names[-2:])):
        pkmkit.route(design, other)


def test_the_old_name_of_the_rus_design_warns():
    """``MachineDesign`` is ``RusDesign``, for one release, with a DeprecationWarning."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        old = pkmkit.MachineDesign
    assert old is pkmkit.RusDesign
    assert any(issubclass(w.category, DeprecationWarning) for w in caught)
    with pytest.raises(AttributeError):
        pkmkit.NoSuchName  # noqa: B018


def test_anything_but_a_design_is_refused_by_the_registry():
    """The registry refuses an object that is not a design, naming its type."""
    with pytest.raises(pkmkit.InvalidParameter, match="dict"):
        pkmkit.stiffness({"name": "rus6"})


def test_version_has_one_source():
    """``__version__`` is the installed package's, which pyproject.toml sets."""
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert pkmkit.__version__ == project["project"]["version"]
    init = (SRC / "__init__.py").read_text(encoding="utf-8")
    assert project["project"]["version"] not in init


def test_import_pkmkit_is_light():
    """``import pkmkit`` loads neither numba nor Pinocchio (nor matplotlib, Dask,
    meshcat): they load with the work that needs them. (Its time is measured in the
    benchmark, not here.)"""
    import subprocess
    import sys

    code = (
        "import sys, pkmkit; heavy = [m for m in ('numba', 'pinocchio', 'matplotlib', "
        "'dask', 'meshcat', 'scipy') if m in sys.modules]; print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
    lazy = subprocess.run(
        [sys.executable, "-c", "import pkmkit; print(pkmkit.PinocchioMachine.__name__)"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert lazy.stdout.strip() == "PinocchioMachine"
