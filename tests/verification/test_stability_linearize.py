"""Tangent linearization of the modal equations against the seam's finite differences.

Reference: ``rotor.modal_jacobian`` (forward differences of the whole modal residual
with the axial DOF re-solved, step 1e-7), independent of the beam's tangent matrices.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.modes import ModeKind
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor, modal_jacobian
from rotorelastic.stability.analysis import floquet_stability
from rotorelastic.stability.linearize import (
    Linearization,
    ModeCounts,
    first_order,
    linearize,
    select_modes,
    system_from_matrices,
    tangent_jacobian,
)


@pytest.fixture(scope="module")
def setting():
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    kw = dict(blades=4, chord=case.rotor.chord, lock_number=6.5, tip_mach=0.27,
              reference_pitch=np.deg2rad(8), n_modes=8)
    kinds = build_rotor(blade, **kw).modes.kinds
    rotor = build_rotor(blade, mode_selection=select_modes(kinds), **kw)
    controls = Controls(np.deg2rad(8), np.deg2rad(1), np.deg2rad(-3))
    alpha = np.deg2rad(3)
    flight = Flight(0.3, alpha, Drees().distribution(0.08 * rotor.solidity, 0.3, alpha))
    return rotor, controls, flight


def test_default_basis_is_three_flap_two_lag_two_torsion_and_one_more(setting):
    rotor = setting[0]
    kinds = [rotor.modes.kinds[i] for i in select_modes(rotor.modes.kinds)]
    assert kinds.count(ModeKind.FLAP) == 3 and kinds.count(ModeKind.TORSION) == 2
    # the eighth (in place of the paper's condensed extension mode) is the third lag
    assert kinds.count(ModeKind.LAG) == 3 and ModeCounts().total == 8


def test_tangent_jacobian_matches_seam_differences(setting):
    rotor, controls, flight = setting
    rng = np.random.default_rng(3)
    psi = np.array([0.4, 2.5, 5.0])
    r = rng.normal(scale=0.01, size=(3, rotor.n_modes))
    rd = rng.normal(scale=0.01, size=(3, rotor.n_modes))
    kt, ct = tangent_jacobian(rotor, controls, flight)(psi, r, rd)
    ks, cs = modal_jacobian(rotor, controls, flight)(psi, r, rd)
    k6, c6 = modal_jacobian(rotor, controls, flight, step=1e-6)(psi, r, rd)
    k8, c8 = modal_jacobian(rotor, controls, flight, step=1e-8)(psi, r, rd)
    for tangent, seam, coarse, fine in ((kt, ks, k6, k8), (ct, cs, c6, c8)):
        miss = np.abs(tangent - seam).max()
        # the seam's own difference error, shown by changing its step tenfold either way
        noise = max(np.abs(coarse - seam).max(), np.abs(fine - seam).max())
        # measured: K 8.6e-4 against noise 7.7e-3; C 4.5e-5 against 3.8e-4 (of |K| ~ 257,
        # |C| ~ 4-6): the tangent form is as close to the seam as the seam is to itself
        assert miss <= noise, (miss, noise)


def _central_seam_system(rotor, controls, flight, response, samples, step):
    """The first-order system of the seam's central differences: the modal residual
    differenced at +-step (``modal_jacobian`` at step and -step, averaged)."""
    psi = np.arange(samples) * 2 * np.pi / samples
    r, rd = response.evaluate(psi)
    kp, cp = modal_jacobian(rotor, controls, flight, step=step)(psi, r, rd)
    km, cm = modal_jacobian(rotor, controls, flight, step=-step)(psi, r, rd)
    return system_from_matrices(
        rotor, psi, first_order(rotor.modal_mass, (kp + km) / 2, (cp + cm) / 2))


def test_damping_of_both_linearizations_agrees(setting):
    """The tangent linearization's Floquet dampings and frequencies equal those of central
    differences of the seam (the whole modal residual) at steps 1e-5 and 1e-6.

    The seam linearization itself (``Linearization.SEAM``, forward differences at 1e-7) is
    no reference to round-off: its damping moves by 9e-6 to 3.1e-5 when its step changes
    tenfold, so the bound of 1e-5 it was held to sat at its own noise (0.66 of it used on
    one BLAS thread, 0.29 on two). Central differences at 1e-5 and 1e-6 agree with the
    tangent form to 7.5e-8 to 9e-8 in damping and 1.2e-7 to 2.7e-7 in frequency (per rev)
    on one and two threads: bound 1e-6. Larger steps leave the smooth range of the residual
    at this point (3e-5: frequencies off by 1.2e-3). The forward seam is held to its labels
    and to 1e-4, a bound that catches a wrong linearization, not its rounding."""
    rotor, controls, flight = setting
    eq = periodic_equilibrium(rotor, controls, flight)
    a = floquet_stability(linearize(rotor, controls, flight, eq.response, samples=36))
    for step in (1e-5, 1e-6):
        c = floquet_stability(_central_seam_system(rotor, controls, flight, eq.response, 36,
                                                   step))
        assert c.labels == a.labels
        np.testing.assert_allclose(a.damping, c.damping, rtol=0, atol=1e-6)
        np.testing.assert_allclose(a.frequency, c.frequency, rtol=0, atol=1e-6)
    b = floquet_stability(linearize(rotor, controls, flight, eq.response, samples=36,
                                    method=Linearization.SEAM))
    assert a.labels == b.labels
    np.testing.assert_allclose(a.damping, b.damping, rtol=0, atol=1e-4)
    np.testing.assert_allclose(a.frequency, b.frequency, rtol=0, atol=1e-4)


def test_first_order_form_is_eq_11():
    m = np.array([[2.0, 0.1], [0.1, 1.0]])
    k = np.array([[3.0, 0.0], [0.5, 1.0]])
    c = np.array([[0.1, 0.2], [0.0, 0.3]])
    a = first_order(m, k, c)
    x = np.array([0.3, -0.2, 0.7, 0.1])
    # M r'' + C r' + K r = 0  <=>  x' = A x with x = (r, r')
    np.testing.assert_allclose(a[:2] @ x, x[2:])
    np.testing.assert_allclose(m @ (a[2:] @ x), -(c @ x[2:] + k @ x[:2]))
