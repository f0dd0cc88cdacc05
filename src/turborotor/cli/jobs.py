"""The jobs behind the commands: compute, save (netCDF + PNG), summarise.

Each job takes a loaded :class:`~turborotor.model.Turbocharger` and an output
folder, runs one analysis through the library's pure functions, writes its
results (``DIR/<name>.nc`` via :func:`turborotor.io.save_dataset`, figures as
PNG) and returns a :class:`JobResult` with the lines of a short table. Nothing
here does physics; the command line only adds argument parsing and printing.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

from turborotor.io import ModelFileError, save_dataset
from turborotor.model import FreeFreeSettings, Turbocharger

__all__ = [
    "JobResult",
    "run_balance",
    "run_calibration",
    "run_campbell",
    "run_free_free",
    "run_unbalance",
    "sweep",
]

_RPM = 60.0 / (2.0 * np.pi)
Progress = Callable[[int], Iterator[int]]


@dataclass(slots=True)
class JobResult:
    """What a job wrote and what it has to say."""

    name: str
    dataset: xr.Dataset
    files: list[Path] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    model: Turbocharger | None = None


def _no_progress(n: int) -> Iterator[int]:
    return iter(range(n))


def _not_asked(model: Turbocharger, section: str, what: str) -> ModelFileError:
    path = model.source.path if model.source is not None else model.name
    return ModelFileError(path, f"analysis.{section}", f"the model asks for no {what}: add it")


def _save_figure(fig, path: Path, files: list[Path]) -> None:
    fig.savefig(path)
    files.append(path)


def sweep(
    analysis: Callable[[np.ndarray], xr.Dataset],
    speeds: np.ndarray,
    progress: Progress = _no_progress,
    chunks: int = 20,
) -> xr.Dataset:
    """``analysis(speeds)`` in chunks along ``speed``, so that progress can be shown.

    The analyses are independent speed by speed, so the chunks concatenate into
    the Dataset one call would give; ``unstable_modes`` is summed over chunks and
    a ``status`` other than ``"ok"`` is kept.
    """
    parts = np.array_split(speeds, min(chunks, speeds.size))
    results = [analysis(parts[k]) for k in progress(len(parts))]
    ds = xr.concat(
        results,
        dim="speed",
        data_vars="minimal",
        coords="minimal",
        compat="override",
        combine_attrs="override",
    )
    if "unstable_modes" in ds.attrs:
        ds.attrs["unstable_modes"] = int(sum(r.attrs["unstable_modes"] for r in results))
    bad = [r.attrs["status"] for r in results if r.attrs.get("status", "ok") != "ok"]
    if bad:
        ds.attrs["status"] = bad[0]
    return ds


def run_free_free(model: Turbocharger, out: Path) -> JobResult:
    """Free-free modes of the rotor (or the body the model names): ``modes.nc``."""
    from turborotor.linear import free_free_modes
    from turborotor.plots import draw_model, plot_free_free_modes

    settings = model.analysis.free_free or FreeFreeSettings(body=model.system.rotor.name)
    body = model.system.bodies[settings.body]
    ds = free_free_modes(body, settings.n_modes)
    job = JobResult("modes", ds, [save_dataset(ds, out / "modes.nc", model)])
    _save_figure(draw_model(model), out / "model.png", job.files)
    _save_figure(plot_free_free_modes(ds), out / "modes.png", job.files)
    job.lines.append(
        f"free-free modes of {body.name} ({body.mass * 1e3:.1f} g, {len(body.elements)} elements)"
    )
    job.lines.append(f"  {'mode':>4}  {'frequency, Hz':>14}")
    for mode, frequency in enumerate(ds["freefree_frequency"].values, start=1):
        job.lines.append(f"  {mode:>4}  {frequency:>14,.1f}")
    return job


def run_calibration(model: Turbocharger, out: Path) -> JobResult:
    """Tune the rotor to measured free-free frequencies: ``calibration.nc``.

    The returned ``JobResult.model`` is the model with the tuned rotor.
    """
    from turborotor.calibration import calibrate
    from turborotor.linear import free_free_modes
    from turborotor.plots import plot_free_free_modes

    settings = model.analysis.calibration
    if settings is None:
        raise _not_asked(model, "calibration", "calibration ([analysis.calibration])")
    rotor = model.system.rotor
    result = calibrate(rotor, settings.targets, settings.parameters)
    ds = result.dataset
    job = JobResult("calibration", ds, [save_dataset(ds, out / "calibration.nc", model)])
    tuned = free_free_modes(result.body, max(2, len(settings.targets)))
    _save_figure(plot_free_free_modes(tuned), out / "calibrated_modes.png", job.files)
    system = dataclasses.replace(model.system, rotor=result.body)
    job.model = dataclasses.replace(model, system=system)
    job.lines.append(
        f"calibration of {rotor.name}: {'converged' if result.converged else 'NOT converged'}"
    )
    job.lines.append(f"  {result.message}")
    for label, value in zip(ds["parameter"].values, ds["value"].values, strict=True):
        job.lines.append(f"  {label:<32} {value:8.4f}")
    job.lines.append(f"  {'mode':>4}  {'measured, Hz':>13}  {'computed, Hz':>13}  {'error, %':>9}")
    for k in range(ds.sizes["mode"]):
        row = ds.isel(mode=k)
        error = 100 * float(row["relative_error"])
        job.lines.append(
            f"  {int(row['mode']):>4}  {float(row['target_frequency']):>13,.1f}  "
            f"{float(row['computed_frequency']):>13,.1f}  {error:>9.3f}"
        )
    return job


def _coverage_warning(model: Turbocharger, speeds: np.ndarray) -> list[str]:
    out = []
    for conn in model.system.connections:
        table = conn.coefficients
        if not (table.covers(float(speeds[0])) and table.covers(float(speeds[-1]))):
            out.append(
                f"  note: {conn.name!r} coefficients are tabulated from "
                f"{table.speeds[0] * _RPM / 1e3:g} to {table.speeds[-1] * _RPM / 1e3:g} "
                "krpm; outside, the end values are held"
            )
    return out


def run_campbell(model: Turbocharger, out: Path, progress: Progress = _no_progress) -> JobResult:
    """Damped eigenvalues versus speed: ``campbell.nc``, Campbell and mode-shape figures."""
    from turborotor.linear import damped_modes
    from turborotor.plots import plot_campbell, plot_mode_shapes
    from turborotor.rotor import assemble

    settings = model.analysis.campbell
    if settings is None:
        raise _not_asked(model, "campbell", "Campbell diagram ([analysis.campbell])")
    assembled = assemble(model.system)
    ds = sweep(lambda s: damped_modes(assembled, s, settings.n_modes), settings.speeds, progress)
    job = JobResult("campbell", ds, [save_dataset(ds, out / "campbell.nc", model)])
    _save_figure(plot_campbell(ds), out / "campbell.png", job.files)
    _save_figure(plot_mode_shapes(ds, settings.shape_speed), out / "mode_shapes.png", job.files)
    job.lines += _campbell_table(ds)
    job.lines += _coverage_warning(model, settings.speeds)
    return job


def _campbell_table(ds: xr.Dataset) -> list[str]:
    """The modes at the first and the last speed, each with its own whirl and shape.

    Modes are ordered by frequency at each speed (not tracked across speeds), so a
    row per mode index would mix modes where Campbell curves cross: each speed is
    listed on its own instead.
    """
    lines = [
        f"damped modes at {ds.sizes['speed']} speeds "
        f"({ds.attrs.get('unstable_modes', 0)} unstable points; status: "
        f"{ds.attrs.get('status', '?')})"
    ]
    whirl_names = {1: "forward", -1: "backward", 0: "planar"}
    picks = [0] if ds.sizes["speed"] == 1 else [0, ds.sizes["speed"] - 1]
    for s in picks:
        at = ds.isel(speed=s)
        lines.append(
            f"  at {float(at['speed_rad_s']) * _RPM / 1e3:,.0f} krpm: "
            f"{'f, Hz':>9}  {'zeta':>8}  {'whirl':>8}  shape"
        )
        for mode in range(ds.sizes["mode"]):
            f = float(at["natural_frequency"].isel(mode=mode))
            if not np.isfinite(f):
                continue
            zeta = float(at["damping_ratio"].isel(mode=mode))
            whirl = whirl_names.get(int(at["whirl"].isel(mode=mode)), "")
            flag = "  UNSTABLE" if zeta < 0 else ""
            lines.append(
                f"    {mode + 1:>4} {f:>13,.0f}  {zeta:>8.4f}  {whirl:>8}  "
                f"{at['shape'].isel(mode=mode).values}{flag}"
            )
    return lines


def run_unbalance(model: Turbocharger, out: Path, progress: Progress = _no_progress) -> JobResult:
    """Synchronous imbalance response: ``unbalance.nc``, response and shape figures."""
    from turborotor.linear import unbalance_response
    from turborotor.plots import plot_deflected_shapes, plot_unbalance_response
    from turborotor.plots.unbalance import node_of
    from turborotor.rotor import assemble

    settings = model.analysis.unbalance
    if settings is None:
        raise _not_asked(model, "unbalance", "imbalance response ([analysis.unbalance])")
    assembled = assemble(model.system)
    ds = sweep(lambda s: unbalance_response(assembled, s), settings.speeds, progress)
    stations = settings.output_stations
    limit, where = settings.allowed_amplitude, settings.allowed_station
    lines = [
        f"imbalance response at {ds.sizes['speed']} speeds "
        f"(total imbalance {ds.attrs.get('imbalance_total', 0) * 1e6:.4g} g*mm)",
        f"  {'station':<18} {'max x, um':>10} {'max y, um':>10} {'at, krpm':>9}",
    ]
    krpm = ds["speed_rad_s"].values * _RPM / 1e3
    for ref in stations:
        amp = ds["amplitude"].isel(node=node_of(ds, ref)).values
        s = int(np.argmax(amp.max(axis=1)))
        lines.append(
            f"  {ref.body + ' ' + str(ref.station):<18} {amp[:, 0].max() * 1e6:>10.3f} "
            f"{amp[:, 1].max() * 1e6:>10.3f} {krpm[s]:>9.1f}"
        )
    if limit is not None and where is not None:
        peak = float(ds["amplitude"].isel(node=node_of(ds, where)).max())
        verdict = "within" if peak <= limit else "EXCEEDS"
        ds.attrs.update(
            allowed_amplitude=limit,
            allowed_station=f"{where.body}:{where.station}",
            max_amplitude_at_allowed_station=peak,
            within_allowed=int(peak <= limit),
        )
        lines.append(
            f"  {where.body} {where.station}: max {peak * 1e6:.2f} um 0-pk {verdict} "
            f"the allowed {limit * 1e6:.1f} um"
        )
    job = JobResult("unbalance", ds, [save_dataset(ds, out / "unbalance.nc", model)])
    fig = plot_unbalance_response(ds, stations, allowed_amplitude=limit, allowed_station=where)
    _save_figure(fig, out / "unbalance.png", job.files)
    fig = plot_deflected_shapes(ds, settings.deflected_shape_speeds)
    _save_figure(fig, out / "deflected_shapes.png", job.files)
    job.lines = lines + _coverage_warning(model, settings.speeds)
    return job


def run_balance(model: Turbocharger, out: Path) -> JobResult:
    """ISO 1940 permissible imbalance against the model's imbalances: ``balance.nc``."""
    from turborotor.linear import balance_quality

    settings = model.analysis.balance
    if settings is None:
        raise _not_asked(model, "balance", "balance quality ([analysis.balance])")
    mass = settings.rotor_mass if settings.rotor_mass is not None else model.system.rotor.mass
    quality = balance_quality(
        settings.grade * 1e3, settings.speed, mass, settings.bearing_span, settings.wheel_span
    )
    total = sum(i.amount for i in model.system.imbalances)
    ds = xr.Dataset(
        {
            "e_lim": ((), quality.e_lim, {"units": "m"}),
            "U_lim": ((), quality.U_lim, {"units": "kg m"}),
            "U_lim_adjusted": ((), quality.U_lim_adjusted, {"units": "kg m"}),
            "model_imbalance": ((), total, {"units": "kg m"}),
        },
        attrs={
            "analysis": "balance_quality",
            "grade_mm_s": settings.grade * 1e3,
            "speed_rad_s": settings.speed,
            "rotor_mass_kg": mass,
        },
    )
    job = JobResult("balance", ds, [save_dataset(ds, out / "balance.nc", model)])
    job.lines = [
        f"balance quality G{settings.grade * 1e3:g} at {settings.speed * _RPM / 1e3:g} krpm, "
        f"m = {mass * 1e3:.1f} g",
        f"  e_lim = {quality.e_lim * 1e6:.3f} um, U_lim = {quality.U_lim * 1e6:.4f} g*mm, "
        f"adjusted {quality.U_lim_adjusted * 1e6:.4f} g*mm",
        f"  the model's imbalances total {total * 1e6:.4f} g*mm",
    ]
    return job
