"""The trim: one verb for every target and every model choice.

``trim(rotor, condition, target, models)`` resolves the target at the flight condition and
runs the trim the models ask for:

- the target: :class:`PropulsiveTrim` (the free-flying helicopter in level flight; in
  hover, mu < ``models.HOVER_ADVANCE_RATIO``, the rotor trimmed as in a wind tunnel at
  zero shaft tilt to the same thrust, the hover limit of the propulsive trim),
  :class:`WindTunnelTrim` (the rotor on a balance at a given shaft tilt and hub moments)
  or :class:`DragBalanceTrim` (on a balance at the shaft tilt that balances a flat-plate
  drag, :func:`drag_shaft_tilt`);
- the models: quasi-steady loads with Drees, uniform or Pitt–Peters inflow, one Newton
  trim (``trim.solver``); the steady Peters–He inflow of the trimmed loads, an iteration
  of trims (``trim.finite_state``); Leishman–Beddoes loads (attached or with dynamic
  stall), the load-correction iteration of trims (``trim.unsteady``).

The solution records the models it was trimmed with (``TrimSolution.models``), so that
the stability analysis about it (``stability.analyse``) uses the same ones.

References
----------
Johnson, W., *Helicopter Theory*, 1980, Ch. 5 and 8 (wind-tunnel and propulsive trim).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.inflow import SteadyInflow
from rotorelastic.models import FlightCondition, Models, TrimKind
from rotorelastic.response.unsteady import section_loads
from rotorelastic.rotor import RotorModel
from rotorelastic.threads import one_blas_thread
from rotorelastic.trim.finite_state import peters_he_trim
from rotorelastic.trim.solver import (
    PropulsiveTarget,
    Target,
    TrimSettings,
    TrimSolution,
    WindTunnelTarget,
    newton_trim,
    variable_names,
)
from rotorelastic.trim.unsteady import unsteady_trim
from rotorelastic.trim.vehicle import Vehicle


@dataclass(frozen=True)
class PropulsiveTrim:
    """Free-flight trim of the helicopter: weight C_W = sigma C_T/sigma of the condition,
    level flight (six vehicle equilibrium equations, ``trim.vehicle``)."""

    vehicle: Vehicle

    kind = TrimKind.PROPULSIVE


@dataclass(frozen=True)
class WindTunnelTrim:
    """Rotor trim on a balance at shaft tilt ``shaft_tilt`` (rad, forward positive) to the
    condition's C_T/sigma and the hub moments C_Mx (roll), C_My (pitch) (coefficients on
    rho pi R^2 (Omega R)^2 R; zero: "moment trim")."""

    shaft_tilt: float = 0.0
    roll_moment: float = 0.0
    pitch_moment: float = 0.0

    kind = TrimKind.WIND_TUNNEL


@dataclass(frozen=True)
class DragBalanceTrim:
    """Moment trim on a balance at the shaft tilt that balances a flat-plate drag against
    the thrust (:func:`drag_shaft_tilt`; ``flat_plate_area`` f / (pi R^2), -)."""

    flat_plate_area: float

    kind = TrimKind.WIND_TUNNEL


TrimTarget = PropulsiveTrim | WindTunnelTrim | DragBalanceTrim


def drag_shaft_tilt(
    advance_ratio: float, thrust_coefficient: float, flat_plate_area: float
) -> float:
    """Shaft tilt (rad, positive forward) that balances flat-plate drag: tan a = D / T.

    tan(alpha_s) = D / T = (1/2) mu^2 (f / pi R^2) / C_T, the longitudinal-force equation
    of the propulsive trim with the rotor's drag and H-force neglected.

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


def resolve_target(rotor: RotorModel, condition: FlightCondition,
                   target: TrimTarget) -> Target:
    """The Newton trim's target of ``target`` at ``condition`` (the hover rule and the
    drag balance applied)."""
    cts = condition.ct_sigma
    if isinstance(target, PropulsiveTrim):
        if condition.hover:
            return WindTunnelTarget(cts, 0.0)
        return PropulsiveTarget(target.vehicle, cts)
    if isinstance(target, DragBalanceTrim):
        if not (np.isfinite(target.flat_plate_area) and target.flat_plate_area >= 0.0):
            raise InputError("flat_plate_area", target.flat_plate_area, "f / (pi R^2) >= 0")
        tilt = drag_shaft_tilt(condition.advance_ratio, cts * rotor.solidity,
                               target.flat_plate_area)
        return WindTunnelTarget(cts, tilt)
    if isinstance(target, WindTunnelTrim):
        return WindTunnelTarget(cts, float(target.shaft_tilt), float(target.roll_moment),
                                float(target.pitch_moment))
    raise InputError("target", type(target).__name__,
                     "PropulsiveTrim, WindTunnelTrim or DragBalanceTrim")


@one_blas_thread
def trim(
    rotor: RotorModel,
    condition: FlightCondition,
    target: TrimTarget,
    models: Models = Models(),  # noqa: B008 (frozen, immutable default)
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
    *,
    initial: NDArray | None = None,
    neighbour: TrimSolution | None = None,
) -> TrimSolution:
    """Trim the rotor (wind tunnel) or the helicopter (propulsive) with its elastic blades.

    Parameters
    ----------
    rotor : RotorModel
    condition : FlightCondition
        Advance ratio and C_T/sigma.
    target : PropulsiveTrim, WindTunnelTrim or DragBalanceTrim
    models : Models
        Section loads, steady inflow (and its Peters–He harmonics); the perturbation
        inflow and fixed-frame subsystems are the stability's and are only recorded.
    settings : TrimSettings
        Numerical settings of the Newton trim.
    initial : ndarray, optional
        Starting trim variables, in the order of the first Newton trim's
        ``variable_names`` (rad; ``ct_inflow``, ``cl_inflow``, ``cm_inflow`` as C_T / C_W,
        C_L / C_W, C_M / C_W).
    neighbour : TrimSolution, optional
        A trim at a neighbouring condition whose final variables start this one where
        their layout is this trim's (across the hover limit, or another inflow's
        unknowns, it starts from the rigid-blade estimate instead); not with ``initial``.

    Returns
    -------
    TrimSolution
        With ``models`` recorded, and ``outer`` for an iteration of trims (Peters–He
        inflow, Leishman–Beddoes loads).

    Raises
    ------
    InputError
        A propulsive trim at zero thrust in forward flight, a drag balance at zero
        thrust, ``initial`` of another layout.
    TrimError
        Not converged, singular Jacobian, thrust unreachable, response failure.
    SolutionError
        An iteration of trims that does not settle.
    """
    resolved = resolve_target(rotor, condition, target)
    peters_he = models.inflow is SteadyInflow.PETERS_HE
    inflow = SteadyInflow.DREES.model() if peters_he else models.inflow.model()
    if neighbour is not None:
        if initial is not None:
            raise InputError("initial", "given with neighbour", "one of initial, neighbour")
        if neighbour.variable_names == variable_names(resolved, inflow):
            initial = neighbour.variable_history[-1]
    mu = condition.advance_ratio
    if models.aero.has_states:
        aero = section_loads(rotor, models.aero)
        assert aero is not None
        solution = unsteady_trim(rotor, aero, mu, resolved, settings, inflow, initial=initial)
    elif peters_he:
        solution = peters_he_trim(rotor, mu, resolved, settings, inflow,
                                  harmonics=models.harmonics, initial=initial)
    else:
        solution = newton_trim(rotor, mu, resolved, settings, inflow, initial=initial)
    return replace(solution, models=models, condition=condition, target=target)


__all__ = [
    "DragBalanceTrim",
    "PropulsiveTrim",
    "TrimTarget",
    "WindTunnelTrim",
    "drag_shaft_tilt",
    "resolve_target",
    "trim",
]
