"""The one place where optional libraries are imported (lazily, with one message for all of them)."""

from __future__ import annotations

import importlib
from types import ModuleType

from .errors import OptionalDependencyError

__all__ = ["import_optional", "install_command"]


def install_command(extra: str) -> str:
    """The exact command that installs an extra of hydrosleigh."""
    return f'pip install "hydrosleigh[{extra}]"'


def import_optional(module: str, *, extra: str, purpose: str = "") -> ModuleType:
    """Import ``module`` or raise :class:`OptionalDependencyError` saying what is missing and how to install it."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        needed = f" for {purpose}" if purpose else ""
        raise OptionalDependencyError(
            f"{module.split('.')[0]} is needed{needed} but is not installed: {install_command(extra)}"
        ) from exc
