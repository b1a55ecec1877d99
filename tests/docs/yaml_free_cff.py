"""Top-level scalar keys of a CITATION.cff file without a YAML library (the tests need only those)."""

from pathlib import Path


def load(path: Path) -> dict:
    data = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        if line and not line[0].isspace() and not line.startswith("#") and ":" in line:
            key, _, value = line.partition(":")
            data[key.strip()] = value.strip().strip('"')
    return data
