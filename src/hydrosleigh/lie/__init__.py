"""The Lie algebras se(2) and se(3) in the coordinates of Fedorov and Garcia-Naranjo [1]_.

Elements of the algebra are ``xi = (omega, V)`` and of the dual ``mu = (k, p)``, paired by
``<mu, xi> = k . omega + p . V`` (eq. (4) of [1]_). With
``<ad*_xi mu, eta> = <mu, [xi, eta]>`` the Kirchhoff equations are ``mu' = ad*_{I^-1 mu} mu``.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from . import se2, se3
from .algebra import ALGEBRAS, Algebra, get_algebra
from .state import StateLayout

__all__ = ["se2", "se3", "Algebra", "ALGEBRAS", "get_algebra", "StateLayout"]
