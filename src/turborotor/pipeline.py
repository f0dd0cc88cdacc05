"""The chain of analyses of one model: bearing THD -> film coefficients -> rotor analyses.

:func:`stages` runs the analyses a model asks for (or those named) in their order
and yields each result as it is finished; :func:`run` collects them. Each stage is
a pure function of the model it is given and returns an ``xarray.Dataset``; the
stages that change the model for the ones after them say so:

===============  ===================================================  ======================
stage            result                                               model for later stages
===============  ===================================================  ======================
``free_free``    free-free modes of the rotor (or the body named)     unchanged
``thd``          bearing THD over the ``[bearing]`` speeds            computed film K and C
``calibration``  rotor tuned to measured free-free frequencies        tuned rotor
``campbell``     tracked damped modes versus speed, 1X criticals      unchanged
``unbalance``    synchronous imbalance response, allowed amplitude    unchanged
``balance``      ISO 1940 permissible imbalance                       unchanged
``transient``    nonlinear stepped run-up on the THD's films          unchanged
``spectra``      waterfall, 1X, SSV, total motion, films of it        unchanged
===============  ===================================================  ======================

Every result that depends on film coefficients records where they came from
(``attrs["coefficient_source"]``: ``"thd"`` with the THD inputs' fingerprint in
``attrs["thd_fingerprint"]``, or ``"model_file"`` for the file's tables), so a
Campbell diagram can never be mistaken for one on computed films. Nothing here
writes files or draws: the command line saves and plots what this yields.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
import xarray as xr

from turborotor.io import ModelFileError
from turborotor.model import Turbocharger, replace_film_coefficients
from turborotor.units import rad_s_to_rpm

if TYPE_CHECKING:
    from turborotor.store import Store

__all__ = [
    "Progress",
    "Stage",
    "StageResult",
    "check_thd_result",
    "coefficient_provenance",
    "run",
    "stages",
    "with_thd_coefficients",
]


class Stage(enum.Enum):
    """The analyses of the chain, in the order they run."""

    FREE_FREE = "free_free"
    THD = "thd"
    CALIBRATION = "calibration"
    CAMPBELL = "campbell"
    UNBALANCE = "unbalance"
    BALANCE = "balance"
    TRANSIENT = "transient"
    SPECTRA = "spectra"


ORDER = tuple(Stage)

#: the stages whose results depend on the film coefficients
_USES_FILMS = (Stage.CAMPBELL, Stage.UNBALANCE, Stage.TRANSIENT, Stage.SPECTRA)


class Progress(Protocol):
    """Told where a long stage stands: ``progress(stage, done, total, note)``.

    Called with ``done = 0`` when a stage starts (before its first step, so that a
    bar can show at once) and after each step, up to ``done = total``.
    """

    def __call__(self, stage: Stage, done: int, total: int, note: str = "") -> None: ...


@dataclass(frozen=True, slots=True)
class StageResult:
    """One finished stage: its result and the model the stages after it use."""

    stage: Stage
    dataset: xr.Dataset
    model: Turbocharger


def _silent(stage: Stage, done: int, total: int, note: str = "") -> None:
    return None


def _source_path(model: Turbocharger) -> str:
    return model.source.path if model.source is not None else model.name


def _not_asked(model: Turbocharger, section: str, what: str) -> ModelFileError:
    return ModelFileError(_source_path(model), section, f"the model asks for no {what}: add it")


def requested(model: Turbocharger) -> tuple[Stage, ...]:
    """The stages a model asks for: free-free modes always, THD where it has a
    ``[bearing]`` section, and each analysis with its ``[analysis]`` section."""
    names = {"free_free", *model.analysis.requested}
    if model.bearing is not None:
        names.add("thd")
    if "transient" in names:
        names.add("spectra")
    return tuple(s for s in ORDER if s.value in names)


def coefficient_provenance(thd: xr.Dataset | None) -> dict[str, str]:
    """The attributes that say where a model's film coefficients came from."""
    if thd is None:
        return {"coefficient_source": "model_file"}
    return {
        "coefficient_source": "thd",
        "thd_fingerprint": str(thd.attrs.get("inputs_hash", "")),
        "thd_status": str(thd.attrs.get("status", "")),
    }


def with_thd_coefficients(
    model: Turbocharger, thd: xr.Dataset, *, allow_unconverged: bool = False
) -> Turbocharger:
    """``model`` with the inner and outer film coefficients of a THD result.

    Raises
    ------
    ModelFileError
        If the result does not fit the model's films, or a speed did not converge
        (unless ``allow_unconverged``).
    """
    from turborotor.bearing.thd import coefficient_tables

    try:
        tables = coefficient_tables(thd, allow_unconverged=allow_unconverged)
        system = replace_film_coefficients(model.system, tables)
    except ValueError as exc:
        raise ModelFileError(_source_path(model), "films", str(exc)) from None
    return dataclasses.replace(model, system=system)


def check_thd_result(model: Turbocharger, thd: xr.Dataset) -> None:
    """Refuse a THD result that was not computed from this model's bearing inputs.

    The result's ``inputs_hash`` is the fingerprint of the bearing system, oil,
    operating conditions and settings it was solved for; a model with a
    ``[bearing]`` section must give the same. (A model without one cannot be
    checked; its film names are still matched by :func:`with_thd_coefficients`.)
    """
    from turborotor.bearing.thd import THDSettings
    from turborotor.bearing.thd.results import inputs_fingerprint

    b = model.bearing
    if b is None:
        return
    expected = inputs_fingerprint(b.system, b.lubricant, b.conditions, b.settings or THDSettings())
    found = thd.attrs.get("inputs_hash")
    if found != expected:
        raise ModelFileError(
            _source_path(model),
            "bearing",
            f"the THD result was computed from other bearing inputs (fingerprint {found!r}; "
            f"this model's is {expected!r}): run `turborotor thd` on this model",
        )


#: DOFs times speeds of one chunk of a linear analysis: about 0.2 s of a Campbell
#: diagram (measured 0.08-0.1 ms per DOF and speed: Case D, 96 DOFs, 8 ms a speed;
#: Case B, 328 DOFs, 34 ms a speed)
_CHUNK_DOF_SPEEDS = 2000


def _chunked(
    analysis: Callable[[np.ndarray], xr.Dataset],
    speeds: np.ndarray,
    stage: Stage,
    progress: Progress,
    *,
    n_dof: int,
    chunks: int = 20,
) -> xr.Dataset:
    """``analysis(speeds)`` in chunks along ``speed``, so that progress can be shown.

    At most ``chunks`` chunks, each of at least :data:`_CHUNK_DOF_SPEEDS` / ``n_dof``
    speeds: a small model's analysis is not split into calls that cost more to set
    up and join than to compute. The analyses are independent speed by speed, so
    the chunks concatenate into the Dataset one call would give;
    ``unstable_modes`` is summed over chunks and a ``status`` other than ``"ok"``
    is kept.
    """
    total = speeds.size
    size = max(-(-total // min(chunks, total)), _CHUNK_DOF_SPEEDS // max(n_dof, 1))
    progress(stage, 0, total)
    results = []
    for done in range(0, total, size):
        part = speeds[done : done + size]
        results.append(analysis(part))
        progress(stage, done + part.size, total, f"{rad_s_to_rpm(float(part[-1])) / 1e3:.0f} krpm")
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


def free_free(model: Turbocharger) -> xr.Dataset:
    """Free-free modes of the rotor, or of the body ``[analysis.free_free]`` names."""
    from turborotor.linear import free_free_modes
    from turborotor.model import FreeFreeSettings

    settings = model.analysis.free_free or FreeFreeSettings(body=model.system.rotor.name)
    body = model.system.bodies[settings.body]
    ds = free_free_modes(body, settings.n_modes)
    ds.attrs.update(body=body.name, body_mass=body.mass, n_elements=len(body.elements))
    return ds


def thd(
    model: Turbocharger,
    *,
    store: Store | None = None,
    progress: Progress = _silent,
) -> xr.Dataset:
    """Bearing THD over the ``[bearing]`` speeds, each speed kept in ``store``."""
    from turborotor.bearing.thd import THDSettings, thd_sweep

    bearing = model.bearing
    if bearing is None:
        raise ModelFileError(
            _source_path(model), "bearing", "the model has no [bearing] section: add it"
        )
    total = int(bearing.speeds.size)
    progress(Stage.THD, 0, total, f"{rad_s_to_rpm(float(bearing.speeds[0])) / 1e3:.0f} krpm")

    def step(done: int, n: int, speed: float) -> None:
        progress(Stage.THD, done, n, f"{rad_s_to_rpm(speed) / 1e3:.0f} krpm")

    return thd_sweep(
        bearing.system,
        bearing.lubricant,
        bearing.conditions,
        bearing.speeds,
        settings=bearing.settings or THDSettings(),
        store=store,
        progress=step,
    )


def calibration(model: Turbocharger) -> tuple[xr.Dataset, Turbocharger]:
    """Tune the rotor to the measured free-free frequencies; the tuned model."""
    from turborotor.calibration import calibrate

    settings = model.analysis.calibration
    if settings is None:
        raise _not_asked(model, "analysis.calibration", "calibration ([analysis.calibration])")
    result = calibrate(model.system.rotor, settings.targets, settings.parameters)
    ds = result.dataset
    ds.attrs.update(body=model.system.rotor.name, converged=int(result.converged))
    ds.attrs["message"] = result.message
    system = dataclasses.replace(model.system, rotor=result.body)
    return ds, dataclasses.replace(model, system=system)


def campbell(model: Turbocharger, *, progress: Progress = _silent) -> xr.Dataset:
    """Damped natural frequencies, damping and whirl versus speed, each mode tracked
    along speed (:func:`~turborotor.linear.track_modes`), with its 1X critical speeds."""
    from turborotor.linear import damped_modes, track_modes
    from turborotor.rotor import assemble

    settings = model.analysis.campbell
    if settings is None:
        raise _not_asked(model, "analysis.campbell", "Campbell diagram ([analysis.campbell])")
    assembled = assemble(model.system)
    ds = _chunked(
        lambda s: damped_modes(assembled, s, settings.n_modes),
        settings.speeds,
        Stage.CAMPBELL,
        progress,
        n_dof=assembled.n_dof,
    )
    return _with_critical_speeds(track_modes(ds))


def _with_critical_speeds(ds: xr.Dataset) -> xr.Dataset:
    """The 1X critical speeds (dimension ``critical``) added to a tracked Campbell diagram."""
    from turborotor.linear import critical_speeds

    critical = critical_speeds(ds, orders=(1.0,))
    out = xr.merge([ds, critical], combine_attrs="override")
    out.attrs.update(critical.attrs)
    return out


def unbalance(model: Turbocharger, *, progress: Progress = _silent) -> xr.Dataset:
    """Synchronous imbalance response, with the allowed-amplitude check in ``attrs``."""
    from turborotor.linear import unbalance_response
    from turborotor.rotor import assemble

    settings = model.analysis.unbalance
    if settings is None:
        raise _not_asked(model, "analysis.unbalance", "imbalance response ([analysis.unbalance])")
    assembled = assemble(model.system)
    ds = _chunked(
        lambda s: unbalance_response(assembled, s),
        settings.speeds,
        Stage.UNBALANCE,
        progress,
        n_dof=assembled.n_dof,
    )
    limit, where = settings.allowed_amplitude, settings.allowed_station
    if limit is not None and where is not None:
        node = assembled.dof_map.node(where.body, where.station)
        peak = float(ds["amplitude"].isel(node=node).max())
        ds.attrs.update(
            allowed_amplitude=limit,
            allowed_station=f"{where.body}:{where.station}",
            max_amplitude_at_allowed_station=peak,
            within_allowed=int(peak <= limit),
        )
    return ds


def balance(model: Turbocharger) -> xr.Dataset:
    """ISO 1940 permissible imbalance against the model's imbalances."""
    from turborotor.linear import balance_quality

    settings = model.analysis.balance
    if settings is None:
        raise _not_asked(model, "analysis.balance", "balance quality ([analysis.balance])")
    mass = settings.rotor_mass if settings.rotor_mass is not None else model.system.rotor.mass
    quality = balance_quality(
        settings.grade * 1e3, settings.speed, mass, settings.bearing_span, settings.wheel_span
    )
    total = sum(i.amount for i in model.system.imbalances)
    return xr.Dataset(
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


def _transient_settings(model: Turbocharger):
    """The transient settings, or a refusal naming what the model lacks."""
    settings = model.analysis.transient
    if settings is None:
        raise _not_asked(model, "analysis.transient", "transient ([analysis.transient])")
    if model.bearing is None:
        raise ModelFileError(
            _source_path(model),
            "bearing",
            "the transient needs the film geometry and the THD of a [bearing] section: add it",
        )
    return settings


def transient(
    model: Turbocharger,
    thd_result: xr.Dataset | None,
    *,
    store: Store | None = None,
    progress: Progress = _silent,
) -> xr.Dataset:
    """The nonlinear run-up (stepped or continuous) on the films of ``thd_result``."""
    from turborotor.nonlinear.continuous import continuous_run_up
    from turborotor.nonlinear.runup import run_up

    settings = _transient_settings(model)
    if thd_result is None:
        raise ModelFileError(
            _source_path(model),
            "bearing",
            "the transient needs a THD result: run the thd stage (or give thd_result / --thd)",
        )

    def step(done: int, total: int, note: str = "") -> None:
        progress(Stage.TRANSIENT, done, total, note)

    run = continuous_run_up if settings.ramp is not None else run_up
    try:
        return run(model, thd_result, settings, store=store, progress=step)
    except ValueError as exc:
        if "outside the THD result" in str(exc):
            key = "end_speed" if settings.ramp is not None else "speeds"
            raise ModelFileError(
                _source_path(model), f"analysis.transient.{key}", str(exc)
            ) from None
        raise


def spectra(model: Turbocharger, transient_result: xr.Dataset) -> xr.Dataset:
    """Spectra of a run-up, with the forward modes of the linear model at its speeds."""
    from turborotor.nonlinear.spectra import forward_mode_frequencies, runup_spectra
    from turborotor.nonlinear.spectrogram import continuous_spectra

    settings = _transient_settings(model)
    if settings.ramp is not None:
        return continuous_spectra(
            transient_result,
            model=model,
            rub_fraction=settings.rub_fraction,
            allowed_amplitude=settings.allowed_amplitude,
            allowed_station=settings.allowed_station,
        )
    speeds = transient_result["speed_rad_s"].values
    return runup_spectra(
        transient_result,
        forward_modes=forward_mode_frequencies(model, speeds),
        rub_fraction=settings.rub_fraction,
        allowed_amplitude=settings.allowed_amplitude,
        allowed_station=settings.allowed_station,
    )


def _stage_names(analyses: Iterable[Stage | str] | None, model: Turbocharger) -> list[Stage]:
    if analyses is None:
        return list(requested(model))
    chosen = set()
    for a in analyses:
        try:
            chosen.add(a if isinstance(a, Stage) else Stage(a))
        except ValueError:
            known = ", ".join(s.value for s in ORDER)
            raise ValueError(f"unknown analysis {a!r} (known: {known})") from None
    return [s for s in ORDER if s in chosen]


def stages(
    model: Turbocharger,
    analyses: Sequence[Stage | str] | None = None,
    *,
    store: Store | None = None,
    thd_result: xr.Dataset | None = None,
    allow_unconverged: bool = False,
    progress: Progress | None = None,
) -> Iterator[StageResult]:
    """Run the analyses in their order, yielding each result as it is finished.

    Parameters
    ----------
    model : Turbocharger
    analyses : sequence of Stage or str, optional
        The analyses to run (in any order; they run in :data:`ORDER`); by default
        those the model asks for (:func:`requested`).
    store : Store, optional
        Where the THD sweep and the transient keep each finished speed, so that a
        rerun resumes.
    thd_result : xarray.Dataset, optional
        A THD result (``thd.nc``) whose film coefficients the rotor analyses use,
        in place of the model file's tables; ignored where ``thd`` runs.
    allow_unconverged : bool
        Let the rotor analyses use the last iterates of THD speeds that did not
        converge (refused by default).
    progress : Progress, optional

    Yields
    ------
    StageResult
        The stage, its Dataset (with the coefficient provenance in ``attrs``) and
        the model the stages after it use.
    """
    progress = progress or _silent
    films_from = thd_result
    if thd_result is not None:
        check_thd_result(model, thd_result)
        model = with_thd_coefficients(model, thd_result, allow_unconverged=allow_unconverged)
    last_transient = None
    for stage in _stage_names(analyses, model):
        if stage is Stage.TRANSIENT:
            ds = last_transient = transient(model, films_from, store=store, progress=progress)
        elif stage is Stage.SPECTRA:
            if last_transient is None:
                last_transient = transient(model, films_from, store=store, progress=progress)
            ds = spectra(model, last_transient)
        elif stage is Stage.THD:
            ds = thd(model, store=store, progress=progress)
            model = with_thd_coefficients(model, ds, allow_unconverged=allow_unconverged)
            films_from = ds
        elif stage is Stage.CALIBRATION:
            ds, model = calibration(model)
        elif stage is Stage.CAMPBELL:
            ds = campbell(model, progress=progress)
        elif stage is Stage.UNBALANCE:
            ds = unbalance(model, progress=progress)
        elif stage is Stage.BALANCE:
            ds = balance(model)
        else:
            ds = free_free(model)
        if stage in _USES_FILMS:
            ds.attrs.update(coefficient_provenance(films_from))
        yield StageResult(stage, ds, model)


def run(
    model: Turbocharger,
    analyses: Sequence[Stage | str] | None = None,
    *,
    store: Store | None = None,
    thd_result: xr.Dataset | None = None,
    allow_unconverged: bool = False,
    progress: Progress | None = None,
) -> dict[str, xr.Dataset]:
    """Every analysis of :func:`stages`, as ``{stage name: Dataset}``.

    Examples
    --------
    >>> from turborotor.io import load_model
    >>> results = run(load_model("examples/simple_rotor.toml"), ["free_free"])  # doctest: +SKIP
    >>> results["free_free"]["freefree_frequency"]  # doctest: +SKIP
    """
    out = stages(
        model,
        analyses,
        store=store,
        thd_result=thd_result,
        allow_unconverged=allow_unconverged,
        progress=progress,
    )
    return {r.stage.value: r.dataset for r in out}
