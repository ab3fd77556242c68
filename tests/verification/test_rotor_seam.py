"""The rotor composition: exact root loads, hover symmetry, force summation, Jacobians.

Exact solutions used: the centrifugal root tension of a uniform blade clamped at e,
m Omega^2 (R^2 - e^2) / 2 (statics of the rotating blade); in steady hover the vertical
hub force is the integral of the vertical aerodynamic force (no vertical accelerations).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorelastic.beam import Blade
from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.timefe import TimeMesh, periodic_response
from rotorelastic.rotor import (
    Controls,
    Flight,
    aero_loads,
    build_rotor,
    expand,
    hub_loads,
    modal_force,
    modal_jacobian,
    root_loads,
)
from rotorelastic.section import SectionMass, SectionProperties


@pytest.fixture(scope="module")
def model_rotor():
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    return build_rotor(
        blade,
        blades=4,
        chord=case.rotor.chord,
        lock_number=6.5,
        tip_mach=0.27,
        reference_pitch=np.deg2rad(8),
    )


def test_root_tension_of_a_uniform_blade():
    """Vacuum, zero pitch: the root force is the centrifugal tension, exactly."""
    props = SectionProperties.from_engineering(
        axial=1e7,
        torsion=50.0,
        flap=200.0,
        lag=800.0,
        mass=SectionMass(2.0, inertia_flap=1e-5, inertia_lag=1e-4),
    )
    blade = Blade(radius=2.0, rotor_speed=40.0, sections=props, hub_length=0.2, n_elements=6)
    rotor = build_rotor(blade, blades=3, chord=0.1, lock_number=1e-9, n_modes=4)
    psi = np.array([0.0, 1.0])
    zero = np.zeros((2, rotor.n_modes))
    state = expand(rotor, Controls(0.0), psi, zero, zero)
    root = root_loads(rotor, Controls(0.0), Flight(), state)
    # the stretched blade is a little longer: EA = 1e7 N against ~1e4 N of tension
    sc = rotor.beam.scales
    exact = (
        2.0
        * 40.0**2
        * (2.0**2 - 0.2**2)
        / 2
        / (sc.mass_per_length * sc.rotor_speed**2 * sc.length**2)
    )
    assert root.force[:, 0] == pytest.approx(exact, rel=2e-3)
    np.testing.assert_allclose(root.force[:, 1:], 0.0, atol=1e-9 * exact)
    np.testing.assert_allclose(root.moment, 0.0, atol=1e-9 * exact)


def test_hover_response_is_axisymmetric_and_force_summation(model_rotor):
    rotor = model_rotor
    controls = Controls(np.deg2rad(8))
    flight = Flight(0.0, 0.0, Drees().distribution(0.08 * 0.089))
    sol = periodic_response(
        rotor.modal_mass,
        modal_force(rotor, controls, flight),
        TimeMesh(4, 3),
        jacobian=modal_jacobian(rotor, controls, flight),
        reuse_jacobian=True,
    )
    psi = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    r, rd = sol.evaluate(psi)
    np.testing.assert_allclose(r, np.broadcast_to(r[0], r.shape), atol=1e-9)
    np.testing.assert_allclose(rd, 0.0, atol=1e-8)
    state = expand(rotor, controls, psi, r, rd)
    hub = hub_loads(rotor, root_loads(rotor, controls, flight, state))
    loads = aero_loads(rotor, controls, flight, state)
    w = rotor.beam.weights  # (ne, ng), by R
    vertical = loads.section.force_rotating[..., 2]  # (nq, ne, ng)
    thrust = rotor.blades * np.mean(np.sum(vertical * w, axis=(1, 2)))
    assert hub.force[2] == pytest.approx(thrust, rel=1e-6)
    # in-plane hub forces and hub moments vanish in axisymmetric hover
    assert np.abs(hub.force[:2]).max() < 1e-9 * thrust
    assert np.abs(hub.moment[:2]).max() < 1e-9 * thrust
    assert hub.moment[2] < 0  # the air resists the rotation: the hub must supply torque
    # ... and that torque is the moment of the aerodynamic loads about the shaft: inertial
    # forces of a steady rotation have no moment about the axis (3.5e-4 measured: the aero
    # pitching moments, tilted by precone and slopes, add their small share).
    f = rotor.beam.fields(state.q)
    x = rotor.beam.geometry[:, 0].reshape(rotor.beam.weights.shape)
    e = rotor.beam.blade.hub_length / rotor.beam.blade.radius
    from rotorelastic.beam.derive import FIELDS
    from rotorelastic.frames import undeformed_to_rotating

    idx = {n: i for i, n in enumerate(FIELDS)}
    pos_b = np.stack([x + f[..., idx["u"]], f[..., idx["vb"]] + f[..., idx["vs"]],
                      f[..., idx["wb"]] + f[..., idx["ws"]]], axis=-1)
    pos = pos_b @ undeformed_to_rotating(rotor.beam.blade.precone).T
    pos[..., 0] += e
    fr = loads.section.force_rotating
    torque = rotor.blades * np.mean(np.sum((pos[..., 0] * fr[..., 1] - pos[..., 1] * fr[..., 0])
                                           * w, axis=(1, 2)))
    assert hub.moment[2] == pytest.approx(torque, rel=1e-3)


def test_modal_jacobian_matches_central_differences(model_rotor):
    rotor = model_rotor
    controls = Controls(np.deg2rad(6), np.deg2rad(1), np.deg2rad(-2))
    flight = Flight(0.25, np.deg2rad(-4), Drees().distribution(0.007, 0.25, np.deg2rad(-4)))
    g = modal_force(rotor, controls, flight)
    jac = modal_jacobian(rotor, controls, flight)
    rng = np.random.default_rng(1)
    psi = np.array([0.3, 2.1])
    r = rng.normal(scale=0.02, size=(2, rotor.n_modes))
    rd = rng.normal(scale=0.02, size=(2, rotor.n_modes))
    jq, jqd = jac(psi, r, rd)
    h = 1e-5
    for k in range(rotor.n_modes):
        e = np.zeros(rotor.n_modes)
        e[k] = h
        cq = (g(psi, r + e, rd) - g(psi, r - e, rd)) / (2 * h)
        cqd = (g(psi, r, rd + e) - g(psi, r, rd - e)) / (2 * h)
        scale = np.abs(jq).max()
        np.testing.assert_allclose(jq[:, :, k], cq, atol=1e-5 * scale)
        np.testing.assert_allclose(jqd[:, :, k], cqd, atol=1e-5 * np.abs(jqd).max())
    assert dataclasses.is_dataclass(controls)


def test_residual_from_the_expanded_point_inputs_is_the_formed_one(model_rotor):
    """The modal residual assembles the beam from the fields ``expand`` already formed for
    the axial solve (updated by the axial solution and its rates); forming them again from
    the expanded DOF gives the same residual."""
    from rotorelastic.beam import assemble

    rotor = model_rotor
    rng = np.random.default_rng(7)
    psi = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
    r, rd = (0.01 * rng.normal(size=(12, rotor.n_modes)) for _ in range(2))
    controls = Controls(0.15, 0.02, -0.05)
    state = expand(rotor, controls, psi, r, rd)
    assert state.point_inputs is not None
    kept = assemble(rotor.beam, state.q, state.qd, None, pitch=state.pitch, tangents=False,
                    point_inputs=state.point_inputs).residual
    formed = assemble(rotor.beam, state.q, state.qd, None, pitch=state.pitch,
                      tangents=False).residual
    modal = formed @ rotor.basis
    np.testing.assert_allclose(kept @ rotor.basis, modal, rtol=0,
                               atol=1e-13 * np.abs(modal).max())
    # the axial rows vanish at the condensed equilibrium: both are round-off of terms of
    # the size of the rows before the axial solve
    ax = rotor.beam.axial_dofs
    q_start = rotor.q0[None, :] + r @ rotor.basis.T
    terms = np.abs(assemble(rotor.beam, q_start, state.qd, None, pitch=state.pitch,
                            tangents=False).residual[:, ax]).max()
    assert max(np.abs(kept[:, ax]).max(), np.abs(formed[:, ax]).max()) < 1e-13 * terms
