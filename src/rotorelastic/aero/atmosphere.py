"""The air of a flight condition: the International Standard Atmosphere.

Density, pressure, temperature and speed of sound at an altitude above mean sea level
(ISO 2533: the geometric altitude z turned into the geopotential H = r z / (r + z);
troposphere to H = 11 km, isothermal above, to 20 km), optionally at another temperature than the
standard one (the pressure of the altitude, the density of the gas law at that
temperature: a hot or cold day at the same pressure altitude). The constants are in
``rotorelastic.constants``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rotorelastic.constants import (
    GAS_CONSTANT_AIR,
    HEAT_CAPACITY_RATIO_AIR,
    ISA_EARTH_RADIUS,
    ISA_LAPSE_RATE,
    ISA_SEA_LEVEL_PRESSURE,
    ISA_SEA_LEVEL_TEMPERATURE,
    ISA_TOP,
    ISA_TROPOPAUSE,
    STANDARD_GRAVITY,
)
from rotorelastic.errors import InputError


@dataclass(frozen=True)
class Air:
    """The air of a condition (SI)."""

    density: float
    temperature: float
    pressure: float

    @property
    def speed_of_sound(self) -> float:
        return math.sqrt(HEAT_CAPACITY_RATIO_AIR * GAS_CONSTANT_AIR * self.temperature)


def standard_atmosphere(altitude: float, temperature: float | None = None) -> Air:
    """The ISA at a geometric ``altitude`` (m, -500 m to 20 km); with ``temperature`` (K)
    the pressure of that altitude at that temperature instead of the standard one."""
    z = float(altitude)
    if not (math.isfinite(z) and -500.0 <= z <= ISA_TOP):
        raise InputError("altitude", altitude, f"-500 m <= altitude <= {ISA_TOP:g} m (ISA)")
    h = ISA_EARTH_RADIUS * z / (ISA_EARTH_RADIUS + z)  # geopotential
    t11 = ISA_SEA_LEVEL_TEMPERATURE - ISA_LAPSE_RATE * ISA_TROPOPAUSE
    exponent = STANDARD_GRAVITY / (GAS_CONSTANT_AIR * ISA_LAPSE_RATE)
    if h <= ISA_TROPOPAUSE:
        t_std = ISA_SEA_LEVEL_TEMPERATURE - ISA_LAPSE_RATE * h
        p = ISA_SEA_LEVEL_PRESSURE * (t_std / ISA_SEA_LEVEL_TEMPERATURE) ** exponent
    else:
        t_std = t11
        p11 = ISA_SEA_LEVEL_PRESSURE * (t11 / ISA_SEA_LEVEL_TEMPERATURE) ** exponent
        p = p11 * math.exp(-STANDARD_GRAVITY * (h - ISA_TROPOPAUSE) / (GAS_CONSTANT_AIR * t11))
    t = t_std if temperature is None else float(temperature)
    if not (math.isfinite(t) and 150.0 <= t <= 350.0):
        raise InputError("temperature", temperature, "150 K <= T <= 350 K")
    return Air(density=p / (GAS_CONSTANT_AIR * t), temperature=t, pressure=p)


__all__ = ["Air", "standard_atmosphere"]
