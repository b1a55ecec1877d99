"""``hydrosleigh sweep``: the table, the summary line, and bad input (exit 2, one line on stderr)."""

from __future__ import annotations

import csv

import pytest

from hydrosleigh.cli import main

from hydro_testing import TENSOR_SCENARIO

SWEEP = TENSOR_SCENARIO + """[time]
start = -10.0
stop = 30.0
samples = 101

[sweep]
mode = "random"
samples = 12
seed = 7
chunk_size = 5

[sweep.parameters]
"inertia.Z" = { min = -3.0, max = 3.0 }
"initial.omega" = { values = [0.3, -0.5] }
"""


def test_sweep_writes_the_table(tmp_path, capsys):
    path = tmp_path / "random.toml"
    path.write_text(SWEEP)
    assert main(["sweep", str(path), "--workers", "1"]) == 0
    out = capsys.readouterr().out
    assert "12 cases in 3 chunks" in out
    with open(tmp_path / "random.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 12 and all(r["error"] == "" for r in rows)
    assert {r["initial.omega"] for r in rows} <= {"0.3", "-0.5"}


@pytest.mark.parametrize(
    "argv_tail, text, words",
    [
        ([], SWEEP.replace('mode = "random"', 'mode = "spiral"'), "sweep.mode"),
        ([], SWEEP.replace("samples = 12", "samples = -1"), "sweep.samples"),
        ([], SWEEP.replace('"inertia.Z"', '"inertia.Q"'), "inertia.Q"),
        (["--out", "table.xlsx"], SWEEP, ".csv or .parquet"),
        (["--workers", "0"], SWEEP, "--workers"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, argv_tail, text, words):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    assert _exit_code(["sweep", str(path), *argv_tail]) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1


def test_missing_file(tmp_path, capsys):
    assert main(["sweep", str(tmp_path / "none.toml")]) == 2
    assert "no such file" in capsys.readouterr().err


def _exit_code(argv) -> int:
    try:
        return main(argv)
    except SystemExit as exc:  # argparse errors
        return exc.code
