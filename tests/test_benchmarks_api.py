"""The benchmarks name only what the package has: every ``from hydrosleigh... import ...`` in ``benchmarks/``,
in the code or in the statements they run in fresh processes (strings), resolves.

The benchmarks are not run by the tests (they take minutes and assert no timings); this keeps them from drifting
from the API silently, as ``bench_startup.py`` did when ``warm_cache`` moved from ``batch`` to the CLI module.
"""

from __future__ import annotations

import ast
import importlib
import re
from pathlib import Path

import pytest

BENCHMARKS = sorted((Path(__file__).resolve().parents[1] / "benchmarks").glob("*.py"))
IN_STRINGS = re.compile(r"from\s+(hydrosleigh[\w.]*)\s+import\s+([\w, ]+)")


def _imports(path: Path) -> set[tuple[str, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "hydrosleigh":
            found.update((node.module, alias.name) for alias in node.names)
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            for module, names in IN_STRINGS.findall(node.value):
                found.update((module, name.split(" as ")[0].strip()) for name in names.split(",") if name.strip())
    return found


def test_the_benchmarks_are_found():
    assert len(BENCHMARKS) >= 10 and any(p.name == "bench_startup.py" for p in BENCHMARKS)
    assert ("hydrosleigh.cli.warm_cache", "warm_cache") in _imports(BENCHMARKS[[p.name for p in BENCHMARKS].index(
        "bench_startup.py")])  # the statement in a string is seen


@pytest.mark.parametrize("path", BENCHMARKS, ids=lambda p: p.name)
def test_every_name_a_benchmark_imports_exists(path):
    for module, name in sorted(_imports(path)):
        target = importlib.import_module(module)
        if not hasattr(target, name):  # a submodule imported by name
            importlib.import_module(f"{module}.{name}")
