"""Sweeps that share an output, damaged parts folders, bad outputs and schedulers, and killed sweeps
(issue 10 items 2, 6 and 7): never a mixed table, nothing left behind, no worker outliving its sweep."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import hydrosleigh as hs
from hydrosleigh import sweep as sw
from hydrosleigh.cli import main
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.sweep.store import ChunkStore, OutputLock

from hydro_testing import TENSOR_SCENARIO

BASE = TENSOR_SCENARIO + """[time]
start = -20.0
stop = 60.0
samples = {samples}
"""

SWEEP = """
base = "base.toml"

[sweep]
chunk_size = {chunk}

[sweep.parameters]
"{name}" = {{ min = {low}, max = {high}, num = {num} }}
"""


def _files(tmp_path, samples=101, chunk=3, num=10, name="initial.omega", low=-1.0, high=1.0, file="grid.toml"):
    (tmp_path / "base.toml").write_text(BASE.format(samples=samples))
    path = tmp_path / file
    path.write_text(SWEEP.format(chunk=chunk, name=name, low=low, high=high, num=num))
    return path


def _table(path) -> list[list[str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


class _Stop(Exception):
    pass


def _stop_after(count):
    written = []

    def hook(index):
        written.append(index)
        if len(written) == count:
            raise _Stop

    return hook


def _cut_short(sweep, out, chunks=2):
    with pytest.raises(_Stop):
        sw.run_sweep(sweep, out, workers=1, progress=False, on_chunk=_stop_after(chunks))


# -- item 2: one sweep per output; a parts folder is ours only with a valid manifest; chunks are checked ----
def test_a_parts_folder_without_a_manifest_is_foreign(tmp_path):
    sweep = sw.load_sweep(_files(tmp_path))
    out = tmp_path / "out.csv"
    _cut_short(sweep, out)
    (out.with_name("out.csv.parts") / "manifest.json").unlink()  # what a sweep killed at the wrong time left
    before = sorted(p.name for p in out.with_name("out.csv.parts").iterdir())
    with pytest.raises(HydrosleighError, match="without a sweep manifest"):
        sw.run_sweep(sweep, out, workers=1, progress=False)
    assert sorted(p.name for p in out.with_name("out.csv.parts").iterdir()) == before and not out.exists()


def test_a_running_sweep_locks_its_output(tmp_path):
    sweep = sw.load_sweep(_files(tmp_path))
    out = tmp_path / "out.csv"
    with OutputLock(out), pytest.raises(HydrosleighError, match="another sweep is writing"):
        sw.run_sweep(sweep, out, workers=1, progress=False)
    assert not out.with_name("out.csv.parts").exists()
    sw.run_sweep(sweep, out, workers=1, progress=False)  # released: the sweep runs
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base.toml", "grid.toml", "out.csv"]


@pytest.mark.parametrize("damage, words", [
    (lambda text: "", "not a chunk"),
    (lambda text: text.rsplit("\n", 2)[0] + "\n", "expected the 3 cases 3..5"),
    (lambda text: text.replace("\n4,", "\n7,"), "expected the 3 cases 3..5"),
])
def test_a_damaged_chunk_is_refused_naming_it(tmp_path, damage, words):
    sweep = sw.load_sweep(_files(tmp_path))
    out = tmp_path / "out.csv"
    _cut_short(sweep, out)
    chunk = out.with_name("out.csv.parts") / "chunk-0000001.csv"
    chunk.write_text(damage(chunk.read_text()))
    with pytest.raises(HydrosleighError, match=words) as info:
        sw.run_sweep(sweep, out, workers=1, progress=False)
    assert "chunk-0000001.csv" in str(info.value) and not out.exists()


_RACER = """
import sys, time
from pathlib import Path
from hydrosleigh.cli import main
import hydrosleigh.sweep
go = Path(sys.argv[1])
Path(sys.argv[2]).touch()
while not go.exists():
    time.sleep(0.0005)
sys.exit(main(sys.argv[3:]))
"""


@pytest.mark.slow
def test_two_sweeps_on_one_output_never_mix(tmp_path):
    """Two different sweeps started at the same instant with the same --out, a few times over: each exits
    0 or 2 (never 1), and the table holds the rows of one sweep only, complete and in order."""
    first = _files(tmp_path, chunk=1, num=12, file="first.toml")
    second = _files(tmp_path, chunk=1, num=12, name="initial.v1", low=-2.0, high=-0.5, file="second.toml")
    tables = []
    for path in (first, second):
        sw.run_sweep(sw.load_sweep(path), tmp_path / f"{path.stem}-alone.csv", workers=1, progress=False)
        tables.append(_table(tmp_path / f"{path.stem}-alone.csv"))
    env = {**os.environ, "PYTHONPATH": str(Path(hs.__file__).parents[1])}
    for round_ in range(2):
        out, go = tmp_path / f"shared{round_}.csv", tmp_path / f"go{round_}"
        ready = [tmp_path / f"ready{round_}-{k}" for k in range(2)]
        runs = [subprocess.Popen([sys.executable, "-c", _RACER, str(go), str(flag), "sweep", str(path), "--out",
                                  str(out), "--workers", "1", "--no-progress"], env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
                for path, flag in zip((first, second), ready, strict=True)]
        deadline = time.monotonic() + 120
        while not all(flag.exists() for flag in ready) and time.monotonic() < deadline:
            time.sleep(0.01)  # both wait at the start line
        go.touch()
        results = [run.communicate(timeout=300) + (run.returncode,) for run in runs]
        codes = [code for _, _, code in results]
        assert set(codes) <= {0, 2} and 0 in codes, results
        for _, err, code in results:
            if code == 2:
                assert err.count("\n") == 1 and str(out) in err, err
        table = _table(out)
        assert table in tables, f"round {round_}: a table of neither sweep"
        other = tables[1] if table == tables[0] else tables[0]
        assert not {tuple(row) for row in table[1:]} & {tuple(row) for row in other[1:]}
        left = sorted(p.name for p in tmp_path.iterdir() if f"shared{round_}" in p.name)
        assert left == [out.name], left


# -- item 6: output-path problems are bad input, found before any work, naming the target --------------
def test_out_onto_a_folder_is_refused_before_computing(tmp_path, capsys):
    path = _files(tmp_path)
    (tmp_path / "table.csv").mkdir()
    assert main(["sweep", str(path), "--out", str(tmp_path / "table.csv"), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert "table.csv" in err and "directory" in err and err.count("\n") == 1
    assert not (tmp_path / "table.csv.parts").exists()


def test_a_corrupt_manifest_exits_2(tmp_path, capsys):
    path = _files(tmp_path)
    out = tmp_path / "out.csv"
    _cut_short(sw.load_sweep(path), out)
    (out.with_name("out.csv.parts") / "manifest.json").write_text('{"fingerprint": ')
    assert main(["sweep", str(path), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert "manifest.json" in err and "corrupt manifest" in err and err.count("\n") == 1


def test_an_unreachable_scheduler_leaves_no_parts_folder(tmp_path):
    pytest.importorskip("dask.distributed", reason="dask[distributed] is not installed")
    sweep = sw.load_sweep(_files(tmp_path))
    with pytest.raises(HydrosleighError, match="cannot connect"):
        sw.run_sweep(sweep, tmp_path / "out.csv", scheduler="tcp://127.0.0.1:1", progress=False,
                     connect_timeout=1.0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base.toml", "grid.toml"]


def test_a_malformed_scheduler_is_one_line_and_leaves_nothing(tmp_path):
    pytest.importorskip("dask.distributed", reason="dask[distributed] is not installed")
    path = _files(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(Path(hs.__file__).parents[1])}
    result = subprocess.run([sys.executable, "-m", "hydrosleigh", "sweep", str(path), "--out",
                             str(tmp_path / "out.csv"), "--scheduler", "tcp://127.0.0.1:notaport"],
                            env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and "--scheduler" in result.stderr, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["base.toml", "grid.toml"]


# -- item 7: no worker outlives its sweep; SIGTERM is handled like Ctrl-C --------------------------------
def _descendants(pid: int) -> set[int]:
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry.name))
    found, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.add(child)
            todo.append(child)
    return found


def _running(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _start_long_sweep(tmp_path):
    path = _files(tmp_path, samples=4001, chunk=4, num=400)
    env = {**os.environ, "PYTHONPATH": str(Path(hs.__file__).parents[1])}
    process = subprocess.Popen([sys.executable, "-m", "hydrosleigh", "sweep", str(path), "--out",
                                str(tmp_path / "out.csv"), "--workers", "2", "--no-progress"], env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not list((tmp_path / "out.csv.parts").glob("chunk-*.csv")):
        time.sleep(0.05)
    workers = _descendants(process.pid)
    assert len(workers) >= 2 and process.poll() is None, "the sweep finished before it could be killed"
    return process, workers


def _gone_within(pids, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if not any(_running(pid) for pid in pids):
            return True
        time.sleep(0.05)
    return False


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGTERM])
def test_killing_the_main_process_ends_the_workers(tmp_path, signum):
    process, workers = _start_long_sweep(tmp_path)
    process.send_signal(signum)
    _, err = process.communicate(timeout=60)
    assert _gone_within(workers, 5.0), [pid for pid in workers if _running(pid)]
    if signum == signal.SIGTERM:  # handled like Ctrl-C: one line, the conventional 128 + 15
        assert process.returncode == 128 + signal.SIGTERM and err.count("\n") == 1 and "terminated" in err, err
    store = ChunkStore(tmp_path / "out.csv", sw.load_sweep(tmp_path / "grid.toml"))
    assert store.done()  # the chunks written before the kill are kept, valid, for a resume
