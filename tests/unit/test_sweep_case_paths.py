"""Sweeps over a case file's own entries (a station property, a point mass, damping),
the grid checked before any work, and tailoring of a spanwise blade's box stations."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rotorelastic.cli import main
from rotorelastic.config import load_case, load_case_data, override
from rotorelastic.config.build import build_blade
from rotorelastic.errors import InputError
from rotorelastic.modes import rotating_modes
from rotorelastic.study.analyses import modes_point
from rotorelastic.study.tailor import wall_layups, with_walls

EXAMPLE = Path(__file__).parents[2] / "examples" / "spanwise_blade.yaml"


def test_override_replaces_nested_items_and_creates_missing_keys():
    data = {"blade": {"stations": [{"radius": "1 m"}, {"radius": "2 m"}]}}
    out = override(data, "blade.stations[1].section.lag", "5 N*m^2")
    assert out["blade"]["stations"][1]["section"] == {"lag": "5 N*m^2"}
    assert "section" not in data["blade"]["stations"][1]  # the input is not changed
    assert override(data, "blade.damping.lag", 0.02)["blade"]["damping"] == {"lag": 0.02}


def test_override_refuses_an_index_the_case_does_not_have():
    data = {"blade": {"stations": [{"radius": "1 m"}]}}
    with pytest.raises(InputError) as err:
        override(data, "blade.stations[3].chord", "0.1 m")
    assert err.value.field == "blade.stations[3].chord" and "1 items" in err.value.allowed
    with pytest.raises(InputError):
        override(data, "blade..chord", 1)


def test_a_point_mass_of_the_case_is_a_sweep_axis():
    """The sweep point with the example's own tip mass is the example's modes."""
    direct = rotating_modes(build_blade(load_case(EXAMPLE)), n_modes=10)
    heavy = modes_point({"case": str(EXAMPLE), "blade.point_masses[0].mass": "0.5 kg"})
    same = modes_point({"case": str(EXAMPLE), "blade.point_masses[0].mass": "0.05 kg"})
    assert same["flap_hz"] == pytest.approx(float(direct.frequency_hz[0]), rel=1e-12)
    # a heavier tip weight lowers the first flap frequency in Hz
    assert heavy["flap_hz"] < same["flap_hz"]


def test_a_station_stiffness_is_a_sweep_axis():
    """Softer lag stiffness at the mid station lowers the first lag frequency."""
    base = modes_point({"case": str(EXAMPLE)})
    soft = modes_point({"case": str(EXAMPLE), "blade.stations[1].section.lag": "3000 N*m^2"})
    assert soft["lag_hz"] < base["lag_hz"]
    with pytest.raises(InputError) as err:
        modes_point({"case": str(EXAMPLE), "blade.stations[1].lag": 1200})
    assert "blade.stations[1].lag" in err.value.field


def _sweep(tmp_path, axes, analysis="modes"):
    spec = {"analysis": analysis, "fixed": {"case": str(EXAMPLE)}, "axes": axes}
    path = tmp_path / "s.yaml"
    path.write_text(json.dumps(spec))
    return path


def test_sweep_over_a_station_property_runs_and_records_every_value(tmp_path, capsys):
    path = _sweep(tmp_path, {"blade.damping.lag": [0.0, 0.02]})
    out = tmp_path / "store"
    assert main(["sweep", str(path), "--out", str(out), "--workers", "0", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["computed"] == 2 and doc["failed"] == 0


def test_a_grid_with_a_bad_station_value_is_refused_before_any_work(tmp_path):
    path = _sweep(tmp_path, {"blade.point_masses[0].radius": ["0.9 m", "3 m"]})
    out = tmp_path / "store"
    # 3 m lies outside the 1 m blade: the modes would fail for that point only, so the
    # check builds each value's case first (a stability sweep likewise)
    assert main(["sweep", str(path), "--out", str(out), "--workers", "0"]) == 2
    assert not out.exists()
    bad_index = _sweep(tmp_path, {"blade.stations[7].chord": ["0.1 m"]})
    assert main(["sweep", str(bad_index), "--out", str(out), "--workers", "0"]) == 2


def test_tailoring_replaces_the_walls_of_every_box_station_only():
    box = {"type": "box", "width": "0.72713 in", "height": "0.37604 in",
           "material": "AS4/3501-6", "layup": "baseline"}
    props = {"type": "properties", "axial": "1e7 N", "torsion": "20 N*m^2",
             "flap": "30 N*m^2", "lag": "600 N*m^2", "mass_per_length": "0.4 kg/m",
             "shear_chordwise": "1e6 N", "shear_flapwise": "5e5 N"}
    case = load_case_data({"preset": "model_rotor", "blade": {"stations": [
        {"radius": "0.792 in", "section": props},
        {"radius": "10 in", "section": box},
        {"radius": "52.8 in", "section": box},
    ]}})
    walls = wall_layups(20.0, -10.0)
    tailored = with_walls(case, walls)
    kinds = [st.section.type for st in tailored.blade.stations]
    assert kinds == ["properties", "box", "box"]
    assert all(st.section.walls == walls for st in tailored.blade.stations[1:])
    # the tailored walls change the blade (its lag-torsion coupling)
    a = build_blade(case).section_at(0.5)
    b = build_blade(tailored).section_at(0.5)
    assert abs(b.stiffness[1, 2] - a.stiffness[1, 2]) > 0 or abs(
        b.stiffness[0, 3] - a.stiffness[0, 3]) > 0
