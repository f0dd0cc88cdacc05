"""The figures of each stage's result, drawn from its Dataset (and the model it ran on).

:func:`figures` maps a finished stage to ``{file stem: Figure}``; :func:`save_figures`
writes them in the formats and resolution of the command line's figure options
(:mod:`turborotor.cli.figure_options`: ``--format``, ``--dpi`` and, where a
Campbell diagram is drawn, ``--max-frequency`` and ``--orders``), each with the
model's name on it, and the critical-speed table of a Campbell diagram as csv.
Nothing here computes physics: every figure reads a result Dataset.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from matplotlib import rc_context
from matplotlib.figure import Figure

from turborotor.cli.figure_options import FigureOptions, current_options
from turborotor.pipeline import Stage, StageResult

__all__ = ["figures", "save_figures"]


def _stamp(fig: Figure, name: str) -> None:
    """The model's name above the figure (with the figure's own title beneath)."""
    titles = [fig.get_suptitle()] + [ax.get_title() for ax in fig.axes]
    if not name or any(name in t for t in titles):
        return
    own = fig.get_suptitle()
    fig.suptitle(f"{name}\n{own}" if own else name, fontsize=10)


def save_figures(
    result: StageResult, out: Path, options: FigureOptions | None = None
) -> list[Path]:
    """Draw a stage's figures and write each in every format; the files written.

    The critical-speed table of a Campbell diagram goes beside them as
    ``critical_speeds.csv``.
    """
    options = options or current_options()
    written = []
    for name, figure in figures(result, options).items():
        _stamp(figure, result.model.name)
        for fmt in options.formats:
            path = out / f"{name}.{fmt.value}"
            # svg text stays text (editable, searchable), not outlines
            with rc_context({"svg.fonttype": "none"}):
                figure.savefig(path, dpi=options.dpi, format=fmt.value)
            written.append(path)
    if result.stage is Stage.CAMPBELL and "critical_speed" in result.dataset:
        written.append(_critical_csv(result.dataset, out / "critical_speeds.csv"))
    return written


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


def _free_free(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import draw_model, plot_free_free_modes

    return {
        "model": draw_model(result.model, station_names(result.model)),
        "modes": plot_free_free_modes(result.dataset),
    }


def _calibration(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.linear import free_free_modes
    from turborotor.plots import plot_free_free_modes

    settings = result.model.analysis.calibration
    tuned = free_free_modes(result.model.system.rotor, max(2, len(settings.targets)))
    return {"calibrated_modes": plot_free_free_modes(tuned)}


def _campbell(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import plot_campbell, plot_mode_shapes

    settings = result.model.analysis.campbell
    campbell = plot_campbell(
        result.dataset, max_frequency=options.max_frequency, orders=options.orders
    )
    return {
        "campbell": campbell,
        "mode_shapes": plot_mode_shapes(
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


def _unbalance(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import plot_deflected_shapes, plot_unbalance_response

    settings = result.model.analysis.unbalance
    ds = result.dataset
    return {
        "unbalance": plot_unbalance_response(
            ds,
            settings.output_stations,
            allowed_amplitude=settings.allowed_amplitude,
            allowed_station=settings.allowed_station,
            station_names=station_names(result.model),
        ),
        "deflected_shapes": plot_deflected_shapes(
            ds, settings.deflected_shape_speeds, bearings=_bearing_stations(result)
        ),
    }


def _thd(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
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
    return {f"thd_{name}": draw(ds) for name, draw in drawn.items()}


def _first_station(result: StageResult):
    """The station the run-up figures show: the first output station (the nose)."""
    ds = result.dataset
    return str(ds["body"].values[0]), int(ds["station"].values[0])


def _transient(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.model import StationRef
    from turborotor.plots.transient import plot_orbits

    ds = result.dataset
    if "speed" not in ds.dims:  # a continuous run-up: one history over the ramp
        from turborotor.plots.transient import plot_runup_history

        body, station = _first_station(result)
        return {"transient_history": plot_runup_history(ds, body=body, station=station)}
    rpm = ds["speed"].values
    chosen = sorted({rpm[0], rpm[rpm.size // 2], rpm[-1]})
    body, station = _first_station(result)
    stations = [StationRef(body=body, station=station)]
    for conn in result.model.system.connections:
        if conn.kind.value == "inner_film":
            stations += [conn.a] + ([conn.b] if conn.b is not None else [])
            break
    return {"transient_orbits": plot_orbits(ds, chosen, stations)}


def _spectra(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import transient as p

    ds = result.dataset
    settings = result.model.analysis.transient
    body, station = _first_station(result)
    drawn = p.plot_waterfall
    if ds.attrs.get("mode") == "continuous":
        drawn = p.plot_spectrogram
    return {
        "transient_waterfall": drawn(ds, body=body, station=station),
        "transient_total_motion": p.plot_total_motion(
            ds, allowed_amplitude=settings.allowed_amplitude, station=settings.allowed_station
        ),
        "transient_components": p.plot_components(ds, body=body, station=station),
        "transient_ssv_ratio": p.plot_ssv_ratio(ds, body=body, station=station),
        "transient_ssv_shapes": p.plot_ssv_shapes(ds),
    }


_FIGURES: dict[Stage, Callable[[StageResult, FigureOptions], dict[str, Figure]]] = {
    Stage.FREE_FREE: _free_free,
    Stage.THD: _thd,
    Stage.CALIBRATION: _calibration,
    Stage.CAMPBELL: _campbell,
    Stage.UNBALANCE: _unbalance,
    Stage.TRANSIENT: _transient,
    Stage.SPECTRA: _spectra,
}


def figures(result: StageResult, options: FigureOptions | None = None) -> dict[str, Figure]:
    """The figures of one finished stage, by file stem (none for ``balance``)."""
    draw = _FIGURES.get(result.stage)
    return draw(result, options or FigureOptions()) if draw is not None else {}
