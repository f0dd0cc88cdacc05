r"""The finite-length film tiers of the run-up: Reynolds films and their force tables.

For tiers ``FORCE_TABLE`` and ``REYNOLDS`` (:mod:`~turborotor.nonlinear.films`) each
film of the transient is the finite-length Reynolds film of the ``[bearing]``
section at the operating state of the speed: the THD layout's geometry (radius,
length, grooves, supply and end pressures), the THD's cavitation model and film
tolerance, and the film condition the short-bearing tier uses (the THD's area-mean
operating clearance and effective viscosity at that speed, :func:`~.build.thd_films`,
uniform over the film), on the film grid :data:`TIER_GRID` and with the Newton
tolerance :data:`TIER_TOL` (those on which the force table was validated). The
surface speeds are those of the transient's film elements (:mod:`~.build`): inner
film ``(1, r) Omega``, outer film ``(r, 0) Omega``, or ``(s_eq, 0) Omega`` for a
pinned ring with its equivalent spin. So the three tiers differ only in the film model.

A table's velocity unit is ``c Omega`` with ``Omega`` the shaft speed (the outer film
of a pinned ring barely turns, and its squeeze velocities scale with the shaft's
whirl, not with its own spin).

The tables' axes (:data:`TABLE_AXES`) follow the states the films reach, measured
along Case B's run-ups at 60 and 240 krpm (400 states per film over the last 0.25 s
of 0.5 s on the table tier, each film's force from the Reynolds film solve there):
the relative squeeze speed ``rho = |u| / (c Omega)`` stayed within 0.003-0.31 on the
inner films and 0.002-0.12 on the outer films, whose ``u`` is nearly the ring's own
velocity (they turn at 0.005 of the shaft speed on average). With the generic axes
(``rho_max = 1``, speed nodes at ``rho`` = 0, 0.11, 0.44, 1) all of those states
fell in the first speed interval, where the film's force bends most (supply
pressure rounds the cone's tip, and the cavitated zone opens): the force error
along the trajectory was 2.7 % (median) and 37 % (worst) on the CB inner film at
240 krpm and 4.5 % and 68 % on its outer film, and the run-up's total motion there
came out 20-22 % below the Reynolds tier's. The run-up's axes put four or five
speed intervals over that range. Along the run-ups on them the tables lie within
0.16-0.67 % (median) and 0.30-1.9 % (rms) of the film solved from scratch, and the
table tier's total motion and SSV amplitude at 60 krpm within 0.1 % of the Reynolds
tier's (docs/design/force-table.md, film-tiers.md). States beyond ``rho_max``
continue the table's edge linearly and are counted.

Tables are built once per film and condition and kept in the run-up's
:class:`~turborotor.store.Store` as ``force_table_<fingerprint>``
(:func:`table_dataset`), keyed by the fingerprint of every input of the build
(:func:`~turborotor.bearing.film.force_table_build.table_fingerprint`), so a later
run, or another speed with the same condition, loads it.
"""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import xarray as xr

from turborotor.bearing.film.force_table import FORMAT_VERSION, ForceTable, TableAxes
from turborotor.bearing.film.force_table_build import build_force_table, table_fingerprint
from turborotor.bearing.film.geometry import FilmGeometry
from turborotor.bearing.film.kernel import FilmKernel
from turborotor.bearing.thd.layout import build_layout
from turborotor.model import ConnectionKind, FilmForces, Turbocharger
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings
from turborotor.nonlinear.build import TransientModel, film_connections, pin_spin_ratio
from turborotor.nonlinear.films import FilmTier
from turborotor.nonlinear.static_estimate import ShortFilm
from turborotor.store import DamagedEntryError, Store

__all__ = [
    "TABLE_AXES",
    "TIER_GRID",
    "TIER_TOL",
    "TierFilm",
    "film_tables",
    "table_dataset",
    "table_from_dataset",
    "table_key",
    "tier_films",
    "tier_of",
    "with_tier",
]

#: film grid of the finite-length tiers, 5 degrees around: the force table's measured
#: accuracy is on this grid (docs/design/force-table.md); the THD's 180 x 28 makes
#: every node solve about four times dearer
TIER_GRID = FilmGrid(72, 16)

#: Newton tolerance (largest scaled residual) of each film solve of these tiers
TIER_TOL = 1e-8

#: table axes of the run-up's films, by kind: the speed axis over the squeeze speeds
#: the films reach (module notes); the outer films' static eccentricities (0.95-0.97
#: on Case B at 60 krpm) inside ``eps_max``
TABLE_AXES = {
    ConnectionKind.INNER_FILM: TableAxes(rho_max=0.4, n_speed=6),
    ConnectionKind.OUTER_FILM: TableAxes(rho_max=0.15, n_speed=5, n_radius=8, eps_max=0.97),
}

_TIERS = {
    FilmForces.SHORT: FilmTier.SHORT_BEARING,
    FilmForces.TABLE: FilmTier.FORCE_TABLE,
    FilmForces.REYNOLDS: FilmTier.REYNOLDS,
}


def tier_of(forces: FilmForces) -> FilmTier:
    """The film tier of a ``[analysis.transient] forces`` choice."""
    return _TIERS[forces]


@dataclass(frozen=True, slots=True, kw_only=True)
class TierFilm:
    """One film of the transient as a finite-length Reynolds film at one speed.

    Attributes
    ----------
    geometry : FilmGeometry
        Uniform operating clearance.
    viscosity : float
        Effective viscosity, Pa s.
    grid : FilmGrid
    cavitation : Cavitation
    tol : float
        Newton tolerance of each film solve.
    omega_journal, omega_bearing : float
        Surface speeds of the inner and outer member, rad/s.
    reference_speed : float
        ``Omega`` of the table's velocity unit ``c Omega`` (the shaft speed), rad/s.
    axes : TableAxes
        Nodes of the film's force table (tier ``FORCE_TABLE``).
    """

    geometry: FilmGeometry
    viscosity: float
    grid: FilmGrid
    cavitation: Cavitation
    tol: float
    omega_journal: float
    omega_bearing: float
    reference_speed: float
    axes: TableAxes

    def inputs(self) -> dict:
        """Keyword inputs of ``build_force_table(self.geometry, ...)``."""
        return {
            "viscosity": self.viscosity,
            "omega_journal": self.omega_journal,
            "omega_bearing": self.omega_bearing,
            "cavitation": self.cavitation,
            "grid": self.grid,
            "tol": self.tol,
            "reference_speed": self.reference_speed,
            "axes": self.axes,
        }

    def fingerprint(self) -> str:
        """The table fingerprint of this film."""
        return table_fingerprint(self.geometry, **self.inputs())[0]

    def kernel(self) -> FilmKernel:
        """A fresh compiled kernel of this film (tier ``REYNOLDS``), centred start."""
        kernel = FilmKernel(
            self.geometry,
            viscosity=self.viscosity,
            omega_journal=self.omega_journal,
            omega_bearing=self.omega_bearing,
            cavitation=self.cavitation,
            grid=self.grid,
            tol=self.tol,
            velocity_scale=self.geometry.clearance * self.reference_speed,
        )
        kernel.start((0.0, 0.0))
        return kernel


def _surface_speeds(kind: ConnectionKind, ratio: float, pin: float) -> tuple[float, float]:
    """Surface speed ratios ``(inner, outer)`` of a film: the rule of the film elements
    of :mod:`~.build` (inner ``(1, r)``, outer ``(r or s_eq, 0)``)."""
    if kind is ConnectionKind.INNER_FILM:
        return 1.0, ratio
    return (ratio if ratio > 0 else pin), 0.0


def tier_films(
    model: Turbocharger, films: Mapping[str, ShortFilm], speed: float, ring_speed_ratio: float
) -> dict[str, TierFilm]:
    """``{film connection name: TierFilm}`` at shaft ``speed`` (rad/s), module notes."""
    b = model.bearing
    if b is None:
        raise ValueError("the finite-length film tiers need the [bearing] section")
    settings = b.settings or THDSettings()
    fine = dataclasses.replace(
        settings,
        film_theta_cells=TIER_GRID.n_theta,
        inner_grid=TIER_GRID,
        outer_grid=TIER_GRID,
        ring_theta_cells=None,
    )
    layout = {bl.name: bl for bl in build_layout(b.system, b.conditions, fine).bearings}
    pin = pin_spin_ratio(model)
    out = {}
    for conn in film_connections(model):
        inner = conn.kind is ConnectionKind.INNER_FILM
        part = layout[conn.bearing].inner if inner else layout[conn.bearing].outer
        cond = films[conn.name]
        ratios = _surface_speeds(conn.kind, ring_speed_ratio, pin)
        out[conn.name] = TierFilm(
            geometry=dataclasses.replace(
                part.template, clearance=float(cond.clearance), clearance_field=None
            ),
            viscosity=float(cond.viscosity),
            grid=part.grid,
            cavitation=settings.cavitation,
            tol=TIER_TOL,
            omega_journal=ratios[0] * speed,
            omega_bearing=ratios[1] * speed,
            reference_speed=float(speed),
            axes=TABLE_AXES[conn.kind],
        )
    return out


def table_key(fingerprint: str) -> str:
    """Store key of the table with this fingerprint."""
    return f"force_table_{fingerprint[:24]}"


def table_dataset(table: ForceTable) -> xr.Dataset:
    """A table as a Dataset for a :class:`~turborotor.store.Store` (exact round trip)."""
    load = ("F_x", "F_y", "T_j", "T_b")
    return xr.Dataset(
        {
            "node_loads": (("xi", "phi", "sigma", "chi", "load"), table.node_loads),
            "coef": (("xi_coef", "phi", "sigma_coef", "chi", "load"), table.coef),
        },
        coords={"load": list(load)},
        attrs={
            "format": FORMAT_VERSION,
            "axes": json.dumps(dataclasses.asdict(table.axes)),
            "scales": [
                table.clearance,
                table.velocity_scale,
                table.half_omega,
                table.force_scale,
                table.torque_scale,
            ],
            "fingerprint": table.fingerprint,
            "description": table.description,
            "build_seconds": float(table.build_seconds),
            "cold_starts": int(table.cold_starts),
            "fallback_nodes": int(table.fallback_nodes),
            "mended_nodes": int(table.mended_nodes),
        },
    )


def table_from_dataset(ds: xr.Dataset) -> ForceTable:
    """The table of :func:`table_dataset`."""
    if ds.attrs.get("format") != FORMAT_VERSION:
        raise DamagedEntryError(f"force table format {ds.attrs.get('format')!r}")
    clearance, v_scale, half_omega, f_scale, t_scale = (float(x) for x in ds.attrs["scales"])
    return ForceTable(
        axes=TableAxes(**json.loads(ds.attrs["axes"])),
        node_loads=ds["node_loads"].values,
        coef=ds["coef"].values,
        clearance=clearance,
        velocity_scale=v_scale,
        half_omega=half_omega,
        force_scale=f_scale,
        torque_scale=t_scale,
        fingerprint=str(ds.attrs["fingerprint"]),
        description=str(ds.attrs["description"]),
        build_seconds=float(ds.attrs["build_seconds"]),
        cold_starts=int(ds.attrs["cold_starts"]),
        fallback_nodes=int(ds.attrs["fallback_nodes"]),
        mended_nodes=int(ds.attrs["mended_nodes"]),
    )


def _stored_table(store: Store | None, key: str, fingerprint: str) -> ForceTable | None:
    if store is None or not store.has(key):
        return None
    try:
        return table_from_dataset(store.load(key, fingerprint))
    except DamagedEntryError:
        return None


def film_tables(
    films: Mapping[str, TierFilm],
    store: Store | None = None,
    progress: Callable[[str], None] | None = None,
) -> tuple[dict[str, ForceTable], dict[str, float]]:
    """The force table of every film, from ``store`` or built (and then kept there).

    Returns ``({name: table}, {fingerprint: build wall time, s})``: the times of
    the tables built by this call (none for those found in the store).
    """
    tables, built, done = {}, {}, {}
    for name, film in films.items():
        fp = film.fingerprint()
        if fp in done:
            tables[name] = done[fp]
            continue
        key = table_key(fp)
        table = _stored_table(store, key, fp)
        if table is None:
            if progress is not None:
                progress(f"force table of {name}")
            start = time.perf_counter()
            table = build_force_table(film.geometry, **film.inputs())
            built[fp] = time.perf_counter() - start
            if store is not None:
                store.save(key, table_dataset(table), fp)
        done[fp] = tables[name] = table
    return tables, built


def with_tier(
    tm: TransientModel,
    tier: FilmTier,
    films: Mapping[str, TierFilm],
    tables: Mapping[str, ForceTable] | None = None,
) -> TransientModel:
    """``tm`` with every film element of ``tier`` (its table or a fresh kernel).

    Raises
    ------
    ValueError
        If a film element turns at other surface speeds than its ``TierFilm``.
    """
    if tier is FilmTier.SHORT_BEARING:
        return tm
    speed = tm.system.speed
    elements = []
    for element, name in zip(tm.system.films, tm.film_names, strict=True):
        film = films[name]
        given = np.array([element.inner_speed_ratio, element.outer_speed_ratio]) * speed
        if not np.allclose(given, (film.omega_journal, film.omega_bearing), rtol=1e-12, atol=0):
            raise ValueError(f"film {name!r}: its element and its Reynolds film turn differently")
        extra = {"table": tables[name]} if tier is FilmTier.FORCE_TABLE else {}
        if tier is FilmTier.REYNOLDS:
            extra = {"kernel": film.kernel()}
        elements.append(dataclasses.replace(element, tier=tier, **extra))
    system = dataclasses.replace(tm.system, films=tuple(elements))
    return dataclasses.replace(tm, system=system)
