"""Generate the API reference from the package itself, so that it follows modules as they move.

Every public module (no component starting with ``_``) gets a page. Each public object is documented once,
on the page of the shallowest public module whose ``__all__`` lists it (``hydrosleigh.PlanarSleigh``, not
``hydrosleigh.sleigh.planar.PlanarSleigh``), or else on the page of the public module that defines it.
Package pages list their ``__all__``. The pages are written to ``reference/api/`` at the start of each build.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from pathlib import Path

PACKAGE = "hydrosleigh"
OUT = "reference/api"


def public_modules(package: str = PACKAGE) -> list[str]:
    root = importlib.import_module(package)
    names = [package]
    for info in pkgutil.walk_packages(root.__path__, f"{package}."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return sorted(names, key=lambda name: (name.count("."), name))


def _exported(module) -> list[str]:
    names = getattr(module, "__all__", None)
    if names is not None:
        return list(names)
    return [name for name, value in vars(module).items() if not name.startswith("_")
            and (inspect.isclass(value) or inspect.isfunction(value))
            and getattr(value, "__module__", None) == module.__name__]


def canonical_places(modules: list[str]) -> dict[str, list[tuple[str, object]]]:
    """``{module: [(name, object), ...]}``: where each public object is documented."""
    places: dict[str, list[tuple[str, object]]] = {name: [] for name in modules}
    seen: set[int] = set()
    for module_name in modules:  # shallowest first
        module = importlib.import_module(module_name)
        for name in _exported(module):
            value = getattr(module, name, None)
            if inspect.ismodule(value):
                continue
            key = id(value) if (inspect.isclass(value) or inspect.isroutine(value)) else id((module_name, name))
            if key in seen:
                continue
            seen.add(key)
            places[module_name].append((name, value))
    return places


def _directive(value) -> str:
    if inspect.isclass(value):
        return "autoexception" if issubclass(value, BaseException) else "autoclass"
    if inspect.isroutine(value):
        return "autofunction"
    return "autodata"


def module_page(module_name: str, objects, children: list[str]) -> str:
    module = importlib.import_module(module_name)
    title = f"``{module_name}``"
    lines = [title, "=" * len(title), "", f".. automodule:: {module_name}", "   :no-members:", ""]
    exported = getattr(module, "__all__", None)
    if exported and children is not None and module.__name__.count(".") <= 1:
        lines += ["Exports: " + ", ".join(f"``{name}``" for name in exported), ""]
    if children:
        lines += [".. toctree::", "   :maxdepth: 1", ""] + [f"   {child}" for child in children] + [""]
    for name, value in objects:
        lines += [f".. {_directive(value)}:: {module_name}.{name}"]
        if inspect.isclass(value) and not issubclass(value, BaseException):
            lines += ["   :members:", "   :show-inheritance:"]
        elif _directive(value) == "autodata" and len(repr(value)) > 80:
            lines += ["   :no-value:"]
        lines += [""]
    return "\n".join(lines)


def write_pages(app) -> None:
    out = Path(app.srcdir) / OUT
    out.mkdir(parents=True, exist_ok=True)
    modules = public_modules()
    places = canonical_places(modules)
    pages = {}
    for module_name in modules:
        children = [m for m in modules if m.rsplit(".", 1)[0] == module_name and m != module_name]
        pages[f"{module_name}.rst"] = module_page(module_name, places[module_name], children)
    for stale in out.glob("*.rst"):
        if stale.name not in pages:
            stale.unlink()
    for name, text in pages.items():
        path = out / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")


def setup(app):
    app.connect("builder-inited", write_pages)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
