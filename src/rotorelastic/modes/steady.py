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
from scipy.linalg.lapack import dgbtrf, dgbtrs, dgetrf, dgetrs

from rotorelastic.beam.model import (
    BeamSystem,
    Blade,
    BladeModel,
    assemble,
    axial_residual,
    discretize,
    formed,
)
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


def structural_bandwidth(model: BladeModel) -> int:
    """Half-bandwidth of the pattern of the assembled stiffness and mass matrices.

    The largest distance between two free DOF of one element: each element couples only
    its own DOF, the concentrated masses sit in elements, the root springs are diagonal
    and a coupling pitch link joins DOF of the root node alone, so every entry of the
    stiffness and the mass of ``rotorelastic.beam.model.assemble`` farther from the
    diagonal is zero (and of the damping, without a structural damping matrix).
    """
    e = model.element_dofs
    free = e >= 0
    rows = np.any(free, axis=1)
    hi = np.max(np.where(free, e, -1), axis=1)
    lo = np.min(np.where(free, e, model.n_dof), axis=1)
    return int(np.max(hi[rows] - lo[rows], initial=0))


def bandwidths(a: NDArray, bound: int | None = None) -> tuple[int, int]:
    """Lower and upper bandwidths of the nonzero pattern of a matrix or a batch (..., n, n).

    With ``bound``, a bandwidth the pattern is known not to exceed (e.g.
    :func:`structural_bandwidth`), only the diagonals inside it are looked at, from the
    outside in, instead of every entry of the batch.
    """
    n = a.shape[-1]
    if bound is None:
        pattern = a != 0
        if a.ndim > 2:
            pattern = np.any(pattern.reshape(-1, n, n), axis=0)
        rows, cols = np.nonzero(pattern)
        return (int(max(0, np.max(rows - cols, initial=0))),
                int(max(0, np.max(cols - rows, initial=0))))

    def inward(sign: int) -> int:
        for d in range(min(bound, n - 1), 0, -1):
            if np.any(np.diagonal(a, sign * d, -2, -1)):
                return d
        return 0

    return inward(-1), inward(1)


def tangent_solver(a: NDArray, bandwidth: int | None = None):
    """``b -> a^-1 b`` for a tangent stiffness ``a`` (n, n) or a batch (..., n, n).

    The matrix is factored once. The beam's tangent is banded (each DOF couples only to
    the DOF of its two elements), so it is factored in band storage, O(n b^2) instead of
    O(n^3) (LAPACK gbtrf, partial pivoting); a batch is factored as one block-diagonal
    band matrix, its blocks stacked along the diagonal (no row of one block has an entry
    in another's columns, so neither the pivoting nor the fill-in crosses a block).
    Where the band is too wide to save work (the band factor's 2 n l (l + u + 1) flops
    above the dense 2 n^3 / 3), each matrix is LU-factored densely. ``bandwidth`` bounds
    the band where it is known (see :func:`bandwidths`).

    Raises
    ------
    numpy.linalg.LinAlgError
        Where a matrix of the batch is singular.
    """
    n = a.shape[-1]
    stack = a.reshape(-1, n, n)
    lower, upper = bandwidths(stack, bandwidth)
    count = stack.shape[0]
    if 3 * lower * (lower + upper + 1) >= n * n:
        factors = [dgetrf(x)[:3] for x in stack]
        if any(info > 0 for *_, info in factors):
            raise np.linalg.LinAlgError("singular tangent stiffness")

        def solve_dense(b: NDArray) -> NDArray:
            rhs = np.asarray(b, dtype=float)
            flat = np.broadcast_to(rhs, (*a.shape[:-2], *rhs.shape[a.ndim - 2 :]))
            flat = flat.reshape(count, n, -1)
            x = np.stack([dgetrs(lu, piv, r)[0]
                          for (lu, piv, _), r in zip(factors, flat, strict=True)])
            return x.reshape(rhs.shape)

        return solve_dense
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


ROUNDOFF_STEP = 1e-12
"""Newton stops at a point from which its step is below ``ROUNDOFF_STEP |q|`` (max-norms)
at every speed: the point is the solution to round-off (the step is the round-off of the
residual, e.g. of the axial predictor's solve, through the tangent), and the tangents
formed there are the solution's."""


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
        the residual relative to the largest tangent diagonal; a point from which the
        step is below ``ROUNDOFF_STEP`` |q| is the solution itself.
    max_iter : int

    Returns
    -------
    q : ndarray (..., n_dof)
    iterations : int
    residual_norm : ndarray (...)
    """
    q, iterations, norm, _ = newton_system(model, rotor_speed, load, q0, tol, max_iter)
    return q, iterations, norm


def _axial_predictor(model: BladeModel, batch: tuple[int, ...], speed: NDArray | None,
                     load: NDArray | None) -> tuple[NDArray, bool]:
    """The start of Newton from q = 0: the axial DOF alone solved, the others at zero.

    At q = 0 the tangent has no tension, and a full Newton step would deflect a soft
    blade by the order of its length; the centrifugal tension is established first. The
    axial rows are linear in the axial DOF (the tension EA (u' + (v'^2 + w'^2) / 2) and
    the centrifugal load are), so one solve with the axial tangent K_uu at q = 0 gives
    them. At q = 0 the residual and the tangent are quadratic in the rotor speed (the
    centrifugal terms, with Omega^2; no rates, so no Coriolis terms): for a batch of
    speeds they are formed at two speeds, 0 and the largest of the batch, Omega_1,
    ``K(Omega) = K(0) + (Omega / Omega_1)^2 (K(Omega_1) - K(0))`` (a factor of at most 1
    on the difference, whose round-off is that of K(0): with the nominal speed in its
    place a batch up to 6 Omega_ref left the solve's round-off at 1e-11 |q|). Where the
    state solves the blade (below), one sweep of iterative refinement with that tangent,
    on the axial residual at the state (``beam.model.axial_residual``), brings the axial
    DOF to the round-off of the residual (about 1e-15 |q| where the solve alone left
    5e-13), so that Newton ends at its first tangent (``ROUNDOFF_STEP``).

    Returns the state and whether the load at q = 0 has no other than axial components
    (a blade whose bending and torsion the centrifugal force does not load: the state is
    then the solution, to the round-off of its axial DOF).
    """
    axial = np.array([name == "u" for name in model.dof_fields])
    q = np.zeros((*batch, model.n_dof))
    omega = np.broadcast_to(model.rotor_speed_ratio(speed), batch)
    top = float(np.max(np.abs(omega), initial=0.0)) or 1.0  # Omega_1 / Omega_ref
    ends = assemble(model, np.zeros(model.n_dof),
                    rotor_speed=np.array([0.0, top * model.scales.rotor_speed]), rates=False)
    k_ends = formed(ends.stiffness)[:, axial][..., axial]
    square = ((omega / top) ** 2)[..., None]
    r_ends = ends.residual[:, axial]
    residual = r_ends[0] + square * (r_ends[1] - r_ends[0])
    k_uu = k_ends[0] + square[..., None] * (k_ends[1] - k_ends[0])
    axial_only = not np.any(ends.residual[:, ~axial])
    if load is not None:
        load = np.asarray(load, dtype=float)
        residual = residual - load[..., axial]
        axial_only = axial_only and not np.any(load[..., ~axial])
    solve = tangent_solver(k_uu)
    q[..., axial] = solve(-residual)
    if axial_only:  # the state is the solution: refined to round-off
        refined = axial_residual(model, q, rotor_speed=speed)
        if load is not None:
            refined = refined - load[..., axial]
        q[..., axial] -= solve(refined)
    return q, axial_only


def newton_system(
    model: BladeModel,
    rotor_speed: NDArray | float | None,
    load: NDArray | None = None,
    q0: NDArray | None = None,
    tol: float = 1e-10,
    max_iter: int = 30,
    *,
    mass: bool = False,
) -> tuple[NDArray, int, NDArray, BeamSystem | None]:
    """:func:`newton`, and the tangents at the solution where they came with it.

    Where Newton stops at the point of its last tangent (the step from there below
    ``ROUNDOFF_STEP`` |q|), the system assembled there is the one at the solution and is
    returned, with the mass matrix where ``mass`` asks for it (the rotating modes need K
    and M there), sparing its assembly again; where it stops after a step, None. The mass
    matrix is formed only with a tangent from which the step is expected to be that
    small: the first, where the axial predictor solves the blade (the centrifugal force
    loads neither bending nor torsion at q = 0), and the next one where the simplified
    step of the line search (the next Newton step measured with the current tangent)
    is.

    Returns
    -------
    q, iterations, residual_norm
        As :func:`newton`.
    system : BeamSystem or None
    """
    omega = model.rotor_speed_ratio(rotor_speed)
    batch = np.shape(omega)
    speed = None if rotor_speed is None else np.asarray(rotor_speed, dtype=float)
    axial = np.array([name == "u" for name in model.dof_fields])
    sub = np.ix_(axial, axial)
    bound = structural_bandwidth(model)

    def residual_at(x: NDArray) -> NDArray:
        return assemble(model, x, rotor_speed=speed, load=load, rates=False,
                        tangents=False).residual

    def axial_relax(x: NDArray) -> NDArray:
        """One Newton step on the axial rows alone from x (they are linear in the axial
        DOF)."""
        x = x.copy()
        sys_ = assemble(model, x, rotor_speed=speed, load=load, rates=False)
        solve_uu = tangent_solver(formed(sys_.stiffness)[..., sub[0], sub[1]])
        x[..., axial] += solve_uu(-sys_.residual[..., axial])
        return x

    with_mass = False
    if q0 is None:
        q, with_mass = _axial_predictor(model, batch, speed, load)
        with_mass = with_mass and mass
    else:
        q = np.broadcast_to(np.array(q0, dtype=float), (*batch, model.n_dof)).copy()
    norm = np.full(batch, np.inf)
    for iteration in range(1, max_iter + 1):
        # the tangent at the accepted point; the trial points of the line search need
        # only their residual
        system = assemble(model, q, rotor_speed=speed, load=load, rates=with_mass,
                          damping=False)
        tangent = formed(system.stiffness)
        solve = tangent_solver(tangent, bound)
        step = solve(-system.residual)
        step_norm = np.max(np.abs(step), axis=-1)
        size = np.max(np.abs(q), axis=-1)
        if np.all(step_norm <= ROUNDOFF_STEP * size):
            # q is the solution to round-off: no step, and the tangents are those there
            norm = np.max(np.abs(system.residual), axis=-1)
            return q, iteration, norm, system if with_mass == mass else None
        stiff = np.max(np.abs(np.diagonal(tangent, axis1=-2, axis2=-1)), axis=-1)
        # round-off level of the residual: |K| |q| times a few machine epsilons
        floor = 1e-14 * stiff * np.maximum(np.max(np.abs(q), axis=-1), 1e-6)
        scale = 1.0
        for attempt in range(24):
            trial = q + scale * step
            if attempt % 2:
                # A stiff axial rigidity makes the bending part of a step stretch the blade
                # by w'^2 / 2 at a cost of EA: relax the axial DOF before judging the step.
                trial = axial_relax(trial)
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
        size = np.max(np.abs(q), axis=-1)
        small_step = np.max(np.abs(scale * step), axis=-1) <= tol * np.maximum(1.0, size)
        if np.all(small_step | (norm <= floor)):
            return q, iteration, norm, None
        # the next step, as the simplified one estimates it, may end the iteration
        with_mass = mass and bool(np.all(simplified_norm <= ROUNDOFF_STEP * size))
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
