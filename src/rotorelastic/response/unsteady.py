"""Periodic equilibrium with Leishman–Beddoes states, and the load correction of a response.

The coupled system of :mod:`rotorelastic.rotor.unsteady` (second-order modal equations and
first-order aerodynamic states) is solved at fixed controls by alternating two
sub-solutions (see ``stability.unsteady`` for the measured reasons of the single step):

1. for the current structural motion r(psi), the aerodynamic states of every station and
   channel are the exact periodic solution of their linear equation x' = -p(psi) x + u(psi)
   (``rotor.unsteady.periodic_states`` on ``aero.grid`` azimuths);
2. the modal equations, the quasi-steady residual plus the load correction
   dg(psi) = g_LB(psi; r, x) - g_QS(psi; r) of that motion (trigonometric interpolation
   from the grid to the time-FE quadrature points), take one Newton step of the time
   finite elements with the quasi-steady tangent Jacobian factorized at the quasi-steady
   solution (a chord step, ``response.timefe.newton_step``), with Anderson mixing of depth
   ``aero.anderson`` on the nodal values.

:func:`unsteady_equilibrium` is that iteration; :func:`load_correction` the LB-minus-QS
loads of a response (on the blade's equations and on the hub loads) that the trim with
unsteady loads iterates on (``trim.unsteady``). :func:`section_loads` is the
``UnsteadyAero`` option of a :class:`~rotorelastic.models.Aerodynamics` choice.

References
----------
Leishman, J. G., Beddoes, T. S., J. American Helicopter Society 34(3), 1989, 3-17.
Walker, H. F., Ni, P., "Anderson acceleration for fixed-point iterations", SIAM J.
Numerical Analysis 49(4), 2011, 1715-1735.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorelastic.aero import LeishmanBeddoes
from rotorelastic.aero.dynamic_stall import StallConstants, StallHistory
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.models import Aerodynamics
from rotorelastic.numerics import anderson
from rotorelastic.response.blade import LoadCorrection, corrected_force, residual_floor
from rotorelastic.response.equilibrium import DEFAULT_MESH, Equilibrium, periodic_equilibrium
from rotorelastic.response.timefe import (
    PeriodicSolution,
    TimeMesh,
    discrete_residual,
    newton_step,
    periodic_response,
)
from rotorelastic.rotor import (
    Controls,
    Flight,
    RotorModel,
    expand,
    hub_loads,
    modal_force,
    root_loads,
)
from rotorelastic.rotor.jacobian import tangent_jacobian
from rotorelastic.rotor.unsteady import (
    UnsteadyAero,
    evaluate_state,
    periodic_states,
    stall_march,
)

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class UnsteadyEquilibrium:
    """Periodic equilibrium of the structure with its aerodynamic states.

    Attributes
    ----------
    controls, flight
        As :class:`~rotorelastic.response.equilibrium.Equilibrium`.
    response : PeriodicSolution
        Modal coordinates r0(psi); its ``residual_history`` holds the time-FE residual
        (infinity norm) of the unsteady equations at each iterate, its
        ``factorization`` the quasi-steady Jacobian the iteration stepped with.
    psi : ndarray (N,)
        Azimuths of the state grid (rad).
    states : ndarray (N, ne, ng, 8)
        Aerodynamic states x0(psi_k).
    iterations : int
        Load-correction iterations.
    change_history : tuple of float
        Max change of the nodal modal coordinates per iteration.
    quasi_steady : Equilibrium
        The quasi-steady equilibrium the iteration started from.
    stall : StallHistory or None
        Periodic separated-flow states on the grid, arrays (N, ne, ng) (dynamic-stall
        option; its ``revolutions`` is the count of the last march).
    """

    controls: Controls
    flight: Flight
    response: PeriodicSolution
    psi: FloatArray
    states: FloatArray
    iterations: int
    change_history: tuple[float, ...]
    quasi_steady: Equilibrium
    stall: StallHistory | None = None


def _trig(values: NDArray):
    """Trigonometric interpolant of equally spaced periodic samples (N, n)."""
    ns = values.shape[0]
    coef = np.fft.rfft(values, axis=0) / ns
    w = np.full(coef.shape[0], 2.0)
    w[0] = 1.0
    if ns % 2 == 0:
        w[-1] = 1.0
    coef = coef * w[:, None]
    k = np.arange(coef.shape[0])

    def f(psi: NDArray) -> NDArray:
        phase = np.exp(1j * np.outer(np.asarray(psi, float), k))
        return (phase @ coef).real

    return f


def _states_for(rotor, aero, controls, flight, psi, sol, state=None):
    """The periodic states of the motion ``sol`` on the azimuths ``psi`` (its expanded
    ``state`` there, if known) and the evaluation; the residuals hold the aerodynamic
    loads alone (-Phi^T Q), whose LB - QS difference is what is asked of them."""
    if state is None:
        r, rd = sol.evaluate(psi)
        state = expand(rotor, controls, psi, r, rd)
    stall = None if aero.stall is None else stall_march(aero)
    ev = evaluate_state(rotor, aero, controls, flight, state, periodic_states,
                        structure=False, stall=stall)
    return ev.states, ev


def unsteady_equilibrium(
    rotor: RotorModel,
    aero: UnsteadyAero,
    controls: Controls,
    flight: Flight,
    mesh: TimeMesh = DEFAULT_MESH,
    quasi_steady: Equilibrium | None = None,
) -> UnsteadyEquilibrium:
    """Periodic response with Leishman–Beddoes states at fixed controls.

    Parameters
    ----------
    rotor : RotorModel
        Its ``aero`` (quasi-steady) supplies the kinematics and the Newton Jacobian.
    aero : UnsteadyAero
    controls, flight
        Operating condition (rad).
    quasi_steady : Equilibrium, optional
        The quasi-steady equilibrium at the same condition to start from.
    """
    if quasi_steady is None:
        quasi_steady = periodic_equilibrium(rotor, controls, flight, mesh)
    start = quasi_steady.response
    same_mesh = start.mesh == mesh
    x = np.array(start.nodal if same_mesh else start.evaluate(mesh.node_times())[0], float)
    g_qs = modal_force(rotor, controls, flight)
    factor = start.factorization if same_mesh else None
    if factor is None:
        # the Jacobian at the quasi-steady solution (converged: one Jacobian, no step)
        factor = periodic_response(rotor.modal_mass, g_qs, mesh,
                                   jacobian=tangent_jacobian(rotor, controls, flight),
                                   initial=x, tol=1e-8, atol=residual_floor(rotor),
                                   final_jacobian=True).factorization
    psi = np.arange(aero.grid) * 2 * np.pi / aero.grid
    history: list[float] = []
    residuals: list[float] = []
    inputs: list[NDArray] = []
    outputs: list[NDArray] = []
    for it in range(1, aero.max_iterations + 1):
        _, ev = _states_for(rotor, aero, controls, flight, psi,
                            PeriodicSolution(mesh, x, True, 0))
        g = corrected_force(g_qs, _trig(ev.residual - ev.quasi_steady_residual))

        residual, _ = discrete_residual(rotor.modal_mass, g, mesh, x)
        residuals.append(float(np.abs(residual).max()))
        if not np.isfinite(residuals[-1]):
            raise SolutionError("unsteady time-FE residual is not finite", tuple(history))
        new = newton_step(rotor.modal_mass, g, mesh, x, factor, residual=residual)
        change = float(np.abs(new - x).max())
        history.append(change)
        if change <= aero.tol * max(1.0, float(np.abs(new).max())):
            sol = PeriodicSolution(mesh, new, True, it, tuple(residuals), factor)
            states, final = _states_for(rotor, aero, controls, flight, psi, sol)
            return UnsteadyEquilibrium(controls, flight, sol, psi, states, it, tuple(history),
                                       quasi_steady, final.stall)
        inputs.append(x.ravel())
        outputs.append(new.ravel())
        x = anderson(inputs[-aero.anderson - 1:],
                      outputs[-aero.anderson - 1:]).reshape(new.shape)
    raise SolutionError(f"unsteady load-correction iteration did not converge "
                        f"(last change {history[-1]:.3g})", tuple(history))


def state_samples(equilibrium: UnsteadyEquilibrium, samples: int):
    """(indices into the state grid, psi, r, r', states) at ``samples`` equally spaced
    azimuths of the equilibrium's state grid; ``samples`` must divide the grid."""
    grid = equilibrium.psi.size
    if samples < 2 or grid % samples:
        raise InputError("samples", samples, f"a divisor of the state grid ({grid})")
    sel = np.arange(samples) * (grid // samples)
    psi = equilibrium.psi[sel]
    r, rd = equilibrium.response.evaluate(psi)
    return sel, psi, r, rd, np.asarray(equilibrium.states[sel], dtype=float)


def correction_values(rotor: RotorModel, aero: UnsteadyAero, controls: Controls,
                      flight: Flight, response: PeriodicSolution) -> NDArray:
    """LB - QS modal force at the ``aero.grid`` azimuths (ravelled), then the six hub
    coefficient differences: the vector the unsteady trim iterates on."""
    psi = np.arange(aero.grid) * 2 * np.pi / aero.grid
    r, rd = response.evaluate(psi)
    state = expand(rotor, controls, psi, r, rd)
    _, ev = _states_for(rotor, aero, controls, flight, psi, response, state)
    lb = hub_loads(rotor, root_loads(rotor, controls, flight, state, sections=ev.sections))
    qs = hub_loads(rotor, root_loads(rotor, controls, flight, state))
    return np.concatenate([(ev.residual - ev.quasi_steady_residual).ravel(),
                           lb.coefficients - qs.coefficients])


def correction_of(values: NDArray, grid: int) -> LoadCorrection:
    """The :class:`LoadCorrection` of a :func:`correction_values` vector (``grid``
    azimuths)."""
    modal = values[:-6].reshape(grid, -1)
    return LoadCorrection(_trig(modal), values[-6:].copy())


def load_correction(rotor: RotorModel, aero: UnsteadyAero, controls: Controls, flight: Flight,
                    response: PeriodicSolution) -> LoadCorrection:
    """The Leishman–Beddoes loads of a response minus the quasi-steady ones.

    With the exact periodic states of the motion on ``aero.grid`` azimuths: the modal
    force difference g_LB - g_QS as a trigonometric interpolant of azimuth, and the
    difference of the hub coefficients, both force summations at the same state so that
    the inertial loads cancel and only the aerodynamic difference remains.
    """
    return correction_of(correction_values(rotor, aero, controls, flight, response), aero.grid)


def unsteady_option(rotor: RotorModel) -> UnsteadyAero:
    """The default unsteady option for a rotor: Leishman–Beddoes on the rotor's airfoil."""
    return UnsteadyAero(LeishmanBeddoes(airfoil=getattr(rotor.aero, "airfoil", None)
                                        or LeishmanBeddoes().airfoil))


def dynamic_stall_option(rotor: RotorModel,
                         constants: StallConstants | None = None) -> UnsteadyAero:
    """The dynamic-stall option for a rotor: Leishman–Beddoes attached flow with the
    separated-flow and dynamic-stall stages (``aero.dynamic_stall``) on the rotor's
    airfoil, NACA 0012 constants (L-B 1989) unless given.

    Raises
    ------
    InputError
        ``unsteady.model.airfoil``: the rotor's airfoil does not stall (an analytic
        airfoil's lift is linear), or changes along the span.
    """
    base = unsteady_option(rotor)
    return UnsteadyAero(base.model, stall=StallConstants() if constants is None else constants)


def section_loads(rotor: RotorModel, aero: Aerodynamics) -> UnsteadyAero | None:
    """The rotor's ``UnsteadyAero`` of a section-load choice (None for quasi-steady)."""
    if aero is Aerodynamics.UNSTEADY:
        return unsteady_option(rotor)
    if aero is Aerodynamics.DYNAMIC_STALL:
        return dynamic_stall_option(rotor)
    return None


__all__ = [
    "UnsteadyEquilibrium",
    "correction_of",
    "correction_values",
    "dynamic_stall_option",
    "load_correction",
    "section_loads",
    "state_samples",
    "unsteady_equilibrium",
    "unsteady_option",
]
