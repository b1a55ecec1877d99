"""Start-up: package import, the CLI's asymptotics, numba's first call (issue 14 item 4).

Run: ``PYTHONPATH=src python benchmarks/bench_startup.py``. Every figure is the median of fresh Python
processes (the time of the statement inside the process, so that the interpreter's own start is left out):

* ``import hydrosleigh`` against ``import numpy`` (target: at most 2.5 times);
* ``hydrosleigh asymptotics --json`` on the built-in example, against ``import numpy``;
* the first compiled call (``batch.asymptotics`` and ``batch.trajectories`` with ``engine="numba"``) with the
  compile cache warm (after ``hydrosleigh warm-cache``) and cold (an empty ``NUMBA_CACHE_DIR``);
* the ``engine="auto"`` thresholds (``AUTO_NUMBA_WORK`` of each kind): a NumPy call of that much work
  against importing numba and making the same call compiled, in a fresh process: asymptotic records, the
  samples of 201-sample batch trajectories, the samples of one trajectory.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from _common import row

ROUNDS = 7
SOURCE = str(Path(__file__).resolve().parent.parent / "src")
TIMED = "import time; _t = time.perf_counter(); {statement}; print(time.perf_counter() - _t)"
FIRST_CALL = ("import numpy as np; from hydrosleigh import batch; "
              "m = np.array([[[2.0, -0.3, 0.4], [-0.3, 3.0, 0.5], [0.4, 0.5, 4.0]]]); "
              "batch.asymptotics(m, [0.3], [-1.0], engine='numba'); "
              "batch.trajectories(m, [0.3], [-1.0], np.linspace(-1.0, 1.0, 11), engine='numba')")
AUTO_SETUP = ("import numpy as np; from hydrosleigh import PlanarSleigh, batch; "
              "from hydrosleigh.sleigh.engine import AUTO_NUMBA_WORK as W; "
              "m = np.array([[2.0, -0.3, 0.4], [-0.3, 3.0, 0.5], [0.4, 0.5, 4.0]])")
AUTO = {
    "asymptotics": (AUTO_SETUP + "; batch.asymptotics(np.tile(m, (W['asymptotics'], 1, 1)), engine='{engine}')",
                    "AUTO_NUMBA_WORK['asymptotics'] records", "tensor checks, normalisation and the asymptotic fields"),
    "trajectories": (AUTO_SETUP + "; n = W['trajectories'] // 201; batch.trajectories(np.tile(m, (n, 1, 1)), "
                     "np.full(n, 0.3), np.full(n, -1.0), np.linspace(-20.0, 20.0, 201), engine='{engine}')",
                     "AUTO_NUMBA_WORK['trajectories'] samples (201 per case)", "batch.trajectories"),
    "trajectory": (AUTO_SETUP + "; PlanarSleigh(m).trajectory(0.3, -1.0, np.linspace(-30.0, 30.0, "
                   "W['trajectory']), engine='{engine}')", "AUTO_NUMBA_WORK['trajectory'] samples",
                   "one PlanarSleigh.trajectory"),
}


def fresh(statement: str, rounds: int = ROUNDS, env=None) -> float:
    """Median seconds of ``statement`` in fresh processes."""
    environment = {**os.environ, "PYTHONPATH": SOURCE, **(env or {})}
    times = []
    for _ in range(rounds):
        done = subprocess.run([sys.executable, "-c", TIMED.format(statement=statement)], capture_output=True,
                              text=True, env=environment, check=True)
        times.append(float(done.stdout.split()[-1]))
    return statistics.median(times)


def run() -> list[dict]:
    numpy_s = fresh("import numpy")
    package_s = fresh("import hydrosleigh")
    cli_s = fresh("from hydrosleigh.cli import main; main(['asymptotics', '--json'])")
    rows = [
        row("start-up (fresh processes, medians)", "import hydrosleigh", package_s, "import numpy", numpy_s,
            "<= 2.5x import numpy", note=f"{package_s / numpy_s:.2f}x import numpy"),
        row("start-up (fresh processes, medians)", "hydrosleigh asymptotics --json (built-in example)", cli_s,
            "import numpy", numpy_s, "numba not loaded", note=f"{cli_s / numpy_s:.2f}x import numpy"),
    ]
    try:
        import numba  # noqa: F401
    except ImportError:
        return rows
    fresh("from hydrosleigh.cli.warm_cache import warm_cache; warm_cache()", rounds=1)
    warm_s = fresh(FIRST_CALL, rounds=3)
    with tempfile.TemporaryDirectory() as empty:
        cold_s = fresh(FIRST_CALL, rounds=1, env={"NUMBA_CACHE_DIR": empty})
    rows.append(row("first compiled call in a fresh process", "cache warm (hydrosleigh warm-cache)", warm_s,
                    "cache cold (compiling)", cold_s, "not ~2 s", note="asymptotics and trajectories, numba import "
                    "included"))
    for statement, work, note in AUTO.values():
        numpy_auto = fresh(statement.format(engine="numpy"), rounds=3)
        numba_auto = fresh(statement.format(engine="numba"), rounds=3)
        rows.append(row(f"engine='auto' threshold: {work}, fresh process", "numba (import, cache load, call)",
                        numba_auto, "NumPy", numpy_auto, "numba pays for itself from here", note=note))
    return rows


if __name__ == "__main__":
    from run_all import print_table

    print_table(run())
    sys.exit(0)
