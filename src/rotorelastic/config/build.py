"""From validated case models to physics objects (the edge's one translation step)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rotorelastic.beam import Blade
from rotorelastic.beam.spanwise import (
    ConcentratedMass,
    Interpolation,
    RootHinge,
    SpanwiseSections,
    StructuralDamping,
)
from rotorelastic.config.loader import preset_layups, preset_materials, read_text_file
from rotorelastic.config.schema import (
    AnalyticAirfoilSpec,
    BladeSpec,
    BoxSectionSpec,
    Case,
    EngineeringSectionSpec,
    FESectionSpec,
    MaterialSpec,
    MatrixSectionSpec,
    RotorSpec,
    SectionSpec,
    StationSpec,
    WallsSpec,
)
from rotorelastic.constants import SEA_LEVEL_DENSITY, SEA_LEVEL_SPEED_OF_SOUND
from rotorelastic.errors import InputError
from rotorelastic.frames import GENERALIZED_STRAINS
from rotorelastic.section import (
    BoxSection,
    HoopReduction,
    Laminate,
    OrthotropicMaterial,
    PointMass,
    SectionMass,
    SectionProperties,
    ShearModel,
    box_section_properties,
    parse_layup,
)
from rotorelastic.section.box import WALL_NAMES

if TYPE_CHECKING:
    from rotorelastic.aero import SectionLoadModel, StationAirfoils
    from rotorelastic.aero.atmosphere import Air
    from rotorelastic.inflow import PerturbationInflow, SteadyInflow
    from rotorelastic.models import Aerodynamics, Models
    from rotorelastic.rotor import RotorModel

# The aerodynamics, inflow and rotor modules are imported by the functions that build
# them: a blade alone (``build_blade``, the modes and the blade-file commands) loads none.


@dataclass(frozen=True)
class SectionModel:
    """A section ready for analysis: its properties and, for a box, the box itself."""

    properties: SectionProperties
    box: BoxSection | None
    layups: dict[str, str] | None
    hoop: HoopReduction | None = HoopReduction.WALL  # None: not a membrane model (fe)


def material_from_spec(name: str, spec: MaterialSpec) -> OrthotropicMaterial:
    return OrthotropicMaterial(name, spec.E1, spec.E2, spec.G12, spec.nu12, spec.density)


def resolve_material(case: Case, name: str, field: str) -> tuple[OrthotropicMaterial, MaterialSpec]:
    known = {**preset_materials(), **case.materials}
    if name not in known:
        raise InputError(field, name, f"known materials: {', '.join(sorted(known))}")
    spec = known[name]
    try:
        return material_from_spec(name, spec), spec
    except InputError as exc:
        raise exc.located(f"materials.{name}") from None


def resolve_walls(spec: BoxSectionSpec | FESectionSpec, where: str = "section"
                  ) -> dict[str, str]:
    if spec.layup is not None and spec.walls is not None:
        raise InputError(
            f"{where}.layup", spec.layup, "give either layup (a preset) or walls, not both"
        )
    if spec.walls is not None:
        walls: WallsSpec = spec.walls
    elif spec.layup is not None:
        layups = preset_layups()
        if spec.layup not in layups:
            raise InputError(f"{where}.layup", spec.layup, f"known layups: {', '.join(layups)}")
        walls = layups[spec.layup]
    else:
        raise InputError(f"{where}.walls", "(missing)", "give walls or a preset layup name")
    return {name: getattr(walls, name) for name in WALL_NAMES}


def wall_ply_thicknesses(case: Case, spec: BoxSectionSpec | FESectionSpec,
                         where: str = "section") -> dict[str, float]:
    """The ply thickness of each wall of a box spec (m): its ``wall_ply_thickness``, else
    the section's ``ply_thickness``, else the material's."""
    assert spec.material is not None
    _, mspec = resolve_material(case, spec.material, f"{where}.material")
    thickness = spec.ply_thickness if spec.ply_thickness is not None else mspec.ply_thickness
    if thickness is None:
        raise InputError(f"{where}.ply_thickness", "(missing)", "the material gives none; state it")
    if not thickness > 0:
        raise InputError(f"{where}.ply_thickness", thickness, "must be a positive length")
    own = spec.wall_ply_thickness
    per_wall = {name: thickness if own is None or getattr(own, name) is None
                else float(getattr(own, name)) for name in WALL_NAMES}
    for name, t in per_wall.items():
        if not (math.isfinite(t) and t > 0):
            raise InputError(f"{where}.wall_ply_thickness.{name}", t,
                             "must be a positive length")
    return per_wall


def build_box(
    case: Case,
    spec: BoxSectionSpec | FESectionSpec,
    walls: dict[str, str] | None = None,
    where: str = "section",
) -> BoxSection:
    """The box of a case (``walls`` overrides the case's layups)."""
    if isinstance(spec, FESectionSpec):
        _check_fe_box(spec, where)
    assert spec.material is not None and spec.width is not None and spec.height is not None
    material, _ = resolve_material(case, spec.material, f"{where}.material")
    layups = walls if walls is not None else resolve_walls(spec, where)
    per_wall = wall_ply_thicknesses(case, spec, where)
    laminates = {
        name: Laminate.from_angles(parse_layup(text, f"{where}.walls.{name}"), material,
                                   per_wall[name])
        for name, text in layups.items()
    }
    masses = tuple(
        PointMass(p.mass_per_length, p.y, p.z, p.polar_inertia) for p in spec.nonstructural_mass
    )
    return BoxSection(
        spec.width,
        spec.height,
        **laminates,
        centre=(spec.centre.y, spec.centre.z),
        nonstructural=masses,
    )


def build_section(case: Case, shear: ShearModel | None = None) -> SectionModel:
    """Section properties of a case (its uniform ``section``, or the first station)."""
    spec = case.section
    where = "section"
    if spec is None and case.blade is not None and isinstance(case.blade.stations, tuple):
        spec, where = case.blade.stations[0].section, "blade.stations[0].section"
    if spec is None:
        raise InputError(
            "section", "(missing)", "the case needs a section (box, properties, matrix or fe)"
        )
    return section_from_spec(case, spec, shear, where)


def station_sections(
    case: Case, shear: ShearModel | None = None
) -> tuple[tuple[float, SectionModel], ...]:
    """Every station of a spanwise blade as (radial station r in m, section), from its
    table or its blade file; a uniform blade has none."""
    spec = case.blade
    if spec is None:
        return ()
    if isinstance(spec.stations, tuple):
        return tuple(
            (st.radius, section_from_spec(case, st.section, shear, f"blade.stations[{i}].section"))
            for i, st in enumerate(spec.stations)
        )
    if spec.file is not None and case.rotor is not None:
        table = read_blade_file(spec.file.format, spec.file.path, case.rotor.radius,
                                case.rotor.hub_length)
        return tuple(
            (r, SectionModel(p if shear is None else p.with_shear_model(shear), None, None))
            for r, p in zip(table.stations, table.sections, strict=True)
        )
    return ()


def section_from_spec(
    case: Case, spec: SectionSpec, shear: ShearModel | None = None, where: str = "section"
) -> SectionModel:
    """The section of one section spec (errors located under ``where``)."""
    model = shear if shear is not None else ShearModel(case.shear)
    if isinstance(spec, BoxSectionSpec):
        walls = resolve_walls(spec, where)
        box = build_box(case, spec, walls, where)
        hoop = HoopReduction(spec.hoop_reduction)
        return SectionModel(box_section_properties(box, model, hoop), box, walls, hoop)
    if isinstance(spec, FESectionSpec):
        if spec.mesh is not None:
            return SectionModel(fe_mesh_properties(case, spec, model, where), None, None, None)
        walls = resolve_walls(spec, where)
        box = build_box(case, spec, walls, where)
        return SectionModel(fe_box_properties(case, spec, box, model, where), box, walls, None)
    try:
        mass = SectionMass(
            spec.mass_per_length,
            (spec.mass_centre.y, spec.mass_centre.z),
            spec.inertia_flap,
            spec.inertia_lag,
            getattr(spec, "inertia_product", 0.0),
        )
    except InputError as exc:
        raise _relocate(exc, where) from None
    if isinstance(spec, EngineeringSectionSpec):
        couplings = {}
        for key, value in spec.couplings.items():
            parts = key.split("/")
            if len(parts) != 2:
                raise InputError(f"{where}.couplings.{key}", key, 'keys read "row/column"')
            couplings[(parts[0], parts[1])] = value
        try:
            props = SectionProperties.from_engineering(
                axial=spec.axial,
                torsion=spec.torsion,
                flap=spec.flap,
                lag=spec.lag,
                mass=mass,
                shear_chordwise=spec.shear_chordwise,
                shear_flapwise=spec.shear_flapwise,
                couplings=couplings,
                shear_correction=spec.shear_correction,
                shear_model=shear
                if shear is not None
                else (ShearModel(case.shear) if spec.shear_chordwise is not None else None),
            )
        except InputError as exc:
            raise _relocate(exc, where) from None
        return SectionModel(props, None, None)
    assert isinstance(spec, MatrixSectionSpec)
    try:
        props = SectionProperties.from_matrix(
            spec.matrix,
            mass,
            spec.order or GENERALIZED_STRAINS,
            spec.signs,
            shear
            if shear is not None
            else (ShearModel(case.shear) if "shear" in case.model_fields_set else ShearModel.UNITY),
        )
    except InputError as exc:
        raise _relocate(exc, where) from None
    return SectionModel(props, None, None)


def fe_box_properties(case: Case, spec: FESectionSpec, box: BoxSection, shear: ShearModel,
                      where: str = "section") -> SectionProperties:
    """The finite-element analysis of a case's box: its 6x6 (shear model ``UNITY``, or
    ``NONE`` for a shear-rigid beam) and the mass of the meshed plies and point masses."""
    section = fe_box_section(spec, box, where)
    mass = section.mass
    for point in box.nonstructural:
        mass = mass + point.section_mass()
    model = ShearModel.NONE if shear is ShearModel.NONE else ShearModel.UNITY
    return SectionProperties.from_uniform(section.stiffness, mass, model,
                                          nonuniform=section.stiffness)


def fe_box_section(spec: FESectionSpec, box: BoxSection, where: str = "section"):
    """The meshed and solved box of an ``fe`` section (``section.fe.FESection``, the walls
    only: the nonstructural masses are the case's)."""
    from rotorelastic.section.fe import ElasticMaterial, ElementType, fe_section
    from rotorelastic.section.fe_mesh import box_mesh

    ply = box.top.plies[0]
    try:
        solid = ElasticMaterial.transversely_isotropic(ply.material, spec.nu23, spec.G23)
    except InputError as exc:
        raise InputError(f"{where}.nu23", spec.nu23, exc.allowed) from None
    size = spec.element_size if spec.element_size is not None else 2.0 * ply.thickness
    if not size > 0:
        raise InputError(f"{where}.element_size", size, "a positive length")
    kind = ElementType.QUAD9 if spec.element == "quad9" else ElementType.QUAD4
    try:
        mesh = box_mesh(box, {ply.material.name: solid}, size, spec.elements_per_ply, kind)
    except InputError as exc:
        raise _relocate(exc, where) from None
    return fe_section(mesh)


_FE_BOX_ONLY = ("width", "height", "material", "ply_thickness", "layup", "walls",
                "wall_ply_thickness", "element_size")
_FE_MESH_ONLY = ("mesh_unit", "materials", "cell_data")


def _check_fe_box(spec: FESectionSpec, where: str) -> None:
    """An ``fe`` box has its outline and ply material, and none of a mesh file's keys."""
    for name in ("width", "height", "material"):
        if getattr(spec, name) is None:
            raise InputError(f"{where}.{name}", "(missing)",
                             "required for the box (or give a mesh file: mesh)")
    for name in _FE_MESH_ONLY:
        if getattr(spec, name) is not None:
            raise InputError(f"{where}.{name}", getattr(spec, name),
                             "only with a mesh file (mesh)")


def fe_mesh_section(case: Case, spec: FESectionSpec, where: str = "section"):
    """The solved section of an ``fe`` section's mesh file (``section.fe.FESection``)."""
    from rotorelastic.config.section_mesh import MeshRegion, read_section_mesh
    from rotorelastic.section.fe import ElasticMaterial, fe_section

    if spec.mesh is None:
        raise InputError(f"{where}.mesh", "(missing)", "a mesh file")
    for name in _FE_BOX_ONLY:
        if getattr(spec, name) is not None:
            raise InputError(f"{where}.{name}", getattr(spec, name),
                             "the box's; a mesh file's section takes materials by cell tag")
    if "elements_per_ply" in spec.model_fields_set or "element" in spec.model_fields_set:
        name = "elements_per_ply" if "elements_per_ply" in spec.model_fields_set else "element"
        raise InputError(f"{where}.{name}", getattr(spec, name),
                         "the box's mesh setting; a mesh file has its own elements")
    if spec.mesh_unit is None:
        raise InputError(f"{where}.mesh_unit", "(missing)",
                         'the length of one unit of the mesh coordinates, e.g. "1 mm"')
    if not spec.materials:
        raise InputError(f"{where}.materials", "(missing)",
                         "a material for each cell tag of the mesh")
    regions = {}
    for key, region in spec.materials.items():
        ply, _ = resolve_material(case, region.material, f"{where}.materials.{key}.material")
        try:
            solid = ElasticMaterial.transversely_isotropic(ply, spec.nu23, spec.G23)
        except InputError as exc:
            raise InputError(f"{where}.nu23", spec.nu23, exc.allowed) from None
        regions[key] = MeshRegion(solid, region.fibre_angle, region.wall_angle)
    try:
        mesh = read_section_mesh(spec.mesh, spec.mesh_unit, regions, spec.cell_data, where)
    except InputError as exc:
        raise _relocate(exc, where) from None
    return fe_section(mesh)


def fe_mesh_properties(case: Case, spec: FESectionSpec, shear: ShearModel,
                       where: str = "section") -> SectionProperties:
    """The finite-element analysis of an ``fe`` section's mesh file, as the beam takes
    it: its 6x6 and the mass of its cells and point masses."""
    section = fe_mesh_section(case, spec, where)
    mass = section.mass
    for p in spec.nonstructural_mass:
        mass = mass + PointMass(p.mass_per_length, p.y, p.z, p.polar_inertia).section_mass()
    model = ShearModel.NONE if shear is ShearModel.NONE else ShearModel.UNITY
    return SectionProperties.from_uniform(section.stiffness, mass, model,
                                          nonuniform=section.stiffness)


def fe_spec_section(case: Case, spec: FESectionSpec, where: str = "section"):
    """The solved section of an ``fe`` section spec, a box or a mesh file (the point
    masses are the case's, not the section's)."""
    if spec.mesh is not None:
        return fe_mesh_section(case, spec, where)
    return fe_box_section(spec, build_box(case, spec, resolve_walls(spec, where), where), where)


def _relocate(exc: InputError, where: str) -> InputError:
    """An error of a section's field placed under ``where`` instead of ``section``."""
    field = exc.field
    if field.startswith("section."):
        field = f"{where}.{field[len('section.'):]}"
    elif not field.startswith(where):
        field = f"{where}.{field}"
    return type(exc)(field, exc.value, exc.allowed, exc.detail)


@dataclass(frozen=True)
class BladeAero:
    """Spanwise aerodynamic description of a case's blade (SI, radial station r in m)."""

    chord_at: object | None = None
    elastic_axis_at: object | None = None
    root_cutout: float | None = None
    airfoils: StationAirfoils | None = None


def airfoil_from_spec(spec: object, where: str, cache: dict | None = None):
    """The airfoil of a case entry: a name, a C81 table or an OpenFAST AeroDyn polar file
    (already resolved; told apart by the polar's ``NumAlf`` line), or analytic."""
    from rotorelastic.aero import (
        AnalyticAirfoil,
        Compressibility,
        is_aerodyn_polar,
        naca0012,
        parse_aerodyn_polar,
        parse_c81,
        thin_airfoil,
    )

    cache = {} if cache is None else cache
    if isinstance(spec, AnalyticAirfoilSpec):
        return AnalyticAirfoil(
            lift_slope_incompressible=spec.lift_slope,
            zero_lift=spec.zero_lift,
            cd0=spec.cd0,
            cd1=spec.cd1,
            cd2=spec.cd2,
            cm0=spec.cm0,
            x_ac=spec.aerodynamic_centre,
            compressibility=Compressibility(spec.compressibility),
        )
    name = str(spec)
    if name not in cache:
        if name == "naca0012":
            cache[name] = naca0012()
        elif name == "thin":
            cache[name] = thin_airfoil()
        else:
            text = read_text_file(Path(name), where)
            try:
                cache[name] = (parse_aerodyn_polar(text, Path(name).name)
                               if is_aerodyn_polar(text) else parse_c81(text))
            except InputError as exc:
                raise InputError(f"{where} ({name}): {exc.field}", exc.value, exc.allowed,
                                 exc.detail) from None
    return cache[name]


def _station_airfoils(spec: BladeSpec, rotor) -> StationAirfoils | None:
    from rotorelastic.aero import StationAirfoils

    stations = spec.stations if isinstance(spec.stations, tuple) else ()
    if spec.airfoil is None and not any(st.airfoil is not None for st in stations):
        return None
    cache: dict = {}
    default = spec.airfoil if spec.airfoil is not None else "naca0012"
    if not stations:
        return StationAirfoils((rotor.radius,), (airfoil_from_spec(default, "blade.airfoil",
                                                                   cache),))
    foils = tuple(
        airfoil_from_spec(
            st.airfoil if st.airfoil is not None else default,
            f"blade.stations[{i}].airfoil" if st.airfoil is not None else "blade.airfoil",
            cache,
        )
        for i, st in enumerate(stations)
    )
    return StationAirfoils(
        tuple(st.radius for st in stations), foils, constant=spec.interpolation == "constant"
    )


def _station_sections(
    case: Case, spec: BladeSpec, shear: ShearModel | None
) -> tuple[tuple[float, ...], tuple[SectionProperties, ...]]:
    stations: tuple[StationSpec, ...] = spec.stations  # type: ignore[assignment]
    radii = tuple(st.radius for st in stations)
    sections = tuple(
        section_from_spec(case, st.section, shear, f"blade.stations[{i}].section").properties
        for i, st in enumerate(stations)
    )
    return radii, sections


def build_blade(
    case: Case,
    shear: ShearModel | None = None,
    n_elements: int = 6,
    section: SectionProperties | None = None,
) -> Blade:
    """The hingeless blade of a case: the rotor of ``case.rotor`` with the case's sections.

    Without ``blade`` the section is uniform along the span (the seed's model rotor);
    ``section`` overrides the case's. With ``blade.stations`` (or a blade file) the
    sections vary along the span, the mesh has element boundaries at the stations, the
    point masses and the root cut-out, and at least ``max(n_elements,
    blade.min_elements)`` elements.
    """
    rotor = case.rotor
    if rotor is None:
        raise InputError("rotor", "(missing)", "the case needs a rotor (or preset: model_rotor)")
    spec = case.blade
    tabled = spec is not None and (spec.stations is not None or spec.file is not None)
    if spec is not None and spec.stations is not None and spec.file is not None:
        raise InputError("blade.file", spec.file.path, "give either stations or a file, not both")
    if spec is not None and spec.stations is not None and isinstance(spec.stations, str):
        raise InputError(
            "blade.stations", spec.stations, "a CSV file is read by load_case (relative paths)"
        )
    hub_length, precone, radius = rotor.hub_length, rotor.precone, rotor.radius
    twist: tuple[tuple[float, float], ...] = ()
    masses: list[ConcentratedMass] = []
    root_pitch = 0.0
    file_damping = None
    structural_twist: tuple[tuple[tuple[float, float], ...], str] | None = None
    sections_spec: object
    if tabled and section is None:
        assert spec is not None
        if spec.file is not None:
            table = read_blade_file(spec.file.format, spec.file.path, rotor.radius,
                                    rotor.hub_length)
            _check_agrees("blade.file radius", table.radius, "rotor.radius", rotor.radius)
            hub_length, root_pitch = table.hub_radius, table.pitch
            if spec.file.format == "bmodes":  # the only one of the files holding a precone
                precone = table.precone
            radii, sections = table.stations, table.sections
            file_damping = _file_damping(table, spec.damping is None)
            twist = tuple(zip(table.stations, table.twist, strict=True))
            if spec.file.format != "beamdyn":  # a BeamDyn blade file alone has no twist
                structural_twist = (twist, f"{spec.file.path}: twist")
            masses += list(table.point_masses)
        else:
            radii, sections = _station_sections(case, spec, shear)
            twist = tuple((st.radius, st.twist) for st in spec.stations)  # type: ignore[union-attr]
            if any("twist" in st.model_fields_set for st in spec.stations):  # type: ignore[union-attr]
                structural_twist = (twist, "blade.stations twist")
            if not any(t for _, t in twist):
                twist = ()
        try:
            sections_spec = SpanwiseSections(radii, sections, Interpolation(spec.interpolation))
        except InputError as exc:
            raise exc from None
        if radii[0] > hub_length * (1 + 1e-9) + 1e-12 or radii[-1] < radius * (1 - 1e-9):
            raise InputError(
                "blade.stations",
                f"r = {radii[0]:.6g} .. {radii[-1]:.6g} m",
                f"must span the blade from the root ({hub_length:.6g} m) to the tip "
                f"({radius:.6g} m)",
            )
        if shear is not None:
            sections_spec = sections_spec.with_shear_model(shear)
        props_for_mass = sections_spec(0.5 * (hub_length + radius))
    else:
        props = section if section is not None else build_section(case, shear).properties
        if shear is not None:
            props = props.with_shear_model(shear)
        sections_spec = props
        props_for_mass = props
    if rotor.mass_per_length is not None and not tabled:
        m = props_for_mass.mass.mass_per_length
        if abs(m - rotor.mass_per_length) > 0.02 * rotor.mass_per_length:
            raise InputError(
                "rotor.mass_per_length",
                rotor.mass_per_length,
                f"must agree within 2 % with the section's mass per length ({m:.5g} kg/m); "
                "adjust the nonstructural mass",
            )
    breakpoints: list[float] = []
    damping = file_damping
    if spec is not None:
        for i, pm in enumerate(spec.point_masses):
            try:
                masses.append(
                    ConcentratedMass(pm.radius, pm.mass, pm.y, pm.z, pm.inertia_flap,
                                     pm.inertia_lag)
                )
            except InputError as exc:
                raise InputError(f"blade.point_masses[{i}]", exc.value, exc.allowed) from None
        if spec.damping is not None:
            d = spec.damping
            damping = StructuralDamping(d.flap, d.lag, d.torsion, d.stiffness_proportional)
        if spec.root_cutout is not None:
            if not hub_length <= spec.root_cutout < radius:
                raise InputError(
                    "blade.root_cutout",
                    spec.root_cutout,
                    f"a radial station on the blade, {hub_length:.6g} <= r < {radius:.6g} (m)",
                )
            breakpoints.append(spec.root_cutout)
        n_elements = max(int(n_elements), spec.min_elements) if tabled else int(n_elements)
    aerodyn = case_aerodyn(case)
    if aerodyn is not None:
        twist = _aerodyn_twist(aerodyn, _aerodyn_radii(aerodyn, hub_length, radius),
                               structural_twist)
    root = None
    if spec is not None and spec.root is not None:
        rs = spec.root
        bearing = rs.pitch_bearing
        if bearing is not None and bearing.radius is not None and not math.isclose(
                bearing.radius, hub_length, rel_tol=0.0, abs_tol=1e-9 * radius):
            raise InputError(
                "blade.root.pitch_bearing.radius", bearing.radius,
                f"the blade root, r = rotor.hub_length = {hub_length:.6g} m (a bearing "
                "outboard of the root, with the blade inboard of it clamped in torsion, is "
                "not modelled)")
        try:
            root = RootHinge(rs.flap_hinge, rs.lag_hinge, rs.flap_spring, rs.lag_spring,
                             rs.lag_damper,
                             None if bearing is None else bearing.stiffness,
                             0.0 if bearing is None else bearing.pitch_flap,
                             0.0 if bearing is None else bearing.pitch_lag)
        except InputError as exc:
            raise exc.located("blade") from None
    try:
        return Blade(
            radius=radius,
            rotor_speed=rotor.rotor_speed,
            sections=sections_spec,  # type: ignore[arg-type]
            hub_length=hub_length,
            precone=precone,
            root_pitch=root_pitch,
            pretwist=rotor.pretwist,
            n_elements=n_elements,
            twist=twist,
            point_masses=tuple(masses),
            breakpoints=tuple(breakpoints),
            damping=damping,
            root=root,
        )
    except InputError as exc:
        if exc.field.startswith("point_masses"):
            raise exc.located("blade") from None
        raise


def _file_damping(table, use: bool) -> StructuralDamping | None:
    """The structural damping a blade file gives (BModes/ElastoDyn modal ratios, BeamDyn
    stiffness-proportional mu: one beta where the six are equal, else per strain,
    ``StructuralDamping.strain_proportional``), unless the case gives ``blade.damping``."""
    if not use:
        return None
    modal = table.damping or {}
    mu = table.stiffness_damping
    beta = 0.0
    per_strain = None
    if mu is not None and any(mu):
        if max(mu) - min(mu) > 1e-12 * max(abs(m) for m in mu):
            per_strain = tuple(float(m) for m in mu)  # BeamDyn's per-strain mu
        else:
            beta = float(mu[0])
    if not any(modal.values()) and beta == 0.0 and per_strain is None:
        return None
    return StructuralDamping(modal.get("flap", 0.0), modal.get("lag", 0.0),
                             modal.get("torsion", 0.0), beta, per_strain)


def _check_agrees(name: str, value: float, other: str, other_value: float) -> None:
    if abs(value - other_value) > 1e-6 * max(abs(other_value), 1e-12):
        raise InputError(name, value, f"must equal {other} ({other_value:.6g} m)")


def read_blade_file(fmt: str, path: str, radius: float, hub_length: float):
    """A blade file as a ``BladeTable`` (``config.bladefiles``)."""
    from rotorelastic.config import bladefiles

    if fmt == "bmodes":
        return bladefiles.read_bmodes(path)
    if fmt == "elastodyn":
        return bladefiles.read_elastodyn_blade(path, radius=radius, hub_radius=hub_length)
    if fmt == "beamdyn":
        return bladefiles.read_beamdyn_blade(path, radius=radius, hub_radius=hub_length)
    if fmt == "beamdyn_primary":
        return bladefiles.read_beamdyn(path, hub_radius=hub_length)
    raise InputError("blade.file.format", fmt, "bmodes, beamdyn, beamdyn_primary or elastodyn")


TWIST_AGREEMENT = math.radians(1.0)
"""Largest difference (rad) between the AeroDyn twist and a structural twist the case also
gives (ElastoDyn StrcTwst, BModes str_tw, BeamDyn initial_twist, station twists): the NREL
5-MW's two files, AeroDyn's coarse table interpolated at ElastoDyn's stations, differ by
0.41 deg near the root, the IEA 15-MW's by 0.03 deg."""

AERODYN_TIP_TOLERANCE = 1e-3
"""How far short of the tip (in blade lengths) AeroDyn's last node may lie: the NREL 5-MW
file's ends at 61.4999 of 61.5 m (1.6e-6)."""


def case_aerodyn(case: Case):
    """The OpenFAST AeroDyn model of the case's ``blade.aerodyn``
    (``config.bladefiles.read_aerodyn``), or None without one.

    Raises
    ------
    InputError
        The case also gives what AeroDyn gives: ``blade.airfoil``, a station's ``chord``,
        ``airfoil`` or ``aerodynamic_centre``, or a ``rotor.pretwist`` (AeroDyn's twist is
        the whole built-in twist); or the files are refused by the reader.
    """
    spec = case.blade
    if spec is None or spec.aerodyn is None:
        return None
    if spec.airfoil is not None:
        raise InputError("blade.airfoil", spec.airfoil, "none with blade.aerodyn: the "
                         "airfoils are AeroDyn's (its AFNames, by each node's BlAFID)")
    for i, st in enumerate(spec.stations if isinstance(spec.stations, tuple) else ()):
        for name in ("chord", "airfoil", "aerodynamic_centre"):
            if name in st.model_fields_set:
                raise InputError(f"blade.stations[{i}].{name}", getattr(st, name),
                                 "none with blade.aerodyn: the stations give the structure, "
                                 "AeroDyn the chord, airfoils and aerodynamic centre")
    if case.rotor is not None and case.rotor.pretwist != 0.0:
        raise InputError("rotor.pretwist", case.rotor.pretwist,
                         "0 with blade.aerodyn: AeroDyn's BlTwist is the whole built-in twist")
    from rotorelastic.config import bladefiles

    ad = spec.aerodyn
    return bladefiles.read_aerodyn(ad.file, blade=ad.blade, ignore_prebend=ad.ignore_prebend)


def _aerodyn_radii(aerodyn, hub_length: float, radius: float) -> np.ndarray:
    """Radial stations r = hub_length + BlSpn (m) of the AeroDyn nodes, the last at the
    tip (within ``AERODYN_TIP_TOLERANCE`` of the blade length, short of it)."""
    blade = aerodyn.blade
    length = radius - hub_length
    last = blade.span[-1]
    if not length * (1 - AERODYN_TIP_TOLERANCE) <= last <= length * (1 + 1e-9):
        raise InputError(f"{blade.source}:{blade.lines[-1]}: BlSpn", last,
                         f"the blade tip, rotor.radius - rotor.hub_length = {length:.6g} m "
                         f"(within {AERODYN_TIP_TOLERANCE:.1%} short of it): AeroDyn's "
                         "span runs from the root to the tip")
    return hub_length + np.asarray(blade.span)


def _aerodyn_twist(aerodyn, radii: np.ndarray, structural) -> tuple[tuple[float, float], ...]:
    """The built-in twist table of the AeroDyn nodes (rad at r in m), checked against a
    structural twist ``(table, where)`` the case also gives (``TWIST_AGREEMENT``)."""
    twist = np.asarray(aerodyn.blade.twist)
    if structural is not None and structural[0]:
        table, where = structural
        r = np.array([p[0] for p in table])
        given = np.array([p[1] for p in table])
        there = np.interp(r, radii, twist)
        k = int(np.argmax(np.abs(there - given)))
        if abs(there[k] - given[k]) > TWIST_AGREEMENT:
            raise InputError(
                where, f"{math.degrees(given[k]):.4g} deg at r = {r[k]:.4g} m",
                f"within {math.degrees(TWIST_AGREEMENT):g} deg of the AeroDyn twist there, "
                f"{math.degrees(there[k]):.4g} deg (-BlTwist of {aerodyn.blade.source}): "
                "one built-in twist turns the chord and the section's axes, and the "
                "AeroDyn twist, which sets the angle of attack, is the one used")
    return tuple((float(r), float(t)) for r, t in zip(radii, twist, strict=True))


def _aerodyn_aero(rotor: RotorSpec, spec: BladeSpec, aerodyn) -> BladeAero:
    """Chord, elastic axis and airfoils along the span from the case's AeroDyn model."""
    hub_length = rotor.hub_length
    if spec.file is not None and spec.file.format == "bmodes":
        hub_length = read_blade_file("bmodes", spec.file.path, rotor.radius,
                                     rotor.hub_length).hub_radius
    blade = aerodyn.blade
    r = _aerodyn_radii(aerodyn, hub_length, rotor.radius)
    c = np.asarray(blade.chord)
    if np.any(c >= rotor.radius):
        k = int(np.argmax(c >= rotor.radius))
        raise InputError(f"{blade.source}:{blade.lines[k]}: BlChord", float(c[k]),
                         f"a chord below the rotor radius ({rotor.radius:.6g} m)")
    fraction = 0.25 + np.asarray(blade.aerodynamic_centre) / c
    if np.any(fraction < -0.5) or np.any(fraction > 1.5):
        k = int(np.argmax((fraction < -0.5) | (fraction > 1.5)))
        raise InputError(f"{blade.source}:{blade.lines[k]}: BlCrvAC, BlSwpAC",
                         float(blade.aerodynamic_centre[k]),
                         "an aerodynamic centre within about a chord of the pitch axis "
                         "(the axis -0.5 to 1.5 chords aft of the leading edge)")
    constant = spec.interpolation == "constant"

    def table(values: np.ndarray):
        return _station_interpolant(r, values, constant)

    from rotorelastic.aero import StationAirfoils

    cache: dict = {}
    foils = tuple(
        airfoil_from_spec(aerodyn.airfoils[k - 1],
                          f"{aerodyn.source}:{aerodyn.airfoil_lines[k - 1]}: AFNames({k})",
                          cache)
        for k in blade.airfoil_ids)
    return BladeAero(table(c), table(fraction), spec.root_cutout,
                     StationAirfoils(tuple(float(x) for x in r), foils, constant=constant))


def _station_interpolant(r: np.ndarray, values: np.ndarray, constant: bool):
    """``values`` given at the stations ``r`` as a function of the radius: linear between
    them, or held from each station to the next (``constant``)."""
    def at(x):
        x = np.asarray(x, float)
        if constant:
            i = np.clip(np.searchsorted(r, x, side="right") - 1, 0, len(r) - 1)
            return values[i]
        return np.interp(x, r, values)

    return at


def blade_aero(case: Case) -> BladeAero:
    """Spanwise chord, elastic axis, root cut-out and airfoils of a case's blade: from its
    stations, or from its AeroDyn model (``blade.aerodyn``, :func:`case_aerodyn`)."""
    spec = case.blade
    rotor = case.rotor
    if spec is None or rotor is None:
        return BladeAero()
    aerodyn = case_aerodyn(case)
    if aerodyn is not None:
        return _aerodyn_aero(rotor, spec, aerodyn)
    chord_at = elastic_axis_at = None
    if isinstance(spec.stations, tuple):
        r = np.array([st.radius for st in spec.stations])
        c = np.array([st.chord if st.chord is not None else rotor.aerodynamic_chord
                      for st in spec.stations])
        if np.any(c <= 0) or np.any(c >= rotor.radius):
            bad = int(np.argmax((c <= 0) | (c >= rotor.radius)))
            raise InputError(
                f"blade.stations[{bad}].chord", float(c[bad]), "0 < chord < rotor radius"
            )
        offset = np.array([st.aerodynamic_centre for st in spec.stations])
        constant = spec.interpolation == "constant"

        def table(values: np.ndarray):
            return _station_interpolant(r, values, constant)

        if np.any(c != rotor.aerodynamic_chord):
            chord_at = table(c)
        if np.any(offset != 0.0):
            fraction = 0.25 + offset / c
            if np.any(fraction < -0.5) or np.any(fraction > 1.5):
                bad = int(np.argmax((fraction < -0.5) | (fraction > 1.5)))
                raise InputError(
                    f"blade.stations[{bad}].aerodynamic_centre",
                    float(offset[bad]),
                    "an offset within about a chord of the elastic axis",
                )
            elastic_axis_at = table(fraction)
    return BladeAero(chord_at, elastic_axis_at, spec.root_cutout, _station_airfoils(spec, rotor))


def build_rotor_model(
    case: Case,
    shear: ShearModel | None = None,
    *,
    n_modes: int | None = None,
    mode_selection: tuple[int, ...] | None = None,
    aero: SectionLoadModel | None = None,
    reference_pitch: float = math.radians(8.0),
    n_elements: int = 6,
    blade: Blade | None = None,
) -> RotorModel:
    """The case's rotor: blade, modal basis, aerodynamics (the seam of the solvers).

    The basis is the package's default (``modes.basis.DEFAULT_BASIS``: 3 flap, 2 lag,
    2 torsion modes and the lowest remaining one; with ``rotor.axial: modal`` the
    extension mode instead of that one) unless ``n_modes`` (the lowest non-axial modes)
    or ``mode_selection`` (indices) asks for another: every route to a trim or a
    stability point takes this rotor, so that a case has one answer.

    The tip Mach number is the rotor's tip speed over the sea-level speed of sound
    (``rotorelastic.constants``); the modes are taken about the steady state at
    ``reference_pitch`` (rad, collective at 0.75 R); ``rotor.axial`` sets the
    :class:`~rotorelastic.rotor.AxialTreatment` and ``rotor.tip_loss`` the
    :class:`~rotorelastic.rotor.model.TipLoss`.

    ``blade``: the case's blade built already (``build_blade(case, shear, n_elements)``)
    at any rotor speed, which ``rotor.rotor_speed`` replaces: the sections, the mesh and
    the blade's structure do not depend on the speed, so that a sweep over rotor speed
    builds them once (the modes and the steady state are the speed's).
    """
    from rotorelastic.modes.basis import DEFAULT_BASIS, MODAL_AXIAL_BASIS
    from rotorelastic.rotor import AxialTreatment, build_rotor
    from rotorelastic.rotor.model import TipLoss

    rotor = case.rotor
    if rotor is None:
        raise InputError("rotor", "(missing)", "the case needs a rotor (or preset: model_rotor)")
    if blade is None:
        blade = build_blade(case, shear, n_elements)
    elif blade.rotor_speed != rotor.rotor_speed:
        blade = dataclasses.replace(blade, rotor_speed=rotor.rotor_speed)
    spanwise = blade_aero(case)
    axial = AxialTreatment(rotor.axial)
    air = flight_air(case)
    density = None if air is None else air.density
    if rotor.lock_number is None and density is None:
        density = SEA_LEVEL_DENSITY  # the Lock number of the blade in sea-level air
    speed_of_sound = SEA_LEVEL_SPEED_OF_SOUND if air is None else air.speed_of_sound
    counts = None
    if n_modes is None and mode_selection is None:
        counts = MODAL_AXIAL_BASIS if axial is AxialTreatment.MODAL else DEFAULT_BASIS
    return build_rotor(
        blade,
        blades=rotor.blades,
        chord=rotor.aerodynamic_chord,
        lock_number=rotor.lock_number,
        aero=aero,
        tip_mach=rotor.rotor_speed * rotor.radius / speed_of_sound,
        density=density,
        n_modes=6 if n_modes is None else n_modes,
        reference_pitch=reference_pitch,
        mode_selection=mode_selection,
        mode_counts=counts,
        chord_at=spanwise.chord_at,  # type: ignore[arg-type]
        elastic_axis_at=spanwise.elastic_axis_at,  # type: ignore[arg-type]
        aero_start=spanwise.root_cutout,
        airfoils=spanwise.airfoils,
        axial_treatment=axial,
        tip_loss=TipLoss(rotor.tip_loss),
    )


def flight_air(case: Case) -> Air | None:
    """The air of the case's flight (``flight.density``, ``flight.altitude``,
    ``flight.temperature``, the ISA filling what is not given), or None where the case
    gives none of them (then sea-level air: the Lock number as given, the speed of sound
    ``constants.SEA_LEVEL_SPEED_OF_SOUND``)."""
    from rotorelastic.aero.atmosphere import standard_atmosphere

    f = case.flight
    if f is None or (f.density is None and f.altitude is None and f.temperature is None):
        return None
    air = standard_atmosphere(0.0 if f.altitude is None else f.altitude, f.temperature)
    return air if f.density is None else dataclasses.replace(air, density=f.density)


def steady_inflow(case: Case) -> SteadyInflow:
    """The case's ``flight.inflow`` (Drees when the case has no flight block)."""
    from rotorelastic.inflow import SteadyInflow

    return SteadyInflow(case.flight.inflow if case.flight is not None else "drees")


def perturbation_inflow(case: Case) -> tuple[PerturbationInflow, int]:
    """The case's ``flight.dynamic_inflow`` and ``flight.inflow_harmonics`` (none, 1
    without a flight block)."""
    from rotorelastic.inflow import PerturbationInflow

    if case.flight is None:
        return PerturbationInflow.NONE, 1
    return PerturbationInflow(case.flight.dynamic_inflow), int(case.flight.inflow_harmonics)


def case_blade_rotors(case: Case, shear: ShearModel | None = None) -> list[RotorModel] | None:
    """One rotor model per blade where the case has ``dissimilar_blades`` (each listed
    blade with its own root and damping, the others the case's), None otherwise: the
    ``blades`` of ``stability.analyse``.

    Raises
    ------
    InputError
        A blade number outside 1 .. N, or one listed twice.
    """
    if not case.dissimilar_blades:
        return None
    if case.rotor is None:
        raise InputError("rotor", "(missing)", "the case needs a rotor (or preset: model_rotor)")
    n = case.rotor.blades
    seen: set[int] = set()
    for i, spec in enumerate(case.dissimilar_blades):
        if not 1 <= spec.blade <= n:
            raise InputError(f"dissimilar_blades[{i}].blade", spec.blade,
                             f"a blade of the rotor, 1 to {n}")
        if spec.blade in seen:
            raise InputError(f"dissimilar_blades[{i}].blade", spec.blade, "each blade once")
        seen.add(spec.blade)
    nominal = build_rotor_model(case, shear)
    blade = case.blade if case.blade is not None else BladeSpec.model_validate({})
    rotors = [nominal] * n
    for i, spec in enumerate(case.dissimilar_blades):
        changes = {k: getattr(spec, k) for k in ("root", "damping")
                   if getattr(spec, k) is not None}
        variant = case.model_copy(update={"blade": blade.model_copy(update=changes),
                                          "dissimilar_blades": ()})
        try:
            rotors[spec.blade - 1] = build_rotor_model(variant, shear)
        except InputError as exc:
            raise exc.located(f"dissimilar_blades[{i}]") from None
    return rotors


BODY_CHOICES = ("ground", "air", "none")
"""What ``--body`` takes: the case's body on its ground support or free in flight, or
none (the hub held)."""


def case_body(case: Case, support: str | None = None):
    """The case's body (``body:``) as a ``stability.body.Body`` on the ``support`` asked
    for (``"ground"``, ``"air"``; default the block's ``support``, else ground where it
    gives ground coordinates, else air), or None for ``"none"`` or a case without one
    when no support is asked for.

    Raises
    ------
    InputError
        A support asked for without a body block, a support whose coordinates the block
        does not give, or a body the physics refuses (``Body``'s checks, under ``body``).
    """
    from rotorelastic.stability.body import Body

    if support is not None and support not in BODY_CHOICES:
        raise InputError("--body", support, f"one of {', '.join(BODY_CHOICES)}")
    if support == "none":
        return None
    spec = case.body
    if spec is None:
        if support is None:
            return None
        raise InputError("body", "(missing)", f"a body block in the case for --body {support} "
                         "(mass, inertia, hub_position and its ground or air coordinates)")
    if support is None:
        support = spec.support or ("ground" if spec.ground else "air")
    coordinates = spec.ground if support == "ground" else spec.air
    if not coordinates:
        raise InputError(f"body.{support}", {}, f"the coordinates the body moves in "
                         f"{'on its support' if support == 'ground' else 'in flight'} "
                         "(x, y, z, roll, pitch, yaw), each with "
                         f"{'a support spring' if support == 'ground' else 'an optional damper'}")
    inertia = (spec.inertia.get("roll", 0.0), spec.inertia.get("pitch", 0.0),
               spec.inertia.get("yaw", 0.0))
    try:
        return Body(tuple(coordinates), spec.mass, inertia, spec.hub_position,
                    stiffness={k: v.stiffness for k, v in coordinates.items()},
                    damping={k: v.damping for k, v in coordinates.items()}, support=support)
    except InputError as exc:
        field = exc.field
        parts = field.split(".")
        if len(parts) == 3 and parts[1] in ("stiffness", "damping"):
            field = f"body.{support}.{parts[2]}.{parts[1]}"  # the case's spelling
        elif field in ("body.stiffness", "body.damping", "body.dofs"):
            field = f"body.{support}"
        raise InputError(field, exc.value, exc.allowed) from None


def case_models(
    case: Case,
    *,
    aero: Aerodynamics | str | None = None,
    inflow: SteadyInflow | str | None = None,
    dynamic_inflow: PerturbationInflow | str | None = None,
    harmonics: int | None = None,
    body: str | None = None,
) -> Models:
    """The case's :class:`~rotorelastic.models.Models` (``flight.inflow``,
    ``flight.dynamic_inflow``, ``flight.inflow_harmonics``; quasi-steady loads; the
    case's body, :func:`case_body`, as a fixed-frame subsystem), each choice replaced
    where given (the CLI's ``--aero``, ``--inflow``, ``--dynamic-inflow``,
    ``--inflow-harmonics``, ``--body``).

    Raises
    ------
    InputError
        A choice that is not one of its values (named by its CLI option), or a combination
        the models refuse (Peters–He inflow with Leishman–Beddoes loads).
    """
    from rotorelastic.inflow import PerturbationInflow, SteadyInflow
    from rotorelastic.models import Aerodynamics, Models, choice

    case_dynamic, case_harmonics = perturbation_inflow(case)
    subsystem = case_body(case, body)
    try:
        return Models(
            aero=Aerodynamics.QUASI_STEADY if aero is None else choice(Aerodynamics, aero,
                                                                       "--aero"),
            inflow=steady_inflow(case) if inflow is None else choice(SteadyInflow, inflow,
                                                                     "--inflow"),
            dynamic_inflow=case_dynamic if dynamic_inflow is None else choice(
                PerturbationInflow, dynamic_inflow, "--dynamic-inflow"),
            harmonics=case_harmonics if harmonics is None else harmonics,
            fixed_frame=() if subsystem is None else (subsystem,),
        )
    except InputError as exc:
        # the models name their fields; the options that set them are named here
        option = {"inflow": "--inflow", "inflow_harmonics": "--inflow-harmonics"}
        if exc.field in option and (exc.field != "inflow_harmonics" or harmonics is not None):
            raise InputError(option[exc.field], exc.value, exc.allowed) from None
        raise
