"""The kernel layer: closed forms as broadcasting array functions, each written once.

The single-case API calls these functions on scalars, the batch API on arrays, and the compiled engine
compiles the same source through :func:`hydrosleigh.kernels._jit.jit` (``numba.njit`` when numba is
installed and requested, the identity otherwise). Nothing here validates user input, plots or reads files.
"""

__all__ = []
