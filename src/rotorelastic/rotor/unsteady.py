"""Unsteady (Leishman–Beddoes attached-flow) aerodynamics composed with the modal blade.

The seam of :mod:`rotorelastic.rotor.model` gives the modal equations with quasi-steady
section loads. With the unsteady option, aerodynamic stations at chosen Gauss points of
each beam element carry the attached-flow states of Leishman & Nguyen (1990)
(:class:`~rotorelastic.aero.LeishmanBeddoes`), and the coupled system is

    Mbar r'' + g_s(psi, r, r') - Phi^T Q(fl(psi, r, r', x)) = 0       (structure, n)
    x' = A(M, U) x + B u(alpha, q)                                      (aero, n_aero)

in the rotor's nondimensional time psi (lengths by R, speeds by Omega R, so the channel
poles come out per radian of azimuth). Per station the inputs u = (alpha_qc - alpha0,
q = theta' c / U) and the poles p_j(M, U) follow the deformed blade's kinematics; the
loads are C_N = direct u + W X with the lift deficiency X = E u - p x = x' (the
state-space output C x + D u), C_M likewise; drag is the airfoil's at the
three-quarter-chord angle, as the quasi-steady model. ``A = -diag(p)`` is diagonal,
which the exact periodic solution below uses. As X -> 0 (vanishing reduced frequency)
the loads are the quasi-steady circulatory ones.

State count (kept small). Every Gauss point as a station with all eight channels would
give 8 n_e n_g states (288 for 6 elements of 6 Gauss points, a 304-state Floquet system
taking ~15 s). Two reductions, both options of :class:`UnsteadyAero`:

* stations: by default two per element (Gauss points 1 and 4 of 6); every Gauss point of
  the element takes the lift deficiency X of its nearest station, with its own inputs and
  direct terms. Measured on the model rotor (hover): lag damping equal to 3 digits with
  all 36 Gauss points as stations;
* channels: by default only the three circulatory channels (two Wagner-type lift lags
  and the pitch-rate moment lag) are states; the five noncirculatory (piston-theory)
  channels, whose poles ~ 1 / (K T_I), T_I = c / a, reach 500 per rad on the Froude-scaled
  model rotor, are residualized at X = 0 (their zero-frequency value). Such poles make
  the transition matrix underflow (denormal arithmetic, ~100 times slower) and add
  nothing at the lag frequency; they do carry the noncirculatory pitch damping, so the
  torsion damping falls (model rotor hover: torsion 1 from 1.48 to 0.60 /rev) unless
  ``noncirculatory_states=True``.

Default: 3 x 2 x n_e = 36 states for 6 elements; the Floquet system has 2 n + 36 = 52.
The state vector is the stations' states flattened in (element, station, channel) order.

Dynamic stall (``UnsteadyAero(stall=StallConstants(...))``). The separated-flow and
dynamic-stall stages of Leishman & Beddoes (1989) (``aero.dynamic_stall``) sit on top of
the attached flow at every Gauss point (not only the stations: they add no Floquet
states, see below). For a periodic motion on the ``grid`` azimuths the attached states
are the exact periodic solution as before (they do not depend on the stall); the stall
states (C_N', f'', alpha'', C_N^V, tau_v) are then marched revolution after revolution
from rest (``aero.dynamic_stall.periodic_stall``) in the distance travelled
ds = 2 U dpsi / c, until they and the load increments repeat to ``stall_tol`` (1e-10;
two to four revolutions on the model rotor: the lags decay by exp(-4 pi U / (c T)) per
revolution), at most ``stall_revolutions`` (20). The static separation point is
Kirchhoff's relation inverted on the airfoil's static *lift* (the attached normal force
is applied as lift here), tabulated against Mach number (0-0.95 by 0.05), and the loads
are the attached LB loads plus the increments of ``aero.dynamic_stall.stall_increments``
(lift and moment from separation and the vortex; drag, the dynamic part of the
normal-force tilt and of the suction loss over the same forms at the
three-quarter-chord angle). A section attached throughout (f'' = 1, no vortex, and the
static flow at its three-quarter-chord angle attached) carries exactly the attached LB
loads; reversed flow is taken as attached (no increment; the lags restart where the
leading edge meets the air again). Quasi-statically the increments turn the linear LB
lift and moment into the airfoil's static table. The airfoil must stall: an analytic
airfoil (linear lift) raises ``InputError`` (``unsteady.model.airfoil``).

What this module gives (the solvers in ``stability.unsteady`` compose them):

* :func:`unsteady_loads` — the modal residual with LB loads at given states, the state
  derivatives and the quasi-steady residual of the same motion (for load corrections);
* :func:`periodic_states` — the exact periodic solution of ``x' = -p(psi) x + u(psi)``
  per station and channel for a given structural motion sampled at equally spaced
  azimuths (first-order hold on the channel input, poles constant over each interval;
  the periodicity condition closes the recurrence: x0 = s_N / (1 - prod e_k));
* :func:`aero_state_jacobians` — the exact derivatives of the state equation and of the
  modal aerodynamic load with respect to the states (both linear in x).

References
----------
Leishman, J. G., Nguyen, K. Q., AIAA Journal 28(5), 1990, 836-844.
Leishman, J. G., *Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Ch. 8.
Panda, B., Chopra, I., Vertica 11(1/2), 1987 (unsteady states in the Floquet system).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rotorelastic.aero import LeishmanBeddoes, SectionGeometry
from rotorelastic.aero.dynamic_stall import (
    StallConstants,
    StallHistory,
    StallTables,
    periodic_stall,
    stall_increments,
    stall_tables,
    with_stall_increments,
)
from rotorelastic.aero.indicial import INPUT_MAP, N_STATES
from rotorelastic.beam import assemble
from rotorelastic.beam.derive import FIELDS
from rotorelastic.errors import InputError
from rotorelastic.rotor.model import (
    BladeState,
    Controls,
    Flight,
    RotorModel,
    aero_loads,
    expand,
    field_loads,
)

FloatArray = NDArray[np.float64]
CIRCULATORY = (0, 1, 7)
"""The circulatory channels: two lift lags (Wagner-type) and the pitch-rate moment."""
_F = {name: i for i, name in enumerate(FIELDS)}


@dataclass(frozen=True)
class UnsteadyAero:
    """The unsteady-aerodynamics option (passed to the stability and response functions).

    Parameters
    ----------
    model : LeishmanBeddoes
        Attached-flow model (indicial constants and airfoil). Use the rotor's airfoil so
        that the zero-frequency limit equals the quasi-steady loads.
    grid : int
        Equally spaced azimuths per rev on which the periodic aerodynamic states are
        solved and the load correction is interpolated (default 72, 5 deg: the states
        are exact exponentials over each interval, so only the input's hold matters).
    tol : float
        Convergence of the load-correction iteration: max change of the nodal modal
        coordinates, relative to max(1, max |r|). It bounds the last change, not the
        error (measured about equal). Full-scale rotor, negative pitch-lag layup,
        mu = 0.35, C_T/sigma = 0.08: 1e-5 changes the lag damping by 8.7e-7 /rev from
        1e-6 (10 iterations instead of 15).
    max_iterations : int
        Load-correction iterations.
    anderson : int
        Depth of the Anderson mixing of the load-correction iteration (0: plain
        iteration).
    stations : tuple of int or None
        Gauss points (indices within each element) that carry states; the other Gauss
        points of the element take the lift deficiency of the nearest of them (see the
        module docstring). None: every Gauss point is a station (exact, 8 n_e n_g
        states). Default (1, 4): two stations per element.
    noncirculatory_states : bool
        Carry the five noncirculatory (piston-theory) channels as states too. By default
        only the three circulatory channels (two lift lags and the pitch-rate moment) are
        states and the noncirculatory ones are residualized (X = 0, their zero-frequency
        value): their poles, ~1 / (K T_I) with T_I = c / a, reach 500 per rad on a model
        rotor, far above the structural frequencies, and make the transition matrix
        underflow (see the module docstring).
    stall : StallConstants or None
        Leishman–Beddoes dynamic stall on top of the attached flow (see "Dynamic stall"
        in the module docstring) with these constants; None (default): attached flow.
        The airfoil must stall (``aero.dynamic_stall.stall_tables``: an analytic airfoil,
        whose lift is linear, raises ``InputError``).
    stall_tol : float
        Periodicity tolerance of the dynamic-stall march (absolute change of the states
        and load coefficients over a revolution).
    stall_revolutions : int
        Revolutions the dynamic-stall march may take to become periodic.
    """

    model: LeishmanBeddoes = field(default_factory=LeishmanBeddoes)
    grid: int = 72
    tol: float = 1e-5
    max_iterations: int = 40
    anderson: int = 3
    stations: tuple[int, ...] | None = (1, 4)
    noncirculatory_states: bool = False
    stall: StallConstants | None = None
    stall_tol: float = 1e-10
    stall_revolutions: int = 20
    tables: StallTables | None = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.grid < 8:
            raise InputError("unsteady.grid", self.grid, "at least 8 azimuths per rev")
        if self.stations is not None and (len(self.stations) == 0
                                          or sorted(set(self.stations)) != list(self.stations)):
            raise InputError("unsteady.stations", self.stations,
                             "None or ascending distinct Gauss-point indices")
        if self.stall is not None:
            if not isinstance(self.stall, StallConstants):
                raise InputError("unsteady.stall", self.stall,
                                 "None or a StallConstants (dynamic-stall constants)")
            if not (self.stall_tol > 0.0 and self.stall_revolutions >= 2):
                raise InputError("unsteady.stall_tol / stall_revolutions",
                                 (self.stall_tol, self.stall_revolutions),
                                 "a positive tolerance and at least 2 revolutions")
            object.__setattr__(self, "tables", stall_tables(
                self.model.airfoil, self.stall, where="unsteady.model.airfoil"))

    def station_points(self, n_gauss: int) -> NDArray[np.int_]:
        """Gauss-point indices (within an element) of the stations."""
        pts = np.arange(n_gauss) if self.stations is None else np.asarray(self.stations)
        if pts.max() >= n_gauss:
            raise InputError("unsteady.stations", self.stations,
                             f"Gauss-point indices below {n_gauss}")
        return pts

    @property
    def channels(self) -> NDArray[np.int_]:
        """Indices (into the eight LB channels) of the channels that are states."""
        return np.arange(N_STATES) if self.noncirculatory_states else np.array(CIRCULATORY)

    def station_map(self, n_gauss: int) -> NDArray[np.int_]:
        """For each Gauss point of an element, the index of its station (nearest)."""
        pts = self.station_points(n_gauss)
        return np.argmin(np.abs(np.arange(n_gauss)[:, None] - pts[None, :]), axis=1)


def aero_station_count(rotor: RotorModel, aero: UnsteadyAero) -> int:
    """Number of aerodynamic stations (n_elements x stations per element)."""
    ne, ng = rotor.beam.weights.shape
    return int(ne * aero.station_points(ng).size)


def aero_state_count(rotor: RotorModel, aero: UnsteadyAero) -> int:
    """Number of aerodynamic states (3 per station, 8 with the noncirculatory ones)."""
    return int(aero.channels.size) * aero_station_count(rotor, aero)


def section_geometry(rotor: RotorModel) -> SectionGeometry:
    """Chord, elastic axis and density of the rotor's sections (nondimensional)."""
    return rotor.section_geometry()


@dataclass(frozen=True)
class UnsteadyEvaluation:
    """The coupled equations evaluated at a batch of instants.

    Attributes
    ----------
    states : ndarray (nq, ne, ns, nc)
        The aerodynamic states used.
    residual : ndarray (nq, n)
        Modal residual g with the Leishman–Beddoes loads at the given states.
    quasi_steady_residual : ndarray (nq, n)
        The seam's residual of the same motion (quasi-steady loads).
    state_rate : ndarray (nq, ne, ng, 8)
        dx/dpsi.
    channel_input : ndarray (nq, ne, ng, 8)
        E u, the input of each channel.
    poles : ndarray (nq, ne, ng, 8)
        p_j (per rad of azimuth).
    axial : ndarray (nq, n_axial)
        Condensed axial DOF (a starting guess for neighbouring evaluations).
    sections : SectionLoads or None
        The Leishman–Beddoes section loads (arrays (nq, ne, ng)), for the force
        summation of the hub loads (``rotor.root_loads(..., sections=)``).
    stall : StallHistory or None
        The separated-flow states the loads carry (dynamic-stall option), arrays
        (nq, ne, ng).
    """

    states: FloatArray
    residual: FloatArray
    quasi_steady_residual: FloatArray
    state_rate: FloatArray
    channel_input: FloatArray
    poles: FloatArray
    axial: FloatArray
    sections: Any = None
    stall: StallHistory | None = None


def unsteady_loads(
    rotor: RotorModel,
    aero: UnsteadyAero,
    controls: Controls,
    flight: Flight,
    psi: NDArray,
    r: NDArray,
    rd: NDArray,
    states,
    axial_guess: NDArray | None = None,
    stall=None,
) -> UnsteadyEvaluation:
    """Modal residual with LB loads at ``states`` (nq, ne, ns, nc) and the state rates.

    ``states=None`` takes the states in equilibrium with the instantaneous inputs
    (x = E u / p), the zero-frequency limit; a callable ``states(poles, channel_input)``
    forms them from this motion's poles and inputs (e.g. :func:`periodic_states` when the
    instants are an equally spaced period), in one evaluation.

    ``stall`` (dynamic-stall option only): None, attached flow; a ``StallHistory`` at
    the instants (frozen separated-flow states); or a callable taking the keyword inputs
    of ``aero.dynamic_stall.periodic_stall`` and returning one (e.g.
    :func:`stall_march` when the instants are an equally spaced period).
    """
    psi = np.atleast_1d(np.asarray(psi, float))
    state = expand(rotor, controls, psi, np.atleast_2d(r), np.atleast_2d(rd),
                   axial_guess=axial_guess)
    return evaluate_state(rotor, aero, controls, flight, state, states, stall=stall)


def stall_march(aero: UnsteadyAero):
    """The march to the periodic separated-flow states of ``aero``'s dynamic-stall option
    (``aero.dynamic_stall.periodic_stall`` with its tables and tolerances), for the
    ``stall`` argument of :func:`unsteady_loads` at equally spaced instants of a rev."""
    if aero.tables is None:
        raise InputError("unsteady.stall", None, "a StallConstants (dynamic stall enabled)")
    tables = aero.tables

    def march(**inputs) -> StallHistory:
        return periodic_stall(tables, tol=aero.stall_tol,
                              max_revolutions=aero.stall_revolutions, **inputs)

    return march


def evaluate_state(rotor: RotorModel, aero: UnsteadyAero, controls: Controls, flight: Flight,
                   state: BladeState, states, structure: bool = True,
                   stall=None) -> UnsteadyEvaluation:
    """:func:`unsteady_loads` for given physical DOF (``structure=False``: the modal
    residuals hold the aerodynamic loads alone, -Phi^T Q)."""
    qs = aero_loads(rotor, controls, flight, state)
    geom = section_geometry(rotor)
    lb = aero.model
    kin = qs.kinematics
    ch = lb.channels(kin, geom)
    a_in, q_in = lb.inputs(kin, geom)
    uj = np.stack(np.broadcast_arrays(a_in, q_in), axis=-1) @ INPUT_MAP.T
    ng = uj.shape[-2]
    pts, smap = aero.station_points(ng), aero.station_map(ng)
    chan = aero.channels
    p_s, u_s = ch.poles[..., pts, :][..., chan], uj[..., pts, :][..., chan]
    if states is None:
        x_s = u_s / p_s
    elif callable(states):
        x_s = states(p_s, u_s)
    else:
        x_s = np.asarray(states, float)
    deficiency = u_s - p_s * x_s  # X = E u - p x, the state rate
    full = np.zeros((*deficiency.shape[:-1], N_STATES))
    full[..., chan] = deficiency
    loads, history = _loads_with_deficiency(lb, kin, geom, uj, ch, full[..., smap, :],
                                            aero, stall, history=True)
    fl = field_loads(loads, rotor.beam.blade.precone, qs.field_loads.shape[:-1],
                     rotor.aero_weight)
    basis = rotor.basis
    if structure:
        zero = np.zeros_like(state.q)
        g_struct = assemble(rotor.beam, state.q, state.qd, zero, pitch=state.pitch,
                            tangents=False, rates=False).residual @ basis
    else:
        g_struct = np.zeros(())
    load_lb = rotor.modal_load(fl)
    load_qs = rotor.modal_load(qs.field_loads)
    return UnsteadyEvaluation(
        states=x_s,
        residual=g_struct - load_lb,
        quasi_steady_residual=g_struct - load_qs,
        state_rate=deficiency,
        channel_input=u_s,
        poles=p_s,
        axial=state.q[:, rotor.axial],
        sections=loads,
        stall=history,
    )


def _loads_with_deficiency(lb, kin, geom, uj, channels, deficiency, aero=None, stall=None,
                           history=False):
    """LB loads at every Gauss point with the given lift deficiencies X (..., ng, 8).

    The Gauss point's own equivalent states x = (E u - X) / p give exactly
    y = direct u + W X through the model's ``state_derivative``. With ``stall`` (see
    :func:`unsteady_loads`) the dynamic-stall increments are added at every Gauss point;
    ``history=True`` returns (loads, the StallHistory used or None). ``channels``: the
    model's channels at these kinematics (``lb.channels(kin, geom)``).
    """
    loads = lb.state_derivative(kin, geom, (uj - deficiency) / channels.poles,
                                channels=channels)[1]
    used = None
    if stall is not None:
        if aero is None or aero.tables is None:
            raise InputError("unsteady.stall", None,
                             "a StallConstants on the UnsteadyAero (dynamic stall enabled)")
        tables = aero.tables
        airfoil = lb.airfoil
        mach = kin.mach
        rev = kin.reversed_flow
        cna = channels.direct[..., 0, 0]
        x34 = uj[..., 0]  # alpha_qc - alpha0 + q / 2 of the airfoil meeting the air
        alpha_e = x34 - lb.constants.A1 * deficiency[..., 0] - lb.constants.A2 * deficiency[..., 1]
        cnc = cna * alpha_e
        if callable(stall):
            sign = np.where(rev, -1.0, 1.0)
            used = stall(potential_normal_force=sign * loads.cl, circulatory_normal_force=cnc,
                         lift_slope=cna, mach=mach, speed=kin.speed,
                         chord=np.broadcast_to(np.asarray(geom.chord, float), mach.shape),
                         reversed_flow=rev)
        else:
            used = stall
        d_cl, d_cm, d_cd = stall_increments(
            tables, used, cnc, alpha_e, x34, uj[..., 2] + airfoil.zero_lift_angle(mach),
            cna, airfoil.aerodynamic_centre(mach), mach, rev)
        loads = with_stall_increments(loads, kin, geom, d_cl, d_cm, d_cd)
    return (loads, used) if history else loads


def periodic_states(poles: NDArray, channel_input: NDArray,
                    period: float = 2.0 * np.pi) -> FloatArray:
    """Exact periodic solution of x' = -p(psi) x + u(psi) sampled at equally spaced psi.

    Parameters
    ----------
    poles, channel_input : ndarray (N, ...)
        p (per unit psi, positive) and u at psi_k = k period / N.

    Returns
    -------
    ndarray (N, ...)
        x(psi_k), periodic. u is taken linear between samples (first-order hold) and p
        constant at the mean of its ends over each interval, so the solution is exact for
        such inputs and second order in the sample spacing otherwise.
    """
    p = np.asarray(poles, float)
    u = np.asarray(channel_input, float)
    n = p.shape[0]
    h = period / n
    x = np.zeros_like(u)
    prod = np.ones(p.shape[1:])
    s = np.zeros(p.shape[1:])
    transfer = np.empty_like(p)  # products e_0 ... e_{k-1}
    forced = np.empty_like(u)  # solution from x0 = 0
    transfer[0] = 1.0
    forced[0] = 0.0
    for k in range(n):
        k1 = (k + 1) % n
        pk = 0.5 * (p[k] + p[k1])
        e = np.exp(-pk * h)
        phi1 = -np.expm1(-pk * h) / pk
        phi2 = (h - phi1) / pk
        s = e * s + phi1 * u[k] + (u[k1] - u[k]) * phi2 / h
        prod = prod * e
        if k + 1 < n:
            transfer[k + 1] = prod
            forced[k + 1] = s
    x0 = s / (1.0 - prod)
    x = transfer * x0[None] + forced
    return x


def aero_state_jacobians(rotor: RotorModel, evaluation: UnsteadyEvaluation,
                         aero: UnsteadyAero, controls: Controls, flight: Flight,
                         psi: NDArray, r: NDArray, rd: NDArray,
                         states: NDArray,
                         stall: StallHistory | None = None) -> tuple[FloatArray, FloatArray]:
    """d(state rate)/dx = -diag(p) (returned as the poles) and dg/dx (nq, n, n_aero).

    Each station's loads depend on its own states only and linearly, so the eight
    channels are perturbed at all stations at once (unit step, exact for a linear map)
    and the per-station field-load changes are mapped to modal loads station by station
    with the beam's linear load operator. With frozen separated-flow states ``stall``
    the increments are linear in C_N^C and the suction loss quadratic in alpha_E, so
    the loads are quadratic in the states and central unit steps are exact.
    """
    nq = np.atleast_1d(psi).size
    ne, ng = rotor.beam.weights.shape
    shape = (nq, ne, ng)
    pts, smap = aero.station_points(ng), aero.station_map(ng)
    ns = pts.size
    n = rotor.n_modes
    # unit field loads at each station -> modal load: G (ne, ng, 14, n)
    nf = len(FIELDS)
    unit = np.zeros((ne * ng * nf, ne, ng, nf))
    idx = np.arange(ne * ng * nf)
    unit[idx, idx // (ng * nf), (idx // nf) % ng, idx % nf] = 1.0
    gmap = rotor.modal_load_map.reshape(ne, ng, nf, n)
    # field-load change per unit state, all stations at once, 8 channel batches
    state = expand(rotor, controls, np.atleast_1d(psi), np.atleast_2d(r), np.atleast_2d(rd),
                   axial_guess=evaluation.axial)
    qs = aero_loads(rotor, controls, flight, state)
    geom = section_geometry(rotor)
    kin = qs.kinematics
    lb = aero.model
    ch = lb.channels(kin, geom)
    a_in, q_in = lb.inputs(kin, geom)
    uj = np.stack(np.broadcast_arrays(a_in, q_in), axis=-1) @ INPUT_MAP.T
    x = np.asarray(states, float)
    chan = aero.channels
    p_s = ch.poles[..., pts, :]
    deficiency = np.zeros((*p_s.shape[:-1], N_STATES))
    deficiency[..., chan] = uj[..., pts, :][..., chan] - p_s[..., chan] * x
    base = field_loads(_loads_with_deficiency(lb, kin, geom, uj, ch,
                                              deficiency[..., smap, :], aero, stall),
                       rotor.beam.blade.precone, shape, rotor.aero_weight)
    owner = np.zeros((ng, ns))
    owner[np.arange(ng), smap] = 1.0
    dg = np.empty((nq, n, ne, ns, chan.size))

    def loads_at(dd):
        return field_loads(_loads_with_deficiency(lb, kin, geom, uj, ch, dd[..., smap, :],
                                                  aero, stall),
                           rotor.beam.blade.precone, shape, rotor.aero_weight)

    for i, j in enumerate(chan):
        dd = deficiency.copy()
        dd[..., j] -= p_s[..., j]  # unit step of x_j at every station
        if stall is None:
            dfl = loads_at(dd) - base  # (nq, ne, ng, 14), exact: linear in x
        else:
            # with frozen stall states the loads are quadratic in x (the suction loss):
            # central unit steps are exact
            back = deficiency.copy()
            back[..., j] += p_s[..., j]
            dfl = 0.5 * (loads_at(dd) - loads_at(back))
        dg[..., i] = -np.einsum("qegf,egfk,gs->qkes", dfl, gmap, owner)
    return evaluation.poles.reshape(nq, -1), dg.reshape(nq, n, -1)


def tangent_unsteady_jacobian(rotor: RotorModel, aero: UnsteadyAero, controls: Controls,
                              flight: Flight, psi: NDArray, r: NDArray, rd: NDArray,
                              states: NDArray, step: float = 1e-7,
                              stall: StallHistory | None = None):
    """K, C (nq, n, n) and B_r, B_rd (nq, na, n) at frozen states, by exact structural
    tangents and differences of the aerodynamics alone (``stall``: frozen separated-flow
    states at the instants, dynamic-stall option).

    As ``rotor.jacobian.tangent_jacobian`` (the beam's tangent matrices, the linearized
    axial condensation, 2n physical perturbation directions), with the Leishman–Beddoes
    loads at the frozen states and the state rates differenced in the same directions.
    """
    from rotorelastic.rotor.jacobian import structural_tangents

    psi, r, rd, state, k_s, c_s, g_q, e_d, w_q = structural_tangents(rotor, controls, psi, r, rd)
    nq, n = r.shape
    dq = np.transpose(np.concatenate([g_q, e_d], axis=2), (0, 2, 1))  # (nq, 2n, nd)
    dqd = np.transpose(np.concatenate([w_q, g_q], axis=2), (0, 2, 1))
    shape = (nq, 2 * n)
    nd = dq.shape[-1]
    pert = BladeState(
        psi=np.concatenate([psi, np.broadcast_to(psi[:, None], shape).ravel()]),
        q=np.concatenate([state.q, (state.q[:, None] + step * dq).reshape(-1, nd)]),
        qd=np.concatenate([state.qd, (state.qd[:, None] + step * dqd).reshape(-1, nd)]),
        qdd=np.zeros((nq * (2 * n + 1), nd)),
        pitch=np.concatenate([state.pitch,
                              np.broadcast_to(state.pitch[:, None], shape).ravel()]),
    )
    x = np.asarray(states, float)
    xx = np.concatenate([x, np.repeat(x[:, None], 2 * n, axis=1).reshape(-1, *x.shape[1:])])
    frozen = None if stall is None else stall.take(
        np.concatenate([np.arange(nq), np.repeat(np.arange(nq), 2 * n)]))
    ev = evaluate_state(rotor, aero, controls, flight, pert, xx, structure=False, stall=frozen)
    g = ev.residual  # -Phi^T Q
    dg = (g[nq:].reshape(*shape, n) - g[:nq, None]) / step
    rate = ev.state_rate.reshape(nq * (2 * n + 1), -1)
    dx = (rate[nq:].reshape(*shape, -1) - rate[:nq, None]) / step
    k_a = np.transpose(dg[:, :n], (0, 2, 1))
    c_a = np.transpose(dg[:, n:], (0, 2, 1))
    b_r = np.transpose(dx[:, :n], (0, 2, 1))
    b_rd = np.transpose(dx[:, n:], (0, 2, 1))
    return k_s + k_a, c_s + c_a, b_r, b_rd


__all__ = [
    "UnsteadyAero",
    "UnsteadyEvaluation",
    "aero_state_count",
    "aero_state_jacobians",
    "aero_station_count",
    "evaluate_state",
    "field_loads",
    "periodic_states",
    "section_geometry",
    "stall_march",
    "tangent_unsteady_jacobian",
    "unsteady_loads",
]
