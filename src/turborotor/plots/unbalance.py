"""Imbalance response: amplitude and phase versus speed, deflected shapes."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from turborotor.model import StationRef
from turborotor.plots._common import (
    label_ends,
    new_figure,
    orbit_semi_major,
    speed_krpm,
)
from turborotor.units import rad_s_to_rpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = ["node_of", "plot_deflected_shapes", "plot_unbalance_response", "station_label"]

_UM = 1e6
_MM = 1e3


def node_of(ds: xr.Dataset, ref: StationRef) -> int:
    """The index along ``node`` of station ``ref`` in a result with node coordinates."""
    body = np.asarray(ds["body"].values)
    station = np.asarray(ds["station"].values)
    hits = np.flatnonzero((body == ref.body) & (station == ref.station))
    if hits.size == 0:
        raise ValueError(f"station {ref.station} of body {ref.body!r} is not in the result")
    return int(hits[0])


def station_label(ref: StationRef, names: Mapping[tuple[str, int], str] | None = None) -> str:
    """The model's name of a station (``compressor_nose``), else ``rotor station 3``."""
    name = (names or {}).get((ref.body, ref.station))
    return name if name else f"{ref.body} station {ref.station}"


def plot_unbalance_response(
    ds: xr.Dataset,
    stations: Sequence[StationRef] = (),
    *,
    allowed_amplitude: float | None = None,
    allowed_station: StationRef | None = None,
    station_names: Mapping[tuple[str, int], str] | None = None,
) -> Figure:
    """Bode plot: 0-peak amplitude and phase of x (solid) and y (dashed) versus speed.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.unbalance_response`: ``response`` (speed,
        node, direction) complex, m; node coordinates ``body``, ``station``.
    stations : sequence of StationRef
        Stations to show; by default the first and last rotor stations.
    allowed_amplitude : float, optional
        Allowed 0-peak amplitude, m, drawn as a horizontal line (in µm, as the axis).
    allowed_station : StationRef, optional
        Where the allowed amplitude applies (named in the legend).
    station_names : mapping of (body, station) to str, optional
        The model's station names, used in the legend.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if not stations:
        rotor = str(ds["body"].values[0])
        on_rotor = np.asarray(ds["station"].values)[np.asarray(ds["body"].values) == rotor]
        stations = [StationRef(body=rotor, station=int(s)) for s in (on_rotor[0], on_rotor[-1])]
    krpm = speed_krpm(ds)
    fig = new_figure(7.5, 7.5)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[2.0, 1.2])
    for k, ref in enumerate(stations):
        response = ds["response"].isel(node=node_of(ds, ref))
        label = station_label(ref, station_names)
        for direction, style in (("x", "-"), ("y", "--")):
            z = np.asarray(response.sel(direction=direction).values)
            top.plot(krpm, np.abs(z) * _UM, color=f"C{k}", ls=style, label=f"{label}, {direction}")
            phase = np.degrees(np.unwrap(np.angle(z)))
            # continuous over speed, starting within (-180, 180] deg
            bottom.plot(krpm, phase - 360.0 * np.round(phase[0] / 360.0), color=f"C{k}", ls=style)
    if allowed_amplitude is not None:
        where = (
            f" at {station_label(allowed_station, station_names)}"
            if allowed_station is not None
            else ""
        )
        top.axhline(
            allowed_amplitude * _UM,
            color="tab:red",
            lw=1.2,
            ls=":",
            label=f"allowed{where}: {allowed_amplitude * _UM:,.4g} µm 0-pk",
        )
    top.set_yscale("log")
    top.set_ylabel("amplitude 0-pk, µm")
    top.grid(alpha=0.25, which="both")
    fig.legend(*top.get_legend_handles_labels(), fontsize=7, ncols=3, loc="outside lower center")
    top.set_title("Imbalance response, x horizontal (solid), y vertical (dashed)", fontsize=10)
    bottom.set_ylabel("phase of the amplitude, deg", fontsize=9)
    bottom.set_xlabel("shaft speed, krpm")
    bottom.grid(alpha=0.25)
    return fig


def plot_deflected_shapes(
    ds: xr.Dataset,
    speeds_rad_s: Sequence[float] = (),
    *,
    bearings: Mapping[str, float] | None = None,
) -> Figure:
    """Deflected shapes (largest 0-peak orbit radius at each station) at chosen speeds.

    One colour per speed; the rotor solid, the ring dashed; the bearings marked.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.unbalance_response`, with coordinates
        ``speed_rad_s``, ``body``, ``z``.
    speeds_rad_s : sequence of float
        Speeds to show (nearest computed); three spread over the range by default.
    bearings : mapping of str to float, optional
        Bearing names and axial positions (m), marked as dotted lines.

    Returns
    -------
    matplotlib.figure.Figure
    """
    all_speeds = np.asarray(ds["speed_rad_s"].values)
    if len(speeds_rad_s) == 0:
        picks = np.unique(np.linspace(0, all_speeds.size - 1, min(3, all_speeds.size)).round())
    else:
        picks = [int(np.argmin(np.abs(all_speeds - s))) for s in speeds_rad_s]
    bodies = list(dict.fromkeys(np.asarray(ds["body"].values).tolist()))
    z = np.asarray(ds["z"].values) * _MM
    fig = new_figure(7.5, 4.5)
    ax = fig.add_subplot()
    styles = ["-", "--", "-.", ":"]
    for k, s in enumerate(int(p) for p in picks):
        response = ds["response"].isel(speed=s)
        radius = orbit_semi_major(
            np.asarray(response.sel(direction="x").values),
            np.asarray(response.sel(direction="y").values),
        )
        krpm = rad_s_to_rpm(all_speeds[s]) / 1e3
        for b, body in enumerate(bodies):
            on_body = np.asarray(ds["body"].values) == body
            ax.plot(
                z[on_body],
                radius[on_body] * _UM,
                color=f"C{k}",
                ls=styles[b % len(styles)],
                lw=1.6 if b == 0 else 1.0,
                marker="o",
                ms=2,
                label=f"{body}, {krpm:,.0f} krpm",
            )
    for name, zb in (bearings or {}).items():
        ax.axvline(zb * _MM, color="0.45", ls=":", lw=1.0, zorder=0)
        ax.text(zb * _MM, 0.99, name, transform=ax.get_xaxis_transform(), ha="center",
                va="top", fontsize=7, color="0.3", bbox={"fc": "white", "ec": "none"})  # fmt: skip
    ax.set_xlabel("axial position z, mm")
    ax.set_ylabel("orbit radius 0-pk, µm")
    ax.set_ylim(bottom=0.0)
    ax.set_title("Deflected shapes under imbalance (rotor solid, ring dashed)", fontsize=10)
    fig.legend(*ax.get_legend_handles_labels(), fontsize=7, ncols=3, loc="outside lower center")
    label_ends(ax)
    return fig
