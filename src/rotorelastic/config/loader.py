"""Reading case files and presets, with errors that name the field.

A case may start from a preset rotor (``preset: model_rotor``) and override any part of
it; the merge happens on the raw mappings before validation, so every value of the
result, preset or not, has gone through the same schema.
"""

from __future__ import annotations

import copy
import itertools
import math
from collections.abc import Mapping
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from rotorelastic.config.schema import MAX_STATIONS, Case, MaterialSpec, WallsSpec
from rotorelastic.errors import SOURCE, FileText, InputError

MAX_YAML_NODES = 200_000
"""Largest document a case or sweep file may expand to (aliases counted each time they
are used), which bounds the work of 'billion laughs' alias bombs."""

YAML_LOADER: type = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""libyaml's parser with PyYAML's safe constructor where PyYAML was built with it, else
the pure-Python safe loader: a case file was parsed twice in Python (2-4 ms, 7 % of a
13-element fan plot from its case file), once in C takes 0.1 ms."""


MAX_FILE_BYTES = 50_000_000


def read_text_file(path: Path, field: str) -> str:
    """A UTF-8 text file's contents, or an InputError naming the file (not text, too large,
    unreadable)."""
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputError(field, str(path), f"a text file under {MAX_FILE_BYTES // 10**6} MB")
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(field, str(path), "a readable file", exc.strerror or str(exc)) from None
    if b"\x00" in data:
        raise InputError(field, str(path), "a text file (this one is binary)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(field, str(path), "a UTF-8 text file",
                         f"undecodable byte at offset {exc.start}") from None


def _count_nodes(node: yaml.Node, limit: int) -> int:
    """Nodes of a composed document with every alias expanded, stopping past ``limit``."""
    count, stack = 0, [node]
    while stack:
        n = stack.pop()
        count += 1
        if count > limit:
            return count
        if isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
        elif isinstance(n, yaml.MappingNode):
            for key, value in n.value:
                stack.extend((key, value))
    return count


def _check_unique_keys(node: yaml.Node, source: str) -> None:
    """Refuse a mapping that gives a key twice (YAML keeps the last one silently)."""
    seen_nodes: set[int] = set()
    stack = [node]
    while stack:
        n = stack.pop()
        if id(n) in seen_nodes:
            continue
        seen_nodes.add(id(n))
        if isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
        elif isinstance(n, yaml.MappingNode):
            lines: dict[str, int] = {}
            for key, value in n.value:
                if isinstance(key, yaml.ScalarNode) and key.tag != "tag:yaml.org,2002:merge":
                    line = key.start_mark.line + 1
                    if key.value in lines:
                        raise InputError(
                            source, f"key {key.value[:60]!r} given twice (lines "
                            f"{lines[key.value]} and {line})",
                            "each key once in a mapping (YAML would keep the last silently)")
                    lines[key.value] = line
                stack.extend((key, value))


def read_yaml_text(text: str, source: str) -> Any:
    """The data of a YAML document, composed once: its nodes are checked (size once
    aliases are expanded, keys given twice) and then constructed (safe tags only)."""
    try:
        loader = YAML_LOADER(text)
        try:
            node = loader.get_single_node()
            if node is None:
                return None
            if _count_nodes(node, MAX_YAML_NODES) > MAX_YAML_NODES:
                raise InputError(
                    source, f"more than {MAX_YAML_NODES} YAML nodes once aliases are expanded",
                    "a case-sized document (alias expansion is bounded)",
                )
            _check_unique_keys(node, source)
            return loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown place"
        raise InputError(
            source,
            f"YAML syntax error at {where}",
            "a valid YAML document",
            str(getattr(exc, "problem", exc)),
        ) from None


@cache
def _data(name: str) -> dict[str, Any]:
    text = resources.files("rotorelastic.config").joinpath("data", name).read_text("utf-8")
    return read_yaml_text(text, name)


@cache
def preset_materials() -> dict[str, MaterialSpec]:
    """Ply materials known by name."""
    return {
        k: _validate(MaterialSpec, v, f"materials.{k}") for k, v in _data("materials.yaml").items()
    }


@cache
def preset_layups() -> dict[str, WallsSpec]:
    """Wall layups known by name (the seed's Table 2 and its full-scale blades)."""
    return {k: _validate(WallsSpec, v, f"layups.{k}") for k, v in _data("layups.yaml").items()}


def preset_rotor_names() -> tuple[str, ...]:
    return tuple(_data("rotors.yaml"))


def _deep_merge(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    merged = copy.deepcopy(dict(base))
    for key, value in override.items():
        base_value = merged.get(key)
        same_kind = not (
            isinstance(value, Mapping)
            and isinstance(base_value, Mapping)
            and "type" in value
            and value.get("type") != base_value.get("type", "box")
        )
        if isinstance(value, Mapping) and isinstance(base_value, Mapping) and same_kind:
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


_TAGS = ("box", "properties", "matrix")


def _format_validation(exc: ValidationError, prefix: str) -> InputError:
    """The first error of a pydantic validation as an InputError naming its field."""
    errors = exc.errors(include_url=False)
    # A union (an airfoil name or an analytic airfoil) reports every branch; a mapping
    # given where a string is allowed is meant for the mapping branch.
    err = next((e for e in errors if not (e["type"] == "string_type"
                                          and isinstance(e.get("input"), Mapping))), errors[0])
    raw = [str(p) for p in err["loc"]]
    # Discriminated unions put the tag in the path (section.box.width), plain unions the
    # branch (airfoil.AnalyticAirfoilSpec.cd0, stations.tuple[...].1); drop them.
    loc = [
        p for i, p in enumerate(raw)
        if not (i > 0 and raw[i - 1] == "section" and p in _TAGS)
        and not p.endswith("Spec") and p != "str" and "[" not in p
    ]
    field = ""
    for part in [prefix, *loc] if prefix else loc:
        field += f"[{part}]" if part.isdigit() and field else (f".{part}" if field else part)
    field = field or "case"
    kind = err["type"]
    value = err.get("input")
    if kind == "extra_forbidden":
        return InputError(field, value, "is not a known key here (check its spelling)")
    if kind == "missing":
        return InputError(field, "(missing)", "this field is required")
    if kind == "union_tag_invalid" or kind == "union_tag_not_found":
        tags = err.get("ctx", {}).get("expected_tags", "")
        return InputError(field, value, f"section.type must be one of {tags}".rstrip())
    return InputError(field, value, err["msg"])


def _validate(model: Any, data: Any, prefix: str = "") -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise _format_validation(exc, prefix) from None


def load_case_data(data: Mapping[str, Any] | None, source: str = "case") -> Case:
    """Validate a case given as a mapping (e.g. parsed YAML)."""
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise InputError(source, type(data).__name__, "a case file must be a mapping of keys")
    preset = data.get("preset")
    if preset is not None:
        if not isinstance(preset, str):
            raise InputError("preset", preset, f"a preset name: {', '.join(preset_rotor_names())}")
        rotors = _data("rotors.yaml")
        if preset not in rotors:
            raise InputError("preset", preset, f"known presets: {', '.join(rotors)}")
        data = _deep_merge(_preset_data(preset), data)
    return _validate(Case, data)


@cache
def _preset_data_cached(name: str) -> str:
    import json

    preset = copy.deepcopy(_data("rotors.yaml")[name])
    blade = preset.get("blade")
    if isinstance(blade, dict) and isinstance(blade.get("stations"), str):
        path = resources.files("rotorelastic.config").joinpath("data", blade["stations"])
        with resources.as_file(path) as file:
            blade["stations"] = read_stations_csv(file)
    return json.dumps(preset)


def _preset_data(name: str) -> dict[str, Any]:
    """A preset's raw mapping, its station table (a file of the package) read."""
    import json

    return json.loads(_preset_data_cached(name))


def load_case(path: str | Path) -> Case:
    """Read and validate a YAML case file.

    Files the case refers to (``blade.stations`` as a CSV file, ``blade.file.path``, C81
    airfoil files, the AeroDyn primary file of ``blade.aerodyn``) are found relative to
    the case file.
    """
    SOURCE["case"] = str(path)
    return load_case_data(read_case_data(path), str(path))


def read_case_data(path: str | Path) -> dict[str, Any]:
    """The mapping of a case file, its file references resolved, not yet validated."""
    p = Path(path)
    if not p.is_file():
        raise InputError("case file", str(p), "must be an existing YAML file")
    data = read_yaml_text(read_text_file(p, "case file"), str(p))
    if isinstance(data, Mapping) and isinstance(data.get("blade"), Mapping):
        blade = dict(data["blade"])
        if "airfoil" in blade:
            blade["airfoil"] = resolve_airfoil(blade["airfoil"], p.parent, "blade.airfoil")
        if isinstance(blade.get("stations"), str):
            blade["stations"] = read_stations_csv(p.parent / blade["stations"])
        elif isinstance(blade.get("stations"), list):
            blade["stations"] = [
                {**st, "airfoil": resolve_airfoil(st.get("airfoil"), p.parent,
                                                  f"blade.stations[{i}].airfoil")}
                if isinstance(st, Mapping) and "airfoil" in st else st
                for i, st in enumerate(blade["stations"])
            ]
            blade["stations"] = [
                {**st, "section": _resolve_mesh(st["section"], p.parent,
                                                f"blade.stations[{i}].section")}
                if isinstance(st, Mapping) and isinstance(st.get("section"), Mapping) else st
                for i, st in enumerate(blade["stations"])
            ]
        if isinstance(blade.get("file"), Mapping) and isinstance(blade["file"].get("path"), str):
            target = p.parent / blade["file"]["path"]
            if not target.is_file():
                raise InputError("blade.file.path", blade["file"]["path"], "an existing file")
            blade["file"] = {**blade["file"], "path": str(target)}
        if "aerodyn" in blade:
            blade["aerodyn"] = resolve_aerodyn(blade["aerodyn"], p.parent)
        data = {**data, "blade": blade}
    if isinstance(data, Mapping) and isinstance(data.get("section"), Mapping):
        data = {**data, "section": _resolve_mesh(data["section"], p.parent, "section")}
    if data is not None and not isinstance(data, Mapping):
        raise InputError(str(p), type(data).__name__, "a case file must be a mapping of keys")
    return dict(data or {})


def _resolve_mesh(section: Mapping[str, Any], base: Path, where: str) -> dict[str, Any]:
    """A section's ``mesh`` file found relative to the case file."""
    if not isinstance(section.get("mesh"), str):
        return dict(section)
    target = base / section["mesh"]
    if not target.is_file():
        raise InputError(f"{where}.mesh", section["mesh"], "an existing mesh file")
    return {**section, "mesh": str(target)}


def override(data: Mapping[str, Any], path: str, value: Any) -> dict[str, Any]:
    """A copy of case data with the entry at a dotted path replaced.

    ``path`` names keys and list items, e.g. ``blade.stations[2].section.lag`` or
    ``blade.point_masses[0].mass``; missing keys of mappings are created, list indices
    must exist.
    """
    import re

    out = copy.deepcopy(dict(data))
    parts: list[str | int] = []
    for token in path.split("."):
        m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)", token)
        if m is None:
            raise InputError(path, value, "a dotted case path, e.g. blade.stations[2].section.lag")
        parts.append(m.group(1))
        parts += [int(i) for i in re.findall(r"\[(\d+)\]", m.group(2))]
    node: Any = out
    for k, (key, nxt) in enumerate(itertools.pairwise(parts)):
        where = _path_text(parts[: k + 1])
        if isinstance(key, int):
            if not isinstance(node, list) or key >= len(node):
                size = len(node) if isinstance(node, list) else 0
                raise InputError(path, value, f"{where}: the case has {size} items there")
            child = node[key]
        else:
            if not isinstance(node, dict):
                raise InputError(path, value, f"{where}: not a mapping in the case")
            child = node.setdefault(key, [] if isinstance(nxt, int) else {})
            if isinstance(child, Mapping):
                child = node[key] = dict(child)
        node = child
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise InputError(path, value, f"{_path_text(parts)}: no such item in the case")
        node[last] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise InputError(path, value, f"{_path_text(parts[:-1])}: not a mapping in the case")
    return out


def _path_text(parts: list[str | int]) -> str:
    text = ""
    for p in parts:
        text += f"[{p}]" if isinstance(p, int) else (f".{p}" if text else p)
    return text


AIRFOIL_NAMES = ("naca0012", "thin")
"""Analytic airfoils known by name; any other airfoil string is a C81 file."""


def resolve_airfoil(value: Any, base: Path, field: str) -> Any:
    """An airfoil entry with a C81 file path made absolute (relative to ``base``)."""
    if not isinstance(value, str) or value in AIRFOIL_NAMES:
        return value
    target = base / value
    if not target.is_file():
        raise InputError(
            field, value, f"{', '.join(AIRFOIL_NAMES)} or an existing C81 file (not found)"
        )
    return str(target)


def resolve_aerodyn(value: Any, base: Path) -> Any:
    """A ``blade.aerodyn`` entry (a file, or a mapping with ``file``) with its AeroDyn
    primary file made absolute (relative to ``base``) and checked to exist."""
    entry = {"file": value} if isinstance(value, str) else value
    if not (isinstance(entry, Mapping) and isinstance(entry.get("file"), str)):
        return value  # the schema names what is wrong
    target = base / entry["file"]
    if not target.is_file():
        raise InputError("blade.aerodyn.file", entry["file"],
                         "an existing AeroDyn primary input file (relative to the case file)")
    return {**entry, "file": str(target)}


_SECTION_COLUMNS = (
    "axial",
    "torsion",
    "flap",
    "lag",
    "shear_chordwise",
    "shear_flapwise",
    "mass_per_length",
    "inertia_flap",
    "inertia_lag",
    "inertia_product",
)
_SHEAR_CORRECTION_COLUMNS = {"shear_correction_chordwise": 0, "shear_correction_flapwise": 1}
_STATION_COLUMNS = ("radius", "chord", "twist", "aerodynamic_centre")
_TEXT_COLUMNS = ("airfoil",)
_CENTRE_COLUMNS = {"mass_centre_y": "y", "mass_centre_z": "z"}


def read_stations_csv(path: str | Path) -> list[dict[str, Any]]:
    """Blade stations of engineering sections from a CSV file.

    The first row names the columns, the second gives their units (``-`` for none);
    each further row is a station. Columns: ``radius`` (required), ``chord``, ``twist``,
    ``aerodynamic_centre``, ``airfoil`` (a name or a C81 file relative to the CSV, unit
    ``-``), the engineering section properties ``axial``, ``torsion``,
    ``flap``, ``lag``, ``shear_chordwise``, ``shear_flapwise``, ``mass_per_length``,
    ``mass_centre_y``, ``mass_centre_z``, ``inertia_flap``, ``inertia_lag``,
    ``inertia_product``, the shear correction factors
    ``shear_correction_chordwise`` and ``shear_correction_flapwise`` (unit ``-``, 1 where
    absent), and couplings as ``row/column`` names of the package's strains (SI values,
    unit ``-``).
    Every row is validated as a station; errors name the file, the line and the column.
    """
    import csv

    p = Path(path)
    if not p.is_file():
        raise InputError("blade.stations", str(p), "an existing CSV file of stations")
    text = read_text_file(p, "blade.stations").removeprefix("\ufeff")  # Excel's "CSV UTF-8"
    rows = []
    for r in csv.reader(text.splitlines()):
        if any(c.strip() for c in r):
            rows.append(r)
            if len(rows) > MAX_STATIONS + 2:
                raise InputError("blade.stations", str(p),
                                 f"at most {MAX_STATIONS} stations (a blade mesh has at most "
                                 f"{MAX_STATIONS - 1} elements)")
    if len(rows) < 2:
        raise InputError(f"{p}:1", "(no units row)", "a header row, a units row, then stations")
    header = [c.strip() for c in rows[0]]
    units = [c.strip() for c in rows[1]]
    known = (
        set(_SECTION_COLUMNS) | set(_STATION_COLUMNS) | set(_CENTRE_COLUMNS) | set(_TEXT_COLUMNS)
        | set(_SHEAR_CORRECTION_COLUMNS)
    )
    for k, name in enumerate(header):
        if name not in known and "/" not in name:
            raise InputError(
                f"{p}:1: column {k + 1}", FileText(name),
                f"known columns: {', '.join(sorted(known))}"
            )
    for k, name in enumerate(header):
        if name in header[:k]:
            raise InputError(f"{p}:1: column {k + 1}", FileText(name),
                             f"each column once (also column {header.index(name) + 1})")
    if "radius" not in header:
        raise InputError(f"{p}:1", "(no radius column)", "a radius column is required")
    if len(units) != len(header):
        raise InputError(f"{p}:2", FileText(",".join(units)),
                         f"one unit per column ({len(header)})")
    numeric = all(
        _is_number(u) for name, u in zip(header, units, strict=True)
        if u and name not in _TEXT_COLUMNS
    )
    if numeric:
        raise InputError(
            f"{p}:2", FileText(",".join(units)),
            'the second row must give the units of the columns ("m", "-", ...)'
        )
    stations = []
    for line, row in enumerate(rows[2:], start=3):
        if len(row) != len(header):
            raise InputError(f"{p}:{line}", FileText(",".join(row)),
                             f"{len(header)} values, one per column")
        station: dict[str, Any] = {}
        section: dict[str, Any] = {"type": "properties"}
        couplings: dict[str, float] = {}
        centre: dict[str, str] = {}
        factors = [1.0, 1.0]
        for name, unit, cell in zip(header, units, row, strict=True):
            cell = cell.strip()
            if cell == "":
                continue
            if name in _TEXT_COLUMNS:
                station[name] = resolve_airfoil(cell, p.parent, f"{p}:{line}: {name}")
                continue
            if not _is_number(cell):
                raise InputError(f"{p}:{line}: {name}", FileText(cell), "a finite number")
            value = cell if unit in ("", "-") else f"{cell} {unit}"
            if "/" in name:
                couplings[name] = float(cell)
            elif name in _SHEAR_CORRECTION_COLUMNS:
                factors[_SHEAR_CORRECTION_COLUMNS[name]] = float(cell)
            elif name in _CENTRE_COLUMNS:
                centre[_CENTRE_COLUMNS[name]] = value
            elif name in _STATION_COLUMNS:
                station[name] = value
            else:
                section[name] = value
        if couplings:
            section["couplings"] = couplings
        if factors != [1.0, 1.0]:
            section["shear_correction"] = tuple(factors)
        if centre:
            section["mass_centre"] = centre
        station["section"] = section
        from rotorelastic.config.schema import StationSpec

        _validate(StationSpec, station, f"{p}:{line}")
        stations.append(station)
    return stations


def _is_number(text: str) -> bool:
    """A finite number (a NaN or an infinity is no value of a station)."""
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def load_sweep(path: str | Path):
    """Read and validate a YAML sweep file."""
    from rotorelastic.config.schema import SweepSpec

    p = Path(path)
    if not p.is_file():
        raise InputError("sweep file", str(p), "must be an existing YAML file")
    spec = _validate(SweepSpec, read_yaml_text(read_text_file(p, "sweep file"), str(p)))
    case = spec.fixed.get("case")
    if isinstance(case, str):
        target = p.parent / case
        if not target.is_file():
            raise InputError("sweep.fixed.case", case, "an existing case file (relative paths "
                             "from the sweep file)")
        spec = spec.model_copy(update={"fixed": {**spec.fixed, "case": str(target.resolve())}})
    if "case" in spec.axes:
        cases = []
        for c in spec.axes["case"]:
            target = p.parent / str(c)
            if not target.is_file():
                raise InputError("sweep.axes.case", c, "existing case files")
            cases.append(str(target.resolve()))
        spec = spec.model_copy(update={"axes": {**spec.axes, "case": cases}})
    return spec


def load_design(path: str | Path):
    """Read and validate a YAML design file (``config.schema.DesignSpec``)."""
    from rotorelastic.config.schema import DesignSpec

    p = Path(path)
    if not p.is_file():
        raise InputError("design file", str(p), "must be an existing YAML file")
    return _validate(DesignSpec, read_yaml_text(read_text_file(p, "design file"), str(p)))
