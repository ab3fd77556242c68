"""Section loads: quasi-steady and Leishman–Beddoes models, resolved for the structure.

A load model turns :class:`~rotorelastic.aero.kinematics.SectionKinematics` and a
:class:`SectionGeometry` into :class:`SectionLoads`: lift and drag per unit span, the
pitching moment about the elastic axis, and the distributed force resolved in the
section's unpitched deformed frame (xi, eta0, zeta0) and in the hub-rotating frame. These
are the L_u, L_v, L_w and M_phi of the seed paper's virtual work, Eq. (7) (see
:func:`virtual_work_loads`).

Quasi-steady model (Theodorsen's theory with C(k) = 1, Bisplinghoff et al. 1955), pitch
about the elastic axis x_ea, b = c/2, written about the quarter chord::

    alpha_34 = alpha + theta_dot (3/4 - x_ea) c / U          (three-quarter-chord angle)
    c_l  = c_l,airfoil(alpha_34, M) + (pi b / U^2) (w_dot_qc + b theta_ddot / 2)
    c_mqc = c_m,airfoil(alpha_34, M) - (a(M) / 16) theta_dot c / U
            - (pi b / (2 U^2)) (w_dot_qc / 2 + 3 b theta_ddot / 8)
    c_m,ea = c_mqc + c_l (x_ea - 1/4)

where w_dot_qc is the rate of the normal wash at the quarter chord. The circulatory
terms carry the airfoil's Mach-dependent lift slope (compressibility); the apparent-mass
terms are incompressible. The pitch-damping term -(a/16) q matches the steady limit of
the Leishman–Beddoes moment, so both models agree as the reduced frequency vanishes.

Reversed flow (U_T < 0): the section is analysed as the airfoil read backwards. The
chord is mirrored (leading and trailing edges swap, x -> 1 - x, rotation rates change
sign), the loads of the mirrored airfoil are computed in its own forward-flow frame, and
they are mapped back (lift and moment change sign, drag does not). The airfoil's
coefficients for the mirrored problem come from its tables at the real reversed-flow
angle near +-180 deg, so a C81 table's reversed-flow data are used as tabulated.

Normal force and lift are not distinguished (attached flow, small angle in the frame
of the airfoil that meets the air).

References
----------
Theodorsen, T., NACA Report 496, 1935.
Bisplinghoff, R. L., Ashley, H., Halfman, R. L., *Aeroelasticity*, 1955, Ch. 5.
Johnson, W., *Helicopter Theory*, 1980, Ch. 13 (section loads, reversed flow).
Leishman, J. G., Nguyen, K. Q., AIAA Journal 28(5), 1990.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.aero.airfoil import Airfoil, naca0012, wrap_angle
from rotorelastic.aero.indicial import (
    INPUT_MAP,
    LEISHMAN_BEDDOES,
    N_STATES,
    AttachedFlowChannels,
    IndicialConstants,
    attached_flow_channels,
)
from rotorelastic.aero.kinematics import SectionKinematics
from rotorelastic.aero.leishman_beddoes import (
    AttachedFlowStateSpace,
    attached_flow_state_space,
    state_derivative,
)
from rotorelastic.errors import InputError
from rotorelastic.frames import undeformed_to_rotating

FloatArray = NDArray[np.float64]

SPEED_FLOOR = 1e-12
"""Relative air speed below which a section carries no load direction (the loads'
floor of 1 / U; the compiled rotor loads read it too)."""


@dataclass(frozen=True)
class SectionGeometry:
    """Chord, elastic-axis position and air density at the sections.

    Parameters
    ----------
    chord : array_like
        Chord c (length; c/R in the nondimensional system).
    elastic_axis : array_like
        Elastic axis (pitch axis), chord fraction aft of the leading edge (-).
    air_density : float
        rho (mass / length^3). In the rotor's nondimensional system use rho R^3 / (m0 R),
        i.e. rho R^2 / m0, so that loads come out in m0 Omega^2 R.
    """

    chord: ArrayLike
    elastic_axis: ArrayLike = 0.25
    air_density: float = 1.225

    def __post_init__(self) -> None:
        c = np.asarray(self.chord, dtype=float)
        if np.any(~np.isfinite(c)) or np.any(c <= 0.0):
            raise InputError("section.chord", self.chord, "positive finite chords")
        e = np.asarray(self.elastic_axis, dtype=float)
        if np.any(e < -1.0) or np.any(e > 2.0):
            raise InputError(
                "section.elastic_axis", self.elastic_axis, "a chord fraction, roughly 0 to 1"
            )
        if not self.air_density > 0.0:
            raise InputError("section.air_density", self.air_density, "a positive density")


@dataclass(frozen=True)
class SectionLoads:
    """Distributed aerodynamic loads at the sections.

    Attributes
    ----------
    lift, drag : ndarray
        Per unit span, perpendicular and parallel to the in-plane relative wind (force /
        length). Lift follows the C81 sign convention (see :mod:`.airfoil`); in reversed
        flow positive lift points down.
    moment : ndarray
        Pitching moment about the elastic axis per unit span, nose up (force).
    cl, cd, cm : ndarray
        The coefficients (-); cm about the elastic axis.
    force_section : ndarray (..., 3)
        Force per span in the unpitched deformed frame (xi, eta0, zeta0): radial,
        edgewise (toward the leading edge), flapwise (up) (force / length).
    force_rotating : ndarray (..., 3)
        The same force in the hub-rotating frame.
    alpha_effective : ndarray
        Angle the airfoil tables were read at (three-quarter chord; rad).
    """

    lift: FloatArray
    drag: FloatArray
    moment: FloatArray
    cl: FloatArray
    cd: FloatArray
    cm: FloatArray
    force_section: FloatArray
    force_rotating: FloatArray
    alpha_effective: FloatArray


@dataclass(frozen=True)
class _Forward:
    """Quantities of the airfoil that meets the air (mirrored in reversed flow)."""

    sign: FloatArray  # +1 forward, -1 reversed
    alpha: FloatArray
    pitch_rate: FloatArray
    pitch_acceleration: FloatArray
    elastic_axis: FloatArray
    speed: FloatArray
    chord: FloatArray
    normal_wash_rate: FloatArray
    mach: FloatArray


def _forward(kin: SectionKinematics, geom: SectionGeometry) -> _Forward:
    rev = kin.reversed_flow
    sign = np.where(rev, -1.0, 1.0)
    shape = kin.alpha.shape
    alpha = np.where(rev, -wrap_angle(kin.alpha - np.pi), kin.alpha)
    xea = np.broadcast_to(np.asarray(geom.elastic_axis, float), shape)
    return _Forward(
        sign=sign,
        alpha=alpha,
        pitch_rate=sign * kin.pitch_rate,
        pitch_acceleration=sign * kin.pitch_acceleration,
        elastic_axis=np.where(rev, 1.0 - xea, xea),
        speed=np.maximum(kin.speed, SPEED_FLOOR),
        chord=np.broadcast_to(np.asarray(geom.chord, float), shape),
        normal_wash_rate=kin.normal_wash_rate,
        mach=kin.mach,
    )


def _airfoil_forward(
    airfoil: Airfoil, alpha_f: FloatArray, mach: FloatArray, sign: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Airfoil (cl, cd, cm about the quarter chord) in the forward frame of the airfoil
    that meets the air."""
    rev = sign < 0.0
    lookup = np.where(rev, wrap_angle(np.pi - alpha_f), alpha_f)
    cl, cd, cm = airfoil.coefficients(lookup, mach)
    cl_f = sign * cl
    # reversed: the real quarter chord is at 3/4 of the mirrored chord; move to 1/4
    cm_f = np.where(rev, -cm - 0.5 * cl_f, cm)
    return cl_f, cd, cm_f


def reversed_slope_factor(airfoil: Airfoil, sign: FloatArray) -> FloatArray:
    """The airfoil's reversed-flow lift-slope factor where ``sign`` < 0 (reversed flow), 1
    elsewhere."""
    factor = np.asarray(getattr(airfoil, "reversed_lift_factor", 1.0), dtype=float)
    return np.where(sign < 0.0, factor, 1.0)


def _assemble(
    kin: SectionKinematics,
    geom: SectionGeometry,
    fw: _Forward,
    cl_f: FloatArray,
    cd: FloatArray,
    cm_ea_f: FloatArray,
    alpha_eff: FloatArray,
) -> SectionLoads:
    cl = fw.sign * cl_f
    cm = fw.sign * cm_ea_f
    u = kin.speed
    qdyn = 0.5 * geom.air_density * u * u
    c = fw.chord
    lift = qdyn * c * cl
    drag = qdyn * c * cd
    moment = qdyn * c * c * cm
    inv_u = np.where(u > SPEED_FLOOR, 1.0 / np.maximum(u, SPEED_FLOOR), 0.0)
    f_eta = (-lift * kin.u_p - drag * kin.u_t) * inv_u
    f_zeta = (lift * kin.u_t - drag * kin.u_p) * inv_u
    f_xi = 0.5 * geom.air_density * c * cd * u * kin.u_r
    f_sec = np.stack([f_xi, f_eta, f_zeta], axis=-1)
    f_rot = np.einsum("...ij,...j->...i", kin.slope_rotation, f_sec)
    return SectionLoads(
        lift=lift,
        drag=drag,
        moment=moment,
        cl=cl,
        cd=cd,
        cm=cm,
        force_section=f_sec,
        force_rotating=f_rot,
        alpha_effective=alpha_eff,
    )


@runtime_checkable
class SectionLoadModel(Protocol):
    """What the rotor asks of a section-load model: loads from kinematics and geometry.

    :class:`QuasiSteady` is one; the Leishman–Beddoes states are carried by the unsteady
    rotor equations (``rotor.unsteady``) on top of such a model. ``airfoil`` is the
    airfoil the model reads (the rotor replaces it for spanwise airfoils).
    """

    @property
    def airfoil(self) -> Airfoil: ...

    def loads(self, kin: SectionKinematics, geometry: SectionGeometry) -> SectionLoads: ...


@dataclass(frozen=True)
class QuasiSteady:
    """Quasi-steady thin-airfoil loads with apparent mass (see the module docstring).

    Parameters
    ----------
    airfoil : Airfoil
        Section coefficients (default NACA 0012 analytic).
    noncirculatory : bool
        Include the apparent-mass (noncirculatory) lift and moment.
    three_quarter_chord : bool
        Read the airfoil at the three-quarter-chord angle (pitch-rate lift) and add the
        pitch-rate damping moment.
    """

    airfoil: Airfoil = field(default_factory=naca0012)
    noncirculatory: bool = True
    three_quarter_chord: bool = True

    n_states = 0

    def loads(self, kin: SectionKinematics, geometry: SectionGeometry) -> SectionLoads:
        """Section loads for the given kinematics (vectorized over any shape)."""
        fw = _forward(kin, geometry)
        c, u = fw.chord, fw.speed
        b = 0.5 * c
        q = fw.pitch_rate * c / u
        if self.three_quarter_chord:
            a34 = fw.alpha + q * (0.75 - fw.elastic_axis)
        else:
            a34 = fw.alpha
        cl_f, cd, cm_f = _airfoil_forward(self.airfoil, a34, fw.mach, fw.sign)
        if self.three_quarter_chord:
            slope = self.airfoil.lift_slope(fw.mach) * reversed_slope_factor(self.airfoil, fw.sign)
            cm_f = cm_f - slope * q / 16.0
        if self.noncirculatory:
            wdot_qc = fw.normal_wash_rate - (fw.elastic_axis - 0.25) * c * fw.pitch_acceleration
            thdd = fw.pitch_acceleration
            cl_f = cl_f + np.pi * b / (u * u) * (wdot_qc + 0.5 * b * thdd)
            cm_f = cm_f - 0.5 * np.pi * b / (u * u) * (0.5 * wdot_qc + 0.375 * b * thdd)
        cm_ea = cm_f + cl_f * (fw.elastic_axis - 0.25)
        alpha_eff = wrap_angle(fw.sign * a34 + np.where(fw.sign < 0, np.pi, 0.0))
        return _assemble(kin, geometry, fw, cl_f, cd, cm_ea, alpha_eff)


@dataclass(frozen=True)
class LeishmanBeddoes:
    """Leishman–Beddoes attached-flow unsteady loads with 8 states per section.

    The model is used through :meth:`state_derivative`: the rotor integrates the states
    (or appends the linear matrices of :meth:`state_space` to a stability analysis).
    Its constants are shared by the state-space and recursive forms
    (:mod:`rotorelastic.aero.leishman_beddoes`).

    Parameters
    ----------
    constants : IndicialConstants
        Indicial constant set (default Leishman & Nguyen 1990).
    airfoil : Airfoil
        Supplies C_Nalpha(M), alpha0, cm0, x_ac and the drag.
    """

    constants: IndicialConstants = LEISHMAN_BEDDOES
    airfoil: Airfoil = field(default_factory=naca0012)

    n_states = N_STATES

    def channels(self, kin: SectionKinematics, geometry: SectionGeometry) -> AttachedFlowChannels:
        """Poles and weights at the current flow conditions (shape of the kinematics)."""
        fw = _forward(kin, geometry)
        return self._channels(fw)

    def _channels(self, fw: _Forward) -> AttachedFlowChannels:
        slope = self.airfoil.lift_slope(fw.mach) * reversed_slope_factor(self.airfoil, fw.sign)
        return attached_flow_channels(
            fw.mach,
            fw.speed,
            fw.chord,
            self.constants,
            slope,
            self.airfoil.aerodynamic_centre(fw.mach),
        )

    def inputs(
        self, kin: SectionKinematics, geometry: SectionGeometry
    ) -> tuple[FloatArray, FloatArray]:
        """(alpha at the quarter chord minus alpha0 (rad), q = theta_dot c / U (-))."""
        fw = _forward(kin, geometry)
        return self._inputs(fw)

    def _inputs(self, fw: _Forward) -> tuple[FloatArray, FloatArray]:
        q = fw.pitch_rate * fw.chord / fw.speed
        alpha_qc = fw.alpha - q * (fw.elastic_axis - 0.25)
        return alpha_qc - self.airfoil.zero_lift_angle(fw.mach), q

    def state_derivative(
        self, kin: SectionKinematics, geometry: SectionGeometry, states: ArrayLike,
        channels: AttachedFlowChannels | None = None,
    ) -> tuple[FloatArray, SectionLoads]:
        """State derivatives (..., 8) (rad) and loads at the given states (rad time).

        ``channels``: :meth:`channels` of the same kinematics and geometry where the
        caller has them (they are not formed again).
        """
        fw = _forward(kin, geometry)
        ch = self._channels(fw) if channels is None else channels
        alpha_in, q = self._inputs(fw)
        x = np.asarray(states, dtype=float)
        if x.shape[-1:] != (N_STATES,):
            raise InputError("aero_states", f"shape {x.shape}", f"shape (..., {N_STATES})")
        dxdt, y = state_derivative(ch, x, alpha_in, q)
        cn = y[..., 0]
        cm_qc = y[..., 1] + self.airfoil.moment_at_zero_lift(fw.mach)
        a34 = fw.alpha + q * (0.75 - fw.elastic_axis)
        _, cd, _ = _airfoil_forward(self.airfoil, a34, fw.mach, fw.sign)
        cm_ea = cm_qc + cn * (fw.elastic_axis - 0.25)
        alpha_eff = wrap_angle(fw.sign * a34 + np.where(fw.sign < 0, np.pi, 0.0))
        return dxdt, _assemble(kin, geometry, fw, cn, cd, cm_ea, alpha_eff)

    def steady_states(self, kin: SectionKinematics, geometry: SectionGeometry) -> FloatArray:
        """States in equilibrium with the current inputs (dx/dt = 0): x_j = u_j / p_j."""
        fw = _forward(kin, geometry)
        ch = self._channels(fw)
        alpha_in, q = self._inputs(fw)
        u = np.stack(np.broadcast_arrays(alpha_in, q), axis=-1) @ INPUT_MAP.T
        return u / ch.poles

    def state_space(self, mach: float, velocity: float, chord: float) -> AttachedFlowStateSpace:
        """Linear matrices A, B, C, D at one flow condition (Leishman & Nguyen 1990)."""
        return attached_flow_state_space(
            mach,
            velocity,
            chord,
            self.constants,
            float(self.airfoil.lift_slope(mach)),
            float(self.airfoil.aerodynamic_centre(mach)),
        )


def virtual_work_loads(loads: SectionLoads, precone: float = 0.0) -> tuple[FloatArray, ...]:
    """L_u, L_v, L_w and M_phi of the seed paper's Eq. (7), in the undeformed blade frame.

    Parameters
    ----------
    loads : SectionLoads
        Section loads.
    precone : float
        Precone beta_p (rad) of the undeformed frame.

    Returns
    -------
    L_u, L_v, L_w : ndarray
        Force per span along x (outboard), y (lead) and z (up) of the undeformed frame.
    M_phi : ndarray
        Moment per span about the elastic axis, nose up.
    """
    t = undeformed_to_rotating(precone)
    f = np.einsum("ji,...j->...i", t, loads.force_rotating)
    return f[..., 0], f[..., 1], f[..., 2], loads.moment
