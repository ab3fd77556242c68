"""Axial treatment: the axial DOF condensed quasi-statically (default) or in the modal basis.

``rotor.AxialTreatment.CONDENSED`` solves the axial equilibrium at each instant, so the
bending foreshortening u = -1/2 int (v'^2 + w'^2) is exact and the tension is the
centrifugal one; ``MODAL`` moves the axial DOF only through the basis, q = q0 + Phi r
(3 flap, 2 lag, 2 torsion and the extension mode), as a modal reduction of the full beam
does that does not relax the foreshortening. Checked here:

* the default is the condensation, bit for bit, and the case entry ``rotor.axial:
  condensed`` gives the pinned dampings (``test_damping_regression.py``);
* the modal tangent Jacobian against central differences of the modal residual;
* about the reference steady state q0, in vacuo, where foreshortening is a second-order
  effect, the two agree to 3e-3 and differ by what the condensation leaves out: the axial
  inertia, omega_modal / omega_condensed - 1 = -f_axial / 2 (f_axial: the mode's axial
  kinetic-energy fraction), and in lag the added mass of the Coriolis coupling with the
  extension mode;
* at the hover trim (C_T / sigma = 0.08) they do not: the modal basis, taken about q0,
  cannot carry the foreshortening of the trimmed coning, the unrelaxed strain
  1/2 (w'^2 - w0'^2) doubles the blade's tension, and the flap and lag frequencies nearly
  double (docs/axial-treatment.md has the table and the discussion);
* at mu = 0.35 the time-FE periodic response of the modal equations is not found (xfail).

The model rotor of the seed (Table 2 layups), propulsive trim, quasi-steady Floquet.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from rotorelastic.beam.derive import FIELDS
from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.inflow.drees import Drees
from rotorelastic.models import FlightCondition
from rotorelastic.modes import ModeKind
from rotorelastic.rotor import AxialTreatment, Controls, Flight, build_rotor, expand, modal_force
from rotorelastic.rotor.jacobian import structural_tangents, tangent_jacobian
from rotorelastic.stability import analyse
from rotorelastic.stability.linearize import _basis_indices, first_order
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, trim
from rotorelastic.trim.solver import TrimError

LAYUPS = ("baseline", "symmetric_a", "symmetric_b", "symmetric_c", "symmetric_d",
          "antisymmetric_a", "antisymmetric_b")
PINNED = json.loads((Path(__file__).parents[1] / "data" / "regression" /
                     "trimmed_dampings.json").read_text())
_F = {name: i for i, name in enumerate(FIELDS)}


@cache
def _setup(layup: str, axial: str | None):
    data: dict = {"preset": "model_rotor", "section": {"layup": layup}}
    if axial is not None:
        data["rotor"] = {"axial": axial}
    case = load_case_data(data)
    return case, stability_rotor(case)


@cache
def _hover(layup: str):
    """Hover trims of both treatments (the modal one started from the condensed trim)."""
    case, rotor = _setup(layup, "condensed")
    cond = analyse(rotor, trim(rotor, FlightCondition(0.0, 0.08),
                               PropulsiveTrim(build_vehicle(case))))
    case_m, rotor_m = _setup(layup, "modal")
    modal = analyse(rotor_m, trim(rotor_m, FlightCondition(0.0, 0.08),
                                  PropulsiveTrim(build_vehicle(case_m)),
                                  initial=cond.trim.variable_history[-1]))
    return cond, modal


def _mode(result, label):
    i = result.labels.index(label)
    return float(result.damping[i]), float(result.frequency[i])


def _tension(rotor, point):
    """Mean axial force int_0^1 N dx (N = the section's axial force resultant, by
    m0 Omega^2 R^2) and int_0^1 m (e + x + u) x dx, the mean centrifugal tension, at the
    trimmed (steady) hover state."""
    sol = point.trim.response
    r, rd = sol.solution.evaluate(np.zeros(1))
    state = expand(rotor, sol.controls, np.zeros(1), r, rd)
    b = rotor.beam
    f = b.fields(state.q)[0].reshape(-1, len(FIELDS))
    theta = b.geometry[:, 1] + state.pitch[0] + f[:, _F["phi"]]
    c, s = np.cos(theta), np.sin(theta)
    vx, wx = f[:, _F["vb_x"]] + f[:, _F["vs_x"]], f[:, _F["wb_x"]] + f[:, _F["ws_x"]]
    strains = np.stack([
        f[:, _F["u_x"]] + (vx**2 + wx**2) / 2,
        f[:, _F["vs_x"]] * c + f[:, _F["ws_x"]] * s,
        f[:, _F["ws_x"]] * c - f[:, _F["vs_x"]] * s,
        f[:, _F["phi_x"]],
        f[:, _F["wb_xx"]] * c - f[:, _F["vb_xx"]] * s,
        f[:, _F["vb_xx"]] * c + f[:, _F["wb_xx"]] * s,
    ], axis=-1)
    iu = np.triu_indices(6)
    k = np.zeros((len(strains), 6, 6))
    k[:, iu[0], iu[1]] = b.stiffness
    k[:, iu[1], iu[0]] = b.stiffness
    n = np.einsum("gj,gj->g", k[:, 0], strains)
    w, x = b.weights.ravel(), b.geometry[:, 0]
    hub = b.blade.hub_length / b.blade.radius
    centrifugal = float(np.sum(w * b.mass[:, 0] * (hub + x + f[:, _F["u"]]) * x))
    # twist the extension-twist coupling gives the axial strain: -int K_et / GJ eps dx (rad)
    coupling_twist = float(-np.sum(w * k[:, 0, 3] / k[:, 3, 3] * strains[:, 0]))
    return float(np.sum(w * n)), centrifugal, coupling_twist


# ---------------------------------------------------------------------------------------
# The default
# ---------------------------------------------------------------------------------------


def test_default_is_the_condensation_bit_for_bit():
    _, default = _setup("baseline", None)
    _, named = _setup("baseline", "condensed")
    assert default.axial_treatment is AxialTreatment.CONDENSED
    assert named.axial_treatment is AxialTreatment.CONDENSED
    for attr in ("q0", "basis", "modal_mass"):
        assert np.array_equal(getattr(default, attr), getattr(named, attr)), attr
    assert not np.any(default.basis[default.axial])


@pytest.mark.slow
@pytest.mark.parametrize("point", sorted(PINNED))
def test_case_entry_condensed_gives_the_pinned_dampings(point):
    layup, mu = point.split("@")
    case, rotor = _setup(layup, "condensed")
    if float(mu) == 0.0:
        result = _hover(layup)[0].result
    else:
        result = analyse(rotor, trim(rotor, FlightCondition(float(mu), 0.08),
                                     PropulsiveTrim(build_vehicle(case)))).result
    for label, (damping, frequency) in PINNED[point].items():
        assert _mode(result, label) == pytest.approx((damping, frequency), rel=1e-8,
                                                     abs=1e-10), label


# ---------------------------------------------------------------------------------------
# The modal basis
# ---------------------------------------------------------------------------------------


def test_modal_basis_is_the_seeds_eight_modes_with_the_extension_mode():
    _, rotor = _setup("baseline", "modal")
    kinds = [rotor.modes.kinds[i] for i in _basis_indices(rotor)]
    assert rotor.n_modes == 8
    assert [kinds.count(k) for k in ModeKind] == [3, 2, 2, 1]
    assert np.any(rotor.basis[rotor.axial])
    # no axial solve: every DOF is q0 + Phi r
    r = np.linspace(-0.01, 0.01, rotor.n_modes)[None]
    state = expand(rotor, Controls(rotor.reference_pitch), np.zeros(1), r, r)
    np.testing.assert_array_equal(state.q, rotor.q0[None] + r @ rotor.basis.T)
    np.testing.assert_array_equal(state.qd, r @ rotor.basis.T)


def test_modal_basis_without_an_axial_mode_is_refused():
    _, rotor = _setup("baseline", "condensed")
    selection = tuple(_basis_indices(rotor))
    with pytest.raises(InputError, match="axial"):
        build_rotor(rotor.beam.blade, blades=4, chord=0.1, lock_number=5.0, n_modes=8,
                    mode_selection=selection, axial_treatment=AxialTreatment.MODAL)


@pytest.mark.parametrize("layup", ["baseline", "antisymmetric_a"])
def test_modal_tangent_jacobian_matches_central_differences(layup):
    _, rotor = _setup(layup, "modal")
    controls = Controls(np.deg2rad(8), np.deg2rad(1), np.deg2rad(-3))
    alpha = np.deg2rad(3)
    flight = Flight(0.3, alpha, Drees().distribution(0.08 * rotor.solidity, 0.3, alpha))
    rng = np.random.default_rng(5)
    psi = np.array([0.4, 2.5, 5.0])
    n = rotor.n_modes
    r = rng.normal(scale=0.01, size=(3, n))
    rd = rng.normal(scale=0.01, size=(3, n))
    coarse = tangent_jacobian(rotor, controls, flight)(psi, r, rd)  # aerodynamic step 1e-7
    fine = tangent_jacobian(rotor, controls, flight, step=1e-8)(psi, r, rd)
    g = modal_force(rotor, controls, flight)

    def central(h):
        eye = np.eye(n) * h
        k = np.stack([(g(psi, r + e, rd) - g(psi, r - e, rd)) / (2 * h) for e in eye], -1)
        c = np.stack([(g(psi, r, rd + e) - g(psi, r, rd - e)) / (2 * h) for e in eye], -1)
        return k, c

    # reference: central differences of the modal residual, Richardson-extrapolated
    # (h = 1e-5, 2e-5) to cancel their h^2 error
    (k1, c1), (k2, c2) = central(1e-5), central(2e-5)
    reference = ((4 * k1 - k2) / 3, (4 * c1 - c2) / 3)
    for i, name in enumerate("KC"):
        scale = np.abs(reference[i]).max()
        miss = np.abs(coarse[i] - reference[i]).max()
        miss_fine = np.abs(fine[i] - reference[i]).max()
        # measured: K 5.7e-5 of |K| 7.7e4 (baseline) and 2.4e4, C 3.9e-7 of |C| 4.0 and
        # 4.1; a tenth of the aerodynamic step leaves 0.10 (K) and 0.14-0.17 (C) of it:
        # what is left is the tangent's forward difference of the aerodynamic loads,
        # first order in its step, not an inconsistency with the residual
        assert miss <= 1e-6 * scale, (name, miss, scale)
        assert miss_fine <= 0.3 * miss, (name, miss_fine, miss)


# ---------------------------------------------------------------------------------------
# Where foreshortening does not matter: in vacuo about q0
# ---------------------------------------------------------------------------------------


def _vacuum_frequencies(rotor):
    """Coupled frequencies (per rev) by basis kind of the structural linearization at
    r = 0 (the reference steady state q0, no aerodynamics), each with the frequency change
    from the condensed treatment expected of the axial motion the condensation does not
    carry: -f_axial / 2 (the mode's axial inertia; f_axial its axial kinetic-energy
    fraction) and -1/2 sum_e g_e^2 / (omega_e^2 - omega^2) (the Coriolis coupling g_e =
    Phi_e^T G Phi with the basis' axial modes e: an added mass, since the condensed axial
    rate follows the motion at fixed rates and so misses the axial displacement the
    Coriolis force of the lag velocity holds)."""
    n = rotor.n_modes
    out = structural_tangents(rotor, Controls(rotor.reference_pitch), np.zeros(1),
                              np.zeros((1, n)), np.zeros((1, n)))
    lam, vec = np.linalg.eig(first_order(rotor.modal_mass, out[4][0], out[5][0]))
    chosen = _basis_indices(rotor)
    modes = rotor.modes
    axial = [j for j, i in enumerate(chosen) if modes.kinds[i] is ModeKind.AXIAL]
    gyro = rotor.basis.T @ modes.gyroscopic @ rotor.basis
    omega = modes.frequency[chosen]
    found: dict[ModeKind, list[tuple[float, float]]] = {}
    for value, v in zip(lam, vec.T, strict=True):
        if value.imag <= 0:
            continue
        j = int(np.argmax(np.abs(v[:n]) ** 2 * np.diag(rotor.modal_mass)))
        mode = chosen[j]
        coriolis = sum(-0.5 * gyro[e, j] ** 2 / (omega[e] ** 2 - omega[j] ** 2)
                       for e in axial if e != j)
        found.setdefault(modes.kinds[mode], []).append(
            (float(value.imag), float(-modes.fractions[mode, 3] / 2 + coriolis)))
    return {k: sorted(v) for k, v in found.items()}


@pytest.mark.parametrize("layup", LAYUPS)
def test_in_vacuo_about_q0_the_treatments_differ_by_the_axial_dynamics(layup):
    cond = _vacuum_frequencies(_setup(layup, "condensed")[1])
    modal = _vacuum_frequencies(_setup(layup, "modal")[1])
    for kind in (ModeKind.FLAP, ModeKind.LAG, ModeKind.TORSION):
        for (wc, _), (wm, expected) in zip(cond[kind][:2], modal[kind][:2], strict=True):
            # measured omega_modal / omega_condensed - 1: flap 1-2 -2.9e-3 to -3.2e-3
            # (axial inertia, f_a ~ 6e-3); lag 1 -3.8e-4 to -6.4e-4 (Coriolis coupling with
            # the extension mode, g = 1.4-1.8 at omega_e ~ 52/rev); torsion of the
            # antisymmetric layups -3.2e-4 (the extension-twist coupling puts f_a ~ 6.5e-4
            # of axial motion in the torsion modes), of the others below 1.5e-5. The
            # expected value leaves at most 8.2e-5 (flap 1: terms of higher order in f_a
            # and the couplings among the basis modes)
            assert wm / wc - 1 == pytest.approx(expected, abs=1e-4), (kind, wc, wm, expected)


# ---------------------------------------------------------------------------------------
# Hover trim: the foreshortening the modal basis cannot carry
# ---------------------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("layup", LAYUPS)
def test_hover_modal_basis_overstates_the_tension_and_the_frequencies(layup):
    cond, modal = _hover(layup)
    n_cond, centrifugal_cond, twist_cond = _tension(_setup(layup, "condensed")[1], cond)
    n_modal, centrifugal_modal, twist_modal = _tension(_setup(layup, "modal")[1], modal)
    # condensed: the axial DOF in equilibrium give the mean tension of the centrifugal
    # force, int N dx = int m (e + x + u) x dx (the weak axial equation with the test
    # function x; the radial aerodynamic force and the slope of the deformed axis make
    # the rest): measured 0.3239 against 0.3226 for every layup (0.4 %)
    assert n_cond == pytest.approx(centrifugal_cond, rel=0.01)
    # modal: the unrelaxed strain 1/2 (w'^2 - w0'^2) times EA adds tension; measured
    # 1.60 (symmetric_a) to 2.07 (symmetric_d) times the centrifugal
    assert n_modal > 1.5 * centrifugal_modal
    # and stiffens flap and lag: measured flap 1 1.86-2.61 times, lag 1 1.80-2.06 times
    for label in ("flap 1", "lag 1"):
        fc, fm = _mode(cond.result, label)[1], _mode(modal.result, label)[1]
        assert fm > 1.7 * fc, (label, fc, fm)
    if layup.startswith("antisymmetric"):
        # the extension-twist coupling turns the axial strain into twist: -int K_et / GJ
        # eps dx = -2.73 deg (a), +2.72 deg (b) condensed, -4.69 and +4.73 deg modal
        assert abs(twist_cond) > np.radians(2.0)
        assert abs(twist_modal) > 1.5 * abs(twist_cond)
    else:
        assert abs(twist_cond) < 1e-9 and abs(twist_modal) < 1e-9


@pytest.mark.slow
@pytest.mark.xfail(raises=TrimError, strict=True,
                   reason="mu = 0.35: the time-FE Newton of the modal equations' periodic "
                   "response diverges (residual 1e9 to 1e42 after 30 iterations, every "
                   "layup) from the trim's start and from the condensed trim (baseline "
                   "also with 12 and 24 time elements); shooting finds the baseline orbit "
                   "at the condensed trim's controls in 5 steps, and the time FE converges "
                   "from it in 4: a start, not an existence, problem (modal lag 1 about "
                   "that orbit 1.454/rev, decay 0.0057/rev)")
@pytest.mark.parametrize("layup", ["baseline", "antisymmetric_a"])
def test_forward_flight_modal_trim(layup):
    case, rotor = _setup(layup, "condensed")
    cond = analyse(rotor, trim(rotor, FlightCondition(0.35, 0.08),
                               PropulsiveTrim(build_vehicle(case))))
    case_m, rotor_m = _setup(layup, "modal")
    modal = analyse(rotor_m, trim(rotor_m, FlightCondition(0.35, 0.08),
                                  PropulsiveTrim(build_vehicle(case_m)),
                                  initial=cond.trim.variable_history[-1]))
    assert _mode(modal.result, "lag 1")[1] > _mode(cond.result, "lag 1")[1]
