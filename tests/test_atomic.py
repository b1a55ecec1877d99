"""Atomic output: the old file or the new one, never a part; usual permissions; nothing left behind."""

import os
import stat

import pytest

from hydrosleigh._atomic import atomic_path, atomic_write_text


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
