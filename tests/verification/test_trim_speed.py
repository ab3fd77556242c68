"""The shortcuts of the trim's hot path give what the full evaluations give, to round-off.

* The axial rows of the residual from the u and u' components of the density alone
  (``beam.model.axial_residual``) are the axial rows of the full residual
  (``beam.assemble``), on the model rotor's blade and on one with concentrated masses,
  stiffness-proportional damping and a hinged, sprung root; the compiled kernel equals
  the generated NumPy function.
* The axial rows of the stiffness from the u and u' rows of the density's Jacobian
  (``beam.model.axial_stiffness``) are those of the full stiffness.
* The tangents projected element by element (``beam.assemble(..., projection=)``) are
  the projections of the full ones.
* The condensed axial equilibrium (``beam.model.axial_equilibrium``, a chord iteration
  that forms only the u and u' fields again) is the chord iteration on the full residual,
  and makes the axial rows vanish; its rates and accelerations along a motion
  (``beam.model.axial_motion``, one chord step from the equilibrium to each displaced
  state) are the differences of the equilibria solved at those states, on the NumPy path
  and in the compiled instant-by-instant loop, which also gives the NumPy path's fields.
* The fields formed element by element are the dense field map's.
* A trim warm-started from a neighbour's restart is the cold trim.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.linalg import lu_factor, lu_solve

from rotorelastic.beam import _generated, assemble, discretize, kernels
from rotorelastic.beam.model import (
    axial_equilibrium,
    axial_motion,
    axial_residual,
    axial_stiffness,
    axial_stiffness_rate,
    formed,
)
from rotorelastic.beam.spanwise import ConcentratedMass, RootHinge, StructuralDamping
from rotorelastic.config import build_blade, load_case_data

MODEL_ROTOR = build_blade(load_case_data({"preset": "model_rotor"}))
FITTED = dataclasses.replace(
    MODEL_ROTOR,
    point_masses=(ConcentratedMass(0.9 * MODEL_ROTOR.radius, 0.05, y=0.004, z=-0.002,
                                   inertia_flap=1e-6, inertia_lag=2e-6),
                  ConcentratedMass(MODEL_ROTOR.radius, 0.02)),
    damping=StructuralDamping(stiffness_proportional=2e-4),
    root=RootHinge(flap=True, lag=True, flap_spring=30.0, lag_spring=60.0, lag_damper=0.5),
)


def _states(model, nq, seed):
    rng = np.random.default_rng(seed)
    q, qd, qdd = (1e-2 * rng.normal(size=(nq, model.n_dof)) for _ in range(3))
    return q, qd, qdd, 0.1 * rng.normal(size=nq)


def _axial_tangent(model):
    k = formed(assemble(model, np.zeros(model.n_dof), rates=False).stiffness)
    ax = model.axial_dofs
    return lu_factor(k[np.ix_(ax, ax)])


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
@pytest.mark.parametrize("nq", [3, 40])  # the NumPy path, and the compiled kernel
def test_axial_rows_equal_those_of_the_full_residual(blade, nq):
    model = discretize(blade)
    if blade is FITTED:  # every term of the axial rows is there
        assert model.n_points == 2
        assert model.damping_matrix is not None and model.root_springs is not None
    q, qd, qdd, pitch = _states(model, nq, 1)
    ax = model.axial_dofs
    full = assemble(model, q, qd, qdd, pitch=pitch, tangents=False).residual[:, ax]
    ours = axial_residual(model, q, qd, qdd, pitch=pitch)
    np.testing.assert_allclose(ours, full, rtol=0, atol=1e-13 * np.abs(full).max())
    at_rest = assemble(model, q, rotor_speed=0.8 * blade.rotor_speed, rates=False).residual
    np.testing.assert_allclose(axial_residual(model, q, rotor_speed=0.8 * blade.rotor_speed),
                               at_rest[:, ax], rtol=0, atol=1e-13 * np.abs(at_rest).max())


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
@pytest.mark.parametrize("nq", [3, 40])
def test_axial_stiffness_rows_equal_those_of_the_full_stiffness(blade, nq):
    model = discretize(blade)
    q, qd, qdd, pitch = _states(model, nq, 4)
    full = formed(assemble(model, q, qd, qdd, pitch=pitch, rates=False).stiffness)
    full = full[:, model.axial_dofs, :]
    ours = axial_stiffness(model, q, qd, qdd, pitch=pitch)
    np.testing.assert_allclose(ours, full, rtol=0, atol=1e-13 * np.abs(full).max())


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_axial_stiffness_rate_is_the_difference_of_the_rows(blade):
    """``axial_stiffness_rate`` (the two displaced states in one batch, the density's rows
    differenced before they are mapped) is the central difference of the axial rows of
    the stiffness along the motion, on [B, E_axial], to the round-off of the rows over the
    step (1e-16 |K| / 1e-6)."""
    model = discretize(blade)
    q, qd, _, pitch = _states(model, 12, 5)
    rate = 0.1 * np.random.default_rng(6).normal(size=12)
    basis = np.random.default_rng(7).normal(size=(model.n_dof, 5))
    h = 1e-6
    ahead, behind = (axial_stiffness(model, q + s * h * qd, qd, np.zeros_like(q),
                                     pitch=pitch + s * h * rate) for s in (1.0, -1.0))
    d = (ahead - behind) / (2 * h)
    expected = np.concatenate([d @ basis, d[:, :, model.axial_dofs]], axis=-1)
    ours = axial_stiffness_rate(model, q, qd, pitch=pitch, pitch_rate=rate, basis=basis,
                                step=h)
    np.testing.assert_allclose(ours, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def test_compiled_axial_kernels_equal_numpy():
    rng = np.random.default_rng(2)
    args = [rng.normal(size=(1300, n)) for n in (14, 14, 14, 21, 6, 5)]
    assert kernels.compiled("axial_residual_density_points", 1300) is not None
    assert kernels.compiled("axial_density_points", 1300) is not None
    a = kernels.axial_residual_density(*args)
    b = _generated.axial_residual_density(*args)
    e, j_f, *_ = _generated.density(*args)
    np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-13 * np.abs(b).max())
    np.testing.assert_allclose(b, e[..., :2], rtol=1e-13, atol=1e-13 * np.abs(b).max())
    for ours, numpy_path, full in zip(kernels.axial_density(*args),
                                      _generated.axial_density(*args),
                                      (e[..., :2], j_f[..., :2, :]), strict=True):
        np.testing.assert_allclose(ours, numpy_path, rtol=1e-13,
                                   atol=1e-13 * np.abs(full).max())
        np.testing.assert_allclose(numpy_path, full, rtol=1e-13,
                                   atol=1e-13 * np.abs(full).max())


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_axial_equilibrium_is_the_chord_iteration_on_the_full_residual(blade):
    model = discretize(blade)
    q, qd, _, pitch = _states(model, 36, 3)
    factor = _axial_tangent(model)
    ax = model.axial_dofs
    ref = q.copy()
    for _ in range(25):
        res = assemble(model, ref, qd, np.zeros_like(ref), pitch=pitch, tangents=False).residual
        du = lu_solve(factor, -res[:, ax].T).T
        ref[:, ax] += du
        if np.abs(du).max() <= 1e-12 * max(1.0, np.abs(q[:, ax]).max()):
            break
    ours = axial_equilibrium(model, q, qd, factor=factor, pitch=pitch)
    np.testing.assert_array_equal(np.delete(ours, ax, axis=1), np.delete(q, ax, axis=1))
    np.testing.assert_allclose(ours[:, ax], ref[:, ax], rtol=0,
                               atol=1e-13 * np.abs(ref[:, ax]).max())
    full = assemble(model, ours, qd, np.zeros_like(ours), pitch=pitch, tangents=False).residual
    scale = np.abs(assemble(model, q, qd, np.zeros_like(q), pitch=pitch,
                            tangents=False).residual[:, ax]).max()
    assert np.abs(full[:, ax]).max() <= 1e-12 * scale


@pytest.mark.parametrize("path", ["numpy", "compiled"])
@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_axial_motion_is_the_difference_of_solved_equilibria(blade, path, monkeypatch):
    if path == "numpy":
        monkeypatch.setitem(kernels._COMPILED, "axial_motion_points", None)
    else:
        assert kernels.compiled("axial_motion_points", 10**6) is not None
    model = discretize(blade)
    q, qd, qdd, pitch = _states(model, 36, 5)
    rng = np.random.default_rng(6)
    dp, ddp = 0.1 * rng.normal(size=36), 0.1 * rng.normal(size=36)
    factor = _axial_tangent(model)
    ax = model.axial_dofs

    def solved(x, theta):
        return axial_equilibrium(model, x, qd, factor=factor, pitch=theta)

    base = solved(q, pitch)
    eps = 1e-6
    ahead = solved(base + eps * qd, pitch + eps * dp)
    q1, qd1, none = axial_motion(model, q, qd, factor=factor, pitch=pitch, pitch_rate=dp)
    assert none is None
    if path == "numpy":  # the same iteration
        np.testing.assert_array_equal(q1, base)
    else:  # the same iteration, sums in another order
        np.testing.assert_allclose(q1, base, rtol=0, atol=1e-14 * np.abs(base).max())
    rate = qd[:, ax] + (ahead[:, ax] - (base + eps * qd)[:, ax]) / eps
    # both sides difference round-off over eps (1e-16 |u| / 1e-6 ~ 1e-10 |u|)
    np.testing.assert_allclose(qd1[:, ax], rate, rtol=0, atol=1e-8 * np.abs(rate).max())
    np.testing.assert_array_equal(np.delete(qd1, ax, axis=1), np.delete(qd, ax, axis=1))
    h = 1e-3
    sides = [solved(base + s * h * qd + 0.5 * h * h * qdd, pitch + s * h * dp + 0.5 * h * h * ddp)
             for s in (1.0, -1.0)]
    _, qd2, qdd2 = axial_motion(model, q, qd, qdd, factor=factor, pitch=pitch, pitch_rate=dp,
                                pitch_acceleration=ddp, step=h)
    rate = (sides[0][:, ax] - sides[1][:, ax]) / (2 * h)
    acc = (sides[0][:, ax] - 2 * base[:, ax] + sides[1][:, ax]) / h**2
    # round-off over h and over h^2 (1e-16 |u| / 1e-6 for the accelerations)
    np.testing.assert_allclose(qd2[:, ax], rate, rtol=0, atol=1e-11 * np.abs(rate).max())
    np.testing.assert_allclose(qdd2[:, ax], acc, rtol=0, atol=1e-8 * np.abs(acc).max())


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_compiled_axial_motion_equals_numpy(blade, monkeypatch):
    """The compiled loop (``axial_motion_points``) and the NumPy chord iteration: the same
    equilibrium, rates, accelerations and point fields, to the round-off of their sums
    (over the difference steps for the rates and accelerations)."""
    model = discretize(blade)
    q, qd, qdd, pitch = _states(model, 40, 7)
    rng = np.random.default_rng(8)
    dp, ddp = 0.1 * rng.normal(size=40), 0.1 * rng.normal(size=40)
    factor = _axial_tangent(model)
    assert kernels.compiled("axial_motion_points", 10**6) is not None

    def both():
        return (axial_motion(model, q, qd, factor=factor, pitch=pitch, pitch_rate=dp,
                             with_inputs=True),
                axial_motion(model, q, qd, qdd, factor=factor, pitch=pitch, pitch_rate=dp,
                             pitch_acceleration=ddp, step=1e-3))

    (q1, qd1, _, inputs1), (q2, qd2, qdd2) = both()
    monkeypatch.setitem(kernels._COMPILED, "axial_motion_points", None)
    (q1n, qd1n, _, inputs1n), (q2n, qd2n, qdd2n) = both()

    def same(a, b, rel):
        np.testing.assert_allclose(a, b, rtol=0, atol=rel * np.abs(b).max())

    same(q1, q1n, 1e-14)
    same(q2, q2n, 1e-14)
    # the rates and accelerations difference the round-off of the rows over the step, as
    # in the test above (1e-16 |u| / 1e-6: measured 1.4e-9 of the largest forward rate)
    same(qd1, qd1n, 1e-8)
    same(qd2, qd2n, 1e-11)
    same(qdd2, qdd2n, 1e-8)
    same(inputs1.f, inputs1n.f, 1e-14)
    same(inputs1.fd, inputs1n.fd, 1e-8)


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_projected_tangents_are_the_projection_of_the_full_ones(blade):
    """``assemble(..., projection=B)`` (element by element, the tangents' condensation)
    gives B^T K B and B^T C B of the full matrices, root springs and damping included."""
    model = discretize(blade)
    q, qd, _, pitch = _states(model, 5, 9)
    b = np.random.default_rng(10).normal(size=(model.n_dof, 7))
    zero = np.zeros_like(q)
    full = assemble(model, q, qd, zero, pitch=pitch, mass_matrix=False)
    reduced = assemble(model, q, qd, zero, pitch=pitch, mass_matrix=False, projection=b)
    for ours, matrix in ((reduced.stiffness, full.stiffness), (reduced.damping, full.damping)):
        want = b.T @ formed(matrix) @ b
        np.testing.assert_allclose(ours, want, rtol=0, atol=1e-12 * np.abs(want).max())


@pytest.mark.parametrize("blade", [MODEL_ROTOR, FITTED], ids=["model_rotor", "fitted"])
def test_fields_element_by_element_are_the_dense_map(blade):
    """``BladeModel.fields`` of a batch (each element's DOF times its shape functions) is
    the dense field map's product, bit for bit on these batches (the same nonzero terms);
    one state takes the dense product itself."""
    model = discretize(blade)
    rng = np.random.default_rng(11)
    for shape in ((36,), (3, 12), (1,)):
        q = 1e-2 * rng.normal(size=(*shape, model.n_dof))
        dense = (q.reshape(-1, model.n_dof) @ model._field_map).reshape(model.fields(q).shape)
        np.testing.assert_allclose(model.fields(q), dense, rtol=0,
                                   atol=1e-15 * np.abs(dense).max())


def test_warm_started_trim_is_the_cold_trim():
    """A trim started from a neighbour's restart (``newton_trim(..., warm_start=)``) converges to
    the cold trim's variables to the trim tolerance, with fewer blade responses; a restart
    of another time mesh is not used."""
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.models import FlightCondition
    from rotorelastic.response.timefe import TimeMesh
    from rotorelastic.study.advance import stability_rotor
    from rotorelastic.trim import PropulsiveTrim, trim
    from rotorelastic.trim.solver import PropulsiveTarget, TrimSettings, newton_trim

    case = load_case_data({"preset": "model_rotor"})
    rotor, vehicle = stability_rotor(case), build_vehicle(case)
    first = trim(rotor, FlightCondition(0.2, 0.08), PropulsiveTrim(vehicle))
    assert first.restart is not None
    cold = trim(rotor, FlightCondition(0.2, 0.082), PropulsiveTrim(vehicle))
    warm = newton_trim(rotor, 0.2, PropulsiveTarget(vehicle, 0.082), warm_start=first)
    assert warm.converged and warm.response_evaluations < cold.response_evaluations
    np.testing.assert_allclose(warm.variable_history[-1], cold.variable_history[-1], rtol=0,
                               atol=1e-7)
    other = TrimSettings(mesh=TimeMesh(elements=8))
    ignored = newton_trim(rotor, 0.2, PropulsiveTarget(vehicle, 0.082), other,
                          warm_start=first)
    assert ignored.converged
