"""Case files, units and presets: the edge where text becomes physics objects."""

from rotorelastic.config.build import (
    SectionModel,
    build_blade,
    build_box,
    build_rotor_model,
    build_section,
)
from rotorelastic.config.loader import (
    load_case,
    load_case_data,
    load_design,
    load_sweep,
    override,
    preset_layups,
    preset_materials,
    preset_rotor_names,
    read_case_data,
)
from rotorelastic.config.schema import Case
from rotorelastic.config.units import from_unit, parse_quantity, to_unit

__all__ = [
    "Case",
    "SectionModel",
    "build_blade",
    "build_box",
    "build_rotor_model",
    "build_section",
    "from_unit",
    "load_case",
    "load_case_data",
    "load_design",
    "load_sweep",
    "override",
    "parse_quantity",
    "preset_layups",
    "preset_materials",
    "preset_rotor_names",
    "read_case_data",
    "to_unit",
]
