"""Dynamic stall inside the rotor (``UnsteadyAero(stall=...)``): limits and consistency.

What is checked (exact properties of the formulation, no external numbers):

* an airfoil without a stall (analytic lift, linear to 90 deg) is refused with an
  ``InputError`` naming ``unsteady.model.airfoil``;
* quasi-statically (f'' = f(x), x'' = x, no vortex) the lift and moment increments turn
  the linear attached-flow loads into the airfoil's static table and the drag increment
  vanishes;
* the periodic march settles: its states repeat to the tolerance, and marching again
  from the periodic states changes nothing;
* wherever a section stays attached through the revolution (f'' = 1, no vortex), the
  dynamic-stall loads are the attached Leishman–Beddoes loads, to round-off;
* with the flow attached everywhere, the linearization with frozen stall states is the
  attached unsteady one and the Floquet dampings agree to round-off;
* the tangent Jacobian with frozen stall states against differences of the whole
  coupled residual (the derivative check of every Jacobian the linearization uses).

The airfoils are C81 tables built here: ``linear_to(b)`` has c_l = a x exactly up to
b deg from zero lift and stalls beyond (c_m = 0), so that attached sections are exactly
attached; ``stalled_naca0012()`` is the NACA 0012 static curve of Leishman & Beddoes
(1989) (their exponential separation fit, per Mach number, tests/data/dynamic_stall/),
blended beyond 25-45 deg to a flat plate (normal force 2 sin x) and read backwards in
reversed flow.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rotorelastic.aero import LeishmanBeddoes, QuasiSteady, naca0012, thin_airfoil
from rotorelastic.aero.airfoil import C81Airfoil, CoefficientTable
from rotorelastic.aero.dynamic_stall import (
    CriticalNormalForce,
    StallConstants,
    StallHistory,
    kirchhoff_factor,
    periodic_stall,
    stall_increments,
)
from rotorelastic.config import build_blade, load_case_data
from rotorelastic.errors import InputError
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.response.unsteady import dynamic_stall_option, unsteady_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor
from rotorelastic.rotor.unsteady import UnsteadyAero, periodic_states, stall_march, unsteady_loads
from rotorelastic.stability.analysis import AERO_LABEL, floquet_stability
from rotorelastic.stability.linearize import select_modes
from rotorelastic.stability.unsteady import linearize_unsteady, unsteady_jacobian

DATA = Path(__file__).resolve().parents[1] / "data" / "dynamic_stall"
ANGLES = np.arange(-180.0, 180.01, 0.5)
NO_LEADING_EDGE_SEPARATION = StallConstants(
    critical_normal_force=CriticalNormalForce((0.0,), (50.0,)))


# --------------------------------------------------------------------------------------
# airfoil tables
# --------------------------------------------------------------------------------------


def _mirrored(forward, alpha_deg):
    """(cl, cd, cm) on -180..180 deg from ``forward`` on |alpha| <= 90 deg, the airfoil read
    backwards beyond (the C81 reversed-flow convention of ``aero.airfoil``)."""
    a = np.asarray(alpha_deg, float)
    fwd = np.abs(a) <= 90.0
    mirror = np.where(a > 0, 180.0 - a, -180.0 - a)
    cl_f, cd_f, cm_f = forward(np.where(fwd, a, 0.0))
    cl_m, cd_m, cm_m = forward(np.where(fwd, 0.0, mirror))
    return (np.where(fwd, cl_f, -cl_m), np.where(fwd, cd_f, cd_m),
            np.where(fwd, cm_f, -cm_m - 0.5 * cl_m))


def _table(name, columns, machs):
    def stack(j):
        return np.stack([c[j] for c in columns], axis=1)

    m = np.asarray(machs, float)
    return C81Airfoil(name, CoefficientTable(ANGLES, m, stack(0), "lift"),
                      CoefficientTable(ANGLES, m, stack(1), "drag"),
                      CoefficientTable(ANGLES, m, stack(2), "moment"))


def linear_to(break_deg: float, slope: float = 5.73) -> C81Airfoil:
    """c_l = slope x up to ``break_deg``, a 40 % drop over the next 8 deg, then to zero at
    90 deg; c_d = 0.01 + 0.4 x^2; c_m = 0."""

    def forward(alpha_deg):
        ax = np.abs(alpha_deg)
        x = np.radians(alpha_deg)
        peak = slope * math.radians(break_deg)
        drop = np.clip((ax - break_deg) / 8.0, 0.0, 1.0)
        cl = np.where(ax <= break_deg, slope * x, np.sign(x) * peak * (1 - 0.4 * drop))
        tail = np.sign(x) * peak * 0.6 * (90.0 - ax) / (90.0 - break_deg - 8.0)
        cl = np.where(ax > break_deg + 8.0, tail, cl)
        return cl, 0.01 + 0.4 * x * x, np.zeros_like(x)

    return _table(f"linear to {break_deg:g} deg", [_mirrored(forward, ANGLES)], [0.0])


def stalled_naca0012() -> C81Airfoil:
    """NACA 0012: Leishman & Beddoes (1989) static fit per Mach number, flat plate beyond."""
    rows = np.genfromtxt(DATA / "leishman_beddoes1989_naca0012_constants.csv", delimiter=",",
                         names=True, skip_header=1)
    columns = []
    for r in rows:
        cna = math.degrees(float(r["cn_alpha_per_deg"]))
        a0, a1 = float(r["alpha0_deg"]), float(r["alpha1_deg"])
        s1, s2 = float(r["s1_deg"]), float(r["s2_deg"])

        def forward(alpha_deg, r=r, cna=cna, a0=a0, a1=a1, s1=s1, s2=s2):
            xd = alpha_deg - a0
            ax = np.abs(xd)
            f = np.where(ax <= a1, 1 - 0.3 * np.exp((np.minimum(ax, a1) - a1) / s1),
                         0.04 + 0.66 * np.exp((a1 - np.maximum(ax, a1)) / s2))
            x, alpha = np.radians(xd), np.radians(alpha_deg)
            cn = cna * x * kirchhoff_factor(f)
            cc = float(r["eta"]) * cna * x * x * np.sqrt(f)
            cm = float(r["cm0"]) + (float(r["k0"]) + float(r["k1"]) * (1 - f)
                                    + float(r["k2"]) * np.sin(np.pi * f * f)) * cn
            w = np.clip((ax - 25.0) / 20.0, 0.0, 1.0)
            w = w * w * (3 - 2 * w)  # to a flat plate between 25 and 45 deg
            plate = 2.0 * np.sin(x)
            cn = (1 - w) * cn + w * plate
            cc = (1 - w) * cc
            cm = (1 - w) * cm - w * 0.25 * plate * np.cos(x)
            return (cn * np.cos(alpha) + cc * np.sin(alpha),
                    float(r["cd0"]) + cn * np.sin(alpha) - cc * np.cos(alpha), cm)

        columns.append(_mirrored(forward, ANGLES))
    return _table("NACA 0012 (L-B 1989 static fit)", columns, rows["mach"])


# --------------------------------------------------------------------------------------
# rotor set-up (model rotor, as tests/validation/test_unsteady_rotor.py)
# --------------------------------------------------------------------------------------


def _rotor(airfoil, root_cutout=None):
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    kw = dict(blades=4, chord=case.rotor.chord, lock_number=6.5, tip_mach=0.27,
              reference_pitch=np.deg2rad(8), n_modes=8, aero=QuasiSteady(airfoil=airfoil))
    if root_cutout is not None:
        kw["aero_start"] = root_cutout * blade.radius
    kinds = build_rotor(blade, **kw).modes.kinds
    return build_rotor(blade, mode_selection=select_modes(kinds), **kw)


def _condition(rotor, mu, collective_deg=8.0):
    controls = Controls(np.deg2rad(collective_deg), np.deg2rad(1), np.deg2rad(-3))
    alpha = np.deg2rad(3) if mu > 0 else 0.0
    return controls, Flight(mu, alpha, Drees().distribution(0.08 * rotor.solidity, mu, alpha))


# --------------------------------------------------------------------------------------
# tests
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("airfoil", [thin_airfoil(), naca0012()], ids=["thin", "naca0012"])
def test_an_airfoil_without_stall_is_refused(airfoil):
    with pytest.raises(InputError) as err:
        UnsteadyAero(LeishmanBeddoes(airfoil=airfoil), stall=StallConstants())
    assert err.value.field == "unsteady.model.airfoil"
    assert err.value.value == "AnalyticAirfoil"
    assert "stalls" in err.value.allowed and "C81" in err.value.allowed


def test_the_presets_analytic_airfoil_is_refused_by_the_option():
    rotor = _rotor(naca0012())
    with pytest.raises(InputError, match=r"unsteady\.model\.airfoil"):
        dynamic_stall_option(rotor)


def test_quasi_static_increments_give_the_static_table():
    airfoil = stalled_naca0012()
    aero = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil), stall=StallConstants())
    tables = aero.tables
    mach = 0.3  # a table Mach number of both the C81 table and the stall tables
    x = np.radians(np.arange(-30.0, 30.01, 0.5))
    cna = float(airfoil.lift_slope(mach))
    a0 = float(airfoil.zero_lift_angle(mach))
    f = tables.lookup(tables.separation_point, mach, x)
    quasi_static = StallHistory(cna * x, f, x, np.zeros_like(x), np.zeros_like(x))
    d_cl, d_cm, d_cd = stall_increments(tables, quasi_static, cna * x, x, x, x + a0, cna,
                                        airfoil.aerodynamic_centre(mach), mach,
                                        np.zeros(x.shape, bool))
    cl, _, cm = airfoil.coefficients(x + a0, mach)
    lever = 0.25 - float(airfoil.aerodynamic_centre(mach))
    cm_linear = float(airfoil.moment_at_zero_lift(mach)) + lever * cna * x
    # the tables are the airfoil's own curves at these nodes (inversion exact where
    # 0 < f < 1, residuals elsewhere): round-off
    np.testing.assert_allclose(cna * x + d_cl, cl, atol=1e-12)
    np.testing.assert_allclose(cm_linear + d_cm, cm, atol=1e-12)
    np.testing.assert_allclose(d_cd, 0.0, atol=1e-15)
    assert np.abs(d_cl).max() > 0.3  # the table does stall in this range


def test_periodic_march_settles_and_is_a_fixed_point():
    tables = UnsteadyAero(LeishmanBeddoes(airfoil=stalled_naca0012()),
                          stall=StallConstants()).tables
    n = 72
    psi = np.arange(n) * 2 * np.pi / n
    cna = 6.47
    # a section pitching 12 +- 8 deg once per rev at U = 0.6, c = 0.06 (k = 0.05)
    alpha = np.radians(12.0 + 8.0 * np.sin(psi))[:, None] * np.ones((1, 3))
    alpha[:, 1] *= 0.5  # attached: 6 +- 4 deg
    kw = dict(potential_normal_force=cna * alpha, circulatory_normal_force=cna * alpha,
              lift_slope=cna, mach=0.3, speed=0.6, chord=0.06,
              reversed_flow=np.zeros(alpha.shape, bool))
    hist = periodic_stall(tables, **kw, tol=1e-12)
    assert 2 <= hist.revolutions <= 6 and hist.change <= 1e-12
    assert hist.separation_point[:, 0].min() < 0.3  # stalls
    assert np.abs(hist.vortex_lift[:, 0]).max() > 0.05  # and sheds a vortex (0.088)
    # twice the period marched from rest gives the same last period
    twice = {k: (np.concatenate([v, v]) if isinstance(v, np.ndarray) and v.ndim == 2 else v)
             for k, v in kw.items()}
    again = periodic_stall(tables, **twice, period=4 * np.pi, tol=1e-12)
    np.testing.assert_allclose(again.separation_point[n:], hist.separation_point, atol=1e-10)
    np.testing.assert_allclose(again.vortex_lift[n:], hist.vortex_lift, atol=1e-10)


@pytest.fixture(scope="module")
def forward_flight():
    airfoil = linear_to(12.0)
    rotor = _rotor(airfoil)
    controls, flight = _condition(rotor, 0.3)
    eq = periodic_equilibrium(rotor, controls, flight)
    return rotor, airfoil, controls, flight, eq


def test_attached_sections_carry_the_attached_loads(forward_flight):
    rotor, airfoil, controls, flight, eq = forward_flight
    lb = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil))
    ds = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil), stall=StallConstants())
    psi = np.arange(lb.grid) * 2 * np.pi / lb.grid
    r, rd = eq.response.evaluate(psi)
    att = unsteady_loads(rotor, lb, controls, flight, psi, r, rd, periodic_states)
    sta = unsteady_loads(rotor, ds, controls, flight, psi, r, rd, periodic_states,
                         stall=stall_march(ds))
    hist = sta.stall
    assert hist is not None and hist.change <= ds.stall_tol
    # attached at every azimuth (ne, ng): f'' = 1 and no vortex, and the static flow at
    # the three-quarter-chord angle attached too (the table is linear to 12 deg), so
    # that the airfoil's drag there carries no static separation
    a34 = np.degrees(np.abs(att.sections.alpha_effective))
    static = np.all((a34 <= 12.0) | (a34 >= 168.0), axis=0)
    attached = hist.attached & static
    assert 0 < attached.sum() < attached.size  # both kinds present at mu = 0.3
    for name in ("lift", "drag", "moment", "force_rotating"):
        a, b = getattr(att.sections, name), getattr(sta.sections, name)
        diff = np.abs(a - b)[:, attached]
        assert diff.max() <= 1e-14 * max(1.0, np.abs(a).max()), (name, diff.max())
        assert np.abs(a - b)[:, ~attached].max() > 1e-6  # the stalled ones differ
    # the attached states are the same exact periodic solution
    np.testing.assert_array_equal(att.states, sta.states)


def test_attached_everywhere_gives_the_attached_floquet_result():
    # stall only beyond 35 deg and no leading-edge separation: hover (collective only)
    # stays attached outboard of a 20 % root cut-out (the two innermost Gauss points,
    # alpha = -66 and -49 deg, separate, and carry no loads)
    airfoil = linear_to(35.0)
    rotor = _rotor(airfoil, root_cutout=0.2)
    controls = Controls(np.deg2rad(8.0))
    flight = Flight(0.0, 0.0, Drees().distribution(0.08 * rotor.solidity, 0.0, 0.0))
    eq = periodic_equilibrium(rotor, controls, flight)
    lb = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil))
    ds = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil), stall=NO_LEADING_EDGE_SEPARATION)
    u_lb = unsteady_equilibrium(rotor, lb, controls, flight, quasi_steady=eq)
    u_ds = unsteady_equilibrium(rotor, ds, controls, flight, quasi_steady=eq)
    loaded = rotor.aero_weight > 0
    assert u_ds.stall is not None and u_ds.stall.attached[loaded].all()
    assert not u_ds.stall.attached.all()  # the unloaded root points do separate
    np.testing.assert_array_equal(u_ds.response.nodal, u_lb.response.nodal)
    s_lb = linearize_unsteady(rotor, lb, u_lb, samples=24)
    s_ds = linearize_unsteady(rotor, ds, u_ds, samples=24)
    # the matrices agree to round-off (measured 4.5e-13: the frozen-stall G_x is a
    # central difference, the attached one a forward one, of the same linear map)
    assert np.abs(s_ds.matrices - s_lb.matrices).max() <= 1e-11
    a, b = floquet_stability(s_lb), floquet_stability(s_ds)
    # every structural mode damped by less than 2 /rev (lag 1 measured to 3e-16); the
    # aerodynamic-state roots (``aero k``, numbered by damping) include roots damped by
    # 3-7 /rev (Floquet multipliers 1e-9 to 1e-19, clustered) that the round-off of the
    # matrices moves, renumbering the others, in either analysis alike
    named = [lab for lab, d in zip(a.labels, a.damping, strict=True)
             if "#" not in lab and not lab.startswith(AERO_LABEL) and d < 2.0]
    assert {"lag 1", "lag 2", "flap 1", "torsion 2"} <= set(named)
    for lab in named:
        i, j = a.index(lab), b.index(lab)
        assert abs(a.damping[i] - b.damping[j]) <= 1e-12, lab
        assert abs(a.frequency[i] - b.frequency[j]) <= 1e-12, lab


def test_tangent_jacobian_with_frozen_stall_matches_residual_differences(forward_flight):
    rotor, _, controls, flight, _ = forward_flight
    airfoil = stalled_naca0012()
    rotor = _rotor(airfoil)
    ds = UnsteadyAero(LeishmanBeddoes(airfoil=airfoil), stall=StallConstants())
    psi = np.arange(8) * 2 * np.pi / 8
    rng = np.random.default_rng(5)
    r = rng.normal(scale=0.01, size=(8, rotor.n_modes))
    rd = rng.normal(scale=0.01, size=(8, rotor.n_modes))
    # stall states of a periodic motion, frozen at these instants
    grid = np.arange(72) * 2 * np.pi / 72
    rr, rrd = np.repeat(r, 9, axis=0), np.repeat(rd, 9, axis=0)
    ev = unsteady_loads(rotor, ds, controls, flight, grid, rr, rrd, periodic_states,
                        stall=stall_march(ds))
    idx = np.arange(8) * 9
    hist, x = ev.stall.take(idx), ev.states[idx]
    assert hist.separation_point.min() < 0.9  # separated somewhere
    tan = unsteady_jacobian(rotor, ds, controls, flight, psi, r, rd, x, stall=hist)
    ref = unsteady_jacobian(rotor, ds, controls, flight, psi, r, rd, x, tangent=False,
                            stall=hist)
    for name, a, b in zip(("K", "C", "G_x", "B_r", "B_rd", "p"), tan, ref, strict=True):
        scale = np.abs(b).max()
        # forward differences of step 1e-7 on both sides, as the attached-flow check
        assert np.abs(a - b).max() <= 1e-4 * scale, (name, np.abs(a - b).max(), scale)


# --------------------------------------------------------------------------------------
# lag damping with dynamic stall (measured; a regression pin, not a validation)
# --------------------------------------------------------------------------------------


def _preset_rotor(preset, airfoil):
    from rotorelastic.config.build import build_rotor_model
    from rotorelastic.config.vehicle import build_vehicle

    case = load_case_data({"preset": preset})
    qs = QuasiSteady(airfoil=airfoil)
    kinds = build_rotor_model(case, n_modes=8, aero=qs).modes.kinds
    rotor = build_rotor_model(case, n_modes=8, mode_selection=select_modes(kinds), aero=qs)
    return rotor, build_vehicle(case)


# (C_T/sigma) -> lag damping (per rev) QS, attached LB, dynamic stall; model rotor preset
# (baseline layup) with the stalled NACA 0012 table, propulsive trim at mu = 0.35, each
# trim carrying its own loads. Measured by this package (docs/theory/dynamic-stall-rotor.md
# has the values of the first run), pinned against unnoticed change; no external source
# gives them. The LB and dynamic-stall pins are of the chord-step iteration
# (``trim.unsteady``): within 4.4e-8 /rev of the fixed points solved to 1e-10 rad (the
# trims per correction that gave the first pins: within 2.0e-7).
MODEL_ROTOR_LAG = {
    0.08: (0.028673122267088052, 0.027277949342367745, 0.04137934621255794),
    0.10: (0.032204793469194457, 0.03056068058908173, 0.041100654151741405),
}


@pytest.mark.slow
@pytest.mark.parametrize("ct_sigma", sorted(MODEL_ROTOR_LAG))
def test_model_rotor_lag_damping_with_dynamic_stall(ct_sigma):
    from rotorelastic.models import FlightCondition, Models
    from rotorelastic.stability import analyse
    from rotorelastic.trim import PropulsiveTrim, trim

    rotor, vehicle = _preset_rotor("model_rotor", stalled_naca0012())
    target = PropulsiveTrim(vehicle)
    condition = FlightCondition(0.35, ct_sigma)
    qs = trim(rotor, condition, target).equilibrium
    lag_qs = analyse(rotor, qs, Models()).lag_damping
    ut = trim(rotor, condition, target, Models(aero="unsteady"))
    lag_lb = analyse(rotor, ut).lag_damping
    dt = trim(rotor, condition, target, Models(aero="dynamic-stall"))
    p = analyse(rotor, dt)
    res, ueq = p.result, p.equilibrium
    assert ueq.stall is not None and ueq.stall.revolutions <= 6
    assert dt.outer.iterations <= 20  # measured 17 and 16 chord steps
    # the iteration stops at chord steps of 2.5e-7 rad (trim.unsteady.SETTLE); the pins
    # are of the same path, reproducible to round-off
    for got, pinned in zip((lag_qs, lag_lb, res.lag_damping), MODEL_ROTOR_LAG[ct_sigma],
                           strict=True):
        assert got == pytest.approx(pinned, abs=1e-8)
    # dynamic stall raises the lag damping above both (by 44 % / 28 % of QS)
    assert res.lag_damping > max(lag_qs, lag_lb)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "full-scale preset with the stalled NACA 0012 table (Mach rows to 0.8), mu = 0.35, "
    "C_T/sigma = 0.08: the quasi-steady trim needs 18.7 deg collective (lag damping "
    "0.0199 /rev), as the table's L-B 1989 fit stalls at 5.6 / 0.7 deg from zero lift at "
    "M = 0.7 / 0.8 and the advancing tip is at M ~ 0.94; the LB and dynamic-stall trims do "
    "not settle (chord steps of 0.06-0.18 rad: the LB iterate's Mach number passes 1, the "
    "dynamic-stall collective 25 deg; trims per correction did not settle in 30, last "
    "change 5.1e-4 and 7.6e-3 rad); at 0.10 the quasi-steady trim itself leaves the +-25 "
    "deg collective"))
def test_full_scale_dynamic_stall_trim_with_the_full_mach_table():
    from rotorelastic.errors import SolutionError
    from rotorelastic.models import FlightCondition, Models
    from rotorelastic.trim import PropulsiveTrim, trim

    rotor, vehicle = _preset_rotor("fullscale_rotor", stalled_naca0012())
    try:
        trim(rotor, FlightCondition(0.35, 0.08), PropulsiveTrim(vehicle),
             Models(aero="dynamic-stall"))
    except SolutionError as err:
        pytest.fail(f"did not settle: {err}")
