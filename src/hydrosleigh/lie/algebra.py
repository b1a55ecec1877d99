"""A uniform handle on se(2) and se(3) for the generic EPS engine."""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

from ..errors import HydrosleighError
from . import se2, se3

__all__ = ["Algebra", "ALGEBRAS", "get_algebra"]


@dataclass(frozen=True)
class Algebra:
    """A Lie algebra known to the engine: its name, dimension and component module."""

    name: str
    dim: int
    module: ModuleType

    def ad_star(self, xi, mu):
        return self.module.ad_star(xi, mu)

    def bracket(self, xi, eta):
        return self.module.bracket(xi, eta)


ALGEBRAS = {"se2": Algebra("se2", 3, se2), "se3": Algebra("se3", 6, se3)}


def get_algebra(name: str | Algebra) -> Algebra:
    if isinstance(name, Algebra):
        return name
    try:
        return ALGEBRAS[str(name).lower().replace("(", "").replace(")", "")]
    except KeyError:
        raise HydrosleighError(f"algebra must be one of {sorted(ALGEBRAS)}, got {name!r}") from None
