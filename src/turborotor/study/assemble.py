"""The combined Dataset of a study (``study.nc``): every case side by side on ``variant``.

:func:`assemble` reads the saved cases and lines up, per case, what the
comparisons of spec page 04 need (the layout is listed in ``docs/design/study.md``):

- coordinates on ``variant``: ``group``, ``status`` (``ok``, ``failed``, ``not run``)
  and one coordinate per changed field (``field__<path>``, the value in the unit the
  study file writes it, its path and unit in ``attrs``);
- THD on (variant, thd_speed, bearing): side flows, drag power, heat carried by the
  oil, film temperatures and the computed clearances and viscosities;
- Campbell on (variant, campbell_speed, forward_mode): the forward modes'
  frequencies and damping ratios, lowest first;
- imbalance response on (variant, unbalance_speed): the amplitude at the allowed
  station, with the allowed limit in ``attrs``;
- transient spectra on (variant, transient_speed[, frequency]): total motion, 1X and
  SSV amplitudes, SSV frequency and the waterfall at the allowed station;
- ``summary_value`` and ``summary_change`` on (variant, metric): one number per
  case and metric, and its change against ``base`` in percent;
- for a Monte Carlo study, ``sensitivity`` on (metric, input) with its 95 %
  interval ``sensitivity_low`` / ``sensitivity_high`` (:mod:`.sensitivity`).
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

import turborotor
from turborotor.io._extends import load_toml
from turborotor.study import metrics
from turborotor.study.fields import lookup, parse_path, quantity
from turborotor.study.sensitivity import rank_correlation
from turborotor.study.spec import BASE, Study

__all__ = ["assemble", "field_coordinate", "open_study"]


def open_study(path) -> xr.Dataset:
    """``study.nc`` (or the study's output folder), opened lazily."""
    from pathlib import Path

    path = Path(path)
    return xr.open_dataset(path / "study.nc" if path.is_dir() else path, engine="h5netcdf")


def field_coordinate(field: str) -> str:
    """The coordinate name of a field path: ``field__bearing.bearings.1.inner_length``."""
    return "field__" + field.replace("[", ".").replace("]", "")


def _written_values(study: Study, field: str) -> list:
    from pathlib import Path

    base_data = load_toml(Path(study.base).read_text(encoding="utf-8"), study.base).data
    base_value = lookup(base_data, parse_path(field))
    return [dict(case.changes).get(field, base_value) for case in study.cases]


def _field_variable(field: str, values: list) -> xr.Variable | None:
    """The field's values as numbers in the unit first written, or as text."""
    quantities = [quantity(v) for v in values]
    if all(q is not None for q in quantities):
        unit = quantities[0].units
        numbers = [float(q.to(unit).magnitude) for q in quantities]
        text_unit = str(values[0]).split(None, 1)[1]
        return xr.Variable("variant", numbers, {"field": field, "units": text_unit})
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return xr.Variable("variant", np.asarray(values, dtype=float), {"field": field})
    return xr.Variable("variant", [json.dumps(v) if not isinstance(v, str) else v
                                   for v in values], {"field": field})  # fmt: skip


def _coordinates(study: Study) -> dict[str, xr.Variable]:
    coords = {
        "variant": xr.Variable("variant", [c.name for c in study.cases]),
        "group": xr.Variable("variant", [c.group for c in study.cases]),
    }
    for field in study.fields():
        values = _written_values(study, field)
        if len({json.dumps(v, sort_keys=True) for v in values}) > 1:
            coords[field_coordinate(field)] = _field_variable(field, values)
    return coords


def _case_dataset(study: Study, store, name: str) -> tuple[xr.Dataset, str, str]:
    key = f"{name}.case"
    if not store.has(key):
        return xr.Dataset(), "not run", ""
    from turborotor.io.store import read_entry

    record, _, _ = read_entry(store.file(key))
    results = {}
    for stage in json.loads(record.attrs["stages"]):
        results[stage], _, _ = read_entry(store.file(f"{name}.{stage}"))
    return metrics.case_summary(results), record.attrs["status"], record.attrs["error"]


def _summary(ds: xr.Dataset) -> xr.Dataset:
    """``summary_value`` / ``summary_change`` (variant, metric) from the ``metric__`` scalars."""
    names = [str(v)[len("metric__") :] for v in ds.data_vars if str(v).startswith("metric__")]
    if not names:
        return ds
    values = np.stack([ds[f"metric__{n}"].values for n in names], axis=1)
    units = [ds[f"metric__{n}"].attrs.get("units", "") for n in names]
    ds = ds.drop_vars([f"metric__{n}" for n in names])
    base = values[list(ds["variant"].values).index(BASE)]
    with np.errstate(invalid="ignore", divide="ignore"):
        change = 100.0 * (values - base) / np.abs(base)
    ds["summary_value"] = (("variant", "metric"), values, {"description": "per metric"})
    ds["summary_change"] = (
        ("variant", "metric"),
        change,
        {"units": "%", "description": "change against the base case"},
    )
    ds = ds.assign_coords(metric=names, metric_units=("metric", units))
    ds["metric"].attrs["description"] = metrics.DESCRIPTION
    return ds


def _sensitivities(study: Study, ds: xr.Dataset) -> xr.Dataset:
    if study.monte_carlo is None or "summary_value" not in ds:
        return ds
    pick = ds["group"].values == study.monte_carlo
    inputs = [
        c
        for c in ds.coords
        if str(c).startswith("field__")
        and ds[c].dtype.kind == "f"
        and np.unique(ds[c].values[pick]).size > 1
    ]
    # a field tied to a sampled one (same_as) is that input, not another
    distinct = []
    for c in inputs:
        if not any(np.array_equal(ds[c].values[pick], ds[d].values[pick]) for d in distinct):
            distinct.append(c)
    inputs = distinct
    if not inputs or pick.sum() < 4:
        return ds
    x = np.stack([ds[c].values[pick] for c in inputs], axis=1)
    rho, low, high, n = rank_correlation(x, ds["summary_value"].values[pick])
    dims = ("metric", "input")
    text = "Spearman rank correlation of the metric with the input over the Monte Carlo cases"
    ds["sensitivity"] = (dims, rho, {"units": "1", "description": text})
    ds["sensitivity_low"] = (dims, low, {"units": "1", "description": "95 % lower bound"})
    ds["sensitivity_high"] = (dims, high, {"units": "1", "description": "95 % upper bound"})
    ds["sensitivity_samples"] = ("metric", n, {"units": "1"})
    return ds.assign_coords(input=[str(c) for c in inputs])


def assemble(study: Study, store) -> xr.Dataset:
    """The combined Dataset of the cases saved in ``store`` (module notes)."""
    parts, status, errors = [], [], []
    for case in study.cases:
        ds, s, e = _case_dataset(study, store, case.name)
        parts.append(ds)
        status.append(s)
        errors.append(e)
    combined = xr.concat(
        [p.expand_dims(variant=[c.name]) for p, c in zip(parts, study.cases, strict=True)],
        dim="variant",
        join="outer",
        data_vars="all",
        coords="minimal",
        compat="equals",
        combine_attrs="drop_conflicts",
        fill_value=np.nan,
    )
    combined = combined.reindex(variant=[c.name for c in study.cases])
    combined = combined.assign_coords(_coordinates(study))
    combined = combined.assign_coords(status=("variant", status))
    combined["error"] = ("variant", errors)
    combined = _sensitivities(study, _summary(combined))
    combined.attrs = {
        "analysis": "study",
        "study": study.name,
        "study_description": study.description,
        "study_path": study.path,
        "study_file": study.text,
        "base_model": study.base,
        "stages": json.dumps([s.value for s in study.stages]),
        "monte_carlo_group": study.monte_carlo or "",
        "monte_carlo_seed": -1 if study.seed is None else study.seed,
        "turborotor_version": turborotor.__version__,
    }
    return combined
