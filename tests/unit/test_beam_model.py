"""Blade input, discretization, static deflections and the modes API."""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.beam import Blade, assemble, discretize
from rotorelastic.errors import InputError
from rotorelastic.modes import ModeKind, fan_plot, rotating_modes, steady_state
from rotorelastic.section.properties import SectionMass, SectionProperties, ShearModel

MASS = SectionMass(1.0, inertia_flap=1e-4, inertia_lag=1e-3)


def _section(shear_model=ShearModel.UNITY, couplings=None):
    return SectionProperties.from_engineering(
        axial=1e4,
        torsion=2.0,
        flap=1.0,
        lag=5.0,
        shear_chordwise=300.0,
        shear_flapwise=100.0,
        shear_model=shear_model,
        couplings=couplings,
        mass=MASS,
    )


def _tip_load(model, **components):
    """Generalized load of point forces at the tip (nondimensional)."""
    q = np.zeros(model.n_dof)
    last = {name: i for i, name in enumerate(model.dof_fields)}  # last DOF of each name
    for name, value in components.items():
        q[last[name]] += value
    return q


@pytest.mark.parametrize("shear", [ShearModel.UNITY, ShearModel.NONE])
def test_static_tip_force_gives_timoshenko_deflection(shear):
    """w_tip = P L^3 / (3 EI) + P L / (k GA), exact for the cubic fields."""
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=_section(shear), n_elements=3)
    model = discretize(blade)
    p = 1e-4  # small: the second-order axial shortening is negligible
    load = _tip_load(model, wb=p, **({"ws": p} if shear is ShearModel.UNITY else {}))
    steady = steady_state(model, rotor_speed=0.0, load=load)
    expected = p / 3 + (p / 100.0 if shear is ShearModel.UNITY else 0.0)
    assert steady.tip()["w"] == pytest.approx(expected, rel=1e-6)


def test_extension_twist_coupling_twists_under_tension():
    """A positive extension–torsion stiffness K: with N at the tip and no torque the
    twist rate is -K N / (EA GJ - K^2) (section constitutive law, frames.py order)."""
    k = 20.0
    blade = Blade(
        radius=1.0,
        rotor_speed=1.0,
        n_elements=2,
        sections=_section(couplings={("extension", "torsion"): k}),
    )
    model = discretize(blade)
    n = 1e-2
    steady = steady_state(model, rotor_speed=0.0, load=_tip_load(model, u=n))
    assert steady.tip()["phi"] == pytest.approx(-k * n / (1e4 * 2.0 - k**2), rel=1e-6)


def test_nondimensional_scales():
    blade = Blade(radius=5.0, rotor_speed=40.0, sections=_section(), n_elements=2)
    model = discretize(blade)
    assert model.scales.mass_per_length == pytest.approx(1.0)
    # EI / (m0 Omega^2 R^4) and EA / (m0 Omega^2 R^2) on the stiffness diagonal
    diag = model.stiffness[0][[0, 6, 11, 15, 18, 20]]
    expected = np.array([1e4, 300.0, 100.0, 2.0, 1.0, 5.0])
    scale = 40.0**2 * np.array([25.0, 25.0, 25.0, 625.0, 625.0, 625.0])
    np.testing.assert_allclose(diag, expected / scale)


@pytest.mark.parametrize(
    "kwargs",
    [dict(radius=-1.0), dict(rotor_speed=0.0), dict(hub_length=2.0), dict(n_elements=0)],
)
def test_blade_rejects_bad_input(kwargs):
    base = dict(radius=1.0, rotor_speed=1.0, sections=_section())
    with pytest.raises(InputError):
        Blade(**{**base, **kwargs})


def test_piecewise_sections_and_mixed_shear_models():
    soft, stiff = _section(), _section()
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=[(0.0, soft), (0.5, stiff)])
    assert blade.section_at(0.7) is stiff and blade.section_at(0.2) is soft
    mixed = Blade(
        radius=1.0,
        rotor_speed=1.0,
        sections=[(0.0, soft), (0.5, soft.with_shear_model(ShearModel.NONE))],
    )
    with pytest.raises(InputError):
        discretize(mixed)
    with pytest.raises(InputError):
        Blade(radius=1.0, rotor_speed=1.0, sections=[(0.2, soft)], hub_length=0.1)


def test_fan_plot_agrees_with_rotating_modes_and_labels_sum_to_one():
    blade = Blade(
        radius=1.0,
        rotor_speed=2.0,
        sections=_section(),
        precone=0.05,
        root_pitch=0.1,
        pretwist=-0.1,
        n_elements=4,
    )
    speeds = np.array([0.0, 1.0, 2.0, 3.0])
    fan = fan_plot(blade, speeds, n_modes=6)
    for i, speed in enumerate(speeds):
        modes = rotating_modes(blade, rotor_speed=speed, n_modes=6)
        np.testing.assert_allclose(fan.frequency[i], modes.frequency, rtol=1e-10)
        assert fan.kinds[i] == modes.kinds
    np.testing.assert_allclose(fan.fractions.sum(axis=-1), 1.0)
    np.testing.assert_allclose(fan.frequency_hz, fan.frequency * 2.0 / (2 * np.pi))
    assert np.isnan(rotating_modes(blade, rotor_speed=0.0).frequency_per_rev).all()
    nominal = rotating_modes(blade)
    assert nominal.kinds[0] is ModeKind.FLAP
    np.testing.assert_allclose(nominal.frequency_per_rev, nominal.frequency)
    # mass-normalized shapes
    gm = nominal.shapes.T @ nominal.mass @ nominal.shapes
    np.testing.assert_allclose(gm, np.eye(gm.shape[0]), atol=1e-10)


def test_precone_flap_steady_state_balances_centrifugal_moment():
    """With precone the steady flap deflection falls toward the rotation plane."""
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=_section(), precone=0.05, n_elements=4)
    steady = steady_state(blade)
    assert steady.tip()["w"] < 0
    assert np.max(np.abs(assemble(steady.model, steady.q).residual)) < 1e-10


@pytest.mark.parametrize("moving", [False, True])
def test_batch_assembled_in_chunks_equals_batch_at_once(monkeypatch, moving):
    """The tangent assembly of a large batch forms its point Jacobians a chunk of states at
    a time (``ASSEMBLY_CHUNK_POINTS``); every residual, matrix and energy is the one of
    the batch formed at once, bit for bit (a blade with a tip mass, projected and not)."""
    from rotorelastic.beam import kernels
    from rotorelastic.beam import model as beam_model
    from rotorelastic.beam.spanwise import ConcentratedMass

    if kernels.compiled() is None:
        pytest.skip("the batch is formed at once without the compiled kernels")
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=_section(), n_elements=6,
                  point_masses=(ConcentratedMass(1.0, 0.05, y=0.01),))
    model = discretize(blade)
    rng = np.random.default_rng(3)
    q = 1e-3 * rng.standard_normal((5, 7, model.n_dof))
    rates = {"qd": 1e-3 * rng.standard_normal(q.shape),
             "qdd": 1e-3 * rng.standard_normal(q.shape)} if moving else {}
    pitch = 0.1 * rng.standard_normal(7)
    basis = rng.standard_normal((model.n_dof, 9))

    def both(**options):
        monkeypatch.setattr(beam_model, "ASSEMBLY_CHUNK_POINTS", 10**9)
        whole = assemble(model, q, **rates, rotor_speed=1.2, pitch=pitch, **options)
        monkeypatch.setattr(beam_model, "ASSEMBLY_CHUNK_POINTS", 2 * model.weights.size)
        return whole, assemble(model, q, **rates, rotor_speed=1.2, pitch=pitch, **options)

    for options in ({}, {"projection": basis}, {"rates": False}):
        whole, chunked = both(**options)
        for name in ("residual", "stiffness", "damping", "mass", "strain_energy",
                     "kinetic_energy"):
            a, b = getattr(whole, name), getattr(chunked, name)
            assert (a is None) == (b is None)
            if a is not None:
                assert a.shape == b.shape
                np.testing.assert_array_equal(a, b)
