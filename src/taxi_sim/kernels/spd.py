"""A small dense symmetric positive definite solve, in place, without LAPACK or allocation.

The stick-slip friction of the struts (S5, :func:`taxi_sim.kernels.airframe.stick`) solves, at
every evaluation where a strut sticks, a system of one row per sticking strut (at most the
number of struts) whose matrix is a principal submatrix of

    D = diag(1/m_u) + T diag(1/M) T^T.

D is symmetric positive definite whenever the unsprung masses m_u and the airframe's masses
and inertias M are positive (the loader refuses any other): x^T D x = sum x_i^2 / m_u,i +
sum_k (T^T x)_k^2 / M_k > 0 for x != 0, and so is every principal submatrix.  Cholesky
factorization without pivoting is then backward stable (Higham, "Accuracy and Stability of
Numerical Algorithms", 2nd ed., Theorem 10.4): the computed x solves (A + dA) x = b with
|dA| <= gamma_{3n+1} |R^T| |R|, hence ||dA||_2 <= n gamma_{3n+1} ||A||_2.

The factor goes into a work array the caller owns (preallocated once), the right-hand side is
overwritten by the solution, and the rows and columns of the submatrix are picked from D by an
index array: nothing is copied or allocated per call, and the same code runs as plain Python
(:func:`taxi_sim.kernels.use_python`).  The factor (:func:`factor_sub`) and the two triangular
solves (:func:`solve_factored`) are separate so that a caller solving again with the same rows
(the same struts sticking at the next evaluation) reuses the factor it holds.
"""

from __future__ import annotations

import math

import numpy as np

from . import njit


@njit(cache=True)
def factor_sub(D, idx, c, L):
    """The Cholesky factor of D[idx[:c]][:, idx[:c]] into L's leading c x c lower triangle.

    Raises
    ------
    numpy.linalg.LinAlgError
        When a pivot is not positive (the matrix is not positive definite to machine precision,
        singular included).
    """
    for a in range(c):
        ia = idx[a]
        for e in range(a + 1):
            s = D[ia, idx[e]]
            for k in range(e):
                s -= L[a, k] * L[e, k]
            if e < a:
                L[a, e] = s / L[e, e]
            elif s > 0.0:
                L[a, a] = math.sqrt(s)
            else:  # zero, negative or NaN pivot
                raise np.linalg.LinAlgError("the stick-slip matrix is not positive definite")


@njit(cache=True)
def solve_factored(L, c, b):
    """Solve L L^T x = b[:c] in place (x into ``b``) with the factor of :func:`factor_sub`."""
    for a in range(c):          # L z = b
        s = b[a]
        for k in range(a):
            s -= L[a, k] * b[k]
        b[a] = s / L[a, a]
    for a in range(c - 1, -1, -1):  # L^T x = z
        s = b[a]
        for k in range(a + 1, c):
            s -= L[k, a] * b[k]
        b[a] = s / L[a, a]


@njit(cache=True)
def solve_sub(D, idx, c, L, b):
    """Solve D[idx[:c]][:, idx[:c]] x = b[:c] in place (x into ``b``) by Cholesky, L its lower factor.

    Parameters
    ----------
    D : (n, n) float ndarray
        Symmetric positive definite matrix (only its lower triangle at the picked rows and
        columns is read).
    idx : (>= c,) int64 ndarray
        The rows (and columns) of D that make the system.
    c : int
        Order of the system.
    L : (>= c, >= c) float ndarray
        Work array: receives the Cholesky factor in its leading c x c lower triangle.
    b : (>= c,) float ndarray
        The right-hand side on entry, the solution on return.

    Raises
    ------
    numpy.linalg.LinAlgError
        When a pivot is not positive (the matrix is not positive definite to machine precision,
        singular included): no solution is returned.
    """
    factor_sub(D, idx, c, L)
    solve_factored(L, c, b)
