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


_FIGURES: dict[Stage, Callable[[StageResult], dict[str, Figure]]] = {
    Stage.FREE_FREE: _free_free,
    Stage.THD: _thd,
    Stage.CALIBRATION: _calibration,
    Stage.CAMPBELL: _campbell,
    Stage.UNBALANCE: _unbalance,
}


def figures(result: StageResult) -> dict[str, Figure]:
    """The figures of one finished stage, by file stem (none for ``balance``)."""
    draw = _FIGURES.get(result.stage)
    return draw(result) if draw is not None else {}
