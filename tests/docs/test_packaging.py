"""Packaging files: licence, citation, changelog, typing marker, metadata, one version, links that resolve."""

import re
import tomllib

import yaml_free_cff
from _blocks import ROOT

import hydrosleigh

PAPER = ("Fedorov", "434013", "1004.4484")


def _pyproject():
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_license_is_the_mit_text_pyproject_declares():
    project = _pyproject()["project"]
    assert project["license"] == "MIT"
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "WITHOUT WARRANTY OF ANY KIND" in text


def test_version_has_one_source():
    pyproject = _pyproject()
    assert "version" not in pyproject["project"] and "version" in pyproject["project"]["dynamic"]
    assert pyproject["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "hydrosleigh.__version__"}
    cff = yaml_free_cff.load(ROOT / "CITATION.cff")
    assert cff["version"] == hydrosleigh.__version__
    assert f"## [{hydrosleigh.__version__}]" in (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")


def test_citation_names_the_software_and_the_reference_paper():
    cff = yaml_free_cff.load(ROOT / "CITATION.cff")
    assert cff["cff-version"] == "1.2.0" and cff["license"] == "MIT"
    text = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    for item in PAPER:
        assert item in text


def test_package_is_marked_typed_and_ships_the_marker():
    assert (ROOT / "src" / "hydrosleigh" / "py.typed").is_file()
    assert "py.typed" in _pyproject()["tool"]["setuptools"]["package-data"]["hydrosleigh"]


def test_metadata_is_complete():
    project = _pyproject()["project"]
    for key in ("authors", "keywords", "classifiers", "urls", "readme", "requires-python"):
        assert project.get(key), key
    assert "Typing :: Typed" in project["classifiers"]
    docs = " ".join(project["optional-dependencies"]["docs"])
    for package in ("sphinx", "numpydoc", "sphinx-gallery", "mypy"):
        assert package in docs


def _markdown_and_docs():
    pages = [ROOT / "README.md", ROOT / "CHANGELOG.md"]
    pages += [p for p in (ROOT / "docs").rglob("*") if p.suffix in (".md", ".rst") and "_build" not in p.parts]
    pages += list((ROOT / "examples").rglob("*.py")) + list((ROOT / "examples").rglob("*.toml"))
    return pages


def test_nothing_points_outside_the_repository():
    for page in _markdown_and_docs():
        text = page.read_text(encoding="utf-8")
        for outside in ("../shared", "shared/reference", "DESIGN.md", ".tex"):
            assert outside not in text, f"{page.relative_to(ROOT)} mentions {outside}"


def test_readme_gives_the_paper_and_its_relative_links_resolve():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    for item in PAPER:
        assert item in text
    for target in re.findall(r"\]\(([^)#]+)\)", text):
        if "://" not in target:
            assert (ROOT / target).exists(), target
