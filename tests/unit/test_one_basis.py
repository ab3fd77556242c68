"""One modal basis for every route: the trim command, the stability command and the API
build the same rotor for the same case, so they report the same trim."""

from __future__ import annotations

import json

import numpy as np

import rotorelastic as rel
from rotorelastic.cli import main
from rotorelastic.modes import ModeKind
from rotorelastic.modes.basis import DEFAULT_BASIS, describe
from rotorelastic.study.advance import stability_rotor

CASE = "examples/forward_flight.yaml"


def test_the_api_rotor_is_the_stability_rotor():
    case = rel.load_case(CASE)
    api, stability = rel.build_rotor_model(case), stability_rotor(case)
    np.testing.assert_array_equal(api.basis, stability.basis)
    assert api.n_modes == DEFAULT_BASIS.total == 8
    assert api.basis_description == "8 rotating modes: 3 flap, 3 lag, 2 torsion"


def test_trim_and_stability_commands_report_the_same_trim(capsys):
    """The same case through ``trim`` and ``stability``: the same controls to the bit
    (they were 8.87 and 9.41 deg of collective when the trim took six modes)."""
    assert main(["trim", CASE, "--mu", "0.2", "--json"]) == 0
    trim = json.loads(capsys.readouterr().out)
    assert main(["stability", CASE, "--mu", "0.2", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)["rows"][0]
    assert trim["basis"] == "8 rotating modes: 3 flap, 3 lag, 2 torsion"
    assert trim["controls"]["collective"] == row["controls_deg"]["collective"]
    assert trim["controls"]["cyclic_cosine"] == row["controls_deg"]["cosine"]
    assert trim["controls"]["cyclic_sine"] == row["controls_deg"]["sine"]


def test_a_basis_asked_for_is_named(capsys):
    assert main(["trim", CASE, "--mu", "0.2", "--modes", "6", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["basis"].startswith("6 rotating modes")


def test_describe_counts_each_kind():
    kinds = [ModeKind.LAG, ModeKind.FLAP, ModeKind.FLAP, ModeKind.TORSION]
    assert describe(kinds) == "4 rotating modes: 2 flap, 1 lag, 1 torsion"


def test_a_blade_without_torsion_modes_fills_the_default_basis():
    """A blade with no polar inertia has no torsion modes: the default basis takes the
    lowest remaining modes in their place (eight coordinates, named); an explicit count
    still refuses."""
    import pytest

    from rotorelastic.errors import InputError
    from rotorelastic.modes.basis import select_modes

    section = {"type": "properties", "axial": "1e7 N", "torsion": "20 N*m^2",
               "flap": "30 N*m^2", "lag": "600 N*m^2", "mass_per_length": "0.4 kg/m"}
    case = rel.load_case_data({"preset": "model_rotor", "blade": {"stations": [
        {"radius": "0.792 in", "section": section}, {"radius": "52.8 in", "section": section}]}})
    rotor = rel.build_rotor_model(case)
    assert rotor.n_modes == 8
    assert "torsion" not in rotor.basis_description
    assert rotor.basis_description.startswith("8 rotating modes:")
    with pytest.raises(InputError, match="torsion"):
        select_modes(rotor.modes.kinds, DEFAULT_BASIS)
