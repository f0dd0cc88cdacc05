"""From a THD result to the operating films of the transient: the bridge.

The nonlinear transient evaluates each film at the operating state the bearing
THD found for that speed: the film's clearance field (thermal growth), viscosity
field (temperature and shear), grooves and supply pressure, and the solver
settings the THD used, which its result stores (``attrs["thd_settings"]``) so
that nothing is taken from defaults that may since have changed.
:func:`operating_films` rebuilds every film of a THD result at one of its speeds
as a :class:`OperatingFilm`, with the equilibrium position and the surface speeds
of the result; :meth:`OperatingFilm.kernel` prepares the compiled force kernel.
At the stored positions the kernels reproduce the result's K and C.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from turborotor.bearing.film import FilmGeometry, FilmKernel
from turborotor.bearing.thd.layout import build_layout
from turborotor.bearing.thd.results import inputs_fingerprint
from turborotor.model import records
from turborotor.model.bearing import BearingModel, RingKind
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings

__all__ = ["OperatingFilm", "operating_films", "result_settings"]


@dataclass(frozen=True, slots=True, kw_only=True)
class OperatingFilm:
    """One film at the operating state of a THD result.

    Attributes
    ----------
    bearing, film : str
        ``"TB"`` / ``"CB"`` and ``"inner"`` / ``"outer"``.
    geometry : FilmGeometry
        With the operating clearance field, grooves and supply pressure.
    viscosity : ndarray, shape (n_theta, n_z)
        Pa s.
    grid : FilmGrid
    cavitation : Cavitation
    tol : float
        The THD's film tolerance.
    omega_journal, omega_bearing : float
        Surface speeds, rad/s (the inner film's journal is the shaft and its bearing
        the ring; the outer film's journal is the ring, its bearing the casing).
    eccentricity : ndarray, shape (2,)
        Journal centre relative to the bearing centre at the THD's equilibrium, m.
    """

    bearing: str
    film: str
    geometry: FilmGeometry
    viscosity: np.ndarray
    grid: FilmGrid
    cavitation: Cavitation
    tol: float
    omega_journal: float
    omega_bearing: float
    eccentricity: np.ndarray

    def kernel(self) -> FilmKernel:
        """The compiled force kernel of this film (:class:`FilmKernel`)."""
        return FilmKernel(
            self.geometry,
            viscosity=self.viscosity,
            omega_journal=self.omega_journal,
            omega_bearing=self.omega_bearing,
            cavitation=self.cavitation,
            grid=self.grid,
            tol=self.tol,
        )


def result_settings(thd: xr.Dataset) -> THDSettings:
    """The THD settings a result was computed with (``attrs["thd_settings"]``)."""
    text = thd.attrs.get("thd_settings")
    if not text:
        raise ValueError(
            "the THD result does not record its settings (thd_settings): "
            "it was written by an older version; run the THD again"
        )
    settings = records.loads(text)
    if not isinstance(settings, THDSettings):
        raise ValueError("the THD result's thd_settings attribute is not a THDSettings record")
    return settings


def _at_speed(thd: xr.Dataset, speed: float) -> xr.Dataset:
    """The result at shaft ``speed`` (rad/s), which must be one of its speeds."""
    speeds = np.asarray(thd["speed_rad_s"].values, dtype=float)
    k = int(np.argmin(np.abs(speeds - speed)))
    if not math.isclose(speeds[k], speed, rel_tol=1e-12):
        raise ValueError(
            f"the THD result has no speed {speed:g} rad/s (its speeds: "
            f"{', '.join(f'{s:g}' for s in speeds)} rad/s)"
        )
    return thd.isel(speed=k)


def operating_films(
    bearing: BearingModel, thd: xr.Dataset, speed: float
) -> dict[tuple[str, str], OperatingFilm]:
    """Every film of ``bearing`` at the THD result's operating state at ``speed``.

    Parameters
    ----------
    bearing : BearingModel
        The model's ``[bearing]`` section: geometry, lubricant and conditions. The
        result must have been computed from it (its fingerprint is checked).
    thd : xarray.Dataset
        A result of :func:`~turborotor.bearing.thd.thd_sweep` or ``solve_thd``.
    speed : float
        One of the result's shaft speeds, rad/s.

    Returns
    -------
    dict
        ``{(bearing, "inner" | "outer"): OperatingFilm}``.

    Raises
    ------
    ValueError
        If the result was computed from other inputs, lacks its settings, or has
        no such speed.
    """
    settings = result_settings(thd)
    expected = inputs_fingerprint(bearing.system, bearing.lubricant, bearing.conditions, settings)
    if thd.attrs.get("inputs_hash") != expected:
        raise ValueError(
            f"the THD result was computed from other bearing inputs (fingerprint "
            f"{thd.attrs.get('inputs_hash')!r}, this bearing's {expected!r})"
        )
    one = _at_speed(thd, speed)
    layout = build_layout(bearing.system, bearing.conditions, settings)
    omega_s = float(one["speed_rad_s"])
    floating = bearing.system.ring_kind is RingKind.FLOATING
    omega_r = float(one["ring_speed_ratio"]) * omega_s if floating else 0.0
    films = {}
    for b in layout.bearings:
        at = one.sel(bearing=b.name)
        for name, fl, speeds, where in (
            ("inner", b.inner, (omega_s, omega_r), "journal_eccentricity"),
            ("outer", b.outer, (omega_r, 0.0), "ring_eccentricity"),
        ):
            clearance = np.asarray(at[f"{name}_clearance_map"].values, dtype=float)
            films[(b.name, name)] = OperatingFilm(
                bearing=b.name,
                film=name,
                geometry=fl.geometry(clearance),
                viscosity=np.asarray(at[f"{name}_viscosity_map"].values, dtype=float),
                grid=fl.grid,
                cavitation=settings.cavitation,
                tol=settings.film_tol,
                omega_journal=speeds[0],
                omega_bearing=speeds[1],
                eccentricity=np.asarray(at[where].values, dtype=float),
            )
    return films
