"""Shape functions of the 23-DOF rotor-blade beam element.

The element has two end nodes and three internal nodes (seed paper, "Finite Element
Solution Procedure"; the element of its Ref. 16):

=========  ==========================  ==============================================
field      interpolation               element DOF
=========  ==========================  ==============================================
u          cubic Lagrange              u at xi = 0, 1/3, 2/3, 1                   (4)
v_b, w_b   Hermite cubic               value and slope at xi = 0 and 1        (4 + 4)
phi        quadratic Lagrange          phi at xi = 0, 1/2, 1                      (3)
v_s, w_s   cubic Lagrange              value at xi = 0, 1/3, 2/3, 1           (4 + 4)
=========  ==========================  ==============================================

The shear displacements are C0 (only their slopes, the shear strains, enter the strain
energy) and are cubic like u, so that the four internal nodes carrying (u, v_s, w_s) sit
at xi = 1/3 and 2/3 and phi's midpoint at xi = 1/2: three internal nodes. With v_s and
w_s cubic the shear strain is quadratic, one degree above the bending moment's
derivative (v_b''' is constant on an element), so the Timoshenko shear force is
represented without locking; with the shear DOF removed the element is the classical
Euler–Bernoulli flap–lag–torsion element.

Element DOF order (``ELEMENT_DOFS``): end node 1 (u, v_b, v_b', w_b, w_b', phi, v_s,
w_s), internal node xi = 1/3 (u, v_s, w_s), internal node xi = 1/2 (phi), internal node
xi = 2/3 (u, v_s, w_s), end node 2 (same as node 1). Slope DOF are true slopes
(d/dx in the beam's nondimensional length), so they are shared between elements.
"""

from __future__ import annotations

from typing import Final

import numpy as np
from numpy.typing import NDArray

from rotorelastic import numerics
from rotorelastic.beam.derive import FIELDS
from rotorelastic.numerics import lagrange_basis

NODE_DOFS: Final[tuple[str, ...]] = ("u", "vb", "vb_x", "wb", "wb_x", "phi", "vs", "ws")
"""DOF carried by each end node (shared between neighbouring elements)."""

INTERNAL_DOFS: Final[tuple[tuple[str, float], ...]] = (
    ("u", 1 / 3),
    ("vs", 1 / 3),
    ("ws", 1 / 3),
    ("phi", 1 / 2),
    ("u", 2 / 3),
    ("vs", 2 / 3),
    ("ws", 2 / 3),
)
"""Internal DOF of an element: (field, local position xi)."""

ELEMENT_DOFS: Final[tuple[tuple[str, float], ...]] = (
    tuple((n, 0.0) for n in NODE_DOFS) + INTERNAL_DOFS + tuple((n, 1.0) for n in NODE_DOFS)
)
"""All 23 element DOF as (name, xi); slope DOF are named ``vb_x`` and ``wb_x``."""

N_ELEMENT_DOFS: Final[int] = len(ELEMENT_DOFS)
SHEAR_FIELDS: Final[tuple[str, str]] = ("vs", "ws")

_F = {name: i for i, name in enumerate(FIELDS)}


def _hermite(xi: NDArray, h: float) -> tuple[NDArray, NDArray, NDArray]:
    """Hermite cubic basis (w1, w1', w2, w2') and its first two x-derivatives."""
    x = xi
    val = np.stack(
        [
            1 - 3 * x**2 + 2 * x**3,
            h * (x - 2 * x**2 + x**3),
            3 * x**2 - 2 * x**3,
            h * (-(x**2) + x**3),
        ],
        axis=-1,
    )
    d1 = (
        np.stack(
            [
                -6 * x + 6 * x**2,
                h * (1 - 4 * x + 3 * x**2),
                6 * x - 6 * x**2,
                h * (-2 * x + 3 * x**2),
            ],
            axis=-1,
        )
        / h
    )
    d2 = np.stack([-6 + 12 * x, h * (-4 + 6 * x), 6 - 12 * x, h * (-2 + 6 * x)], axis=-1) / h**2
    return val, d1, d2


def field_matrix(xi: NDArray[np.float64], h: float) -> NDArray[np.float64]:
    """Shape-function matrix mapping the 23 element DOF to the 14 field quantities.

    Parameters
    ----------
    xi : ndarray (n,)
        Local positions in [0, 1].
    h : float
        Element length (nondimensional, by R).

    Returns
    -------
    ndarray (n, 14, 23)
        ``S[p] @ q_e`` gives the field vector (``derive.FIELDS``) at ``xi[p]``.
    """
    xi = np.asarray(xi, dtype=float)
    S = np.zeros((len(xi), len(FIELDS), N_ELEMENT_DOFS))
    index = {}
    for k, (name, pos) in enumerate(ELEMENT_DOFS):
        index[(name, pos)] = k
    cubic_nodes = np.array([0.0, 1 / 3, 2 / 3, 1.0])
    l3, d3 = lagrange_basis(cubic_nodes, xi)
    l2, d2 = lagrange_basis(np.array([0.0, 0.5, 1.0]), xi)
    for name, nodes, val, der in (
        ("u", cubic_nodes, l3, d3),
        ("vs", cubic_nodes, l3, d3),
        ("ws", cubic_nodes, l3, d3),
        ("phi", np.array([0.0, 0.5, 1.0]), l2, d2),
    ):
        for a, pos in enumerate(nodes):
            k = index[(name, float(pos))]
            S[:, _F[name], k] = val[:, a]
            S[:, _F[name + "_x"], k] = der[:, a] / h
    hv, h1, h2 = _hermite(xi, h)
    for name in ("vb", "wb"):
        cols = [
            index[(name, 0.0)],
            index[(name + "_x", 0.0)],
            index[(name, 1.0)],
            index[(name + "_x", 1.0)],
        ]
        S[:, _F[name], cols] = hv
        S[:, _F[name + "_x"], cols] = h1
        S[:, _F[name + "_xx"], cols] = h2
    return S


def gauss_legendre(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Gauss–Legendre points and weights on [0, 1] (the element's xi)."""
    return numerics.gauss_legendre(n, 0.0, 1.0)
