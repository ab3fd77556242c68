"""Multiblade system with dynamic inflow: exact properties of its construction.

* Without the inflow the N blades are independent: every multiblade form of a blade mode
  has the isolated blade's Floquet exponent (exactly in hover, where the multiblade system
  has constant coefficients; to the integration error in forward flight, which falls with
  the samples).
* Blade b + 1 at psi is blade b at psi + 2 pi / N: A(psi + 2 pi / N) = D A(psi) D, D the
  sign of the differential coordinate (the property the Floquet analysis over one blade
  passage rests on).
* The inflow channels equal central differences of the seam's own functions (the channels
  are forward differences, step 1e-7, alongside the blade's tangents): the modal force
  (``rotor.modal_force``, with its nonlinear axial condensation) under a shifted inflow, and
  the aerodynamic load integrals of states expanded by ``rotor.expand``.
* Multiblade coupling made explicit: in hover, Pitt–Peters's states reach only the
  collective and first cyclic coordinates, so the differential mode of a four-bladed rotor
  keeps the isolated blade's roots; Peters–He's second harmonic reaches the differential
  coordinate (cos 2 psi_b = (-1)^b cos 2 psi for N = 4) through a periodic coefficient and
  moves it in the Floquet analysis (not in the constant-coefficient mean).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.inflow.dynamic import InflowModel
from rotorelastic.models import FlightCondition, Models
from rotorelastic.rotor import aero_loads, expand, modal_force
from rotorelastic.rotor.inflow import ShiftedInflow, inflow_linearization, steady_mass_flow
from rotorelastic.rotor.jacobian import tangent_jacobian
from rotorelastic.stability import analyse
from rotorelastic.stability.analysis import StabilityMethod, stability
from rotorelastic.stability.fixed_frame import InflowSubsystem, inflow_blocks
from rotorelastic.stability.linearize import linearize
from rotorelastic.stability.multiblade import (
    _differential_sign,
    multiblade_samples,
    multiblade_stability,
    multiblade_system,
    multiblade_transform,
    quasi_steady_inflow,
)
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, trim

PITT_PETERS = Models(dynamic_inflow="pitt-peters")


@pytest.fixture(scope="module")
def rotor(model_rotor_case):
    return stability_rotor(model_rotor_case)


@pytest.fixture(scope="module")
def points(model_rotor_case, rotor):
    vehicle = build_vehicle(model_rotor_case)
    ct = model_rotor_case.flight.ct_sigma
    return {mu: analyse(rotor, trim(rotor, FlightCondition(mu, ct), PropulsiveTrim(vehicle)))
            for mu in (0.0, 0.3)}


def _isolated(rotor, eq, samples):
    blade = linearize(rotor, eq.controls, eq.flight, eq.response, samples=samples)
    return blade, stability(blade)


def test_transform_and_samples():
    t, td, tdd = multiblade_transform(4, np.array([0.3]))
    psi_b = 0.3 + np.pi / 2 * np.arange(4)
    np.testing.assert_allclose(t[0], np.stack([np.ones(4), np.cos(psi_b), np.sin(psi_b),
                                               [1, -1, 1, -1]], axis=1), atol=1e-15)
    np.testing.assert_allclose(td[0][:, 1], -np.sin(psi_b), atol=1e-15)
    np.testing.assert_allclose(tdd[0][:, 2], -np.sin(psi_b), atol=1e-15)
    assert [multiblade_samples(72, n) for n in (2, 3, 4, 5, 7)] == [72, 72, 72, 80, 84]


def test_uncoupled_blades_in_hover_are_the_isolated_blade(rotor, points):
    eq = points[0.0].equilibrium
    blade, alone = _isolated(rotor, eq, 72)
    mb = multiblade_system(rotor, blade)
    for method in (StabilityMethod.CONSTANT, StabilityMethod.FLOQUET):
        res = multiblade_stability(mb, method)
        for label, damping in zip(alone.labels, alone.damping, strict=True):
            forms = res.forms(label)
            assert len(forms) == rotor.blades
            np.testing.assert_allclose(res.damping[list(forms)], damping, atol=1e-10)


def test_uncoupled_blades_in_forward_flight_converge_to_the_isolated_blade(rotor, points):
    eq = points[0.3].equilibrium
    errors = []
    for samples in (72, 144):
        blade, alone = _isolated(rotor, eq, samples)
        res = multiblade_stability(multiblade_system(rotor, blade))
        worst = 0.0
        for label, damping in zip(alone.labels, alone.damping, strict=True):
            if label.startswith("flap 1"):
                continue  # locked at 1/rev: two real exponents, the isolated list keeps one
            worst = max(worst, float(np.max(np.abs(res.damping[list(res.forms(label))]
                                                   - damping))))
        errors.append(worst)
    assert errors[0] < 2e-5
    assert errors[1] < errors[0] / 8  # fourth-order Magnus: 16x at twice the samples


def test_blade_passage_symmetry(rotor, points):
    eq = points[0.3].equilibrium
    dyn = analyse(rotor, eq, PITT_PETERS)
    mb = dyn.multiblade
    a = mb.system.matrices
    shift = mb.system.n_samples // mb.blades
    d = _differential_sign(mb)
    scale = np.abs(a).max()
    for k in (0, 5, 13):
        np.testing.assert_allclose(a[k + shift], d[:, None] * a[k] * d[None, :],
                                   atol=1e-11 * scale)


def test_channels_equal_differences_of_the_seam(rotor, points):
    eq = points[0.3].equilibrium
    flight, controls = eq.flight, eq.controls
    psi = np.array([0.4, 2.0, 4.1])
    r, rd = eq.response.evaluate(psi)
    uniform = (lambda x: np.ones_like(x),)
    k, c, ch = inflow_linearization(rotor, controls, flight, psi, r, rd, uniform)
    # the blade's own tangents are the stability analysis's (one shared evaluation)
    k_ref, c_ref = tangent_jacobian(rotor, controls, flight)(psi, r, rd)
    np.testing.assert_allclose(k, k_ref, rtol=0, atol=1e-12 * np.abs(k_ref).max())
    np.testing.assert_allclose(c, c_ref, rtol=0, atol=1e-12 * np.abs(c_ref).max())
    h = 1e-6
    model = rotor.beam
    radius = model.blade.hub_length / model.blade.radius + model.geometry[:, 0].reshape(
        model.weights.shape)
    # forcing: the seam's modal force under a uniformly shifted inflow
    g = []
    for sign in (1.0, -1.0):
        shifted = dataclasses.replace(
            flight, inflow=ShiftedInflow(flight.inflow, np.full((3, *radius.shape), sign * h)))
        g.append(modal_force(rotor, controls, shifted)(psi, r, rd))
    # forward differences of step 1e-7 (those of the blade's own aerodynamic tangents):
    # truncation ~1e-7 of the largest entry
    np.testing.assert_allclose(ch.forcing[:, :, 0], (g[0] - g[1]) / (2 * h),
                               rtol=0, atol=1e-6 * np.abs(ch.forcing).max())

    # load integrals: states expanded by the seam (nonlinear axial condensation)
    def thrust(rr, rrd):
        state = expand(rotor, controls, psi, rr, rrd)
        loads = aero_loads(rotor, controls, flight, state)
        fz = loads.section.force_rotating[..., 2] * rotor.aero_weight * model.weights
        return fz.sum(axis=(1, 2))

    for k in range(r.shape[1]):
        e = np.zeros_like(r)
        e[:, k] = h
        d_r = (thrust(r + e, rd) - thrust(r - e, rd)) / (2 * h)
        d_rd = (thrust(r, rd + e) - thrust(r, rd - e)) / (2 * h)
        scale = np.abs(ch.loads_r).max() + np.abs(ch.loads_rd).max()
        np.testing.assert_allclose(ch.loads_r[:, 0, k], d_r, atol=2e-6 * scale)
        np.testing.assert_allclose(ch.loads_rd[:, 0, k], d_rd, atol=2e-6 * scale)


def test_which_coordinates_the_inflow_reaches_in_hover(rotor, points):
    eq = points[0.0].equilibrium
    _, alone = _isolated(rotor, eq, 72)
    lag = alone.damping[alone.index("lag 1")]
    pitt = analyse(rotor, eq, PITT_PETERS, StabilityMethod.CONSTANT).result
    assert pitt.damping[pitt.index("lag 1 differential")] == pytest.approx(lag, abs=1e-10)
    assert abs(pitt.damping[pitt.index("lag 1 regressive")] - lag) > 1e-3
    he1 = analyse(rotor, eq, Models(dynamic_inflow="peters-he", harmonics=1),
                  StabilityMethod.CONSTANT).result
    assert he1.damping[he1.index("lag 1 differential")] == pytest.approx(lag, abs=1e-10)
    # the second harmonic reaches z_d through tau^2 ~ z_d cos 2 psi: a periodic coupling
    # even in hover, which the constant-coefficient mean drops and Floquet keeps
    he2 = analyse(rotor, eq, Models(dynamic_inflow="peters-he", harmonics=2))
    assert InflowSubsystem(InflowModel.PETERS_HE, 2).description(rotor, eq).n_states == 6
    mean = multiblade_stability(he2.multiblade, StabilityMethod.CONSTANT)
    assert mean.damping[mean.index("lag 1 differential")] == pytest.approx(lag, abs=1e-10)
    res = he2.result
    assert abs(res.damping[res.index("lag 1 differential")] - lag) > 1e-5
    # Floquet of a constant-coefficient system is its eigenvalues
    floquet = analyse(rotor, eq, PITT_PETERS).result
    np.testing.assert_allclose(np.sort(floquet.damping), np.sort(pitt.damping), atol=1e-9)


def test_bad_input(rotor, points):
    eq = points[0.0].equilibrium
    blade, _ = _isolated(rotor, eq, 70)  # 70 is not a multiple of 4 blades
    with pytest.raises(InputError, match="samples"):
        multiblade_system(rotor, blade)
    with pytest.raises(InputError, match=r"flight\.inflow"):
        steady_mass_flow(dataclasses.replace(eq.flight, inflow=None))
    with pytest.raises(InputError, match="harmonics"):
        analyse(rotor, eq, Models(dynamic_inflow="peters-he", harmonics=99))


def test_vanishing_apparent_mass_returns_the_quasi_steady_inflow(rotor, points):
    """Inflow time constants driven to zero: the coupled blade roots converge, as O(M), to
    those of the system with the inflow eliminated algebraically (quasi-steady inflow),
    to 1e-8 at a mass scale of 1e-8 (hover, constant coefficients)."""
    eq = points[0.0].equilibrium
    dyn = analyse(rotor, eq, PITT_PETERS, StabilityMethod.CONSTANT)
    coupling = InflowSubsystem(InflowModel.PITT_PETERS).description(rotor, eq)
    psi = dyn.blade.psi
    r, rd = eq.response.evaluate(psi)
    *_, channels = inflow_linearization(rotor, eq.controls, eq.flight, psi, r, rd,
                                        coupling.shapes)
    reduced = np.linalg.eigvals(quasi_steady_inflow(dyn.multiblade).system.mean())
    errors = []
    for scale in (1e-4, 1e-6, 1e-8):
        fast = dataclasses.replace(coupling, dynamics=dataclasses.replace(
            coupling.dynamics, mass=scale * coupling.dynamics.mass))
        mb = multiblade_system(rotor, dyn.blade, [inflow_blocks(rotor, dyn.blade, channels, fast)])
        roots = np.linalg.eigvals(mb.system.mean())
        near = [roots[np.argmin(np.abs(roots - z))] for z in reduced]
        errors.append(max(abs(a - b) for a, b in zip(near, reduced, strict=True)))
    assert errors[-1] < 1e-8
    assert errors[0] / errors[1] == pytest.approx(100.0, rel=0.2)
    # the quasi-steady inflow alone already takes most of the regressive lag's loss
    _, alone = _isolated(rotor, eq, 72)
    qs = multiblade_stability(quasi_steady_inflow(dyn.multiblade), StabilityMethod.CONSTANT)
    assert qs.damping[qs.index("lag 1 regressive")] < 0.95 * alone.lag_damping


@pytest.fixture(scope="module")
def unsteady_hover(rotor, points):
    from rotorelastic.response.unsteady import unsteady_option

    aero = unsteady_option(rotor)
    p = analyse(rotor, points[0.0].equilibrium, Models(aero="unsteady"))
    alone, ueq = p.result, p.equilibrium
    return aero, alone, ueq


def test_unsteady_blades_uncoupled_and_differential(rotor, unsteady_hover):
    """With the Leishman–Beddoes states: uncoupled forms are the isolated blade's, and the
    Pitt–Peters inflow leaves the differential lag mode alone in hover (1e-10)."""
    _, alone, ueq = unsteady_hover
    dyn = analyse(rotor, ueq, Models(aero="unsteady", dynamic_inflow="pitt-peters"),
                  StabilityMethod.CONSTANT)
    assert dyn.multiblade.aero_states == dyn.blade.size - 2 * dyn.blade.n_modes > 0
    uncoupled = multiblade_stability(multiblade_system(rotor, dyn.blade),
                                     StabilityMethod.CONSTANT)
    lag = alone.lag_damping
    np.testing.assert_allclose(uncoupled.damping[list(uncoupled.forms("lag 1"))], lag,
                               atol=1e-10)
    res = dyn.result
    assert res.damping[res.index("lag 1 differential")] == pytest.approx(lag, abs=1e-10)
    assert res.damping[res.index("lag 1 regressive")] < 0.9 * lag
    assert sum(lab.startswith("inflow") for lab in res.labels) == 2  # lambda_0, the pair
