"""The figures of each stage's result, drawn from its Dataset (and the model it ran on).

:func:`figure_makers` maps a finished stage to ``{file stem: function drawing the
Figure}`` (so that each figure can be drawn in a process of its own, see
:mod:`turborotor.cli.drawing`), :func:`figures` draws them all; :func:`save_figure`
and :func:`save_figures` write them in the formats and resolution of the command
line's figure options (:mod:`turborotor.cli.figure_options`: ``--format``,
``--dpi`` and, where a Campbell diagram is drawn, ``--max-frequency`` and
``--orders``), each with the model's name on it, and the critical-speed table of a
Campbell diagram as csv.
Nothing here computes physics: every figure reads a result Dataset.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from turborotor.cli.figure_options import FigureFormat, FigureOptions, current_options
from turborotor.pipeline import Stage, StageResult

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "figure_makers",
    "figure_paths",
    "figures",
    "save_figure",
    "save_figures",
    "save_tables",
]

#: a function that draws one figure
Maker = Callable[[], "Figure"]


def _stamp(fig: Figure, name: str) -> None:
    """The model's name above the figure (with the figure's own title beneath)."""
    titles = [fig.get_suptitle()] + [ax.get_title() for ax in fig.axes]
    if not name or any(name in t for t in titles):
        return
    own = fig.get_suptitle()
    fig.suptitle(f"{name}\n{own}" if own else name, fontsize=10)


#: zlib level 3 instead of 6 for png: a fifth less time to save the figures (their
#: line art compresses nearly as well: the files grow by about 7 %)
_SAVE_OPTIONS = {FigureFormat.PNG: {"pil_kwargs": {"compress_level": 3}}}


def figure_paths(name: str, out: Path, options: FigureOptions) -> list[Path]:
    """The files of the figure ``name`` in ``out``, one per format."""
    return [out / f"{name}.{fmt.value}" for fmt in options.formats]


def save_figure(
    name: str, make: Maker, result: StageResult, out: Path, options: FigureOptions
) -> list[Path]:
    """Draw one figure, stamp the model's name on it and write it in every format."""
    from matplotlib import rc_context

    # titles at the top of their axes, as matplotlib would put them (no tick labels
    # are drawn above an axes here), without measuring every tick label at each draw
    with rc_context({"axes.titley": 1.0}):
        figure = make()
    _stamp(figure, result.model.name)
    paths = figure_paths(name, out, options)
    for fmt, path in zip(options.formats, paths, strict=True):
        # svg text stays text (editable, searchable), not outlines
        with rc_context({"svg.fonttype": "none"}):
            figure.savefig(path, dpi=options.dpi, format=fmt.value, **_SAVE_OPTIONS.get(fmt, {}))
    return paths


def save_tables(result: StageResult, out: Path) -> list[Path]:
    """The tables beside a stage's figures: ``critical_speeds.csv`` of a Campbell diagram."""
    if result.stage is Stage.CAMPBELL and "critical_speed" in result.dataset:
        return [_critical_csv(result.dataset, out / "critical_speeds.csv")]
    return []


def save_figures(
    result: StageResult, out: Path, options: FigureOptions | None = None
) -> list[Path]:
    """Draw a stage's figures and write each in every format; the files written.

    The critical-speed table of a Campbell diagram goes beside them as
    ``critical_speeds.csv``.
    """
    options = options or current_options()
    written = []
    for name, make in figure_makers(result, options).items():
        written += save_figure(name, make, result, out, options)
    return written + save_tables(result, out)


def _critical_csv(ds, path: Path) -> Path:
    """The 1X critical speeds of a Campbell result as csv (mode numbered from 1)."""
    columns = ["speed_rpm,frequency_Hz,mode,whirl,shape,damping_ratio,"]
    columns.append("amplification_factor,separation_margin_percent,order")
    lines = ["".join(columns)]
    whirl = {1: "forward", -1: "backward", 0: "planar"}
    for k in range(ds.sizes.get("critical", 0)):
        c = ds.isel(critical=k)
        lines.append(
            f"{float(c['critical_speed_rpm']):.1f},{float(c['critical_frequency']):.2f},"
            f"{int(c['critical_mode'])},{whirl[int(c['critical_whirl'])]},"
            f"{c['critical_shape'].values},{float(c['critical_damping_ratio']):.5f},"
            f"{float(c['amplification_factor']):.3f},{float(c['separation_margin']):.2f},"
            f"{float(c['critical_order']):g}"
        )
    path.write_text("\n".join(lines) + "\n")
    return path


def _free_free(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.plots import draw_model, plot_free_free_modes

    return {
        "model": lambda: draw_model(result.model, station_names(result.model)),
        "modes": lambda: plot_free_free_modes(result.dataset),
    }


def _calibration(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    def draw():
        from turborotor.linear import free_free_modes
        from turborotor.plots import plot_free_free_modes

        settings = result.model.analysis.calibration
        tuned = free_free_modes(result.model.system.rotor, max(2, len(settings.targets)))
        return plot_free_free_modes(tuned)

    return {"calibrated_modes": draw}


def _campbell(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.plots import plot_campbell, plot_mode_shapes

    settings = result.model.analysis.campbell
    return {
        "campbell": lambda: plot_campbell(
            result.dataset, max_frequency=options.max_frequency, orders=options.orders
        ),
        "mode_shapes": lambda: plot_mode_shapes(
            result.dataset, settings.shape_speed, bearings=_bearing_stations(result)
        ),
    }


def _bearing_stations(result: StageResult) -> dict[str, float]:
    """Axial positions (m) of the rotor's journals, by bearing name: where to mark them."""
    system = result.model.system
    marks: dict[str, float] = {}
    for conn in system.connections:
        if conn.a.body == system.rotor.name:
            z = float(system.rotor.positions[conn.a.station])
            marks.setdefault(conn.bearing or conn.name, z)
    return marks


def station_names(model) -> dict[tuple[str, int], str]:
    """The model's station names, ``{(body, station): label}`` (``[rotor.stations]``,
    ``[ring.stations]``; ring names prefixed with the ring's name)."""
    out: dict[tuple[str, int], str] = {}
    system = model.system
    for body in (system.rotor, system.ring):
        if body is None:
            continue
        prefix = "" if body is system.rotor else f"{body.name} "
        for name, station in body.station_names:
            out.setdefault((body.name, station), f"{prefix}{name}")
    return out


def _unbalance(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.plots import plot_deflected_shapes, plot_unbalance_response

    settings = result.model.analysis.unbalance
    ds = result.dataset
    return {
        "unbalance": lambda: plot_unbalance_response(
            ds,
            settings.output_stations,
            allowed_amplitude=settings.allowed_amplitude,
            allowed_station=settings.allowed_station,
            station_names=station_names(result.model),
        ),
        "deflected_shapes": lambda: plot_deflected_shapes(
            ds, settings.deflected_shape_speeds, bearings=_bearing_stations(result)
        ),
    }


def _thd(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.plots import thd as p

    ds = result.dataset
    bearing = result.model.bearing
    taper = bearing.system.thrust.taper_fraction if bearing is not None else None
    drawn = {
        "ring_temperature": p.plot_ring_temperature_maps,
        "inner_film": lambda d: p.plot_film_maps(d, film="inner"),
        "outer_film": lambda d: p.plot_film_maps(d, film="outer"),
        "thrust_pressure": lambda d: p.plot_thrust_pressure(d, taper_fraction=taper),
        "temperatures": p.plot_temperatures_vs_speed,
        "exit_temperatures": p.plot_exit_temperatures,
        "flows": p.plot_flows,
        "drag_powers": p.plot_drag_powers,
        "heat_flows": p.plot_heat_flows,
        "energy_flow": p.plot_energy_flow_diagram,
        "thrust_c_min": p.plot_thrust_c_min,
    }
    return {f"thd_{name}": functools.partial(draw, ds) for name, draw in drawn.items()}


def _first_station(result: StageResult):
    """The station the run-up figures show: the first output station (the nose)."""
    ds = result.dataset
    return str(ds["body"].values[0]), int(ds["station"].values[0])


def _transient(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.model import StationRef
    from turborotor.plots.transient import plot_orbits

    ds = result.dataset
    if "speed" not in ds.dims:  # a continuous run-up: one history over the ramp
        from turborotor.plots.transient import plot_runup_history

        body, station = _first_station(result)
        return {"transient_history": lambda: plot_runup_history(ds, body=body, station=station)}
    rpm = ds["speed"].values
    chosen = sorted({rpm[0], rpm[rpm.size // 2], rpm[-1]})
    body, station = _first_station(result)
    stations = [StationRef(body=body, station=station)]
    for conn in result.model.system.connections:
        if conn.kind.value == "inner_film":
            stations += [conn.a] + ([conn.b] if conn.b is not None else [])
            break
    return {"transient_orbits": lambda: plot_orbits(ds, chosen, stations)}


def _spectra(result: StageResult, options: FigureOptions) -> dict[str, Maker]:
    from turborotor.plots import transient as p

    ds = result.dataset
    settings = result.model.analysis.transient
    body, station = _first_station(result)
    drawn = p.plot_waterfall
    if ds.attrs.get("mode") == "continuous":
        drawn = p.plot_spectrogram
    return {
        "transient_waterfall": lambda: drawn(ds, body=body, station=station),
        "transient_total_motion": lambda: p.plot_total_motion(
            ds, allowed_amplitude=settings.allowed_amplitude, station=settings.allowed_station
        ),
        "transient_components": lambda: p.plot_components(ds, body=body, station=station),
        "transient_ssv_ratio": lambda: p.plot_ssv_ratio(ds, body=body, station=station),
        "transient_ssv_shapes": lambda: p.plot_ssv_shapes(ds),
    }


_FIGURES: dict[Stage, Callable[[StageResult, FigureOptions], dict[str, Maker]]] = {
    Stage.FREE_FREE: _free_free,
    Stage.THD: _thd,
    Stage.CALIBRATION: _calibration,
    Stage.CAMPBELL: _campbell,
    Stage.UNBALANCE: _unbalance,
    Stage.TRANSIENT: _transient,
    Stage.SPECTRA: _spectra,
}


def figure_makers(result: StageResult, options: FigureOptions | None = None) -> dict[str, Maker]:
    """Functions drawing the figures of one finished stage, by file stem (none for
    ``balance``): nothing is drawn until one is called."""
    makers = _FIGURES.get(result.stage)
    return makers(result, options or FigureOptions()) if makers is not None else {}


def figures(result: StageResult, options: FigureOptions | None = None) -> dict[str, Figure]:
    """The figures of one finished stage, by file stem (none for ``balance``)."""
    return {name: make() for name, make in figure_makers(result, options).items()}
