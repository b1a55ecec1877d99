"""The generated references cover what the program accepts: every table and key of the readers' schema is
in the file reference, every command and option of the parser in the CLI reference."""

import argparse
import sys

from _blocks import ROOT

sys.path.insert(0, str(ROOT / "docs" / "_ext"))
import hydrosleigh_cli  # noqa: E402
import hydrosleigh_files  # noqa: E402

from hydrosleigh.cli import COMMANDS, build_parser  # noqa: E402
from hydrosleigh.io import schema  # noqa: E402


def test_file_reference_lists_every_table_and_key_of_the_schema():
    text = "\n".join(hydrosleigh_files.files_reference())
    for _, tables in schema.iter_tables():
        for table in tables:
            assert table.name.split(" ")[0].strip("()") in text, table.name
            for key in table.keys:
                assert f"``{key.name}``" in text, (table.name, key.name)
    for kind in schema.SHAPE_KINDS:
        assert f'kind = "{kind}"' in text
    ellipse = hydrosleigh_files.table_lines(schema.scenario_table("fluid"), "~")
    assert "   * - ``density``" in ellipse and "     - ``1.0``" in ellipse


def test_cli_reference_lists_every_command_and_option():
    text = "\n".join(hydrosleigh_cli.cli_reference())
    parser = build_parser()
    for command in COMMANDS:
        assert f"hydrosleigh {command}\n" in text, command
    (subparsers,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    for name, sub in subparsers.choices.items():
        for action in sub._actions:
            for option in action.option_strings:
                if option not in ("-h", "--help"):
                    assert f"``{option}``" in text, (name, option)
