"""The ``[analysis.transient]`` section: the nonlinear run-up (spec page 04)."""

from __future__ import annotations

import dataclasses

import numpy as np

from turborotor.io._limits import MAX_WORKERS
from turborotor.io._reader import Table
from turborotor.io._stations import BodyIndex, station_ref
from turborotor.model import (
    FilmForces,
    StationRef,
    TransientMethod,
    TransientMode,
    TransientRamp,
    TransientSettings,
    TransientStart,
    UnbalanceSettings,
)
from turborotor.units import rad_s_to_hz, rpm_to_rad_s

__all__ = ["read_transient"]

#: 30 to 240 krpm by 15 krpm, the source's stepped run-up
DEFAULT_SPEEDS_RPM = np.arange(30_000.0, 240_001.0, 15_000.0)

#: what a key left out of the section takes: the settings' own defaults
_DEFAULT = {f.name: f.default for f in dataclasses.fields(TransientSettings)}


def _choice(tab: Table, key: str, kind, default):
    if not tab.has(key):
        tab.raw(key, None)
        return default
    value = tab.string(key)
    names = [k.value for k in kind]
    if value not in names:
        tab.fail(key, f"must be one of {', '.join(repr(n) for n in names)}, got {value!r}")
    return kind(value)


def _stations(tab: Table, key: str, bodies: dict[str, BodyIndex]) -> tuple[StationRef, ...]:
    return tuple(
        station_ref(tab, (key, i), v, bodies, ground=False)
        for i, v in enumerate(tab.array(key, []))
    )


def read_transient(
    tab: Table,
    speeds: np.ndarray | None,
    bodies: dict[str, BodyIndex],
    unbalance: UnbalanceSettings | None,
) -> TransientSettings:
    """The transient settings; ``speeds`` as read from the table (None: the default).

    The allowed amplitude is the unbalance section's unless given.
    """
    mode = _choice(tab, "mode", TransientMode, TransientMode.STEPPED)
    ramp = None
    if mode is TransientMode.CONTINUOUS:
        if speeds is not None:
            tab.fail("speeds", "a continuous run-up takes start_speed and end_speed, not speeds")
        ramp = _ramp(tab)
        speeds = np.array([ramp.start_speed, ramp.end_speed])
    if speeds is None:
        # the source's steps, not analysis.speeds: the sweeps' fine speed grids would
        # cost a transient each
        speeds = rpm_to_rad_s(DEFAULT_SPEEDS_RPM)
    if speeds[0] <= 0:
        tab.fail("speeds", "transient speeds must be positive (a run-up needs rotation)")
    outputs = _stations(tab, "output_stations", bodies)
    if not outputs and unbalance is not None:
        outputs = unbalance.output_stations
    allowed = tab.quantity("allowed_amplitude", "length", None, sign="positive")
    station = tab.raw("allowed_station", None)
    if station is not None:
        station = station_ref(tab, "allowed_station", station, bodies, ground=False)
    if allowed is None and unbalance is not None:
        allowed = unbalance.allowed_amplitude
        station = station or unbalance.allowed_station
    if allowed is not None and station is None and outputs:
        station = outputs[0]
    values = {
        "speeds": speeds,
        "duration": (
            ramp.duration
            if ramp
            else tab.quantity("duration", "time", _DEFAULT["duration"], sign="positive")
        ),
        "sample_rate": tab.quantity(
            "sample_rate", "frequency", _DEFAULT["sample_rate"], sign="positive"
        ),
        "window": tab.quantity("window", "time", _DEFAULT["window"], sign="positive"),
        "method": _choice(tab, "method", TransientMethod, _DEFAULT["method"]),
        "rtol": tab.number("rtol", _DEFAULT["rtol"], positive=True),
        "atol": tab.quantity("atol", "length", _DEFAULT["atol"], sign="positive"),
        "forces": _choice(tab, "forces", FilmForces, _DEFAULT["forces"]),
        "start": _choice(tab, "start", TransientStart, _DEFAULT["start"]),
        "output_stations": outputs,
        "reduction_modes": tab.integer("reduction_modes", None, minimum=0, maximum=1000),
        "reduction_rotations": tab.boolean("reduction_rotations", _DEFAULT["reduction_rotations"]),
        "gravity": tab.quantity("gravity", "acceleration", _DEFAULT["gravity"], sign="nonnegative"),
        "rub_fraction": tab.number("rub_fraction", _DEFAULT["rub_fraction"], positive=True),
        "allowed_amplitude": allowed,
        "allowed_station": station,
        "workers": tab.integer("workers", _DEFAULT["workers"], minimum=0, maximum=MAX_WORKERS),
        "ramp": ramp,
    }
    settings = _settings(tab, values)
    tab.finish()
    return settings


def _ramp(tab: Table) -> TransientRamp:
    """The ramp of a continuous run-up: start and end speeds, acceleration or duration."""
    start = tab.quantity("start_speed", "speed", sign="positive")
    end = tab.quantity("end_speed", "speed", sign="positive")
    if end <= start:
        tab.fail("end_speed", "must exceed start_speed (a run-up accelerates)")
    given = [k for k in ("acceleration", "duration") if tab.has(k)]
    if len(given) != 1:
        tab.fail(
            None,
            "a continuous run-up needs exactly one of acceleration (e.g. '12000 rpm/s') "
            f"and duration (the ramp's time), got {' and '.join(given) or 'neither'}",
        )
    if given[0] == "acceleration":
        alpha = tab.quantity("acceleration", "angular_acceleration", sign="positive")
    else:
        alpha = (end - start) / tab.quantity("duration", "time", sign="positive")
    overlap = tab.number("overlap", 0.5)
    chunk = tab.quantity("chunk", "time", 0.1, sign="positive")
    return tab.sub_error(
        "overlap",
        lambda: TransientRamp(
            start_speed=start, end_speed=end, acceleration=alpha, overlap=overlap, chunk=chunk
        ),
    )


def _settings(tab: Table, values: dict) -> TransientSettings:
    """The settings, each refusal located at the field it concerns."""
    checks = [
        ("sample_rate", values["sample_rate"] <= _min_rate(values["speeds"])),
        ("window", values["window"] > values["duration"]),
        ("rtol", not values["rtol"] < 1),
        ("rub_fraction", not values["rub_fraction"] < 1),
    ]
    for key, bad in checks:
        if bad:
            tab.sub_error(key, lambda: TransientSettings(**values))
    return tab.sub_error(None, lambda: TransientSettings(**values))


def _min_rate(speeds: np.ndarray) -> float:
    from turborotor.model.analysis import MIN_SAMPLES_PER_REVOLUTION

    return MIN_SAMPLES_PER_REVOLUTION * float(rad_s_to_hz(speeds[-1]))
