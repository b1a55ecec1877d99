"""Issue 9's rows for two revisions side by side: the same rows, the same machine, alternating processes.

Run: ``PYTHONPATH=src python benchmarks/compare_revisions.py [--before REV] [--rounds N] [--only single batch
asymptotics eps added]`` from a git checkout. ``REV`` (default :data:`BEFORE`, the last commit before the restructuring
of issue 9) is exported with ``git archive`` into a temporary folder; each round runs ``_revision_rows.py``
once against that tree and once against this one, in fresh processes, alternating, so that both see the same
load. Each row's time is the median over the rounds; the ratio column is before / now (above 1: faster now),
and the exact-trajectory rows also give their ratio to the DOP853 baseline measured in the same process.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
BEFORE = "87f4137"  # the end of round 1: before the kernel layer of issue 9
BASELINE = "DOP853, 1001 samples (baseline)"


def export(revision: str, folder: Path) -> Path:
    """The source tree of ``revision`` unpacked under ``folder``."""
    archive = folder / "tree.tar"
    with archive.open("wb") as handle:
        subprocess.run(["git", "-C", str(ROOT), "archive", revision, "src"], stdout=handle, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(folder, filter="data")
    return folder / "src"


def measure(source: Path, only: list[str]) -> dict:
    environment = dict(os.environ, PYTHONPATH=str(source))
    done = subprocess.run([sys.executable, str(HERE / "_revision_rows.py"), *only], env=environment, cwd=HERE,
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def table(before: list[dict], now: list[dict], revision: str) -> str:
    lines = [f"| row | {revision} | now | before / now |", "|---|---|---|---|"]
    for name in before[0]:
        old = statistics.median(r[name] for r in before)
        new = statistics.median(r[name] for r in now)
        cell = lambda s: f"{s * 1e6:.0f} us" if s < 0.1 else f"{s * 1e3:.0f} ms"  # noqa: E731
        note = ""
        if name != BASELINE and BASELINE in before[0] and "1001" in name:
            then, later = (statistics.median(r[BASELINE] / r[name] for r in rows) for rows in (before, now))
            note = f" (vs DOP853: {then:.0f}x then, {later:.0f}x now)"
        lines.append(f"| {name} | {cell(old)} | {cell(new)} | {old / new:.2f}x{note} |")
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", default=BEFORE)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--only", nargs="*", default=["single", "batch", "asymptotics", "eps", "added"])
    arguments = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        old_source = export(arguments.before, Path(folder))
        before, now = [], []
        for _ in range(arguments.rounds):
            before.append(measure(old_source, arguments.only))
            now.append(measure(ROOT / "src", arguments.only))
    print(table(before, now, arguments.before))
    return 0


if __name__ == "__main__":
    sys.exit(main())
