"""Sphinx configuration of the hydrosleigh documentation (``python -m sphinx -W docs docs/_build/html``)."""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE.parent / "src"))

import hydrosleigh  # noqa: E402

project = "hydrosleigh"
author = "The hydrosleigh contributors"
copyright = "2026, The hydrosleigh contributors"  # noqa: A001 - Sphinx's name
release = version = hydrosleigh.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "myst_parser",
    "hydrosleigh_api",
    "hydrosleigh_cli",
    "hydrosleigh_files",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "gallery/README.rst", "**.ipynb_checkpoints"]
html_theme = "pydata_sphinx_theme"
html_title = f"hydrosleigh {release}"
html_theme_options = {"navigation_depth": 3, "show_toc_level": 2}
html_static_path: list[str] = []

autodoc_member_order = "bysource"
autodoc_typehints = "none"  # numpydoc's Parameters sections carry the types
autodoc_default_options = {"exclude-members": "__init__, __new__, __post_init__"}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
myst_heading_anchors = 3
smartquotes = False  # keep -- and quotes of command lines as typed
# docstrings cite "eq. (20) of [1]" in plain words, with the paper in a numpydoc References section
suppress_warnings = ["ref.citation"]


def _plain_citations(app, what, name, obj, options, lines):
    """``[1]_`` in a docstring without its own ``.. [1]`` (the citation is in the class or module) is
    written ``[1]``: docutils would report an unknown target."""
    import re

    text = "\n".join(lines)
    for label in set(re.findall(r"\[(\w+)\]_", text)):
        if f".. [{label}]" not in text:
            lines[:] = [line.replace(f"[{label}]_", f"[{label}]") for line in lines]


def _no_type_docstring(app, what, name, obj, options, lines):
    """A constant without a docstring of its own would show its type's (e.g. numpy.ndarray's): none."""
    own = type(obj).__doc__
    if what not in ("data", "attribute") or not isinstance(own, str):
        return
    long_lines = [line.strip() for line in lines if len(line.strip()) > 30]
    if long_lines and sum(line in own for line in long_lines) > 0.8 * len(long_lines):
        lines.clear()


def setup(app):
    app.connect("autodoc-process-docstring", _no_type_docstring, priority=300)
    app.connect("autodoc-process-docstring", _plain_citations, priority=400)


sphinx_gallery_conf = {
    "examples_dirs": "gallery",
    "gallery_dirs": "auto_gallery",
    "filename_pattern": r"/plot_",
    "image_scrapers": ("hydrosleigh_gallery",),
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "show_memory": False,
    "plot_gallery": "True",
}
