"""The reference paper, as the CLI and the report cite it: ``[1]``, with equation numbers as typeset."""

from __future__ import annotations

__all__ = ["PAPER", "REFERENCE"]

PAPER = ('Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh", '
         "J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484")
REFERENCE = f"[1] {PAPER}."
