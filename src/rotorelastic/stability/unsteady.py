"""Periodic equilibrium and linearization with Leishman–Beddoes states (unsteady option).

Periodic response (load-correction iteration). The coupled system of
:mod:`rotorelastic.rotor.unsteady` — second-order modal equations and first-order
aerodynamic states — is solved by alternating two sub-solutions:

1. for the current structural motion r(psi), the aerodynamic states of every station
   and channel are the *exact* periodic solution of their linear equation
   x' = -p(psi) x + u(psi) (``rotor.unsteady.periodic_states`` on ``aero.grid`` azimuths);
2. the modal equations, the quasi-steady residual plus the load correction
   dg(psi) = g_LB(psi; r, x) - g_QS(psi; r) of that motion (trigonometric interpolation
   from the grid to the time-FE quadrature points), take one Newton step of the time
   finite elements with the quasi-steady tangent Jacobian factorized at the
   quasi-steady solution (a chord step, ``response.timefe.newton_step``).

At the fixed point the structure satisfies Mbar r'' + g_LB(r, x(r)) = 0 (the time-FE
residual with the correction of its own motion vanishes). The quasi-steady Jacobian is
the zero-frequency limit of the unsteady one, so the iteration contracts (the first,
plain, iteration measured 3x on the full-scale rotor at mu = 0.35, 6x on the model rotor
at mu = 0.3); Anderson mixing of depth ``aero.anderson`` (Walker & Ni 2011) on the nodal
values accelerates it.

Why one step and not a converged inner solve. Solving step 2 to convergence for each
correction (as this module did before) asks for a root of Mbar r'' + g_QS(r) + dg(psi),
an equation that is not the one of the answer and need not have a root: the analytic
airfoil's lift, linear up to |alpha| = 90 deg, changes sign there (C81 convention; c_l
jumps by a pi ~ 18), so the quasi-steady residual jumps where a quadrature point
crosses 90 deg, while the Leishman–Beddoes lift (linear in the angle of the airfoil
that meets the air) does not jump there. Measured (full-scale rotor, negative pitch-lag
layup, mu = 0.35, C_T/sigma = 0.10): the first inner solve drove the quadrature point at
psi = 238 deg, r = 0.28 (reversed flow, U = 0.027) to 90.03 deg and Newton alternated
across the jump (residual 7.98e-6 for 27 iterations, 5.5e4 times the 1.44e-10 asked;
iterates 2.4e-6 apart). The fixed point lies 1.4 deg from the jump and the single-step
iteration reaches it in 10 iterations. Where the nested iteration converges the two
agree to the tolerance (8e-7 at C_T/sigma = 0.08, same iteration count) and the single
step costs less (no inner Newton iterations: 1.1 s instead of 3.2 s there; model rotor
at mu = 0.3: 0.84 s, 5 iterations, instead of 1.3 s, 4 iterations).

What remains. A fixed point with a quadrature point on such a jump has no exact root
either; there the changes stall at the size of the two-cycle (2.4e-6 in the case
above, below the default ``aero.tol`` = 1e-5) and a smaller ``aero.tol`` fails with
the change history. The Leishman–Beddoes lift has its own jump, at U_T = 0 (by a pi
as well: the mirrored angle jumps by pi; the quasi-steady lift is continuous there),
met the same way. Both come from lift that stays linear through 90 deg; a C81 table is
continuous there. Measured on one section (r = 0.28, psi = 270 deg, theta = 15 deg):
across |alpha| = 90 deg in reversed flow c_l (QS) 9.00 -> -9.00, c_l (LB) 9.00 -> 9.00;
across U_T = 0, c_l (QS) -7.50 -> -7.50, c_l (LB) -7.50 -> 10.50.

Linearization. About the periodic solution (r0, x0) the perturbation obeys

    d/dpsi [dr, dr', dx] = [[0, I, 0],
                            [-Mbar^-1 K, -Mbar^-1 C, -Mbar^-1 G_x],
                            [B_r, B_rd, -diag(p)]] [dr, dr', dx]

of size 2n + 8 n_s, with K, C = dg/dr, dg/dr' at frozen states and B_r, B_rd = dx'/dr,
dx'/dr' (forward differences of the coupled residual in the modal directions, the
condensed axial DOF re-solved as in ``rotor.modal_jacobian``), and G_x = dg/dx and
-diag(p) exact (the loads and the state equation are linear in x). This is the
seed paper's Eq. (11) with the aerodynamic states appended; the Floquet and
constant-coefficient analyses of :mod:`rotorelastic.stability.analysis` take it as is
(aerodynamic modes are labelled ``aero``).

Dynamic stall (``aero.stall`` set). The equilibrium and the trim are the same
iterations: each load correction is the dynamic-stall loads of the current motion (the
separated-flow states marched to their periodic solution for it) minus the quasi-steady
ones, so :func:`unsteady_trim` (or :func:`dynamic_stall_trim`) trims with them,
propulsive or wind tunnel. The linearization freezes the separated-flow states
(C_N', f'', alpha'', C_N^V, tau_v) at their periodic values along the equilibrium
(``UnsteadyEquilibrium.stall``): the perturbation moves the attached-flow states and the
section motion, and sees the equilibrium's Kirchhoff factor K_N(f''_0) on the
circulatory lift (effective lift slope C_Lalpha K_N), the frozen centre of pressure and
vortex, and the suction loss of the frozen f''_0. So the Floquet system keeps the size
2n + n_aero of the attached option; the switching of leading-edge separation and the
separation-point lag (T_f ~ 3 semichords, well below a lag period of some hundred
semichords) do not respond to the perturbation. With the flow attached everywhere the
linear system is the attached one to round-off (tested).

References
----------
Leishman, J. G., Beddoes, T. S., J. American Helicopter Society 34(3), 1989, 3-17.
Leishman, J. G., Nguyen, K. Q., AIAA Journal 28(5), 1990, 836-844.
Panda, B., Chopra, I., Vertica 11(1/2), 1987, 187-209.
Peters, D. A., Hohenemser, K. H., J. American Helicopter Society 16(2), 1971, 25-33.
Walker, H. F., Ni, P., "Anderson acceleration for fixed-point iterations", SIAM J.
Numerical Analysis 49(4), 2011, 1715-1735.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rotorelastic.aero import LeishmanBeddoes
from rotorelastic.aero.dynamic_stall import StallConstants, StallHistory
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.numerics import anderson
from rotorelastic.response.blade import corrected_force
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
from rotorelastic.rotor.unsteady import (
    UnsteadyAero,
    aero_state_count,
    aero_state_jacobians,
    periodic_states,
    stall_march,
    tangent_unsteady_jacobian,
    unsteady_loads,
)
from rotorelastic.stability.equilibrium import DEFAULT_MESH, Equilibrium, periodic_equilibrium
from rotorelastic.stability.linearize import (
    PeriodicLinearSystem,
    system_from_matrices,
    tangent_jacobian,
)
from rotorelastic.trim import (
    LoadCorrection,
    PropulsiveTrim,
    TrimSettings,
    TrimSolution,
    WindTunnelTrim,
)
from rotorelastic.trim import trim as trim_rotor

if TYPE_CHECKING:
    from rotorelastic.stability.analysis import StabilityMethod, StabilityResult

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class UnsteadyEquilibrium:
    """Periodic equilibrium of the structure with its aerodynamic states.

    Attributes
    ----------
    controls, flight
        As :class:`~rotorelastic.stability.equilibrium.Equilibrium`.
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


def _states_for(rotor, aero, controls, flight, psi, sol):
    r, rd = sol.evaluate(psi)
    stall = None if aero.stall is None else stall_march(aero)
    ev = unsteady_loads(rotor, aero, controls, flight, psi, r, rd, periodic_states, stall=stall)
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
                                   initial=x, tol=1e-8, atol=1e-11,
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


def unsteady_jacobian(rotor: RotorModel, aero: UnsteadyAero, controls: Controls,
                      flight: Flight, psi: NDArray, r: NDArray, rd: NDArray,
                      states: NDArray, step: float = 1e-7, tangent: bool = True,
                      stall: StallHistory | None = None):
    """K, C (nq, n, n), G_x (nq, n, na), B_r, B_rd (nq, na, n), poles (nq, na).

    See the module docstring. ``tangent=True`` (default): exact structural tangents and
    differences of the aerodynamics in the tangent directions
    (``rotor.unsteady.tangent_unsteady_jacobian``); False: differences of the whole
    coupled residual with the axial DOF re-solved, as ``rotor.modal_jacobian`` (the
    reference; ``tests/verification/test_unsteady_jacobian.py`` compares them).
    ``stall``: the separated-flow states at the instants, frozen (dynamic stall).
    """
    psi = np.atleast_1d(np.asarray(psi, float))
    nq, n = r.shape
    base = unsteady_loads(rotor, aero, controls, flight, psi, r, rd, states, stall=stall)
    if tangent:
        k, c, b_r, b_rd = tangent_unsteady_jacobian(rotor, aero, controls, flight, psi, r, rd,
                                                    states, stall=stall)
        poles, g_x = aero_state_jacobians(rotor, base, aero, controls, flight, psi, r, rd,
                                          states, stall=stall)
        return k, c, g_x, b_r, b_rd, poles
    eye = np.eye(n) * step
    rr = np.concatenate([r[:, None, :] + eye, np.repeat(r[:, None, :], n, axis=1)], axis=1)
    rrd = np.concatenate([np.repeat(rd[:, None, :], n, axis=1), rd[:, None, :] + eye], axis=1)
    pp = np.repeat(psi[:, None], 2 * n, axis=1).ravel()
    xx = np.repeat(states[:, None], 2 * n, axis=1).reshape(nq * 2 * n, *states.shape[1:])
    guess = np.repeat(base.axial[:, None], 2 * n, axis=1).reshape(nq * 2 * n, -1)
    frozen = None if stall is None else stall.take(np.repeat(np.arange(nq), 2 * n))
    pert = unsteady_loads(rotor, aero, controls, flight, pp, rr.reshape(-1, n),
                          rrd.reshape(-1, n), xx, axial_guess=guess, stall=frozen)
    dg = (pert.residual.reshape(nq, 2 * n, n) - base.residual[:, None]) / step
    na = aero_state_count(rotor, aero)
    dx = (pert.state_rate.reshape(nq, 2 * n, na) - base.state_rate.reshape(nq, 1, na)) / step
    k = np.transpose(dg[:, :n], (0, 2, 1))
    c = np.transpose(dg[:, n:], (0, 2, 1))
    b_r = np.transpose(dx[:, :n], (0, 2, 1))
    b_rd = np.transpose(dx[:, n:], (0, 2, 1))
    poles, g_x = aero_state_jacobians(rotor, base, aero, controls, flight, psi, r, rd, states,
                                      stall=stall)
    return k, c, g_x, b_r, b_rd, poles


STATE_SCALE = 1e-3
"""Scale s of the aerodynamic states in the first-order system (x_sys = s x).

A similarity transform: eigenvalues do not change. It keeps the structural part of a
structural mode's eigenvector dominant (288 aerodynamic components of size ~ the angle
of attack per unit modal coordinate would otherwise outweigh it), so that the mode labels
of ``stability.analysis`` name structural modes as in the quasi-steady analysis."""


def unsteady_first_order(mass, k, c, g_x, b_r, b_rd, poles,
                         state_scale: float = STATE_SCALE) -> FloatArray:
    """The first-order matrices (nq, 2n + na, 2n + na) of the module docstring.

    The aerodynamic states enter scaled by ``state_scale`` (see :data:`STATE_SCALE`).
    """
    nq, n, _ = k.shape
    na = poles.shape[1]
    size = 2 * n + na
    a = np.zeros((nq, size, size))
    minv = np.linalg.inv(mass)
    a[:, :n, n:2 * n] = np.eye(n)
    a[:, n:2 * n, :n] = -minv @ k
    a[:, n:2 * n, n:2 * n] = -minv @ c
    a[:, n:2 * n, 2 * n:] = -minv @ g_x / state_scale
    a[:, 2 * n:, :n] = state_scale * b_r
    a[:, 2 * n:, n:2 * n] = state_scale * b_rd
    idx = np.arange(na)
    a[:, 2 * n + idx, 2 * n + idx] = -poles
    return a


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


def linearize_unsteady(rotor: RotorModel, aero: UnsteadyAero,
                       equilibrium: UnsteadyEquilibrium,
                       samples: int = 72) -> PeriodicLinearSystem:
    """Perturbation system with the aerodynamic states, size 2n + 8 n_stations.

    ``samples`` must divide ``aero.grid`` (the states are known on that grid).
    """
    sel, psi, r, rd, x = state_samples(equilibrium, samples)
    stall = None if equilibrium.stall is None else equilibrium.stall.take(sel)
    if aero.stall is not None and stall is None:
        raise InputError("equilibrium.stall", None,
                         "an equilibrium solved with the dynamic-stall option")
    parts = unsteady_jacobian(rotor, aero, equilibrium.controls, equilibrium.flight,
                              psi, r, rd, x, stall=stall)
    a = unsteady_first_order(rotor.modal_mass, *parts)
    return system_from_matrices(rotor, psi, a)


def _correction_values(rotor: RotorModel, aero: UnsteadyAero, controls: Controls,
                       flight: Flight, response: PeriodicSolution) -> NDArray:
    """LB - QS modal force at the ``aero.grid`` azimuths (ravelled), then the six hub
    coefficient differences: the vector the unsteady trim iterates on."""
    psi = np.arange(aero.grid) * 2 * np.pi / aero.grid
    _, ev = _states_for(rotor, aero, controls, flight, psi, response)
    r, rd = response.evaluate(psi)
    state = expand(rotor, controls, psi, r, rd, axial_guess=ev.axial)
    lb = hub_loads(rotor, root_loads(rotor, controls, flight, state, sections=ev.sections))
    qs = hub_loads(rotor, root_loads(rotor, controls, flight, state))
    return np.concatenate([(ev.residual - ev.quasi_steady_residual).ravel(),
                           lb.coefficients - qs.coefficients])


def _correction(values: NDArray, grid: int) -> LoadCorrection:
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
    return _correction(_correction_values(rotor, aero, controls, flight, response), aero.grid)


@dataclass(frozen=True, eq=False)
class UnsteadyTrim:
    """A trim with the Leishman–Beddoes loads (frozen result of :func:`unsteady_trim`).

    Attributes
    ----------
    solution : TrimSolution
        The trim whose blade response and hub loads carry the load correction of its own
        response (the quasi-steady loads plus LB - QS).
    quasi_steady : TrimSolution
        The quasi-steady trim the iteration started from.
    correction : LoadCorrection
        The last correction.
    iterations : int
    change_history : tuple of float
        Largest change of the trim variables per iteration (rad; C_T / C_W).
    """

    solution: TrimSolution
    quasi_steady: TrimSolution
    correction: LoadCorrection
    iterations: int
    change_history: tuple[float, ...]


def unsteady_trim(
    rotor: RotorModel,
    aero: UnsteadyAero,
    advance_ratio: float,
    target: PropulsiveTrim | WindTunnelTrim,
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
    initial: NDArray | None = None,
    tol: float = 1e-6,
    max_iterations: int = 30,
) -> UnsteadyTrim:
    """Trim with unsteady (Leishman–Beddoes) aerodynamics by load correction.

    The quasi-steady trim, then trims with the correction (``load_correction``: LB minus
    QS loads, on the blade's equations and on the hub loads) of the previous trim's
    response held fixed (Anderson mixing of the corrections, depth ``aero.anderson``),
    until the trim variables change by less than ``tol``. At the
    fixed point the trimmed response satisfies the blade equations with the LB loads of
    its own motion and the vehicle (or the balance) is in equilibrium with the LB hub
    loads. The inflow is built with the thrust as before (Drees by default).

    Raises
    ------
    SolutionError
        If the iteration does not settle in ``max_iterations``; a ``TrimError`` of an
        inner trim as it is.
    """
    qs = trim_rotor(rotor, advance_ratio, target, settings, initial=initial)
    sol, history = qs, []
    values = _correction_values(rotor, aero, qs.controls, qs.flight, qs.response.solution)
    inputs: list[NDArray] = []
    outputs: list[NDArray] = []
    for it in range(1, max_iterations + 1):
        correction = _correction(values, aero.grid)
        new = trim_rotor(rotor, advance_ratio, target, settings,
                         initial=sol.variable_history[-1], correction=correction,
                         warm_start=sol)
        change = float(np.abs(new.variable_history[-1] - sol.variable_history[-1]).max())
        history.append(change)
        sol = new
        if change <= tol:
            return UnsteadyTrim(sol, qs, correction, it, tuple(history))
        # the correction of the new response; Anderson mixing of the correction vector
        inputs.append(values)
        outputs.append(_correction_values(rotor, aero, sol.controls, sol.flight,
                                          sol.response.solution))
        values = anderson(inputs[-aero.anderson - 1:], outputs[-aero.anderson - 1:])
    raise SolutionError(f"unsteady trim did not settle (last change {history[-1]:.3g})",
                        tuple(history))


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


def dynamic_stall_trim(
    rotor: RotorModel,
    advance_ratio: float,
    target: PropulsiveTrim | WindTunnelTrim,
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
    aero: UnsteadyAero | None = None,
    initial: NDArray | None = None,
    tol: float = 1e-6,
    max_iterations: int = 30,
) -> UnsteadyTrim:
    """Trim with Leishman–Beddoes dynamic stall: :func:`unsteady_trim` with
    ``aero = dynamic_stall_option(rotor)`` unless an option with ``stall`` set is given.

    The load correction of each response is the dynamic-stall loads minus the
    quasi-steady ones, the separated-flow states marched to their periodic solution
    for that response (``aero.dynamic_stall.periodic_stall``).
    """
    aero = dynamic_stall_option(rotor) if aero is None else aero
    if aero.stall is None:
        raise InputError("aero.stall", None, "an UnsteadyAero with stall constants")
    return unsteady_trim(rotor, aero, advance_ratio, target, settings, initial=initial,
                         tol=tol, max_iterations=max_iterations)


def analyse_unsteady(rotor: RotorModel, aero: UnsteadyAero, equilibrium: Equilibrium,
                     method: StabilityMethod | None = None,
                     reference: StabilityResult | None = None, samples: int = 72):
    """One unsteady stability point about a (quasi-steady trimmed) equilibrium's controls.

    The blade response is re-solved with the aerodynamic states at the equilibrium's
    controls and flight condition (the trim itself stays quasi-steady), then linearized
    with the states and analysed (Floquet by default).

    Returns
    -------
    (PeriodicLinearSystem, StabilityResult, UnsteadyEquilibrium)
    """
    from rotorelastic.stability.analysis import StabilityMethod, stability

    ueq = unsteady_equilibrium(rotor, aero, equilibrium.controls, equilibrium.flight,
                               quasi_steady=equilibrium)
    system = linearize_unsteady(rotor, aero, ueq, samples=samples)
    method = StabilityMethod.FLOQUET if method is None else method
    if reference is not None and reference.vectors.shape[0] != system.size:
        reference = None
    return system, stability(system, method, reference=reference), ueq


__all__ = [
    "UnsteadyEquilibrium",
    "UnsteadyTrim",
    "analyse_unsteady",
    "dynamic_stall_option",
    "dynamic_stall_trim",
    "linearize_unsteady",
    "load_correction",
    "state_samples",
    "unsteady_equilibrium",
    "unsteady_first_order",
    "unsteady_jacobian",
    "unsteady_option",
    "unsteady_trim",
]
