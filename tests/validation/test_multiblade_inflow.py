"""The coupled rotor with dynamic inflow (multiblade coordinates) against published models.

Sources
-------
* Pitt, D. M. and Peters, D. A., Vertica 5(1), 1981, and Gaonkar, G. H. and Peters, D. A.,
  JAHS 31(2), 1986: N rigid, centrally hinged, spring-restrained blades in hover with the
  Pitt–Peters inflow, in multiblade coordinates — the descriptor system written out in
  ``test_dynamic_inflow.rigid_rotor_hover`` (blade-element loads of a uniform blade with
  lift slope a, C_T, C_L, C_M and the Pitt–Peters apparent mass and gains). Its roots
  (collective and cyclic flap, and the inflow modes) must be those of the whole chain:
  an elastic blade with a flap hinge and a hinge spring, stiff in bending, trimmed in
  hover, linearized, coupled to the inflow through the blade's own aerodynamic loads.
* Curtiss, H. C. and Shupe, N. K., AHS 27th Forum, 1971; Peters, D. A., NASA SP-352, 1974:
  with quasi-steady inflow the cyclic flap modes have the reduced Lock number
  gamma* = gamma / (1 + sigma a / (16 lambda)), damping gamma* / 16 per rev.
* Exact: the reactionless (differential) modes do not couple to the Pitt–Peters inflow in
  hover, so their roots are the isolated blade's, gamma/16 +- i sqrt(nu^2 - (gamma/16)^2).

What the closed forms leave out: the blade-element model behind them takes small inflow
angles (U_T ~ r, phi = U_P / U_T << 1) and no coning. The chain keeps the exact angles, so
its roots differ at O(lambda^2); the checks bound the difference by 8 lambda^2 and require
it to fall at least as lambda^2 (measured: 2e-5 ... 1.5e-2, dropping 25x from C_T = 0.004
to 0.0005).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import linear_sum_assignment
from test_dynamic_inflow import rigid_rotor_hover

from rotorelastic.aero import QuasiSteady
from rotorelastic.aero.airfoil import AnalyticAirfoil, Compressibility
from rotorelastic.beam import Blade, RootHinge
from rotorelastic.inflow.dynamic import (
    InflowModel,
    mass_flow,
    pitt_peters_perturbation,
    pitt_peters_steady,
)
from rotorelastic.models import Models
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor
from rotorelastic.rotor.inflow import inflow_coupling, inflow_linearization, steady_mass_flow
from rotorelastic.section import SectionMass, SectionProperties
from rotorelastic.stability import analyse
from rotorelastic.stability.analysis import StabilityMethod
from rotorelastic.stability.fixed_frame import inflow_blocks
from rotorelastic.stability.linearize import linearize
from rotorelastic.stability.multiblade import multiblade_stability, multiblade_system

CHORD = 0.05
LIFT_SLOPE = 2 * math.pi


def hinged_rotor(gamma: float, nu: float, blades: int):
    """N stiff blades on a central flap hinge with a spring giving nu (lag clamped)."""
    stiff = SectionProperties.from_engineering(
        axial=1e7, torsion=1e3, flap=1e4, lag=1e4,
        mass=SectionMass(1.0, inertia_flap=1e-8, inertia_lag=1e-8))
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=stiff, hub_length=0.0, n_elements=4,
                  root=RootHinge(flap=True, lag=False, flap_spring=(nu**2 - 1) / 3))
    airfoil = AnalyticAirfoil(lift_slope_incompressible=LIFT_SLOPE, cd0=0.0,
                              compressibility=Compressibility.NONE)
    aero = QuasiSteady(airfoil, noncirculatory=False, three_quarter_chord=False)
    return build_rotor(blade, blades=blades, chord=CHORD, lock_number=gamma, aero=aero,
                       mode_selection=(0,), n_modes=1)


def hover_equilibrium(rotor, ct: float):
    sigma_a = rotor.blades * CHORD / math.pi * LIFT_SLOPE
    theta = 6 * ct / sigma_a + 1.5 * math.sqrt(ct / 2)  # blade-element hover collective
    return periodic_equilibrium(rotor, Controls(collective=theta),
                                Flight(0.0, 0.0, pitt_peters_steady(ct)))


def root_distance(got: np.ndarray, expected: np.ndarray) -> float:
    cost = np.abs(got[:, None] - expected[None, :])
    rows, cols = linear_sum_assignment(cost)
    assert rows.size == expected.size == got.size
    return float(cost[rows, cols].max())


CASES = [(8.0, 1.0), (6.0, 1.12)]  # articulated-like and hingeless-like (gamma, nu)


@pytest.mark.parametrize("blades", [3, 4])
@pytest.mark.parametrize(("gamma", "nu"), CASES)
def test_hover_roots_are_the_rigid_rotor_with_pitt_peters_inflow(gamma, nu, blades):
    """Pitt & Peters 1981 / Gaonkar & Peters 1986: every coupled root of the chain against
    the rigid-rotor model, within 8 lambda^2 and converging at least as lambda^2."""
    rotor = hinged_rotor(gamma, nu, blades)
    assert rotor.modes.frequency_per_rev[0] == pytest.approx(nu, rel=1e-6)
    sigma_a = blades * CHORD / math.pi * LIFT_SLOPE
    distances = []
    for ct in (0.004, 0.0005):
        lam = math.sqrt(ct / 2)
        dyn = analyse(rotor, hover_equilibrium(rotor, ct), Models(dynamic_inflow="pitt-peters"),
                      StabilityMethod.CONSTANT)
        res = dyn.result
        coupled = [i for i, lab in enumerate(res.labels) if "differential" not in lab]
        e, a = rigid_rotor_hover(gamma, nu, sigma_a,
                                 pitt_peters_perturbation(mass_flow(0.0, lam, lam)))
        expected = scipy.linalg.eig(a, e, right=False)
        expected = expected[expected.imag >= -1e-12]
        distance = root_distance(res.exponents[coupled], expected)
        assert distance < 8 * lam**2
        distances.append(distance)
        # the differential mode (even N) keeps the isolated blade's roots
        if blades % 2 == 0:
            isolated = np.linalg.eigvals(dyn.blade.mean())
            isolated = isolated[isolated.imag > 0]
            d = res.index("flap 1 differential")
            assert abs(res.exponents[d] - isolated[0]) < 1e-10
    assert distances[1] / distances[0] < 0.0005 / 0.004


@pytest.mark.parametrize(("gamma", "nu"), CASES)
def test_quasi_steady_inflow_gives_the_reduced_lock_number(gamma, nu):
    """Curtiss & Shupe 1971 / Peters 1974: apparent mass -> 0, cyclic flap damping
    gamma* / 16 with gamma* = gamma / (1 + sigma a / (16 lambda)), within lambda^2 (5e-4;
    measured 7-8e-5)."""
    blades, ct = 4, 0.001
    rotor = hinged_rotor(gamma, nu, blades)
    eq = hover_equilibrium(rotor, ct)
    coupling = inflow_coupling(rotor, InflowModel.PITT_PETERS, steady_mass_flow(eq.flight))
    dyn = coupling.dynamics
    quasi = dataclasses.replace(coupling, dynamics=dataclasses.replace(dyn, mass=1e-9 * dyn.mass))
    blade = linearize(rotor, eq.controls, eq.flight, eq.response, samples=8)
    r, rd = eq.response.evaluate(blade.psi)
    *_, channels = inflow_linearization(rotor, eq.controls, eq.flight, blade.psi, r, rd,
                                        quasi.shapes)
    res = multiblade_stability(multiblade_system(rotor, blade,
                                                 [inflow_blocks(rotor, blade, channels, quasi)]),
                               StabilityMethod.CONSTANT)
    lam = math.sqrt(ct / 2)
    sigma_a = blades * CHORD / math.pi * LIFT_SLOPE
    gstar = gamma / (1 + sigma_a / (16 * lam))
    for form in ("progressive", "regressive"):
        k = res.index(f"flap 1 {form}")
        assert res.damping[k] == pytest.approx(gstar / 16, abs=lam**2)
    # and not the isolated blade's damping gamma/16
    assert res.damping[res.index("flap 1 regressive")] < 0.9 * gamma / 16
