"""The DOP853 table kept in the project: its order conditions and its convergence order.

Independent checks: the order conditions are those of Butcher's rooted trees (Hairer, Norsett & Wanner,
Solving ODEs I, section II.2, Theorem 2.13): ``b . Phi(t) = 1 / gamma(t)`` for every tree of order up to 8
(200 trees), the embedded estimators vanish on the trees of order up to 5 and 3, and the continuous
extension satisfies ``b(theta) . Phi(t) = theta^|t| / gamma(t)`` up to order 7. Then a fixed-step run on
an ODE with a known solution shows global order 8 for the step and 7 for the dense output.
"""

from __future__ import annotations

import math

import numpy as np

from hydrosleigh import _dop853 as dop


def _grow(tree):
    """All trees with one more vertex than ``tree`` (a tree is the sorted tuple of its subtrees)."""
    yield tuple(sorted(tree + ((),)))
    for i, child in enumerate(tree):
        for grown in _grow(child):
            yield tuple(sorted(tree[:i] + (grown,) + tree[i + 1:]))


def _trees(max_order):
    levels = [{()}]
    for _ in range(max_order - 1):
        levels.append({g for t in levels[-1] for g in _grow(t)})
    return levels  # levels[k]: the trees of order k + 1


def _order(tree):
    return 1 + sum(_order(c) for c in tree)


def _gamma(tree):
    return _order(tree) * math.prod(_gamma(c) for c in tree)


def _phi(tree, A):
    """Elementary weights per stage: Phi(leaf) = 1, Phi([t1..tm]) = prod_j A Phi(t_j)."""
    out = np.ones(A.shape[0])
    for child in tree:
        out = out * (A @ _phi(child, A))
    return out


LEVELS = _trees(8)


def test_tree_counts():
    assert [len(level) for level in LEVELS] == [1, 1, 2, 4, 9, 20, 48, 115]


def test_nodes_are_row_sums():
    np.testing.assert_allclose(dop.C, dop.A.sum(axis=1), rtol=0, atol=2e-14)


def test_order_conditions_of_the_step():
    A = dop.A[:dop.N_STAGES, :dop.N_STAGES]
    worst = max(abs(dop.B @ _phi(t, A) - 1.0 / _gamma(t)) * _gamma(t) for level in LEVELS for t in level)
    assert worst < 1e-12  # relative to 1/gamma; all 200 conditions through order 8


def test_embedded_estimators_vanish_to_their_order():
    A = dop.A[:dop.N_STAGES + 1, :dop.N_STAGES + 1]  # the 13th stage is f at the new point (row b)
    for weights, order in ((dop.E5, 5), (dop.E3, 3)):
        residual = [abs(weights @ _phi(t, A)) for level in LEVELS[:order] for t in level]
        assert max(residual) < 1e-12
        # and not beyond: the estimate is of the next order
        assert max(abs(weights @ _phi(t, A)) for t in LEVELS[order]) > 1e-6


def test_continuous_extension_has_order_7():
    stages = dop.A.shape[0]
    e = np.eye(stages)
    b = np.zeros(stages)
    b[:dop.N_STAGES] = dop.B
    rows = [b, e[0] - b, 2.0 * b - e[dop.N_STAGES] - e[0], *dop.D]  # F = h * rows @ K (see dense_coefficients)
    F = np.array(rows)[:, None, :]
    for theta in (0.25, 0.6, 1.0):
        weights = dop.interpolate(F, np.zeros((1, stages)), np.array([theta]))[0]
        worst = max(abs(weights @ _phi(t, dop.A) - theta ** _order(t) / _gamma(t)) * _gamma(t)
                    for level in LEVELS[:7] for t in level)
        assert worst < 1e-11, theta


def _rhs(y):
    """u' = v, v' = -u and w' = w^2: with u(0) = 0, v(0) = 1, w(0) = 1 the solution is (sin t, cos t, 1/(1-t))."""
    return np.stack([y[:, 1], -y[:, 0], y[:, 2] ** 2], axis=1)


def _exact(t):
    return np.array([np.sin(t), np.cos(t), 1.0 / (1.0 - t)])


def _run(steps, t_end=0.6):
    h = np.array([t_end / steps])
    y = np.array([[0.0, 1.0, 1.0]])
    mid_errors = []
    for k in range(steps):
        f = _rhs(y)
        K, y_new = dop.step(_rhs, y, f, h)
        F = dop.dense_coefficients(_rhs, K, y, y_new, h)
        middle = dop.interpolate(F, y, np.array([0.5]))[0]
        mid_errors.append(np.max(np.abs(middle - _exact((k + 0.5) * h[0]))))
        y = y_new
    return np.max(np.abs(y[0] - _exact(t_end))), max(mid_errors)


def test_convergence_orders():
    """Global error of 10 and 20 steps over [0, 0.6] (about 2e-11 and 8e-14): ratio 2^8 for the steps; the
    dense output at the midpoints converges at least at order 7."""
    (e1, m1), (e2, m2) = _run(10), _run(20)
    step_order, dense_order = np.log2(e1 / e2), np.log2(m1 / m2)
    assert 7.6 < step_order < 8.6, step_order
    assert 6.8 < dense_order < 8.6, dense_order
