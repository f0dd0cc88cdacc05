"""Spectra of a run-up: waterfall, components, total motion, films, forward modes.

:func:`runup_spectra` turns the ``transient`` Dataset of :func:`~.runup.run_up`
into the ``spectra`` Dataset of spec page 04, "Post-processing", with the
estimators of :mod:`turborotor.signal`; :func:`forward_mode_frequencies` gives the
linear analysis's forward whirl frequencies at the same speeds, against which the
whirl frequency ratio is read.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.model import StationRef, Turbocharger
from turborotor.signal import components, deflected_shape, rub_detection, total_motion, waterfall

__all__ = ["forward_mode_frequencies", "runup_spectra"]


def forward_mode_frequencies(
    model: Turbocharger, speeds: np.ndarray, n_modes: int = 8
) -> xr.DataArray:
    """Damped natural frequencies (Hz) of the forward whirl modes, per speed.

    ``model`` should carry the film coefficients the transient linearises (the
    THD's: :func:`~turborotor.pipeline.with_thd_coefficients`). Modes are the
    lowest ``2 n_modes`` of :func:`~turborotor.linear.damped_modes`, kept where
    ``whirl = +1``, in ascending frequency; NaN pads.

    Returns
    -------
    xarray.DataArray
        ``forward_mode_frequency`` on (speed, mode), Hz.
    """
    from turborotor.linear import damped_modes
    from turborotor.rotor import assemble

    ds = damped_modes(assemble(model.system), np.asarray(speeds, dtype=float), 2 * n_modes)
    f = np.where(ds["whirl"].values == 1, ds["natural_frequency"].values, np.nan)
    out = np.full((f.shape[0], n_modes), np.nan)
    for s in range(f.shape[0]):
        row = np.sort(f[s][np.isfinite(f[s]) & (f[s] > 0)])[:n_modes]
        out[s, : row.size] = row
    return xr.DataArray(
        out,
        dims=("speed", "mode"),
        coords={
            "speed": ds["speed"].values,
            "mode": ("mode", np.arange(1, n_modes + 1), {"long_name": "forward mode number"}),
        },
        name="forward_mode_frequency",
        attrs={"units": "Hz", "long_name": "forward whirl natural frequency (linear)"},
    )


def _label(ds: xr.Dataset, node: int) -> str:
    return f"{ds['body'].values[node]}:{int(ds['station'].values[node])}"


def _allowed(ds: xr.Dataset, limit: float | None, where: StationRef | None) -> dict:
    if limit is None or where is None:
        return {}
    hit = np.flatnonzero(
        (ds["body"].values == where.body) & (ds["station"].values == where.station)
    )
    if hit.size != 1:
        return {}
    peak = float(ds["total_motion"].isel(node=int(hit[0])).max())
    if not np.isfinite(peak):  # no speed integrated: nothing to check
        return {}
    return {
        "allowed_amplitude": limit,
        "allowed_station": f"{where.body}:{where.station}",
        "max_total_motion_at_allowed_station": peak,
        "within_allowed": int(peak <= limit),
    }


def _reference_node(ds: xr.Dataset, where: StationRef | None) -> int:
    """Position along ``node`` of ``where``, else of the node with the largest mean SSV."""
    if where is not None:
        hit = np.flatnonzero(
            (ds["body"].values == where.body) & (ds["station"].values == where.station)
        )
        if hit.size:
            return int(hit[0])
    amp = np.nan_to_num(ds["amp_ssv"].sel(direction="y").values).mean(axis=0)
    return int(np.argmax(amp))


def _ssv_shape(window: xr.Dataset, spectra: xr.Dataset, node: int) -> xr.Dataset:
    """The deflected shape at the dominant SSV frequency of ``node`` (y), per speed.

    Phases are referred to ``node``'s y motion; a speed without SSV there has a
    NaN shape.
    """
    freq = spectra["freq_ssv"].isel(node=node).sel(direction="y").values
    shape = deflected_shape(window, freq, reference_node=node)
    return xr.Dataset(
        {
            "ssv_shape_amplitude": shape["amplitude"].assign_attrs(
                long_name="deflected shape at the SSV frequency, 0-pk amplitude"
            ),
            "ssv_shape_phase": shape["phase"].assign_attrs(
                long_name="deflected shape at the SSV frequency, phase against the reference"
            ),
            "ssv_shape_frequency": (
                ("speed",),
                freq,
                {"units": "Hz", "long_name": "SSV frequency of the deflected shape"},
            ),
        },
        attrs={"ssv_shape_reference_node": node},
    )


def _films(transient: xr.Dataset, fraction: float) -> xr.Dataset:
    """Minimum film and rub of each speed and film, a failed speed from what it integrated.

    A speed whose integration failed (``integrator_ok`` 0) has NaN samples from the
    failure on. Its minimum film is taken over the samples before it, and where the
    kept window holds none (the failure came earlier), ``min_film`` and
    ``min_film_ratio`` are NaN and ``rub`` False: no film was seen. The
    ``integrator_ok`` of every speed goes into the result with them, so a failed
    speed is never read as a valid one.
    """
    ecc = transient["eccentricity_ratio"]
    seen = ecc.max("time", skipna=True)  # NaN where a speed kept no sample
    # a failed speed's missing samples take the largest ratio it reached, so the
    # maximum over time is that of the samples before the failure
    filled = ecc.fillna(seen).fillna(0.0)
    rub = rub_detection(transient["clearance"], eccentricity=filled, fraction=fraction)
    blind = seen.isnull()
    if bool(blind.any()):
        for name, none in (("min_film", np.nan), ("min_film_ratio", np.nan), ("rub", False)):
            var = rub[name]
            mask = blind.broadcast_like(var).transpose(*var.dims).values
            rub[name] = var.copy(data=np.where(mask, none, var.values))
    if "integrator_ok" in transient:
        rub["integrator_ok"] = transient["integrator_ok"]
    return rub


def runup_spectra(
    transient: xr.Dataset,
    *,
    forward_modes: xr.DataArray | None = None,
    rub_fraction: float = 0.05,
    allowed_amplitude: float | None = None,
    allowed_station: StationRef | None = None,
) -> xr.Dataset:
    """The ``spectra`` Dataset of a stepped run-up.

    Returns
    -------
    xarray.Dataset
        ``amplitude`` (speed, frequency, node, direction), 0-pk, m, and the order
        lines ``order_frequency``; on (speed, node, direction) ``total_motion``,
        ``amp_1x``, ``amp_ssv``, ``freq_ssv``, ``whirl_ratio`` (and the other fields
        of :func:`~turborotor.signal.components`); ``orbit_radius`` on (speed,
        node); ``min_film``, ``min_film_ratio`` and ``rub`` on (speed, film), and
        ``integrator_ok`` on speed (a failed speed's spectra and components are NaN,
        its films as :func:`_films` says);
        ``forward_mode_frequency`` and ``forward_mode_ratio`` on (speed, mode) when
        given; the deflected shape at the SSV frequency, ``ssv_shape_amplitude``
        and ``ssv_shape_phase`` on (speed, node, direction) with
        ``ssv_shape_frequency`` on speed, referred to the allowed station (or the
        node of the largest SSV). ``attrs`` hold the allowed-amplitude check (over
        the speeds that integrated) and ``failed_speeds``.
    """
    window = transient[["displacement"]]
    out = waterfall(window)
    out = out.merge(total_motion(window), compat="override")
    comps = components(window)
    keep = ["amp_1x", "freq_1x", "amp_ssv", "freq_ssv", "whirl_ratio", "has_1x", "has_ssv",
            "n_ssv", "n_super", "ssv_amplitude", "ssv_frequency", "super_amplitude",
            "super_frequency", "super_order", "shaft_frequency"]  # fmt: skip
    out = out.merge(comps[keep], compat="override")
    out = out.merge(_films(transient, rub_fraction), compat="override")
    reference = _reference_node(out, allowed_station)
    out = out.merge(_ssv_shape(window, out, reference), compat="override")
    if forward_modes is not None:
        fm = forward_modes.assign_coords(speed=out["speed"])
        out["forward_mode_frequency"] = fm
        ratio = fm / out["shaft_frequency"]
        out["forward_mode_ratio"] = ratio.assign_attrs(
            units="1", long_name="forward natural frequency / shaft frequency"
        )
    failed = int(np.sum(out["integrator_ok"].values == 0)) if "integrator_ok" in out else 0
    out.attrs = {
        "analysis": "spectra",
        "title": "turborotor run-up spectra: waterfall, 1X, SSV, total motion, films",
        "window": out.attrs.get("window", "hann"),
        "sample_rate_hz": out.attrs.get("sample_rate_hz"),
        "bin_width_hz": out.attrs.get("bin_width_hz"),
        "estimator": comps.attrs.get("estimator", ""),
        "rub_fraction": rub_fraction,
        "thd_fingerprint": transient.attrs.get("thd_fingerprint", ""),
        "ssv_shape_reference": _label(out, reference),
        "failed_speeds": failed,
        **_allowed(out, allowed_amplitude, allowed_station),
    }
    return out
