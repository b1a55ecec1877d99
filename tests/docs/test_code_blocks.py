"""Every code block of the README and the documentation pages runs (Python) or parses (TOML)."""

import importlib.util
import os
import tomllib

import pytest
from _blocks import ROOT, code_blocks, run_blocks

PAGES = sorted(p for p in (ROOT / "docs").rglob("*") if p.suffix in (".md", ".rst")
               and not {"_build", "api", "auto_gallery"} & set(p.parts))
PYTHON_PAGES = [p for p in PAGES if code_blocks(p, "python")]


@pytest.fixture
def at_root():
    previous = os.getcwd()
    os.chdir(ROOT)
    try:
        yield
    finally:
        os.chdir(previous)


def _needs_missing_extra(block) -> bool:
    return "capytaine" in block.code and importlib.util.find_spec("capytaine") is None


def test_readme_python_blocks_run_in_order(at_root):
    blocks = code_blocks(ROOT / "README.md", "python")
    assert len(blocks) >= 2
    run_blocks([b for b in blocks if not _needs_missing_extra(b)])


def test_readme_library_example_defines_what_it_uses(at_root):
    namespace = run_blocks(code_blocks(ROOT / "README.md", "python")[:1])
    for name in ("I6", "nu", "xi0", "t", "system", "run", "traj", "check", "a"):
        assert name in namespace, name
    assert namespace["run"].max_constraint_residual < 1e-10


def test_the_guides_have_code_that_runs():
    names = {p.name for p in PYTHON_PAGES}
    assert {"getting_started.rst", "planar_sleigh.rst", "added_inertia.rst", "eps_3d.rst", "sweeps.rst"} <= names


@pytest.mark.parametrize("page", PYTHON_PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_documentation_python_blocks_run(page, at_root):
    run_blocks([b for b in code_blocks(page, "python") if not _needs_missing_extra(b)])


@pytest.mark.parametrize("page", [ROOT / "README.md", *PAGES], ids=lambda p: str(p.relative_to(ROOT)))
def test_toml_blocks_parse(page):
    for block in code_blocks(page, "toml"):
        try:
            tomllib.loads(block.code)
        except tomllib.TOMLDecodeError as exc:
            raise AssertionError(f"{block.where()}: {exc}") from exc
