"""Gradient-based tailoring (``study.optimize``): the design file, a design's case, the
per-wall ply thickness, and the command's refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rotorelastic.cli import main
from rotorelastic.config import build_section, load_case_data
from rotorelastic.config.schema import DesignSpec
from rotorelastic.errors import InputError
from rotorelastic.section.laminate import parse_layup
from rotorelastic.study.optimize import angle_problem, design_case, design_problem
from rotorelastic.study.tailor import WallPattern, wall_layups, with_walls

ANGLE = {"name": "side", "type": "angle", "walls": {"left": -1, "right": 1}, "plies": [1, 2],
         "start": "10 deg", "lower": "-60 deg", "upper": "60 deg"}
THICKNESS = {"name": "t", "type": "thickness", "walls": {"top": 1, "bottom": 1},
             "start": "0.127 mm", "lower": "0.1 mm", "upper": "0.2 mm"}
AIR = {"preset": "model_rotor", "section": {"layup": "baseline"},
       "rotor": {"lock_number": None}, "flight": {"density": "1.225 kg/m^3"}}


def _spec(**changes):
    doc = {"variables": [ANGLE], "conditions": [{"mu": 0.0}], **changes}
    return DesignSpec.model_validate(doc)


@pytest.fixture(scope="module")
def case():
    return load_case_data({"preset": "model_rotor", "section": {"layup": "baseline"}})


def test_angles_land_on_their_plies_with_their_signs(case):
    problem = design_problem(_spec(), case)
    walls = design_case(case, problem, [25.0]).section.walls
    base = build_section(case).layups
    for name, sign in (("left", -1.0), ("right", 1.0), ("top", None), ("bottom", None)):
        ours, theirs = parse_layup(getattr(walls, name)), parse_layup(base[name])
        assert len(ours) == len(theirs)
        if sign is None:  # a wall the variable does not name keeps its layup
            assert ours == theirs
        else:  # plies 1 and 2 turned, the others the case's
            assert ours[:2] == (sign * 25.0, sign * 25.0) and ours[2:] == theirs[2:]


def test_the_angle_problem_is_the_two_angle_family(case):
    """``angle_problem``'s design at (side, top/bottom) is ``study.tailor``'s walls: the
    same section to the last bit."""
    for pattern in WallPattern:
        c, problem = angle_problem(case, pattern, [0.0], 4.5, (-30.0, 0.0), 10)
        ours = build_section(design_case(c, problem, [17.5, -42.0])).properties.stiffness
        theirs = build_section(with_walls(case, wall_layups(17.5, -42.0, pattern)))
        np.testing.assert_array_equal(ours, theirs.properties.stiffness)


def test_wall_ply_thickness_of_every_wall_is_the_section_ply_thickness():
    """Exact: the four walls at 0.2 mm are the box whose ply thickness is 0.2 mm."""
    every = {w: "0.2 mm" for w in ("top", "bottom", "left", "right")}
    a = build_section(load_case_data({"preset": "model_rotor", "section": {
        "layup": "baseline", "wall_ply_thickness": every}})).properties
    b = build_section(load_case_data({"preset": "model_rotor", "section": {
        "layup": "baseline", "ply_thickness": "0.2 mm"}})).properties
    np.testing.assert_array_equal(a.stiffness, b.stiffness)
    assert a.mass.mass_per_length == b.mass.mass_per_length


def test_thickness_design_sets_its_walls_and_drops_the_mass_checks():
    case = load_case_data(AIR)
    problem = design_problem(_spec(variables=[ANGLE, THICKNESS]), case)
    c = design_case(case, problem, [0.0, 0.18e-3])
    t = c.section.wall_ply_thickness
    assert (t.top, t.bottom) == (0.18e-3, 0.18e-3) and t.left == t.right != 0.18e-3
    assert c.rotor.lock_number is None and c.rotor.mass_per_length is None
    thin = build_section(design_case(case, problem, [0.0, 0.1e-3])).properties
    thick = build_section(c).properties
    assert thick.stiffness[4, 4] > thin.stiffness[4, 4]
    assert thick.mass.mass_per_length > thin.mass.mass_per_length


@pytest.mark.parametrize(("changes", "field"), [
    ({"variables": [{**ANGLE, "upper": "100 deg"}]}, "variables[0].lower"),
    ({"variables": [{**ANGLE, "start": "70 deg"}]}, "variables[0].start"),
    ({"variables": [{**ANGLE, "lower": "60 deg"}]}, "variables[0].upper"),
    ({"variables": [{**ANGLE, "walls": {"left": 2}}]}, "variables[0].walls"),
    ({"variables": [{**ANGLE, "plies": [0]}]}, "variables[0].plies"),
    ({"variables": [{**ANGLE, "plies": [9]}]}, "variables[0].plies"),
    ({"variables": [{**ANGLE, "stations": [1]}]}, "variables[0].stations"),
    ({"variables": [{**THICKNESS, "plies": [1]}]}, "variables[0].plies"),
    ({"variables": [{**THICKNESS, "walls": {"top": -1}}]}, "variables[0].walls"),
    ({"variables": [THICKNESS]}, "variables[0].type"),  # the model rotor holds its Lock number
    ({"variables": [ANGLE, {**ANGLE, "walls": {"top": 1}}]}, "variables"),
    ({"frequency_margin": {"modes": ["lead-lag 1"], "margin": 0.1}}, "frequency_margin"),
    ({"frequencies": {"torsion 1": [5.0, 4.0]}}, "frequencies.torsion 1"),
    ({"section_bounds": {"torsion": ["2 N m^2", "1 N m^2"]}}, "section_bounds.torsion"),
])
def test_bad_design_files_name_the_field(case, changes, field):
    with pytest.raises(InputError) as err:
        design_problem(_spec(**changes), case)
    assert field in str(err.value)


def test_a_case_without_a_box_is_refused():
    case = load_case_data({"preset": "model_rotor", "section": {
        "type": "properties", "axial": "1e6 N", "torsion": "10 N m^2", "flap": "50 N m^2",
        "lag": "500 N m^2", "mass_per_length": "0.4146 kg/m"}})
    with pytest.raises(InputError, match="box"):
        design_problem(_spec(), case)


def test_design_cli_refuses_the_two_angle_options(tmp_path, capsys):
    case = tmp_path / "case.yaml"
    case.write_text("preset: model_rotor\nsection: {layup: baseline}\n")
    design = tmp_path / "design.yaml"
    design.write_text(json.dumps({"variables": [ANGLE], "conditions": [{"mu": 0.0}]}))
    assert main(["tailor", str(case), "--design", str(design), "--mu", "0"]) == 2
    assert "--mu" in capsys.readouterr().err
    assert main(["tailor", str(case), "--plot", str(tmp_path / "h.png")]) == 2
    assert "--plot" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text(json.dumps({"variables": [{**ANGLE, "plies": [0]}],
                               "conditions": [{"mu": 0.0}]}))
    assert main(["tailor", str(case), "--design", str(bad)]) == 2
    assert "variables[0].plies" in capsys.readouterr().err
    assert main(["tailor", str(case), "--design", str(tmp_path / "none.yaml")]) == 2
    assert "design file" in capsys.readouterr().err


def test_a_basis_aligned_to_its_own_permutation_is_itself(case):
    """``RotorModel.aligned_to``: a rotor whose basis vectors are permuted and sign-flipped
    is put back in the reference's order and signs, its modal mass with them."""
    import dataclasses

    from rotorelastic.study.advance import stability_rotor

    rotor = stability_rotor(case)
    order = np.roll(np.arange(rotor.n_modes), 3)
    signs = np.where(np.arange(rotor.n_modes) % 2, -1.0, 1.0)
    other = dataclasses.replace(
        rotor, basis=rotor.basis[:, order] * signs,
        modal_mass=rotor.modal_mass[np.ix_(order, order)] * np.outer(signs, signs))
    back = other.aligned_to(rotor)
    np.testing.assert_array_equal(back.basis, rotor.basis)
    np.testing.assert_array_equal(back.modal_mass, rotor.modal_mass)


def test_a_variable_reaches_the_stations_it_names():
    """A spanwise blade: a variable with ``stations: [2]`` sets that station's box alone;
    without ``stations`` every box station; the root fitting (no box) keeps its section."""
    box = {"type": "box", "width": "0.72713 in", "height": "0.37604 in",
           "material": "AS4/3501-6", "layup": "baseline"}
    props = {"type": "properties", "axial": "1e7 N", "torsion": "20 N*m^2",
             "flap": "30 N*m^2", "lag": "600 N*m^2", "mass_per_length": "0.4 kg/m",
             "shear_chordwise": "1e6 N", "shear_flapwise": "5e5 N"}
    case = load_case_data({"preset": "model_rotor", "blade": {"stations": [
        {"radius": "0.792 in", "section": props},
        {"radius": "10 in", "section": box},
        {"radius": "52.8 in", "section": box}]}})
    tip_only = design_problem(_spec(variables=[{**ANGLE, "stations": [2]}]), case)
    c = design_case(case, tip_only, [33.0])
    assert c.blade.stations[0].section == case.blade.stations[0].section
    assert parse_layup(c.blade.stations[2].section.walls.right)[:2] == (33.0, 33.0)
    assert parse_layup(c.blade.stations[1].section.walls.right)[:2] != (33.0, 33.0)
    every = design_problem(_spec(), case)
    c = design_case(case, every, [33.0])
    for k in (1, 2):
        assert parse_layup(c.blade.stations[k].section.walls.left)[:2] == (-33.0, -33.0)
    with pytest.raises(InputError, match=r"variables\[0\].stations"):
        design_problem(_spec(variables=[{**ANGLE, "stations": [0]}]), case)


def test_slsqp_refuses_an_iterated_trim_before_any_work():
    """The derivatives through the trim are those of the single blade's quasi-steady
    Newton trim: a case with the Peters–He inflow (an iteration of trims) or with dynamic
    inflow states is refused for slsqp (cobyla takes it)."""
    from rotorelastic.study.optimize import optimize_design

    for flight in ({"inflow": "peters-he"}, {"dynamic_inflow": "pitt-peters"}):
        case = load_case_data({"preset": "model_rotor", "section": {"layup": "baseline"},
                               "flight": flight})
        with pytest.raises(InputError, match="method"):
            optimize_design(case, design_problem(_spec(), case))


@pytest.mark.slow
def test_design_cli_prints_the_optimum_and_draws_the_history(tmp_path, capsys):
    case = tmp_path / "case.yaml"
    case.write_text("preset: model_rotor\nsection: {layup: baseline}\n")
    design = tmp_path / "design.yaml"
    design.write_text(json.dumps({"variables": [ANGLE], "conditions": [{"mu": 0.0}],
                                  "frequencies": {"torsion 1": [4.5, None]},
                                  "max_iterations": 3}))
    plot = tmp_path / "history.png"
    assert main(["tailor", str(case), "--design", str(design), "--plot", str(plot),
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["method"] == "slsqp" and doc["variable_units"] == {"side": "deg"}
    assert doc["gradients"] >= 1 and len(doc["iterations"]) >= 2
    assert doc["optimum"]["min_lag_damping_per_rev"] >= doc["start"]["min_lag_damping_per_rev"]
    assert doc["optimum"]["largest_violation"] == 0.0
    assert plot.stat().st_size > 10_000
