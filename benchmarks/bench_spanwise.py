"""Speed of the rotating modes of a spanwise blade table (pytest-benchmark).

Run with ``OPENBLAS_NUM_THREADS=1 pytest benchmarks/bench_spanwise.py --benchmark-only``.
The blade has 40 stations of a tapered, twisted shear-rigid section with a tip mass
(piecewise-linear interpolation; the mesh has a node at every station, 39 elements);
the target of the spanwise-blade work is 50 ms for its rotating modes on one core.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.beam import Blade, discretize
from rotorelastic.beam.spanwise import ConcentratedMass, SpanwiseSections
from rotorelastic.modes import rotating_modes
from rotorelastic.section.properties import SectionMass, SectionProperties


def _blade(n_stations: int = 40) -> Blade:
    r = np.linspace(1.5, 63.0, n_stations)
    x = (r - r[0]) / (r[-1] - r[0])
    sections = tuple(
        SectionProperties.from_engineering(
            axial=1e10 * (1 - 0.9 * t), torsion=5e9 * (1 - 0.95 * t) ** 3,
            flap=1.8e10 * (1 - 0.97 * t) ** 3, lag=1.8e10 * (1 - 0.95 * t) ** 3,
            mass=SectionMass(700 * (1 - 0.9 * t), inertia_flap=10 * (1 - 0.9 * t),
                             inertia_lag=40 * (1 - 0.9 * t)),
        )
        for t in x
    )
    return Blade(radius=63.0, rotor_speed=1.267, sections=SpanwiseSections(tuple(r), sections),
                 hub_length=1.5, precone=-0.0436, n_elements=10,
                 twist=tuple(zip(r, np.radians(13.3) * (1 - x), strict=True)),
                 point_masses=(ConcentratedMass(63.0, 50.0),))


@pytest.fixture(scope="module")
def model():
    return discretize(_blade())


def test_rotating_modes_40_station_blade(benchmark, model):
    modes = benchmark(rotating_modes, model, n_modes=8)
    assert modes.frequency.shape == (8,)


def test_discretize_40_station_blade(benchmark):
    blade = _blade()
    out = benchmark(discretize, blade)
    assert out.n_elements == 39


def _station_case(n_elements: int):
    """The model rotor (Table 1, baseline box) as a two-station table of identical boxes,
    meshed with ``n_elements`` elements."""
    from importlib import resources

    import yaml

    from rotorelastic.config import load_case_data

    text = resources.files("rotorelastic.config").joinpath("data", "rotors.yaml").read_text()
    box = yaml.safe_load(text)["model_rotor"]["section"]
    return load_case_data({
        "preset": "model_rotor",
        "blade": {"min_elements": n_elements, "stations": [
            {"radius": "0.792 in", "section": box}, {"radius": "52.8 in", "section": box}]},
    })


@pytest.mark.parametrize("n_elements", [6, 12, 24])
def test_trimmed_stability_point_by_element_count(benchmark, n_elements):
    """How a propulsively trimmed quasi-steady Floquet point (mu = 0.3) grows with the
    number of elements of a spanwise blade (8 modes in every case)."""
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.models import FlightCondition
    from rotorelastic.section import ShearModel
    from rotorelastic.stability import analyse
    from rotorelastic.study.advance import stability_rotor
    from rotorelastic.trim import PropulsiveTrim, trim

    case = _station_case(n_elements)
    rotor = stability_rotor(case, ShearModel(case.shear))
    vehicle = build_vehicle(case)
    point = benchmark.pedantic(
        lambda: analyse(rotor, trim(rotor, FlightCondition(0.3, 0.08), PropulsiveTrim(vehicle))),
        rounds=1, iterations=1)
    benchmark.extra_info["elements"] = n_elements
    benchmark.extra_info["lag_damping_per_rev"] = float(point.lag_damping)
    assert point.trim.converged
