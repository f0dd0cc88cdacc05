"""The figures of each stage's result, drawn from its Dataset (and the model it ran on).

:func:`figures` maps a finished stage to ``{file stem: Figure}``; the command line
saves them. Nothing here computes: every figure reads a result Dataset.
"""

from __future__ import annotations

from collections.abc import Callable

from matplotlib.figure import Figure

from turborotor.pipeline import Stage, StageResult

__all__ = ["figures"]


def _free_free(result: StageResult) -> dict[str, Figure]:
    from turborotor.plots import draw_model, plot_free_free_modes

    return {"model": draw_model(result.model), "modes": plot_free_free_modes(result.dataset)}


def _calibration(result: StageResult) -> dict[str, Figure]:
    from turborotor.linear import free_free_modes
    from turborotor.plots import plot_free_free_modes

    settings = result.model.analysis.calibration
    tuned = free_free_modes(result.model.system.rotor, max(2, len(settings.targets)))
    return {"calibrated_modes": plot_free_free_modes(tuned)}


def _campbell(result: StageResult) -> dict[str, Figure]:
    from turborotor.plots import plot_campbell, plot_mode_shapes

    settings = result.model.analysis.campbell
    return {
        "campbell": plot_campbell(result.dataset),
        "mode_shapes": plot_mode_shapes(result.dataset, settings.shape_speed),
    }


def _unbalance(result: StageResult) -> dict[str, Figure]:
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


def _thd(result: StageResult) -> dict[str, Figure]:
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


def _transient(result: StageResult) -> dict[str, Figure]:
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


def _spectra(result: StageResult) -> dict[str, Figure]:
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


_FIGURES: dict[Stage, Callable[[StageResult], dict[str, Figure]]] = {
    Stage.FREE_FREE: _free_free,
    Stage.THD: _thd,
    Stage.CALIBRATION: _calibration,
    Stage.CAMPBELL: _campbell,
    Stage.UNBALANCE: _unbalance,
    Stage.TRANSIENT: _transient,
    Stage.SPECTRA: _spectra,
}


def figures(result: StageResult) -> dict[str, Figure]:
    """The figures of one finished stage, by file stem (none for ``balance``)."""
    draw = _FIGURES.get(result.stage)
    return draw(result) if draw is not None else {}
