"""The fast paths of the fan plot equal the dense ones, to round-off.

The batched eigenproblem of ``modes.vibration`` runs block Lanczos on the band Cholesky
factor of K (``_eigen_lanczos``); each pencil is compared with the dense inverse-form
solve of a single pencil (``_eigen_single``: dense Cholesky, triangular solves, LAPACK
syevr on the wanted index range) on blades of different structure: a uniform
beam with stiff axial and torsion modes (the peer benchmark's), a coupled composite
blade with precone, pitch, pretwist and shear DOF, the same without shear DOF, a
symmetric section at rest (exactly repeated flap and lag eigenvalues), and a pencil
with an indefinite K (a speed beyond an instability: left to the dense reduction on M).
The batched steady Newton factors its tangents as one band matrix
(``steady.tangent_solver``), compared with NumPy's dense solve. Newton's own tangents,
which the fan plot takes where Newton stops at their point (``steady.newton_system``),
equal a fresh assembly at the solution; the band of the assembled matrices lies inside
the structural bound the band solvers start from; the mass matrix integrated once for a
batch of equal point Jacobians equals the one integrated state by state.
"""

from __future__ import annotations

import numpy as np
import pytest
from margins import within

from rotorelastic.beam import Blade, assemble, discretize
from rotorelastic.modes import fan_plot, rotating_modes
from rotorelastic.modes import vibration as vib
from rotorelastic.modes.steady import (
    bandwidths,
    newton,
    newton_system,
    structural_bandwidth,
    tangent_solver,
)
from rotorelastic.section.properties import SectionMass, SectionProperties, ShearModel


def _uniform(n_elements=16, rotor_speed=6.0):
    """The peer benchmark's beam: EI_lag / EI_flap = 10, EA / EI_flap = 1e5 (m^-2)."""
    section = SectionProperties.from_engineering(
        axial=1e10, torsion=1e5, flap=1e5, lag=1e6,
        mass=SectionMass(10.0, inertia_flap=1e-6, inertia_lag=1e-6))
    return Blade(radius=10.0, rotor_speed=rotor_speed, sections=section,
                 n_elements=n_elements)


def _coupled(shear=ShearModel.KIM):
    section = SectionProperties.from_engineering(
        axial=4.0e8, torsion=2.0e4, flap=3.0e4, lag=2.5e5,
        shear_chordwise=4.0e7, shear_flapwise=1.5e7,
        couplings={("extension", "torsion"): 5.0e5}, shear_model=shear,
        mass=SectionMass(6.0, centre=(0.01, 0.0), inertia_flap=2e-4, inertia_lag=4e-3))
    return Blade(radius=4.9, rotor_speed=44.4, sections=section, hub_length=0.25,
                 precone=0.044, root_pitch=0.1, pretwist=-0.14, n_elements=10)


def _symmetric():
    """EI_flap = EI_lag, equal inertias, no pitch: flap n and lag n coincide at rest."""
    section = SectionProperties.from_engineering(
        axial=1e8, torsion=1e4, flap=1e4, lag=1e4,
        mass=SectionMass(5.0, inertia_flap=1e-3, inertia_lag=1e-3))
    return Blade(radius=5.0, rotor_speed=30.0, sections=section, n_elements=12)


BLADES = {"uniform": _uniform, "coupled": _coupled,
          "coupled-no-shear": lambda: _coupled(ShearModel.NONE), "symmetric": _symmetric}


def _pencils(blade, ratios):
    model = discretize(blade)
    speeds = np.asarray(ratios) * model.scales.rotor_speed
    system = vib._tangents(model, newton(model, speeds)[0], speeds, True)
    k = (system.stiffness + np.swapaxes(system.stiffness, -1, -2)) / 2
    m = (system.mass + np.swapaxes(system.mass, -1, -2)) / 2
    return k, m


def _assert_same_modes(lam, shapes, k, m, n_modes):
    for i in range(len(k)):
        ref_lam, ref_shapes = vib._eigen_single(k[i], m[i], n_modes)
        # the dense solve's own round-off: a backward error of a few epsilon times |C|,
        # C = L^-1 M L^-T of norm 1 / lambda_1, so relative to lambda_j it grows by
        # lambda_j / lambda_1; the shapes lose the relative gap on top
        np.testing.assert_allclose(lam[i], ref_lam, rtol=1e-10)
        # shapes compared as the eigenspaces they span: X X^T over each cluster of equal
        # eigenvalues (any rotation of a repeated pair's shapes is as good as another)
        edges = np.nonzero(~np.isclose(ref_lam[:-1], ref_lam[1:], rtol=1e-8))[0] + 1
        for block in np.split(np.arange(len(ref_lam)), edges):
            got, want = shapes[i][:, block], ref_shapes[:, block]
            np.testing.assert_allclose(got @ got.T, want @ want.T,
                                       atol=1e-9 * np.max(np.abs(want)) ** 2)


@pytest.mark.parametrize("name", list(BLADES))
def test_lanczos_equals_the_dense_inverse_form(name):
    k, m = _pencils(BLADES[name](), np.linspace(0.0, 1.2, 7))
    lam, shapes, done = vib._eigen_lanczos(k, m, 8)
    assert done.all()
    _assert_same_modes(lam, shapes, k, m, 8)
    gm = np.swapaxes(shapes, -1, -2) @ m @ shapes
    np.testing.assert_allclose(gm, np.broadcast_to(np.eye(8), gm.shape), atol=1e-10)


def test_repeated_eigenvalues_at_rest_are_both_found():
    k, m = _pencils(_symmetric(), [0.0])
    lam, _, done = vib._eigen_lanczos(k, m, 8)
    assert done.all()
    ref = vib._eigen_single(k[0], m[0], 8)[0]
    pairs = np.isclose(ref[:-1], ref[1:], rtol=1e-9)
    assert pairs.sum() >= 2  # flap 1 = lag 1 and flap 2 = lag 2 in the first 8
    np.testing.assert_allclose(lam[0], ref, rtol=1e-10)


def test_an_indefinite_stiffness_is_left_to_the_reduction_on_mass():
    k, m = _pencils(_coupled(), [0.5, 1.0, 1.1])
    lam1 = vib._eigen_single(k[1], m[1], 8)[0][0]
    k = k.copy()
    k[1] = k[1] - 1.5 * lam1 * m[1]  # one negative eigenvalue, -0.5 lambda_1
    done = vib._eigen_lanczos(k, m, 8)[2]
    np.testing.assert_array_equal(done, [True, False, True])
    lam, shapes = vib._eigen(k, m, 8)
    assert lam[1, 0] == pytest.approx(-0.5 * lam1, rel=1e-9)
    _assert_same_modes(lam, shapes, k, m, 8)


@pytest.mark.parametrize("name", ["uniform", "coupled"])
def test_fan_plot_equals_rotating_modes_at_each_speed(name):
    blade = BLADES[name]()
    speeds = np.linspace(0.0, 1.2, 5) * blade.rotor_speed
    fan = fan_plot(blade, speeds, n_modes=8)
    for i, speed in enumerate(speeds):
        modes = rotating_modes(blade, rotor_speed=speed, n_modes=8)
        np.testing.assert_allclose(fan.frequency[i], modes.frequency, rtol=1e-10)
        np.testing.assert_allclose(fan.fractions[i], modes.fractions, atol=1e-8)


def _backward_error(k, x, b):
    """Normwise backward error ||K x - b|| / (||K|| ||x|| + ||b||), infinity norms, per row."""
    r = np.abs(np.einsum("...ij,...j->...i", k, x) - b).max(axis=-1)
    return r / (np.abs(k).sum(axis=-1).max(axis=-1) * np.abs(x).max(axis=-1)
                + np.abs(b).max(axis=-1))


def test_batched_band_solve_equals_the_dense_solve():
    """The band LU solves the tangents as stably as LAPACK's dense solve, and the two agree.

    The tangents have a condition number of ~1e9 (EA against the bending stiffness), so
    entries of two stable solutions may differ by far more than 1e-10 of themselves: an
    elementwise rtol of 1e-10 failed on one BLAS thread (3.3e-10 on an entry of 4.7, with
    the largest entry 1e3). What round-off bounds is the backward error, measured at most
    3e-19 for both solvers on one and two threads (bound: machine epsilon, 2.2e-16), and
    the normwise difference, measured at most 2.7e-12 of the largest entry (bound 1e-10)."""
    model = discretize(_coupled())
    speeds = np.linspace(0.2, 1.2, 6) * model.scales.rotor_speed
    tangent = assemble(model, newton(model, speeds)[0], rotor_speed=speeds,
                       rates=False).stiffness
    b = np.random.default_rng(1).normal(size=(len(speeds), model.n_dof))
    got = tangent_solver(tangent)(b)
    want = np.linalg.solve(tangent, b[..., None])[..., 0]
    single = tangent_solver(tangent[2])(b[2])
    eps = np.finfo(float).eps
    within(_backward_error(tangent, got, b), eps, "band solve, backward error")
    within(_backward_error(tangent, want, b), eps, "dense solve, backward error")
    within(_backward_error(tangent[2], single, b[2]), eps, "single band solve, backward error")
    scale = np.abs(want).max()
    within(np.abs(got - want).max(), 1e-10 * scale, "band against dense, normwise")
    within(np.abs(single - want[2]).max(), 1e-10 * scale, "single against dense, normwise")


@pytest.mark.parametrize("name", list(BLADES))
def test_newton_tangents_are_those_at_the_solution(name):
    model = discretize(BLADES[name]())
    speeds = np.linspace(0.0, 1.2, 7) * model.scales.rotor_speed
    q, _, norm, system = newton_system(model, speeds, mass=True)
    q_plain, _, norm_plain = newton(model, speeds)
    np.testing.assert_array_equal(q, q_plain)
    np.testing.assert_array_equal(norm, norm_plain)
    # the untwisted blades without offsets: the axial predictor solves them, and Newton
    # stops at its first tangent; the coupled ones end on a step (no system)
    assert (system is not None) == (name in ("uniform", "symmetric"))
    if system is None:
        return
    fresh = assemble(model, q, rotor_speed=speeds, damping=False)
    for got, want in ((system.stiffness, fresh.stiffness), (system.mass, fresh.mass)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-13 * np.abs(want).max())


def test_newton_ends_at_its_first_tangent_far_above_the_nominal_speed():
    """A case file's nominal speed need not be near the fan plot's speeds: the family
    benchmark's soft uniform blade is built at 1 rad/s and swept to 60 rpm. The axial
    predictor still solves the untwisted blade to round-off there, so Newton stops at
    its first tangent and hands it, with the mass, to the modes."""
    model = discretize(_uniform(13, rotor_speed=1.0))
    speeds = np.linspace(0.0, 2 * np.pi, 33)
    _, iterations, _, system = newton_system(model, speeds, mass=True)
    assert iterations == 1
    assert system is not None


@pytest.mark.parametrize("name", list(BLADES))
def test_structural_bandwidth_bounds_the_assembled_matrices(name):
    model = discretize(BLADES[name]())
    speeds = np.linspace(0.0, 1.2, 4) * model.scales.rotor_speed
    system = assemble(model, newton(model, speeds)[0], rotor_speed=speeds)
    bound = structural_bandwidth(model)
    for matrix in (system.stiffness, system.damping, system.mass):
        exact = bandwidths(matrix)
        assert max(exact) <= bound
        assert bandwidths(matrix, bound) == exact


def test_equal_point_jacobians_are_integrated_once():
    model = discretize(_uniform(8))
    speeds = np.linspace(0.0, 1.2, 5) * model.scales.rotor_speed
    q = newton(model, speeds)[0]  # axial stretch only: the mass density is the same
    mass = assemble(model, q, rotor_speed=speeds, damping=False).mass
    for i, speed in enumerate(speeds):
        single = assemble(model, q[i], rotor_speed=speed, damping=False).mass
        np.testing.assert_allclose(mass[i], single, rtol=0, atol=1e-15 * np.abs(single).max())
    assert mass.flags.writeable
