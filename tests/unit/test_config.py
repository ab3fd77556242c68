"""Units at the edge, presets, and sections given as properties or as a matrix."""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import (
    build_section,
    load_case_data,
    parse_quantity,
    preset_layups,
    preset_materials,
)
from rotorelastic.errors import InputError
from rotorelastic.section import ShearModel


@pytest.mark.parametrize(
    ("text", "dimension", "si"),
    [
        ("52.8 in", "length", 1.34112),
        ("0.00866 slug/ft", "mass_per_length", 0.00866 * 14.5939029372 / 0.3048),
        ("20.59e6 psi", "modulus", 20.59e6 * 6894.757293168),
        ("141.9 GPa", "modulus", 141.9e9),
        ("660 rpm", "angular_velocity", 660 * 2 * np.pi / 60),
        ("-5 deg", "angle", -5 * np.pi / 180),
    ],
)
def test_units_of_the_paper(text, dimension, si):
    assert parse_quantity(text, dimension, "f") == pytest.approx(si, rel=1e-9)


def test_presets_are_complete():
    mat = preset_materials()["AS4/3501-6"]
    assert (mat.E1, mat.E2, mat.G12, mat.nu12) == pytest.approx((141.9e9, 9.78e9, 6.0e9, 0.42))
    names = set(preset_layups())
    assert {
        "baseline",
        "symmetric_a",
        "symmetric_b",
        "symmetric_c",
        "symmetric_d",
        "antisymmetric_a",
        "antisymmetric_b",
        "fullscale_baseline",
        "fullscale_negative_pitch_lag",
    } <= names
    case = load_case_data({"preset": "model_rotor"})
    assert case.rotor.blades == 4
    assert case.rotor.radius == pytest.approx(1.34112)
    assert case.rotor.hub_length / case.rotor.radius == pytest.approx(0.015)
    assert case.rotor.precone == pytest.approx(np.deg2rad(-5))
    assert case.flight.ct_sigma == 0.08


def test_engineering_section():
    case = load_case_data(
        {
            "shear": "kim",
            "section": {
                "type": "properties",
                "axial": "3.6e6 N",
                "torsion": "4.8 N*m^2",
                "flap": "21.7 N*m^2",
                "lag": "142 N*m^2",
                "shear_chordwise": "2.2e5 N",
                "shear_flapwise": "6.5e4 N",
                "shear_correction": [0.9, 0.5],
                "couplings": {"torsion/bending_lag": -3.0},
                "mass_per_length": "0.41 kg/m",
            },
        }
    )
    props = build_section(case).properties
    assert props.stiffness[2, 2] == pytest.approx(0.5 * 6.5e4)
    assert props.stiffness[3, 5] == pytest.approx(-3.0)
    rigid = load_case_data(
        {
            "section": {
                "type": "properties",
                "axial": "3.6e6 N",
                "torsion": "4.8 N*m^2",
                "flap": "21.7 N*m^2",
                "lag": "142 N*m^2",
                "mass_per_length": "0.41 kg/m",
            }
        }
    )
    assert build_section(rigid).properties.shear_model is ShearModel.NONE


def test_matrix_section_from_another_tool():
    """A VABS-ordered matrix with its flap-curvature sign convention maps onto ours."""
    k = np.diag([1e7, 1e5, 5e4, 50.0, 80.0, 300.0])
    k[3, 4] = k[4, 3] = 20.0  # VABS torsion-bending2 coupling
    case = load_case_data(
        {
            "section": {
                "type": "matrix",
                "matrix": k.tolist(),
                "signs": [1, 1, 1, 1, -1, 1],
                "mass_per_length": "1 kg/m",
            }
        }
    )
    props = build_section(case).properties
    assert props.shear_model is ShearModel.UNITY
    assert props.stiffness[3, 4] == pytest.approx(-20.0)
    with pytest.raises(InputError, match="positive definite"):
        bad = k.copy()
        bad[3, 4] = bad[4, 3] = 100.0
        build_section(
            load_case_data(
                {"section": {"type": "matrix", "matrix": bad.tolist(), "mass_per_length": "1 kg/m"}}
            )
        )


def test_unknown_preset_lists_known():
    with pytest.raises(InputError, match="model_rotor"):
        load_case_data({"preset": "bo105x"})


def test_solidity_is_derived_and_a_given_one_is_checked():
    """rotor.solidity is N c / (pi R); a value given is used only as a check (1 %)."""
    import math

    case = load_case_data({"preset": "model_rotor"})
    r = case.rotor
    assert r.derived_solidity == pytest.approx(4 * 3.70 / (math.pi * 52.8), rel=1e-12)
    assert r.solidity == 0.089  # the seed's Table 1, within 0.25 % of the derived 0.0892
    for value in (0.3, 0.088):
        with pytest.raises(InputError, match=r"rotor\.solidity.*0\.08922"):
            load_case_data({"preset": "model_rotor", "rotor": {"solidity": value}})
    omitted = load_case_data({"preset": "model_rotor", "rotor": {"solidity": None}})
    assert omitted.rotor.solidity is None
    assert omitted.rotor.derived_solidity == r.derived_solidity
