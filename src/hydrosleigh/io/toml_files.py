"""Reading TOML files: a missing, unreadable or malformed file is a :class:`ScenarioError` naming it."""

from __future__ import annotations

import tomllib
from pathlib import Path

from ..errors import ScenarioError

__all__ = ["read_toml_file", "parse_toml"]


def read_toml_file(path: str | Path, what: str = "a TOML file") -> dict:
    """Parse a TOML file; a missing, unreadable or malformed file is a :class:`ScenarioError` naming it."""
    source = str(path)
    path = Path(path)
    if path.is_dir():
        raise ScenarioError(f"is a directory, expected {what}", source=source)
    if not path.exists():
        raise ScenarioError("no such file", source=source)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"cannot be read: {exc}", source=source) from exc
    return parse_toml(text, source)


def parse_toml(text: str, source: str) -> dict:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"malformed TOML: {exc}", source=source) from exc

