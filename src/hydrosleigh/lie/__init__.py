"""The Lie algebras se(2) and se(3) in the reference paper's coordinates.

Elements of the algebra are ``xi = (omega, V)`` and of the dual ``mu = (k, p)``, paired by
``<mu, xi> = k . omega + p . V`` (eq. E:pairing_in_se(3) of the reference paper). With
``<ad*_xi mu, eta> = <mu, [xi, eta]>`` the Kirchhoff equations are ``mu' = ad*_{I^-1 mu} mu``.
"""

from . import se2, se3
from .algebra import ALGEBRAS, Algebra, get_algebra

__all__ = ["se2", "se3", "Algebra", "ALGEBRAS", "get_algebra"]
