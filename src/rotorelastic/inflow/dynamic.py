"""Dynamic inflow: the Pitt–Peters three-state model and the Peters–He finite-state model.

Public API::

    mass_flow(mu, lambda, lambda_0) -> MassFlow (V_T, V, chi)
    pitt_peters_apparent_mass() -> M;  pitt_peters_gain(chi) -> Lt
    pitt_peters_steady(C_T, C_L, C_M, mu, alpha_s) -> PittPetersInflow
    pitt_peters_rate(x, q, mu, alpha_s) -> dx/dpsi (nonlinear)
    pitt_peters_jacobian(x, mu, alpha_s) -> (d rate/dx, d rate/dq) (exact)
    pitt_peters_perturbation(flow) -> InflowDynamics (published linear model)
    peters_he_states(M, j_max) -> PetersHeStates;  peters_he_shape(r, j, rbar)
    peters_he_apparent_mass(states) -> (Kc, Ks);  peters_he_gain(states, chi) -> (Lc, Ls)
    peters_he_loads(states, r, w, psi_q, lift) -> (tau_c, tau_s)
    peters_he_steady(states, tau_c, tau_s, flow) -> PetersHeInflow
    peters_he_perturbation(states, flow) -> InflowDynamics
    linear_inflow_dynamics(InflowModel, flow, harmonics) -> InflowDynamics

Conventions (shared with :mod:`rotorelastic.inflow.drees`)
-----------------------------------------------------------
Inflow is positive down through the disk and made nondimensional on Omega R; r is the
radial station by R; psi is the azimuth, zero over the tail, increasing in the direction
of rotation (so psi = 90 deg is the advancing side); time is psi = Omega t, so every
time derivative here is d/dpsi. The shaft tilt is positive forward.

Pitt–Peters (Pitt & Peters 1981; the gain matrix as corrected by Peters & HaQuang 1988)
-----------------------------------------------------------------------------------
States and loads, in the published order::

    lambda_i(r, psi) = lambda_0 + lambda_1s r sin psi + lambda_1c r cos psi
    x = (lambda_0, lambda_1s, lambda_1c),     q = (C_T, C_L, C_M)

so that Drees's gradients of :class:`~rotorelastic.inflow.drees.LinearInflow` are
k_x = lambda_1c / lambda_0 and k_y = lambda_1s / lambda_0. C_T = T / (rho pi R^2
(Omega R)^2) is positive up; C_L and C_M are the aerodynamic hub roll and pitch moments
by rho pi R^3 (Omega R)^2, C_L positive advancing side (psi = 90 deg) down and C_M
positive nose up (with the tail at psi = 0: the moment of a lift at psi = 180 deg).
In terms of the disk loading Delta p (positive up, by rho (Omega R)^2)::

    C_T = (1/pi) int Delta p dA,  C_L = -(1/pi) int Delta p r sin psi dA,
    C_M = -(1/pi) int Delta p r cos psi dA

With this sign the moment rows carry negative diagonal terms, as published. The model::

    M dx/dpsi + [V] Lt(chi)^-1 x = q

    M  = diag(128/(75 pi), -16/(45 pi), -16/(45 pi))
    Lt = | 1/2               0              (15 pi/64) tan(chi/2) |
         | 0                 -4/(1+cos chi)  0                    |
         | (15 pi/64) tan(chi/2)  0          -4 cos chi/(1+cos chi) |

with the wake skew chi = atan(mu / lambda) (0 in axial flow, 90 deg edgewise) and the
mass-flow parameters, lambda = mu tan(alpha_s) + lambda_0 the total inflow::

    V_T = sqrt(mu^2 + lambda^2)                      (mean inflow, steady)
    V   = (mu^2 + lambda (lambda + lambda_0)) / V_T  (moments, and every perturbation)
    [V] = diag(V_T, V, V)                            (steady, nonlinear)

The row for lambda_0 of the steady model is Glauert's momentum equation, C_T = 2 V_T
lambda_0 at C_M = 0. Perturbed about a steady state, d(V_T lambda_0) = V d lambda_0, so
the linear model is M dx' + V Lt^-1 x' = q' with the scalar V on every row (the change
of Lt with chi and of V with lambda_0 times the steady moment states are neglected, as
Peters & HaQuang do; both vanish in hover with zero steady moments).
:func:`pitt_peters_jacobian` gives the exact linearization, keeping them.

Peters–He (Peters & He 1991, 1995; He's 1989 thesis)
----------------------------------------------------
Inflow expanded in the shape functions phi_j^r (r = harmonic, j = r+1, r+3, ...)::

    lambda_i(r, psi) = sum_{r,j} phi_j^r(r) (alpha_j^r cos(r psi) + beta_j^r sin(r psi))
    phi_j^r(r) = sqrt((2j+1) H_j^r) sum_{q=r,r+2..j-1} r^q (-1)^((q-r)/2) (j+q)!!
                                                   / ((q-r)!! (q+r)!! (j-q-1)!!)
    H_n^m = (n+m-1)!! (n-m-1)!! / ((n+m)!! (n-m)!!)

phi_j^r(r) sqrt(1-r^2) is the normalized associated Legendre function of nu = sqrt(1-r^2),
so int_0^1 phi_j^r phi_n^r sqrt(1-r^2) r dr = delta_jn. The generalized loads, with L_q
the lift per unit span of blade q by rho Omega^2 R^3::

    tau_n^0c = (1/(2 pi)) sum_q int L_q phi_n^0 dr
    tau_n^mc = (1/pi) sum_q int L_q phi_n^m cos(m psi_q) dr,   tau_n^ms likewise with sin

and the model, cosine and sine blocks apart::

    K dalpha/dpsi + [V] Lc(chi)^-1 alpha = tau^c / 2,   K dbeta/dpsi + [V] Ls^-1 beta = tau^s/2
    K = diag((2/pi) H_n^m),  [V] = diag(V_T for (m,n) = (0,1), V otherwise)

with the closed-form gains (X = tan(chi/2), l = min(r, m); row (r, j), column (m, n))::

    Lc^{0m}_{jn} = X^m Gamma^{0m}_{jn}
    Lc^{rm}_{jn} = (X^|m-r| + (-1)^l X^(m+r)) Gamma^{rm}_{jn}        (r > 0)
    Ls^{rm}_{jn} = (X^|m-r| - (-1)^l X^(m+r)) Gamma^{rm}_{jn}        (r, m > 0)

    Gamma = (-1)^((n+j-2r)/2) 2 sqrt((2n+1)(2j+1))
            / (sqrt(H_n^m H_j^r) (n+j)(n+j+2)((n-j)^2-1))            (r+m even)
    Gamma = pi sgn(r-m) / (2 sqrt(H_n^m H_j^r) sqrt((2n+1)(2j+1)))   (r+m odd, |j-n| = 1)
    Gamma = 0                                                        (r+m odd, otherwise)

In hover Gamma^{rr}_{jn} = int_0^1 Pbar_j^r(nu) Pbar_n^r(nu) nu dnu: the Galerkin projection,
weighted by the pressure shapes, of the local momentum result lambda = Delta p / (2 V).
A model with harmonics 0..M keeps j <= M + 1 (3, 6, 10, 15 states for M = 1, 2, 3, 4).

Relation of the three lowest states to Pitt–Peters (derived from the definitions above)::

    lambda_0 = sqrt(3) alpha_1^0,  lambda_1c = sqrt(15/2) alpha_2^1,  lambda_1s = sqrt(15/2)
    beta_2^1;  tau_1^0c = (sqrt(3)/2) C_T,  tau_2^1c = -sqrt(15/2) C_M,  tau_2^1s = -sqrt(15/2) C_L

In these coordinates the moment apparent masses are Pitt–Peters's -16/(45 pi), the
thrust one is 8/(3 pi) (Pitt–Peters: 128/(75 pi)), the skew dependence of the gains is
Pitt–Peters's (1 + X^2, 1 - X^2 and X), but the gain constants are 9/16, 75/32 and 3 pi/8
where Pitt–Peters has 1/2, 2 and 15 pi/64: the two models project the same potential-flow
solution with different weights. Both are checked against Mangler & Squire's skewed-wake
solution (ARC R&M 2642, 1950) for the loading r^2 sqrt(1 - r^2): Pitt–Peters's mean and
k_x = (15 pi/32) tan(chi/2) are its area-mean and first-moment fits, and the Peters–He
states of harmonics 0, 1 and 3 are its pressure-weighted projections (to 1e-10); see
tests/validation/test_dynamic_inflow.py, including an open sign question on the even
harmonics.

References
----------
Pitt, D. M. and Peters, D. A., "Theoretical prediction of dynamic-inflow derivatives",
Vertica 5(1), 1981, 21-34.
Peters, D. A. and HaQuang, N., "Dynamic inflow for practical applications", J. American
Helicopter Society 33(4), 1988.
Peters, D. A., Boyd, D. D. and He, C. J., "Finite-state induced-flow model for rotors in
hover and forward flight", J. American Helicopter Society 34(4), 1989.
Peters, D. A. and He, C. J., "Correlation of measured induced velocities with a finite-state
wake model", J. American Helicopter Society 36(3), 1991.
Peters, D. A. and He, C. J., "Finite state induced flow models. Part II: three-dimensional
rotor disk", J. Aircraft 32(2), 1995.
He, C. J., "Development and application of a generalized dynamic wake theory for lifting
rotors", PhD thesis, Georgia Institute of Technology, 1989.
Gaonkar, G. H. and Peters, D. A., "Review of dynamic inflow modeling for rotorcraft
flight dynamics", Vertica 12(3), 1988.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.numerics import brentq, gauss_legendre

MAX_HARMONICS = 16
"""Highest harmonic (and highest radial index less one) that the Peters–He matrices are
built for; the double factorials stay exact in floating point well beyond it."""


class InflowModel(enum.Enum):
    """Which dynamic inflow model."""

    PITT_PETERS = "pitt_peters"
    PETERS_HE = "peters_he"


class PerturbationInflow(enum.Enum):
    """The inflow of the stability equations (case file ``flight.dynamic_inflow``,
    ``--dynamic-inflow``): none (each blade sees the trim's steady inflow), or the
    perturbation states of a dynamic inflow model coupling the blades."""

    NONE = "none"
    PITT_PETERS = "pitt-peters"
    PETERS_HE = "peters-he"

    def model(self) -> InflowModel | None:
        """The dynamic inflow model of this choice (None for none)."""
        if self is PerturbationInflow.PITT_PETERS:
            return InflowModel.PITT_PETERS
        if self is PerturbationInflow.PETERS_HE:
            return InflowModel.PETERS_HE
        return None


# --- mass flow ----------------------------------------------------------------------------


@dataclass(frozen=True)
class MassFlow:
    """Mass-flow parameters of a steady operating state (all by Omega R, -).

    Attributes
    ----------
    total : float
        V_T = sqrt(mu^2 + lambda^2), the mass flow of the mean inflow (> 0).
    perturbation : float
        V = (mu^2 + lambda (lambda + lambda_0)) / V_T, the mass flow of the moment states
        and of every perturbation (> 0).
    wake_skew : float
        chi = atan(mu / lambda), between 0 and pi/2 (rad).
    """

    total: float
    perturbation: float
    wake_skew: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.total) and self.total > 0.0):
            raise InputError("mass_flow.total", self.total, "a finite mass flow V_T > 0")
        if not (math.isfinite(self.perturbation) and self.perturbation > 0.0):
            raise InputError(
                "mass_flow.perturbation", self.perturbation, "a finite mass flow V > 0"
            )
        if not (0.0 <= self.wake_skew <= 0.5 * math.pi):
            raise InputError(
                "mass_flow.wake_skew", self.wake_skew, "a wake skew between 0 and pi/2 rad"
            )


def mass_flow(advance_ratio: float, total_inflow: float, induced_inflow: float) -> MassFlow:
    """V_T, V and chi for mu (-), total inflow lambda (-) and mean induced lambda_0 (-).

    Raises
    ------
    InputError
        If mu < 0, lambda < 0 (the wake must leave downward for chi <= 90 deg) or the
        mass flow is not positive.
    """
    mu, lam, li = float(advance_ratio), float(total_inflow), float(induced_inflow)
    if not (math.isfinite(mu) and mu >= 0.0):
        raise InputError("advance_ratio", mu, "a finite advance ratio mu >= 0")
    if not (math.isfinite(lam) and lam >= 0.0):
        raise InputError("total_inflow", lam, "a finite total inflow lambda >= 0")
    if not math.isfinite(li):
        raise InputError("induced_inflow", li, "a finite induced inflow")
    vt = math.hypot(mu, lam)
    if vt == 0.0:
        raise InputError("advance_ratio/total_inflow", (mu, lam), "a nonzero mass flow")
    return MassFlow(vt, (mu * mu + lam * (lam + li)) / vt, math.atan2(mu, lam))


# --- linear(ized) dynamics ------------------------------------------------------------------


@dataclass(frozen=True)
class InflowDynamics:
    """Linear first-order inflow dynamics ``M dx/dpsi + L^-1 x = G q``.

    Time is psi = Omega t. ``gain`` includes the mass flow, so that a steady load q gives
    x = L G q. For a multiblade stability system append ``x`` to the state vector, with
    ``state_matrix`` as its block and ``input_matrix`` times the load's derivatives with
    respect to the blade and inflow states in its rows.

    Attributes
    ----------
    model : InflowModel
    states : tuple of str
        Names of the inflow states, in order.
    loads : tuple of str
        Names of the loads q, in order.
    mass : ndarray (n, n)
        M, the apparent mass (-).
    gain : ndarray (n, n)
        L, the gain matrix with the mass flow applied (-).
    load_matrix : ndarray (n, n)
        G (identity for Pitt–Peters, one half for Peters–He).
    """

    model: InflowModel
    states: tuple[str, ...]
    loads: tuple[str, ...]
    mass: NDArray[np.float64]
    gain: NDArray[np.float64]
    load_matrix: NDArray[np.float64]

    @property
    def damping(self) -> NDArray[np.float64]:
        """L^-1 (-)."""
        return np.asarray(np.linalg.inv(self.gain), dtype=float)

    @property
    def state_matrix(self) -> NDArray[np.float64]:
        """A = -M^-1 L^-1 of dx/dpsi = A x + B q (per rev)."""
        return np.asarray(-np.linalg.solve(self.mass, self.damping), dtype=float)

    @property
    def input_matrix(self) -> NDArray[np.float64]:
        """B = M^-1 G of dx/dpsi = A x + B q (per rev)."""
        return np.asarray(np.linalg.solve(self.mass, self.load_matrix), dtype=float)

    def quasi_steady(self, loads: ArrayLike) -> NDArray[np.float64]:
        """x = L G q, the inflow states for a steady (or slowly varying) load q."""
        q = np.asarray(loads, dtype=float)
        if q.shape[:1] != (len(self.loads),):
            raise InputError("loads", q.shape, f"{len(self.loads)} load components")
        return np.asarray(self.gain @ (self.load_matrix @ q), dtype=float)


def linear_inflow_dynamics(
    model: InflowModel, flow: MassFlow, harmonics: int = 1, max_radial: int | None = None
) -> InflowDynamics:
    """Perturbation inflow dynamics of the chosen model about a steady state.

    Parameters
    ----------
    model : InflowModel
    flow : MassFlow
        The steady state's mass flow and wake skew.
    harmonics, max_radial : int
        Peters–He only: highest harmonic M and highest radial index j (default M + 1).

    Raises
    ------
    InputError
        For a model that is not an :class:`InflowModel`, or harmonics out of range.
    """
    if model is InflowModel.PITT_PETERS:
        return pitt_peters_perturbation(flow)
    if model is InflowModel.PETERS_HE:
        return peters_he_perturbation(peters_he_states(harmonics, max_radial), flow)
    raise InputError("model", model, f"one of {[m.name for m in InflowModel]}")


# --- Pitt–Peters ----------------------------------------------------------------------------

PITT_PETERS_STATES = ("lambda_0", "lambda_1s", "lambda_1c")
PITT_PETERS_LOADS = ("C_T", "C_L", "C_M")


def _check_skew(wake_skew: float) -> float:
    chi = float(wake_skew)
    if not (0.0 <= chi <= 0.5 * math.pi):
        raise InputError("wake_skew", chi, "a wake skew between 0 and pi/2 rad")
    return chi


def pitt_peters_apparent_mass() -> NDArray[np.float64]:
    """M = diag(128/(75 pi), -16/(45 pi), -16/(45 pi)) (Pitt & Peters 1981)."""
    return np.diag([128.0 / (75.0 * math.pi), -16.0 / (45.0 * math.pi), -16.0 / (45.0 * math.pi)])


def pitt_peters_gain(wake_skew: float) -> NDArray[np.float64]:
    """Lt(chi), the Pitt–Peters gain before the mass flow (Peters & HaQuang 1988).

    Parameters
    ----------
    wake_skew : float
        chi, between 0 (axial flow) and pi/2 (edgewise) (rad).
    """
    chi = _check_skew(wake_skew)
    c = math.cos(chi)
    off = 15.0 * math.pi / 64.0 * math.tan(0.5 * chi)
    return np.array(
        [
            [0.5, 0.0, off],
            [0.0, -4.0 / (1.0 + c), 0.0],
            [off, 0.0, -4.0 * c / (1.0 + c)],
        ]
    )


def pitt_peters_perturbation(flow: MassFlow) -> InflowDynamics:
    """Linear Pitt–Peters model about a steady state: M x' + V Lt^-1 x = q'.

    States (lambda_0, lambda_1s, lambda_1c), loads (C_T, C_L, C_M), perturbation mass
    flow V on every row.
    """
    return InflowDynamics(
        InflowModel.PITT_PETERS,
        PITT_PETERS_STATES,
        PITT_PETERS_LOADS,
        pitt_peters_apparent_mass(),
        pitt_peters_gain(flow.wake_skew) / flow.perturbation,
        np.eye(3),
    )


def _check_flight(advance_ratio: float, shaft_tilt: float) -> tuple[float, float]:
    mu = float(advance_ratio)
    if not (math.isfinite(mu) and mu >= 0.0):
        raise InputError("advance_ratio", mu, "a finite advance ratio mu >= 0")
    if not abs(shaft_tilt) < 0.5 * math.pi:
        raise InputError("shaft_tilt", shaft_tilt, "a shaft tilt between -pi/2 and pi/2 rad")
    return mu, mu * math.tan(shaft_tilt)


def _pitt_peters_coefficients(
    lambda_0: float, mu: float, lam_fs: float
) -> tuple[float, float, float]:
    lam = lam_fs + lambda_0
    vt = math.hypot(mu, lam)
    return vt, (mu * mu + lam * (lam + lambda_0)) / vt, math.atan2(mu, lam)


def pitt_peters_rate(
    states: ArrayLike, loads: ArrayLike, advance_ratio: float = 0.0, shaft_tilt: float = 0.0
) -> NDArray[np.float64]:
    """dx/dpsi of the nonlinear Pitt–Peters model, M^-1 (q - [V] Lt(chi)^-1 x).

    Parameters
    ----------
    states : array_like (3,)
        (lambda_0, lambda_1s, lambda_1c) (-); lambda_0 > 0.
    loads : array_like (3,)
        (C_T, C_L, C_M) (-).
    advance_ratio : float
        mu (-).
    shaft_tilt : float
        alpha_s, positive forward (rad); the free-stream inflow is mu tan(alpha_s).
    """
    x = np.asarray(states, dtype=float)
    q = np.asarray(loads, dtype=float)
    if x.shape != (3,) or not np.all(np.isfinite(x)):
        raise InputError("states", x.tolist(), "three finite inflow states")
    if q.shape != (3,) or not np.all(np.isfinite(q)):
        raise InputError("loads", q.tolist(), "three finite load coefficients")
    mu, lam_fs = _check_flight(advance_ratio, shaft_tilt)
    if lam_fs + x[0] < 0.0:
        raise InputError("states", x.tolist(), "a total inflow lambda >= 0 (wake leaving down)")
    vt, v, chi = _pitt_peters_coefficients(float(x[0]), mu, lam_fs)
    vm = np.array([vt, v, v])
    resid = q - vm * np.linalg.solve(pitt_peters_gain(chi), x)
    return np.asarray(np.linalg.solve(pitt_peters_apparent_mass(), resid), dtype=float)


def _pitt_peters_gain_rate(wake_skew: float) -> NDArray[np.float64]:
    """d Lt / d chi (1/rad)."""
    c, s = math.cos(wake_skew), math.sin(wake_skew)
    off = 15.0 * math.pi / 128.0 / math.cos(0.5 * wake_skew) ** 2
    return np.array(
        [
            [0.0, 0.0, off],
            [0.0, -4.0 * s / (1.0 + c) ** 2, 0.0],
            [off, 0.0, 4.0 * s / (1.0 + c) ** 2],
        ]
    )


def pitt_peters_jacobian(
    states: ArrayLike, advance_ratio: float = 0.0, shaft_tilt: float = 0.0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Exact linearization of :func:`pitt_peters_rate`: (d rate/dx, d rate/dq) (per rev).

    Unlike the published linear model (:func:`pitt_peters_perturbation`), this keeps the
    change of V_T, V and chi with lambda_0 acting on the steady states. The two agree in
    hover; in forward flight they differ through the steady lambda_1s, lambda_1c and the
    skew derivative of Lt.

    Parameters
    ----------
    states : array_like (3,)
        The steady (lambda_0, lambda_1s, lambda_1c) about which to linearize (-).
    advance_ratio : float
        mu (-).
    shaft_tilt : float
        alpha_s, positive forward (rad).
    """
    x = np.asarray(states, dtype=float)
    if x.shape != (3,) or not np.all(np.isfinite(x)):
        raise InputError("states", x.tolist(), "three finite inflow states")
    mu, lam_fs = _check_flight(advance_ratio, shaft_tilt)
    l0 = float(x[0])
    lam = lam_fs + l0
    if lam < 0.0:
        raise InputError("states", x.tolist(), "a total inflow lambda >= 0 (wake leaving down)")
    vt, v, chi = _pitt_peters_coefficients(l0, mu, lam_fs)
    d_vt = lam / vt
    d_v = (3.0 * lam + l0) / vt - v * lam / vt**2
    d_chi = -mu / vt**2
    lt = pitt_peters_gain(chi)
    y = np.linalg.solve(lt, x)  # Lt^-1 x
    dy = -np.linalg.solve(lt, _pitt_peters_gain_rate(chi) @ y) * d_chi  # d(Lt^-1) x / d l0
    vm = np.array([vt, v, v])
    d_force = np.diag(vm) @ np.linalg.inv(lt)
    d_force[:, 0] += np.array([d_vt, d_v, d_v]) * y + vm * dy
    m = pitt_peters_apparent_mass()
    return (
        np.asarray(-np.linalg.solve(m, d_force), dtype=float),
        np.asarray(np.linalg.inv(m), dtype=float),
    )


@dataclass(frozen=True)
class PittPetersInflow:
    """Steady Pitt–Peters inflow (ratios by Omega R, -).

    Attributes
    ----------
    induced : float
        lambda_0.
    lateral, longitudinal : float
        lambda_1s and lambda_1c (r sin psi and r cos psi coefficients).
    freestream : float
        mu tan(alpha_s).
    flow : MassFlow
        The mass flow of this state (its perturbation V is the linear model's).
    loads : tuple of float
        (C_T, C_L, C_M).
    """

    induced: float
    lateral: float
    longitudinal: float
    freestream: float
    flow: MassFlow
    loads: tuple[float, float, float]

    @property
    def states(self) -> NDArray[np.float64]:
        """(lambda_0, lambda_1s, lambda_1c)."""
        return np.array([self.induced, self.lateral, self.longitudinal])

    @property
    def total(self) -> float:
        """lambda = mu tan(alpha_s) + lambda_0."""
        return self.freestream + self.induced

    @property
    def k_x(self) -> float:
        """lambda_1c / lambda_0, Drees's longitudinal gradient."""
        return self.longitudinal / self.induced

    @property
    def k_y(self) -> float:
        """lambda_1s / lambda_0, Drees's lateral gradient."""
        return self.lateral / self.induced

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]:
        """lambda_i(r, psi) (-); r by R, psi (rad)."""
        r = np.asarray(r, dtype=float)
        psi = np.asarray(psi, dtype=float)
        return self.induced + r * (self.lateral * np.sin(psi) + self.longitudinal * np.cos(psi))

    def perturbation(self) -> InflowDynamics:
        """The linear model about this state."""
        return pitt_peters_perturbation(self.flow)


def pitt_peters_steady(
    thrust_coefficient: float,
    roll_coefficient: float = 0.0,
    pitch_coefficient: float = 0.0,
    advance_ratio: float = 0.0,
    shaft_tilt: float = 0.0,
) -> PittPetersInflow:
    """Steady Pitt–Peters inflow: x = Lt(chi) [V]^-1 q, solved with chi and V.

    At zero moments the mean inflow is Glauert's momentum inflow; the moments add the
    skewed-wake coupling to lambda_0 and the first-harmonic states.

    Parameters
    ----------
    thrust_coefficient : float
        C_T > 0 (-).
    roll_coefficient, pitch_coefficient : float
        C_L (advancing side down) and C_M (nose up) (-).
    advance_ratio : float
        mu (-).
    shaft_tilt : float
        alpha_s, positive forward (rad).

    Raises
    ------
    InputError
        For C_T <= 0 or out-of-range flight conditions.
    SolutionError
        If the mean inflow cannot be bracketed (moments too large for the thrust).
    """
    ct = float(thrust_coefficient)
    if not (math.isfinite(ct) and ct > 0.0):
        raise InputError("thrust_coefficient", ct, "a finite C_T > 0")
    q = np.array([ct, float(roll_coefficient), float(pitch_coefficient)])
    if not np.all(np.isfinite(q)):
        raise InputError("roll_coefficient/pitch_coefficient", q[1:].tolist(), "finite moments")
    mu, lam_fs = _check_flight(advance_ratio, shaft_tilt)

    def steady(l0: float) -> NDArray[np.float64]:
        vt, v, chi = _pitt_peters_coefficients(l0, mu, lam_fs)
        return np.asarray(pitt_peters_gain(chi) @ (q / np.array([vt, v, v])), dtype=float)

    def g(l0: float) -> float:
        return l0 - float(steady(l0)[0])

    # lambda_0 must keep the total inflow >= 0; g < 0 just above that floor (the mass flow
    # is small there) and g > 0 for a large enough lambda_0
    lower = max(0.0, -lam_fs) + 1e-12 * math.sqrt(ct)
    upper = max(lower, 0.0) + math.sqrt(ct / 2.0)
    for _ in range(60):
        if g(upper) > 0.0:
            break
        upper *= 2.0
    if not (g(lower) < 0.0 < g(upper)):
        raise SolutionError("Pitt–Peters steady inflow: root not bracketed", last=(lower, upper))
    l0 = brentq(g, lower, upper, xtol=1e-15, rtol=1e-15, maxiter=500)
    x = steady(l0)
    vt, v, chi = _pitt_peters_coefficients(l0, mu, lam_fs)
    return PittPetersInflow(
        float(l0),
        float(x[1]),
        float(x[2]),
        lam_fs,
        MassFlow(vt, v, chi),
        (float(q[0]), float(q[1]), float(q[2])),
    )


# --- Peters–He ------------------------------------------------------------------------------


def _double_factorial(n: int) -> int:
    """n!! with (-1)!! = 0!! = 1."""
    return math.prod(range(n, 0, -2)) if n > 0 else 1


def shape_norm(m: int, n: int) -> float:
    """H_n^m = (n+m-1)!! (n-m-1)!! / ((n+m)!! (n-m)!!) (-)."""
    return (
        _double_factorial(n + m - 1)
        * _double_factorial(n - m - 1)
        / (_double_factorial(n + m) * _double_factorial(n - m))
    )


@dataclass(frozen=True)
class PetersHeStates:
    """The state set of a Peters–He model.

    Attributes
    ----------
    harmonics : int
        Highest harmonic M.
    max_radial : int
        Highest radial index j (j - r odd, r + 1 <= j <= max_radial).
    cosine : tuple of (r, j)
        The cosine states alpha_j^r, r = 0..M.
    sine : tuple of (r, j)
        The sine states beta_j^r, r = 1..M.
    """

    harmonics: int
    max_radial: int
    cosine: tuple[tuple[int, int], ...]
    sine: tuple[tuple[int, int], ...]

    @property
    def size(self) -> int:
        """Number of states."""
        return len(self.cosine) + len(self.sine)

    @property
    def names(self) -> tuple[str, ...]:
        """State names, cosine block then sine block."""
        return tuple(f"alpha_{j}^{r}" for r, j in self.cosine) + tuple(
            f"beta_{j}^{r}" for r, j in self.sine
        )


def peters_he_states(harmonics: int, max_radial: int | None = None) -> PetersHeStates:
    """States of the Peters–He model with harmonics 0..M and radial indices j <= max_radial.

    Parameters
    ----------
    harmonics : int
        M, 0 <= M <= MAX_HARMONICS.
    max_radial : int, optional
        Highest j, M + 1 <= max_radial <= MAX_HARMONICS + 1; default M + 1 (the usual
        3-, 6-, 10-, 15-state truncations for M = 1..4).
    """
    if (
        isinstance(harmonics, bool)
        or not isinstance(harmonics, int | np.integer)
        or not (0 <= harmonics <= MAX_HARMONICS)
    ):
        raise InputError("harmonics", harmonics, f"an integer between 0 and {MAX_HARMONICS}")
    m_max = int(harmonics)
    j_max = m_max + 1 if max_radial is None else max_radial
    if (
        isinstance(j_max, bool)
        or not isinstance(j_max, int | np.integer)
        or not (m_max + 1 <= j_max <= MAX_HARMONICS + 1)
    ):
        raise InputError(
            "max_radial", max_radial, f"an integer between {m_max + 1} and {MAX_HARMONICS + 1}"
        )
    cos = tuple((r, j) for r in range(m_max + 1) for j in range(r + 1, int(j_max) + 1, 2))
    sin = tuple((r, j) for r, j in cos if r > 0)
    return PetersHeStates(m_max, int(j_max), cos, sin)


def peters_he_shape(harmonic: int, radial: int, r: ArrayLike) -> NDArray[np.float64]:
    """phi_j^r(r), the Peters–He radial inflow shape (-); r by R.

    Parameters
    ----------
    harmonic, radial : int
        r >= 0 and j > r with j - r odd.
    r : array_like
        Radial stations, 0 <= r <= 1.
    """
    m, j = int(harmonic), int(radial)
    if m < 0 or j <= m or (j - m) % 2 == 0:
        raise InputError("harmonic/radial", (harmonic, radial), "r >= 0, j > r and j - r odd")
    x = np.asarray(r, dtype=float)
    total = np.zeros_like(x)
    for q in range(m, j, 2):
        c = (
            (-1) ** ((q - m) // 2)
            * _double_factorial(j + q)
            / (_double_factorial(q - m) * _double_factorial(q + m) * _double_factorial(j - q - 1))
        )
        total = total + c * x**q
    return np.asarray(math.sqrt((2 * j + 1) * shape_norm(m, j)) * total, dtype=float)


def _gamma(r: int, j: int, m: int, n: int) -> float:
    h = math.sqrt(shape_norm(m, n) * shape_norm(r, j))
    if (r + m) % 2 == 0:
        sign = (-1) ** ((n + j - 2 * r) // 2)
        return (
            sign
            * 2.0
            * math.sqrt((2 * n + 1) * (2 * j + 1))
            / (h * (n + j) * (n + j + 2) * ((n - j) ** 2 - 1))
        )
    if abs(j - n) == 1:
        return math.pi * float(np.sign(r - m)) / (2.0 * h * math.sqrt((2 * n + 1) * (2 * j + 1)))
    return 0.0


def peters_he_apparent_mass(
    states: PetersHeStates,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(Kc, Ks): the diagonal apparent masses (2/pi) H_n^m of the cosine and sine blocks."""
    kc = np.diag([2.0 / math.pi * shape_norm(m, n) for m, n in states.cosine])
    ks = np.diag([2.0 / math.pi * shape_norm(m, n) for m, n in states.sine])
    return kc, ks


def peters_he_gain(
    states: PetersHeStates, wake_skew: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(Lc, Ls): the Peters–He gains before the mass flow (Peters & He 1995, He 1989).

    Parameters
    ----------
    states : PetersHeStates
    wake_skew : float
        chi, between 0 and pi/2 (rad).
    """
    x = math.tan(0.5 * _check_skew(wake_skew))
    lc = np.zeros((len(states.cosine), len(states.cosine)))
    for a, (r, j) in enumerate(states.cosine):
        for b, (m, n) in enumerate(states.cosine):
            if r == 0:
                skew = x**m
            else:
                skew = x ** abs(m - r) + (-1) ** min(r, m) * x ** (m + r)
            lc[a, b] = skew * _gamma(r, j, m, n)
    ls = np.zeros((len(states.sine), len(states.sine)))
    for a, (r, j) in enumerate(states.sine):
        for b, (m, n) in enumerate(states.sine):
            skew = x ** abs(m - r) - (-1) ** min(r, m) * x ** (m + r)
            ls[a, b] = skew * _gamma(r, j, m, n)
    return lc, ls


def _mass_flow_rows(states: PetersHeStates, flow: MassFlow, steady: bool) -> NDArray[np.float64]:
    v = np.full(states.size, flow.perturbation)
    if steady and states.cosine[0] == (0, 1):
        v[0] = flow.total
    return v


def _block(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    out = np.zeros((a.shape[0] + b.shape[0], a.shape[1] + b.shape[1]))
    out[: a.shape[0], : a.shape[1]] = a
    out[a.shape[0] :, a.shape[1] :] = b
    return out


def peters_he_perturbation(states: PetersHeStates, flow: MassFlow) -> InflowDynamics:
    """Linear Peters–He model about a steady state: K x' + V L^-1 x = tau' / 2.

    States and loads are the cosine block then the sine block (``states.names``); the
    perturbation mass flow V is on every row.
    """
    kc, ks = peters_he_apparent_mass(states)
    lc, ls = peters_he_gain(states, flow.wake_skew)
    loads = tuple(f"tau_{j}^{r}c" for r, j in states.cosine) + tuple(
        f"tau_{j}^{r}s" for r, j in states.sine
    )
    return InflowDynamics(
        InflowModel.PETERS_HE,
        states.names,
        loads,
        _block(kc, ks),
        _block(lc, ls) / flow.perturbation,
        0.5 * np.eye(states.size),
    )


@dataclass(frozen=True)
class PetersHeInflow:
    """Steady Peters–He inflow.

    Attributes
    ----------
    states : PetersHeStates
    cosine, sine : ndarray
        alpha_j^r and beta_j^r (-).
    flow : MassFlow
    """

    states: PetersHeStates
    cosine: NDArray[np.float64]
    sine: NDArray[np.float64]
    flow: MassFlow

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]:
        """lambda_i(r, psi) (-); r by R, psi (rad)."""
        r = np.asarray(r, dtype=float)
        psi = np.asarray(psi, dtype=float)
        out = np.zeros(np.broadcast(r, psi).shape)
        for (m, j), a in zip(self.states.cosine, self.cosine, strict=True):
            out = out + peters_he_shape(m, j, r) * a * np.cos(m * psi)
        for (m, j), b in zip(self.states.sine, self.sine, strict=True):
            out = out + peters_he_shape(m, j, r) * b * np.sin(m * psi)
        return out


def peters_he_steady(
    states: PetersHeStates, cosine_loads: ArrayLike, sine_loads: ArrayLike, flow: MassFlow
) -> PetersHeInflow:
    """Steady Peters–He inflow for given generalized loads tau, x = L [V]^-1 tau / 2.

    The mean state (0, 1) takes V_T, every other state V. For a nonlinear steady solution
    recompute ``flow`` from the resulting mean inflow (the disk-area mean of
    ``induced_at``, to which the j = 3, 5, .. axisymmetric shapes also contribute) and
    repeat.
    """
    tc = np.asarray(cosine_loads, dtype=float)
    ts = np.asarray(sine_loads, dtype=float)
    if tc.shape != (len(states.cosine),):
        raise InputError("cosine_loads", tc.shape, f"{len(states.cosine)} cosine loads")
    if ts.shape != (len(states.sine),):
        raise InputError("sine_loads", ts.shape, f"{len(states.sine)} sine loads")
    lc, ls = peters_he_gain(states, flow.wake_skew)
    v = _mass_flow_rows(states, flow, steady=True)
    nc = len(states.cosine)
    return PetersHeInflow(states, lc @ (0.5 * tc / v[:nc]), ls @ (0.5 * ts / v[nc:]), flow)


_DISK_R, _DISK_W = gauss_legendre(24, 0.0, 1.0)  # exact to degree 47


def _radial_moment(inflow: PetersHeInflow, harmonic: int, sine: bool, power: int) -> float:
    """int_0^1 (the harmonic's coefficient of the inflow) r^power dr (exact for the
    polynomial shapes)."""
    pairs, values = ((inflow.states.sine, inflow.sine) if sine else
                     (inflow.states.cosine, inflow.cosine))
    total = 0.0
    for (m, j), a in zip(pairs, values, strict=True):
        if m == harmonic:
            total += float(a) * float(np.sum(_DISK_W * peters_he_shape(m, j, _DISK_R)
                                             * _DISK_R**power))
    return total


def disk_mean(inflow: PetersHeInflow) -> float:
    """The disk-area mean of the induced inflow, (1/pi) int int lambda_i r dr dpsi (-)."""
    return 2.0 * _radial_moment(inflow, 0, False, 1)


@dataclass(frozen=True)
class PetersHeDistribution:
    """A steady Peters–He inflow as the rotor reads it (an ``InducedInflow``).

    ``induced`` is the disk-area mean of the induced inflow; ``k_x`` and ``k_y`` are the
    first-moment gradients lambda_1c / lambda_0 and lambda_1s / lambda_0, with
    lambda_1c = (4/pi) int int lambda_i r cos psi r dr dpsi (Pitt–Peters's lambda_1c for its
    linear distribution) and lambda_1s likewise.
    """

    inflow: PetersHeInflow
    freestream: float

    @property
    def induced(self) -> float:
        return disk_mean(self.inflow)

    @property
    def k_x(self) -> float:
        return 4.0 * _radial_moment(self.inflow, 1, False, 2) / self.induced

    @property
    def k_y(self) -> float:
        return 4.0 * _radial_moment(self.inflow, 1, True, 2) / self.induced

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]:
        """lambda_i(r, psi) (-); r by R, psi (rad)."""
        return self.inflow.induced_at(r, psi)


def peters_he_steady_state(
    states: PetersHeStates,
    cosine_loads: ArrayLike,
    sine_loads: ArrayLike,
    advance_ratio: float,
    shaft_tilt: float = 0.0,
    tol: float = 1e-13,
    max_iterations: int = 100,
) -> PetersHeInflow:
    """Steady Peters–He inflow for loads tau with its own mass flow (nonlinear).

    The mass flow (V_T of the mean state, V of the others, the wake skew) is that of the
    total inflow lambda = mu tan(alpha_s) + lambda_0, lambda_0 the disk mean of the
    result (:func:`disk_mean`), solved for by Brent's method around Glauert's value of
    the thrust C_T = (2 / sqrt 3) tau_1^0.

    Raises
    ------
    SolutionError
        If the iteration does not settle (no steady state with the wake leaving downward).
    """
    tc = np.asarray(cosine_loads, dtype=float)
    mu, freestream = _check_flight(advance_ratio, shaft_tilt)
    ct = 2.0 / math.sqrt(3.0) * float(tc[0]) if states.cosine[0] == (0, 1) else 0.0
    if not ct > 0.0:
        raise InputError("cosine_loads[0]", float(tc[0]), "a positive thrust load tau_1^0")

    def solve(lam0: float) -> PetersHeInflow:
        flow = mass_flow(mu, max(freestream + lam0, 0.0), lam0)
        return peters_he_steady(states, tc, sine_loads, flow)

    def excess(lam0: float) -> float:
        return disk_mean(solve(lam0)) - lam0

    # lambda_0 = k / V_T(lambda_0): the excess falls from +inf at the smallest mass flow
    # to below zero for lambda_0 >> sqrt(C_T / 2)
    low = max(1e-9, 1e-6 * math.sqrt(0.5 * ct), -freestream + 1e-9)
    high = math.sqrt(0.5 * ct) * 4.0 + abs(freestream)
    try:
        if excess(low) <= 0.0 or excess(high) >= 0.0:
            raise ValueError("not bracketed")
        lam0 = brentq(excess, low, high, xtol=tol * math.sqrt(0.5 * ct), maxiter=max_iterations)
    except (ValueError, RuntimeError, InputError):
        raise SolutionError("steady Peters–He mass flow has no solution with the wake "
                            "leaving downward") from None
    return solve(lam0)


def peters_he_loads(
    states: PetersHeStates,
    radius: ArrayLike,
    weights: ArrayLike,
    azimuths: ArrayLike,
    lift: ArrayLike,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Generalized loads (tau^c, tau^s) of the blades' lift distributions.

    Parameters
    ----------
    states : PetersHeStates
    radius, weights : array_like (n_r,)
        Radial quadrature stations (by R) and weights (by R).
    azimuths : array_like (n_b,)
        psi_q of each blade (rad).
    lift : array_like (n_b, n_r)
        Lift per unit span by rho Omega^2 R^3 (-), positive up.
    """
    r = np.asarray(radius, dtype=float)
    w = np.asarray(weights, dtype=float)
    psi = np.asarray(azimuths, dtype=float)
    f = np.asarray(lift, dtype=float)
    if r.ndim != 1 or w.shape != r.shape:
        raise InputError("radius/weights", (r.shape, w.shape), "two 1-D arrays of one length")
    if f.shape != (psi.size, r.size):
        raise InputError("lift", f.shape, f"shape (blades, stations) = {(psi.size, r.size)}")
    tc = np.zeros(len(states.cosine))
    for a, (m, n) in enumerate(states.cosine):
        integral = f @ (w * peters_he_shape(m, n, r))
        scale = 1.0 / (2.0 * math.pi) if m == 0 else 1.0 / math.pi
        tc[a] = scale * float(np.sum(integral * np.cos(m * psi)))
    ts = np.zeros(len(states.sine))
    for a, (m, n) in enumerate(states.sine):
        integral = f @ (w * peters_he_shape(m, n, r))
        ts[a] = float(np.sum(integral * np.sin(m * psi))) / math.pi
    return tc, ts
