"""Control-system stiffness: the pitch bearing as a torsional spring at the blade root
(``blade.root.pitch_bearing``, ``beam.RootHinge.pitch_stiffness``)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from rotorelastic.beam import Blade, RootHinge
from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.models import FlightCondition
from rotorelastic.modes import ModeKind, fan_plot
from rotorelastic.section import ShearModel
from rotorelastic.section.properties import SectionMass, SectionProperties
from rotorelastic.stability import analyse
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, trim

GJ, LENGTH, MASS, I_FLAP, I_LAG = 1e4, 5.0, 5.0, 1e-4, 2e-2


def _torsion_hz(kappa: float | None, n_elements: int = 16) -> np.ndarray:
    section = SectionProperties.from_engineering(
        axial=1e10, torsion=GJ, flap=1e6, lag=1e7,
        mass=SectionMass(MASS, inertia_flap=I_FLAP, inertia_lag=I_LAG))
    root = None if kappa is None else RootHinge(False, False, pitch_stiffness=kappa * GJ / LENGTH)
    blade = Blade(radius=LENGTH, rotor_speed=30.0, sections=section, n_elements=n_elements,
                  root=root)
    fan = fan_plot(blade, [0.0], n_modes=12)
    return np.array([f for f, k in zip(fan.frequency_hz[0], fan.kinds[0], strict=True)
                     if k is ModeKind.TORSION][:2])


@pytest.mark.parametrize("kappa", [0.5, 1.0, 5.0])
def test_torsion_frequencies_on_a_torsion_spring_are_exact(kappa):
    """Exact solution: a uniform shaft, free at the tip, on a torsional spring k at the
    root: GJ phi'' + I_p omega^2 phi = 0, phi'(L) = 0, GJ phi'(0) = k phi(0), so
    phi = cos(beta (L - x)) with beta L tan(beta L) = k L / GJ = kappa and
    omega = beta sqrt(GJ / I_p) (nonrotating). 16 elements: the first two torsion
    frequencies within 2.2e-8 and 2.2e-6 (measured; 8 elements: 3.5e-7 and 3.5e-5, the
    element's fourth-order convergence)."""
    roots = [brentq(lambda b: b * np.tan(b) - kappa, (n - 1) * np.pi + 1e-9,
                    (n - 0.5) * np.pi - 1e-9) for n in (1, 2)]
    exact = np.array(roots) / LENGTH * np.sqrt(GJ / (I_FLAP + I_LAG)) / (2 * np.pi)
    ours = _torsion_hz(kappa)
    np.testing.assert_allclose(ours[0], exact[0], rtol=2e-7)
    np.testing.assert_allclose(ours[1], exact[1], rtol=2e-5)
    # the spring lowers the clamped frequencies ((2n - 1) pi / 2)
    assert np.all(ours < _torsion_hz(None))


def _hover(case_data):
    case = load_case_data(case_data)
    rotor = stability_rotor(case, ShearModel(case.shear))
    return analyse(rotor, trim(rotor, FlightCondition(0.0, 0.08),
                               PropulsiveTrim(build_vehicle(case)))).result


def _with_bearing(stiffness):
    return {"preset": "model_rotor", "blade": {"root": {
        "flap_hinge": False, "lag_hinge": False,
        "pitch_bearing": {"stiffness": stiffness}}}}


@pytest.mark.slow
def test_a_stiff_pitch_link_gives_the_clamped_rotor():
    """The model rotor in hover (C_T/sigma = 0.08): every mode's damping and frequency
    with a pitch link of 1e7 and 1e8 N m/rad differ from the clamped root's in proportion
    to the spring's compliance (measured: 7.94e-7 and 7.94e-8 /rev in damping, 1.08e-5 and
    1.08e-6 /rev in frequency; GJ / L of the blade is about 8 N m/rad)."""
    clamped = _hover({"preset": "model_rotor"})
    diffs = []
    for k in ("1e7 N*m/rad", "1e8 N*m/rad"):
        r = _hover(_with_bearing(k))
        assert r.labels == clamped.labels
        diffs.append((np.abs(r.damping - clamped.damping).max(),
                      np.abs(r.frequency - clamped.frequency).max()))
    (d7, f7), (d8, f8) = diffs
    assert d7 / d8 == pytest.approx(10.0, rel=0.01)
    assert f7 / f8 == pytest.approx(10.0, rel=0.01)
    assert d8 < 1e-7 and f8 < 2e-6


def test_bearing_stiffness_and_place_are_checked():
    with pytest.raises(InputError, match="stiffness"):
        load_case_data(_with_bearing("0 N*m/rad"))
    data = _with_bearing("1e4 N*m/rad")
    data["blade"]["root"]["pitch_bearing"]["radius"] = "10 in"
    with pytest.raises(InputError, match=r"blade\.root\.pitch_bearing\.radius.*outboard"):
        from rotorelastic.config import build_blade
        build_blade(load_case_data(data))
    with pytest.raises(InputError, match="pitch bearing"):
        RootHinge(False, False)
    with pytest.raises(InputError, match="pitch_bearing"):
        RootHinge(pitch_stiffness=-1.0)
