"""Periodic equilibria for the stability analysis.

The stability analysis takes its equilibrium as an argument (``linearize(rotor, controls,
flight, response)``). An :class:`Equilibrium` comes from a trim of ``rotorelastic.trim``
(``stability.trimmed.trimmed_equilibrium``: propulsive or wind-tunnel) or, at prescribed
controls, from :func:`periodic_equilibrium`. :func:`drag_shaft_tilt` gives the shaft tilt
of a wind-tunnel trim that balances the fuselage's flat-plate drag against the thrust,
tan(alpha_s) = D / T = (1/2) mu^2 (f / pi R^2) / C_T, the longitudinal-force equation of
the propulsive trim with rotor drag and H-force neglected.

References
----------
Johnson, W., *Helicopter Theory*, 1980, Ch. 5 and 8 (wind-tunnel and propulsive trim).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError, SolutionError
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

    Raises
    ------
    InputError
        Zero thrust in forward flight, where no tilt balances the drag.
    """
    drag = 0.5 * advance_ratio**2 * flat_plate_area
    if drag == 0.0:
        return 0.0  # hover (or no drag): no tilt, whatever the thrust
    if not thrust_coefficient > 0.0:
        raise InputError("ct_sigma", thrust_coefficient,
                         "C_T > 0 in forward flight, where the shaft tilts to balance the "
                         "drag (tan a = D / T); zero thrust in hover")
    return float(np.arctan(drag / thrust_coefficient))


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
        From a trim (``stability.trimmed.trimmed_equilibrium``) or
        :func:`periodic_equilibrium`.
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
