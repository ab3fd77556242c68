"""The shared bases and quadrature against exact properties: Lagrange interpolants are a
partition of unity reproducing polynomials of their degree (and their derivatives);
Gauss–Legendre with n points integrates degree 2n - 1 exactly; Lobatto nodes are the
ends and the roots of P_p'."""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.numerics import gauss_legendre, lagrange_basis, lagrange_second, lobatto_nodes


@pytest.mark.parametrize("nodes", [np.linspace(-1, 1, 4), lobatto_nodes(5),
                                   np.array([0.0, 0.5, 1.0])])
def test_lagrange_reproduces_polynomials_of_its_degree(nodes):
    x = np.linspace(nodes[0], nodes[-1], 17)
    n, dn = lagrange_basis(nodes, x)
    d2n = lagrange_second(nodes, x)
    p = len(nodes) - 1
    coeffs = np.arange(1.0, p + 2)
    poly = np.polynomial.Polynomial(coeffs)
    np.testing.assert_allclose(n @ poly(nodes), poly(x), atol=1e-12)
    np.testing.assert_allclose(dn @ poly(nodes), poly.deriv()(x), atol=1e-10)
    np.testing.assert_allclose(d2n @ poly(nodes), poly.deriv(2)(x), atol=1e-8)
    np.testing.assert_allclose(n.sum(axis=1), 1.0, atol=1e-13)


@pytest.mark.parametrize("n", [1, 3, 6])
def test_gauss_legendre_is_exact_to_degree_2n_minus_1(n):
    x, w = gauss_legendre(n, 0.0, 2.0)
    for k in range(2 * n):
        assert np.sum(w * x**k) == pytest.approx(2.0 ** (k + 1) / (k + 1), rel=1e-13)


def test_lobatto_nodes_are_the_ends_and_the_roots_of_the_legendre_derivative():
    nodes = lobatto_nodes(4)
    assert nodes[0] == -1.0 and nodes[-1] == 1.0
    dp = np.polynomial.legendre.Legendre.basis(4).deriv()
    np.testing.assert_allclose(dp(nodes[1:-1]), 0.0, atol=1e-13)
