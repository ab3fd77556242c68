"""Coupled trim: blade periodic response and rotor or vehicle equilibrium, iterated together.

Two trims (choices are objects):

:class:`PropulsiveTrim`
    The free-flying helicopter in level flight at flight speed mu = V / (Omega R): six
    equilibrium equations of the vehicle (three forces, three moments about the c.g.,
    :func:`rotorelastic.trim.vehicle.vehicle_balance`) for the main-rotor collective
    theta_0 (at 0.75 R) and cyclics theta_1c, theta_1s, the tail-rotor collective
    theta_tr, and the longitudinal and lateral shaft tilts alpha_s, phi_s; weight
    C_W = sigma (C_T / sigma).
:class:`WindTunnelTrim`
    The rotor on a balance at a given shaft tilt: thrust C_T / sigma and the hub roll and
    pitch moments (zero by default, "moment trim") for theta_0, theta_1c, theta_1s.

The coupled scheme (the seed paper's coupled trim, here as one Newton iteration). The
unknowns are the trim variables x plus, in propulsive trim, the thrust C_T^i with which
the main-rotor inflow is built (Glauert momentum with the Drees distribution), and the
residual is

    R(x) = [equilibrium(x); (C_T^i - C_T(x)) / C_W]

where every evaluation solves the blade's periodic response by time finite elements for
the controls, attitudes and inflow of x (warm-started from the last response and reusing
its factorized time-FE Jacobian) and sums the hub loads by force summation and the
multiblade transform (``rotorelastic.rotor.hub_loads``). So the inflow is updated with
the rotor's actual thrust, and at convergence the blade response, the inflow and the
vehicle are in equilibrium together. Newton's Jacobian dR/dx is by forward differences
whose columns take the linear blade response: one Newton step of the time-FE equations
from the kept solution (``response.timefe.newton_step``) on the time-FE Jacobian the
response kept (factorized at or near that solution, within its last Newton iterations:
the columns are the perturbed response to first order, Broyden corrects the rest), for
one evaluation of the modal loads instead of a converged response; later steps update it
by Broyden's rank-one formula and recompute it only when the residual grows. The
responses of the steps are solved inexactly far from the trim (``response_forcing``) and
start from the kept one moved along the columns' linear responses. At mu = 0.35 this
takes 11 blade responses and 8 linear ones where forward differences of converged
responses took 24 responses, with every damping of the trimmed rotor the same to 2e-9
(the trim tolerance, 1e-9, sets that floor: at 1e-7 the dampings carried up to 2e-7 of
it). Steps are limited
(``max_step``) so that a far guess does not throw the blade into reversed flow everywhere.

In the wind-tunnel trim the inflow is built with the target thrust (exact at
convergence, where C_T = target).

The inflow model is ``TrimSettings.inflow`` (``inflow.SteadyInflow``): Drees (default),
uniform momentum, or the steady Pitt–Peters inflow. Pitt–Peters needs the hub roll and
pitch moments of the loads it is built from; they are two more trim unknowns,
``cl_inflow`` and ``cm_inflow`` (C_L / C_W, C_M / C_W), with the residuals
(C^i - C(x)) / C_W beside that of ``ct_inflow``, in both trims (in the wind tunnel the
thrust stays the target's: the rotor's hub moments include the blades' inertial moments
and differ from the aerodynamic ones, so the target moments cannot stand in for them).
As unknowns they converge with the rest in the same Newton iteration and its Jacobian
(two more linear-response columns), where a fixed-point update of the moments between
Newton steps would change the residual under Newton's feet and cost its quadratic
convergence. The moments are the aerodynamic ones of the disk loading,
:func:`aerodynamic_moments`: C_L = -(1/pi) int dp r sin psi dA (advancing side down),
C_M = -(1/pi) int dp r cos psi dA (nose up), which with the hub axes (X aft, Y
starboard, Z up; psi = 90 deg starboard) are C_L = -C_Mx and C_M = +C_My of the vertical
aerodynamic loads' moments (:func:`pitt_peters_moments`).

Failure paths raise :class:`TrimError` (a ``SolutionError``) with the residual history
and the last iterate: no convergence in the allowed iterations, a singular trim
Jacobian, a collective beyond ``max_collective`` (the thrust cannot be reached: stall
of a real blade), or a blade response that does not converge.

References
----------
Johnson, W., *Helicopter Theory*, 1980, Sec. 8.4; Panda & Chopra (1987), Vertica 11,
187-209 (coupled trim with modal time finite elements); Peters, D. A., Barwey, D.,
"A general theory of rotorcraft trim", Math. Problems in Engineering 2 (1996) 1-34.
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.inflow import Drees, InducedInflow, PittPetersSteady, UniformMomentum
from rotorelastic.models import (
    HOVER_ADVANCE_RATIO,
    MAX_ADVANCE_RATIO,
    FlightCondition,
    Models,
    TrimKind,
)
from rotorelastic.response.blade import (
    BladeResponse,
    LoadCorrection,
    blade_response,
    corrected_force,
)
from rotorelastic.response.equilibrium import Equilibrium
from rotorelastic.response.timefe import PeriodicSolution, TimeMesh, newton_step
from rotorelastic.rotor import (
    Controls,
    Flight,
    HubLoads,
    RootLoads,
    RotorModel,
    aero_loads,
    hub_from_coefficients,
    hub_loads,
    modal_force,
    root_loads,
)
from rotorelastic.trim.vehicle import Vehicle, VehicleLoads, vehicle_balance

LOG = logging.getLogger(__name__)

SteadyModel = Drees | UniformMomentum | PittPetersSteady
"""A steady inflow model of the Newton trim (or one with their ``distribution``: the
prescribed Peters–He inflow of ``trim.finite_state``)."""



class TrimFailure(enum.Enum):
    NOT_CONVERGED = "not_converged"
    SINGULAR = "singular_jacobian"
    STALL = "thrust_unreachable"
    RESPONSE = "blade_response"


class TrimError(SolutionError):
    """A trim that failed; ``history`` holds the residual norms, ``last`` the last
    iterate as a dict of trim variables (rad; ``ct_inflow``, ``cl_inflow``, ``cm_inflow``
    -), ``reason`` a :class:`TrimFailure`."""

    def __init__(self, reason: TrimFailure, message: str, history: tuple[float, ...],
                 last: dict[str, float]):
        self.reason = reason
        text = (f"{message}; residual history {', '.join(f'{h:.3g}' for h in history)}; "
                "last iterate " + ", ".join(
                    f"{k} = {math.degrees(v) if k not in INFLOW_NAMES else v:.4g}"
                    + (" deg" if k not in INFLOW_NAMES else "") for k, v in last.items()))
        super().__init__(text, history, last)


@dataclass(frozen=True)
class PropulsiveTarget:
    """The resolved target of a free-flight trim (``trim.trim``'s ``PropulsiveTrim`` at
    its flight condition): weight C_W = sigma ct_sigma, level flight."""

    vehicle: Vehicle
    ct_sigma: float

    kind = TrimKind.PROPULSIVE


@dataclass(frozen=True)
class WindTunnelTarget:
    """The resolved target of a rotor trim at a given shaft tilt (rad, forward positive):
    C_T / sigma and hub moments C_Mx (roll), C_My (pitch) (coefficients on
    rho pi R^2 (Omega R)^2 R)."""

    ct_sigma: float
    shaft_tilt: float = 0.0
    roll_moment: float = 0.0
    pitch_moment: float = 0.0

    kind = TrimKind.WIND_TUNNEL


Target = PropulsiveTarget | WindTunnelTarget


_PROPULSIVE_NAMES = ("collective", "cosine", "sine", "tail_rotor", "shaft_tilt",
                     "lateral_tilt", "ct_inflow")
_WIND_NAMES = ("collective", "cosine", "sine")
_MOMENT_NAMES = ("cl_inflow", "cm_inflow")
INFLOW_NAMES = ("ct_inflow", *_MOMENT_NAMES)
THRUST_SCALE_FLOOR = 0.01
"""C_T / sigma below which the trim residual is scaled by this thrust instead of the
target's (a zero-thrust, flat-pitch trim has no thrust to scale by)."""
"""Trim variables that are inflow loads by C_W (-), not angles."""


@dataclass(frozen=True)
class TrimSettings:
    """Numerical settings of the coupled trim.

    Parameters
    ----------
    mesh : TimeMesh
        Time elements of the blade response (6 of 4th order by default).
    tol : float
        Trim converges when every residual (forces by C_W, moments by C_W R, thrust
        mismatch by C_W; wind tunnel: by C_T) is below ``tol`` in magnitude.
    response_tol : float
        Relative tolerance of the time-FE residual.
    response_forcing : float
        Inexact Newton (Dembo, Eisenstat & Steihaug, SIAM J. Numer. Anal. 19, 1982): a
        trim step's blade response is solved to ``response_forcing`` times the trim
        residual before the step (relative time-FE tolerance, never tighter than
        ``response_tol``), so that the responses far from the trim are not converged to
        round-off; the converged trim is tested on a response solved to
        ``response_tol``. 0 solves every response to ``response_tol``.
    max_iterations : int
    fd_step : float
        Forward-difference step of the trim Jacobian (rad; C_T scaled by C_W).
    max_step : float
        Largest change of any angle in one Newton step (rad).
    max_collective : float
        |theta_0| beyond which the thrust is declared unreachable (rad).
    azimuths : int
        Azimuths of the force summation per revolution (a multiple of the blade number
        keeps the multiblade sum exact up to that harmonic).

    The steady inflow is a model choice (``Models.inflow``), not a setting.
    """

    mesh: TimeMesh = field(default_factory=TimeMesh)
    tol: float = 1e-9
    response_tol: float = 1e-9
    response_forcing: float = 1e-2
    max_iterations: int = 25
    fd_step: float = 1e-5
    max_step: float = math.radians(4.0)
    max_collective: float = math.radians(25.0)
    azimuths: int = 24


@dataclass(frozen=True, eq=False)
class OuterIteration:
    """The iteration of trims around the Newton trim, where the models ask for one.

    Attributes
    ----------
    kind : str
        ``"load-correction"`` (Leishman–Beddoes loads, ``trim.unsteady``) or
        ``"peters-he"`` (the steady Peters–He inflow of the trimmed loads,
        ``trim.finite_state``).
    iterations : int
        Trims after the starting one (Peters–He); corrections after it (load
        correction: chord steps, ``trim.unsteady``).
    change_history : tuple of float
        Largest change per iteration (trim variables; Peters–He: inflow states).
    start : TrimSolution
        The starting (quasi-steady, or Drees-inflow) trim.
    correction : LoadCorrection or None
        The last load correction (load-correction iteration).
    inflow : PetersHeInflow or None
        The converged steady inflow states (Peters–He).
    """

    kind: str
    iterations: int
    change_history: tuple[float, ...]
    start: TrimSolution
    correction: LoadCorrection | None = None
    inflow: Any = None


@dataclass(frozen=True, eq=False)
class TrimSolution:
    """A trimmed rotor (frozen result of :func:`trim`).

    Attributes
    ----------
    kind : TrimKind
    advance_ratio : float
        Flight advance ratio V / (Omega R) (propulsive) or the rotor's mu (wind tunnel).
    controls : Controls
        Main-rotor theta_0.75, theta_1c, theta_1s (rad).
    tail_rotor_collective : float
        theta_tr (rad); nan-free: 0 in wind-tunnel trim.
    shaft_tilt, lateral_tilt : float
        alpha_s (forward), phi_s (starboard) (rad).
    flight : Flight
        The rotor's operating condition (disk-plane mu, effective tilt, inflow).
    response : BladeResponse
    hub : HubLoads
        Mean fixed-frame hub loads.
    power : float
        Main-rotor shaft power coefficient C_P = -C_Mz (-).
    vehicle_loads : VehicleLoads or None
    converged : bool
    iterations : int
    residual_history : tuple of float
    variable_history : ndarray (iterations + 1, n_variables)
    variable_names : tuple of str
    residual : ndarray
        Final trim residual (see ``TrimSettings.tol``).
    models : Models
        The models it was trimmed with.
    outer : OuterIteration or None
        The iteration of trims around the Newton trim (Peters–He inflow,
        Leishman–Beddoes loads).
    condition : FlightCondition or None
        The flight condition, and ``target`` the target as asked (``trim.trim``; a
        propulsive target in hover was trimmed as a wind-tunnel one, ``kind``).
    """

    kind: TrimKind
    advance_ratio: float
    ct_sigma: float
    controls: Controls
    tail_rotor_collective: float
    shaft_tilt: float
    lateral_tilt: float
    flight: Flight
    response: BladeResponse
    hub: HubLoads
    power: float
    vehicle_loads: VehicleLoads | None
    converged: bool
    iterations: int
    residual_history: tuple[float, ...]
    variable_history: NDArray[np.float64]
    variable_names: tuple[str, ...]
    residual: NDArray[np.float64]
    response_evaluations: int
    restart: TrimRestart | None = field(default=None, repr=False, compare=False)
    models: Models = field(default_factory=Models)
    outer: OuterIteration | None = None
    condition: FlightCondition | None = None
    target: Any = None  # the trim.api target it was asked for (before the hover rule)

    @property
    def equilibrium(self) -> Equilibrium:
        """The trimmed blade response as the stability analysis' equilibrium."""
        resp = self.response
        return Equilibrium(resp.controls, resp.flight, resp.solution,
                           np.asarray(self.hub.coefficients, float), self.iterations)

    @property
    def inflow(self) -> InducedInflow:
        inflow = self.flight.inflow
        assert inflow is not None  # a trimmed flight always carries its inflow
        return inflow


@dataclass
class _Evaluation:
    residual: NDArray
    response: BladeResponse
    hub: HubLoads
    flight: Flight
    vehicle: VehicleLoads | None
    exact: bool = True  # the response solved to the full tolerance


@dataclass(frozen=True, eq=False)
class TrimRestart:
    """What a trim leaves for a neighbouring one (``trim(..., warm_start=)``): the kept
    blade response (nodal values, at the trim variables ``x``), its time-FE factorization,
    the linear responses to the trim variables, and the last (Broyden-updated) Jacobian."""

    x: NDArray[np.float64]
    nodal: NDArray[np.float64]
    factor: Any
    sensitivity: NDArray[np.float64] | None
    jacobian: NDArray[np.float64] | None


class _Problem:
    """The trim residual as a function of the trim variables, with warm starts."""

    def __init__(self, rotor: RotorModel, mu: float, target, settings: TrimSettings,
                 inflow: SteadyModel, correction: LoadCorrection | None = None):
        self.rotor, self.mu, self.target, self.s = rotor, mu, target, settings
        self.inflow = inflow
        self.correction = correction
        self.weight = rotor.solidity * target.ct_sigma
        # the scale of the residual's forces and moments and of the inflow-moment unknowns:
        # the thrust, or that of C_T / sigma = THRUST_SCALE_FLOOR below it (zero thrust)
        self.scale = rotor.solidity * max(target.ct_sigma, THRUST_SCALE_FLOOR)
        self.nodal: NDArray | None = None
        self.x_nodal: NDArray | None = None  # the trim variables of ``nodal``
        self.sensitivity: NDArray | None = None  # d nodal / dx of the last Jacobian
        self.factor: Any = None
        self.count = 0
        self.linear_count = 0

    @property
    def moments(self) -> bool:
        """Whether the inflow is built with hub moments (two more unknowns)."""
        return isinstance(self.inflow, PittPetersSteady)

    @property
    def n_base(self) -> int:
        """Trim variables before the inflow moments."""
        return len(_WIND_NAMES) if self.target.kind is TrimKind.WIND_TUNNEL else len(
            _PROPULSIVE_NAMES)

    def flight(self, x: NDArray) -> Flight:
        if self.target.kind is TrimKind.WIND_TUNNEL:
            tilt = self.target.shaft_tilt
            mu = self.mu
            ct = self.weight
        else:
            alpha, phi = x[4], x[5]
            mu = self.mu * math.cos(alpha)
            tilt = math.atan(math.tan(alpha) * math.cos(phi))
            ct = x[6] * self.weight
        inflow: InducedInflow
        if isinstance(self.inflow, PittPetersSteady):
            k = self.n_base
            inflow = self.inflow.distribution(ct, mu, tilt, float(x[k]) * self.scale,
                                                float(x[k + 1]) * self.scale)
        else:
            inflow = self.inflow.distribution(ct, mu, tilt)
        return Flight(mu, tilt, inflow)

    def __call__(self, x: NDArray, keep: bool = True, tol: float | None = None) -> _Evaluation:
        s, rotor = self.s, self.rotor
        controls = Controls(float(x[0]), float(x[1]), float(x[2]))
        if abs(controls.collective) > s.max_collective:
            raise _Stall
        flight = self.flight(x)
        initial = self.nodal
        if initial is not None and self.sensitivity is not None:
            # the kept response moved along the linear responses of the Jacobian's columns
            assert self.x_nodal is not None
            initial = initial + np.tensordot(x - self.x_nodal, self.sensitivity, axes=1)
        try:
            resp = blade_response(rotor, controls, flight, s.mesh, initial=initial,
                                  factorization=self.factor,
                                  tol=s.response_tol if tol is None else max(tol, s.response_tol),
                                  correction=None if self.correction is None
                                  else self.correction.modal)
        except SolutionError as exc:
            raise _ResponseFailed(str(exc)) from None
        self.count += 1
        if keep or self.nodal is None:
            self.nodal = resp.solution.nodal
            self.x_nodal = np.array(x, dtype=float)
            self.factor = resp.solution.factorization
        elif resp.solution.factorization is not None:
            self.factor = resp.solution.factorization
        ev = self._evaluation(x, resp)
        ev.exact = tol is None or tol <= s.response_tol
        return ev

    def linear(self, x: NDArray, base: _Evaluation | None = None) -> _Evaluation:
        """The trim residual at x from one Newton step of the blade response, taken from
        the last kept solution with its time-FE Jacobian: the linear response to the
        change of the trim variables, for a column of the trim Jacobian (one evaluation
        of the modal loads instead of a converged response). Where x moves neither the
        controls nor the flight of ``base`` (the tail-rotor collective), the blade's
        response and hub loads are those of ``base``: only the vehicle's balance changes."""
        assert self.nodal is not None and self.factor is not None
        controls = Controls(float(x[0]), float(x[1]), float(x[2]))
        flight = self.flight(x)
        if base is not None and controls == base.response.controls and flight == base.flight:
            return self._evaluation(x, base.response, base.hub)
        force = corrected_force(modal_force(self.rotor, controls, flight),
                                None if self.correction is None else self.correction.modal)
        nodal = newton_step(self.rotor.modal_mass, force, self.s.mesh, self.nodal, self.factor)
        self.linear_count += 1
        resp = BladeResponse(self.rotor, controls, flight,
                             PeriodicSolution(self.s.mesh, nodal, True, 1))
        return self._evaluation(x, resp)

    def _evaluation(self, x: NDArray, resp: BladeResponse,
                    hub: HubLoads | None = None) -> _Evaluation:
        """The trim residual of the response ``resp`` at x (``hub``: its hub loads, known)."""
        rotor, controls, flight = self.rotor, resp.controls, resp.flight
        psi = np.linspace(0.0, 2.0 * np.pi, self.s.azimuths, endpoint=False)
        state = None
        if hub is None:
            if self.moments:
                state = resp.state(psi)
                hub = hub_loads(rotor, root_loads(rotor, controls, flight, state))
            else:
                hub = hub_loads(rotor, resp.root_loads(psi))
            if self.correction is not None:
                hub = hub_from_coefficients(rotor, hub.coefficients + self.correction.hub)
        c = hub.coefficients
        extra = np.zeros(0)
        if self.moments:
            k = self.n_base
            cl, cm = aerodynamic_moments(rotor, controls, flight,
                                         resp.state(psi) if state is None else state)
            extra = np.array([x[k] - cl / self.scale, x[k + 1] - cm / self.scale])
        if self.target.kind is TrimKind.WIND_TUNNEL:
            t = self.target
            w, scale = self.weight, self.scale
            res = np.array([(c[2] - w) / scale, (c[3] - t.roll_moment) / scale,
                            (c[4] - t.pitch_moment) / scale])
            if self.moments:
                res = np.concatenate([res, extra])
            return _Evaluation(res, resp, hub, flight, None)
        assert flight.inflow is not None
        veh = vehicle_balance(self.target.vehicle, self.weight, self.mu, float(x[4]),
                              float(x[5]), float(x[3]), c[:3], c[3:],
                              flight.inflow.induced)
        res = np.concatenate([veh.force, veh.moment, [x[6] * self.weight - c[2]]]) / self.weight
        if self.moments:
            res = np.concatenate([res, extra])
        return _Evaluation(res, resp, hub, flight, veh)


def pitt_peters_moments(hub_moment: NDArray) -> tuple[float, float]:
    """(C_L, C_M) of Pitt–Peters (advancing side down, nose up) from hub-frame moment
    coefficients (C_Mx, C_My, ...) on the hub axes X aft, Y starboard, Z up.

    A lift on the advancing side (psi = 90 deg, +Y) has a positive C_Mx and lifts the
    advancing side: C_L = -C_Mx. A lift over the nose (psi = 180 deg, -X) has a positive
    C_My and pitches the nose up: C_M = +C_My.
    """
    m = np.asarray(hub_moment, dtype=float)
    return float(-m[0]), float(m[1])


def aerodynamic_moments(rotor: RotorModel, controls: Controls, flight: Flight,
                        state) -> tuple[float, float]:
    """(C_L, C_M): the aerodynamic hub roll and pitch moments of the disk loading in the
    Pitt–Peters convention (by rho pi R^3 (Omega R)^2), from the vertical (hub Z)
    aerodynamic force per span of the blade at its radial stations r, summed over the
    blades at the azimuths of ``state`` (equally spaced over a period) by
    :func:`rotorelastic.rotor.hub_loads`."""
    loads = aero_loads(rotor, controls, flight, state)
    weight = rotor.aero_weight
    assert weight is not None
    fz = loads.section.force_rotating[..., 2] * weight  # (nq, ne, ng)
    w = rotor.beam.weights
    lift = np.einsum("qeg,eg->q", fz, w)
    moment_y = -np.einsum("qeg,eg->q", fz, w * rotor.stations)  # (r, 0, 0) x (0, 0, F_z)
    zeros = np.zeros_like(lift)
    root = RootLoads(state.psi, np.stack([zeros, zeros, lift], axis=-1),
                     np.stack([zeros, moment_y, zeros], axis=-1))
    return pitt_peters_moments(hub_loads(rotor, root, hub_offset=0.0).coefficients[3:5])


class _Stall(Exception):
    pass


class _ResponseFailed(Exception):
    pass


def variable_names(target: Target, inflow: SteadyModel) -> tuple[str, ...]:
    """The trim variables of a Newton trim at ``target`` with ``inflow`` (the layout of
    ``TrimSolution.variable_names`` and of ``initial``)."""
    names = _PROPULSIVE_NAMES if target.kind is TrimKind.PROPULSIVE else _WIND_NAMES
    return (*names, *_MOMENT_NAMES) if isinstance(inflow, PittPetersSteady) else names


def _initial_guess(rotor: RotorModel, mu: float, target, inflow_model) -> NDArray:
    """Rigid-blade, uniform-inflow estimate (Johnson, *Helicopter Theory*, Sec. 5.3):
    C_T / sigma = (a / 2) [theta_0.75 (1/3 + mu^2 / 2) - lambda / 2], zero cyclics; in
    propulsive trim the disk tilted forward by the drag-to-weight ratio."""
    a = 5.73
    airfoil = getattr(rotor.aero, "airfoil", None)
    if airfoil is not None:
        a = float(airfoil.lift_slope(0.0))
    w = rotor.solidity * target.ct_sigma
    if target.kind is TrimKind.WIND_TUNNEL:
        tilt = target.shaft_tilt
        extra: list[float] = []
    else:
        veh = target.vehicle
        tilt = math.atan(0.5 * veh.flat_plate_area * mu * mu / w)
        extra = []
    moments = [0.0, 0.0] if isinstance(inflow_model, PittPetersSteady) else []
    lam = inflow_model.distribution(w, mu * math.cos(tilt), tilt)
    total = lam.freestream + lam.induced
    theta = (2.0 * target.ct_sigma / a + 0.5 * total) / (1.0 / 3.0 + 0.5 * mu * mu)
    if target.kind is TrimKind.PROPULSIVE:
        # tail rotor for the torque of an induced + profile power estimate
        veh = target.vehicle
        cp = w * total + rotor.solidity * 0.0087 / 8.0 * (1.0 + 4.65 * mu * mu)
        t_tr = cp / veh.tail_rotor_position
        own = t_tr / (veh.tail_rotor_radius**2 * veh.tail_rotor_tip_speed**2)
        mu_tr = mu / veh.tail_rotor_tip_speed
        lam_tr = Drees().distribution(own, mu_tr).induced
        th_tr = (2 * own / (veh.tail_rotor_solidity * veh.tail_rotor_lift_slope)
                 + 0.5 * lam_tr) / (1 / 3 + 0.5 * mu_tr**2)
        extra = [th_tr, tilt, 0.0, 1.0]
    return np.array([theta, 0.0, 0.0, *extra, *moments])


def newton_trim(
    rotor: RotorModel,
    advance_ratio: float,
    target: Target,
    settings: TrimSettings = TrimSettings(),
    inflow: SteadyModel | None = None,
    initial: NDArray | None = None,
    correction: LoadCorrection | None = None,
    warm_start: TrimSolution | None = None,
) -> TrimSolution:
    """The coupled Newton trim (the module docstring) at a resolved target; the package's
    one trim, ``trim.trim``, calls it (and iterates it where the models ask).

    Parameters
    ----------
    rotor : RotorModel
    advance_ratio : float
        mu = V / (Omega R), flight speed (propulsive) or the rotor's advance ratio
        V cos alpha_s / (Omega R) (wind tunnel) (-); 0 <= mu <= 0.5.
    target : PropulsiveTarget or WindTunnelTarget
    settings : TrimSettings
    inflow : Drees, UniformMomentum, PittPetersSteady or a prescribed inflow
        The steady inflow model, with ``distribution(C_T, mu, alpha_s[, C_L, C_M])``;
        Drees if None. With Pitt–Peters the trim carries the aerodynamic hub moments as
        unknowns ``cl_inflow`` and ``cm_inflow``.
    initial : ndarray, optional
        Starting trim variables in the order of ``TrimSolution.variable_names`` (rad;
        ``ct_inflow``, ``cl_inflow``, ``cm_inflow`` as C_T / C_W, C_L / C_W, C_M / C_W).
    correction : LoadCorrection, optional
        Loads added to the quasi-steady model's (the blade's modal force and the hub
        coefficients), held fixed during this trim (``trim.unsteady.unsteady_trim``
        iterates them with the Leishman–Beddoes loads).
    warm_start : TrimSolution, optional
        A trim of the same rotor, flight and target whose kept blade response, time-FE
        factorization and Jacobian start this one (a trim with a changed load correction:
        the first response starts from the neighbour's, and no Jacobian is formed unless
        the residual grows). Its variables start the trim if ``initial`` is not given.

    Returns
    -------
    TrimSolution

    Raises
    ------
    InputError
        mu outside [0, 0.5], a non-positive C_T / sigma.
    TrimError
        Not converged, singular Jacobian, thrust unreachable, response failure.
    """
    mu = float(advance_ratio)
    if not (math.isfinite(mu) and 0.0 <= mu <= MAX_ADVANCE_RATIO):
        raise InputError("advance_ratio", advance_ratio,
                         f"0 <= mu <= {MAX_ADVANCE_RATIO} (quasi-steady trim)")
    if not (math.isfinite(target.ct_sigma) and 0.0 <= target.ct_sigma < 0.3):
        raise InputError("ct_sigma", target.ct_sigma, "0 <= C_T / sigma < 0.3")
    if target.kind is TrimKind.PROPULSIVE and not target.ct_sigma > 0.0:
        raise InputError("ct_sigma", target.ct_sigma,
                         "C_T / sigma > 0 in a propulsive trim (the thrust carries the "
                         "weight); zero thrust is a wind-tunnel trim")
    if target.kind is TrimKind.PROPULSIVE and mu < HOVER_ADVANCE_RATIO:
        raise InputError("advance_ratio", mu,
                         "propulsive trim needs forward speed (mu >= 0.01); hover is a "
                         "wind-tunnel trim at zero shaft tilt")
    names: tuple[str, ...] = (_PROPULSIVE_NAMES if target.kind is TrimKind.PROPULSIVE
                              else _WIND_NAMES)
    s = settings
    inflow = Drees() if inflow is None else inflow
    problem = _Problem(rotor, mu, target, s, inflow, correction)
    if problem.moments:
        names = (*names, *_MOMENT_NAMES)
    n_angles = len(_WIND_NAMES) if target.kind is TrimKind.WIND_TUNNEL else 6
    restart = None if warm_start is None else warm_start.restart
    if restart is not None and (
            restart.x.shape != (len(names),)
            or restart.nodal.shape != (s.mesh.nodes_per_period, rotor.n_modes)):
        restart = None  # another layout of variables, another rotor or time mesh
    if initial is None and restart is not None:
        initial = restart.x
    x = (_initial_guess(rotor, mu, target, inflow) if initial is None
         else np.asarray(initial, float).copy())
    if initial is None:  # start inside the collective limit, so that a stall shows a history
        x[0] = float(np.clip(x[0], -0.8 * s.max_collective, 0.8 * s.max_collective))
    if x.shape != (len(names),):
        raise InputError("initial", x.shape, f"({len(names)},): {', '.join(names)}")
    history: list[float] = []
    xs = [x.copy()]

    def last() -> dict[str, float]:
        return {k: float(v) for k, v in zip(names, x, strict=True)}

    def fail(reason: TrimFailure, message: str):
        return TrimError(reason, message, tuple(history), last())

    def evaluate(xv: NDArray, keep: bool = True) -> _Evaluation:
        try:
            return problem(xv, keep)
        except _Stall:
            raise fail(TrimFailure.STALL,
                       f"thrust C_T/sigma = {target.ct_sigma:g} unreachable: the collective "
                       f"left +-{math.degrees(s.max_collective):.0f} deg (stall)") from None
        except _ResponseFailed as exc:
            raise fail(TrimFailure.RESPONSE, f"blade response failed ({exc})") from None

    def jacobian(ev: _Evaluation, xv: NDArray) -> NDArray:
        # Forward differences of the trim residual, each column from the linear blade
        # response (one Newton step from the kept solution on the kept time-FE Jacobian),
        # differenced against the same step from the unperturbed variables so that the
        # solution's own residual cancels.
        # The columns' linear responses are kept too (d nodal / dx): the next blade
        # responses start from the kept one moved along them, a first-order prediction.
        ref = problem.linear(xv)
        base, nodal = ref.residual, ref.response.solution.nodal
        n = len(xv)
        jac = np.empty((n, n))
        sensitivity = np.empty((n, *nodal.shape))
        for k in range(n):
            xp = xv.copy()
            xp[k] += s.fd_step
            col = problem.linear(xp, base=ref)
            jac[:, k] = (col.residual - base) / s.fd_step
            sensitivity[k] = (col.response.solution.nodal - nodal) / s.fd_step
        problem.sensitivity = sensitivity
        return jac

    jac = None
    if restart is not None:
        problem.nodal, problem.x_nodal = restart.nodal, restart.x
        problem.factor, problem.sensitivity = restart.factor, restart.sensitivity
        jac = None if restart.jacobian is None else restart.jacobian.copy()
    ev = evaluate(x)
    refresh = False
    for it in range(s.max_iterations + 1):
        norm = float(np.abs(ev.residual).max())
        history.append(norm)
        LOG.debug("trim mu = %.3f, iteration %d: residual %.3e after %d blade responses",
                  mu, it, norm, problem.count)
        if not np.isfinite(norm):
            raise fail(TrimFailure.NOT_CONVERGED, "trim residual is not finite")
        if norm <= s.tol and not ev.exact:  # confirmed on a fully converged response
            ev = evaluate(x)
            norm = float(np.abs(ev.residual).max())
            history[-1] = norm
        if norm <= s.tol:
            LOG.info("trim mu = %.3f converged in %d iterations, %d blade responses", mu, it,
                     problem.count)
            return _solution(target, mu, x, ev, True, it, history, xs, names, problem, jac)
        if it == s.max_iterations:
            break
        if jac is None or refresh or (len(history) > 1 and norm > history[-2]):
            jac = jacobian(ev, x)
            refresh = False
        if not np.all(np.isfinite(jac)) or np.linalg.cond(jac) > 1e12:
            raise fail(TrimFailure.SINGULAR,
                       "singular trim Jacobian (a control without effect on the equilibrium)")
        dx = np.linalg.solve(jac, -ev.residual)
        angles = np.abs(dx[:n_angles]).max()
        if angles > s.max_step:
            dx *= s.max_step / angles
        # A step whose blade response fails (the Jacobian, updated by Broyden, may point
        # too far) is halved from the last converged point, up to three times, and the
        # Jacobian is formed afresh at the next iteration.
        for halving in range(4):
            try:
                new = problem(x + dx, tol=s.response_forcing * norm)
                break
            except _Stall:
                x = x + dx
                raise fail(TrimFailure.STALL,
                           f"thrust C_T/sigma = {target.ct_sigma:g} unreachable: the collective "
                           f"left +-{math.degrees(s.max_collective):.0f} deg (stall)") from None
            except _ResponseFailed as exc:
                if halving == 3:
                    x = x + dx
                    raise fail(TrimFailure.RESPONSE, f"blade response failed ({exc})") from None
                LOG.debug("trim mu = %.3f: response failed, step halved", mu)
                dx = dx / 2
                refresh = True
        x = x + dx
        xs.append(x.copy())
        # Broyden's (good) rank-one update of the Jacobian along the step
        df = new.residual - ev.residual
        jac = jac + np.outer(df - jac @ dx, dx) / float(dx @ dx)
        ev = new
    raise fail(TrimFailure.NOT_CONVERGED,
               f"trim did not converge in {s.max_iterations} iterations")


def _solution(target, mu, x, ev: _Evaluation, converged, it, history, xs, names, problem,
              jac=None):
    propulsive = target.kind is TrimKind.PROPULSIVE
    restart = None
    if problem.nodal is not None and problem.x_nodal is not None:
        restart = TrimRestart(problem.x_nodal, problem.nodal, problem.factor,
                              problem.sensitivity, jac)
    controls = Controls(float(x[0]), float(x[1]), float(x[2]))
    return TrimSolution(
        kind=target.kind,
        advance_ratio=mu,
        ct_sigma=target.ct_sigma,
        controls=controls,
        tail_rotor_collective=float(x[3]) if propulsive else 0.0,
        shaft_tilt=float(x[4]) if propulsive else float(target.shaft_tilt),
        lateral_tilt=float(x[5]) if propulsive else 0.0,
        flight=ev.flight,
        response=ev.response,
        hub=ev.hub,
        power=float(-ev.hub.coefficients[5]),
        vehicle_loads=ev.vehicle,
        converged=converged,
        iterations=it,
        residual_history=tuple(history),
        variable_history=np.array(xs),
        variable_names=names,
        residual=ev.residual,
        response_evaluations=problem.count,
        restart=restart,
    )


def with_settings(settings: TrimSettings, **changes) -> TrimSettings:
    """A copy of ``settings`` with fields changed."""
    return replace(settings, **changes)
