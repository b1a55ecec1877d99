"""The words of the command line: a help text for users, and the paper cited as typeset (no LaTeX labels)."""

from __future__ import annotations

import re

import pytest

from hydrosleigh.cli import main

LABEL = re.compile(r"E:[A-Z]|\((?:pars|rad|sol|recon|dels|phi's|lim_phi1)\)|P:Stability|eq\. (?:rad|pars|sol)\b")


def test_help_describes_the_tool(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    description = capsys.readouterr().out.split("\n\n")[1]
    assert "no mathematics" not in description and "argument parsing" not in description
    assert "Chaplygin sleigh" in description


def test_cli_output_cites_the_paper_as_typeset(tmp_path, capsys):
    assert main(["asymptotics"]) == 0
    assert main(["simulate", "--out", str(tmp_path / "out"), "--no-plot"]) == 0
    out = capsys.readouterr().out
    assert not LABEL.search(out), LABEL.search(out)
    assert "eq. (18) of [1]" in out and "Theorem 4.2" in out
    assert "[1] Yu. N. Fedorov and L. C. Garcia-Naranjo" in out and "arXiv:1004.4484" in out


def test_report_cites_the_paper_as_typeset(tmp_path):
    target = tmp_path / "r.html"
    assert main(["report", "-o", str(target)]) == 0
    page = target.read_text(encoding="utf-8")
    assert not LABEL.search(page), LABEL.search(page)
    assert "Proposition 4.1" in page and "eq. (25)" in page and "434013" in page
