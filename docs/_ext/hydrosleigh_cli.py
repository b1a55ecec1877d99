"""``.. hydrosleigh-cli::``: the command-line reference, generated from the argument parser itself."""

from __future__ import annotations

import argparse

from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective


def _subparsers(parser: argparse.ArgumentParser):
    for action in parser._actions:  # argparse has no public accessor for its subcommands
        if isinstance(action, argparse._SubParsersAction):
            helps = {choice.dest: choice.help for choice in action._choices_actions}
            return [(name, sub, helps.get(name, "")) for name, sub in action.choices.items()]
    return []


def _argument_rows(parser: argparse.ArgumentParser) -> list[str]:
    rows = []
    for action in parser._actions:
        if isinstance(action, argparse._HelpAction):
            continue
        names = ", ".join(f"``{option}``" for option in action.option_strings) or f"``{action.metavar or action.dest}``"
        if action.option_strings and action.nargs != 0:
            names += f" ``{action.metavar or action.dest.upper()}``"
        text = (action.help or "").replace("%(default)s", str(action.default))
        if action.choices and not isinstance(action, argparse._SubParsersAction):
            text += " (one of " + ", ".join(f"``{choice}``" for choice in action.choices) + ")"
        if action.default not in (None, False, argparse.SUPPRESS) and action.option_strings and "default" not in text:
            text += f" (default ``{action.default}``)"
        rows += [f"   * - {names}", f"     - {' '.join(text.split()) or '-'}"]
    return rows


def cli_reference() -> list[str]:
    from hydrosleigh.cli import build_parser

    parser = build_parser()
    lines = [parser.description or "", "", ".. code-block:: text", ""]
    lines += ["   " + line for line in parser.format_usage().splitlines()] + [""]
    for name, sub, help_text in _subparsers(parser):
        title = f"hydrosleigh {name}"
        lines += [title, "-" * len(title), "", (help_text or "").capitalize() + ".", "",
                  " ".join((sub.description or "").split()), "", ".. code-block:: text", ""]
        lines += ["   " + line for line in sub.format_usage().replace("usage: ", "").splitlines()] + [""]
        rows = _argument_rows(sub)
        if rows:
            lines += [".. list-table::", "   :header-rows: 1", "   :widths: 30 70", "",
                      "   * - argument", "     - meaning"] + rows + [""]
    return lines


class CliReference(SphinxDirective):
    def run(self):
        from docutils import nodes
        from sphinx.util.nodes import nested_parse_with_titles

        container = nodes.section()
        container.document = self.state.document
        nested_parse_with_titles(self.state, StringList(cli_reference(), source="hydrosleigh_cli"), container)
        return container.children


def setup(app):
    app.add_directive("hydrosleigh-cli", CliReference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
