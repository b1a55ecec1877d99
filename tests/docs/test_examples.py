"""Every file in examples/ runs through the command it is written for, and `hydrosleigh init` writes
templates that run and never replaces a file."""

import importlib.util
import tomllib

import pytest
from _blocks import ROOT

from hydrosleigh.cli import main
from hydrosleigh.cli.init import KINDS

EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))


def command_for(path, data) -> list[str]:
    """The command a file is written for: sweep files have [sweep]; shape files only [shape] (and [fluid])."""
    if "sweep" in data:
        return ["sweep", str(path), "--workers", "1", "--no-progress"]
    if set(data) <= {"shape", "fluid"}:
        method = ["--method", "capytaine"] if data["shape"].get("kind") == "mesh" else []
        return ["added-inertia", str(path), *method]
    return ["simulate", str(path)]


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(path, tmp_path, capsys):
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    assert path.read_text(encoding="utf-8").lstrip().startswith("#"), "examples open with a comment"
    command = command_for(path, data)
    if "capytaine" in command and importlib.util.find_spec("capytaine") is None:
        pytest.skip("the mesh example needs the [bem3d] extra (Capytaine)")
    out = ["--out", str(tmp_path / ("rows.csv" if command[0] == "sweep" else "run"))]
    assert main(command + (out if command[0] != "added-inertia" else [])) == 0, capsys.readouterr().err


def test_every_kind_of_file_has_an_example():
    kinds = {command_for(p, tomllib.loads(p.read_text(encoding="utf-8")))[0] for p in EXAMPLES}
    assert kinds == {"simulate", "added-inertia", "sweep"}
    texts = [p.read_text(encoding="utf-8") for p in EXAMPLES]
    for table in ("[inertia]", "[system]", "[shape]", "[sweep.parameters]", "base = "):
        assert any(table in text for text in texts), table


@pytest.mark.parametrize("kind", list(KINDS))
def test_init_writes_a_template_that_runs(kind, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["init", kind]) == 0
    target = tmp_path / KINDS[kind][0]
    text = target.read_text(encoding="utf-8")
    assert text.startswith("#") and tomllib.loads(text)
    command = ["sweep", str(target), "--workers", "1", "--no-progress", "--out", "rows.csv"] if kind == "sweep" \
        else ["simulate", str(target), "--out", "run"]
    assert main(command) == 0, capsys.readouterr().err


def test_init_refuses_to_overwrite(tmp_path, capsys):
    target = tmp_path / "mine.toml"
    target.write_text("keep me")
    assert main(["init", "system", "-o", str(target)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "already exists" in err and str(target) in err
    assert target.read_text() == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine.toml"]  # no temporary left


def test_init_default_kind_and_stdout(tmp_path, capsys):
    assert main(["init", "-o", "-"]) == 0
    assert capsys.readouterr().out == (ROOT / "src/hydrosleigh/data/templates/sleigh.toml").read_text()
    assert main(["init", "boat"]) == 2
    assert "kind must be one of sleigh, inertia, system, sweep" in capsys.readouterr().err
