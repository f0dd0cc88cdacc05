"""The bearing THD job behind ``turborotor thd``, and computed film coefficients for the rotor.

``run_thd`` solves the model's ``[bearing]`` section over its speeds (each finished
speed is written to ``DIR/thd_parts/`` at once, so an interrupted sweep resumes
where it stopped), writes ``DIR/thd.nc`` and the figures, and returns the model
with the computed inner and outer film coefficients in place of the file's
tables. ``with_thd_coefficients`` does the same from a saved ``thd.nc``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr

from turborotor.cli.jobs import JobResult, _save_figure
from turborotor.io import DirectoryStore, ModelFileError, save_dataset
from turborotor.model import Turbocharger, replace_film_coefficients

__all__ = ["run_thd", "with_thd_coefficients"]

_RPM = 60.0 / (2.0 * np.pi)
SpeedProgress = Callable[[int, int, float], None]


def _no_bearing(model: Turbocharger) -> ModelFileError:
    path = model.source.path if model.source is not None else model.name
    return ModelFileError(path, "bearing", "the model has no [bearing] section: add it")


def with_thd_coefficients(model: Turbocharger, thd: xr.Dataset) -> Turbocharger:
    """``model`` with the film coefficients of a THD result (``thd.nc``) in its films."""
    from turborotor.bearing.thd import coefficient_tables

    try:
        system = replace_film_coefficients(model.system, coefficient_tables(thd))
    except ValueError as exc:
        path = model.source.path if model.source is not None else model.name
        raise ModelFileError(path, "films", str(exc)) from None
    return dataclasses.replace(model, system=system)


def run_thd(model: Turbocharger, out: Path, progress: SpeedProgress | None = None) -> JobResult:
    """Bearing THD sweep: ``thd.nc``, figures, and the model with computed coefficients."""
    from turborotor.bearing.thd import THDSettings, thd_sweep
    from turborotor.plots import thd as thd_plots

    bearing = model.bearing
    if bearing is None:
        raise _no_bearing(model)
    out.mkdir(parents=True, exist_ok=True)
    ds = thd_sweep(
        bearing.system,
        bearing.lubricant,
        bearing.conditions,
        bearing.speeds,
        settings=bearing.settings or THDSettings(),
        store=DirectoryStore(out / "thd_parts"),
        progress=progress,
    )
    job = JobResult("thd", ds, [save_dataset(ds, out / "thd.nc", model)])
    figures = {
        "ring_temperature": thd_plots.plot_ring_temperature_maps(ds),
        "inner_film": thd_plots.plot_film_maps(ds, film="inner"),
        "outer_film": thd_plots.plot_film_maps(ds, film="outer"),
        "thrust_pressure": thd_plots.plot_thrust_pressure(ds),
        "temperatures": thd_plots.plot_temperatures_vs_speed(ds),
        "exit_temperatures": thd_plots.plot_exit_temperatures(ds),
        "flows": thd_plots.plot_flows(ds),
        "drag_powers": thd_plots.plot_drag_powers(ds),
        "heat_flows": thd_plots.plot_heat_flows(ds),
        "energy_flow": thd_plots.plot_energy_flow_diagram(ds),
        "thrust_c_min": thd_plots.plot_thrust_c_min(ds),
    }
    for name, figure in figures.items():
        _save_figure(figure, out / f"thd_{name}.png", job.files)
    job.lines = _summary(ds)
    job.model = with_thd_coefficients(model, ds)
    return job


def _summary(ds: xr.Dataset) -> list[str]:
    krpm = ds["speed_rad_s"].values * _RPM / 1e3
    lines = [
        f"bearing THD at {ds.sizes['speed']} speeds: {ds.attrs.get('status', '?')}",
        f"  {'krpm':>6} {'bearing':>7} {'T_i mean':>8} {'T_i max':>8} {'c_i, um':>8} "
        f"{'mu_i, cP':>8} {'P_i, W':>7} {'P_th, W':>7} {'Q_i, l/min':>10} {'C_MIN, um':>9} ok",
    ]
    for s, speed in enumerate(krpm):
        converged = bool(np.asarray(ds["converged"].values)[s])
        for b, name in enumerate(ds["bearing"].values):
            pick = {"speed": s, "bearing": b}

            def value(var: str, scale: float = 1.0, pick=pick) -> float:
                return float(ds[var].isel(pick)) * scale if var in ds else float("nan")

            lines.append(
                f"  {speed:>6.0f} {name:>7} {value('inner_temperature_mean'):>8.1f} "
                f"{value('inner_temperature_max'):>8.1f} {value('inner_clearance', 1e6):>8.3f} "
                f"{value('inner_viscosity', 1e3):>8.3f} {value('drag_power_inner'):>7.1f} "
                f"{value('drag_power_thrust'):>7.1f} {value('flow_inner', 6e4):>10.4f} "
                f"{value('thrust_c_min', 1e6):>9.2f} {'yes' if converged else 'NO'}"
            )
    return lines
