"""Output-path problems are bad input (exit 2, one line naming the target, never a temporary file), found
before the work; ``simulate`` writes all its files or none (issue 10 item 6)."""

from __future__ import annotations

import os

import pytest

from hydrosleigh.cli import main
from hydrosleigh.io.atomic import atomic_write_text

NAME_MAX = os.pathconf(".", "PC_NAME_MAX")


def _error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error" not in err and ".hs-" not in err, err
    return err


def test_simulate_out_onto_a_file(tmp_path, capsys):
    target = tmp_path / "results"
    target.write_text("not a folder")
    assert main(["simulate", "--out", str(target), "--no-plot"]) == 2
    assert str(target) in _error(capsys)
    assert target.read_text() == "not a folder"


def test_simulate_out_under_a_file(tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    target = tmp_path / "file" / "out"
    assert main(["simulate", "--out", str(target), "--no-plot"]) == 2
    err = _error(capsys)
    assert str(target) in err and "is a file" in err


def test_a_long_legal_name_is_written(tmp_path, capsys):
    """A short temporary name: a target whose name is as long as the file system allows still works."""
    target = tmp_path / ("r" * (NAME_MAX - len(".html")) + ".html")
    assert main(["report", "-o", str(target)]) == 0
    assert target.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert [p.name for p in tmp_path.iterdir()] == [target.name]
    atomic_write_text(tmp_path / ("t" * NAME_MAX), "ok")
    assert (tmp_path / ("t" * NAME_MAX)).read_text() == "ok"


def test_a_name_too_long_is_refused_before_the_work(tmp_path, capsys):
    target = tmp_path / ("r" * NAME_MAX + ".html")
    assert main(["report", "-o", str(target)]) == 2
    err = _error(capsys)
    assert "too long" in err and target.name[:50] in err
    assert list(tmp_path.iterdir()) == []


def test_simulate_writes_all_its_files_or_none(tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    for name in ("trajectory.csv", "summary.json", "trajectory.png"):
        (out / name).write_text("old")
    real_fsync, calls = os.fsync, []

    def fsync_fails_the_second_time(fd):
        calls.append(fd)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync_fails_the_second_time)
    assert main(["simulate", "--out", str(out)]) == 2
    err = _error(capsys)
    assert "No space left on device" in err and str(out) in err
    assert sorted(p.name for p in out.iterdir()) == ["summary.json", "trajectory.csv", "trajectory.png"]
    assert all((out / name).read_text() == "old" for name in ("trajectory.csv", "summary.json", "trajectory.png"))


@pytest.mark.parametrize("command", [["report", "-o"], ["animate", "--frames", "2", "-o"]])
def test_output_onto_a_folder_is_refused_before_the_work(tmp_path, capsys, command):
    assert main([*command, str(tmp_path)]) == 2
    assert "is a directory" in _error(capsys)
