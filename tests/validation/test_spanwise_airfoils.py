"""Airfoils, chord and root cut-out along the span against the exact strip integral.

Source (exact solution): blade-element (strip) theory of a rigid blade in hover with a
prescribed uniform inflow (Johnson, *Helicopter Theory*, 1980, Sec. 2.4; Leishman,
*Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Sec. 3.2). Each section of
chord c(r) sees U_T = Omega r, U_P = lambda Omega R, the inflow angle phi = atan(U_P/U_T)
and alpha = theta - phi; with c_d = 0 its thrust per length is
dT/dr = 1/2 rho (U_T^2 + U_P^2) c(r) a(r) (theta - phi) cos(phi), zero inboard of the
cut-out. The test integrates this with 20 000 midpoint strips, independently of the
package, and compares the thrust of a blade of two airfoils (lift slopes 5.0 and 6.5 per
rad, switching at 0.6 R: piecewise constant, or blended linearly between stations),
a chord tapered between the stations (held, or linear, like the airfoils) and a cut-out
at 0.25 R. The blade is made rigid (stiffnesses
1e6 times the model rotor's) so that the elastic deformation (relative size 1e-7) is
below the tolerance; the package integrates by Gauss quadrature on elements whose
boundaries lie at the stations and the cut-out, exact to round-off for this smooth
integrand on each element except for the O(h^8) quadrature error of 4-point Gauss.
Tolerance 1e-6 relative (the rigid-blade assumption and the axial stretch).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from rotorelastic.config import build_rotor_model, load_case_data
from rotorelastic.rotor import Controls, Flight, aero_loads, expand

IN = 0.0254
R = 52.8 * IN
HUB = 0.792 * IN
INFLOW = 0.05
COLLECTIVE = math.radians(8.0)


@dataclass(frozen=True)
class _Uniform:
    induced: float

    def induced_at(self, r, psi):
        return np.full(np.broadcast_shapes(np.shape(r), np.shape(psi)), self.induced)


def _foil(slope):
    return {"lift_slope": slope, "cd0": 0.0, "cd2": 0.0, "compressibility": "none"}


def _case(interpolation):
    stiff = {
        "type": "properties", "axial": "1e12 N", "torsion": "1e9 N*m^2", "flap": "1e9 N*m^2",
        "lag": "1e10 N*m^2", "mass_per_length": "0.2 kg/m",
    }
    chord = lambda r: 0.10 - 0.04 * (r - HUB) / (R - HUB)  # noqa: E731
    radii = [HUB, 0.6 * R, R]
    if interpolation == "linear":
        radii = [HUB, 0.45 * R, 0.6 * R, R]
    slopes = [5.0, 5.0, 6.5, 6.5] if interpolation == "linear" else [5.0, 6.5, 6.5]
    stations = [
        {"radius": f"{r} m", "chord": f"{chord(r)} m", "section": stiff,
         "airfoil": _foil(a)}
        for r, a in zip(radii, slopes, strict=True)
    ]
    return load_case_data({
        "preset": "model_rotor",
        "rotor": {"precone": "0 deg", "pretwist": "0 deg"},
        "blade": {"stations": stations, "interpolation": interpolation, "min_elements": 12,
                  "root_cutout": f"{0.25 * R} m"},
    }), chord, radii, slopes


def _strip_thrust(chord, radii, slopes, constant, rho):
    """Exact strip integral (nondimensional r = r / R, loads by Omega^2 R^2)."""
    n = 20000
    edges = np.linspace(0.25, 1.0, n + 1)
    x = 0.5 * (edges[1:] + edges[:-1])
    r_m = x * R
    rr = np.asarray(radii)
    chords = chord(rr)
    if constant:
        i = np.clip(np.searchsorted(rr, r_m, side="right") - 1, 0, None)
        a, c = np.asarray(slopes)[i], chords[i] / R
    else:
        a, c = np.interp(r_m, rr, slopes), np.interp(r_m, rr, chords) / R
    phi = np.arctan2(INFLOW, x)
    dt = 0.5 * rho * (x**2 + INFLOW**2) * c * a * (COLLECTIVE - phi) * np.cos(phi)
    return float(np.sum(dt) * (edges[1] - edges[0]))


@pytest.mark.parametrize("interpolation", ["constant", "linear"])
def test_thrust_of_a_blade_of_two_airfoils_is_the_strip_integral(interpolation):
    case, chord, radii, slopes = _case(interpolation)
    rotor = build_rotor_model(case, reference_pitch=COLLECTIVE)
    controls = Controls(collective=COLLECTIVE)
    flight = Flight(inflow=_Uniform(INFLOW))
    psi = np.array([0.0])
    state = expand(rotor, controls, psi, np.zeros((1, rotor.n_modes)),
                   np.zeros((1, rotor.n_modes)))
    loads = aero_loads(rotor, controls, flight, state)
    weight = rotor.beam.weights * rotor.aero_weight
    ours = float(np.sum(loads.section.force_rotating[..., 2] * weight))
    # nondimensional lift per length is by m0 Omega^2 R; the strip integral uses rho R^2/m0
    exact = _strip_thrust(chord, radii, slopes, interpolation == "constant", rotor.air_density)
    assert ours == pytest.approx(exact, rel=1e-6)


def test_single_named_airfoil_on_every_station_is_the_default_model():
    """Identity: ``airfoil: naca0012`` on the blade gives the default rotor to round-off."""
    base = {"preset": "model_rotor", "blade": {"stations": [
        {"radius": "0.792 in", "section": {"type": "properties", "axial": "1e7 N",
                                            "torsion": "20 N*m^2", "flap": "30 N*m^2",
                                            "lag": "600 N*m^2", "mass_per_length": "0.4 kg/m"}},
        {"radius": "52.8 in", "section": {"type": "properties", "axial": "1e7 N",
                                           "torsion": "20 N*m^2", "flap": "30 N*m^2",
                                           "lag": "600 N*m^2", "mass_per_length": "0.4 kg/m"}},
    ]}}
    named = {**base, "blade": {**base["blade"], "airfoil": "naca0012"}}
    a = build_rotor_model(load_case_data(base))
    b = build_rotor_model(load_case_data(named))
    assert b.aero.airfoil == a.aero.airfoil
    assert b.air_density == a.air_density
