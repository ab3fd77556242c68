"""Thin-walled membrane cross-section analysis along the wall contour.

A section is a set of straight membrane walls joined at their ends (a closed cell for the
box). Each wall carries the axial stress resultant N_xx and the shear flow N_xs through
its hoop-stress-free membrane stiffness ``a = [[A11, A16], [A16, A66]]`` (N/m) in the
contour sense. The kinematics are those of a Timoshenko beam plus an axial warping g(s)
of the contour:

    eps_xx   = eps - z kappa_flap - y kappa_lag + dg/dx
    gamma_xs = gamma_eta y_s + gamma_zeta z_s + phi' r_n + dg/ds

with (y_s, z_s) the unit tangent of the contour and r_n = y z_s - z y_s the moment arm of a
shear flow about the reference point (the origin). The warping is interpolated by cubic
Lagrange elements along each wall, which is exact for the polynomial warping of straight
walls under constant and linearly varying stress resultants.

Three section models come out of the same contour energy:

* ``nonuniform``: the warping is free. The stiffness follows from the
  Giavotto–Borri–Mantegazza solution for stress resultants that vary linearly along the
  beam (shear forces constant, bending moments linear), which gives the shear flow of the
  actual, nonuniform distribution with every anisotropic coupling. Its flexibility is the
  second derivative of the complementary energy per unit length.
* ``uniform``: the warping is the St. Venant warping of the four classical strains
  (extension, twist, two curvatures), slaved to them; transverse shear strains are then
  uniform along each wall (Timoshenko kinematics with SCF = 1, as in Rehfield 1985 and Smith &
  Chopra 1991).
* ``classical``: the 4x4 stiffness of the classical (Euler–Bernoulli, St. Venant torsion)
  beam with the section free to warp (Berdichevsky, Armanios & Badir 1992); transverse
  shear strains condensed out.

References
----------
V. Giavotto, M. Borri, P. Mantegazza et al., "Anisotropic beam theory and applications",
Computers & Structures 16 (1983) 403-413.
J. P. Blasques, M. Stolpe, "Multi-material topology optimization of laminated composite
beam cross sections", Composite Structures 94 (2012) 3278-3289 (the same solution in
matrix form).
V. Berdichevsky, E. Armanios, A. Badir, "Theory of anisotropic thin-walled closed-cross-
section beams", Composites Engineering 2 (1992) 411-432.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.frames import (
    BEND_FLAP,
    BEND_LAG,
    CLASSICAL_INDICES,
    SHEAR_CHORD,
    SHEAR_FLAP,
)
from rotorelastic.numerics import gauss_legendre, lagrange_basis

_ORDER = 3  # cubic Lagrange warping along each element
_GAUSS_X, _GAUSS_W = gauss_legendre(5)


@dataclass(frozen=True)
class MembraneWall:
    """One straight wall of a thin-walled section.

    Parameters
    ----------
    start, end : tuple of float
        (y, z) of the wall's midline ends (m). The contour runs from ``start`` to ``end``.
    stiffness : ndarray (2, 2)
        Membrane stiffness [[A11, A16], [A16, A66]] in (eps_xx, gamma_xs), with gamma_xs
        measured in the direction start -> end (N/m).
    thickness : float
        Wall thickness (m); used by the mass properties only.
    areal_mass : float
        Mass per unit wall area (kg/m^2).
    """

    start: tuple[float, float]
    end: tuple[float, float]
    stiffness: NDArray[np.float64]
    thickness: float
    areal_mass: float

    @property
    def length(self) -> float:
        return float(np.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1]))

    @property
    def tangent(self) -> NDArray[np.float64]:
        d = np.subtract(self.end, self.start)
        return d / np.hypot(*d)


@dataclass(frozen=True)
class ContourStiffness:
    """Stiffness matrices of a thin-walled section about its reference point (SI).

    Attributes
    ----------
    nonuniform : ndarray (6, 6)
        Timoshenko stiffness with the actual (nonuniform) shear distribution.
    uniform : ndarray (6, 6)
        Timoshenko stiffness with uniform transverse shear strain along each wall.
    classical : ndarray (4, 4)
        Classical stiffness in (extension, torsion, flap bending, lag bending).
    constraint_residual : float
        Size of the reaction of the warping constraints relative to the loads; near zero
        when the linearly-varying-resultant solution is self-consistent (a check).
    """

    nonuniform: NDArray[np.float64]
    uniform: NDArray[np.float64]
    classical: NDArray[np.float64]
    constraint_residual: float


# cubic Lagrange shape functions on [-1, 1] (equally spaced nodes) and d/dxi at the
# Gauss points
_SHAPES, _SHAPE_DERIVATIVES = lagrange_basis(np.linspace(-1.0, 1.0, _ORDER + 1), _GAUSS_X)


def contour_stiffness(
    walls: tuple[MembraneWall, ...], elements_per_wall: int = 2
) -> ContourStiffness:
    """Section stiffness matrices of thin membrane walls (see the module docstring).

    Parameters
    ----------
    walls : tuple of MembraneWall
        Walls whose coincident ends (to 1e-9 of the largest dimension) are joined.
    elements_per_wall : int
        Cubic warping elements along each wall.

    Returns
    -------
    ContourStiffness
    """
    if not walls:
        raise InputError("section.walls", "()", "needs at least one wall")
    scale = max(max(abs(c) for c in w.start + w.end) for w in walls) or 1.0

    # Nodes: shared at wall ends that coincide.
    points: list[NDArray] = []

    def node_of(p: NDArray) -> int:
        for k, q in enumerate(points):
            if np.hypot(*(p - q)) < 1e-9 * scale:
                return k
        points.append(p)
        return len(points) - 1

    connectivity: list[tuple[MembraneWall, list[int], NDArray, NDArray]] = []
    for wall in walls:
        a, b = np.asarray(wall.start, float), np.asarray(wall.end, float)
        for e in range(elements_per_wall):
            pa = a + (b - a) * e / elements_per_wall
            pb = a + (b - a) * (e + 1) / elements_per_wall
            ids = [node_of(pa)]
            for k in range(1, _ORDER):
                points.append(pa + (pb - pa) * k / _ORDER)
                ids.append(len(points) - 1)
            ids.append(node_of(pb))
            connectivity.append((wall, ids, pa, pb))

    ndof = len(points)
    E = np.zeros((ndof, ndof))
    C = np.zeros((ndof, ndof))
    M = np.zeros((ndof, ndof))
    R = np.zeros((ndof, 6))
    L = np.zeros((ndof, 6))
    A = np.zeros((6, 6))
    D = np.zeros((ndof, 3))

    for wall, ids, pa, pb in connectivity:
        a = wall.stiffness
        t = wall.tangent
        half = np.hypot(*(pb - pa)) / 2.0
        for xg, wg, n, dn in zip(_GAUSS_X, _GAUSS_W, _SHAPES, _SHAPE_DERIVATIVES, strict=True):
            ds = wg * half
            y, z = pa + (pb - pa) * (xg + 1.0) / 2.0
            rn = y * t[1] - z * t[0]
            z_eps = np.array([1.0, 0.0, 0.0, 0.0, -z, -y])
            z_gam = np.array([0.0, t[0], t[1], rn, 0.0, 0.0])
            Z = np.vstack([z_eps, z_gam])  # (2, 6)
            B = np.vstack([np.zeros_like(n), dn / half])  # (2, nloc): d/ds
            S = np.vstack([n, np.zeros_like(n)])  # (2, nloc): d/dx
            ix = np.ix_(ids, ids)
            E[ix] += B.T @ a @ B * ds
            C[ix] += S.T @ a @ B * ds
            M[ix] += S.T @ a @ S * ds
            R[ids] += B.T @ a @ Z * ds
            L[ids] += S.T @ a @ Z * ds
            A += Z.T @ a @ Z * ds
            D[ids] += np.outer(n, [1.0, y, z]) * ds

    # Equilibrium of the resultants along x: dM_flap/dx = -Q_zeta, dM_lag/dx = -Q_eta.
    transfer = np.zeros((6, 6))
    transfer[BEND_FLAP, SHEAR_FLAP] = -1.0
    transfer[BEND_LAG, SHEAR_CHORD] = -1.0

    n6 = 6
    big = np.block(
        [
            [E, R, D],
            [R.T, A, np.zeros((n6, 3))],
            [D.T, np.zeros((3, n6)), np.zeros((3, 3))],
        ]
    )
    # First-order problem: gradients (w1, theta1) of the warping and strains for unit loads.
    rhs1 = np.vstack([np.zeros((ndof, n6)), transfer, np.zeros((3, n6))])
    sol1 = np.linalg.solve(big, rhs1)
    w1, th1 = sol1[:ndof], sol1[ndof : ndof + n6]
    # Zeroth-order problem at the section x = 0.
    rhs0 = np.vstack([-(C.T - C) @ w1 + L @ th1, np.eye(n6) - L.T @ w1, np.zeros((3, n6))])
    sol0 = np.linalg.solve(big, rhs0)
    w0, th0, lam0 = sol0[:ndof], sol0[ndof : ndof + n6], sol0[ndof + n6 :]
    lam1 = sol1[ndof + n6 :]
    load_scale = np.abs(rhs0).max()
    residual = float(max(np.abs(lam0).max(), np.abs(lam1).max()) / load_scale)

    # Complementary energy at x = 0: strains eps = Z th0 + B w0 + S w1, all linear in loads.
    flex = (
        th0.T @ A @ th0
        + w0.T @ E @ w0
        + w1.T @ M @ w1
        + th0.T @ R.T @ w0
        + w0.T @ R @ th0
        + th0.T @ L.T @ w1
        + w1.T @ L @ th0
        + w0.T @ C.T @ w1
        + w1.T @ C @ w0
    )
    flex = 0.5 * (flex + flex.T)
    nonuniform = np.linalg.inv(flex)
    nonuniform = 0.5 * (nonuniform + nonuniform.T)

    # St. Venant warpings of the classical strains.
    # Only the axial translation is removed: the parts of these warpings that look like a
    # section rotation are real shear strain of the St. Venant solution.
    d1 = D[:, :1]
    base = np.block([[E, d1], [d1.T, np.zeros((1, 1))]])
    rhs_c = np.vstack([-R[:, list(CLASSICAL_INDICES)], np.zeros((1, 4))])
    g = np.linalg.solve(base, rhs_c)[:ndof]  # (ndof, 4)
    # The parts of those warpings that are rigid section rotations (g ~ y, z) are shear
    # strain: move them out of the warping, with the same projection that fixes the
    # rigid motions of the nonuniform solution.
    rigid = np.column_stack([np.ones(ndof), [p[0] for p in points], [p[1] for p in points]])
    g = g - rigid @ np.linalg.solve(D.T @ rigid, D.T @ g)
    # Warping slaved to the classical strains: w = g P theta.
    gp = np.zeros((ndof, n6))
    gp[:, list(CLASSICAL_INDICES)] = g
    uniform = A + R.T @ gp + gp.T @ R + gp.T @ E @ gp
    uniform = 0.5 * (uniform + uniform.T)

    c_idx = list(CLASSICAL_INDICES)
    s_idx = [SHEAR_CHORD, SHEAR_FLAP]
    kcc = uniform[np.ix_(c_idx, c_idx)]
    kcs = uniform[np.ix_(c_idx, s_idx)]
    kss = uniform[np.ix_(s_idx, s_idx)]
    classical = kcc - kcs @ np.linalg.solve(kss, kcs.T)
    return ContourStiffness(nonuniform, uniform, 0.5 * (classical + classical.T), residual)
