"""The air of a flight condition: the ISA (``aero.atmosphere``) and the Lock number and tip
Mach number a case derives from it (``flight.density``, ``flight.altitude``,
``flight.temperature``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorelastic.aero.atmosphere import standard_atmosphere
from rotorelastic.config import build_rotor_model, load_case_data
from rotorelastic.constants import GAS_CONSTANT_AIR, HEAT_CAPACITY_RATIO_AIR
from rotorelastic.errors import InputError

ALTITUDES = [-500.0, 0.0, 1000.0, 3000.0, 5000.0, 8000.0, 11000.0, 15000.0, 20000.0]


def test_standard_atmosphere_against_the_icao_table():
    """ICAO standard atmosphere (Doc 7488; US Standard Atmosphere 1976 below 32 km), at
    geopotential altitudes 0 and 11 km (geometric 11 019 m): sea level 288.15 K,
    101 325 Pa, 1.2250 kg/m^3, 340.29 m/s; the tropopause 216.65 K, 22 632 Pa,
    0.36392 kg/m^3, 295.07 m/s."""
    sea = standard_atmosphere(0.0)
    assert (sea.temperature, sea.pressure) == (288.15, 101325.0)
    assert sea.density == pytest.approx(1.2250, rel=1e-4)
    assert sea.speed_of_sound == pytest.approx(340.29, rel=2e-5)
    top = standard_atmosphere(6356766.0 * 11000.0 / (6356766.0 - 11000.0))
    assert top.temperature == pytest.approx(216.65, rel=1e-12)
    assert top.pressure == pytest.approx(22632.0, rel=1e-4)
    assert top.density == pytest.approx(0.36392, rel=1e-4)
    assert top.speed_of_sound == pytest.approx(295.07, rel=2e-5)


@pytest.mark.parametrize("altitude", ALTITUDES)
def test_standard_atmosphere_against_a_peer(altitude):
    """Peer: the ``ambiance`` package (ICAO 1993 standard atmosphere), geometric altitude.
    Measured: equal to round-off in the troposphere, 1.8e-6 above it and 2.6e-7 at -500 m
    (the peer's layer constants are rounded)."""
    ambiance = pytest.importorskip("ambiance", reason="peer ISA package not installed")
    peer = ambiance.Atmosphere(altitude)
    ours = standard_atmosphere(altitude)
    np.testing.assert_allclose(
        [ours.density, ours.pressure, ours.temperature, ours.speed_of_sound],
        [peer.density[0], peer.pressure[0], peer.temperature[0], peer.speed_of_sound[0]],
        rtol=1e-5)


def test_the_lock_number_of_the_presets_is_their_blades_in_sea_level_air():
    """The presets state their Lock numbers as rho a c R^4 / I_b of their own blade in
    sea-level air (docs/presets.md): derived here from the blade's flap inertia, the
    UH-60A's 6.888 (its table's I_b = 2403 kg m^2) and the full-scale rotor's 7.0 come
    back to 0.01 %."""
    for preset, stated in (("uh60a", 6.888), ("fullscale_rotor", 7.0)):
        derived = build_rotor_model(load_case_data(
            {"preset": preset, "rotor": {"lock_number": None}})).lock_number
        assert derived == pytest.approx(stated, rel=1e-4), preset


def test_altitude_and_temperature_set_the_lock_number_and_tip_mach():
    base = {"preset": "model_rotor", "rotor": {"lock_number": None}}
    sea = build_rotor_model(load_case_data(base))
    hot_high = build_rotor_model(load_case_data(
        {**base, "flight": {"ct_sigma": 0.08, "altitude": "3000 m", "temperature": "35 degC"}}))
    air = standard_atmosphere(3000.0, 308.15)
    assert hot_high.lock_number == pytest.approx(sea.lock_number * air.density / 1.225,
                                                 rel=1e-12)
    tip_speed = 660 * 2 * math.pi / 60 * 52.8 * 0.0254
    a = math.sqrt(HEAT_CAPACITY_RATIO_AIR * GAS_CONSTANT_AIR * 308.15)
    assert 1.0 / hot_high.speed_of_sound == pytest.approx(tip_speed / a, rel=1e-12)
    dense = build_rotor_model(load_case_data(
        {**base, "flight": {"ct_sigma": 0.08, "density": "1.0 kg/m^3"}}))
    assert dense.lock_number == pytest.approx(sea.lock_number / 1.225, rel=1e-12)


def test_a_lock_number_that_contradicts_the_air_is_refused():
    """The model rotor's stated 6.5 is its blade's in sea-level air to 1.5 % (6.40 from the
    designed box): given with an altitude of 3000 m (where the air gives 4.75) it is
    refused, naming both."""
    case = load_case_data({"preset": "model_rotor",
                           "flight": {"ct_sigma": 0.08, "altitude": "3000 m"}})
    with pytest.raises(InputError, match=r"rotor\.lock_number.*4\.75"):
        build_rotor_model(case)
    with pytest.raises(InputError, match=r"flight\.altitude"):
        load_case_data({"preset": "model_rotor", "flight": {"ct_sigma": 0.08,
                                                            "altitude": "30 km"}})
