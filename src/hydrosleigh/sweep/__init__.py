"""Parameter sweeps (the former module ``hydrosleigh.sweep``, being split into a package)."""

from .spec import *  # noqa: F403
from .spec import __all__  # noqa: F401
