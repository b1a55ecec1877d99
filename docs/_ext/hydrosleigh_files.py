"""``.. hydrosleigh-files::``: the reference of every input file, generated from the readers' schema
(:mod:`hydrosleigh.io.schema`), so that the documentation and the validation cannot drift."""

from __future__ import annotations

from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective

KIND_WORDS = {"geometry": "sleigh from geometry", "inertia": "sleigh from [inertia]", "system": "[system]"}


def _default(key) -> str:
    from hydrosleigh.io.schema import REQUIRED

    if key.default is REQUIRED:
        return "**required**"
    if key.default is None:
        return "(none)"
    if isinstance(key.default, bool):
        return f"``{str(key.default).lower()}``"
    if isinstance(key.default, tuple):
        return "``[" + ", ".join(repr(v) for v in key.default) + "]``"
    if isinstance(key.default, str):
        return f'``"{key.default}"``'
    return f"``{key.default!r}``"


def _cell(text: str) -> str:
    return " ".join(str(text).replace("|", "\\|").replace("*", "\\*").split()) or "-"


def table_lines(table, level: str) -> list[str]:
    if table.name.startswith("shape ("):
        title = "[shape] with " + table.name[len("shape ("):-1]
    elif table.name.startswith("(") or '"' in table.name:
        title = table.name
    else:
        title = f"[{table.name}]"
    lines = [title, level * len(title), "", _cell(table.meaning).capitalize() + "."]
    if table.kinds:
        lines += ["", "In scenarios: " + ", ".join(KIND_WORDS.get(k, k) for k in table.kinds) + "."]
    lines += ["", ".. list-table::", "   :header-rows: 1", "   :widths: 16 22 16 46", "",
              "   * - key", "     - type", "     - default", "     - meaning"]
    for key in table.keys:
        meaning = _cell(key.meaning)
        if key.check:
            meaning += f" ({key.check})"
        if key.kinds and set(key.kinds) != set(table.kinds):
            meaning += "; only in: " + ", ".join(KIND_WORDS.get(k, k) for k in key.kinds)
        lines += [f"   * - ``{key.name}``", f"     - {_cell(key.type)}", f"     - {_default(key)}",
                  f"     - {meaning}"]
    return lines + [""]


def files_reference() -> list[str]:
    from hydrosleigh.io.schema import iter_tables

    lines = []
    for group, tables in iter_tables():
        lines += [group, "-" * len(group), ""]
        for table in tables:
            lines += table_lines(table, "~")
    return lines


class FilesReference(SphinxDirective):
    def run(self):
        from docutils import nodes
        from sphinx.util.nodes import nested_parse_with_titles

        container = nodes.section()
        container.document = self.state.document
        nested_parse_with_titles(self.state, StringList(files_reference(), source="hydrosleigh_files"), container)
        return container.children


def setup(app):
    app.add_directive("hydrosleigh-files", FilesReference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
