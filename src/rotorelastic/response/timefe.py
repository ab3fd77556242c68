"""Periodic solution of second-order systems by finite elements in time.

The system ``M q'' + g(psi, q, q') = 0`` (M constant, g nonlinear and periodic in psi with
period T) is written in the weak form of Hamilton's principle in time,

    integral over one period of [ -dq'^T M q' + dq^T g(psi, q, q') ] dpsi = 0,

for every periodic variation dq. One period is cut into time elements; in each, q is a
Lagrange polynomial of order p through p + 1 nodes (Gauss–Lobatto placed), continuous
across element ends, and periodicity joins the last node to the first. The nodal values
are found by Newton–Raphson with the exact Jacobian assembled from dg/dq and dg/dq'
(given, or by central differences). This is the time finite-element method of
Borri (1986) and of Panda & Chopra (1987) used by comprehensive rotor analyses.

References
----------
M. Borri, "Helicopter rotor dynamics by finite element time approximation", Computers and
Mathematics with Applications 12A (1986) 149-160.
B. Panda, I. Chopra, "Dynamics of composite rotor blades in forward flight", Vertica 11
(1987) 187-209.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lu_factor, lu_solve

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.numerics import gauss_legendre, lagrange_basis, lagrange_second, lobatto_nodes

Force = Callable[[NDArray, NDArray, NDArray], NDArray]
"""g(psi (nq,), q (nq, n), qd (nq, n)) -> (nq, n)."""
ForceJacobian = Callable[[NDArray, NDArray, NDArray], tuple[NDArray, NDArray]]
"""(dg/dq, dg/dqd) at the points, each (nq, n, n)."""


@dataclass(frozen=True)
class TimeMesh:
    """Discretization of one period.

    Parameters
    ----------
    elements : int
        Number of time elements (default 6, as the seed paper).
    order : int
        Polynomial order in each element (default 4).
    period : float
        Period in the time variable (2 pi for one revolution in psi).
    """

    elements: int = 6
    order: int = 4
    period: float = 2.0 * np.pi

    def __post_init__(self) -> None:
        if self.elements < 1:
            raise InputError("time_elements", self.elements, "must be at least 1")
        if not 1 <= self.order <= 12:
            raise InputError("time_order", self.order, "must be between 1 and 12")
        if not self.period > 0:
            raise InputError("period", self.period, "must be positive")

    @property
    def nodes_per_period(self) -> int:
        return self.elements * self.order

    def node_times(self) -> NDArray[np.float64]:
        """Times of the independent nodes (the last node of the period is the first)."""
        local = lobatto_nodes(self.order)
        h = self.period / self.elements
        return np.concatenate([e * h + h * (local[:-1] + 1) / 2 for e in range(self.elements)])


@dataclass(frozen=True)
class PeriodicSolution:
    """A periodic solution on a time mesh.

    Attributes
    ----------
    mesh : TimeMesh
    nodal : ndarray (nodes_per_period, n)
        Values at :meth:`TimeMesh.node_times`.
    converged : bool
    iterations : int
    residual_history : tuple of float
        Infinity norm of the discrete residual at each Newton iteration.
    """

    mesh: TimeMesh
    nodal: NDArray[np.float64]
    converged: bool
    iterations: int
    residual_history: tuple[float, ...] = field(default=())
    factorization: object = field(default=None, repr=False, compare=False)
    """LU factors of the last time-FE Jacobian (to start a nearby solve with), or None."""

    def evaluate(self, psi: NDArray | float) -> tuple[NDArray, NDArray]:
        """q and q' at times ``psi`` (any values; wrapped into one period)."""
        n, dn, _, idx, h = _bases_at(self.mesh, _times(psi))
        vals = self.nodal[idx]  # (npts, p+1, n)
        q = np.einsum("ij,ijk->ik", n, vals)
        qd = np.einsum("ij,ijk->ik", dn, vals) * 2 / h
        return q, qd

    def evaluate_acceleration(self, psi: NDArray | float) -> NDArray:
        """q'' at times ``psi``: the second derivative of the element polynomial that
        contains each time (one-sided at element ends, where q' jumps)."""
        _, _, d2n, idx, h = _bases_at(self.mesh, _times(psi))
        return np.einsum("ij,ijk->ik", d2n, self.nodal[idx]) * (2 / h) ** 2


_KEPT_TIMES = 256
"""Bases at up to this many times are kept (``_bases_at``); longer requests are formed."""


def _times(psi: NDArray | float) -> NDArray:
    return np.atleast_1d(np.asarray(psi, float))


def _bases_at(mesh: TimeMesh, psi: NDArray):
    """The element polynomials' bases N, N', N'' (npts, p+1) at the times ``psi``
    (wrapped into one period), their nodes (npts, p+1) and the element length; kept per
    mesh and times for short requests (a trim evaluates its responses at the same azimuths
    again and again), read-only."""
    if psi.size <= _KEPT_TIMES:
        return _kept_bases(mesh, tuple(psi.ravel().tolist()))
    return _formed_bases(mesh, psi)


@functools.lru_cache(maxsize=64)
def _kept_bases(mesh: TimeMesh, times: tuple[float, ...]):
    return _formed_bases(mesh, np.array(times))


def _formed_bases(mesh: TimeMesh, psi: NDArray):
    p, ne, period = mesh.order, mesh.elements, mesh.period
    h = period / ne
    t = np.mod(psi, period)
    e = np.minimum((t // h).astype(int), ne - 1)
    xi = 2 * (t - e * h) / h - 1
    n, dn = lagrange_basis(lobatto_nodes(p), xi)
    d2n = lagrange_second(lobatto_nodes(p), xi)
    idx = (e[:, None] * p + np.arange(p + 1)[None, :]) % (ne * p)
    for a in (n, dn, d2n, idx):
        a.setflags(write=False)
    return n, dn, d2n, idx, h


def _central_jacobian(force: Force, eps: float = 1e-7) -> ForceJacobian:
    def jac(psi, q, qd):
        n = q.shape[1]
        jq = np.empty((q.shape[0], n, n))
        jqd = np.empty_like(jq)
        for k in range(n):
            dq = np.zeros_like(q)
            step = eps * (1.0 + np.abs(q[:, k]))
            dq[:, k] = step
            jq[:, :, k] = (force(psi, q + dq, qd) - force(psi, q - dq, qd)) / (2 * step[:, None])
            step = eps * (1.0 + np.abs(qd[:, k]))
            dq[:, k] = step
            jqd[:, :, k] = (force(psi, q, qd + dq) - force(psi, q, qd - dq)) / (2 * step[:, None])
        return jq, jqd

    return jac


@dataclass(frozen=True)
class _Discretization:
    """Gauss points of the time elements and their Lagrange bases on a mesh."""

    shape: NDArray[np.float64]  # (ng, p+1)
    dshape: NDArray[np.float64]  # (ng, p+1), d/dpsi
    weights: NDArray[np.float64]  # (ng,)
    idx: NDArray[np.intp]  # (ne, p+1) element nodes -> independent nodes
    psi: NDArray[np.float64]  # (ne*ng,) Gauss times
    npp: int


@functools.lru_cache(maxsize=16)
def _discretize(mesh: TimeMesh) -> _Discretization:
    """The Gauss points and bases of a mesh (kept per mesh: a trim asks for the same one in
    every response and Newton step; the arrays are read, never written)."""
    p, ne, period = mesh.order, mesh.elements, mesh.period
    h = period / ne
    xg, wg = gauss_legendre(p + 2)
    shape, dshape = lagrange_basis(lobatto_nodes(p), xg)
    npp = mesh.nodes_per_period
    idx = (np.arange(ne)[:, None] * p + np.arange(p + 1)[None, :]) % npp
    psi = (np.arange(ne)[:, None] * h + h * (xg[None, :] + 1) / 2).ravel()
    arrays = (shape, dshape * 2 / h, wg * h / 2, idx, psi)
    for a in arrays:
        a.setflags(write=False)
    return _Discretization(*arrays, npp)


def _residual(d: _Discretization, mass: NDArray, force: Force, x: NDArray):
    """Discrete residual of ``M q'' + g = 0`` at nodal values x, with the element loads
    and q, q' at the Gauss points."""
    n = mass.shape[0]
    ne = d.idx.shape[0]
    vals = x[d.idx]  # (ne, p+1, n)
    q = np.einsum("gj,ejk->egk", d.shape, vals).reshape(-1, n)
    qd = np.einsum("gj,ejk->egk", d.dshape, vals).reshape(-1, n)
    g = force(d.psi, q, qd).reshape(ne, -1, n)
    # Element residuals: sum_g w [ -N'_j M q' + N_j g ]
    load = np.einsum("g,gj,egk->ejk", d.weights, d.shape, g)
    res_e = np.einsum("g,gj,egk->ejk", d.weights, -d.dshape,
                      qd.reshape(ne, -1, n) @ mass.T) + load
    residual = np.zeros((d.npp, n))
    np.add.at(residual, d.idx, res_e)
    return residual, load, q, qd


def discrete_residual(
    mass: NDArray[np.float64],
    force: Force,
    mesh: TimeMesh,
    nodal: NDArray[np.float64],
) -> tuple[NDArray[np.float64], float]:
    """Residual (nodes_per_period, n) of the time-FE equations at ``nodal``, and the
    largest nodal load (the scale ``periodic_response`` measures ``tol`` against)."""
    mass = np.atleast_2d(np.asarray(mass, float))
    residual, load, *_ = _residual(_discretize(mesh), mass, force, np.asarray(nodal, float))
    return residual, float(np.abs(load).max())


def newton_step(
    mass: NDArray[np.float64],
    force: Force,
    mesh: TimeMesh,
    nodal: NDArray[np.float64],
    factorization: object,
    *,
    residual: NDArray[np.float64] | None = None,
) -> NDArray[np.float64]:
    """One Newton step of the time-FE equations from ``nodal`` with a given Jacobian.

    ``factorization`` is the LU of the time-FE Jacobian at (or near) ``nodal``
    (``PeriodicSolution.factorization``). From a converged solution of a neighbouring
    problem (a control changed by a small step) the result is that problem's solution to
    second order in the step: the linear response, for a trim Jacobian, at the price of
    one evaluation of ``force``. ``residual``: the :func:`discrete_residual` at ``nodal``
    if the caller has it already (``force`` is then not evaluated).
    """
    mass = np.atleast_2d(np.asarray(mass, float))
    x = np.asarray(nodal, float)
    if residual is None:
        residual, *_ = _residual(_discretize(mesh), mass, force, x)
    return x + lu_solve(factorization, -np.asarray(residual, float).ravel()).reshape(x.shape)


CYCLE_PERIOD = 4
"""The longest period of a repeating Newton residual that :func:`periodic_response` takes
for a cycle (three periods alike to ``CYCLE_REPEAT``): Newton gone round a jump of the
force (an analytic airfoil's lift at +-90 deg in reversed flow) repeats its residuals to
1e-11 with periods 1-3, iteration after iteration; failing there, and not after
``max_iterations``, is the same answer (full-scale rotor, mu = 0.4, C_T/sigma = 0.10:
1.0-2.0 s per failed response of 30 iterations)."""

CYCLE_REPEAT = 1e-8
"""Relative agreement of the residuals of a cycle."""


def _cycles(history: list[float]) -> bool:
    """Whether the last three periods of the residual history repeat (period up to
    ``CYCLE_PERIOD``)."""
    h = history
    for p in range(1, CYCLE_PERIOD + 1):
        if len(h) >= 3 * p and all(abs(h[-1 - i] - h[-1 - i - p]) <= CYCLE_REPEAT * h[-1 - i]
                                   for i in range(2 * p)):
            return True
    return False


def periodic_response(
    mass: NDArray[np.float64],
    force: Force,
    mesh: TimeMesh = TimeMesh(),
    jacobian: ForceJacobian | None = None,
    initial: NDArray[np.float64] | None = None,
    tol: float = 1e-10,
    max_iterations: int = 30,
    reuse_jacobian: bool = False,
    factorization: object | None = None,
    final_jacobian: bool = False,
    atol: float = 0.0,
) -> PeriodicSolution:
    """Periodic solution of ``M q'' + g(psi, q, q') = 0`` by time finite elements.

    Parameters
    ----------
    mass : ndarray (n, n)
        Constant mass matrix.
    force : callable
        g(psi, q, q'), vectorized over points: arrays (nq,), (nq, n), (nq, n) -> (nq, n).
    mesh : TimeMesh
    jacobian : callable, optional
        (dg/dq, dg/dq') at the points, each (nq, n, n); central differences if omitted.
    initial : ndarray (nodes_per_period, n), optional
        Starting nodal values (zeros by default).
    tol : float
        Newton stops when the residual's infinity norm, relative to the larger of the
        first residual and the largest element load of the first iteration, is below it
        (or below ``atol``). The step is not tested.
    max_iterations : int
    reuse_jacobian : bool
        Keep the factorized Jacobian of the first iteration while the residual keeps
        falling by half per step (modified Newton), refreshing it otherwise: far fewer
        Jacobian evaluations for mildly nonlinear systems, at the price of linear
        convergence.
    factorization : object, optional
        LU factors of a time-FE Jacobian from a nearby solve (``PeriodicSolution.
        factorization``, same mesh and size) to start modified Newton with; refreshed as
        above when the residual stops halving. Used with ``reuse_jacobian`` (a trim
        iteration changes the controls a little: the old Jacobian is still a good one).
    final_jacobian : bool
        Return in ``PeriodicSolution.factorization`` the Jacobian factorized at the
        converged solution (one more Jacobian evaluation if the last one was older), the
        best one to start neighbouring solves with.
    atol : float
        Absolute residual below which Newton stops whatever ``tol`` says: the round-off
        floor of ``force`` (a warm start begins close to the solution, where the relative
        test alone may ask for less than round-off).

    Raises
    ------
    SolutionError
        When Newton does not converge, goes round a cycle (its residuals repeat:
        ``CYCLE_PERIOD``) or meets a singular Jacobian; carries the residual history and
        the last iterate.
    """
    mass = np.atleast_2d(np.asarray(mass, float))
    n = mass.shape[0]
    d = _discretize(mesh)
    ne, npp, idx, psi = mesh.elements, d.npp, d.idx, d.psi
    shape, dshape, weights = d.shape, d.dshape, d.weights
    jac = jacobian if jacobian is not None else _central_jacobian(force)

    x = np.zeros((npp, n)) if initial is None else np.array(initial, float)
    if x.shape != (npp, n):
        raise InputError("initial", x.shape, f"must be ({npp}, {n})")
    history: list[float] = []
    scale = None
    factor = factorization if reuse_jacobian else None
    factor_at = 0  # iteration at whose iterate ``factor`` was computed (0: given/none)
    comp = np.arange(n)
    rows = (idx[:, :, None, None, None], comp[None, None, :, None, None])
    cols = (idx[:, None, None, :, None], comp[None, None, None, None, :])
    for it in range(1, max_iterations + 1):
        residual, load, q, qd = _residual(d, mass, force, x)
        norm = float(np.abs(residual).max())
        history.append(norm)
        if not np.isfinite(norm):
            raise SolutionError("time-FE residual is not finite", tuple(history), x)
        if scale is None:
            scale = max(norm, float(np.abs(load).max()), 1e-300)
        converged = norm <= max(tol * scale, atol)
        if not converged and _cycles(history):
            raise SolutionError(
                f"time-FE Newton cycles (residuals repeat with a period of at most "
                f"{CYCLE_PERIOD}; last {norm:.3g})", tuple(history), x)
        if converged and not (final_jacobian and factor_at != it):
            return PeriodicSolution(mesh, x, True, it - 1, tuple(history), factor)
        fresh = converged or factor is None or not reuse_jacobian or (
            len(history) > 1 and norm > 0.5 * history[-2])
        if not fresh:
            step = lu_solve(factor, -residual.ravel())
            x = x + step.reshape(npp, n)
            continue
        factor_at = it
        jq, jqd = jac(psi, q, qd)
        jq = jq.reshape(ne, -1, n, n)
        jqd = jqd.reshape(ne, -1, n, n)
        # d res_(j, a) / d x_(l, b), element by element
        k_e = (
            -np.einsum("g,gj,gl,ab->jalb", weights, dshape, dshape, mass)[None]
            + np.einsum("g,gj,gl,egab->ejalb", weights, shape, shape, jq)
            + np.einsum("g,gj,gl,egab->ejalb", weights, shape, dshape, jqd)
        )
        big = np.zeros((npp, n, npp, n))
        np.add.at(big, (rows[0], rows[1], cols[0], cols[1]), k_e)
        try:
            factor = lu_factor(big.reshape(npp * n, npp * n), check_finite=True)
            if np.min(np.abs(np.diag(factor[0]))) == 0.0:
                raise np.linalg.LinAlgError
            if converged:
                return PeriodicSolution(mesh, x, True, it - 1, tuple(history), factor)
            step = lu_solve(factor, -residual.ravel())
        except (np.linalg.LinAlgError, ValueError):
            raise SolutionError(
                "singular time-FE Jacobian (an undamped system forced at resonance?)",
                tuple(history),
                x,
            ) from None
        x = x + step.reshape(npp, n)
    raise SolutionError(
        f"time-FE Newton did not converge in {max_iterations} iterations "
        f"(last residual {history[-1]:.3g})",
        tuple(history),
        x,
    )
