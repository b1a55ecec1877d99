"""A tqdm progress bar when tqdm is installed, or none."""

from __future__ import annotations

from .._optional import import_optional
from ..errors import OptionalDependencyError

__all__ = ["progress_bar"]


class _NoBar:
    def update(self, _n):
        pass

    def close(self):
        pass


def progress_bar(enabled: bool, total: int, initial: int):
    if not enabled:
        return _NoBar()
    try:
        tqdm = import_optional("tqdm", extra="progress", purpose="a progress bar").tqdm
    except OptionalDependencyError:
        return _NoBar()
    return tqdm(total=total, initial=initial, unit="case", desc="sweep", smoothing=0.1)

