"""Nonlinear steady state of the rotating blade under centrifugal (and given) loads.

The steady equilibrium solves ``residual(q, 0, 0) = Q`` of the assembled beam equations
(``rotorelastic.beam.model.assemble``; the seed paper's Eq. 8 with q' = q'' = 0) by
Newton–Raphson with the exact tangent (the Hessian of strain energy minus the
centrifugal part of the kinetic energy), with backtracking on the residual norm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lu_factor, lu_solve
from scipy.linalg.lapack import dgbtrf, dgbtrs

from rotorelastic.beam.model import Blade, BladeModel, assemble, discretize, formed
from rotorelastic.errors import SolutionError


@dataclass(frozen=True, eq=False)
class SteadyState:
    """Steady deflection of a blade at a rotor speed.

    Attributes
    ----------
    model : BladeModel
    q : ndarray (n_dof,)
        Free DOF of the equilibrium (nondimensional, by R; slopes and phi in rad).
    rotor_speed : float
        Rotor speed (rad/s).
    iterations : int
        Newton iterations taken.
    residual_norm : float
        Max-norm of the residual at ``q`` (by m0 Omega_ref^2 R^2).
    """

    model: BladeModel
    q: NDArray[np.float64]
    rotor_speed: float
    iterations: int
    residual_norm: float

    def tip(self) -> dict[str, float]:
        """Tip displacements u, v, w (m) and elastic twist phi (rad)."""
        fields = self.model.nodal_fields(self.q)
        R = self.model.scales.length
        return {
            "u": float(fields["u"][-1] * R),
            "v": float(fields["v"][-1] * R),
            "w": float(fields["w"][-1] * R),
            "phi": float(fields["phi"][-1]),
        }


def as_model(blade: Blade | BladeModel) -> BladeModel:
    """The discretized model of a blade (a model passes through)."""
    return blade if isinstance(blade, BladeModel) else discretize(blade)


def _bandwidths(pattern: NDArray) -> tuple[int, int]:
    """Lower and upper bandwidths of a nonzero pattern (n, n)."""
    rows, cols = np.nonzero(pattern)
    return (int(max(0, np.max(rows - cols, initial=0))),
            int(max(0, np.max(cols - rows, initial=0))))


def tangent_solver(a: NDArray):
    """``b -> a^-1 b`` for a tangent stiffness ``a`` (n, n) or a batch (..., n, n).

    The matrix is factored once. The beam's tangent is banded (each DOF couples only to
    the DOF of its two elements), so it is factored in band storage, O(n b^2) instead of
    O(n^3) (LAPACK gbtrf, partial pivoting); a batch is factored as one block-diagonal
    band matrix, its blocks stacked along the diagonal (no row of one block has an entry
    in another's columns, so neither the pivoting nor the fill-in crosses a block).
    Without a narrow band, a single matrix is LU-factored densely and a batch is solved
    with NumPy's dense solve.

    Raises
    ------
    numpy.linalg.LinAlgError
        Where a matrix of the batch is singular.
    """
    n = a.shape[-1]
    stack = a.reshape(-1, n, n)
    lower, upper = _bandwidths(np.any(stack != 0, axis=0))
    if 4 * (lower + upper + 1) > n:
        if a.ndim != 2:
            return lambda b: np.linalg.solve(a, b[..., None])[..., 0]
        lu = lu_factor(a, check_finite=False)
        return lambda b: lu_solve(lu, b, check_finite=False)
    count = stack.shape[0]
    band = np.zeros((2 * lower + upper + 1, count, n))  # gbtrf storage, fill-in rows first
    for k in range(-lower, upper + 1):
        band[lower + upper - k, :, max(k, 0) : n + min(k, 0)] = np.diagonal(stack, k, -2, -1)
    factor, pivots, info = dgbtrf(band.reshape(band.shape[0], count * n), lower, upper)
    if info > 0:
        raise np.linalg.LinAlgError("singular tangent stiffness")

    def solve(b: NDArray) -> NDArray:
        rhs = np.asarray(b, dtype=float)
        x, _ = dgbtrs(factor, lower, upper, rhs.reshape(count * n, -1), pivots)
        return x.reshape(rhs.shape)

    return solve


def newton(
    model: BladeModel,
    rotor_speed: NDArray | float | None,
    load: NDArray | None = None,
    q0: NDArray | None = None,
    tol: float = 1e-10,
    max_iter: int = 30,
) -> tuple[NDArray, int, NDArray]:
    """Batched Newton–Raphson for the steady state at one or several rotor speeds.

    Parameters
    ----------
    model : BladeModel
    rotor_speed : float or ndarray (B,) or None
        Rotor speeds (rad/s); None is the nominal speed.
    load : ndarray (..., n_dof), optional
        Generalized external load.
    q0 : ndarray (..., n_dof), optional
        Starting point (zero by default).
    tol : float
        Convergence on the max-norm of the Newton step relative to max(1, |q|) and of
        the residual relative to the largest tangent diagonal.
    max_iter : int

    Returns
    -------
    q : ndarray (..., n_dof)
    iterations : int
    residual_norm : ndarray (...)
    """
    omega = model.rotor_speed_ratio(rotor_speed)
    batch = np.shape(omega)
    q = np.zeros((*batch, model.n_dof)) if q0 is None else np.array(q0, dtype=float)
    q = np.broadcast_to(q, (*batch, model.n_dof)).copy()
    speed = None if rotor_speed is None else np.asarray(rotor_speed, dtype=float)
    axial = np.array([name == "u" for name in model.dof_fields])
    sub = np.ix_(axial, axial)

    def residual_at(x: NDArray) -> NDArray:
        return assemble(model, x, rotor_speed=speed, load=load, rates=False,
                        tangents=False).residual

    def axial_relax(x: NDArray, sweeps: int = 2) -> NDArray:
        """Solve the axial DOF alone (Newton on the axial rows) from x. The axial rows
        are linear in the axial DOF (the tension EA (u' + (v'^2 + w'^2) / 2) and the
        centrifugal load are), so the axial tangent is formed once and the later sweeps
        only remove round-off."""
        x = x.copy()
        sys_ = assemble(model, x, rotor_speed=speed, load=load, rates=False)
        solve_uu = tangent_solver(formed(sys_.stiffness)[..., sub[0], sub[1]])
        residual = sys_.residual
        for sweep in range(sweeps):
            if sweep:
                residual = residual_at(x)
            x[..., axial] += solve_uu(-residual[..., axial])
        return x

    if q0 is None:
        # Predictor: establish the centrifugal tension first, solving for the axial DOF
        # alone. At q = 0 the tangent has no tension, and a full Newton step would
        # deflect a soft blade by the order of its length.
        q = axial_relax(q)
    norm = np.full(batch, np.inf)
    for iteration in range(1, max_iter + 1):
        # the tangent at the accepted point; the trial points of the line search need
        # only their residual
        system = assemble(model, q, rotor_speed=speed, load=load, rates=False)
        tangent = formed(system.stiffness)
        solve = tangent_solver(tangent)
        step = solve(-system.residual)
        step_norm = np.max(np.abs(step), axis=-1)
        stiff = np.max(np.abs(np.diagonal(tangent, axis1=-2, axis2=-1)), axis=-1)
        # round-off level of the residual: |K| |q| times a few machine epsilons
        floor = 1e-14 * stiff * np.maximum(np.max(np.abs(q), axis=-1), 1e-6)
        scale = 1.0
        for attempt in range(24):
            trial = q + scale * step
            if attempt % 2:
                # A stiff axial rigidity makes the bending part of a step stretch the blade
                # by w'^2 / 2 at a cost of EA: relax the axial DOF before judging the step.
                trial = axial_relax(trial, 1)
            trial_residual = residual_at(trial)
            trial_norm = np.max(np.abs(trial_residual), axis=-1)
            # natural monotonicity test (Deuflhard): the next Newton step, measured with
            # the current tangent, must be shorter than this one
            simplified = solve(-trial_residual)
            simplified_norm = np.max(np.abs(simplified), axis=-1)
            ok = (simplified_norm <= (1 - scale / 4) * step_norm) | (trial_norm <= floor)
            if np.all(ok | (step_norm == 0)):
                break
            if attempt % 2:
                scale /= 2
        q, norm = trial, trial_norm
        small_step = np.max(np.abs(scale * step), axis=-1) <= tol * np.maximum(
            1.0, np.max(np.abs(q), axis=-1)
        )
        if np.all(small_step | (norm <= floor)):
            return q, iteration, norm
    raise SolutionError(
        f"steady state did not converge in {max_iter} Newton iterations "
        f"(residual {np.max(norm):.3g})",
        last=q,
    )


def steady_state(
    blade: Blade | BladeModel,
    rotor_speed: float | None = None,
    *,
    load: NDArray | None = None,
    tol: float = 1e-10,
    max_iter: int = 30,
) -> SteadyState:
    """Nonlinear steady deflection of a blade under centrifugal and given loads.

    Parameters
    ----------
    blade : Blade or BladeModel
    rotor_speed : float, optional
        Rotor speed (rad/s); the blade's nominal speed by default; 0 gives the
        nonrotating blade.
    load : ndarray (n_dof,), optional
        Generalized external load (``beam.model.generalized_load``), by
        m0 Omega_ref^2 R^2.
    tol, max_iter
        Newton tolerance and iteration limit (see :func:`newton`).

    Returns
    -------
    SteadyState

    Raises
    ------
    SolutionError
        If Newton–Raphson does not converge.
    """
    model = as_model(blade)
    speed = model.scales.rotor_speed if rotor_speed is None else float(rotor_speed)
    q, iterations, norm = newton(model, speed, load=load, tol=tol, max_iter=max_iter)
    return SteadyState(model, q, speed, iterations, float(norm))
