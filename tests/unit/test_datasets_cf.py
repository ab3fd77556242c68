"""Every Dataset the package writes carries CF attributes: a ``long_name`` on every
variable and coordinate, and ``units`` on every numeric one."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from rotorelastic.cli import main


def _missing(ds: xr.Dataset) -> list[str]:
    bad = []
    for name in [*ds.data_vars, *ds.coords]:
        attrs = ds[name].attrs
        numeric = np.issubdtype(ds[name].dtype, np.number)
        if "long_name" not in attrs or (numeric and "units" not in attrs):
            bad.append(str(name))
    return bad


@pytest.mark.slow
def test_reproduce_datasets(tmp_path):
    assert main(["--quiet", "reproduce", "--out", str(tmp_path), "--workers", "0"]) == 0
    files = sorted(tmp_path.glob("*.nc"))
    assert {f.name for f in files} >= {"sections.nc", "frequencies.nc", "fan.nc",
                                       "stability_quick_kim.nc"}
    for f in files:
        with xr.open_dataset(f, engine="h5netcdf") as ds:
            assert _missing(ds) == [], f.name
            assert ds.attrs.get("Conventions", "").startswith("CF"), f.name


def test_trim_dataset(tmp_path):
    out = tmp_path / "trim.nc"
    assert main(["--quiet", "trim", "examples/forward_flight.yaml", "--mu", "0.1",
                 "--save", str(out)]) == 0
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert _missing(ds) == []


def test_stability_result_dataset():
    """``stability.analyse(...).to_xarray()`` (and its result's): CF attributes, the
    models and the trimmed condition recorded."""
    from rotorelastic.config import build_rotor_model, load_case_data
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.models import FlightCondition, Models
    from rotorelastic.stability import analyse
    from rotorelastic.trim import PropulsiveTrim, trim

    case = load_case_data({"preset": "model_rotor"})
    rotor = build_rotor_model(case)
    solution = trim(rotor, FlightCondition(0.2, 0.08), PropulsiveTrim(build_vehicle(case)))
    point = analyse(rotor, solution, Models())
    ds = point.to_xarray()
    assert _missing(ds) == []
    assert ds.attrs["advance_ratio"] == 0.2 and ds.attrs["trim"] == "propulsive"
    assert "drees" in ds.attrs["models"]
    lag = list(ds["label"].values).index("lag 1")
    assert float(ds["damping"][lag]) == point.lag_damping
