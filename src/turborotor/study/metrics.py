"""What a study compares of one case: its stages' results reduced to common axes.

:func:`case_summary` turns the Datasets of one case (by stage name) into the
variables of ``study.nc`` for that case (``docs/design/study.md``), and the scalar
metrics of the summary table, each a ``metric__<name>`` variable:

====================================  =====  ==========================================
metric                                unit   definition
====================================  =====  ==========================================
``flow``                              m3/s   inner + outer film side flow, both
                                             bearings, mean over the THD speeds
``drag_power``                        W      inner + outer + thrust drag power, both
                                             bearings, mean over the THD speeds
``heat_to_oil``                       W      heat carried away by the films' oil, both
                                             bearings, mean over the THD speeds
``inner_temperature_max``             degC   hottest inner film cell, any speed
``first_forward_frequency``           Hz     lowest forward mode at the top Campbell
                                             speed
``first_forward_damping_min``         1      its least damping ratio over the speeds
``unbalance_amplitude_max``           m      largest imbalance response at the allowed
                                             station
``total_motion_max``                  m      largest total motion (transient)
``ssv_amplitude_mean``                m      SSV amplitude averaged over the speeds
``ssv_vanishing_speed``               rpm    speed from which no SSV is left (NaN: SSV
                                             up to the top speed)
====================================  =====  ==========================================
"""

from __future__ import annotations

import numpy as np
import xarray as xr

__all__ = ["DESCRIPTION", "case_summary"]

DESCRIPTION = "summary metrics of study/metrics.py (units in metric_units)"

_THD = {
    "flow_inner": "flow_inner",
    "flow_outer": "flow_outer",
    "flow_thrust": "flow_thrust",
    "drag_power_inner": "drag_power_inner",
    "drag_power_outer": "drag_power_outer",
    "drag_power_thrust": "drag_power_thrust",
    "heat_carried_by_oil": "heat_carried_by_oil",
    "heat_shaft_to_inner": "heat_shaft_to_inner",
    "inner_temperature_max": "inner_temperature_max",
    "outer_temperature_max": "outer_temperature_max",
    "inner_clearance": "inner_clearance",
    "inner_viscosity": "inner_viscosity",
    "ring_speed_ratio": "ring_speed_ratio",
    "converged": "converged",
}


def _scalar(value: float, units: str, description: str) -> xr.Variable:
    return xr.Variable((), float(value), {"units": units, "description": description})


def _speed(ds: xr.Dataset, name: str) -> xr.Dataset:
    """``ds`` on the dim ``name`` (shaft speed in rpm) in place of ``speed``."""
    rpm = ds["speed"].values
    if ds["speed"].attrs.get("units") not in (None, "rpm"):
        from turborotor.units import rad_s_to_rpm

        rpm = rad_s_to_rpm(np.asarray(rpm, dtype=float))
    ds = ds.drop_vars([v for v in ("speed_rad_s",) if v in ds.variables])
    ds = ds.assign_coords(speed=np.asarray(rpm, dtype=float)).rename(speed=name)
    ds[name].attrs = {"units": "rpm", "description": "shaft speed"}
    return ds


def _thd(ds: xr.Dataset, out: dict) -> None:
    keep = [v for v in _THD if v in ds]
    part = _speed(ds[keep], "thd_speed")
    for name in keep:
        out[f"thd_{name}"] = part[name].variable
        out.setdefault("coords", {}).update(
            {c: part[c].variable for c in part[name].dims if c in part.coords}
        )
    journal = [v for v in ("flow_inner", "flow_outer") if v in ds]
    drag = [v for v in ("drag_power_inner", "drag_power_outer", "drag_power_thrust") if v in ds]
    if journal:
        flow = sum(ds[v] for v in journal).sum("bearing")
        out["metric__flow"] = _scalar(flow.mean(), "m^3/s", "film side flow, mean over speed")
    if drag:
        power = sum(ds[v] for v in drag).sum("bearing")
        out["metric__drag_power"] = _scalar(power.mean(), "W", "drag power, mean over speed")
    if "heat_carried_by_oil" in ds:
        heat = ds["heat_carried_by_oil"].sum("bearing").mean()
        out["metric__heat_to_oil"] = _scalar(heat, "W", "heat carried by the oil, mean")
    if "inner_temperature_max" in ds:
        t = ds["inner_temperature_max"].max()
        out["metric__inner_temperature_max"] = _scalar(t, "degC", "hottest inner film cell")


def _campbell(ds: xr.Dataset, out: dict, n_forward: int = 4) -> None:
    f = ds["natural_frequency"].values
    zeta = ds["damping_ratio"].values
    forward = (ds["whirl"].values == 1) & np.isfinite(f) & (f > 0)
    freq = np.full((f.shape[0], n_forward), np.nan)
    damp = np.full((f.shape[0], n_forward), np.nan)
    for s in range(f.shape[0]):
        order = np.argsort(np.where(forward[s], f[s], np.inf))[: forward[s].sum()][:n_forward]
        freq[s, : order.size] = f[s, order]
        damp[s, : order.size] = zeta[s, order]
    speeds = _speed(xr.Dataset(coords={"speed": ds["speed"]}), "campbell_speed")
    dims = ("campbell_speed", "forward_mode")
    out["forward_frequency"] = xr.Variable(dims, freq, {"units": "Hz", "description":
                                           "forward whirl modes, lowest first"})  # fmt: skip
    out["forward_damping_ratio"] = xr.Variable(dims, damp, {"units": "1"})
    out.setdefault("coords", {})["campbell_speed"] = speeds["campbell_speed"].variable
    out["metric__first_forward_frequency"] = _scalar(freq[-1, 0], "Hz", "at the top speed")
    out["metric__first_forward_damping_min"] = _scalar(
        np.nanmin(damp[:, 0]) if np.isfinite(damp[:, 0]).any() else np.nan, "1", "least"
    )


def _node(ds: xr.Dataset, where: str | None) -> int | None:
    if not where or "body" not in ds or "station" not in ds:
        return None
    body, station = where.split(":", 1)
    stations = np.asarray(ds["station"].values).astype(str)  # station indices, as in attrs
    hit = np.flatnonzero((ds["body"].values == body) & (stations == station))
    return int(hit[0]) if hit.size == 1 else None


def _unbalance(ds: xr.Dataset, out: dict) -> None:
    node = _node(ds, ds.attrs.get("allowed_station"))
    amp = ds["amplitude"]
    amp = amp.isel(node=node) if node is not None else amp.max("node")
    amp = _speed(amp.max("direction").to_dataset(name="a"), "unbalance_speed")["a"]
    attrs = {"units": "m", "description": "0-pk imbalance response at the allowed station",
             "allowed_amplitude": float(ds.attrs.get("allowed_amplitude", np.nan)),
             "station": str(ds.attrs.get("allowed_station", "largest over nodes"))}  # fmt: skip
    out["unbalance_amplitude"] = xr.Variable(amp.dims, amp.values, attrs)
    out.setdefault("coords", {})["unbalance_speed"] = amp["unbalance_speed"].variable
    out["metric__unbalance_amplitude_max"] = _scalar(amp.max(), "m", "largest response")


def _spectra(ds: xr.Dataset, out: dict) -> None:
    node = _node(ds, ds.attrs.get("allowed_station"))
    pick = (lambda v: v.isel(node=node)) if node is not None else (lambda v: v.max("node"))
    part = _speed(ds, "transient_speed")
    for name in ("total_motion", "amp_1x", "amp_ssv", "freq_ssv"):
        if name not in part:
            continue
        v = pick(part[name])
        v = v.max("direction") if "direction" in v.dims and name != "freq_ssv" else v
        if "direction" in v.dims:
            v = v.isel(direction=0)
        out[f"transient_{name}"] = v.variable
    if "transient_total_motion" in out:
        limit = float(ds.attrs.get("allowed_amplitude", np.nan))
        out["transient_total_motion"].attrs.update(
            allowed_amplitude=limit, station=str(ds.attrs.get("allowed_station", ""))
        )
    if "amplitude" in part:
        w = pick(part["amplitude"])
        w = w.isel(direction=0) if "direction" in w.dims else w
        out["waterfall"] = w.variable
        out.setdefault("coords", {})["frequency"] = part["frequency"].variable
    if "forward_mode_frequency" in part:
        out["transient_forward_mode_frequency"] = part["forward_mode_frequency"].variable
    out.setdefault("coords", {})["transient_speed"] = part["transient_speed"].variable
    if "transient_total_motion" in out:
        tm = out["transient_total_motion"].values
        out["metric__total_motion_max"] = _scalar(np.nanmax(tm), "m", "largest total motion")
    if "transient_amp_ssv" in out:
        ssv = np.nan_to_num(out["transient_amp_ssv"].values, nan=0.0)
        out["metric__ssv_amplitude_mean"] = _scalar(ssv.mean(), "m", "mean over speed")
        speeds = part["transient_speed"].values
        has = ssv > 0
        if "has_ssv" in part:
            has = np.asarray(pick(part["has_ssv"]).values).reshape(speeds.size, -1).any(axis=1)
        last = np.flatnonzero(has)
        vanish = np.nan if has[-1] else (speeds[last[-1] + 1] if last.size else speeds[0])
        out["metric__ssv_vanishing_speed"] = _scalar(vanish, "rpm", "no SSV from this speed")


def case_summary(results: dict[str, xr.Dataset]) -> xr.Dataset:
    """The ``study.nc`` variables of one case from its stage results (module notes)."""
    out: dict = {}
    if "thd" in results:
        _thd(results["thd"], out)
    if "campbell" in results:
        _campbell(results["campbell"], out)
    if "unbalance" in results:
        _unbalance(results["unbalance"], out)
    if "spectra" in results:
        _spectra(results["spectra"], out)
    coords = out.pop("coords", {})
    return xr.Dataset(out, coords=coords)
