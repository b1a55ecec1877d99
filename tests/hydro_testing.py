"""Helpers shared by the tests (importable because pyproject sets pytest's pythonpath to tests/)."""

import numpy as np

# the tensor of the reference example with initial data: a sleigh scenario for tests to add a [time] table to
TENSOR_SCENARIO = """
[inertia]
J = 5.0
L1 = 1.5
L2 = 0.9
M = 6.1
N = 14.2
Z = 4.4

[initial]
omega = 0.3
v1 = -1.0

"""


def length_scale(inertia) -> float:
    """The length a planar trajectory's position errors are measured against: 1 plus the limit radius
    ``|L1/Z|`` (``|L1|`` for ``Z = 0``), capped at 1e12."""
    radius = abs(inertia.L1 / inertia.Z) if inertia.Z != 0.0 else abs(inertia.L1)
    return 1.0 + min(radius, 1e12)


def random_spd(rng: np.random.Generator, n: int, condition: float = 20.0) -> np.ndarray:
    """A random symmetric positive-definite matrix with eigenvalues in [1, condition]."""
    q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return q @ np.diag(rng.uniform(1.0, condition, size=n)) @ q.T


def lagrange_dalembert_planar(inertia):
    """An independent derivation of the planar sleigh: sympy's LagrangesMethod in (x, y, phi) with the
    nonholonomic constraint v2 = 0 and the Lagrangian 1/2 xi^T I xi, xi = (phi', v1, v2).

    Returns ``f(state) -> (q', q'', lambda)`` for ``state = (x, y, phi, x', y', phi')``, solving sympy's
    full mass matrix numerically (much faster than lambdifying its symbolic inverse).
    """
    import sympy as sp
    from sympy.physics.mechanics import LagrangesMethod, dynamicsymbols

    x, y, phi = dynamicsymbols("x y phi")
    time = sp.Symbol("t")
    xd, yd, phid = (sp.diff(q, time) for q in (x, y, phi))
    xi = sp.Matrix([phid, xd * sp.cos(phi) + yd * sp.sin(phi), -xd * sp.sin(phi) + yd * sp.cos(phi)])
    method = LagrangesMethod((xi.T * sp.Matrix(inertia) * xi)[0] / 2, [x, y, phi], nonhol_coneqs=[xi[2]])
    method.form_lagranges_equations()
    state = [x, y, phi, xd, yd, phid]
    mass = sp.lambdify(state, method.mass_matrix_full, "numpy")
    forcing = sp.lambdify(state, method.forcing_full, "numpy")

    def evaluate(s):
        return np.linalg.solve(np.asarray(mass(*s), float), np.asarray(forcing(*s), float).ravel())

    return evaluate


def reduced_jacobian_by_differences(sleigh, t, omega, v1, step=1e-6):
    """Central differences of ``sleigh.reduced_rhs(t, omega, v1)`` in ``(omega, v1)``: the independent check
    of the driven sleighs' analytic ``reduced_jacobian``."""
    def rhs(w, v):
        return np.array(sleigh.reduced_rhs(t, w, v))

    return np.column_stack([(rhs(omega + step, v1) - rhs(omega - step, v1)) / (2 * step),
                            (rhs(omega, v1 + step) - rhs(omega, v1 - step)) / (2 * step)])
