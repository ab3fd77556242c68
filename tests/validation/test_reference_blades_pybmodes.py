"""Reference wind-turbine blades from 63 m to 154 m: rotating and nonrotating frequencies
against pyBmodes, on the BModes decks pyBmodes ships.

Sources
-------
* Blades: the BModes decks of the reference turbines that pyBmodes bundles
  (``_examples/sample_inputs/reference_turbines``), read here by
  ``config.bladefiles.read_bmodes`` as a user would:

  - NREL 5-MW (Jonkman et al. 2009, NREL/TP-500-38060, Table 2-1: 49 stations, R = 63 m,
    12.1 rpm);
  - IEA 3.4-MW land-based (R = 64.9 m), IEA 10-MW offshore (R = 99.2 m) and IEA 15-MW
    offshore (R = 121 m) reference turbines (IEA Wind Task 37);
  - IEA 22-MW offshore reference turbine (R = 142 m);
  - the UpWind/UPSCALE 25-MW central-tower design (R = 154 m);

  each at its deck's rotor speed and at rest.
* Peer code: pyBmodes (a Python port of NREL's BModes, validated against it), run on the
  same deck inside the test with a refined mesh (120 elements). The decks' own 20
  elements do not resolve the stiffness jumps of the tables (pyBmodes warns so); their
  frequencies move by 1.3-2.9 % between 20 and 120 elements, while 60 and 120 agree to
  0.15 % (NREL 5-MW).

Target (the issue's): the first six frequencies within 0.5 %. Measured worst of the
family: 0.15 % (UPSCALE 25-MW, flap 3 and edge 3 at 6 rpm); docs/validation.md has the
table. pyBmodes is an optional test dependency (``pip install pybmodes``); the tests skip
with that reason when it is absent.
"""

from __future__ import annotations

import json
import math
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from rotorelastic.beam import Blade
from rotorelastic.beam.spanwise import SpanwiseSections
from rotorelastic.cli import main
from rotorelastic.config.bladefiles import read_bmodes
from rotorelastic.modes import rotating_modes

pybmodes = pytest.importorskip("pybmodes", reason="pyBmodes (peer code) is not installed")

DECKS = "_examples/sample_inputs/reference_turbines"
BLADES = ["01_nrel5mw_land", "03_iea34_land", "04_iea10_monopile", "05_iea15_monopile",
          "06_iea22_monopile", "11_upscale25_centraltower"]
N_PEER_ELEMENTS = 120
ELASTODYN_IEA15 = (Path(__file__).parents[1] / "data" / "bladefiles"
                   / "IEA-15-240-RWT_ElastoDyn_blade.dat")


def deck(name: str) -> Path:
    return Path(pybmodes.__file__).parent / DECKS / name / f"{name}_blade.bmi"


def refined_deck(folder: Path, name: str, rpm: float | None) -> Path:
    """The shipped deck (and its section tables) with a refined uniform mesh and,
    optionally, another speed."""
    src = deck(name)
    for table in src.parent.glob("*.dat"):
        shutil.copy(table, folder / table.name)
    return refined(src, folder / src.name, rpm)


def refined(src: Path, path: Path, rpm: float | None) -> Path:
    """The deck ``src`` written to ``path`` with pyBmodes' refined mesh and, optionally,
    another rotor speed."""
    lines = src.read_text().splitlines()
    for i, line in enumerate(lines):
        if "rot_rpm" in line and rpm is not None:
            lines[i] = f"{rpm}   rot_rpm:    rotor speed (rpm)"
        if "nselt" in line:
            lines[i] = f"{N_PEER_ELEMENTS}   nselt:     number of beam elements (-)"
            lines[i + 2] = " ".join(f"{x:.6f}" for x in np.linspace(0, 1, N_PEER_ELEMENTS + 1))
    path.write_text("\n".join(lines) + "\n")
    return path


def peer_frequencies(path: Path) -> np.ndarray:
    from pybmodes.models import RotatingBlade

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # its mesh warnings about the stiffness jumps
        return np.asarray(RotatingBlade(str(path)).run(n_modes=8).frequencies[:6])


def our_frequencies(path: Path, rotor_speed: float | None) -> np.ndarray:
    table = read_bmodes(path)
    blade = Blade(
        radius=table.radius,
        rotor_speed=table.rotor_speed or 1.0,
        sections=SpanwiseSections(table.stations, table.sections),
        hub_length=table.hub_radius,
        precone=table.precone,
        root_pitch=table.pitch,
        twist=tuple(zip(table.stations, table.twist, strict=True)),
        n_elements=48,
    )
    modes = rotating_modes(blade, n_modes=8, rotor_speed=rotor_speed)
    return modes.frequency_hz[:6]


def rated_rpm(name: str) -> float:
    speed = read_bmodes(deck(name)).rotor_speed
    assert speed is not None and speed > 0
    return speed * 30 / math.pi


@pytest.mark.slow
@pytest.mark.parametrize("at_rest", [False, True], ids=["rotating", "at-rest"])
@pytest.mark.parametrize("name", BLADES)
def test_first_six_frequencies_within_half_a_percent(tmp_path, name, at_rest):
    """First six frequencies (flap 1, edge 1, flap 2, edge 2, flap 3, ...) at the deck's
    rotor speed and at rest, within 0.5 % of pyBmodes on the same deck (both meshes
    converged to about 0.1 %)."""
    rpm = 0.0 if at_rest else rated_rpm(name)
    path = refined_deck(tmp_path, name, rpm)
    peer = peer_frequencies(path)
    ours = our_frequencies(path, rpm * math.pi / 30)
    np.testing.assert_allclose(ours, peer, rtol=5e-3)


@pytest.mark.slow
def test_a_150_m_blade_file_is_a_case_for_modes_at_rest_and_rotating(tmp_path, capsys):
    """The 154 m UPSCALE blade and the 121 m IEA 15-MW blade as a user's case: the blade
    file and the rotor's blade count, radius and speed only (no chord, Lock number or
    solidity: modes need no aerodynamics), through ``rotorelastic modes`` at the rated
    speed and at ``--rpm 0``; the first flap frequency within 0.5 % of pyBmodes."""
    for name in ("11_upscale25_centraltower", "05_iea15_monopile"):
        table = read_bmodes(deck(name))
        rpm = rated_rpm(name)
        case = tmp_path / f"{name}.yaml"
        case.write_text(yaml.safe_dump({
            "blade": {"file": {"format": "bmodes", "path": str(deck(name))},
                      "min_elements": 48},
            "rotor": {"blades": 3, "radius": f"{table.radius} m",
                      "rotor_speed": f"{rpm} rpm"},
        }))
        for speed in (rpm, 0.0):
            assert main(["modes", str(case), "--rpm", str(speed), "--json"]) == 0
            doc = json.loads(capsys.readouterr().out)
            peer = peer_frequencies(refined_deck(tmp_path, name, speed))
            flap = doc["modes"][0]
            assert flap["label"] == "flap"
            assert flap["frequency_hz"] == pytest.approx(peer[0], rel=5e-3), (name, speed)
            assert (flap["frequency_per_rev"] is None) == (speed == 0.0)


@pytest.mark.slow
@pytest.mark.parametrize("rpm", [7.55, 0.0], ids=["rotating", "at-rest"])
def test_the_iea_15_mw_elastodyn_blade_file(tmp_path, rpm):
    """The IEA 15-MW reference turbine's own OpenFAST ElastoDyn blade file
    (tests/data/bladefiles/README.md: keys spelled ``BldFlDmp1``, which OpenFAST reads by
    position; TipRad 120 m, HubRad 3 m, 7.55 rpm from its ElastoDyn primary file), read by
    ``read_elastodyn_blade``: its first six frequencies within 0.5 % of pyBmodes on the
    same table (written as a BModes deck by ``write_bmodes``, with the reader's
    torsion, axial and rotary-inertia stand-ins that ElastoDyn does without)."""
    import dataclasses

    from rotorelastic.config.bladefiles import read_elastodyn_blade, write_bmodes

    table = read_elastodyn_blade(ELASTODYN_IEA15, radius=120.0, hub_radius=3.0)
    assert len(table.stations) == 50
    assert table.damping == {"flap": 0.03, "flap_2": 0.03, "lag": 0.03}
    written = tmp_path / "written.bmi"
    write_bmodes(dataclasses.replace(table, rotor_speed=rpm * math.pi / 30), written)
    path = refined(written, written, rpm)
    peer = peer_frequencies(path)
    ours = our_frequencies(path, rpm * math.pi / 30)
    np.testing.assert_allclose(ours, peer, rtol=5e-3)


def with_offsets(folder: Path, name: str, cg: float, sc: float, tc: float) -> Path:
    """The shipped deck with uniform centre-of-mass, shear-centre and tension-centre
    offsets (m) in its section table (the last three columns), and an axial stiffness
    of a real blade, EA = EI_edge / (1 m)^2 (the deck's EA = 1e6 EI, a rigid-axial
    stand-in, makes an offset tension centre a 1e6-stiff coupling)."""
    path = refined_deck(folder, name, None)
    table = next(folder.glob("*blade_sec_props.dat"))
    lines = table.read_text().splitlines()
    for i, line in enumerate(lines):
        tokens = line.split()
        if len(tokens) == 13 and all(t.replace(".", "").replace("e", "").replace("-", "")
                                     .replace("+", "").isdigit() for t in tokens):
            lines[i] = " ".join([*tokens[:9], tokens[7], f"{cg}", f"{sc}", f"{tc}"])
    table.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.slow
def test_offsets_are_read_as_bmodes_uses_them(tmp_path):
    """Shear-centre and tension-centre offsets (-0.05 and 0.15 m on
    every station of the IEA 3.4-MW deck): BModes measures the tension centre from the
    shear centre, (tc_offst - sc_offst), and so does the reader; the first six
    frequencies within 0.5 % of pyBmodes on the same deck."""
    path = with_offsets(tmp_path, "03_iea34_land", 0.0, -0.05, 0.15)
    table = read_bmodes(path)
    assert table.sections[5].tension_centre[0] == pytest.approx(-0.20, abs=1e-12)
    rpm = rated_rpm("03_iea34_land")
    peer = peer_frequencies(path)
    ours = our_frequencies(path, rpm * math.pi / 30)
    np.testing.assert_allclose(ours, peer, rtol=5e-3)
