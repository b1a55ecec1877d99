"""Parameter sweeps: cases, results against single-case runs, resuming, Dask, bad sweep files."""

from __future__ import annotations

import csv
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh import sweep as sw
from hydrosleigh.errors import HydrosleighError, OptionalDependencyError, ScenarioError

SCENARIO = """
[fluid]
density = 1.0

[body]
mass = 3.0
inertia = 1.5
center_of_mass = [0.5, 0.3]

[shape]
kind = "ellipse"
semi_axes = [2.0, 1.0]
center = [0.0, 0.0]
blade_angle = 0.6

[initial]
omega = 0.3
v1 = -1.0

[time]
start = -20.0
stop = 60.0
samples = 201
"""

GRID = """
base = "base.toml"

[sweep]
mode = "grid"
chunk_size = 5

[sweep.parameters]
"shape.blade_angle" = { min = 0.0, max = 1.2, num = 4 }
"body.center_of_mass[0]" = { values = [0.0, 0.5] }
"initial.omega" = { min = -1.0, max = 1.0, num = 3 }
"""


@pytest.fixture
def files(tmp_path):
    (tmp_path / "base.toml").write_text(SCENARIO)
    (tmp_path / "grid.toml").write_text(GRID)
    return tmp_path


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def test_grid_cases_and_results_match_single_case(files):
    sweep = sw.load_sweep(files / "grid.toml")
    assert sweep.size == 24 and sweep.chunk_count == 5
    assert sweep.cases()[7] == pytest.approx((0.4, 0.0, 0.0)) and sweep.chunk(4) == (20, sweep.cases()[20:])
    summary = sw.run_sweep(sweep, files / "out.csv", workers=1, progress=False)
    assert summary.cases == 24 and not (files / "out.csv.parts").exists()
    rows = sw.read_table(files / "out.csv")
    assert [int(r["case"]) for r in rows] == list(range(24))
    assert list(rows[0])[:4] == ["case", "shape.blade_angle", "body.center_of_mass[0]", "initial.omega"]
    assert list(rows[0])[-1] == "error"
    for row in (rows[0], rows[13], rows[23]):
        geometry = hs.EllipticSleigh(semi_axes=(2.0, 1.0), mass=3.0, inertia=1.5,
                                     center_of_mass=(float(row["body.center_of_mass[0]"]), 0.3),
                                     blade_angle=float(row["shape.blade_angle"]), center=(0.0, 0.0), density=1.0)
        sleigh = hs.PlanarSleigh(geometry.total_inertia())
        omega = float(row["initial.omega"])
        single = sleigh.asymptotics(omega, -1.0).as_dict()
        for name in ("J", "Z", "alpha", "c1", "radius", "center_distance", "energy", "A", "time_shift"):
            want = single[name]
            got = float(row[name])
            assert (want is None and math.isnan(got)) or got == pytest.approx(want, rel=1e-12, abs=1e-12)
        assert row["regime"] == single["regime"] and row["error"] == ""
        traj = sleigh.trajectory(omega, -1.0, np.linspace(-20.0, 60.0, 201))
        largest = np.max(np.hypot(traj.x, traj.y))
        assert float(row["max_distance"]) == pytest.approx(largest, rel=1e-12)


def test_settle_time_is_when_the_path_stays_on_the_limit_circle(files):
    sweep = sw.load_sweep(files / "grid.toml")
    sw.run_sweep(sweep, files / "out.csv", workers=1, progress=False)
    row = sw.read_table(files / "out.csv")[17]  # centre of mass at a = 0.5: a true circle
    settle = float(row["settle_time"])
    assert np.isfinite(settle)
    t = np.linspace(-20.0, 60.0, 201)
    geometry = hs.EllipticSleigh(semi_axes=(2.0, 1.0), mass=3.0, inertia=1.5,
                                 center_of_mass=(float(row["body.center_of_mass[0]"]), 0.3),
                                 blade_angle=float(row["shape.blade_angle"]), density=1.0)
    traj = hs.PlanarSleigh(geometry.total_inertia()).trajectory(float(row["initial.omega"]), -1.0, t)
    r = float(row["radius"])
    deviation = np.abs(np.hypot(traj.x - float(row["limit_center_x"]), traj.y - float(row["limit_center_y"])) - r)
    assert np.all(deviation[t >= settle] <= 1e-3 * r)
    assert deviation[np.searchsorted(t, settle) - 1] > 1e-3 * r


def test_random_sample_is_reproducible(files):
    text = GRID.replace('mode = "grid"', 'mode = "random"\nsamples = 9\nseed = 4')
    text = text.replace(", num = 4", "").replace(", num = 3", "")
    (files / "random.toml").write_text(text)
    first, again = sw.load_sweep(files / "random.toml"), sw.load_sweep(files / "random.toml")
    assert first.cases() == again.cases() and len(first.cases()) == 9
    (files / "random2.toml").write_text(text.replace("seed = 4", "seed = 5"))
    assert sw.load_sweep(files / "random2.toml").cases() != first.cases()
    for values in first.cases():
        assert 0.0 <= values[0] <= 1.2 and values[1] in (0.0, 0.5) and -1.0 <= values[2] <= 1.0


class _Stop(Exception):
    pass


@pytest.mark.parametrize("workers", [1, 2])
def test_interrupted_sweep_resumes_without_lost_or_duplicated_rows(files, workers):
    sweep = sw.load_sweep(files / "grid.toml")
    sw.run_sweep(sweep, files / "whole.csv", workers=1, progress=False)
    written = []

    def stop_after_two(index):
        written.append(index)
        if len(written) == 2:
            raise _Stop

    with pytest.raises(_Stop):
        sw.run_sweep(sweep, files / "cut.csv", workers=workers, progress=False, on_chunk=stop_after_two)
    parts = sorted((files / "cut.csv.parts").glob("chunk-*.csv"))
    assert 2 <= len(parts) < 5 and not (files / "cut.csv").exists()
    summary = sw.run_sweep(sweep, files / "cut.csv", workers=workers, progress=False)
    assert summary.resumed_chunks == len(parts)
    assert _rows(files / "cut.csv") == _rows(files / "whole.csv")


@pytest.mark.slow
def test_killed_process_resumes(files):
    """A sweep process killed after a few chunks, then rerun: the same table as an uninterrupted run."""
    text = GRID.replace('"initial.omega" = { min = -1.0, max = 1.0, num = 3 }',
                        '"initial.omega" = { min = -1.0, max = 1.0, num = 60 }').replace("chunk_size = 5",
                                                                                       "chunk_size = 8")
    (files / "big.toml").write_text(text.replace("base.toml", "base_long.toml"))
    (files / "base_long.toml").write_text(SCENARIO.replace("samples = 201", "samples = 20001"))
    env = {**os.environ, "PYTHONPATH": str(Path(hs.__file__).parents[1])}
    command = [sys.executable, "-m", "hydrosleigh", "sweep", str(files / "big.toml"), "--out",
               str(files / "killed.csv"), "--workers", "1", "--no-progress"]
    process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    parts = files / "killed.csv.parts"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(list(parts.glob("chunk-*.csv"))) < 3:
        time.sleep(0.05)
    process.kill()
    process.wait()
    assert not (files / "killed.csv").exists(), "the sweep finished before it could be killed"
    assert subprocess.run(command, env=env, capture_output=True).returncode == 0
    sw.run_sweep(sw.load_sweep(files / "big.toml"), files / "whole.csv", workers=2, progress=False)
    assert _rows(files / "killed.csv") == _rows(files / "whole.csv")


def test_parts_of_another_sweep_are_refused(files):
    sweep = sw.load_sweep(files / "grid.toml")
    with pytest.raises(_Stop):
        sw.run_sweep(sweep, files / "out.csv", workers=1, progress=False,
                     on_chunk=lambda i: (_ for _ in ()).throw(_Stop()))
    (files / "grid.toml").write_text(GRID.replace("num = 4", "num = 5"))
    with pytest.raises(HydrosleighError, match="different sweep"):
        sw.run_sweep(sw.load_sweep(files / "grid.toml"), files / "out.csv", workers=1, progress=False)


def test_invalid_cases_become_error_rows(files):
    (files / "bad_case.toml").write_text(GRID.replace(
        '"shape.blade_angle" = { min = 0.0, max = 1.2, num = 4 }', '"body.mass" = { values = [3.0, -1.0] }'))
    sw.run_sweep(sw.load_sweep(files / "bad_case.toml"), files / "out.csv", workers=1, progress=False)
    rows = sw.read_table(files / "out.csv")
    assert all(r["error"] == "" for r in rows if r["body.mass"] == "3.0")
    bad = [r for r in rows if r["body.mass"] == "-1.0"]
    assert bad and all("body.mass" in r["error"] and math.isnan(float(r["radius"])) for r in bad)


def test_parquet_equals_csv(files):
    pq = pytest.importorskip("pyarrow.parquet", reason="pyarrow is not installed")
    sweep = sw.load_sweep(files / "grid.toml")
    sw.run_sweep(sweep, files / "out.csv", workers=1, progress=False)
    sw.run_sweep(sweep, files / "out.parquet", workers=1, progress=False)
    table = pq.read_table(files / "out.parquet").to_pylist()
    rows = sw.read_table(files / "out.csv")
    assert len(table) == len(rows)
    for a, b in zip(table, rows, strict=True):
        assert a["case"] == int(b["case"])
        for name in ("radius", "center_distance", "max_distance"):
            assert (math.isnan(a[name]) and b[name] == "nan") or a[name] == float(b[name])


def test_progress_without_tqdm(files, monkeypatch):
    monkeypatch.setitem(sys.modules, "tqdm", None)
    sw.run_sweep(sw.load_sweep(files / "grid.toml"), files / "out.csv", workers=1, progress=True)
    assert len(sw.read_table(files / "out.csv")) == 24


def test_scheduler_without_dask(files, monkeypatch):
    monkeypatch.setitem(sys.modules, "dask.distributed", None)
    with pytest.raises(OptionalDependencyError, match=r"pip install"):
        sw.run_sweep(sw.load_sweep(files / "grid.toml"), files / "out.csv", scheduler="tcp://127.0.0.1:1",
                     progress=False)


def test_dask_local_cluster(files):
    distributed = pytest.importorskip("dask.distributed", reason="dask[distributed] is not installed")
    sweep = sw.load_sweep(files / "grid.toml")
    sw.run_sweep(sweep, files / "local.csv", workers=1, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster:
        sw.run_sweep(sweep, files / "dask.csv", scheduler=cluster.scheduler_address, progress=False)
    assert _rows(files / "dask.csv") == _rows(files / "local.csv")


def _sweep_error(tmp_path, text):
    (tmp_path / "base.toml").write_text(SCENARIO)
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ScenarioError) as info:
        sw.load_sweep(path)
    return str(info.value)


PARAMS = '[sweep.parameters]\n"shape.blade_angle" = { min = 0.0, max = 1.0, num = 3 }\n'


@pytest.mark.parametrize(
    "text, field, words",
    [
        ('base = "base.toml"\n', "sweep", "missing table [sweep]"),
        ('base = "base.toml"\n[sweep]\nmode = "lattice"\n' + PARAMS, "sweep.mode", "grid"),
        ('base = "base.toml"\n[sweep]\nmode = "grid"\n', "sweep.parameters", "missing or empty"),
        ('base = "base.toml"\n[sweep]\nchunks = 3\n' + PARAMS, "sweep.chunks", "unknown key"),
        ('base = "base.toml"\n[sweep]\nchunk_size = 0\n' + PARAMS, "sweep.chunk_size", "between 1"),
        ('base = "base.toml"\n[sweep]\nmode = "random"\n' + PARAMS, "sweep.samples", "missing"),
        ('base = "base.toml"\n[sweep]\nsamples = 3\n' + PARAMS, "sweep.samples", "only for mode"),
        ('base = "base.toml"\n[sweep]\nsettle_tolerance = 2.0\n' + PARAMS, "sweep.settle_tolerance", "(0, 1)"),
        ('base = "missing.toml"\n[sweep]\n' + PARAMS, "base", "no such scenario file"),
        ('[sweep]\n' + PARAMS, "base", "missing"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"blade_angle" = { values = [1] }\n',
         "sweep.parameters.blade_angle", "table.key"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = [1, 2]\n',
         "sweep.parameters.shape.blade_angle", "inline table"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { min = 0.0, max = 1.0 }\n',
         "sweep.parameters.shape.blade_angle.num", "missing"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { min = 1, max = 0, num = 2 }\n',
         "sweep.parameters.shape.blade_angle.max", "at least min"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { values = [] }\n',
         "sweep.parameters.shape.blade_angle.values", "non-empty"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { values = [1], min = 0 }\n',
         "sweep.parameters.shape.blade_angle.min", "not both"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { step = 1 }\n',
         "sweep.parameters.shape.blade_angle.step", "unknown key"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n'
         '"fluid.density" = { min = 0, max = 1, num = 2, log = true }\n',
         "sweep.parameters.fluid.density.min", "positive"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.colour" = { values = [1] }\n',
         "shape.colour", "unknown key"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle[1]" = { values = [1] }\n',
         "sweep.parameters.shape.blade_angle[1]", "array"),
        ('base = "base.toml"\n[sweep]\n[sweep.parameters]\n"shape.blade_angle" = { values = ["wide"] }\n',
         "shape.blade_angle", "number"),
        ('base = "base.toml"\n[sweep\n', "", "malformed TOML"),
    ],
)
def test_bad_sweep_files_name_the_field(tmp_path, text, field, words):
    message = _sweep_error(tmp_path, text)
    assert str(tmp_path / "bad.toml") in message or "case 0" in message
    assert field in message and words in message


def test_bad_output_name(files):
    with pytest.raises(HydrosleighError, match=r"\.csv or \.parquet"):
        sw.run_sweep(sw.load_sweep(files / "grid.toml"), files / "out.txt", workers=1, progress=False)


def test_parquet_without_pyarrow(files, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    with pytest.raises(OptionalDependencyError, match="pyarrow"):
        sw.run_sweep(sw.load_sweep(files / "grid.toml"), files / "out.parquet", workers=1, progress=False)
