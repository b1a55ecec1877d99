"""Every public name (``hydrosleigh.__all__`` and the ``__all__`` of every public module) is in the built API
reference, and the reference pages are generated from the package as it is.

The check reads the site's ``objects.inv``: ``.ci/run`` builds the site first and sets
``HYDROSLEIGH_DOCS_HTML`` to it, and there a missing build is a failure. Without that variable and without
an up-to-date build in ``docs/_build/html`` the inventory test skips, saying so; the generator test always
runs.
"""

import importlib
import inspect
import os
import posixpath
import sys
from pathlib import Path

import pytest
from _blocks import ROOT

sys.path.insert(0, str(ROOT / "docs" / "_ext"))
import hydrosleigh_api  # noqa: E402

BUILD = Path(os.environ.get("HYDROSLEIGH_DOCS_HTML", ROOT / "docs" / "_build" / "html"))


def _inventory() -> dict[str, str]:
    from sphinx.util.inventory import InventoryFile

    path = BUILD / "objects.inv"
    if not path.is_file():
        if "HYDROSLEIGH_DOCS_HTML" in os.environ:
            pytest.fail(f"no API reference built at {BUILD} (.ci/run builds it before the tests)")
        pytest.skip(f"the documentation is not built ({path} missing; python -m sphinx -W docs {BUILD})")
    newest = max(source.stat().st_mtime for source in (ROOT / "src").rglob("*.py"))
    if "HYDROSLEIGH_DOCS_HTML" not in os.environ and path.stat().st_mtime < newest:
        pytest.skip(f"the documentation build at {BUILD} is older than the sources; rebuild it")
    with open(path, "rb") as stream:
        inventory = InventoryFile.load(stream, "", posixpath.join)
    return {name: kind for kind, entries in inventory.items() if kind.startswith("py:") for name in entries}


def _resolve(dotted: str):
    parts = dotted.split(".")
    for split in range(len(parts), 0, -1):
        try:
            value = importlib.import_module(".".join(parts[:split]))
        except ImportError:
            continue
        try:
            for part in parts[split:]:
                value = getattr(value, part)
        except AttributeError:
            return None
        return value
    return None


def _public_names():
    for module_name in hydrosleigh_api.public_modules():
        module = importlib.import_module(module_name)
        for name in getattr(module, "__all__", ()):
            yield module_name, name, getattr(module, name)


def test_every_public_name_is_in_the_api_reference():
    documented = _inventory()
    objects = {id(_resolve(name)) for name, kind in documented.items() if kind != "py:module"}
    missing = []
    for module_name, name, value in _public_names():
        if inspect.ismodule(value):
            found = value.__name__ in documented
        elif inspect.isclass(value) or inspect.isroutine(value):
            found = id(value) in objects or f"{module_name}.{name}" in documented
        else:
            found = any(entry.endswith(f".{name}") and _resolve(entry) is value for entry in documented)
        if not found:
            missing.append(f"{module_name}.{name}")
    assert not missing, f"not in the API reference: {missing}"
    assert "hydrosleigh.PlanarSleigh" in documented and "hydrosleigh.PlanarSleigh.asymptotics" in documented


def test_generated_pages_document_each_object_once_where_it_is_imported_from():
    modules = hydrosleigh_api.public_modules()
    assert modules[0] == "hydrosleigh" and "hydrosleigh.sleigh" in modules
    assert not any(part.startswith("_") for name in modules for part in name.split("."))
    places = hydrosleigh_api.canonical_places(modules)
    import hydrosleigh

    top = {name for name, _ in places["hydrosleigh"]}
    assert top == {name for name in hydrosleigh.__all__ if not inspect.ismodule(getattr(hydrosleigh, name))}
    seen = [id(value) for objects in places.values() for _, value in objects
            if inspect.isclass(value) or inspect.isroutine(value)]
    assert len(seen) == len(set(seen))
    page = hydrosleigh_api.module_page("hydrosleigh", places["hydrosleigh"], ["hydrosleigh.sleigh"])
    assert ".. autoclass:: hydrosleigh.PlanarSleigh" in page and "hydrosleigh.sleigh" in page
