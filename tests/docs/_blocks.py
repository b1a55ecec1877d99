"""Code blocks of Markdown and reStructuredText files, for the tests that run them."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

_FENCE = re.compile(r"^```(\w+)[^\n]*\n(.*?)^```\s*$", re.S | re.M)
_RST = re.compile(r"^\.\. code-block:: (\w+)[^\n]*\n((?:[ \t]*\n|[ \t]+[^\n]*\n)+)", re.M)


@dataclass(frozen=True)
class Block:
    path: Path
    line: int
    language: str
    code: str

    def where(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def _dedent_rst(body: str) -> str:
    """The directive's content: its indented lines without the leading ``:option:`` lines."""
    lines = body.splitlines()
    while lines and lines[0].strip().startswith(":"):
        lines.pop(0)
    indent = min(len(line) - len(line.lstrip()) for line in lines if line.strip())
    return "\n".join(line[indent:] for line in lines).strip("\n") + "\n"


def code_blocks(path: Path, language: str | None = None) -> list[Block]:
    """The fenced (Markdown) or ``code-block`` (reST) blocks of ``path`` in order, optionally of one language."""
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".rst":
        found = [(m.start(), m.group(1), _dedent_rst(m.group(2))) for m in _RST.finditer(text)]
    else:
        found = [(m.start(), m.group(1), m.group(2)) for m in _FENCE.finditer(text)]
    return [Block(path, text.count("\n", 0, start) + 1, lang, code) for start, lang, code in found
            if language is None or lang == language]


def run_blocks(blocks: list[Block], namespace: dict | None = None) -> dict:
    """Execute ``blocks`` in order in one namespace; a failure names the file and line of its block."""
    namespace = {"__name__": "__docs__"} if namespace is None else namespace
    for block in blocks:
        try:
            exec(compile(block.code, block.where(), "exec"), namespace)  # noqa: S102 - the docs' own code
        except Exception as exc:
            raise AssertionError(f"the code block at {block.where()} failed: {type(exc).__name__}: {exc}") from exc
    return namespace
