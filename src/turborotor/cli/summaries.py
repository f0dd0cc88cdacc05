"""The console tables of each stage's result, read from its Dataset.

:func:`summary` gives the lines the command line prints after a stage; nothing
here computes what the Dataset does not hold.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from turborotor.pipeline import Stage, StageResult
from turborotor.units import rad_s_to_rpm

__all__ = ["summary"]

_WHIRL = {1: "forward", -1: "backward", 0: "planar"}


def _krpm(speed_rad_s) -> np.ndarray:
    return np.asarray(rad_s_to_rpm(np.asarray(speed_rad_s, dtype=float))) / 1e3


def _free_free(result: StageResult) -> list[str]:
    ds = result.dataset
    lines = [
        f"free-free modes of {ds.attrs['body']} ({ds.attrs['body_mass'] * 1e3:.1f} g, "
        f"{ds.attrs['n_elements']} elements)",
        f"  {'mode':>4}  {'frequency, Hz':>14}",
    ]
    for mode, frequency in zip(ds["mode"].values, ds["freefree_frequency"].values, strict=True):
        lines.append(f"  {int(mode):>4}  {frequency:>14,.1f}")
    return lines


def _calibration(result: StageResult) -> list[str]:
    ds = result.dataset
    verdict = "converged" if ds.attrs["converged"] else "NOT converged"
    lines = [f"calibration of {ds.attrs['body']}: {verdict}", f"  {ds.attrs['message']}"]
    for label, value in zip(ds["parameter"].values, ds["value"].values, strict=True):
        lines.append(f"  {label:<32} {value:8.4f}")
    lines.append(f"  {'mode':>4}  {'measured, Hz':>13}  {'computed, Hz':>13}  {'error, %':>9}")
    for k in range(ds.sizes["mode"]):
        row = ds.isel(mode=k)
        lines.append(
            f"  {int(row['mode']):>4}  {float(row['target_frequency']):>13,.1f}  "
            f"{float(row['computed_frequency']):>13,.1f}  "
            f"{100 * float(row['relative_error']):>9.3f}"
        )
    return lines


def _coverage(result: StageResult, speeds: np.ndarray) -> list[str]:
    out = []
    for conn in result.model.system.connections:
        table = conn.coefficients
        if not (table.covers(float(speeds[0])) and table.covers(float(speeds[-1]))):
            low, high = _krpm(table.speeds[[0, -1]])
            out.append(
                f"  note: {conn.name!r} coefficients are tabulated from {low:g} to {high:g} "
                "krpm; outside, the end values are held"
            )
    return out


def _films_note(result: StageResult) -> list[str]:
    """A warning where a model that can compute its film coefficients used the file's."""
    source = result.dataset.attrs.get("coefficient_source")
    if source != "model_file" or result.model.bearing is None:
        return []
    return [
        "  warning: these results use the model file's film coefficient tables, not the "
        "bearing THD's; `turborotor run` computes them, or pass --thd DIR/thd.nc"
    ]


def _campbell(result: StageResult) -> list[str]:
    """The modes at the first and the last speed, each with its own whirl and shape,
    and the 1X critical speeds (mode numbers: the tracked modes of the Dataset)."""
    ds = result.dataset
    unstable = int(ds.attrs.get("unstable_modes", 0))
    verdict = (
        "every mode stable at every speed"
        if unstable == 0
        else f"{unstable} (speed, mode) points UNSTABLE"
    )
    lines = [
        f"damped modes at {ds.sizes['speed']} speeds: {verdict} "
        f"(eigenvalue solver: {ds.attrs.get('status', '?')})"
    ]
    picks = [0] if ds.sizes["speed"] == 1 else [0, ds.sizes["speed"] - 1]
    for s in picks:
        at = ds.isel(speed=s)
        lines.append(
            f"  at {_krpm(at['speed_rad_s'].values):,.0f} krpm: "
            f"{'f, Hz':>9}  {'zeta':>8}  {'whirl':>8}  shape"
        )
        for mode in range(ds.sizes["mode"]):
            f = float(at["natural_frequency"].isel(mode=mode))
            if not np.isfinite(f):
                continue
            zeta = float(at["damping_ratio"].isel(mode=mode))
            whirl = _WHIRL.get(int(at["whirl"].isel(mode=mode)), "")
            # the dataset's criterion, so that console, figures and files agree
            flag = "" if bool(at["stable"].isel(mode=mode)) else "  UNSTABLE"
            lines.append(
                f"    {int(at['mode'][mode]):>4} {f:>13,.0f}  {zeta:>8.4f}  {whirl:>8}  "
                f"{at['shape'].isel(mode=mode).values}{flag}"
            )
    lines += _critical_speeds(ds)
    return lines + _coverage(result, result.model.analysis.campbell.speeds) + _films_note(result)


def _critical_speeds(ds: xr.Dataset) -> list[str]:
    """The 1X critical-speed table: AF = 1/(2 zeta) of the damped eigenvalue, and the
    API 684 separation margin from the operating range (negative: inside it)."""
    if "critical_speed" not in ds:
        return []
    low, high = _krpm([ds.attrs["operating_speed_min"], ds.attrs["operating_speed_max"]])
    lines = [
        "  1X critical speeds: AF = 1/(2 zeta) of the damped eigenvalue; SM = API 684",
        f"  separation margin from the operating range {low:,.0f}-{high:,.0f} krpm "
        "(< 0: inside it)",
        f"    {'no.':>3} {'krpm':>7} {'f, Hz':>8} {'mode':>4} {'whirl':>8} {'zeta':>8} "
        f"{'AF':>7} {'SM, %':>7}  shape",
    ]
    if ds.sizes.get("critical", 0) == 0:
        return [*lines, "    none: no mode crosses the 1X line in the speed range"]
    for k in range(ds.sizes["critical"]):
        c = ds.isel(critical=k)
        af = float(c["amplification_factor"])
        lines.append(
            f"    {'C' + str(k + 1):>3} {float(c['critical_speed_rpm']) / 1e3:>7,.1f} "
            f"{float(c['critical_frequency']):>8,.0f} {int(c['critical_mode']):>4} "
            f"{_WHIRL.get(int(c['critical_whirl']), ''):>8} "
            f"{float(c['critical_damping_ratio']):>8.4f} "
            f"{(f'{af:7.2f}' if np.isfinite(af) else '    inf')} "
            f"{float(c['separation_margin']):>7.1f}  {c['critical_shape'].values}"
        )
    return lines


def _node(ds: xr.Dataset, body: str, station: int) -> int:
    hits = np.flatnonzero((ds["body"].values == body) & (ds["station"].values == station))
    return int(hits[0])


def _station_label(ds: xr.Dataset, node: int) -> str:
    """``"compressor_nose (rotor 3)"`` where the station has a name, else ``"rotor 3"``."""
    body, station = str(ds["body"].values[node]), int(ds["station"].values[node])
    name = str(ds["station_name"].values[node]) if "station_name" in ds.coords else ""
    return f"{name} ({body} {station})" if name else f"{body} {station}"


def _unbalance(result: StageResult) -> list[str]:
    ds = result.dataset
    settings = result.model.analysis.unbalance
    lines = [
        f"imbalance response at {ds.sizes['speed']} speeds "
        f"(total imbalance {ds.attrs.get('imbalance_total', 0) * 1e6:.4g} g*mm)",
        f"  {'station':<26} {'max x, um':>10} {'max y, um':>10} {'at, krpm':>9}",
    ]
    krpm = _krpm(ds["speed_rad_s"].values)
    for ref in settings.output_stations:
        node = _node(ds, ref.body, ref.station)
        amp = ds["amplitude"].isel(node=node).values
        s = int(np.argmax(amp.max(axis=1)))
        lines.append(
            f"  {_station_label(ds, node):<26} {amp[:, 0].max() * 1e6:>10.3f} "
            f"{amp[:, 1].max() * 1e6:>10.3f} {krpm[s]:>9.1f}"
        )
    if "within_allowed" in ds.attrs:
        body, station = ds.attrs["allowed_station"].split(":")
        where = _station_label(ds, _node(ds, body, int(station)))
        peak, limit = ds.attrs["max_amplitude_at_allowed_station"], ds.attrs["allowed_amplitude"]
        verdict = "within" if ds.attrs["within_allowed"] else "EXCEEDS"
        lines.append(
            f"  {where}: max {peak * 1e6:.2f} um 0-pk {verdict} the allowed {limit * 1e6:.1f} um"
        )
    return lines + _coverage(result, settings.speeds) + _films_note(result)


def _balance(result: StageResult) -> list[str]:
    ds = result.dataset
    e_lim, u_lim = float(ds["e_lim"]), float(ds["U_lim"])
    return [
        f"balance quality G{ds.attrs['grade_mm_s']:g} at "
        f"{_krpm(ds.attrs['speed_rad_s']):g} krpm, m = {ds.attrs['rotor_mass_kg'] * 1e3:.1f} g",
        f"  e_lim = {e_lim * 1e6:.3f} um, U_lim = {u_lim * 1e6:.4f} g*mm, "
        f"adjusted {float(ds['U_lim_adjusted']) * 1e6:.4f} g*mm",
        f"  the model's imbalances total {float(ds['model_imbalance']) * 1e6:.4f} g*mm",
    ]


def _thd(result: StageResult) -> list[str]:
    ds = result.dataset
    lines = [
        f"bearing THD at {ds.sizes['speed']} speeds: {ds.attrs.get('status', '?')}",
        f"  {'krpm':>6} {'bearing':>7} {'T_i mean':>8} {'T_i max':>8} {'c_i, um':>8} "
        f"{'mu_i, cP':>8} {'P_i, W':>7} {'P_th, W':>7} {'Q_i, l/min':>10} {'C_MIN, um':>9} ok",
    ]
    columns = [
        ("inner_temperature_mean", 1.0, 8, 1),
        ("inner_temperature_max", 1.0, 8, 1),
        ("inner_clearance", 1e6, 8, 3),
        ("inner_viscosity", 1e3, 8, 3),
        ("drag_power_inner", 1.0, 7, 1),
        ("drag_power_thrust", 1.0, 7, 1),
        ("flow_inner", 6e4, 10, 4),
        ("thrust_c_min", 1e6, 9, 2),
    ]
    converged = np.asarray(ds["converged"].values, dtype=bool)
    for s, speed in enumerate(_krpm(ds["speed_rad_s"].values)):
        for b, name in enumerate(ds["bearing"].values):
            cells = []
            for var, scale, width, digits in columns:
                value = float(ds[var].isel(speed=s, bearing=b)) * scale if var in ds else np.nan
                cells.append(f"{value:>{width}.{digits}f}")
            ok = "yes" if converged[s] else "NO"
            lines.append(f"  {speed:>6.0f} {name:>7} {' '.join(cells)} {ok}")
    return lines


def _continuous(ds) -> list[str]:
    bad = int(np.sum(ds["integrator_ok"].values == 0))
    a = ds.attrs
    return [
        f"continuous run-up {float(_krpm(a['start_speed_rad_s'])):.1f} to "
        f"{float(_krpm(a['end_speed_rad_s'])):.1f} krpm in {a['duration_s']:g} s ({a['method']}, "
        f"rtol {a['rtol']:g}, atol {a['atol_m']:g} m, {a['forces']} films): "
        f"{ds.sizes['time']} samples, {ds.sizes['chunk']} chunks, {bad} failed",
        f"  {int(ds['steps'].sum())} steps, {int(ds['rejected'].sum())} rejected, "
        f"total wall time {float(ds['wall_time'].sum()):.1f} s",
    ]


def _transient(result: StageResult) -> list[str]:
    ds = result.dataset
    if "speed" not in ds.dims:
        return _continuous(ds)
    bad = int(np.sum(ds["integrator_ok"].values == 0))
    newton = int(np.sum(ds["equilibrium_converged"].values))
    return [
        f"nonlinear run-up at {ds.sizes['speed']} speeds ({ds.attrs.get('method')}, rtol "
        f"{ds.attrs.get('rtol'):g}, atol {ds.attrs.get('atol_m'):g} m, "
        f"{ds.attrs.get('duration_s'):g} s each, {ds.attrs.get('forces')} films): "
        f"{bad} integrations failed, Newton equilibrium at {newton} of {ds.sizes['speed']}",
        f"  {'krpm':>6} {'steps':>8} {'rejected':>8} {'max err':>7} {'wall, s':>7} equilibrium",
        *(
            f"  {krpm:>6.0f} {int(ds['steps'][s]):>8d} {int(ds['rejected'][s]):>8d} "
            f"{float(ds['max_error'][s]):>7.3f} {float(ds['wall_time'][s]):>7.2f} "
            f"{str(ds['equilibrium'].values[s])[:40]}"
            for s, krpm in enumerate(_krpm(ds["speed_rad_s"].values))
        ),
        f"  total wall time {float(ds['wall_time'].sum()):.1f} s (summed over speeds)",
        *_transient_notes(ds),
    ]


def _transient_notes(ds) -> list[str]:
    """Why each failed speed stopped; how often Reynolds films were rescued by
    continuation or took the Swift-Stieber film, and how often a force table was
    evaluated beyond its nodes."""
    krpm = _krpm(ds["speed_rad_s"].values)
    lines = [
        f"  {krpm[s]:.0f} krpm: {ds['integrator_status'].values[s]}"
        for s in np.flatnonzero(ds["integrator_ok"].values == 0)
    ]
    for name, what in (
        ("reynolds_rescues", "JFO solve reached by continuation where it failed"),
        ("reynolds_fallbacks", "Swift-Stieber film where the JFO film's solve failed"),
        ("table_extrapolated", "force table beyond its nodes (its edge continued linearly)"),
    ):
        if name in ds and int(ds[name].sum()):
            per_film = zip(ds["film"].values, ds[name].sum("speed").values, strict=True)
            films = ", ".join(f"{film} {int(n)}" for film, n in per_film if n)
            lines.append(f"  {what}, evaluations: {films}")
    return lines


def _spectra(result: StageResult) -> list[str]:
    ds = result.dataset
    node = 0
    label = f"{ds['body'].values[node]} {int(ds['station'].values[node])}"
    lines = [
        f"run-up components at {label}, y (total motion 0-pk; 1X, SSV 0-pk; min film "
        "over all films):",
        f"  {'krpm':>6} {'total, um':>9} {'1X, um':>8} {'SSV, um':>8} {'f_SSV/f_s':>9} "
        f"{'h_min, um':>9} rub",
    ]
    one = ds.isel(node=node).sel(direction="y")
    every = max(1, ds.sizes["speed"] // 20)  # a continuous run-up has a row per window
    for s, krpm in enumerate(_krpm(ds["speed_rad_s"].values)):
        if s % every:
            continue
        row = one.isel(speed=s)
        rub = "yes" if bool(ds["rub"].isel(speed=s).any()) else "no"
        h_min = float(ds["min_film"].isel(speed=s).min()) * 1e6
        h_text = f"{h_min:>9.3f}" if np.isfinite(h_min) else f"{'-':>9}"
        if "integrator_ok" in ds and int(ds["integrator_ok"].isel(speed=s)) == 0:
            # its samples end at the failure: no spectra; its films as far as it went
            lines.append(f"  {krpm:>6.0f} {'integration failed':>38} {h_text} {rub}")
            continue
        ssv, ratio = float(row["amp_ssv"]), float(row["whirl_ratio"])
        # NaN marks an absent component here (spectra notes): say so
        ssv_text = f"{ssv * 1e6:>8.3f}" if np.isfinite(ssv) else f"{'none':>8}"
        ratio_text = f"{ratio:>9.3f}" if np.isfinite(ratio) else f"{'-':>9}"
        lines.append(
            f"  {krpm:>6.0f} {float(row['total_motion']) * 1e6:>9.3f} "
            f"{float(row['amp_1x']) * 1e6:>8.3f} {ssv_text} {ratio_text} {h_text} {rub}"
        )
    if "within_allowed" in ds.attrs:
        verdict = "within" if ds.attrs["within_allowed"] else "EXCEEDS"
        lines.append(
            f"  {ds.attrs['allowed_station']}: max total motion "
            f"{ds.attrs['max_total_motion_at_allowed_station'] * 1e6:.2f} um {verdict} the "
            f"allowed {ds.attrs['allowed_amplitude'] * 1e6:.1f} um"
            + (
                f" over the speeds that integrated ({ds.attrs['failed_speeds']} failed)"
                if ds.attrs.get("failed_speeds")
                else ""
            )
        )
    return lines


_SUMMARIES: dict[Stage, Callable[[StageResult], list[str]]] = {
    Stage.FREE_FREE: _free_free,
    Stage.THD: _thd,
    Stage.CALIBRATION: _calibration,
    Stage.CAMPBELL: _campbell,
    Stage.UNBALANCE: _unbalance,
    Stage.BALANCE: _balance,
    Stage.TRANSIENT: _transient,
    Stage.SPECTRA: _spectra,
}


def summary(result: StageResult) -> list[str]:
    """The lines printed after one finished stage."""
    return _SUMMARIES[result.stage](result)
