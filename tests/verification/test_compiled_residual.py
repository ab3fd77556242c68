"""The modal force through the compiled kernels alone is the general path's, to round-off.

``rotor._compiled_residual`` evaluates g(psi, r, r') of a quasi-steady rotor from the state
alone, with the arrays of the rotor, the condition and the instants formed once; the
general path (``rotor.model._modal_residual``: ``expand``, ``aero_loads``,
``beam.assemble``) forms them at every call. Both are compared on deformed states with
rates at the time-FE Gauss instants, called twice (the second call reads the kept arrays
of the instants), for the model rotor at two advance ratios with its switches (tip loss,
a C81 table without apparent mass, a spanwise blend of airfoils) and for a blade with a
hinged, sprung and damped root and structural damping (the springs' and dampers' terms of
the residual). Where the path does not apply (concentrated masses, another section model,
the axial DOF in the modal basis, the kernels switched off) g is the general path's.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from test_aero_kernel import _c81  # the smooth C81 table of the loads' comparison

from rotorelastic.aero import QuasiSteady, naca0012
from rotorelastic.aero.airfoil import SpanwiseAirfoil
from rotorelastic.beam import kernels
from rotorelastic.beam.spanwise import ConcentratedMass, RootHinge, StructuralDamping
from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.rotor import (
    Controls,
    Flight,
    build_rotor,
    expand,
    modal_force,
    modal_root_loads,
    root_loads,
)
from rotorelastic.rotor.model import (
    _LOAD_SLOTS,
    AxialTreatment,
    TipLoss,
    _modal_residual,
    compiled_force,
)
from rotorelastic.study.advance import stability_rotor

pytest.importorskip("numba")

CASE = load_case_data({"preset": "model_rotor"})


@pytest.fixture(scope="module")
def rotor():
    return stability_rotor(CASE)


def _instants(nq_elements: int = 6, order: int = 6) -> np.ndarray:
    xg, _ = np.polynomial.legendre.leggauss(order)
    h = 2 * np.pi / nq_elements
    return (np.arange(nq_elements)[:, None] * h + h * (xg[None, :] + 1) / 2).ravel()


def _state(rotor, psi, seed=0):
    rng = np.random.default_rng(seed)
    n = rotor.n_modes
    r = 0.02 * rng.normal(size=(len(psi), n))
    rd = 0.05 * rng.normal(size=(len(psi), n))
    return r, rd


def _sprung(rotor):
    blade = dataclasses.replace(
        build_blade(CASE),
        damping=StructuralDamping(stiffness_proportional=2e-4),
        root=RootHinge(flap=True, lag=True, flap_spring=30.0, lag_spring=60.0, lag_damper=0.5))
    return build_rotor(blade, blades=rotor.blades, chord=rotor.chord,
                       lock_number=rotor.lock_number, n_modes=8)


def _variant(rotor, name):
    if name == "sprung, damped root":
        return _sprung(rotor)
    if name == "tip loss, mu 0.9":
        return dataclasses.replace(rotor, tip_loss=TipLoss.PRANDTL)
    if name == "C81, no apparent mass, quarter chord":
        return dataclasses.replace(rotor, aero=QuasiSteady(
            airfoil=_c81(), noncirculatory=False, three_quarter_chord=False))
    if name == "spanwise airfoils":
        shape = rotor.beam.weights.shape
        w = np.linspace(0.0, 1.0, int(np.prod(shape))).reshape(shape)
        return dataclasses.replace(rotor, aero=QuasiSteady(airfoil=SpanwiseAirfoil(
            (naca0012(), _c81()), np.stack([1 - w, w], axis=-1), np.array([0.25, 0.75]))))
    return rotor


CASES = {"model rotor, mu 0.35": 0.35, "tip loss, mu 0.9": 0.9,
         "C81, no apparent mass, quarter chord": 0.6, "spanwise airfoils": 0.7,
         "sprung, damped root": 0.35}


@pytest.mark.parametrize("case", list(CASES))
def test_compiled_modal_force_equals_the_general_path(rotor, case):
    r_ = _variant(rotor, case)
    mu, tilt = CASES[case], 0.05
    flight = Flight(mu, tilt, Drees().distribution(0.08 * r_.solidity, mu, tilt))
    controls = Controls(0.15, 0.05, -0.08)
    fast = compiled_force(r_, controls, flight, _LOAD_SLOTS)
    assert fast is not None
    if case == "sprung, damped root":
        assert r_.beam.root_springs is not None and r_.beam.damping_matrix is not None
    g = modal_force(r_, controls, flight)
    psi = _instants()
    for seed in (0, 1):  # the second call reads the kept arrays of the instants
        r, rd = _state(r_, psi, seed)
        general = _modal_residual(r_, controls, flight, psi, r, rd)[0]
        ours = g(psi, r, rd)
        np.testing.assert_allclose(ours, general, rtol=0,
                                   atol=1e-13 * np.abs(general).max())


@pytest.mark.parametrize("case", list(CASES))
def test_compiled_root_loads_equal_the_general_path(rotor, case):
    """The force summation from modal coordinates with accelerations
    (``rotor.modal_root_loads``) is ``root_loads`` of ``expand``'s state (the axial DOF's
    rates and accelerations by central differences along the local motion)."""
    r_ = _variant(rotor, case)
    mu, tilt = CASES[case], 0.05
    flight = Flight(mu, tilt, Drees().distribution(0.08 * r_.solidity, mu, tilt))
    controls = Controls(0.15, 0.05, -0.08)
    psi = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
    r, rd = _state(r_, psi, 2)
    rdd = 0.1 * np.random.default_rng(3).normal(size=r.shape)
    general = root_loads(r_, controls, flight, expand(r_, controls, psi, r, rd, rdd))
    ours = modal_root_loads(r_, controls, flight, psi, r, rd, rdd)
    for a, b in ((ours.force, general.force), (ours.moment, general.moment)):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-13 * np.abs(b).max())


def test_other_rotors_take_the_general_path(rotor, monkeypatch):
    """Concentrated masses, another section model or modal axial DOF: no compiled force;
    with the kernels switched off the compiled force declines the call."""
    controls, flight = Controls(0.15, 0.0, 0.0), Flight(0.3, 0.0, None)
    slots = _LOAD_SLOTS
    masses = dataclasses.replace(build_blade(CASE), point_masses=(
        ConcentratedMass(0.9 * build_blade(CASE).radius, 0.05),))
    others = [
        build_rotor(masses, blades=rotor.blades, chord=rotor.chord,
                    lock_number=rotor.lock_number, n_modes=8),
        dataclasses.replace(rotor, axial_treatment=AxialTreatment.MODAL),
        dataclasses.replace(rotor, aero=object()),
    ]
    for other in others:
        assert compiled_force(other, controls, flight, slots) is None
    fast = compiled_force(rotor, controls, flight, slots)
    monkeypatch.setitem(kernels._COMPILED, "residual_density_points", None)
    psi = _instants()
    assert fast(psi, *_state(rotor, psi)) is None
