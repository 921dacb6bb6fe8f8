"""International Standard Atmosphere (ISO 2533), troposphere and lower stratosphere."""

from __future__ import annotations

import math

#: Sea-level temperature (K), pressure (Pa), lapse rate (K/m), gas constant (J/(kg K)), gravity (m/s^2).
T0, P0, LAPSE, R_AIR, G0, GAMMA = 288.15, 101325.0, 0.0065, 287.05287, 9.80665, 1.4
TROPOPAUSE = 11000.0


def isa(altitude: float) -> tuple[float, float, float]:
    """Return (temperature K, pressure Pa, density kg/m^3) at a geopotential altitude in m (<= 20 km)."""
    if altitude <= TROPOPAUSE:
        t = T0 - LAPSE * altitude
        p = P0 * (t / T0) ** (G0 / (LAPSE * R_AIR))
    else:
        t = T0 - LAPSE * TROPOPAUSE
        p11 = P0 * (t / T0) ** (G0 / (LAPSE * R_AIR))
        p = p11 * math.exp(-G0 * (altitude - TROPOPAUSE) / (R_AIR * t))
    return t, p, p / (R_AIR * t)


def density(altitude: float) -> float:
    """ISA air density in kg/m^3 at ``altitude`` m."""
    return isa(altitude)[2]


def speed_of_sound(altitude: float) -> float:
    """ISA speed of sound in m/s at ``altitude`` m."""
    return math.sqrt(GAMMA * R_AIR * isa(altitude)[0])
