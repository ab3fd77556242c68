"""Leishman–Beddoes separated flow and dynamic stall of a 2-D airfoil section.

The model is the attached-flow model of :mod:`rotorelastic.aero.leishman_beddoes` (eight
indicial channels, unchanged) with three nonlinear stages on top (Leishman & Beddoes
1989; Leishman 2006, Ch. 9). Distance is counted in semichords travelled,
``s = 2 V t / c``; every time constant ``T`` below is in semichords. A first-order lag
of a signal ``x`` is written ``x' = lag(x, T)``, i.e. ``dx'/ds = (x - x') / T``, and is
marched with the same mid-point Duhamel recursion as the attached channels::

    D[n] = exp(-ds/T) D[n-1] + exp(-ds/(2T)) (x[n] - x[n-1]),    x'[n] = x[n] - D[n]

1. **Trailing-edge separation (Kirchhoff).** The circulatory normal force of a flat plate
   with its boundary layer separated from the point ``x = f c`` to the trailing edge is
   ``C_N = C_Nalpha (alpha - alpha0) ((1 + sqrt f) / 2)^2``. The static separation point
   ``f(alpha)`` is obtained by *inverting* that relation on the airfoil's own static normal
   force ``c_n = c_l cos alpha + c_d sin alpha`` (any :mod:`rotorelastic.aero.airfoil`
   airfoil, C81 tables included), on a 0.05 deg grid over -90..90 deg, and clipped to
   [0, 1]. The inversion is chosen over a fit of the exponential f-curve of L-B 1989
   (alpha_1, S_1, S_2) because it needs no fitting step that could fail on a measured
   table, and it reproduces the static c_n exactly wherever 0 < f < 1. Where the clip
   is active (pre-stall curvature above the linear line, or deep stall below
   C_Nalpha alpha / 4) the difference between the static curve and Kirchhoff's relation is
   kept as a static residual ``dC_N(alpha)``.
2. **Lags.** The potential normal force ``C_N^P`` (circulatory + impulsive) is lagged by the
   leading-edge pressure response, ``C_N' = lag(C_N^P, T_p)``, which defines the
   effective separation angle ``alpha_f = C_N' / C_Nalpha + alpha0``. The separation
   point follows with the boundary-layer lag, ``f'' = lag(f(alpha_f), T_f)``; the static
   residuals are read at ``alpha'' = lag(alpha_f, T_f)`` so that in the quasi-static limit
   (alpha'' = alpha, f'' = f(alpha)) the model returns the airfoil's static curves.
   The separated normal force is
   ``C_N^f = C_Nalpha alpha_E ((1 + sqrt f'') / 2)^2 + C_N^I + dC_N(alpha'')`` with
   ``alpha_E`` the circulatory effective angle and ``C_N^I`` the impulsive part of the
   attached model.
3. **Leading-edge separation and the dynamic-stall vortex.** Leading-edge separation
   begins when ``|C_N'| > C_N1(M)`` (the Mach-dependent critical normal force,
   :class:`CriticalNormalForce`). From then the vortex clock ``tau_v`` (semichords)
   runs; while the vortex is over the chord (0 < tau_v <= T_vl) the vortex lift is fed by
   the increments of ``C_V = C_N^C (1 - K_N)``, ``K_N = ((1 + sqrt f'') / 2)^2``, the
   circulation the separated flow cannot hold, and decays with ``T_v``:
   ``C_N^V[n] = exp(-ds/T_v) C_N^V[n-1] + exp(-ds/(2 T_v)) (C_V[n] - C_V[n-1])``.
   After the vortex has passed the trailing edge (tau_v > T_vl) it is no longer fed and
   decays with ``T_v / 2``. The clock runs while the criterion holds, and for at least
   2 T_vl after onset; then it resets (a later exceedance sheds a new vortex). The onset
   is located inside the time step by linear interpolation of C_N', so that the loop
   converges with the step.

Loads (about the quarter chord, nose up; chord force toward the leading edge)::

    C_N = C_N^f + C_N^V
    C_M = C_M^att - (1/4 - x_ac) C_N^C + C_M0
          + [K0 + K1 (1 - f'') + K2 sin(pi f''^2)] C_Nalpha alpha_E K_N
          + dC_M(alpha'') - CP_v C_N^V,      CP_v = 0.20 (1 - cos(pi tau_v / T_vl))
    C_C = eta C_Nalpha alpha_E^2 sqrt(f'') f''^(D_f max(0, e)) + dC_C(alpha'')
    e = max(0, |C_N'| - C_N1) - max(0, C_Nalpha |alpha'' - alpha0| - C_N1)
    c_l = C_N cos alpha + C_C sin alpha,      c_d = C_N sin alpha - C_C cos alpha

where ``C_M^att`` is the attached model's moment (its pitch-rate and impulsive terms are
kept), ``K0 = 1/4 - x_ac`` (so that f'' = 1 gives the attached moment back), K1 and K2
are fitted by linear least squares to the airfoil's static c_m on the separated part of
the curve (the centre-of-pressure travel of L-B 1989), CP_v is the travel of the
vortex centre of pressure aft of the quarter chord (held at 0.40 once tau_v >= T_vl),
and D_f is the loss of leading-edge suction after leading-edge separation (L-B 1989),
here driven by the excess ``e`` of C_N' over C_N1 beyond the excess the static curve
already contains at alpha'' (the static suction loss is in dC_C; without this, the
residual would restore in dynamic stall the suction D_f removes). The residuals
dC_M and dC_C are what the static c_m and chord force differ from those forms, so
the static curves are again recovered in the quasi-static limit.

Simplifications against L-B 1989, stated: by default T_f is not modified during vortex
shedding or reattachment (``StallConstants.shedding_lag_factor`` and
``reattachment_lag_factor`` allow it); the breakpoint shift delta-alpha_1 of the
separation curve is not applied; one vortex is shed per exceedance (no secondary
vortices). With f'' = 1 and no leading-edge separation the model is the attached-flow
model exactly (tested to 1e-10).

Linearization (for a later rotor coupling). The state vector is ``STATE_NAMES``: the 8
attached Duhamel integrals, then C_N', f'', alpha'', C_N^V and tau_v. In continuous form
``dC_N'/ds = (C_N^P - C_N')/T_p``, ``df''/ds = (f(alpha_f) - f'')/T_f``,
``dalpha''/ds = (alpha_f - alpha'')/T_f``, ``dC_N^V/ds = -C_N^V/T_v + feed dC_V/ds``,
``dtau_v/ds = 1`` while running. A linearization should treat them as follows:

* attached flow (f = 1 and C_N' < C_N1 along the trim): f'' is clipped and does not
  respond, the stall states are unobservable and the linear model is the attached state
  space (8 states) alone;
* trailing-edge separation without leading-edge separation: the three lags are smooth;
  either keep them (11 states, with df/dalpha and the residual slopes from the static
  tables by finite differences) or, for perturbation frequencies well above 1/T_f,
  freeze the separation point at its trim value f''_0 and use the reduced lift slope
  C_Nalpha K_N(f''_0) and the frozen centre of pressure (the *frozen separation point*
  model);
* leading-edge separation and vortex shedding: the switching of the criterion and of
  the vortex feed is not differentiable. Freeze the switching times along the periodic
  trim (the perturbation does not move stall onset), which gives a linear time-periodic
  system for Floquet analysis, or characterize the loop by a describing function (first
  harmonic of the load response to a small harmonic pitch about the periodic trim).

References
----------
Leishman, J. G., Beddoes, T. S., "A semi-empirical model for dynamic stall", J. American
Helicopter Society 34(3), 1989, 3-17 (the model, Kirchhoff separation, C_N1, T_p, T_f,
T_v, T_vl, K0-K2, the NACA 0012 constants).
Leishman, J. G., *Principles of Helicopter Aerodynamics*, 2nd ed., Cambridge UP, 2006,
Ch. 9 (dynamic stall, the recursive form).
Beddoes, T. S., "Practical computation of unsteady lift", Vertica 8(1), 1984, 55-71
(the recursive deficiency functions).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.aero.airfoil import Airfoil
from rotorelastic.aero.indicial import (
    INPUT_MAP,
    LEISHMAN_BEDDOES,
    N_STATES,
    IndicialConstants,
    attached_flow_channels,
)
from rotorelastic.aero.indicial import STATE_NAMES as ATTACHED_STATE_NAMES
from rotorelastic.aero.kinematics import SectionKinematics
from rotorelastic.aero.loads import SectionGeometry, SectionLoads, _assemble, _forward
from rotorelastic.errors import InputError

FloatArray = NDArray[np.float64]

STALL_STATE_NAMES: tuple[str, ...] = (
    "normal_force_lagged",
    "separation_point_lagged",
    "separation_angle_lagged",
    "vortex_lift",
    "vortex_time",
)
"""The separated-flow states: C_N' (-), f'' (-), alpha'' (rad), C_N^V (-), tau_v
(semichords)."""

STATE_NAMES: tuple[str, ...] = ATTACHED_STATE_NAMES + STALL_STATE_NAMES
"""All states, in order: the 8 attached Duhamel integrals (rad), then the stall states."""

GRID_STEP_DEG = 0.05
"""Spacing (deg) of the static tables the model builds from the airfoil."""

GRID_HALF_WIDTH_DEG = 90.0
"""The static tables span alpha0 +- this (deg)."""

STALL_SEARCH_DEG = 40.0
"""A stall is a maximum of the static c_n within this distance (deg) of alpha0."""


@dataclass(frozen=True)
class CriticalNormalForce:
    """Critical normal force C_N1 for leading-edge separation, against Mach number.

    Parameters
    ----------
    mach : tuple of float
        Mach numbers, strictly increasing (-).
    value : tuple of float
        C_N1 at those Mach numbers (-), positive; linear in between, held at the ends.
    """

    mach: tuple[float, ...]
    value: tuple[float, ...]

    def __post_init__(self) -> None:
        m = np.asarray(self.mach, dtype=float)
        v = np.asarray(self.value, dtype=float)
        if m.ndim != 1 or m.size < 1 or v.shape != m.shape:
            raise InputError(
                "critical_normal_force", f"{m.size} Mach numbers, {v.size} values",
                "one C_N1 per Mach number",
            )
        if np.any(np.diff(m) <= 0.0) or np.any(m < 0.0) or np.any(m >= 1.0):
            raise InputError(
                "critical_normal_force.mach",
                m.tolist(),
                "strictly increasing Mach numbers in [0, 1)",
            )
        if np.any(~np.isfinite(v)) or np.any(v <= 0.0):
            raise InputError(
                "critical_normal_force.value", v.tolist(), "positive finite normal forces"
            )

    def at(self, mach: float) -> float:
        """C_N1 at Mach number ``mach`` (-)."""
        return float(np.interp(mach, self.mach, self.value))


NACA0012_CRITICAL_NORMAL_FORCE = CriticalNormalForce(
    mach=(0.035, 0.072, 0.11, 0.185, 0.215, 0.25, 0.28, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8),
    value=(1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.2, 1.05, 0.92, 0.68, 0.5, 0.18),
)
"""C_N1(M) of the NACA 0012 (Leishman & Beddoes 1989; tabulated with the other constants in
tests/data/dynamic_stall/leishman_beddoes1989_naca0012_constants.csv)."""


@dataclass(frozen=True)
class StallConstants:
    """Time constants and coefficients of the separated-flow and dynamic-stall stages.

    Defaults are the NACA 0012 values of Leishman & Beddoes (1989) at M = 0.3.

    Parameters
    ----------
    pressure_lag : float
        T_p, leading-edge pressure lag (semichords).
    boundary_layer_lag : float
        T_f, separation-point lag (semichords).
    vortex_decay : float
        T_v, decay of the vortex lift (semichords).
    vortex_convection : float
        T_vl, time for the vortex to travel over the chord (semichords).
    critical_normal_force : CriticalNormalForce
        C_N1(M) for leading-edge separation (-).
    chord_force_efficiency : float
        eta, fraction of the leading-edge suction realized (-).
    chord_force_loss : float
        D_f, exponent rate of the suction loss after leading-edge separation (-).
    vortex_centre_of_pressure : float
        Largest aft travel of the vortex centre of pressure from the quarter chord
        (chord fraction); the travel is half of it times (1 - cos(pi tau_v / T_vl)).
    reattachment_lag_factor : float
        Factor on T_f while the flow reattaches (f(alpha_f) > f'') (-). 1 keeps the single
        T_f of L-B 1989 as implemented here; later variants (Leishman & Crouse 1989) slow
        reattachment (factor > 1).
    shedding_lag_factor : float
        Factor on T_f while the flow separates after leading-edge separation (tau_v > 0)
        (-). 1 keeps the single T_f; values < 1 accelerate the trailing-edge separation
        that follows vortex shedding.
    """

    pressure_lag: float = 1.7
    boundary_layer_lag: float = 3.0
    vortex_decay: float = 6.0
    vortex_convection: float = 7.0
    critical_normal_force: CriticalNormalForce = field(
        default_factory=lambda: NACA0012_CRITICAL_NORMAL_FORCE
    )
    chord_force_efficiency: float = 0.95
    chord_force_loss: float = 8.0
    vortex_centre_of_pressure: float = 0.40
    reattachment_lag_factor: float = 1.0
    shedding_lag_factor: float = 1.0

    def __post_init__(self) -> None:
        for key in ("pressure_lag", "boundary_layer_lag", "vortex_decay", "vortex_convection"):
            v = getattr(self, key)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
                raise InputError(f"stall.{key}", v, "a positive finite time constant (semichords)")
        if not isinstance(self.critical_normal_force, CriticalNormalForce):
            raise InputError(
                "stall.critical_normal_force",
                self.critical_normal_force,
                "a CriticalNormalForce (C_N1 against Mach number)",
            )
        if not 0.0 <= self.chord_force_efficiency <= 1.0:
            raise InputError(
                "stall.chord_force_efficiency", self.chord_force_efficiency, "a value in [0, 1]"
            )
        if not (math.isfinite(self.chord_force_loss) and self.chord_force_loss >= 0.0):
            raise InputError("stall.chord_force_loss", self.chord_force_loss, "a value >= 0")
        for key in ("reattachment_lag_factor", "shedding_lag_factor"):
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0.0):
                raise InputError(f"stall.{key}", v, "a positive factor on T_f")
        if not 0.0 <= self.vortex_centre_of_pressure <= 0.75:
            raise InputError(
                "stall.vortex_centre_of_pressure",
                self.vortex_centre_of_pressure,
                "a chord fraction between 0 and 0.75",
            )


def _check_mach(mach: float) -> float:
    m = float(mach)
    if not (math.isfinite(m) and 0.0 <= m < 1.0):
        raise InputError("mach", mach, "a subsonic Mach number in [0, 1)")
    return m


def kirchhoff_factor(f: ArrayLike) -> FloatArray:
    """K_N = ((1 + sqrt f) / 2)^2, Kirchhoff's normal-force factor for separation at f (-)."""
    r = np.sqrt(np.clip(np.asarray(f, dtype=float), 0.0, 1.0))
    return 0.25 * (1.0 + r) ** 2


def _suction(
    alpha_e: ArrayLike, f: ArrayLike, lift_slope: float, efficiency: float
) -> FloatArray:
    """Kirchhoff's leading-edge suction eta C_Nalpha alpha_E^2 sqrt(f) (-)."""
    a = np.asarray(alpha_e, dtype=float)
    ff = np.clip(np.asarray(f, dtype=float), 0.0, 1.0)
    return efficiency * lift_slope * a * a * np.sqrt(ff)


def _moment_shape(f: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """The K1 and K2 shape functions (1 - f) and sin(pi f^2) of the centre-of-pressure travel."""
    ff = np.clip(np.asarray(f, dtype=float), 0.0, 1.0)
    return 1.0 - ff, np.sin(np.pi * ff * ff)


@dataclass(frozen=True)
class StaticSeparation:
    """The static separated-flow description of one airfoil at one Mach number.

    Built by :func:`static_separation`; every array is tabulated on ``alpha`` (rad).

    Attributes
    ----------
    mach : float
        Mach number (-).
    lift_slope, zero_lift, moment_at_zero_lift, aerodynamic_centre : float
        C_Nalpha (1/rad), alpha0 (rad), C_M0 (-) and x_ac (chord fraction) of the airfoil.
    critical_normal_force : float
        C_N1 at this Mach number (-).
    alpha : ndarray (n,)
        Angle of attack grid (rad).
    separation_point : ndarray (n,)
        f(alpha) from the inversion of the static c_n (-).
    normal_force, moment, chord_force : ndarray (n,)
        The airfoil's static c_n, c_m (quarter chord) and c_c (-).
    normal_force_residual, moment_residual, chord_force_residual : ndarray (n,)
        dC_N, dC_M, dC_C: static value minus the Kirchhoff / centre-of-pressure /
        suction forms (-).
    k1, k2 : float
        Fitted centre-of-pressure travel coefficients (chord fractions).
    stall_angle : float or None
        Angle (rad) of the first maximum of the static c_n above alpha0, None if the curve
        has none within ``STALL_SEARCH_DEG``.
    """

    mach: float
    lift_slope: float
    zero_lift: float
    moment_at_zero_lift: float
    aerodynamic_centre: float
    critical_normal_force: float
    alpha: FloatArray
    separation_point: FloatArray
    normal_force: FloatArray
    moment: FloatArray
    chord_force: FloatArray
    normal_force_residual: FloatArray
    moment_residual: FloatArray
    chord_force_residual: FloatArray
    k1: float
    k2: float
    stall_angle: float | None

    @property
    def k0(self) -> float:
        """K0 = 1/4 - x_ac (chord fraction)."""
        return 0.25 - self.aerodynamic_centre

    def at(self, alpha: float) -> tuple[float, float, float, float]:
        """(f, dC_N, dC_M, dC_C) at ``alpha`` (rad), linear between grid points."""
        a = self.alpha
        return (
            float(np.interp(alpha, a, self.separation_point)),
            float(np.interp(alpha, a, self.normal_force_residual)),
            float(np.interp(alpha, a, self.moment_residual)),
            float(np.interp(alpha, a, self.chord_force_residual)),
        )


def static_separation(
    airfoil: Airfoil,
    mach: float,
    constants: StallConstants | None = None,
    dynamic_stall: bool = True,
    from_lift: bool = False,
) -> StaticSeparation:
    """Separation point, centre-of-pressure fit and residuals from an airfoil's static curves.

    Parameters
    ----------
    airfoil : Airfoil
        Any airfoil of :mod:`rotorelastic.aero.airfoil` (analytic or C81 table).
    mach : float
        Mach number, 0 <= M < 1 (-).
    constants : StallConstants, optional
        Supplies C_N1(M), eta and D_f (default: NACA 0012 values).
    dynamic_stall : bool
        Leading-edge separation and vortex shedding are wanted: the static c_n must then
        have a stall (a maximum within 40 deg of zero lift).
    from_lift : bool
        Invert Kirchhoff's relation on the static lift c_l instead of the normal force
        c_n (the rotor's convention, where the attached-flow normal force is applied as
        lift; :func:`stall_tables`). The "normal force" arrays and residuals are then of
        c_l.

    Raises
    ------
    InputError
        ``mach`` outside [0, 1); ``airfoil`` without a positive lift slope, or with no
        stall in its static c_n when ``dynamic_stall`` is True.
    """
    m = _check_mach(mach)
    c = StallConstants() if constants is None else constants
    cna = float(np.asarray(airfoil.lift_slope(m)))
    if not (math.isfinite(cna) and cna > 0.0):
        raise InputError("airfoil.lift_slope", cna, "a positive finite lift slope (1/rad)")
    a0 = float(np.asarray(airfoil.zero_lift_angle(m)))
    cm0 = float(np.asarray(airfoil.moment_at_zero_lift(m)))
    xac = float(np.asarray(airfoil.aerodynamic_centre(m)))
    # without dynamic stall there is no leading-edge separation anywhere
    cn1 = c.critical_normal_force.at(m) if dynamic_stall else math.inf

    n_half = round(GRID_HALF_WIDTH_DEG / GRID_STEP_DEG)
    x = np.radians(GRID_STEP_DEG) * np.arange(-n_half, n_half + 1)  # alpha - alpha0
    alpha = a0 + x
    cl, cd, cm = (np.asarray(v, dtype=float) for v in airfoil.coefficients(alpha, m))
    cn = cl if from_lift else cl * np.cos(alpha) + cd * np.sin(alpha)
    cc = cl * np.sin(alpha) - cd * np.cos(alpha)

    # invert C_N = C_Nalpha x ((1 + sqrt f)/2)^2 for f, clipped to [0, 1]
    linear = cna * x
    attached = np.abs(x) < np.radians(1e-3)
    ratio = np.where(attached, 1.0, cn / np.where(attached, 1.0, linear))
    root = 2.0 * np.sqrt(np.maximum(ratio, 0.0)) - 1.0
    f = np.clip(np.where(root > 0.0, root, 0.0) ** 2, 0.0, 1.0)
    kn = kirchhoff_factor(f)
    cn_kirchhoff = linear * kn
    cn_residual = cn - cn_kirchhoff

    # centre-of-pressure travel: cm - cm0 - K0 cn_K = cn_K (K1 (1 - f) + K2 sin(pi f^2))
    k0 = 0.25 - xac
    s1, s2 = _moment_shape(f)
    target = cm - cm0 - k0 * cn_kirchhoff
    separated = (f < 1.0 - 1e-9) & (np.abs(x) <= np.radians(STALL_SEARCH_DEG))
    k1 = k2 = 0.0
    if np.count_nonzero(separated) >= 2:
        basis = np.stack([cn_kirchhoff * s1, cn_kirchhoff * s2], axis=-1)[separated]
        sol, *_ = np.linalg.lstsq(basis, target[separated], rcond=None)
        k1, k2 = float(sol[0]), float(sol[1])
    cm_residual = target - cn_kirchhoff * (k1 * s1 + k2 * s2)
    cc_residual = cc - _suction(x, f, cna, c.chord_force_efficiency)

    # stall: first local maximum of the static c_n above alpha0
    window = (x > 0.0) & (x <= np.radians(STALL_SEARCH_DEG))
    cn_up = cn[window]
    drop = np.nonzero((cn_up[1:-1] >= cn_up[:-2]) & (cn_up[1:-1] > cn_up[2:]))[0]
    stall = float(alpha[window][drop[0] + 1]) if drop.size else None
    if dynamic_stall and stall is None:
        raise InputError(
            "airfoil",
            getattr(airfoil, "name", type(airfoil).__name__),
            f"an airfoil whose static normal force c_n(alpha) stalls (has a maximum within "
            f"{STALL_SEARCH_DEG:g} deg of zero lift) at M = {m:g}, as dynamic stall was "
            "requested; this one rises monotonically (give a C81 table with post-stall "
            "data, or dynamic_stall=False)",
        )
    for arr in (f, cn, cm, cc, cn_residual, cm_residual, cc_residual):
        arr.setflags(write=False)
    return StaticSeparation(
        mach=m,
        lift_slope=cna,
        zero_lift=a0,
        moment_at_zero_lift=cm0,
        aerodynamic_centre=xac,
        critical_normal_force=cn1,
        alpha=alpha,
        separation_point=f,
        normal_force=cn,
        moment=cm,
        chord_force=cc,
        normal_force_residual=cn_residual,
        moment_residual=cm_residual,
        chord_force_residual=cc_residual,
        k1=k1,
        k2=k2,
        stall_angle=stall,
    )


@dataclass(frozen=True)
class DynamicStallResponse:
    """Histories of a time-marched section (one entry per sample).

    Attributes
    ----------
    time : ndarray (n,)
        Time (s, or the time unit of chord / velocity).
    alpha : ndarray (n,)
        Quarter-chord angle of attack (rad).
    normal_force, moment, chord_force : ndarray (n,)
        C_N, C_M about the quarter chord (nose up) and C_C toward the leading edge (-).
    lift, drag : ndarray (n,)
        c_l and c_d (-).
    states : ndarray (n, 13)
        The state vector (``state_names``) after each sample.
    static : StaticSeparation
        The static description the run used.
    state_names : tuple of str
        Names of the state columns.
    """

    time: FloatArray
    alpha: FloatArray
    normal_force: FloatArray
    moment: FloatArray
    chord_force: FloatArray
    lift: FloatArray
    drag: FloatArray
    states: FloatArray
    static: StaticSeparation
    state_names: tuple[str, ...] = STATE_NAMES

    def state(self, name: str) -> FloatArray:
        """History of one named state."""
        if name not in self.state_names:
            raise InputError("state", name, f"one of {list(self.state_names)}")
        return self.states[:, self.state_names.index(name)]


def _lag_step(deficiency: float, increment: float, ds: float, t: float) -> float:
    """One mid-point Duhamel step of a first-order lag with time constant t (semichords)."""
    return math.exp(-ds / t) * deficiency + math.exp(-0.5 * ds / t) * increment


def dynamic_stall_response(
    alpha: ArrayLike,
    dt: float,
    mach: float,
    velocity: float,
    chord: float,
    airfoil: Airfoil,
    pitch_rate: ArrayLike | None = None,
    constants: StallConstants | None = None,
    indicial: IndicialConstants = LEISHMAN_BEDDOES,
    dynamic_stall: bool = True,
) -> DynamicStallResponse:
    """March the Leishman–Beddoes dynamic-stall model through a prescribed alpha(t), from rest.

    Parameters
    ----------
    alpha : array_like (n,)
        Quarter-chord angle of attack (rad), sampled every ``dt``.
    dt : float
        Time step (s, or the time unit of chord / velocity).
    mach : float
        Mach number, 0 <= M < 1 (-).
    velocity : float
        Section speed V (m/s, or any unit consistent with ``chord`` and ``dt``), positive.
    chord : float
        Chord c (m), positive.
    airfoil : Airfoil
        Supplies the static curves and C_Nalpha, alpha0, C_M0, x_ac at ``mach``.
    pitch_rate : array_like (n,), optional
        q = alpha_dot c / V (-) for pitch about the quarter chord; default from the
        samples by second-order finite differences (``numpy.gradient``).
    constants : StallConstants, optional
        Separated-flow constants (default NACA 0012 at M = 0.3).
    indicial : IndicialConstants
        Attached-flow indicial constants (default Leishman & Nguyen 1990).
    dynamic_stall : bool
        With False, only trailing-edge separation (no leading-edge separation, no vortex).

    Returns
    -------
    DynamicStallResponse
    """
    a = np.asarray(alpha, dtype=float)
    if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)):
        raise InputError("alpha", f"shape {a.shape}", "a finite 1-D history of >= 2 samples (rad)")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0.0):
        raise InputError("dt", dt, "a positive finite time step")
    m = _check_mach(mach)
    if not (math.isfinite(chord) and chord > 0.0):
        raise InputError("chord", chord, "a positive finite chord (m)")
    if not (math.isfinite(velocity) and velocity > 0.0):
        raise InputError("velocity", velocity, "a positive finite speed (m/s)")
    c = StallConstants() if constants is None else constants
    static = static_separation(airfoil, m, c, dynamic_stall)
    if pitch_rate is None:
        q = np.gradient(a, dt) * chord / velocity
    else:
        q = np.broadcast_to(np.asarray(pitch_rate, dtype=float), a.shape).copy()
        if not np.all(np.isfinite(q)):
            raise InputError("pitch_rate", "non-finite entries", "a finite history (-)")

    cna = static.lift_slope
    a0 = static.zero_lift
    lever = 0.25 - static.aerodynamic_centre
    ch = attached_flow_channels(m, velocity, chord, indicial, cna, static.aerodynamic_centre)
    channel_decay = np.exp(-ch.poles * dt)
    channel_half = np.exp(-0.5 * ch.poles * dt)
    direct = ch.direct
    w = ch.deficiency_weights
    ds = 2.0 * velocity * dt / chord
    t_p, t_f = c.pressure_lag, c.boundary_layer_lag
    t_v, t_vl = c.vortex_decay, c.vortex_convection
    cn1 = static.critical_normal_force
    cp_max = c.vortex_centre_of_pressure
    a1, a2 = indicial.A1, indicial.A2

    n = a.size
    out = np.empty((n, 5))
    states = np.empty((n, len(STATE_NAMES)))
    x_att = np.zeros(N_STATES)
    u_prev = np.zeros(N_STATES)
    d_p = d_f = d_a = 0.0
    cnp_prev = f_prev = af_prev = cv_prev = 0.0
    f_lag = 1.0
    cn_lag_prev = 0.0
    running = False
    cnv = 0.0
    tau = 0.0
    for i in range(n):
        u = np.array([a[i] - a0, q[i]])
        uj = INPUT_MAP @ u
        du = uj - u_prev
        x_att = du if i == 0 else channel_decay * x_att + channel_half * du
        u_prev = uj
        y = direct @ u + w @ x_att
        cn_p, cm_att = float(y[0]), float(y[1])
        alpha_e = (a[i] - a0) + 0.5 * q[i] - a1 * x_att[0] - a2 * x_att[1]
        cn_c = cna * alpha_e
        cn_i = cn_p - cn_c

        # leading-edge pressure lag -> effective separation angle
        if i > 0:
            d_p = _lag_step(d_p, cn_p - cnp_prev, ds, t_p)
        cn_lag = cn_p - d_p
        alpha_f = cn_lag / cna + a0
        f_now = float(np.interp(alpha_f, static.alpha, static.separation_point))
        # boundary-layer lag of the separation point and of the angle for the residuals
        if i > 0:
            t_f_now = t_f
            if f_now > f_lag:  # the separation point moves aft: reattachment
                t_f_now *= c.reattachment_lag_factor
            elif running:  # separating after leading-edge separation
                t_f_now *= c.shedding_lag_factor
            d_f = _lag_step(d_f, f_now - f_prev, ds, t_f_now)
            d_a = _lag_step(d_a, alpha_f - af_prev, ds, t_f_now)
        f_lag = min(1.0, max(0.0, f_now - d_f))
        alpha_lag = alpha_f - d_a
        _, dcn, dcm, dcc = static.at(alpha_lag)
        kn = 0.25 * (1.0 + math.sqrt(f_lag)) ** 2
        cn_f = cn_c * kn + cn_i + dcn

        # leading-edge separation and the vortex; the onset is placed inside the step by
        # linear interpolation of C_N', and the vortex is fed for the part of the step
        # it spends over the chord (0 < tau_v <= T_vl)
        exceeded = dynamic_stall and abs(cn_lag) > cn1
        tau_start = tau
        if exceeded and not running:
            previous = abs(cn_lag_prev)
            rise = abs(cn_lag) - previous
            frac = (abs(cn_lag) - cn1) / rise if (i > 0 and rise > 0.0) else 0.0
            tau = ds * min(1.0, max(0.0, frac))
            tau_start = 0.0
            running = True
        elif running and (exceeded or tau < 2.0 * t_vl):
            tau += ds
        else:
            running = False
            tau = tau_start = 0.0
        fed = max(0.0, min(tau, t_vl) - min(tau_start, t_vl)) / ds if running else 0.0
        cv = cn_c * (1.0 - kn)
        if i > 0:
            # decay with T_v while the vortex is over the chord, T_v / 2 after
            past = max(0.0, tau - max(tau_start, t_vl)) / ds if running else 1.0
            vortex_decay = math.exp(-ds * ((1.0 - past) / t_v + past / (0.5 * t_v)))
            cnv = vortex_decay * cnv + fed * math.exp(-0.5 * ds / t_v) * (cv - cv_prev)
        cp_v = 0.5 * cp_max * (1.0 - math.cos(math.pi * min(tau, t_vl) / t_vl))

        s1 = 1.0 - f_lag
        s2 = math.sin(math.pi * f_lag * f_lag)
        cm = (
            cm_att
            - lever * cn_c
            + static.moment_at_zero_lift
            + (lever + static.k1 * s1 + static.k2 * s2) * cn_c * kn
            + dcm
            - cp_v * cnv
        )
        # suction lost to leading-edge separation beyond what the static curve (read at
        # alpha'') already contains
        excess = max(0.0, abs(cn_lag) - cn1) - max(0.0, cna * abs(alpha_lag - a0) - cn1)
        loss = f_lag ** (c.chord_force_loss * max(0.0, excess))
        cc = c.chord_force_efficiency * cna * alpha_e * alpha_e * math.sqrt(f_lag) * loss + dcc
        cn = cn_f + cnv
        out[i] = (cn, cm, cc, 0.0, 0.0)
        states[i, :N_STATES] = x_att
        states[i, N_STATES:] = (cn_lag, f_lag, alpha_lag, cnv, tau)
        cnp_prev, f_prev, af_prev, cv_prev = cn_p, f_now, alpha_f, cv
        cn_lag_prev = cn_lag

    cn_h, cm_h, cc_h = out[:, 0], out[:, 1], out[:, 2]
    cos_a, sin_a = np.cos(a), np.sin(a)
    return DynamicStallResponse(
        time=dt * np.arange(n, dtype=float),
        alpha=a,
        normal_force=cn_h,
        moment=cm_h,
        chord_force=cc_h,
        lift=cn_h * cos_a + cc_h * sin_a,
        drag=cn_h * sin_a - cc_h * cos_a,
        states=states,
        static=static,
    )


@dataclass(frozen=True)
class KirchhoffAirfoil:
    """Static curves of Leishman & Beddoes (1989): Kirchhoff's relation and an exponential f.

    The analytic static description the L-B papers tabulate per airfoil and Mach number,
    for use where no C81 table is at hand (valid for |alpha - alpha0| up to about 30 deg;
    beyond, the curve is Kirchhoff's with f at its floor, not a measured deep-stall
    curve). With ``x = |alpha - alpha0|``::

        f = 1 - 0.3 exp((x - alpha1) / S1)          x <= alpha1
        f = 0.04 + 0.66 exp((alpha1 - x) / S2)      x >  alpha1
        C_N = C_Nalpha (alpha - alpha0) ((1 + sqrt f) / 2)^2
        C_C = eta C_Nalpha (alpha - alpha0)^2 sqrt f
        C_M = C_M0 + [K0 + K1 (1 - f) + K2 sin(pi f^2)] C_N
        c_l = C_N cos alpha + C_C sin alpha,   c_d = C_D0 + C_N sin alpha - C_C cos alpha

    Parameters
    ----------
    lift_slope_value : float
        C_Nalpha (1/rad) at the Mach number of the data (no Mach dependence).
    zero_lift : float
        alpha0 (rad).
    alpha1, s1, s2 : float
        Break angle (rad, f = 0.7 there) and the two decay widths (rad).
    cd0, cm0 : float
        Drag at zero lift and moment at zero lift (-).
    k0, k1, k2 : float
        Centre-of-pressure coefficients (chord fractions); x_ac = 1/4 - k0.
    eta : float
        Chord-force efficiency (-).
    name : str
        Label.
    """

    lift_slope_value: float
    zero_lift: float = 0.0
    alpha1: float = math.radians(15.25)
    s1: float = math.radians(3.0)
    s2: float = math.radians(2.3)
    cd0: float = 0.0
    cm0: float = 0.0
    k0: float = 0.0
    k1: float = 0.0
    k2: float = 0.0
    eta: float = 0.95
    name: str = "kirchhoff"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lift_slope_value) and self.lift_slope_value > 0.0):
            raise InputError(
                "airfoil.lift_slope_value", self.lift_slope_value, "a positive lift slope (1/rad)"
            )
        for key in ("alpha1", "s1", "s2"):
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0.0):
                raise InputError(f"airfoil.{key}", v, "a positive angle (rad)")

    def separation(self, x: ArrayLike) -> FloatArray:
        """Static separation point f at |alpha - alpha0| = x (rad)."""
        xx = np.abs(np.asarray(x, dtype=float))
        below = 1.0 - 0.3 * np.exp((np.minimum(xx, self.alpha1) - self.alpha1) / self.s1)
        above = 0.04 + 0.66 * np.exp((self.alpha1 - np.maximum(xx, self.alpha1)) / self.s2)
        return np.where(xx <= self.alpha1, below, above)

    def coefficients(
        self, alpha: ArrayLike, mach: ArrayLike
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(c_l, c_d, c_m) at ``alpha`` (rad); Mach number ignored."""
        a = np.asarray(alpha, dtype=float)
        a, _ = np.broadcast_arrays(a, np.asarray(mach, dtype=float))
        x = a - self.zero_lift
        f = self.separation(x)
        cn = self.lift_slope_value * x * kirchhoff_factor(f)
        cc = self.eta * self.lift_slope_value * x * x * np.sqrt(f)
        s1, s2 = _moment_shape(f)
        cm = self.cm0 + (self.k0 + self.k1 * s1 + self.k2 * s2) * cn
        cl = cn * np.cos(a) + cc * np.sin(a)
        cd = self.cd0 + cn * np.sin(a) - cc * np.cos(a)
        return cl, cd, cm

    def lift_slope(self, mach: ArrayLike) -> FloatArray:
        """C_Nalpha (1/rad)."""
        return np.full_like(np.asarray(mach, dtype=float), self.lift_slope_value)

    def zero_lift_angle(self, mach: ArrayLike) -> FloatArray:
        """alpha0 (rad)."""
        return np.full_like(np.asarray(mach, dtype=float), self.zero_lift)

    def moment_at_zero_lift(self, mach: ArrayLike) -> FloatArray:
        """C_M0 (-)."""
        return np.full_like(np.asarray(mach, dtype=float), self.cm0)

    def aerodynamic_centre(self, mach: ArrayLike) -> FloatArray:
        """x_ac = 1/4 - K0 (chord fraction)."""
        return np.full_like(np.asarray(mach, dtype=float), 0.25 - self.k0)


# --------------------------------------------------------------------------------------
# Dynamic stall along a periodic (rotor) time history
# --------------------------------------------------------------------------------------

STALL_TABLE_MACH: tuple[float, ...] = tuple(round(0.05 * k, 2) for k in range(20))
"""Mach numbers (0 to 0.95) of the static tables :func:`stall_tables` builds."""

_ROUND_OFF = 1e-12
"""Separation points within this of 1 and residuals below it are the inversion's
round-off of an exactly linear lift curve, flushed to 1 and 0."""


@dataclass(frozen=True)
class StallTables:
    """Static separation tables of one airfoil against Mach number, in the rotor's
    convention (Kirchhoff's relation inverted on the static lift, ``from_lift=True``).

    Attributes
    ----------
    mach : ndarray (nm,)
        Equally spaced Mach numbers (-).
    x : ndarray (na,)
        Equally spaced angles from zero lift, alpha - alpha0 (rad), -90..90 deg.
    separation_point, lift_residual, moment_residual : ndarray (nm, na)
        f, dC_L = c_l - C_Lalpha x K_N(f), dC_M (the centre-of-pressure residual) (-).
    k1, k2 : ndarray (nm,)
        Centre-of-pressure coefficients per Mach number (chord fractions).
    stall_angle : float
        Stall angle from zero lift at the lowest Mach number (rad).
    constants : StallConstants
        The separated-flow constants the tables go with.
    """

    mach: FloatArray
    x: FloatArray
    separation_point: FloatArray
    lift_residual: FloatArray
    moment_residual: FloatArray
    k1: FloatArray
    k2: FloatArray
    stall_angle: float
    constants: StallConstants

    def _weights(self, grid: FloatArray, v: FloatArray) -> tuple[NDArray[np.int_], FloatArray]:
        step = grid[1] - grid[0]
        t = np.clip((v - grid[0]) / step, 0.0, grid.size - 1.0)
        i = np.minimum(t.astype(int), grid.size - 2)
        return i, t - i

    def lookup(self, table: FloatArray, mach: ArrayLike, x: ArrayLike) -> FloatArray:
        """Bilinear interpolation of a (nm, na) table at (mach, x), held at the ends."""
        m, xx = np.broadcast_arrays(np.asarray(mach, float), np.asarray(x, float))
        im, wm = self._weights(self.mach, m)
        ix, wx = self._weights(self.x, xx)
        lo = table[im, ix] * (1.0 - wx) + table[im, ix + 1] * wx
        hi = table[im + 1, ix] * (1.0 - wx) + table[im + 1, ix + 1] * wx
        return lo * (1.0 - wm) + hi * wm

    def per_mach(self, values: FloatArray, mach: ArrayLike) -> FloatArray:
        """Linear interpolation of a per-Mach quantity (nm,)."""
        return np.interp(np.asarray(mach, float), self.mach, values)

    def critical_normal_force(self, mach: ArrayLike) -> FloatArray:
        """C_N1(M) (-)."""
        c = self.constants.critical_normal_force
        return np.interp(np.asarray(mach, float), c.mach, c.value)


def stall_tables(
    airfoil: Airfoil,
    constants: StallConstants | None = None,
    mach: tuple[float, ...] = STALL_TABLE_MACH,
    where: str = "airfoil",
) -> StallTables:
    """The static tables of a rotor's airfoil for :func:`periodic_stall`.

    Parameters
    ----------
    airfoil : Airfoil
        One airfoil for the whole span (analytic or C81 table).
    constants : StallConstants, optional
        Default NACA 0012 (L-B 1989).
    mach : tuple of float
        Equally spaced Mach numbers of the tables (-).
    where : str
        The field named in the error (the caller's path to the airfoil).

    Raises
    ------
    InputError
        The airfoil's static lift has no stall (no maximum within ``STALL_SEARCH_DEG`` of
        zero lift at the lowest table Mach number: an analytic airfoil, lift linear up to
        90 deg), or the airfoil changes along the span.
    """
    c = StallConstants() if constants is None else constants
    if hasattr(airfoil, "airfoils") and hasattr(airfoil, "weights"):
        raise InputError(where, type(airfoil).__name__,
                         "one airfoil along the span for dynamic stall (spanwise airfoils "
                         "are not supported by the dynamic-stall option)")
    m = np.asarray(mach, float)
    if m.ndim != 1 or m.size < 2 or np.any(np.abs(np.diff(m) - (m[1] - m[0])) > 1e-9):
        raise InputError("stall.mach", m.tolist(), "at least two equally spaced Mach numbers")
    rows = [static_separation(airfoil, float(mk), c, dynamic_stall=False, from_lift=True)
            for mk in m]
    if rows[0].stall_angle is None:
        raise InputError(
            where,
            getattr(airfoil, "name", type(airfoil).__name__),
            f"an airfoil whose static lift c_l(alpha) stalls (has a maximum within "
            f"{STALL_SEARCH_DEG:g} deg of zero lift; at M = {m[0]:g} this one rises "
            "monotonically, as an analytic airfoil's linear lift does): a C81 table with "
            "post-stall data or a KirchhoffAirfoil, or the attached-flow unsteady option",
        )

    def stack(name: str) -> FloatArray:
        return np.stack([np.asarray(getattr(r, name), float) for r in rows])

    f = stack("separation_point")
    f = np.where(f >= 1.0 - _ROUND_OFF, 1.0, f)
    dcl, dcm = stack("normal_force_residual"), stack("moment_residual")
    dcl = np.where(np.abs(dcl) <= _ROUND_OFF, 0.0, dcl)
    dcm = np.where(np.abs(dcm) <= _ROUND_OFF, 0.0, dcm)
    x = np.asarray(rows[0].alpha - rows[0].zero_lift, float)
    out = [f, dcl, dcm]
    for arr in out:
        arr.setflags(write=False)
    return StallTables(mach=m, x=x, separation_point=f, lift_residual=dcl,
                       moment_residual=dcm, k1=np.array([r.k1 for r in rows]),
                       k2=np.array([r.k2 for r in rows]),
                       stall_angle=float(rows[0].stall_angle) - rows[0].zero_lift,
                       constants=c)


@dataclass(frozen=True)
class StallHistory:
    """The separated-flow states along a history (first axis: the instants).

    Attributes
    ----------
    normal_force_lagged : ndarray
        C_N' (-).
    separation_point : ndarray
        f'' (-).
    separation_angle : ndarray
        x'' = alpha'' - alpha0 (rad).
    vortex_lift : ndarray
        C_N^V (-).
    vortex_time : ndarray
        tau_v (semichords).
    revolutions : int
        Revolutions marched until periodic (0 for a selection).
    change : float
        Largest change of the states and load increments over the last revolution.
    """

    normal_force_lagged: FloatArray
    separation_point: FloatArray
    separation_angle: FloatArray
    vortex_lift: FloatArray
    vortex_time: FloatArray
    revolutions: int = 0
    change: float = 0.0

    def take(self, index: ArrayLike) -> StallHistory:
        """The states at some instants (``index`` into the first axis)."""
        i = np.asarray(index)
        t = {k: np.take(getattr(self, k), i, axis=0) for k in _HISTORY_FIELDS}
        return StallHistory(t["normal_force_lagged"], t["separation_point"],
                            t["separation_angle"], t["vortex_lift"], t["vortex_time"])

    @property
    def attached(self) -> NDArray[np.bool_]:
        """Points (trailing axes) attached at every instant: f'' = 1 and no vortex."""
        return np.all((self.separation_point == 1.0) & (self.vortex_lift == 0.0)
                      & (self.vortex_time == 0.0), axis=0)


_HISTORY_FIELDS = ("normal_force_lagged", "separation_point", "separation_angle",
                   "vortex_lift", "vortex_time")


def periodic_stall(
    tables: StallTables,
    potential_normal_force: ArrayLike,
    circulatory_normal_force: ArrayLike,
    lift_slope: ArrayLike,
    mach: ArrayLike,
    speed: ArrayLike,
    chord: ArrayLike,
    reversed_flow: ArrayLike,
    period: float = 2.0 * math.pi,
    tol: float = 1e-10,
    max_revolutions: int = 20,
) -> StallHistory:
    """March the separated-flow stages over a periodic history until it repeats.

    The attached-flow loads of the history (``potential_normal_force`` C_N^P, the
    circulatory part C_N^C = C_Lalpha alpha_E) are given, already periodic; the stages 2-3
    of the module docstring (the pressure lag, the separation-point lag, leading-edge
    separation and the vortex) are marched with the same recursions as
    :func:`dynamic_stall_response`, in the distance ``ds = 2 U dt / c`` travelled over
    each interval (U the mean of its ends), revolution after revolution from rest until
    the states and the load increments of :func:`stall_increments` change by less than
    ``tol`` over a revolution. The lags decay by exp(-s_rev / T) per revolution
    (s_rev = 4 pi U / c, some hundred semichords on a rotor), so two or three
    revolutions settle them; the vortex switching then repeats. Where the flow is
    reversed (``reversed_flow``) the section is taken as attached (no stall
    increment) and the lags restart from rest where it meets the leading edge again.

    Parameters
    ----------
    tables : StallTables
    potential_normal_force, circulatory_normal_force : array_like (N, ...)
        C_N^P and C_N^C (-) at N equally spaced instants of one period.
    lift_slope : array_like (N, ...)
        C_Lalpha (1/rad).
    mach, speed, chord : array_like (N, ...)
        Mach number (-), section speed and chord (any consistent units: ``speed`` in
        chord per unit of ``period``).
    reversed_flow : array_like of bool (N, ...)
        The air meets the trailing edge.
    period : float
        Length of the period (the time unit of ``speed``; 2 pi for azimuth).
    tol : float
        Periodicity tolerance (absolute, on C_N', f'', x'' (rad), C_N^V and the load
        increments).
    max_revolutions : int
        Revolutions before giving up.

    Raises
    ------
    SolutionError
        The states do not repeat within ``tol`` in ``max_revolutions`` (with the change
        of each revolution).
    """
    from rotorelastic.errors import SolutionError

    cnp = np.asarray(potential_normal_force, float)
    cnc, cna, m, u, ch, rev = np.broadcast_arrays(
        np.asarray(circulatory_normal_force, float), np.asarray(lift_slope, float),
        np.asarray(mach, float), np.asarray(speed, float), np.asarray(chord, float),
        np.asarray(reversed_flow, bool))
    n = cnp.shape[0]
    c = tables.constants
    h = period / n
    t_p, t_f = c.pressure_lag, c.boundary_layer_lag
    t_v, t_vl = c.vortex_decay, c.vortex_convection
    cn1 = tables.critical_normal_force(m)
    # distance travelled over the interval ending at sample k (semichords)
    u_mean = 0.5 * (u + np.roll(u, 1, axis=0))
    ds_all = np.maximum(2.0 * u_mean * h / ch, 1e-300)
    shape = cnp.shape[1:]
    zeros = np.zeros(shape)
    d_p, d_f, d_a, cnv, tau = zeros.copy(), zeros.copy(), zeros.copy(), zeros.copy(), zeros.copy()
    running = np.zeros(shape, bool)
    restart = np.ones(shape, bool)  # from rest at the first sample
    prev = dict(cnp=zeros.copy(), f=zeros.copy(), xf=zeros.copy(), cv=zeros.copy(),
                cnl=zeros.copy())
    out = np.empty((5, *cnp.shape))
    last = None
    history: list[float] = []
    for rev_count in range(1, max_revolutions + 1):
        for k in range(n):
            ds = ds_all[k]
            back = rev[k]
            fresh = restart | back
            d_p = np.where(fresh, 0.0, np.exp(-ds / t_p) * d_p
                           + np.exp(-0.5 * ds / t_p) * (cnp[k] - prev["cnp"]))
            cn_lag = cnp[k] - d_p
            x_f = cn_lag / cna[k]
            f_now = tables.lookup(tables.separation_point, m[k], x_f)
            t_fk = np.where(f_now > prev["f"], t_f * c.reattachment_lag_factor,
                            np.where(running, t_f * c.shedding_lag_factor, t_f))
            e1, e2 = np.exp(-ds / t_fk), np.exp(-0.5 * ds / t_fk)
            d_f = np.where(fresh, 0.0, e1 * d_f + e2 * (f_now - prev["f"]))
            d_a = np.where(fresh, 0.0, e1 * d_a + e2 * (x_f - prev["xf"]))
            f_lag = np.clip(f_now - d_f, 0.0, 1.0)
            x_lag = x_f - d_a
            kn = 0.25 * (1.0 + np.sqrt(f_lag)) ** 2
            # leading-edge separation: onset placed inside the interval (as the 2-D march)
            exceeded = (np.abs(cn_lag) > cn1[k]) & ~back
            start = exceeded & ~running
            rise = np.abs(cn_lag) - np.abs(prev["cnl"])
            frac = np.where((rise > 0.0) & ~fresh,
                            (np.abs(cn_lag) - cn1[k]) / np.where(rise > 0.0, rise, 1.0), 0.0)
            cont = running & (exceeded | (tau < 2.0 * t_vl)) & ~back
            tau_start = np.where(cont, tau, 0.0)
            tau = np.where(start, ds * np.clip(frac, 0.0, 1.0), np.where(cont, tau + ds, 0.0))
            running = start | cont
            fed = np.where(running, np.maximum(0.0, np.minimum(tau, t_vl)
                                               - np.minimum(tau_start, t_vl)) / ds, 0.0)
            cv = cnc[k] * (1.0 - kn)
            past = np.where(running, np.maximum(0.0, tau - np.maximum(tau_start, t_vl)) / ds,
                            1.0)
            decay = np.exp(-ds * ((1.0 - past) / t_v + past / (0.5 * t_v)))
            cnv = np.where(fresh, 0.0,
                           decay * cnv + fed * np.exp(-0.5 * ds / t_v) * (cv - prev["cv"]))
            # reversed flow is taken as attached: f'' = 1, no vortex
            out[:, k] = (cn_lag, np.where(back, 1.0, f_lag), x_lag, cnv, tau)
            prev = dict(cnp=cnp[k], f=f_now, xf=x_f, cv=cv, cnl=cn_lag)
            restart = back
        # compare the states, the vortex clock up to where it stops mattering
        now = out.copy()
        now[4] = np.minimum(now[4], t_vl)
        if last is not None:
            change = float(np.abs(now - last).max()) if now.size else 0.0
            history.append(change)
            if change <= tol:
                return StallHistory(out[0].copy(), out[1].copy(), out[2].copy(),
                                    out[3].copy(), out[4].copy(),
                                    revolutions=rev_count, change=change)
        last = now
    raise SolutionError(f"dynamic stall did not become periodic in {max_revolutions} "
                        f"revolutions (tol {tol:g})", tuple(history))


def stall_increments(
    tables: StallTables,
    history: StallHistory,
    circulatory_normal_force: ArrayLike,
    effective_angle: ArrayLike,
    three_quarter_angle: ArrayLike,
    angle: ArrayLike,
    lift_slope: ArrayLike,
    aerodynamic_centre: ArrayLike,
    mach: ArrayLike,
    reversed_flow: ArrayLike,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Lift, quarter-chord moment and drag increments of separation over attached flow.

    In the rotor's convention (attached normal force applied as lift), with the
    separated-flow states of ``history`` at the same instants::

        dC_L = C_N^C (K_N(f'') - 1) + dC_L(x'') + C_N^V
        dC_M = [(K0 + K1 (1 - f'') + K2 sin(pi f''^2)) K_N - K0] C_N^C + dC_M(x'')
               - CP_v C_N^V
        dC_C = eta C_Lalpha alpha_E^2 (sqrt(f'') f''^(D_f e) - 1)
        dC_D = (dC_L - dC_L,s) sin alpha - (dC_C - dC_C,s) cos alpha

    where ``_s`` are the same forms quasi-statically at the three-quarter-chord angle
    (f = f(x_34), no vortex): the airfoil's drag at that angle already carries the
    static separation, the increment is the dynamic part. With f'' = 1, no vortex and
    vanishing residuals (attached throughout) every increment is zero; in the
    quasi-static limit dC_L and dC_M return the airfoil's static lift and moment from
    the linear ones and dC_D vanishes. Zero in reversed flow.

    Parameters
    ----------
    circulatory_normal_force : C_N^C = C_Lalpha alpha_E (-).
    effective_angle : alpha_E (rad).
    three_quarter_angle : x_34 = alpha_34 - alpha0 (rad).
    angle : quarter-chord angle alpha (rad) of the airfoil meeting the air.
    lift_slope, aerodynamic_centre, mach : C_Lalpha (1/rad), x_ac (-), M (-).
    reversed_flow : bool.
    """
    c = tables.constants
    cnc = np.asarray(circulatory_normal_force, float)
    ae = np.asarray(effective_angle, float)
    x34 = np.asarray(three_quarter_angle, float)
    m = np.asarray(mach, float)
    cna = np.asarray(lift_slope, float)
    lever = 0.25 - np.asarray(aerodynamic_centre, float)
    f = history.separation_point
    kn = kirchhoff_factor(f)
    x_lag = history.separation_angle
    cnv = history.vortex_lift
    s1, s2 = _moment_shape(f)
    k1, k2 = tables.per_mach(tables.k1, m), tables.per_mach(tables.k2, m)
    d_cl = cnc * (kn - 1.0) + tables.lookup(tables.lift_residual, m, x_lag) + cnv
    cp_v = 0.5 * c.vortex_centre_of_pressure * (
        1.0 - np.cos(np.pi * np.minimum(history.vortex_time, c.vortex_convection)
                     / c.vortex_convection))
    d_cm = (((lever + k1 * s1 + k2 * s2) * kn - lever) * cnc
            + tables.lookup(tables.moment_residual, m, x_lag) - cp_v * cnv)
    cn1 = tables.critical_normal_force(m)
    excess = (np.maximum(0.0, np.abs(history.normal_force_lagged) - cn1)
              - np.maximum(0.0, cna * np.abs(x_lag) - cn1))
    loss = f ** (c.chord_force_loss * np.maximum(0.0, excess))
    eta = c.chord_force_efficiency
    d_cc = eta * cna * ae * ae * (np.sqrt(f) * loss - 1.0)
    f_s = tables.lookup(tables.separation_point, m, x34)
    d_cl_s = cna * x34 * (kirchhoff_factor(f_s) - 1.0) + tables.lookup(
        tables.lift_residual, m, x34)
    d_cc_s = eta * cna * x34 * x34 * (np.sqrt(f_s) - 1.0)
    a = np.asarray(angle, float)
    d_cd = (d_cl - d_cl_s) * np.sin(a) - (d_cc - d_cc_s) * np.cos(a)
    fwd = ~np.asarray(reversed_flow, bool)
    return (np.where(fwd, d_cl, 0.0), np.where(fwd, d_cm, 0.0), np.where(fwd, d_cd, 0.0))


def with_stall_increments(
    loads: SectionLoads,
    kinematics: SectionKinematics,
    geometry: SectionGeometry,
    lift: ArrayLike,
    moment: ArrayLike,
    drag: ArrayLike,
) -> SectionLoads:
    """Section loads with coefficient increments added in the frame of the airfoil that
    meets the air (lift, quarter-chord moment, drag; :func:`stall_increments`) and the
    forces re-resolved as the load models do. Zero increments give the loads unchanged."""
    fw = _forward(kinematics, geometry)
    d_cl = np.asarray(lift, float)
    cl_f = fw.sign * loads.cl + d_cl
    cm_f = fw.sign * loads.cm + np.asarray(moment, float) + d_cl * (fw.elastic_axis - 0.25)
    return _assemble(kinematics, geometry, fw, cl_f, loads.cd + np.asarray(drag, float),
                     cm_f, loads.alpha_effective)
