"""Polynomial bases and quadrature shared by the beam (space) and time finite elements.

* :func:`lagrange_basis`: Lagrange interpolants through given nodes and their first
  derivative at points; :func:`lagrange_second`, their second derivative.
* :func:`gauss_legendre`: Gauss–Legendre points and weights on an interval.
* :func:`lobatto_nodes`: Gauss–Lobatto–Legendre nodes on [-1, 1].
* :func:`anderson`: Anderson mixing of a fixed-point iteration (the solvers' load and
  inflow corrections).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def lagrange_basis(nodes: ArrayLike, x: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Lagrange basis through ``nodes`` and its derivative at points ``x``:
    two arrays (n_points, n_nodes)."""
    nodes = np.asarray(nodes, dtype=float)
    x = np.atleast_1d(np.asarray(x, dtype=float))
    m = len(nodes)
    n = np.ones((x.size, m))
    dn = np.zeros((x.size, m))
    for i in range(m):
        others = np.delete(nodes, i)
        denom = np.prod(nodes[i] - others)
        diff = x[:, None] - others[None, :]
        n[:, i] = np.prod(diff, axis=1) / denom
        for j in range(m - 1):
            dn[:, i] += np.prod(np.delete(diff, j, axis=1), axis=1) / denom
    return n, dn


def lagrange_second(nodes: ArrayLike, x: ArrayLike) -> FloatArray:
    """Second derivatives of the Lagrange basis through ``nodes`` at points ``x``."""
    nodes = np.asarray(nodes, dtype=float)
    m = len(nodes)
    coeffs = np.linalg.solve(np.vander(nodes, m, increasing=True), np.eye(m))  # (m, m)
    out = np.empty((np.size(x), m))
    for i in range(m):
        d2 = np.polynomial.polynomial.polyder(coeffs[:, i], 2)
        out[:, i] = np.polynomial.polynomial.polyval(np.atleast_1d(x), d2)
    return out


def gauss_legendre(n: int, a: float = -1.0, b: float = 1.0) -> tuple[FloatArray, FloatArray]:
    """Gauss–Legendre points and weights on [a, b] (exact for degree 2n - 1)."""
    x, w = np.polynomial.legendre.leggauss(n)
    half = 0.5 * (b - a)
    return a + half * (x + 1.0), half * w


def lobatto_nodes(p: int) -> FloatArray:
    """Gauss–Lobatto–Legendre nodes on [-1, 1] (p + 1 of them, the ends included)."""
    if p == 1:
        return np.array([-1.0, 1.0])
    inner = np.polynomial.legendre.Legendre.basis(p).deriv().roots()
    return np.concatenate([[-1.0], np.sort(inner.real), [1.0]])


def anderson(inputs: list[NDArray], outputs: list[NDArray]) -> NDArray:
    """Anderson mixing of a fixed-point iteration x -> F(x) (Walker & Ni 2011, type II).

    With residuals f_i = F(x_i) - x_i, the next iterate is F(x_k) - dG gamma, gamma the
    least-squares fit of f_k by the differences df of the stored residuals; plain
    iteration with one pair.
    """
    f = [o - i for i, o in zip(inputs, outputs, strict=True)]
    if len(f) < 2:
        return outputs[-1]
    df = np.stack([f[j + 1] - f[j] for j in range(len(f) - 1)], axis=1)
    dg = np.stack([outputs[j + 1] - outputs[j] for j in range(len(f) - 1)], axis=1)
    gamma = np.linalg.lstsq(df, f[-1], rcond=None)[0]
    return outputs[-1] - dg @ gamma


def brentq(f, a: float, b: float, **options) -> float:
    """``scipy.optimize.brentq`` (the root of f in [a, b], f(a) f(b) < 0), imported on
    first use: scipy.optimize takes a seventh of a second to import, which the commands
    that never solve for an inflow (modes, section) should not pay."""
    from scipy.optimize import brentq as scipy_brentq

    return float(scipy_brentq(f, a, b, **options))
