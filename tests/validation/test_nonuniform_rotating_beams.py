"""Rotating cantilevers with a tip mass and with taper: published tables, exact solutions.

Sources
-------
* Tip mass equal to the beam mass, nonrotating: the roots of the frequency equation
  1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0 at mu = M / (m L) = 1, as
  tabulated in "Frequency Equation of Flexural Vibrating Cantilever Beam Considering the
  Rotary Inertial Moment of an Attached Mass", Math. Probl. Eng. 2017, article 1568019,
  Table 1 (rotary-inertia-free column): omega sqrt(m L^4 / EI) = 1.557298, 16.25009,
  50.89584.
* Linear taper, nonrotating: m and EI both falling linearly to half at the tip
  (m = m0 (1 - x / 2L), EI = EI0 (1 - x / 2L)), Hodges, D. H. and Pierce, G. A.,
  "Introduction to Structural Dynamics and Aeroelasticity", Cambridge University Press
  (2002), Table 3.14: omega sqrt(m0 L^4 / EI0) = 4.31517, 23.5193, 63.1992.
* Double taper (breadth b = b0 (1 - c_b x), height h = h0 (1 - c_h x), so m ~ b h and
  EI ~ b h^3), nonrotating: Ozgumus, O. O. and Kaya, M. O., as reprinted in Int. J. Mech.
  Mater. Eng. (2015), doi:10.1186/s40712-015-0040-0, Table 1.
* Rotating (the published rotating tables of Hoa (1979) for the tip mass and of Wang &
  Wereley (2004) for taper were not available to us): the exact solution of the
  governing equation, its transfer matrix integrated by the fourth-order Magnus method
  (converged to 1e-10, tested) and a determinant root search (below). For a clamped
  rotating Euler-Bernoulli beam with stiffness EI(x), mass m(x) and a tip mass M at
  x = L (no hub),

      (EI w'')'' - (T w')' - m omega^2 w = 0,  T(x) = Omega^2 (int_x^L m s ds + M L),
      w(0) = w'(0) = 0,  EI w''(L) = 0,  -(EI w'')'(L) + T(L) w'(L) = M omega^2 w(L),

  in first-order form with the moment M_b = EI w'' and Q = M_b' - T w'. In plane the
  centrifugal softening of every mass (the tip mass included) gives exactly
  omega_lag^2 = omega_flap^2 - Omega^2.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import brentq

from rotorelastic.beam import Blade
from rotorelastic.beam.spanwise import ConcentratedMass, SpanwiseSections
from rotorelastic.modes import ModeKind, fan_plot
from rotorelastic.section import SectionMass, SectionProperties

# Unit beam: L = R = 1 m, EI0 = 1 N m^2, m0 = 1 kg/m, Omega_ref = 1 rad/s, so that the
# frequencies (rad/s) are the nondimensional omega sqrt(m0 L^4 / EI0).


def section(ei: float, m: float) -> SectionProperties:
    """A shear-rigid section, near-inextensible (EA / EI = 1e8) with negligible rotary
    inertia, as in the classical solutions."""
    return SectionProperties.from_engineering(
        axial=1e8, torsion=1.0, flap=ei, lag=ei, mass=SectionMass(m, inertia_flap=1e-9,
                                                                   inertia_lag=1e-9)
    )


def _transfer(omega, ei, m, tension, steps):
    """Transfer matrix over [0, 1] of the first-order system y = (w, w', M_b, Q),
    y' = A(x) y, by the fourth-order Magnus integrator (two Gauss points per step)."""
    h = 1.0 / steps
    nodes = np.arange(steps)[:, None] * h + h * (0.5 + np.array([-1, 1]) * np.sqrt(3) / 6)
    x = nodes.ravel()
    a = np.zeros((x.size, 4, 4))
    a[:, 0, 1] = 1.0
    a[:, 1, 2] = 1.0 / ei(x)
    a[:, 2, 3] = 1.0
    a[:, 2, 1] = tension(x)
    a[:, 3, 0] = m(x) * omega**2
    a1, a2 = a[0::2], a[1::2]
    mag = 0.5 * h * (a1 + a2) + np.sqrt(3) / 12 * h**2 * (a2 @ a1 - a1 @ a2)
    out = np.eye(4)
    for e in expm(mag):
        out = e @ out
    return out


def exact_flap(ei, m, tension, tip_mass, guesses, steps=400):
    """Roots of the tip determinant of the exact equation near each guess.

    ``tension`` is T(x) / Omega^2-scaled already (the function of x to use).
    """

    def det(omega):
        t = _transfer(omega, ei, m, tension, steps)
        cols = t[:, 2:]  # root conditions w = w' = 0: start from (0, 0, M_b, Q)
        tip = np.array([cols[2], cols[3] + tip_mass * omega**2 * cols[0]])
        return float(np.linalg.det(tip))

    return roots_near(det, guesses)


def roots_near(det, guesses):
    """Sign changes of ``det`` within +-0.3 % of each guess, refined by Brent's method
    (the finite-element guesses are within 1e-4 of the roots)."""
    roots = []
    for g in guesses:
        grid = np.linspace(0.997 * g, 1.003 * g, 4)
        vals = [det(o) for o in grid]
        for lo, hi, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:], strict=True):
            if fa * fb < 0:
                roots.append(brentq(det, lo, hi, xtol=1e-13))
                break
    return roots


def test_exact_solution_is_converged():
    """The Magnus integration of the exact equation: 400 and 800 steps agree to 1e-10
    on the third mode at lambda = 12 (so the references below carry no integration
    error), and it reproduces the tip-mass table at rest."""
    lam = 12.0

    def tension(x):
        return lam**2 * ((1 - x**2) / 2 + 1.0)

    guesses = [12.4814, 50.8594, 104.091]
    coarse = exact_flap(np.ones_like, np.ones_like, tension, 1.0, guesses, steps=400)
    fine = exact_flap(np.ones_like, np.ones_like, tension, 1.0, guesses, steps=800)
    np.testing.assert_allclose(coarse, fine, rtol=1e-10)
    rest = exact_flap(np.ones_like, np.ones_like, np.zeros_like, 1.0, TIP_MASS_TABLE)
    np.testing.assert_allclose(rest, TIP_MASS_TABLE, rtol=1e-6)


def kind_frequencies(fan, row, kind, n):
    f = fan.frequency[row]
    return np.array([x for x, k in zip(f, fan.kinds[row], strict=True) if k is kind][:n])


TIP_MASS_TABLE = [1.557298, 16.25009, 50.89584]
SPEEDS = [0.0, 3.0, 7.0, 12.0]


def tip_mass_blade(n_elements: int) -> Blade:
    return Blade(radius=1.0, rotor_speed=1.0, sections=section(1.0, 1.0),
                 n_elements=n_elements, point_masses=(ConcentratedMass(1.0, 1.0),))


@pytest.fixture(scope="module")
def tip_mass_fan():
    return fan_plot(tip_mass_blade(24), SPEEDS, n_modes=10)


def test_tip_mass_nonrotating_matches_published_table():
    """Math. Probl. Eng. 2017, art. 1568019, Table 1 (mass ratio 1, no rotary inertia)."""
    fan = fan_plot(tip_mass_blade(48), [0.0], n_modes=10)
    flap = kind_frequencies(fan, 0, ModeKind.FLAP, 3)
    # 48 cubic elements: mode 3 within 4e-7 of its 96-element value; the table's last
    # digit is 2e-7 of mode 3
    np.testing.assert_allclose(flap, TIP_MASS_TABLE, rtol=1e-6)


def assert_matches_exact(fan, row, ei, m, tension, tip_mass):
    """Flap against the exact roots; lag through omega_lag^2 + Omega^2, which the exact
    solution gives as omega_flap^2 (compared so, the cancellation in omega_lag does not
    amplify the discretization error)."""
    lam = SPEEDS[row]
    flap = kind_frequencies(fan, row, ModeKind.FLAP, 3)
    lag = kind_frequencies(fan, row, ModeKind.LAG, 2)
    exact = exact_flap(ei, m, lambda x: lam**2 * tension(x), tip_mass, flap)
    assert len(exact) == 3
    # 24 cubic elements: discretization error < 6e-6 on these modes (mesh study in the
    # nonrotating tests); the exact roots are converged to 1e-10
    np.testing.assert_allclose(flap, exact, rtol=2e-5)
    np.testing.assert_allclose(np.sqrt(lag**2 + lam**2), exact[:2], rtol=2e-5)


@pytest.mark.parametrize("row", range(1, len(SPEEDS)))
def test_tip_mass_rotating_matches_exact_solution(tip_mass_fan, row):
    """Tip mass = beam mass, rotating, against the exact solution."""
    # T / Omega^2 = int_x^1 s ds + M L
    assert_matches_exact(tip_mass_fan, row, np.ones_like, np.ones_like,
                         lambda x: (1 - x**2) / 2 + 1.0, 1.0)


def linear_taper_blade(n_stations: int = 2, **kw) -> Blade:
    """m and EI falling linearly to half at the tip, given at n stations (exact for
    piecewise-linear interpolation with any n >= 2)."""
    r = np.linspace(0.0, 1.0, n_stations)
    secs = tuple(section(1 - x / 2, 1 - x / 2) for x in r)
    return Blade(radius=1.0, rotor_speed=1.0, sections=SpanwiseSections(tuple(r), secs), **kw)


@pytest.fixture(scope="module")
def taper_fan():
    return fan_plot(linear_taper_blade(n_elements=24), SPEEDS, n_modes=10)


def test_linear_taper_nonrotating_matches_hodges_pierce():
    """Hodges & Pierce (2002) Table 3.14: 4.31517, 23.5193, 63.1992, from a two-station
    table (linear interpolation is exact for this taper)."""
    fan = fan_plot(linear_taper_blade(n_elements=48), [0.0], n_modes=10)
    flap = kind_frequencies(fan, 0, ModeKind.FLAP, 3)
    # 48 elements: within 5e-7 of the 96-element values; the table's 6 digits: 2e-6
    np.testing.assert_allclose(flap, [4.31517, 23.5193, 63.1992], rtol=3e-6)


@pytest.mark.parametrize("row", range(1, len(SPEEDS)))
def test_linear_taper_rotating_matches_exact_solution(taper_fan, row):
    """Linear taper, rotating, against the exact solution."""
    # T / Omega^2 = int_x^1 (1 - s / 2) s ds
    assert_matches_exact(taper_fan, row, lambda x: 1 - x / 2, lambda x: 1 - x / 2,
                         lambda x: 1 / 3 - x**2 / 2 + x**3 / 6, 0.0)


# Ozgumus & Kaya (via IJMME 2015 Table 1): (c_b, c_h) -> modes 1-3
DOUBLE_TAPER = {
    (0.4, 0.0): (4.09698, 23.1186, 62.7763),
    (0.0, 0.4): (3.73708, 19.1138, 50.3537),
    (0.6, 0.6): (5.00903, 19.0649, 45.7384),
    (0.8, 0.8): (6.19639, 18.3855, 39.8336),
}


def double_taper(cb: float, ch: float):
    def at(r: float) -> SectionProperties:
        return section((1 - cb * r) * (1 - ch * r) ** 3, (1 - cb * r) * (1 - ch * r))

    return at


@pytest.mark.parametrize(("cb", "ch"), list(DOUBLE_TAPER))
def test_double_taper_nonrotating_matches_ozgumus_kaya(cb, ch):
    """The exact double-taper sections at the Gauss points (a function of r)."""
    blade = Blade(radius=1.0, rotor_speed=1.0, sections=double_taper(cb, ch), n_elements=40)
    fan = fan_plot(blade, [0.0], n_modes=8)
    flap = kind_frequencies(fan, 0, ModeKind.FLAP, 3)
    # 40 elements: mode 3 within 2e-6 of the 80-element value; table printed to 6 digits
    np.testing.assert_allclose(flap, DOUBLE_TAPER[(cb, ch)], rtol=4e-6)


def test_station_table_converges_to_the_exact_taper_at_second_order():
    """A table of n stations interpolated linearly approximates the cubic EI of the
    double taper (c_b = c_h = 0.8) with an O(1/n^2) error: the mode-3 frequency error
    falls by about 4 when the stations double (measured in docs/validation.md)."""
    cb = ch = 0.8
    exact_at = double_taper(cb, ch)
    errors = []
    for n in (11, 21, 41):
        r = tuple(np.linspace(0.0, 1.0, n))
        blade = Blade(radius=1.0, rotor_speed=1.0, n_elements=40,
                      sections=SpanwiseSections(r, tuple(exact_at(x) for x in r)))
        flap = kind_frequencies(fan_plot(blade, [0.0], n_modes=8), 0, ModeKind.FLAP, 3)
        errors.append(abs(flap[2] / DOUBLE_TAPER[(cb, ch)][2] - 1))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.3) & (ratios < 4.7)), (errors, ratios)
