"""Atomic output: the old file or the new one, never a part; usual permissions; nothing left behind."""

import os
import stat

import pytest

from hydrosleigh.io.atomic import atomic_path, atomic_write_text


def test_replaces_whole_file_with_usual_permissions(tmp_path):
    target = tmp_path / "sub" / "out.csv"
    atomic_write_text(target, "a,b\n1,2\n")
    assert target.read_text() == "a,b\n1,2\n"
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~mask
    atomic_write_text(target, "new\r\n")
    assert target.read_bytes() == b"new\r\n"  # no newline translation
    assert sorted(p.name for p in target.parent.iterdir()) == ["out.csv"]


def test_failure_leaves_the_old_file(tmp_path):
    target = tmp_path / "report.html"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_path(target) as temporary:
        temporary.write_text("half")
        raise RuntimeError("writer crashed")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


def test_the_file_is_replaced_not_rewritten_in_place(tmp_path):
    """A rename gives the target a new inode: another hard link to the old file keeps the old bytes.

    Writing the target in place would change both names at once, and a reader could see half a file.
    """
    target = tmp_path / "summary.json"
    target.write_text("old")
    witness = tmp_path / "witness"
    os.link(target, witness)
    atomic_write_text(target, "new")
    assert target.read_text() == "new"
    assert witness.read_text() == "old"
    assert target.stat().st_ino != witness.stat().st_ino


def test_a_failure_while_flushing_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "trajectory.csv"
    target.write_text("old")

    def broken_fsync(_fd):
        raise OSError("disk full")

    monkeypatch.setattr(os, "fsync", broken_fsync)
    with pytest.raises(OSError, match="disk full"):
        atomic_write_text(target, "new data that never lands")
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["trajectory.csv"]
