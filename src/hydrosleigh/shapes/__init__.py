"""Body shapes (the former module ``hydrosleigh.shapes``, being split into a package)."""

from .planar import *  # noqa: F403
from .planar import (  # noqa: F401 - used by the tests of the boundary-integral solver
    __all__,  # noqa: F401
    _placed,
    _polar,
)
