"""The trimmed equilibrium's first-order change with a model parameter (implicit function
theorem), for total derivatives of the stability through the trim.

At a converged Newton trim the blade's time-FE equations F(q, x, p) = 0 and the trim
residual R(q, x, p) = 0 hold together (q the nodal modal response, x the trim variables,
p a model parameter). Their total differential gives the trimmed equilibrium's change

    dx/dp = -J^-1 (dR/dp),    J = dR/dx,

with every derivative the total one through the blade response, dq = -F_q^-1 (F_x dx +
F_p dp). Both are formed as in the trim's own Jacobian (``trim.solver``): the residual of
the linear blade response, one Newton step of the time-FE equations from the converged
response on its time-FE Jacobian factorized there, for a perturbed trim variable or a
perturbed rotor. From a converged response that step is the perturbed response to second
order in the step, and its error is even in the step, so central differences of it are
exact to second order. J and dR/dp are central differences of it; the perturbed
equilibria at +-h are the linear responses to (p +- h, x +- h dx/dp). No trim is solved
again: per parameter, four linear responses (one modal-force evaluation each) and one
solve with J, instead of the two converged trims of a re-trimmed difference
(``stability.sensitivity.retrimmed_sensitivity``).

The modal basis, the steady state q0 and the modal mass of the perturbed rotor are the
caller's (``stability.sensitivity``'s parameters keep the basis). Only the quasi-steady
Newton trim with a steady inflow (Drees, uniform momentum, Pitt–Peters steady) is covered:
the trims iterated around it (Leishman–Beddoes load correction, Peters–He inflow) carry
an outer iteration whose own derivative this does not form.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.models import SteadyInflow
from rotorelastic.response.blade import blade_response
from rotorelastic.response.equilibrium import Equilibrium
from rotorelastic.rotor import RotorModel
from rotorelastic.trim.api import resolve_target
from rotorelastic.trim.solver import TrimSettings, TrimSolution, _Problem

CENTRAL_STEP = 1e-5
"""Central-difference step of the trim Jacobian (rad; C_T scaled by C_W): the second-order
truncation at this step is ~1e-10 of the columns, the rounding ~1e-11."""


@dataclass(frozen=True)
class TrimTangent:
    """The trimmed equilibrium moved by +-h along one parameter.

    Attributes
    ----------
    ahead, behind : Equilibrium
        The equilibria of the rotors at p + h and p - h, to first order (their difference
        over 2h is d(equilibrium)/dp to second order).
    variables : ndarray (n_variables,)
        dx/dp, the trim variables' derivative in ``TrimSolution.variable_names`` order.
    """

    ahead: Equilibrium
    behind: Equilibrium
    variables: NDArray[np.float64]


class _Linear:
    """The trim residual of the linear blade response of one rotor about the converged
    response of the nominal one."""

    def __init__(self, rotor: RotorModel, solution: TrimSolution, settings: TrimSettings,
                 nodal: NDArray, factor) -> None:
        if solution.condition is None or solution.target is None:
            raise InputError("solution", "a trim without its condition",
                             "a trim from trim.trim")
        models = solution.models
        if models.aero.has_states or models.inflow is SteadyInflow.PETERS_HE:
            raise InputError("models", models.describe(),
                             "the quasi-steady Newton trim with a steady inflow (Drees, "
                             "uniform momentum, Pitt–Peters steady): the derivative of an "
                             "iteration of trims is not formed")
        target = resolve_target(rotor, solution.condition, solution.target)
        self.problem = _Problem(rotor, solution.condition.advance_ratio, target, settings,
                                models.inflow.model())
        self.problem.nodal, self.problem.factor = nodal, factor
        self.problem.x_nodal = solution.variable_history[-1].copy()

    def residual(self, x: NDArray) -> NDArray:
        return self.problem.linear(x).residual

    def equilibrium(self, x: NDArray) -> Equilibrium:
        ev = self.problem.linear(x)
        r = ev.response
        return Equilibrium(r.controls, r.flight, r.solution,
                           np.asarray(ev.hub.coefficients, float))


def trim_tangents(
    rotor: RotorModel,
    solution: TrimSolution,
    perturbed: Sequence[tuple[RotorModel, RotorModel, float]],
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
) -> list[TrimTangent]:
    """The trimmed equilibrium's change with each parameter (the module docstring).

    Parameters
    ----------
    rotor : RotorModel
        The rotor ``solution`` was trimmed with.
    solution : TrimSolution
        A converged quasi-steady Newton trim (``trim.trim``) of ``rotor``.
    perturbed : sequence of (rotor_ahead, rotor_behind, h)
        Per parameter, the rotor at p + h and at p - h (same modal layout).
    settings : TrimSettings
        Those of the trim (its time mesh and force-summation azimuths).

    Returns
    -------
    list of TrimTangent
    """
    if not solution.converged:
        raise InputError("solution", "an unconverged trim", "a converged trim")
    x = solution.variable_history[-1].copy()
    resp = solution.response
    # the time-FE Jacobian factorized at the converged response itself
    fresh = blade_response(rotor, resp.controls, resp.flight, settings.mesh,
                           initial=resp.solution.nodal, tol=settings.response_tol,
                           final_jacobian=True)
    nodal, factor = fresh.solution.nodal, fresh.solution.factorization
    nominal = _Linear(rotor, solution, settings, nodal, factor)
    n = len(x)
    jac = np.empty((n, n))
    for k in range(n):
        e = np.zeros(n)
        e[k] = CENTRAL_STEP
        jac[:, k] = (nominal.residual(x + e) - nominal.residual(x - e)) / (2 * CENTRAL_STEP)
    if not np.isfinite(jac).all() or np.linalg.cond(jac) > 1e12:
        raise InputError("solution", "a singular trim Jacobian",
                         "a trim whose controls all act on its equilibrium")
    inverse = np.linalg.inv(jac)
    out = []
    for ahead_rotor, behind_rotor, h in perturbed:
        ahead = _Linear(ahead_rotor, solution, settings, nodal, factor)
        behind = _Linear(behind_rotor, solution, settings, nodal, factor)
        dx = -inverse @ ((ahead.residual(x) - behind.residual(x)) / (2 * h))
        out.append(TrimTangent(ahead.equilibrium(x + h * dx), behind.equilibrium(x - h * dx),
                               dx))
    return out


__all__ = ["CENTRAL_STEP", "TrimTangent", "trim_tangents"]
