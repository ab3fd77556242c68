"""The steady inflow models of the trim (Drees, uniform momentum, steady Pitt–Peters) and
Prandtl's tip loss, against momentum theory, the published Pitt–Peters gradient, a
rigid-blade estimate of the cyclic shifts and blade-element momentum theory.

Sources.

* Glauert, H., ARC R&M 1111, 1926 (momentum theory: hover lambda = sqrt(C_T / 2));
  Leishman, J. G., *Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Sec. 2.14.
* Pitt, D. M. and Peters, D. A., Vertica 5(1), 1981, and Peters, D. A. and HaQuang, N.,
  JAHS 33(4), 1988: the steady gain matrix, whose moment-free longitudinal gradient is
  k_x = lambda_1c / lambda_0 = (15 pi / 32) tan(chi / 2).
* Drees, J. M., J. Helicopter Association of Great Britain 3(2), 1949: k_x = (4/3)(1 -
  cos chi - 1.8 mu^2) / sin chi, k_y = -2 mu (Leishman Table 3.1).
* Johnson, W., *Helicopter Theory*, 1980, Sec. 5.2 (rigid-blade flap harmonics): with
  the lift (a c / 2)(U_T^2 theta - U_T U_P), an inflow term lambda_0 k_x r cos psi gives
  the 1/rev cosine flap moment lambda_0 k_x / 4, theta_1c cos psi gives theta_1c (1/4 +
  mu^2 / 8); k_y r sin psi gives lambda_0 k_y / 4 and theta_1s sin psi theta_1s (1/4 +
  3 mu^2 / 8). So the cyclic that keeps the blade's 1/rev loading when the gradients
  change is d theta_1c = d(k_x lambda_0) / (1 + mu^2 / 2), d theta_1s = d(k_y lambda_0)
  / (1 + 3 mu^2 / 2) (exact, at every station, in hover).
* Leishman Sec. 3.3.6 (Prandtl's tip-loss function in blade-element momentum theory),
  ``inflow.hover_bemt_inflow``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from rotorelastic.config import build_rotor_model, load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.inflow import (
    Drees,
    PittPetersSteady,
    SteadyInflow,
    UniformMomentum,
    hover_bemt_inflow,
    momentum_inflow,
    pitt_peters_steady,
    prandtl_tip_loss,
)
from rotorelastic.models import FlightCondition, Models
from rotorelastic.response.blade import blade_response
from rotorelastic.response.timefe import TimeMesh
from rotorelastic.rotor import Controls, Flight, hub_loads, root_loads
from rotorelastic.rotor.model import TipLoss
from rotorelastic.section import ShearModel
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, WindTunnelTrim, trim

CT_SIGMA = 0.08


@pytest.fixture(scope="module")
def case():
    return load_case_data({"preset": "model_rotor"})


@pytest.fixture(scope="module")
def rotor(case):
    return stability_rotor(case, ShearModel(case.shear))


# --- hover -----------------------------------------------------------------------------


@pytest.mark.parametrize("ct", [0.002, 0.007, 0.012])
def test_hover_mean_inflow_is_glauert_momentum(ct):
    # exact: both are the root of the same momentum equation (bracketed to 1e-14/1e-15)
    glauert = math.sqrt(ct / 2.0)
    assert UniformMomentum().distribution(ct).induced == pytest.approx(glauert, rel=1e-12)
    pp = PittPetersSteady().distribution(ct)
    assert pp.induced == pytest.approx(glauert, rel=1e-12)
    assert pp.k_x == 0.0 and pp.k_y == 0.0


@pytest.mark.slow
def test_hover_trims_agree(rotor):
    sols = {m: trim(rotor, FlightCondition(0.0, CT_SIGMA), WindTunnelTrim(), Models(inflow=m))
            for m in SteadyInflow if m is not SteadyInflow.PETERS_HE}
    base = sols[SteadyInflow.DREES]
    # Drees in hover has no gradients: the uniform trim is the same computation
    uni = sols[SteadyInflow.UNIFORM]
    assert uni.controls == base.controls
    pp = sols[SteadyInflow.PITT_PETERS]
    assert pp.converged and pp.variable_names[-2:] == ("cl_inflow", "cm_inflow")
    # the axisymmetric hover loading has no aerodynamic hub moments, so no first-harmonic
    # states; the controls agree to the trim tolerance (1e-9 on the residuals)
    assert abs(pp.variable_history[-1][3]) < 1e-8 and abs(pp.variable_history[-1][4]) < 1e-8
    for a, b in zip((pp.controls.collective, pp.controls.cosine, pp.controls.sine),
                    (base.controls.collective, base.controls.cosine, base.controls.sine),
                    strict=True):
        assert a == pytest.approx(b, abs=1e-8)
    assert pp.inflow.induced == pytest.approx(base.inflow.induced, rel=1e-9)


# --- forward flight: the longitudinal gradient ------------------------------------------


@pytest.mark.parametrize("mu", [0.05, 0.1, 0.2, 0.35])
def test_pitt_peters_gradient_is_the_published_one(mu):
    ct, alpha = 0.007, math.radians(4.0)
    pp = pitt_peters_steady(ct, 0.0, 0.0, mu, alpha)
    # exact: the (lambda_1c, C_T) gain over the (lambda_0, C_T) gain of Lt, at the
    # state's own wake skew
    assert pp.k_x == pytest.approx(15.0 * math.pi / 32.0 * math.tan(pp.flow.wake_skew / 2.0),
                                   rel=1e-12)
    # and the moment-free mean inflow is Glauert's
    assert pp.induced == pytest.approx(momentum_inflow(ct, mu, alpha).induced, rel=1e-10)


# k_x of Drees and of Pitt–Peters (moment-free) for C_T = 0.007, alpha_s = 4 deg, from
# the formulas above (wake skew 44, 68, 81, 84 deg): both rise from 0 in hover; they agree
# within 12 % of Pitt–Peters's at mu <= 0.1, and Drees's falls away above (its -1.8 mu^2
# term): 17 % below at mu = 0.2, 32 % at mu = 0.35. The table pins those numbers (0.005).
KX = [  # mu, Drees, Pitt–Peters
    (0.05, 0.528, 0.593),
    (0.1, 0.881, 1.001),
    (0.2, 1.044, 1.260),
    (0.35, 0.913, 1.335),
]


@pytest.mark.parametrize(("mu", "drees", "pitt_peters"), KX)
def test_drees_and_pitt_peters_gradients(mu, drees, pitt_peters):
    ct, alpha = 0.007, math.radians(4.0)
    d = Drees().distribution(ct, mu, alpha)
    pp = pitt_peters_steady(ct, 0.0, 0.0, mu, alpha)
    assert d.k_x == pytest.approx(drees, abs=0.005)
    assert pp.k_x == pytest.approx(pitt_peters, abs=0.005)
    assert d.k_y == pytest.approx(-2.0 * mu, rel=1e-12)


# --- forward flight: the propulsive trims -----------------------------------------------


@pytest.fixture(scope="module", params=[0.2, 0.35])
def trims(request, rotor, case):
    vehicle = build_vehicle(case)
    # Peters–He's steady inflow is an iteration of trims (trim.finite_state, 15 states)
    return request.param, {
        m: trim(rotor, FlightCondition(request.param, CT_SIGMA), PropulsiveTrim(vehicle),
                Models(inflow=m, harmonics=4))
        for m in SteadyInflow
    }


@pytest.mark.slow
def test_every_inflow_model_trims(trims):
    _, sols = trims
    for sol in sols.values():
        assert sol.converged and np.abs(sol.residual).max() <= 1e-9
    pp = sols[SteadyInflow.PITT_PETERS]
    # the inflow of the converged point is the one of the rotor's own aerodynamic moments
    assert pp.variable_names[-3:] == ("ct_inflow", "cl_inflow", "cm_inflow")


@pytest.mark.slow
@pytest.mark.parametrize("model", [SteadyInflow.UNIFORM, SteadyInflow.PITT_PETERS])
def test_control_shifts_follow_the_gradients(trims, model):
    """Against Drees: the collective moves by less than 0.1 deg (the mean inflow is the
    same momentum inflow to 1 %), and each cyclic by the rigid-blade estimate (module
    docstring) times a factor between 0.8 and 1.5. Measured factors 1.17-1.37: the
    estimate leaves out what the trimmed vehicle does with the changed rotor forces (the
    shaft tilt moves by up to 0.17 deg, changing the free-stream inflow mu tan alpha_s,
    and the elastic blade's hub moments enter the moment balance), which is why the band
    is not centred on 1."""
    mu, sols = trims
    d, other = sols[SteadyInflow.DREES], sols[model]
    assert abs(other.controls.collective - d.controls.collective) < math.radians(0.1)
    kx = other.inflow.k_x * other.inflow.induced - d.inflow.k_x * d.inflow.induced
    ky = other.inflow.k_y * other.inflow.induced - d.inflow.k_y * d.inflow.induced
    est_c = kx / (1.0 + mu * mu / 2.0)
    est_s = ky / (1.0 + 1.5 * mu * mu)
    ratio_c = (other.controls.cosine - d.controls.cosine) / est_c
    ratio_s = (other.controls.sine - d.controls.sine) / est_s
    assert 0.8 < ratio_c < 1.5, (ratio_c, math.degrees(est_c))
    assert 0.8 < ratio_s < 1.5, (ratio_s, math.degrees(est_s))


# --- tip loss ---------------------------------------------------------------------------

COLLECTIVE = math.radians(8.0)


def _hover_thrust(rotor) -> float:
    """C_T at the fixed collective with the uniform momentum inflow of its own thrust."""
    psi = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)

    def thrust(ct: float) -> float:
        flight = Flight(0.0, 0.0, UniformMomentum().distribution(ct))
        resp = blade_response(rotor, Controls(COLLECTIVE), flight, TimeMesh())
        return float(hub_loads(rotor, root_loads(rotor, resp.controls, flight,
                                                  resp.state(psi))).coefficients[2])

    return brentq(lambda c: thrust(c) - c, 0.002, 0.012, xtol=1e-12)


@pytest.fixture(scope="module")
def hover_rotor(case):
    return build_rotor_model(case, n_modes=6)


@pytest.fixture(scope="module")
def hover_thrusts(hover_rotor):
    return {tl: _hover_thrust(dataclasses.replace(hover_rotor, tip_loss=tl)) for tl in TipLoss}


def _rigid(rotor):
    """Stations, weights (root cut-out applied), pitch and lift slope of the rigid blade."""
    r = rotor.stations.ravel()
    w = (rotor.beam.weights * rotor.aero_weight).ravel()
    theta = rotor.beam.geometry[:, 1] + rotor.control_pitch(Controls(COLLECTIVE), 0.0)
    a = float(rotor.aero.airfoil.lift_slope(0.75 / rotor.speed_of_sound))
    return r, w, theta, a


@pytest.mark.slow
def test_tip_loss_off_is_the_default(case, hover_rotor, hover_thrusts):
    assert hover_rotor.tip_loss is TipLoss.NONE
    assert build_rotor_model(case.model_copy(), n_modes=6).tip_loss is TipLoss.NONE
    # exactly the same computation
    assert _hover_thrust(hover_rotor) == hover_thrusts[TipLoss.NONE]


@pytest.mark.slow
def test_hover_thrust_drop_with_tip_loss(hover_rotor, hover_thrusts):
    """Thrust at 8 deg collective, hover: the relative drop with Prandtl's tip loss.

    Ours 4.33 %. The same model on a rigid blade (uniform momentum inflow, lift times
    F(r, lambda / r)) gives 4.52 %: the elastic blade agrees with it within 10 % of the
    drop (its coning and elastic twist move the loading). Blade-element momentum theory
    with F in the annulus momentum balance (``hover_bemt_inflow``) gives 3.74 %: there
    the loss raises the inflow near the tip locally and the lift falls to zero there
    through the angle of attack, while here F scales the lift under a uniform inflow; the
    rigid-blade forms differ by 21 % of the drop, so the tolerance to BEMT is 25 %.
    """
    drop = 1.0 - hover_thrusts[TipLoss.PRANDTL] / hover_thrusts[TipLoss.NONE]
    r, w, theta, a = _rigid(hover_rotor)
    sigma, n = hover_rotor.solidity, hover_rotor.blades

    def rigid(tip_loss: bool) -> float:
        def g(ct: float) -> float:
            lam = math.sqrt(ct / 2.0)
            f = prandtl_tip_loss(r, lam / r, n, small_angle=True) if tip_loss else 1.0
            return ct - 0.5 * sigma * a * float(np.sum(w * f * (theta * r * r - lam * r)))

        return brentq(g, 1e-5, 0.05, xtol=1e-14)

    rigid_drop = 1.0 - rigid(True) / rigid(False)
    with_loss = hover_bemt_inflow(r, theta, sigma, a, n, tip_loss=True).thrust_coefficient(w)
    without = hover_bemt_inflow(r, theta, sigma, a, n, tip_loss=False).thrust_coefficient(w)
    bemt_drop = 1.0 - with_loss / without
    assert drop == pytest.approx(rigid_drop, rel=0.10)
    assert drop == pytest.approx(bemt_drop, rel=0.25)
    assert 0.03 < bemt_drop < 0.045 and 0.04 < drop < 0.047
