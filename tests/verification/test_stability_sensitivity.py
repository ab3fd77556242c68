"""Eigenvalue sensitivities of a stability point against central differences of the
recomputed eigenvalues (``stability.sensitivity``).

The model rotor (the seed's Table 1, baseline layup, kim shear), propulsively trimmed at
C_W/sigma = 0.08, mu = 0.35, 8 modes, 72 azimuths. For each kind of parameter the
eigenvector-based derivative (dA by central differences of the linearization with a
relative step of 1e-3, 0.1 for c_d0 and a0, or one-sided for parameters in which A is
affine), propagated exactly through the Magnus product, is compared with a
Richardson-extrapolated central difference of the eigenvalues recomputed from scratch
(``linearize`` + ``floquet_stability`` of the perturbed rotor about the same
equilibrium, at 1e-3 and 5e-4 of the parameter's scale). The extrapolation removes
the h^2 curvature of the eigenvalues themselves (flap 1 sits on a real multiplier pair at
this mu; its plain central difference at 1e-3 is off by 2e-3), so what is left is the
first-order eigenvalue formula and the difference of A.

Tolerance: 1e-4 of each derivative plus an absolute 1e-7 /rev on the normalized
sensitivity (scale * d/dp). The absolute part is the noise floor of the linearization:
its condensed axial DOF are solved by a chord iteration to 1e-12 and their rates
differenced with a step of 1e-6, which leaves ~1e-10 /rev of irregular scatter in the
recomputed damping; over steps of 5e-4 that is ~1e-7 /rev (measured: the normalized
damping derivative with respect to EA, K[0,0], scatters by 5e-8 between steps).
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.modes import ModeKind
from rotorelastic.section import ShearModel
from rotorelastic.stability.analysis import (
    StabilityMethod,
    constant_coefficient_stability,
    floquet_stability,
)
from rotorelastic.stability.linearize import linearize
from rotorelastic.stability.sensitivity import (
    AFFINE_STEP,
    Held,
    LiftSlope,
    LockNumber,
    ModalDamping,
    Precone,
    Pretwist,
    ProfileDrag,
    ShearCorrection,
    StiffnessEntry,
    _eigen_derivatives,
    _matrices,
    _nearest,
    point_sensitivity,
    retrimmed_sensitivity,
    stability_sensitivity,
    standard_parameters,
    system_derivative,
)
from rotorelastic.stability.trimmed import trimmed_stability
from rotorelastic.study.analyses import stability_rotor
from rotorelastic.threads import blas_threads, one_blas_thread

RELATIVE = 1e-4
FLOOR = 1e-7  # /rev on scale * d/dp: the linearization's noise floor (module docstring)
MU, CT_SIGMA = 0.35, 0.08


@pytest.fixture(autouse=True)
def _one_blas_thread():
    with blas_threads(1):
        yield


@pytest.fixture(scope="module")
def point():
    case = load_case_data({"preset": "model_rotor"})
    rotor = stability_rotor(case, ShearModel(case.shear))
    vehicle = build_vehicle(case)
    pt = one_blas_thread(trimmed_stability)(rotor, vehicle, CT_SIGMA, MU)
    return rotor, vehicle, pt


def _recomputed(rotor, pt, parameter, delta, method):
    eq, res = pt.equilibrium, pt.result
    system = linearize(parameter.perturbed(rotor, delta), eq.controls, eq.flight, eq.response,
                       samples=pt.system.n_samples)
    if method is StabilityMethod.CONSTANT:
        other = constant_coefficient_stability(system)
        ref = constant_coefficient_stability(pt.system)
        idx = [int(np.argmin(np.abs(other.exponents - e))) for e in ref.exponents]
        return other.exponents[idx]
    return _nearest(floquet_stability(system, reference=res).exponents, res.exponents)


def _richardson(rotor, pt, parameter, method):
    def central(h):
        return (_recomputed(rotor, pt, parameter, h, method)
                - _recomputed(rotor, pt, parameter, -h, method)) / (2 * h)

    h = 1e-3 * parameter.scale(rotor)
    return (4 * central(h / 2) - central(h)) / 3


def _check(rotor, pt, sens, parameter, method):
    d_eta = _richardson(rotor, pt, parameter, method)
    scale = parameter.scale(rotor)
    for got, want in ((sens.d_damping[0], -d_eta.real), (sens.d_frequency[0], d_eta.imag)):
        err = np.abs(got - want) * scale
        allowed = RELATIVE * np.abs(want) * scale + FLOOR
        assert np.all(err <= allowed), (
            f"{parameter.name}: normalized error {err} > {allowed} (modes {sens.labels})")


KINDS = [  # one of each kind
    StiffnessEntry(3, 5),  # twist-lag coupling (zero in the baseline layup)
    ShearCorrection(0),
    LockNumber(),
    Precone(),
    Pretwist(),
    ProfileDrag(),
    LiftSlope(),
    ModalDamping(ModeKind.LAG),
]
MORE = [
    StiffnessEntry(0, 0),  # extension EA: within the floor only (see the xfail below)
    StiffnessEntry(4, 4),  # flap bending EI
    StiffnessEntry(5, 5),  # lag bending EI
    StiffnessEntry(3, 3),  # torsion GJ
    StiffnessEntry(0, 3),  # extension-twist coupling
    StiffnessEntry(1, 3),  # chordwise shear-twist coupling
    StiffnessEntry(4, 5),  # flap-lag coupling
    ShearCorrection(1),
    ModalDamping(ModeKind.FLAP),
    ModalDamping(ModeKind.TORSION),
]


@pytest.mark.parametrize(
    "parameter",
    KINDS + [pytest.param(p, marks=pytest.mark.slow) for p in MORE],
    ids=lambda p: p.name,
)
def test_floquet_sensitivity_matches_recomputed_eigenvalues(point, parameter):
    rotor, _, pt = point
    sens = point_sensitivity(rotor, pt, [parameter])
    assert np.all(sens.separation > 1e-2)  # well separated at this point
    _check(rotor, pt, sens, parameter, StabilityMethod.FLOQUET)


@pytest.mark.slow
@pytest.mark.xfail(strict=False, reason=(
    "below the noise floor: EA's normalized damping derivatives are 1e-5 to 1e-3 /rev, so "
    "1e-4 relative asks 1e-9 to 1e-7, while both the eigenvector derivative and the "
    "Richardson reference scatter by ~1e-8 between roundings of the same model (lag 1 "
    "derivative -7.9133e-5 with the NumPy quasi-steady loads, -7.9146e-5 with the compiled "
    "ones; reference -7.9153e-5 and -7.9133e-5); errors measured 4e-10 to 1.7e-7 against "
    "bounds 2e-9 to 1e-7, two or three of eight modes over"))
def test_extension_stiffness_sensitivity_relative_only(point):
    """EA to 1e-4 relative without the noise floor (it is met with the floor above).

    It missed (a scatter of 5e-4 of the lag 1 derivative between difference steps) while
    the condensed axial rates were the difference of two converged axial solves (chord
    tolerance 1e-12 over a step of 1e-6); with the axial motion taken in one exact chord
    step (the axial rows are linear in the axial DOF, ``beam.model.axial_motion``) it
    held for one rounding of the model; other roundings (the compiled quasi-steady loads,
    the residual integrated in one product) scatter by about as much as the bound."""
    rotor, _, pt = point
    parameter = StiffnessEntry(0, 0)
    sens = point_sensitivity(rotor, pt, [parameter])
    d_eta = _richardson(rotor, pt, parameter, StabilityMethod.FLOQUET)
    scale = parameter.scale(rotor)
    err = np.abs(sens.d_damping[0] + d_eta.real) * scale
    assert np.all(err <= RELATIVE * np.abs(d_eta.real) * scale + 1e-9)


@pytest.mark.parametrize("parameter", [
    LockNumber(),
    pytest.param(StiffnessEntry(3, 5), marks=pytest.mark.slow),
    pytest.param(Precone(), marks=pytest.mark.slow),
], ids=lambda p: p.name)
def test_constant_coefficient_sensitivity(point, parameter):
    rotor, _, pt = point
    result = constant_coefficient_stability(pt.system)
    sens = stability_sensitivity(rotor, pt.equilibrium, pt.system, result, [parameter])
    assert sens.method is StabilityMethod.CONSTANT
    _check(rotor, pt, sens, parameter, StabilityMethod.CONSTANT)


def test_matrices_are_the_linearization(point):
    """The perturbed linearizations are ``linearize``'s (same aerodynamic step)."""
    rotor, _, pt = point
    eq = pt.equilibrium
    ns = pt.system.n_samples
    np.testing.assert_array_equal(_matrices(rotor, eq, ns, 1e-7), pt.system.matrices)


@pytest.mark.parametrize("parameter", [
    LockNumber(), StiffnessEntry(3, 5),
    pytest.param(StiffnessEntry(2, 4), marks=pytest.mark.slow),
    pytest.param(ModalDamping(ModeKind.FLAP), marks=pytest.mark.slow),
], ids=lambda p: p.name)
def test_affine_parameters_are_affine(point, parameter):
    """The one-sided difference (the parameter doubled) of a parameter declared affine
    equals the central difference at 0.5: A is affine in it at the frozen equilibrium (a
    quadratic term would differ by ~0.1 of it; the round-off of A, ~1e-9 of its
    aerodynamic part, is ~1e-8 of dA at these steps)."""
    rotor, _, pt = point
    assert parameter.affine
    ns = pt.system.n_samples
    one_sided = system_derivative(rotor, pt.equilibrium, parameter, ns)
    h = 0.5 * parameter.scale(rotor)
    central = (_matrices(parameter.perturbed(rotor, h), pt.equilibrium, ns, 1e-7)
               - _matrices(parameter.perturbed(rotor, -h), pt.equilibrium, ns, 1e-7)) / (2 * h)
    big = np.abs(central).max()
    assert AFFINE_STEP == 1.0
    np.testing.assert_allclose(one_sided, central, atol=1e-7 * big)


def test_stiffness_entry_is_symmetric_and_named(point):
    rotor, _, _ = point
    p = StiffnessEntry(5, 3)
    assert (p.i, p.j) == (3, 5) and p.name == "K[3,5]" and p.units == "N m2"
    assert StiffnessEntry(0, 3).units == "N m" and StiffnessEntry(1, 2).units == "N"
    changed = p.perturbed(rotor, 2.0)
    assert changed.beam.stiffness.shape == rotor.beam.stiffness.shape
    diff = changed.beam.stiffness - rotor.beam.stiffness
    assert np.count_nonzero(np.abs(diff).max(axis=0)) == 1  # one upper-triangle entry
    assert rotor.beam.stiffness is not changed.beam.stiffness  # the input is untouched


def test_standard_parameters_cover_the_kinds(point):
    rotor, _, _ = point
    names = [p.name for p in standard_parameters(rotor)]
    assert len(names) == len(set(names)) == 31
    for name in ("K[0,0]", "K[3,5]", "K[5,5]", "k_h", "k_v", "lock_number", "precone",
                 "pretwist", "c_d0", "lift_slope", "damping_lag"):
        assert name in names


def test_repeated_eigenvalues_give_nan():
    """A derivative of a repeated eigenvalue depends on the direction: NaN, flagged."""
    m = np.diag([1.0, 1.0, 3.0])
    dm = np.array([np.diag([1.0, 2.0, 5.0])])
    _, d_lam, sep, _ = _eigen_derivatives(m, dm, np.array([1.0, 3.0]), 1e-6)
    assert np.isnan(d_lam[0, 0]) and sep[0] == 0.0
    assert d_lam[0, 1] == pytest.approx(5.0) and sep[1] == pytest.approx(2 / 3)


def test_dataset_has_units_and_long_names(point):
    rotor, _, pt = point
    sens = point_sensitivity(rotor, pt, [LockNumber(), StiffnessEntry(3, 5)])
    ds = sens.to_xarray()
    assert list(ds["parameter"].values) == ["lock_number", "K[3,5]"]
    assert list(ds["mode"].values) == list(pt.result.labels)
    for name, var in ds.data_vars.items():
        assert var.attrs.get("units") and var.attrs.get("long_name"), name
    assert ds.attrs["held"] == Held.EQUILIBRIUM.value
    lag = sens.mode("lag 1")
    assert ds["normalized_damping"].sel(parameter="lock_number", mode="lag 1") == \
        pytest.approx(sens.d_damping[0, lag] * rotor.lock_number)


@pytest.mark.slow
def test_retrimmed_sensitivity_converges_with_step(point):
    """Total derivative with the trim re-solved: differences at two steps agree (the trim
    converges to far below the change), and it differs from the frozen one (the
    equilibrium moves with the Lock number)."""
    rotor, vehicle, pt = point
    p = [LockNumber()]
    a = retrimmed_sensitivity(rotor, vehicle, CT_SIGMA, MU, pt, p, relative_step=2e-3)
    b = retrimmed_sensitivity(rotor, vehicle, CT_SIGMA, MU, pt, p, relative_step=1e-3)
    lag = pt.result.index("lag 1")
    assert a.held is Held.TRIM
    assert a.d_damping[0, lag] == pytest.approx(b.d_damping[0, lag], rel=1e-3)
    frozen = point_sensitivity(rotor, pt, p)
    assert abs(frozen.d_damping[0, lag] - b.d_damping[0, lag]) > 1e-3 * abs(b.d_damping[0, lag])


def test_result_of_another_integrator_is_refused(point):
    """The derivative is that of the Magnus monodromy: an RK4 result does not match it."""
    from rotorelastic.errors import InputError
    from rotorelastic.stability.analysis import Integrator

    rotor, _, pt = point
    rk4 = floquet_stability(pt.system, integrator=Integrator.RK4)
    with pytest.raises(InputError, match="Magnus"):
        stability_sensitivity(rotor, pt.equilibrium, pt.system, rk4, [LockNumber()])


def test_unknown_mode_names_the_modes(point):
    from rotorelastic.errors import InputError

    rotor, _, pt = point
    sens = point_sensitivity(rotor, pt, [LockNumber()])
    with pytest.raises(InputError, match="lag 1"):
        sens.mode("lag 9")
