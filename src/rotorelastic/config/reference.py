"""The case-file reference (docs/case-file-reference.md), generated from the schema.

Every model of :mod:`rotorelastic.config.schema` becomes a table of its fields: name,
type (with the unit a quantity takes), default, and description. ``python -m
rotorelastic.config.reference`` writes the page; a test checks that the committed page is
what the schema gives.
"""

from __future__ import annotations

import sys
import typing
from pathlib import Path

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from rotorelastic.config import schema
from rotorelastic.config.units import DIMENSIONS

PAGE = Path(__file__).parents[3] / "docs" / "case-file-reference.md"

_ORDER = (
    "Case", "RotorSpec", "BoxSectionSpec", "WallsSpec", "WallThicknessSpec", "PointMassSpec",
    "CentreSpec",
    "EngineeringSectionSpec", "MatrixSectionSpec", "FESectionSpec", "FEMeshRegionSpec",
    "MaterialSpec",
    "BladeSpec",
    "StationSpec", "AnalyticAirfoilSpec", "ConcentratedMassSpec", "DampingSpec", "RootSpec",
    "PitchBearingSpec", "BladeFileSpec", "AeroDynSpec", "VehicleSpec", "FlightSpec",
    "BodySpec", "BodyCoordinateSpec", "DissimilarBladeSpec", "SweepSpec", "DesignSpec",
    "DesignVariableSpec", "DesignConditionSpec", "FrequencyMarginSpec", "SectionBoundsSpec",
)


def _unit_of(annotation: object) -> str | None:
    """The SI unit of a quantity field (its BeforeValidator names the dimension)."""
    for meta in getattr(annotation, "__metadata__", ()):
        func = getattr(meta, "func", None)
        cell = getattr(func, "__closure__", None)
        if cell:
            for c in cell:
                value = c.cell_contents
                if isinstance(value, str) and value in DIMENSIONS:
                    return DIMENSIONS[value][1]
    return None


def _type_text(annotation: object) -> str:
    unit = _unit_of(annotation)
    if unit is not None:
        return f"quantity ({unit})"
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Annotated:
        return _type_text(args[0])
    if origin in (typing.Union, getattr(__import__("types"), "UnionType", None)):
        return " or ".join(_type_text(a) for a in args)
    if origin is typing.Literal:
        return " / ".join(f"`{a}`" for a in args)
    if origin in (tuple, list):
        inner = ", ".join(_type_text(a) for a in args if a is not Ellipsis)
        return f"list of {inner}" if inner else "list"
    if origin is dict:
        return "mapping"
    if annotation is type(None):
        return "null"
    if isinstance(annotation, type):
        if issubclass(annotation, BaseModel):
            return f"[{annotation.__name__}](#{annotation.__name__.lower()})"
        return {"str": "text", "float": "number", "int": "integer", "bool": "true/false"}.get(
            annotation.__name__, annotation.__name__)
    return str(annotation).replace("typing.", "")


def _default_text(info: FieldInfo) -> str:
    if info.is_required():
        return "required"
    default = info.default
    if default is PydanticUndefined:
        return "(computed)" if info.default_factory is not None else ""
    if default is None:
        return "—"
    if default == "":
        return '`""`'
    if isinstance(default, BaseModel):
        return "(defaults)"
    return f"`{default}`"


_BOUND_SYMBOLS = {"gt": ">", "ge": ">=", "lt": "<", "le": "<="}


def _bounds(info: FieldInfo) -> str:
    """The numeric bounds of a field, e.g. ``(> 0, <= 20)`` (SI values)."""
    parts = []
    for meta in info.metadata:
        for attr, symbol in _BOUND_SYMBOLS.items():
            value = getattr(meta, attr, None)
            if value is not None:
                parts.append(f"{symbol} {value:g}")
    return f"(bounds: {', '.join(parts)})" if parts else ""


def reference() -> str:
    """The Markdown page."""
    lines = [
        "# Case-file reference",
        "",
        "Generated from the schema (`rotorelastic.config.schema`) by `python -m",
        "rotorelastic.config.reference`; do not edit. Quantities are text with a unit",
        '(`"52.8 in"`, `"660 rpm"`); the unit shown is the SI unit the value is converted to.',
        "Unknown keys are errors. See [case files](case-files.md) for how the parts fit.",
    ]
    for name in _ORDER:
        model = getattr(schema, name)
        doc = " ".join((model.__doc__ or "").strip().split("\n\n")[0].split())
        lines += ["", f"## {name}", "", doc, "", "| field | type | default | description |",
                  "|---|---|---|---|"]
        hints = typing.get_type_hints(model, include_extras=True)
        for field, info in model.model_fields.items():
            text = _type_text(hints.get(field, info.annotation)).replace("|", "\\|")
            desc = " ".join(x for x in (info.description or "", _bounds(info)) if x)
            desc = desc.replace("|", "\\|")
            lines.append(f"| `{field}` | {text} | {_default_text(info)} | {desc} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - command line
    """Write the page (or print it with ``-``)."""
    argv = sys.argv[1:] if argv is None else argv
    text = reference()
    if argv and argv[0] == "-":
        sys.stdout.write(text)
    else:
        (Path(argv[0]) if argv else PAGE).write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
