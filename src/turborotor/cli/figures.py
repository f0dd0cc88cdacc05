"""The figures of each stage's result, drawn from its Dataset (and the model it ran on).

:func:`figures` maps a finished stage to ``{file stem: Figure}``; :func:`save_figures`
writes them in the formats and resolution of the command line's figure options
(:func:`figure_options`: ``--format``, ``--dpi`` and, where a Campbell diagram is
drawn, ``--max-frequency`` and ``--orders``), each with the model's name on it,
and the critical-speed table of a Campbell diagram as csv. Nothing here computes
physics: every figure reads a result Dataset.
"""

from __future__ import annotations

import enum
import functools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import click
from matplotlib.figure import Figure

from turborotor.pipeline import Stage, StageResult

__all__ = ["FigureFormat", "FigureOptions", "figure_options", "figures", "save_figures"]


class FigureFormat(enum.Enum):
    """File formats of the figures."""

    PNG = "png"
    PDF = "pdf"
    SVG = "svg"


@dataclass(frozen=True, slots=True, kw_only=True)
class FigureOptions:
    """How figures are drawn and saved: formats, resolution, Campbell axis and orders."""

    formats: tuple[FigureFormat, ...] = (FigureFormat.PNG,)
    dpi: int = 150
    max_frequency: float | None = None
    orders: tuple[float, ...] = (1.0,)

    def __post_init__(self) -> None:
        if not self.formats:
            raise ValueError("at least one figure format is needed")
        if not 20 <= self.dpi <= 1200:
            raise ValueError(f"dpi must be within 20..1200, got {self.dpi}")
        if self.max_frequency is not None and not self.max_frequency > 0:
            raise ValueError(f"max_frequency must be > 0 Hz, got {self.max_frequency}")
        if not self.orders or not all(o > 0 for o in self.orders):
            raise ValueError(f"orders must be positive, got {self.orders}")


_META_KEY = "turborotor.figure_options"


def _formats(ctx, param, value: str) -> tuple[FigureFormat, ...]:
    names = [v.strip().lower() for v in value.split(",") if v.strip()]
    known = ", ".join(f.value for f in FigureFormat)
    try:
        return tuple(dict.fromkeys(FigureFormat(n) for n in names)) or (FigureFormat.PNG,)
    except ValueError:
        raise click.BadParameter(
            f"{value!r}: use one or more of {known}, comma-separated"
        ) from None


def _orders(ctx, param, value: str) -> tuple[float, ...]:
    try:
        orders = tuple(float(v.replace("X", "").replace("x", "")) for v in value.split(","))
    except ValueError:
        raise click.BadParameter(
            f"{value!r}: give multiples of the shaft speed, e.g. 0.5,1,2"
        ) from None
    if not orders or not all(0 < o < 1e3 for o in orders):
        raise click.BadParameter(f"{value!r}: orders must be positive, e.g. 0.5,1,2")
    return orders


def figure_options(*, campbell: bool = False) -> Callable:
    """Click options of the figures for a command that draws (kept out of its signature).

    ``--format`` and ``--dpi`` always; ``--max-frequency`` and ``--orders`` with
    ``campbell``. The values are kept in the click context, where
    :func:`save_figures` finds them.
    """

    def decorate(command: Callable) -> Callable:
        @functools.wraps(command)
        def wrapper(*args, fig_format, dpi, max_frequency=None, orders=(1.0,), **kwargs):
            options = FigureOptions(
                formats=fig_format, dpi=dpi, max_frequency=max_frequency, orders=orders
            )
            click.get_current_context().meta[_META_KEY] = options
            return command(*args, **kwargs)

        wrapped = wrapper
        if campbell:
            wrapped = click.option(
                "--orders",
                "orders",
                default="1",
                show_default=True,
                callback=_orders,
                help="Order lines of the Campbell diagram (multiples of the shaft speed), "
                "e.g. 0.5,1,2; their crossings are marked.",
            )(wrapped)
            wrapped = click.option(
                "--max-frequency",
                "max_frequency",
                type=click.FloatRange(min=0.0, min_open=True),
                default=None,
                help="Top of the Campbell frequency axis, Hz (default: 1.3 x the highest "
                "order line at the top speed).",
            )(wrapped)
        wrapped = click.option(
            "--dpi",
            "dpi",
            type=click.IntRange(20, 1200),
            default=FigureOptions.dpi,
            show_default=True,
            help="Resolution of raster figures (png), dots per inch.",
        )(wrapped)
        return click.option(
            "--format",
            "fig_format",
            default="png",
            show_default=True,
            callback=_formats,
            help="Figure file formats, comma-separated: png, pdf, svg.",
        )(wrapped)

    return decorate


def current_options() -> FigureOptions:
    """The figure options of the running command (defaults outside a command)."""
    ctx = click.get_current_context(silent=True)
    if ctx is None:
        return FigureOptions()
    return ctx.find_root().meta.get(_META_KEY, FigureOptions())


def _stamp(fig: Figure, name: str) -> None:
    """The model's name above the figure (with the figure's own title beneath)."""
    if not name:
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
            f"{int(c['critical_mode']) + 1},{whirl[int(c['critical_whirl'])]},"
            f"{c['critical_shape'].values},{float(c['critical_damping_ratio']):.5f},"
            f"{float(c['amplification_factor']):.3f},{float(c['separation_margin']):.2f},"
            f"{float(c['critical_order']):g}"
        )
    path.write_text("\n".join(lines) + "\n")
    return path


def _free_free(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import draw_model, plot_free_free_modes

    return {"model": draw_model(result.model), "modes": plot_free_free_modes(result.dataset)}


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
        ),
        "deflected_shapes": plot_deflected_shapes(ds, settings.deflected_shape_speeds),
    }


def _thd(result: StageResult, options: FigureOptions) -> dict[str, Figure]:
    from turborotor.plots import thd as p

    ds = result.dataset
    drawn = {
        "ring_temperature": p.plot_ring_temperature_maps,
        "inner_film": lambda d: p.plot_film_maps(d, film="inner"),
        "outer_film": lambda d: p.plot_film_maps(d, film="outer"),
        "thrust_pressure": p.plot_thrust_pressure,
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
    return {
        "transient_waterfall": p.plot_waterfall(ds, body=body, station=station),
        "transient_total_motion": p.plot_total_motion(
            ds, allowed_amplitude=settings.allowed_amplitude, station=settings.allowed_station
        ),
        "transient_components": p.plot_components(ds, body=body, station=station),
        "transient_ssv_ratio": p.plot_ssv_ratio(ds, body=body, station=station),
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
