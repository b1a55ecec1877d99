"""A small mutation check: plant single-line bugs one at a time and report the ones no test catches.

Usage (from the repository root, with the test dependencies installed)::

    python tools/mutate.py                 # every mutation in tools/mutations.toml
    python tools/mutate.py --only kernels  # mutations whose name starts with "kernels"
    python tools/mutate.py --list

Each mutation names a file under ``src/``, an exact text that must occur in it exactly once, its
replacement, and the tests to run. The source tree is copied to a temporary folder, the mutation applied
there, and pytest run on the copy (``PYTHONPATH`` points at it), so the working tree is never touched.
A mutation whose text is not found exactly once is an error (the list has drifted from the code), not a
pass. Exit status: 0 when every mutant is killed, 1 when some survive, 2 for a broken list.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIST = Path(__file__).with_name("mutations.toml")


def load(path: Path = LIST) -> list[dict]:
    with open(path, "rb") as stream:
        mutations = tomllib.load(stream)["mutation"]
    for m in mutations:
        missing = {"name", "file", "find", "replace", "tests"} - set(m)
        if missing:
            raise SystemExit(f"{path}: mutation {m.get('name', '?')} lacks {sorted(missing)}")
    return mutations


def check(mutation: dict, root: Path = ROOT) -> str | None:
    """``None`` when the mutation applies (its text occurs exactly once), else what is wrong."""
    path = root / "src" / mutation["file"]
    if not path.is_file():
        return f"{mutation['name']}: src/{mutation['file']} does not exist"
    source = path.read_text(encoding="utf-8")
    count = source.count(mutation["find"])
    if count != 1:
        return f"{mutation['name']}: {mutation['find']!r} occurs {count} times in src/{mutation['file']}"
    return None


def run_one(mutation: dict, workdir: Path, python: str) -> tuple[bool, float]:
    """Apply ``mutation`` in the copy at ``workdir``, run its tests, restore; True when it survived."""
    target = workdir / "src" / mutation["file"]
    original = target.read_text(encoding="utf-8")
    target.write_text(original.replace(mutation["find"], mutation["replace"], 1), encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(workdir / "src"), "NUMBA_CACHE_DIR": str(workdir / ".numba")}
    start = time.perf_counter()
    try:
        result = subprocess.run([python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *mutation["tests"]],
                                cwd=workdir, env=env, capture_output=True, text=True, timeout=900)
        survived = result.returncode == 0
    finally:
        target.write_text(original, encoding="utf-8")
    return survived, time.perf_counter() - start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default="", help="run the mutations whose name starts with this")
    parser.add_argument("--list", action="store_true", help="list the mutations and exit")
    args = parser.parse_args(argv)
    mutations = [m for m in load() if m["name"].startswith(args.only)]
    problems = [p for p in (check(m) for m in mutations) if p]
    if problems:
        print("the mutation list has drifted from the code:", *problems, sep="\n  ")
        return 2
    if args.list:
        for m in mutations:
            print(f"{m['name']}: src/{m['file']}: {m['find']!r} -> {m['replace']!r}")
        return 0
    survivors = []
    with tempfile.TemporaryDirectory(prefix="hs-mutate-") as tmp:
        workdir = Path(tmp)
        shutil.copytree(ROOT / "src", workdir / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        shutil.copytree(ROOT / "tests", workdir / "tests", ignore=shutil.ignore_patterns("__pycache__"))
        shutil.copy(ROOT / "pyproject.toml", workdir / "pyproject.toml")
        for m in mutations:
            survived, seconds = run_one(m, workdir, sys.executable)
            print(f"{'SURVIVED' if survived else 'killed  '} {m['name']} ({seconds:.0f} s)", flush=True)
            if survived:
                survivors.append(m)
    print(f"\n{len(mutations) - len(survivors)} of {len(mutations)} mutants killed")
    for m in survivors:
        print(f"  survivor: {m['name']}: src/{m['file']}: {m['find']!r} -> {m['replace']!r} ({m.get('why', '')})")
    return 1 if survivors else 0


if __name__ == "__main__":
    raise SystemExit(main())
