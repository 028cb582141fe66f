"""The trim's Newton solver (taxi_sim.dynamics.trim._newton) on systems whose root is known."""

import numpy as np

from taxi_sim.dynamics.trim import _newton


def test_newton_finds_the_known_root_with_the_jacobian_in_one_call():
    """r(x) = A (x - x*) + 0.3 (x - x*)^3 (A well conditioned): the root is x*; each Jacobian's n displaced
    points come in one call of ``residuals`` (a batch of n rows), the other calls are single points."""
    rng = np.random.default_rng(11)
    n = 9
    A = np.eye(n) * 3.0 + 0.3 * rng.standard_normal((n, n))
    root = rng.uniform(-2.0, 2.0, n)
    sizes = []

    def residuals(X):
        sizes.append(len(X))
        d = X - root
        return d @ A.T + 0.3 * d ** 3

    x = _newton(residuals, root + rng.uniform(-0.3, 0.3, n))
    np.testing.assert_allclose(x, root, rtol=0, atol=1e-12)
    assert set(sizes) == {1, n} and sizes.count(n) >= 2


def test_newton_columns_are_forward_differences_of_each_coordinate():
    """On a non-symmetric linear system Newton reaches the root (a transposed Jacobian would not), and each of
    the Jacobian's displaced points from x = 0 moves one coordinate only, its own."""
    rng = np.random.default_rng(5)
    n = 6
    A = np.diag(np.arange(1.0, n + 1.0)) + np.triu(rng.uniform(0.0, 0.5, (n, n)), 1)  # not symmetric
    b = rng.uniform(-1.0, 1.0, n)
    root = np.linalg.solve(A, b)
    seen = []

    def residuals(X):
        seen.append(X.copy())
        return X @ A.T - b

    x = _newton(residuals, np.zeros(n))
    np.testing.assert_allclose(x, root, rtol=1e-7, atol=1e-9)
    first = next(X for X in seen if len(X) == n)
    assert np.count_nonzero(first - np.diag(np.diag(first))) == 0 and np.all(np.diag(first) > 0.0)
