"""How numbers are shown to people (the CLI's summaries and the HTML report)."""

from __future__ import annotations

import numpy as np


def fmt(value, digits: int = 6) -> str:
    """``%.{digits}g`` for numbers, element-wise for sequences, ``str`` for booleans and text; ``None`` is
    "undefined"."""
    if value is None:
        return "undefined"
    if isinstance(value, bool | np.bool_ | str):
        return str(value)
    if isinstance(value, tuple | list | np.ndarray):
        return "(" + ", ".join(fmt(v, digits) for v in value) + ")"
    return f"{float(value):.{digits}g}"
