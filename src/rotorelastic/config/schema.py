"""Case-file schema: pydantic models with a unit on every dimensional field.

Unknown keys are errors. Quantities are strings with units, converted to SI floats when
the model is validated (angles to rad, rotor speed to rad/s). The models only describe
input; :mod:`rotorelastic.config.build` turns them into the physics objects.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from rotorelastic.config.units import parse_quantity
from rotorelastic.errors import InputError


def _quantity(dimension: str):
    def parse(value: object) -> float:
        try:
            return parse_quantity(value, dimension, "")
        except InputError as exc:
            text = exc.allowed + (f" ({exc.detail})" if exc.detail else "")
            raise PydanticCustomError(
                "quantity", text.replace("{", "(").replace("}", ")")
            ) from None

    return BeforeValidator(parse)


Length = Annotated[float, _quantity("length")]
MassPerLength = Annotated[float, _quantity("mass_per_length")]
Density = Annotated[float, _quantity("density")]
Modulus = Annotated[float, _quantity("modulus")]
Angle = Annotated[float, _quantity("angle")]
AngularVelocity = Annotated[float, _quantity("angular_velocity")]
AxialStiffness = Annotated[float, _quantity("stiffness_axial")]
BendingStiffness = Annotated[float, _quantity("stiffness_bending")]
MassMomentPerLength = Annotated[float, _quantity("mass_moment_per_length")]
Mass = Annotated[float, _quantity("mass")]
MomentOfInertia = Annotated[float, _quantity("moment_of_inertia")]
Time = Annotated[float, _quantity("time")]
Temperature = Annotated[float, _quantity("temperature")]


class Strict(BaseModel):
    """Base: unknown keys are errors, models are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class MaterialSpec(Strict):
    """An orthotropic ply material."""

    description: str = ""
    E1: Modulus = Field(description="Young's modulus along the fibre")
    E2: Modulus = Field(description="Young's modulus across the fibre")
    G12: Modulus = Field(description="In-plane shear modulus")
    nu12: float = Field(description="Major Poisson ratio (-)", gt=-1.0, lt=1.0)
    density: Density = Field(description="Mass density")
    ply_thickness: Length | None = Field(None, description="Default cured ply thickness")


class WallsSpec(Strict):
    """Layup of each wall in stacking notation, e.g. ``[30_2/(90/0)_3]``."""

    top: str
    bottom: str
    left: str = Field(description="Trailing-edge wall")
    right: str = Field(description="Leading-edge wall")


class WallThicknessSpec(Strict):
    """Ply thickness of single walls, where it differs from the section's ``ply_thickness``."""

    top: Length | None = None
    bottom: Length | None = None
    left: Length | None = Field(None, description="Trailing-edge wall")
    right: Length | None = Field(None, description="Leading-edge wall")


class PointMassSpec(Strict):
    """Nonstructural mass at a point of the section."""

    mass_per_length: MassPerLength
    y: Length = Field(0.0, description="Chordwise position, + toward the leading edge")
    z: Length = Field(0.0, description="Flapwise position, + up")
    polar_inertia: MassMomentPerLength = Field(0.0, description="Own polar inertia per length")


class CentreSpec(Strict):
    y: Length = 0.0
    z: Length = 0.0


class BoxSectionSpec(Strict):
    """A thin-walled single-cell box of laminated membrane walls."""

    type: Literal["box"] = "box"
    width: Length = Field(description="Outer chordwise width of the box")
    height: Length = Field(description="Outer flapwise height of the box")
    material: str = Field(description="Ply material: a preset name or one of `materials`")
    ply_thickness: Length | None = Field(None, description="Ply thickness (material default)")
    layup: str | None = Field(None, description="Preset layup name (Table 2 and others)")
    walls: WallsSpec | None = Field(None, description="Wall layups, if no preset is named")
    wall_ply_thickness: WallThicknessSpec | None = Field(
        None, description="Ply thickness of single walls (the others: ply_thickness)")
    centre: CentreSpec = Field(CentreSpec(), description="Box centre from the reference axis")
    nonstructural_mass: tuple[PointMassSpec, ...] = ()
    hoop_reduction: Literal["ply", "wall"] = Field(
        "wall", description="Hoop-stress-free reduction of the walls: per wall (laminate, "
        "default) or per ply (the seed's Eq. 3a; the seed's presets keep it)")


class EngineeringSectionSpec(Strict):
    """A section given by engineering stiffnesses and mass properties."""

    type: Literal["properties"]
    axial: AxialStiffness = Field(description="EA")
    torsion: BendingStiffness = Field(description="GJ")
    flap: BendingStiffness = Field(description="EI about the chord line (flap bending)")
    lag: BendingStiffness = Field(description="EI about the flapwise axis (lag bending)")
    shear_chordwise: AxialStiffness | None = Field(None, description="GA_h (uncorrected)")
    shear_flapwise: AxialStiffness | None = Field(None, description="GA_v (uncorrected)")
    couplings: dict[str, float] = Field(
        default_factory=dict,
        description='SI off-diagonal terms keyed "row/column", e.g. "extension/torsion"',
    )
    shear_correction: tuple[float, float] = (1.0, 1.0)
    mass_per_length: MassPerLength
    mass_centre: CentreSpec = CentreSpec()
    inertia_flap: MassMomentPerLength = 0.0
    inertia_lag: MassMomentPerLength = 0.0
    inertia_product: MassMomentPerLength = Field(
        0.0, description="Own int y z dm per length: the product of the rotary inertias "
        "where the section's principal axes are turned from its own")


class MatrixSectionSpec(Strict):
    """A section given as a 6x6 stiffness from another cross-section tool (SI units)."""

    type: Literal["matrix"]
    matrix: tuple[tuple[float, ...], ...]
    order: tuple[str, ...] | None = None
    signs: tuple[float, ...] = (1, 1, 1, 1, 1, 1)
    mass_per_length: MassPerLength
    mass_centre: CentreSpec = CentreSpec()
    inertia_flap: MassMomentPerLength = 0.0
    inertia_lag: MassMomentPerLength = 0.0


class FEMeshRegionSpec(Strict):
    """The material and axes of the cells of one tag of a section mesh file."""

    material: str = Field(description="Ply material: a preset name or one of `materials`")
    fibre_angle: Angle = Field(0.0, description="Ply angle: the fibre turned from x toward "
                               "the wall direction")
    wall_angle: Angle = Field(0.0, description="In-section wall direction, from +y toward +z")


class FESectionSpec(Strict):
    """A section analysed by finite elements (``rotorelastic.section.fe``): a box with
    every ply meshed through its thickness, or a mesh read from a file (``mesh``), each
    ply a 3-D material, the warping solved on the whole section.

    Its stiffness carries the actual shear distribution, so the case's shear model ``kim``
    or ``unity`` leaves it as computed (``none`` makes the beam shear rigid).
    """

    type: Literal["fe"]
    width: Length | None = Field(None, description="Outer chordwise width of the box")
    height: Length | None = Field(None, description="Outer flapwise height of the box")
    material: str | None = Field(
        None, description="Ply material of the box: a preset name or one of `materials`")
    ply_thickness: Length | None = Field(None, description="Ply thickness (material default)")
    layup: str | None = Field(None, description="Preset layup name (Table 2 and others)")
    walls: WallsSpec | None = Field(
        None, description="Wall layups, if no preset is named; plies from the outer surface in")
    wall_ply_thickness: WallThicknessSpec | None = Field(
        None, description="Ply thickness of single walls (the others: ply_thickness)")
    centre: CentreSpec = Field(CentreSpec(), description="Box centre from the reference axis")
    nonstructural_mass: tuple[PointMassSpec, ...] = ()
    nu23: float = Field(
        description="Poisson ratio in the plane across the fibre (-): with E3 = E2, "
        "G13 = G12, nu13 = nu12 it makes the ply's 3-D material", gt=-1.0, lt=1.0)
    G23: Modulus | None = Field(None, description="Shear modulus across the fibre "
                                "(default E2 / 2(1 + nu23))")
    element_size: Length | None = Field(
        None, description="Largest element length along the walls (default twice the ply "
        "thickness)")
    elements_per_ply: int = Field(1, ge=1, le=8, description="Elements through each ply")
    element: Literal["quad9", "quad4"] = Field(
        "quad9", description="9-node (biquadratic) or 4-node quadrilaterals")
    mesh: str | None = Field(
        None, description="A mesh file instead of the box (any format meshio reads, e.g. "
        "Gmsh .msh, .vtu; relative to the case): quad or quad9 cells in the (y, z) plane, "
        "about the reference axis")
    mesh_unit: Length | None = Field(
        None, description="Length of one unit of the mesh file's coordinates, e.g. \"1 mm\"")
    materials: dict[str | int, FEMeshRegionSpec] | None = Field(
        None, description="Each cell tag of the mesh (a number, or a Gmsh physical name) "
        "and its material, fibre and wall angles; every tag in the mesh needs one")
    cell_data: str | None = Field(
        None, description="The mesh's cell data holding the tags (default gmsh:physical, or "
        "the mesh's only cell data)")


SectionSpec = Annotated[
    BoxSectionSpec | EngineeringSectionSpec | MatrixSectionSpec | FESectionSpec,
    Field(discriminator="type"),
]


class AnalyticAirfoilSpec(Strict):
    """An analytic airfoil: linear lift, parabolic drag polar (``aero.AnalyticAirfoil``)."""

    lift_slope: float = Field(5.73, gt=0.0, le=10.0, description="a0 at M = 0 (1/rad)")
    zero_lift: Angle = Field(0.0, description="Zero-lift angle")
    cd0: float = Field(0.0087, ge=0.0, lt=1.0)
    cd1: float = Field(0.0, ge=0.0, lt=10.0, description="Drag term in |alpha| (1/rad)")
    cd2: float = Field(0.400, ge=0.0, lt=100.0, description="Drag term in alpha^2 (1/rad^2)")
    cm0: float = Field(0.0, gt=-1.0, lt=1.0, description="Moment about the aerodynamic centre")
    aerodynamic_centre: float = Field(
        0.25, ge=0.0, le=1.0, description="Chord fraction aft of the leading edge"
    )
    compressibility: Literal["prandtl_glauert", "none"] = "prandtl_glauert"


AirfoilSpec = Annotated[
    str | AnalyticAirfoilSpec,
    Field(description='"naca0012", "thin", a C81 table or an OpenFAST AeroDyn polar file '
          '(relative to the case), or analytic'),
]


MAX_STATIONS = 201
"""Most stations a blade table may have: one element between each two, and the beam's
mesh is bounded at ``beam.model.MAX_ELEMENTS`` = 200 elements."""


class StationSpec(Strict):
    """One radial station of a spanwise blade table."""

    radius: Length = Field(description="Radial station r from the rotation axis")
    section: SectionSpec = Field(description="The section there (box, properties, matrix "
                                 "or fe)")
    chord: Length | None = Field(None, description="Aerodynamic chord (rotor.chord if absent)")
    twist: Angle = Field(0.0, description="Built-in (structural and aerodynamic) twist, nose up")
    aerodynamic_centre: Length = Field(
        0.0,
        description="Offset of the quarter chord (thin-airfoil aerodynamic centre) ahead of "
        "the elastic axis (+ to LE); an airfoil's own centre enters through its moment",
    )
    airfoil: AirfoilSpec | None = Field(None, description="Airfoil here (blade.airfoil if absent)")


class ConcentratedMassSpec(Strict):
    """A point mass on the blade (tip or balance weight)."""

    radius: Length = Field(description="Radial station r from the rotation axis")
    mass: Mass
    y: Length = Field(0.0, description="Chordwise offset from the elastic axis, + toward the LE")
    z: Length = Field(0.0, description="Flapwise offset from the elastic axis, + up")
    inertia_flap: MomentOfInertia = Field(0.0, description="Own int z^2 dm about its centre")
    inertia_lag: MomentOfInertia = Field(0.0, description="Own int y^2 dm about its centre")


class DampingSpec(Strict):
    """Structural damping: modal ratios by family and a Rayleigh stiffness coefficient."""

    flap: float = Field(0.0, ge=0.0, lt=1.0, description="Viscous damping ratio of flap modes")
    lag: float = Field(0.0, ge=0.0, lt=1.0, description="Viscous damping ratio of lag modes")
    torsion: float = Field(0.0, ge=0.0, lt=1.0, description="Damping ratio of torsion modes")
    stiffness_proportional: Time = Field(
        0.0, description="Rayleigh beta: C = beta K_elastic (zeta = beta omega / 2)"
    )


RotationalStiffness = Annotated[float, _quantity("rotational_stiffness")]
RotationalDamping = Annotated[float, _quantity("rotational_damping")]


class PitchBearingSpec(Strict):
    """The control system's torsional stiffness (pitch link, swashplate) at the pitch
    bearing, a spring to ground on the blade's twist there, and the pitch link's kinematic
    coupling to the hinges (delta-3): the link deflects by
    phi + pitch_flap * beta + pitch_lag * zeta (beta flap up, zeta lag back)."""

    stiffness: RotationalStiffness = Field(gt=0.0, description="Torsional stiffness")
    radius: Length | None = Field(
        None, description="Where the bearing is: the blade root (rotor.hub_length, the "
        "default); a bearing outboard of the root is refused")
    pitch_flap: float = Field(
        0.0, allow_inf_nan=False, description="Pitch-flap coupling K_Pbeta = tan delta3 (-): "
        "pitch down per flap up (rad/rad); needs a flap hinge")
    pitch_lag: float = Field(
        0.0, allow_inf_nan=False, description="Pitch-lag coupling K_Pzeta (-): pitch down "
        "per lag back (rad/rad); needs a lag hinge")

    @model_validator(mode="before")
    @classmethod
    def _coupling_needs_a_link_stiffness(cls, data: object) -> object:
        if (isinstance(data, dict) and "stiffness" not in data
                and ("pitch_flap" in data or "pitch_lag" in data)):
            raise PydanticCustomError(
                "rigid_link", "a kinematic coupling (pitch_flap, pitch_lag) needs the pitch "
                "link's stiffness (stiffness): with a rigid link it would be a constraint, "
                "which is not modelled")
        return data


class RootSpec(Strict):
    """The blade root (r = rotor.hub_length): hinges (articulated) and a pitch bearing."""

    flap_hinge: bool = Field(True, description="A flap hinge")
    lag_hinge: bool = Field(True, description="A lag hinge")
    flap_spring: RotationalStiffness = Field(0.0, description="Flap hinge spring")
    lag_spring: RotationalStiffness = Field(0.0, description="Lag hinge spring")
    lag_damper: RotationalDamping = Field(0.0, description="Linear lag damper")
    pitch_bearing: PitchBearingSpec | None = Field(
        None, description="Control-system stiffness; a rigid pitch link if absent")


class BladeFileSpec(Strict):
    """A blade read from a file another tool uses."""

    format: Literal["bmodes", "beamdyn", "beamdyn_primary", "elastodyn"] = Field(
        description="bmodes (.bmi, naming its section file), elastodyn (blade file), "
        "beamdyn (blade file) or beamdyn_primary (the primary input file, naming the blade "
        "file: its key points give the initial twist and the length)")
    path: str = Field(description="The file (relative to the case file)")


def _aerodyn_entry(value: object) -> object:
    """``blade.aerodyn: FILE`` is ``{file: FILE}``."""
    return {"file": value} if isinstance(value, str) else value


class AeroDynSpec(Strict):
    """The blade's aerodynamics from an OpenFAST AeroDyn v15 model: chord, twist,
    aerodynamic centre and airfoil per node of its blade file, at r = hub radius + BlSpn
    (``config.bladefiles.read_aerodyn``). The twist replaces the structure's (one
    built-in twist turns both the chord and the section's axes); a structural twist that
    the blade file or the stations also give must agree with it within 1 deg."""

    file: str = Field(description="The AeroDyn primary input file (relative to the case "
                      "file); its blade and airfoil files are relative to it")
    blade: int = Field(1, ge=1, le=3, description="Which blade file, ADBlFile(blade)")
    ignore_prebend: bool = Field(
        False, description="Drop the aerodynamic centre's offset normal to the chord "
        "(prebend; BlCrvAC, BlSwpAC) and the cant BlCrvAng, which the strip model cannot "
        "hold: the blade is then aerodynamically straight. Without it such a file is "
        "refused")


class BladeSpec(Strict):
    """A blade described along the span (instead of one uniform ``section``)."""

    stations: Annotated[tuple[StationSpec, ...], Field(max_length=MAX_STATIONS)] | str | None = (
        Field(None, description="Stations, or a CSV file with a header row and a units row"))
    file: BladeFileSpec | None = Field(None, description="A BModes, BeamDyn or ElastoDyn file")
    aerodyn: Annotated[AeroDynSpec, BeforeValidator(_aerodyn_entry)] | None = Field(
        None, description="Aerodynamics (chord, twist, aerodynamic centre, airfoils) from "
        "an OpenFAST AeroDyn primary file, or its mapping; instead of the stations' "
        "chord, airfoil and aerodynamic_centre and of blade.airfoil")
    airfoil: AirfoilSpec | None = Field(None, description="Airfoil of stations that name none")
    interpolation: Literal["linear", "constant"] = "linear"
    min_elements: int = Field(10, ge=1, le=MAX_STATIONS - 1,
                              description="Minimum number of elements")
    root_cutout: Length | None = Field(None, description="Aerodynamic loads start here (r)")
    point_masses: tuple[ConcentratedMassSpec, ...] = ()
    damping: DampingSpec | None = None
    root: RootSpec | None = Field(
        None, description="Hinges at the root (articulated); clamped (hingeless) if absent"
    )


def _solidity(data: dict) -> float | None:
    """N c / (pi R) of the fields validated so far, or None where one is missing."""
    try:
        return data["blades"] * data["chord"] / (math.pi * data["radius"])
    except (KeyError, TypeError):
        return None


class RotorSpec(Strict):
    """Main rotor (the seed's Table 1). Bounds are physical: a rotor of 1 to 20 blades, a
    tip speed below 700 m/s, a chord and a hub length below the radius; the radius is
    bounded at 1 km only as a guard against a slipped unit (the longest blades built or
    designed are about 150 m)."""

    blades: int = Field(gt=0, le=20)
    radius: Length = Field(gt=0.0, le=1000.0, description="Tip radius R (at most 1 km: "
                           "a guard against a slipped unit, not a design limit)")
    chord: Length | None = Field(
        None, gt=0.0, description="Reference (aerodynamic) chord; needed by the trim and "
        "the stability (aerodynamics, solidity), not by modes and fan plots")
    rotor_speed: AngularVelocity = Field(gt=0.0)
    lock_number: float | None = Field(
        None, gt=0, le=50.0, description="rho a c R^4 / I_b; derived from the air of the "
        "flight (flight.density, flight.altitude, flight.temperature; sea level without "
        "them) and the blade's own flap inertia unless given; a value given beside an "
        "atmosphere must agree with it within 1 %")
    solidity: float | None = Field(
        None, gt=0, lt=1, description="N c / (pi R), derived from blades, chord and radius; "
        "a value given must agree with it within 1 %")
    hub_length: Length = Field(0.0, ge=0.0)
    precone: Angle = Field(0.0, ge=-0.5236, le=0.5236, description="|precone| <= 30 deg")
    pretwist: Angle = Field(0.0, ge=-1.5708, le=1.5708, description="|pretwist| <= 90 deg")
    mass_per_length: MassPerLength | None = Field(None, gt=0.0)
    axial: Literal["condensed", "modal"] = Field(
        "condensed", description="Blade axial DOF: solved quasi-statically at each instant "
        "(exact foreshortening, default) or moved only through the modal basis, the "
        "extension mode in it (docs/axial-treatment.md)")
    tip_loss: Literal["none", "prandtl"] = Field(
        "none", description="Tip loss of the quasi-steady section lift: none, or Prandtl's "
        "factor F(r, phi) with the disk-mean inflow angle (rotor.TipLoss)")

    @field_validator("chord", "hub_length")
    @classmethod
    def _below_radius(cls, value: float | None, info: ValidationInfo) -> float | None:
        radius = info.data.get("radius")
        if value is not None and radius is not None and value >= radius:
            raise PydanticCustomError(
                "below_radius", "must be smaller than the radius ({radius} m)",
                {"radius": f"{radius:.6g}"},
            )
        return value

    @field_validator("solidity")
    @classmethod
    def _solidity_of_the_blades(cls, value: float | None, info: ValidationInfo) -> float | None:
        derived = _solidity(info.data)
        if value is not None and derived is not None and abs(value / derived - 1) > 0.01:
            raise PydanticCustomError(
                "solidity", "differs from N c / (pi R) = {derived} of the blades, chord and "
                "radius by more than 1 % (leave it out: it is derived)",
                {"derived": f"{derived:.5g}"},
            )
        return value

    @property
    def derived_solidity(self) -> float:
        """N c / (pi R): the solidity every analysis uses."""
        return self.blades * self.aerodynamic_chord / (math.pi * self.radius)

    @property
    def aerodynamic_chord(self) -> float:
        """The chord, refused where missing (the analyses with aerodynamics need it)."""
        if self.chord is None:
            raise InputError("rotor.chord", "(missing)",
                             "the trim and the stability need the rotor's chord (its "
                             "aerodynamics and solidity); modes and fan plots do not")
        return self.chord

    @field_validator("rotor_speed")
    @classmethod
    def _tip_speed(cls, value: float, info: ValidationInfo) -> float:
        radius = info.data.get("radius")
        if radius is not None and value * radius > 700.0:
            raise PydanticCustomError(
                "tip_speed", "gives a tip speed of {v} m/s (at most 700 m/s)",
                {"v": f"{value * radius:.0f}"},
            )
        return value


class VehicleSpec(Strict):
    """Vehicle for propulsive trim; lengths in rotor radii, areas in pi R^2."""

    hub_height: float
    cg_offset: tuple[float, float] = (0.0, 0.0)
    flat_plate_area: float
    tail_rotor_radius: float
    tail_rotor_solidity: float
    tail_rotor_position: float
    tail_rotor_height: float
    horizontal_tail_position: float = 0.0
    horizontal_tail_area: float = 0.0


class FlightSpec(Strict):
    density: Density | None = Field(
        None, gt=0.0, le=2.0, description="Air density; the ISA density of the altitude "
        "and temperature otherwise")
    altitude: Length | None = Field(
        None, ge=-500.0, le=20000.0, description="Altitude above mean sea level (ISA, "
        "geometric); 0 by default")
    temperature: Temperature | None = Field(
        None, ge=150.0, le=350.0, description="Outside air temperature; the ISA "
        "temperature of the altitude otherwise. Sets the speed of sound (tip Mach number) "
        "and, with the altitude's pressure, the density")
    ct_sigma: float = Field(
        ge=0, lt=0.3, description="Thrust (weight) coefficient over solidity; 0 (flat pitch) "
        "in hover only, where the rotor is trimmed as in a wind tunnel")
    advance_ratio: float = Field(0.0, ge=0, le=1.0)
    inflow: Literal["drees", "uniform", "pitt-peters", "peters-he"] = Field(
        "drees", description="Steady inflow of the trim and the periodic response: Glauert "
        "momentum with Drees's gradients, uniform momentum, steady Pitt-Peters from the "
        "thrust and the aerodynamic hub moments, or steady Peters-He from the trimmed lift "
        "distribution (flight.inflow_harmonics; an iteration of trims, quasi-steady loads) "
        "(inflow.SteadyInflow)")
    dynamic_inflow: Literal["none", "pitt-peters", "peters-he"] = Field(
        "none", description="Inflow of the stability equations: none, or the perturbation "
        "states of Pitt-Peters or Peters-He coupling the N blades in multiblade coordinates "
        "(inflow.PerturbationInflow; quasi-steady section loads)")
    inflow_harmonics: int = Field(
        1, ge=0, le=16, description="Highest harmonic of the Peters-He states, steady and "
        "dynamic (1: 3 states, 2: 6, 3: 10, 4: 15)")


BODY_COORDINATES = ("x", "y", "z", "roll", "pitch", "yaw")
BodyCoordinate = Literal["x", "y", "z", "roll", "pitch", "yaw"]


class BodyCoordinateSpec(Strict):
    """A support spring and damper on one body coordinate: N/m and N*s/m on x, y, z;
    N*m/rad and N*m*s/rad on roll, pitch, yaw."""

    stiffness: float = Field(0.0, ge=0.0, description="Support spring")
    damping: float = Field(0.0, ge=0.0, description="Support damper (in flight: the "
                           "body's aerodynamic damping)")


def _body_coordinates(value: object) -> object:
    """Parse each coordinate's spring and damper in the unit its coordinate takes."""
    if not isinstance(value, dict):
        return value
    out: dict[object, object] = {}
    for key, entry in value.items():
        if not isinstance(entry, dict) or key not in BODY_COORDINATES:
            out[key] = entry
            continue
        rotation = key in ("roll", "pitch", "yaw")
        parsed = dict(entry)
        for name, dims in (("stiffness", ("rotational_stiffness", "linear_stiffness")),
                           ("damping", ("rotational_damping", "linear_damping"))):
            if name in parsed:
                try:
                    parsed[name] = parse_quantity(parsed[name], dims[0 if rotation else 1], "")
                except InputError as exc:
                    raise PydanticCustomError(
                        "quantity", f"{key}.{name}: {exc.allowed}".replace("{", "(").replace(
                            "}", ")")) from None
        out[key] = parsed
    return out


BodyCoordinates = Annotated[dict[BodyCoordinate, BodyCoordinateSpec],
                            BeforeValidator(_body_coordinates)]


class BodySpec(Strict):
    """A rigid body under the hub (fuselage on its landing gear, a test stand, a gimbal):
    the rotor-body coupling of ground and air resonance (``rotorelastic stability
    --body``). Coordinates along and about X_H (aft), Y_H (starboard), Z_H (up) of the
    hub's nonrotating frame, about the body's centre of mass."""

    mass: Mass = Field(gt=0.0, description="Body mass, without the rotor's blades")
    inertia: dict[Literal["roll", "pitch", "yaw"], MomentOfInertia] = Field(
        default_factory=dict, description="Moments of inertia about the centre of mass "
        "(needed for each rotation the body moves in)")
    hub_position: tuple[Length, Length, Length] = Field(
        (0.0, 0.0, 0.0), description="The hub from the centre of mass: aft, starboard, up")
    ground: BodyCoordinates = Field(
        default_factory=dict, description="On the ground: the coordinates the body moves "
        "in, each with its support spring (required) and damper")
    air: BodyCoordinates = Field(
        default_factory=dict, description="In flight: the coordinates the body is free in, "
        "each with an optional damper (no springs)")
    support: Literal["ground", "air"] | None = Field(
        None, description="Which support the stability analysis takes (default: ground "
        "where given, else air); --body overrides")


class DissimilarBladeSpec(Strict):
    """One blade unlike the others (a lag damper inoperative, a mistuned hinge spring):
    its root and structural damping replace the blade's. The stability analysis then takes
    each blade with its own equilibrium and couples them in individual blade coordinates
    (Floquet theory over the revolution, periodic even in hover)."""

    blade: int = Field(ge=1, description="Which blade: 1 .. N, blade 1 at psi = 0 and the "
                       "others following in the direction of rotation")
    root: RootSpec | None = Field(None, description="Its root (replaces blade.root)")
    damping: DampingSpec | None = Field(None, description="Its structural damping "
                                        "(replaces blade.damping)")


class Case(Strict):
    """A whole case file."""

    name: str = ""
    description: str = ""
    preset: str | None = Field(None, description="Start from a preset rotor (model_rotor)")
    materials: dict[str, MaterialSpec] = Field(default_factory=dict)
    section: SectionSpec | None = None
    blade: BladeSpec | None = Field(None, description="Spanwise blade table, masses, damping")
    shear: Literal["kim", "unity", "none"] = "kim"
    rotor: RotorSpec | None = None
    vehicle: VehicleSpec | None = None
    flight: FlightSpec | None = None
    body: BodySpec | None = Field(None, description="A body under the hub for ground and "
                                  "air resonance")
    dissimilar_blades: tuple[DissimilarBladeSpec, ...] = Field(
        (), description="Blades unlike the others (stability only)")


class SweepSpec(Strict):
    """A sweep file: an analysis over the product of named axes."""

    analysis: Literal["modes", "stability"] = Field(description="Point analysis to run")
    fixed: dict[str, str | float | int] = Field(
        default_factory=dict, description="Parameters common to every point"
    )
    axes: dict[str, list[str | float | int]] = Field(
        description="Parameter name -> values; the sweep runs their product"
    )


WallName = Literal["top", "bottom", "left", "right"]


class DesignVariableSpec(Strict):
    """One design variable of a design file: a ply angle or a ply thickness of some walls
    of every box section it reaches."""

    name: str = Field(description="Its name in the results", min_length=1)
    type: Literal["angle", "thickness"] = Field(
        description="A ply angle (the walls' plies turned to sign times it) or the walls' "
        "ply thickness")
    walls: dict[WallName, float] = Field(
        description="The walls it sets, each with a sign (an angle's sign on that wall; a "
        "thickness takes +1)", min_length=1)
    plies: tuple[int, ...] | None = Field(
        None, description="The plies it turns (angle), from 1 at the outer surface; default "
        "every ply of the wall")
    stations: tuple[int, ...] | None = Field(
        None, description="The stations of a spanwise blade it sets (from 0); default every "
        "station with a box section")
    start: str | float = Field(description="Starting value (an angle or a length)")
    lower: str | float = Field(description="Least value")
    upper: str | float = Field(description="Largest value")


class DesignConditionSpec(Strict):
    """A flight condition of the objective."""

    mu: float = Field(ge=0.0, le=0.5, description="Advance ratio")
    ct_sigma: float | None = Field(None, gt=0.0, lt=0.3,
                                   description="C_T / sigma (default the case's)")


class FrequencyMarginSpec(Strict):
    """Rotating frequencies kept a margin away from every integer per rev."""

    modes: tuple[str, ...] = Field(
        description='Modes by kind and number: "flap 1", "lag 1", "torsion 1", ...',
        min_length=1)
    margin: float = Field(gt=0.0, lt=0.5, description="Least distance from n/rev (per rev)")


class SectionBoundsSpec(Strict):
    """Bounds on the properties of every tailored section, [least, largest] (null: none)."""

    axial: tuple[AxialStiffness | None, AxialStiffness | None] | None = Field(
        None, description="EA")
    torsion: tuple[BendingStiffness | None, BendingStiffness | None] | None = Field(
        None, description="GJ")
    flap: tuple[BendingStiffness | None, BendingStiffness | None] | None = Field(
        None, description="EI about the chord line")
    lag: tuple[BendingStiffness | None, BendingStiffness | None] | None = Field(
        None, description="EI about the flapwise axis")
    mass_per_length: tuple[MassPerLength | None, MassPerLength | None] | None = Field(
        None, description="Mass per length")


class DesignSpec(Strict):
    """A design file (``rotorelastic tailor --design``): the design variables, the flight
    conditions whose least lag damping is maximized, the constraints and the optimizer."""

    variables: tuple[DesignVariableSpec, ...] = Field(min_length=1)
    conditions: tuple[DesignConditionSpec, ...] = Field(
        min_length=1, description="Flight conditions: the least lag damping over them is "
        "maximized")
    trim: Literal["propulsive", "wind-tunnel"] = Field(
        "propulsive", description="Trim of every condition (hover: the thrust trim)")
    frequency_margin: FrequencyMarginSpec | None = None
    frequencies: dict[str, tuple[float | None, float | None]] = Field(
        default_factory=dict, description='Rotating frequency bounds per rev by mode, e.g. '
        '"torsion 1": [4.5, null]')
    section_bounds: SectionBoundsSpec | None = None
    method: Literal["slsqp", "cobyla"] = Field(
        "slsqp", description="SLSQP with total derivatives through the trim, or COBYLA "
        "(derivative-free)")
    max_iterations: int = Field(30, ge=1, le=500, description="Optimizer iterations at most")
    tolerance: float = Field(1e-4, gt=0.0, lt=1.0, description="Convergence tolerance "
                             "(SLSQP: of the least damping over its start value; COBYLA: "
                             "the final step as a fraction of each variable's range)")

