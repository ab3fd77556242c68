"""An OpenFAST AeroDyn airfoil polar read as a station airfoil: the IEA 15-MW reference
turbine's polar 10, against the constants its authors derived from the same table.

Source: ``IEA-15-240-RWT_AeroDyn15_Polar_10.dat`` of the IEA Wind 15-MW reference
turbine (github.com/IEAWindTask37/IEA-15-240-RWT, ``OpenFAST/IEA-15-240-RWT/Airfoils``,
commit 6b3fd8a, Apache License 2.0; tests/data/bladefiles/README.md). Its unsteady block
carries the zero-lift angle alpha0 = -3.287810 deg, the zero-lift drag Cd0 = 0.028135,
the moment Cm0 = -0.079152 and the normal-force slope C_nalpha = 7.806922 /rad that the
file's authors fitted to the table; this package derives its own attached-flow
properties from the table (``aero.airfoil.C81Airfoil``) and must find them.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rotorelastic.aero import is_aerodyn_polar, parse_aerodyn_polar
from rotorelastic.errors import InputError

POLAR = (Path(__file__).parents[1] / "data" / "bladefiles"
         / "IEA-15-240-RWT_AeroDyn15_Polar_10.dat")


@pytest.fixture(scope="module")
def airfoil():
    text = POLAR.read_text()
    assert is_aerodyn_polar(text)
    return parse_aerodyn_polar(text, POLAR.name)


def test_the_table_is_read_as_written(airfoil):
    """Rows of the file (alpha 10 deg, -90 deg) come back exactly, at any Mach number
    (AeroDyn polars have none)."""
    for alpha, row in ((10.0, (1.73707742633230, 3.47198896745367e-2, -1.49138513421047e-1)),
                       (-90.0, (-7.15992653640702e-07, 1.29650319774748, 3.68470767829588e-1))):
        for mach in (0.0, 0.5):
            np.testing.assert_allclose(airfoil.coefficients(math.radians(alpha), mach), row,
                                       rtol=1e-12, atol=1e-15)


def test_attached_flow_properties_match_the_files_own_constants(airfoil):
    """Zero-lift angle, moment and drag at zero lift as the file's unsteady block gives
    them; the lift slope within 1 % of its C_nalpha (a normal-force slope: it carries the
    drag's projection, c_n = c_l cos a + c_d sin a, so it is not the lift slope exactly;
    measured 0.42 % apart)."""
    alpha0 = float(airfoil.zero_lift_angle(0.0))
    assert math.degrees(alpha0) == pytest.approx(-3.287810, abs=1e-5)
    assert float(airfoil.moment_at_zero_lift(0.0)) == pytest.approx(-0.079152, abs=1e-6)
    assert float(airfoil.coefficients(alpha0, 0.0)[1]) == pytest.approx(0.028135, abs=1e-5)
    assert float(airfoil.lift_slope(0.0)) == pytest.approx(7.806922, rel=1e-2)


def test_a_polar_with_several_tables_is_refused(tmp_path):
    text = POLAR.read_text().replace("1                        NumTabs",
                                     "2                        NumTabs")
    with pytest.raises(InputError) as excinfo:
        parse_aerodyn_polar(text, "two.dat")
    assert "NumTabs" in excinfo.value.field and excinfo.value.value == 2


def test_the_polar_is_a_station_airfoil_of_a_case(tmp_path):
    """``blade.airfoil: <polar file>`` in a case (told from a C81 table by its NumAlf
    line): the rotor's quasi-steady loads use it."""
    import shutil

    import yaml

    from rotorelastic.config import build_rotor_model, load_case

    shutil.copy(POLAR, tmp_path / POLAR.name)
    case = tmp_path / "case.yaml"
    case.write_text(yaml.safe_dump({"preset": "model_rotor",
                                    "blade": {"airfoil": POLAR.name}}))
    foil = build_rotor_model(load_case(case)).aero.airfoil  # one airfoil on every station
    read = parse_aerodyn_polar(POLAR.read_text())
    assert float(foil.lift_slope(0.0)) == pytest.approx(float(read.lift_slope(0.0)), rel=1e-12)
    assert float(foil.zero_lift_angle(0.0)) == pytest.approx(float(read.zero_lift_angle(0.0)))
