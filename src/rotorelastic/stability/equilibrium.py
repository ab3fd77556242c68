"""Periodic equilibria for the stability analysis, and a STAND-IN wind-tunnel moment trim.

The stability analysis takes its equilibrium as an argument (``linearize(rotor, controls,
flight, response)``); the coupled propulsive trim of the seed paper belongs to
``rotorelastic.trim``. Until that exists, :func:`moment_trim` is a stand-in clearly
marked as such: a wind-tunnel trim in which

* the shaft tilt balances the fuselage's flat-plate drag against the rotor thrust,
  tan(alpha_s) = D / T = (1/2) mu^2 (f / pi R^2) / C_T (positive forward), the
  longitudinal-force equation of the propulsive trim with rotor drag and H-force
  neglected;
* the collective gives the target C_T / sigma, and the cyclics zero the mean hub pitch
  and roll moments (C_My = C_Mx = 0), by Newton iteration on the three controls with a
  finite-difference Jacobian refreshed by Broyden updates;
* the inflow is Glauert momentum with the Drees distribution at the target thrust.

References
----------
Johnson, W., *Helicopter Theory*, 1980, Ch. 5 and 8 (wind-tunnel and propulsive trim).
Peters, D. A., Barwey, D., "A general theory of rotorcraft trim", Mathematical Problems
in Engineering 2, 1996, 1-34.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import SolutionError
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.timefe import PeriodicSolution, TimeMesh, periodic_response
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

if TYPE_CHECKING:
    from rotorelastic.stability.analysis import StabilityMethod, StabilityResult

DEFAULT_MESH = TimeMesh(6, 4)
"""Six time elements of fourth order, as the seed paper."""


@dataclass(frozen=True)
class Equilibrium:
    """A periodic equilibrium: controls, flight condition and the blade response.

    Attributes
    ----------
    controls : Controls
        (rad).
    flight : Flight
    response : PeriodicSolution
        Modal coordinates r0(psi).
    hub_coefficients : ndarray (6,)
        (C_X, C_Y, C_T, C_Mx, C_My, C_Q) of the equilibrium (``rotor.hub_loads``).
    iterations : int
        Trim iterations (0 for a fixed-control equilibrium).
    """

    controls: Controls
    flight: Flight
    response: PeriodicSolution
    hub_coefficients: NDArray[np.float64]
    iterations: int = 0

    @property
    def thrust_coefficient(self) -> float:
        return float(self.hub_coefficients[2])


def periodic_equilibrium(
    rotor: RotorModel,
    controls: Controls,
    flight: Flight,
    mesh: TimeMesh = DEFAULT_MESH,
    initial: NDArray | None = None,
) -> Equilibrium:
    """Periodic blade response at fixed controls (time finite elements, tangent Jacobian)."""
    sol = periodic_response(rotor.modal_mass, modal_force(rotor, controls, flight), mesh,
                            jacobian=tangent_jacobian(rotor, controls, flight),
                            initial=initial, reuse_jacobian=True)
    if not sol.converged:
        raise SolutionError("periodic response did not converge", sol.residual_history)
    return Equilibrium(controls, flight, sol, _hub(rotor, controls, flight, sol))


def _hub(rotor: RotorModel, controls: Controls, flight: Flight, sol: PeriodicSolution,
         azimuths: int = 24) -> NDArray:
    psi = np.arange(azimuths) * 2 * np.pi / azimuths
    r, rd = sol.evaluate(psi)
    state = expand(rotor, controls, psi, r, rd)
    return hub_loads(rotor, root_loads(rotor, controls, flight, state)).coefficients


def drag_shaft_tilt(
    advance_ratio: float, thrust_coefficient: float, flat_plate_area: float
) -> float:
    """Shaft tilt (rad, positive forward) that balances flat-plate drag: tan a = D / T.

    Parameters
    ----------
    advance_ratio : float
        mu (-).
    thrust_coefficient : float
        C_T (-).
    flat_plate_area : float
        f / (pi R^2) (-).
    """
    return float(np.arctan(0.5 * advance_ratio**2 * flat_plate_area / thrust_coefficient))


def moment_trim(
    rotor: RotorModel,
    ct_sigma: float,
    advance_ratio: float,
    flat_plate_area: float = 0.0,
    shaft_tilt: float | None = None,
    initial: Controls | None = None,
    mesh: TimeMesh = DEFAULT_MESH,
    tol: float = 1e-6,
    max_iterations: int = 12,
) -> Equilibrium:
    """STAND-IN wind-tunnel trim: C_T / sigma by collective, zero hub moments by cyclics.

    Parameters
    ----------
    rotor : RotorModel
    ct_sigma : float
        Target C_T / sigma (-).
    advance_ratio : float
        mu (-).
    flat_plate_area : float
        f / (pi R^2) (-), for the drag-balance shaft tilt.
    shaft_tilt : float, optional
        Prescribed shaft tilt (rad, positive forward) instead of the drag balance.
    initial : Controls, optional
        Starting controls (e.g. those of the previous advance ratio).
    tol : float
        On the residual (C_T - target, C_Mx, C_My), relative to the target C_T.
    """
    ct = ct_sigma * rotor.solidity
    alpha = (drag_shaft_tilt(advance_ratio, ct, flat_plate_area) if shaft_tilt is None
             else shaft_tilt)
    flight = Flight(advance_ratio, alpha, Drees().distribution(ct, advance_ratio, alpha))
    if initial is None:
        # rigid-blade estimate of the collective (Johnson 1980, Eq. 6.53 with uniform inflow)
        lam = flight.inflow.freestream + flight.inflow.induced if flight.inflow else 0.0
        theta = (6 * ct / (rotor.solidity * 5.73) + 1.5 * lam) / (1 + 1.5 * advance_ratio**2)
        initial = Controls(theta, 0.0, 0.0)
    x = np.array([initial.collective, initial.cosine, initial.sine])
    target = np.array([ct, 0.0, 0.0])

    # Each response starts from rest: the time-FE tolerance is relative to the first
    # residual, which a converged neighbour as initial guess would make unreachable.
    def solve(x: NDArray, guess: NDArray | None):
        c = Controls(*x)
        eq = periodic_equilibrium(rotor, c, flight, mesh, initial=guess)
        h = eq.hub_coefficients
        return eq, np.array([h[2], h[3], h[4]]) - target

    eq, res = solve(x, None)
    jac = None
    for it in range(1, max_iterations + 1):
        if np.abs(res).max() <= tol * ct:
            return Equilibrium(eq.controls, flight, eq.response, eq.hub_coefficients, it - 1)
        if jac is None:
            step = 1e-3
            jac = np.empty((3, 3))
            for k in range(3):
                dx = np.zeros(3)
                dx[k] = step
                _, rk = solve(x + dx, None)
                jac[:, k] = (rk - res) / step
        dx = -np.linalg.solve(jac, res)
        x_new = x + dx
        eq_new, res_new = solve(x_new, None)
        # Broyden's update of the Jacobian
        jac = jac + np.outer(res_new - res - jac @ dx, dx) / (dx @ dx)
        x, eq, res = x_new, eq_new, res_new
    raise SolutionError(f"moment trim did not converge (residual {np.abs(res).max():.3g})")


def analyse(
    rotor: RotorModel,
    equilibrium: Equilibrium,
    method: StabilityMethod | None = None,
    reference: StabilityResult | None = None,
    samples: int = 72,
):
    """Linearize about an equilibrium and find its modes (one stability point).

    Parameters
    ----------
    rotor : RotorModel
    equilibrium : Equilibrium
        From :func:`moment_trim`, :func:`periodic_equilibrium` or a trim.
    method : StabilityMethod, optional
        Floquet (default) or constant coefficient.
    reference : StabilityResult, optional
        Modes of a neighbouring condition, to track frequencies (Floquet only).
    samples : int
        Azimuths per rev of the linearized system (72: Magnus steps of 10 deg, lag
        damping converged to ~1e-6 /rev on the model rotor at mu = 0.3).
    """
    from rotorelastic.stability.analysis import StabilityMethod, stability
    from rotorelastic.stability.linearize import linearize

    system = linearize(rotor, equilibrium.controls, equilibrium.flight, equilibrium.response,
                       samples=samples)
    method = StabilityMethod.FLOQUET if method is None else method
    if reference is not None and reference.vectors.shape[0] != system.size:
        reference = None
    return system, stability(system, method, reference=reference)
