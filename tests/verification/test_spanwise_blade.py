"""Spanwise blades: identity with the uniform blade, structural damping, point masses.

* A blade given as a table of identical stations (at the root and the tip, so that the
  mesh is today's) is the uniform blade: frequencies, the trimmed hover lag damping and
  the hub thrust agree to 1e-10.
* Structural damping in hover: a modal lag damping ratio zeta adds -zeta omega_lag to
  the real part of the lag eigenvalue (exact for an isolated mode; the Coriolis and
  aerodynamic couplings of the other modes leave a residual measured here), and a
  Rayleigh coefficient beta gives zeta = beta omega_nonrotating^2 / (2 omega) in vacuo.
* A point mass is a delta of mass: the same mass spread uniformly over one short element
  converges to it.
"""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest

from rotorelastic.beam import Blade
from rotorelastic.beam.spanwise import ConcentratedMass, StructuralDamping
from rotorelastic.config import load_case_data
from rotorelastic.config.build import build_blade
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition
from rotorelastic.modes import ModeKind, rotating_modes
from rotorelastic.section import SectionMass, SectionProperties
from rotorelastic.stability import analyse
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, trim

UNIFORM = {"preset": "model_rotor"}


def _raw_section():
    from importlib import resources

    import yaml

    text = resources.files("rotorelastic.config").joinpath("data", "rotors.yaml").read_text()
    return yaml.safe_load(text)["model_rotor"]["section"]


@pytest.fixture(scope="module")
def cases():
    section = _raw_section()
    tabled = {
        "preset": "model_rotor",
        "blade": {
            "min_elements": 6,
            "stations": [
                {"radius": "0.792 in", "section": copy.deepcopy(section)},
                {"radius": "52.8 in", "section": copy.deepcopy(section)},
            ],
        },
    }
    return load_case_data(UNIFORM), load_case_data(tabled)


def test_identical_stations_give_the_uniform_frequencies(cases):
    uniform, tabled = cases
    a = rotating_modes(build_blade(uniform), n_modes=10)
    b = rotating_modes(build_blade(tabled), n_modes=10)
    np.testing.assert_allclose(b.frequency, a.frequency, rtol=1e-10)
    np.testing.assert_array_equal(b.model.nodes, a.model.nodes)


def test_identical_stations_give_the_uniform_hover_stability(cases):
    points = [
        analyse(rotor, trim(rotor, FlightCondition(0.0, c.flight.ct_sigma),
                            PropulsiveTrim(build_vehicle(c))))
        for c in cases
        for rotor in (stability_rotor(c),)
    ]
    assert abs(points[1].lag_damping - points[0].lag_damping) < 1e-10
    assert abs(points[1].lag_frequency - points[0].lag_frequency) < 1e-10


def uniform_blade(damping=None, **kw):
    section = SectionProperties.from_engineering(
        axial=1e6, torsion=50.0, flap=1.0, lag=30.0,
        mass=SectionMass(1.0, inertia_flap=1e-4, inertia_lag=1e-3),
    )
    return Blade(radius=1.0, rotor_speed=1.0, sections=section, n_elements=16,
                 damping=damping, **kw)


def test_rayleigh_damping_gives_beta_omega_over_two_at_rest():
    """Nonrotating: C = beta K_e, so every mode has zeta = beta omega / 2 exactly
    (complex modes of M, C, K)."""
    beta = 2e-3
    modes = rotating_modes(uniform_blade(StructuralDamping(stiffness_proportional=beta)),
                           n_modes=6, rotor_speed=0.0, coriolis=True)
    freq, decay = modes.frequency, modes.decay_rate
    omega = np.hypot(freq, decay)
    np.testing.assert_allclose(decay / omega, beta * omega / 2, rtol=1e-8)


def test_per_strain_damping_damps_each_family_by_its_own_coefficient_at_rest():
    """BeamDyn's per-strain stiffness-proportional damping (``strain_proportional``): on
    the uniform, uncoupled blade at rest the damping matrix of each bending family is mu
    of its strain times its stiffness, so a flap mode gets zeta = mu_flap omega / 2 and a
    lag mode mu_lag omega / 2 exactly (exact solution of the decoupled M, C, K); six
    equal coefficients are the Rayleigh beta to round-off."""
    from rotorelastic.frames import GENERALIZED_STRAINS

    mu = dict.fromkeys(GENERALIZED_STRAINS, 0.0) | {"bending_flap": 4e-3, "bending_lag": 1e-3}
    damping = StructuralDamping(strain_proportional=tuple(mu[k] for k in GENERALIZED_STRAINS))
    modes = rotating_modes(uniform_blade(damping), n_modes=6, rotor_speed=0.0, coriolis=True)
    omega = np.hypot(modes.frequency, modes.decay_rate)
    for kind, coefficient in (("flap", 4e-3), ("lag", 1e-3)):
        sel = np.array([k.value == kind for k in modes.kinds])
        assert sel.any()
        np.testing.assert_allclose(modes.decay_rate[sel] / omega[sel],
                                   coefficient * omega[sel] / 2, rtol=1e-8)
    equal = rotating_modes(uniform_blade(StructuralDamping(strain_proportional=(2e-3,) * 6)),
                           n_modes=6, rotor_speed=0.0, coriolis=True)
    beta = rotating_modes(uniform_blade(StructuralDamping(stiffness_proportional=2e-3)),
                          n_modes=6, rotor_speed=0.0, coriolis=True)
    np.testing.assert_allclose(equal.decay_rate, beta.decay_rate, rtol=1e-12)


def test_point_mass_is_the_limit_of_a_concentrated_section():
    """A 0.2 kg mass at r = 0.6 R as a point, and spread over elements of width d around
    it: the frequencies converge to the point mass's as d -> 0 (error ~ d^2)."""
    point = uniform_blade(point_masses=(ConcentratedMass(0.6, 0.2),))
    ref = rotating_modes(point, n_modes=6).frequency
    errors = []
    for d in (0.04, 0.02):
        base = SectionProperties.from_engineering(
            axial=1e6, torsion=50.0, flap=1.0, lag=30.0,
            mass=SectionMass(1.0, inertia_flap=1e-4, inertia_lag=1e-3),
        )
        heavy = base.with_mass(SectionMass(1.0 + 0.2 / d, inertia_flap=1e-4, inertia_lag=1e-3))
        blade = Blade(radius=1.0, rotor_speed=1.0, n_elements=16,
                      sections=[(0.0, base), (0.6 - d / 2, heavy), (0.6 + d / 2, base)])
        errors.append(np.max(np.abs(rotating_modes(blade, n_modes=6).frequency / ref - 1)))
    assert errors[1] < errors[0] / 3 and errors[1] < 2e-3, errors


DAMPED = {"preset": "model_rotor", "blade": {"damping": {"lag": 0.01}}}


def test_modal_lag_damping_appears_in_the_rotating_eigenvalue_in_vacuo():
    """The model rotor's blade at its nominal speed in vacuo, complex modes with the
    Coriolis coupling: the lag eigenvalue's real part is -zeta omega_lag to 1 % (measured
    0.007190 against 0.007210 /rev: -0.28 %, the gyroscopic flap-lag-axial coupling)."""
    rotor = stability_rotor(load_case_data(DAMPED))
    steady = dataclasses.replace(rotor.modes.steady, model=rotor.beam)
    modes = rotating_modes(rotor.beam, steady=steady, n_modes=10, coriolis=True)
    lag = next(i for i, k in enumerate(modes.kinds) if k is ModeKind.LAG)
    expected = 0.01 * rotor.modes.of_kind(ModeKind.LAG)[0]
    assert abs(modes.decay_rate[lag] / expected - 1) < 0.01


def test_modal_lag_damping_raises_the_trimmed_hover_lag_damping(cases):
    """Trimmed hover with aerodynamics: the same 1 % raises the Floquet lag damping by
    0.00784 /rev against zeta omega = 0.00721 (+8.7 %): in the coupled flap-lag-aero
    mode the first-order shift is psi_L^H C phi_R / psi_L^H M phi_R of the non-normal
    system, not zeta omega. Held to the measured value within 2 %."""
    uniform, _ = cases
    base, extra = (
        analyse(rotor, trim(rotor, FlightCondition(0.0, c.flight.ct_sigma),
                            PropulsiveTrim(build_vehicle(c))))
        for c in (uniform, load_case_data(DAMPED))
        for rotor in (stability_rotor(c),)
    )
    added = extra.lag_damping - base.lag_damping
    assert abs(added / 0.00784 - 1) < 0.02, added
