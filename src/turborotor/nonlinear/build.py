r"""From a model to its :class:`~.system.TransientSystem` at one shaft speed.

The rotor and ring are assembled and reduced (Craig-Bampton, boundary = the film
stations and the output stations, :mod:`turborotor.rotor.reduction`); the springs
stay linear connections, and each film connection becomes a nonlinear
:class:`~.system.FilmElement` at its operating clearance and effective viscosity:

- inner film: the journal's ``x, y`` rows less the ring's (the film force acts on
  the journal, its reaction on the ring), radius ``D_S / 2``, length ``L_i``;
- outer film: the ring's rows, the casing fixed, radius ``D_RO / 2``, length ``L_o``.

Surface speeds, as fractions of the shaft speed ``(inner surface, outer surface)``:
a pinned ring has inner film ``(1, 0)`` and outer film ``(s_eq, 0)`` with ``s_eq`` the
equivalent spin ratio of the pin (``[bearing] ring_spin_ratio`` with
``ring_support = "equivalent_spin"``; the outer film of a pinned ring is otherwise
a pure squeeze film without static load capacity, spec page 02); a floating ring
turning at ``r Omega`` (the THD's ring speed ratio, held) has ``(1, r)`` and
``(r, 0)``, and its gyroscopic block turns with it. A free floating ring
(``free_ring``) has instead its own spin state ``omega_r`` (the films' ring surfaces
turn at ``omega_r``, its gyroscopic block is ``omega_r G_ring``), driven by the
torques of its two films on it,

.. math::

    J_p\, \dot\omega_r = T_{b,\mathrm{inner}} + T_{j,\mathrm{outer}},

with ``J_p`` the ring body's polar moment of inertia (:func:`polar_inertia`: its
elements and disks) and the torques positive in the direction of rotation
(:func:`~turborotor.nonlinear.films.film_loads`).

Loads: gravity ``g`` along -y as the consistent load ``f_0 = -g\, T^T M r_y`` of a
unit y translation ``r_y`` of every node, and the imbalances as
``u = T^T u_{full}`` in the convention of
:func:`~turborotor.linear.unbalance.imbalance_forces`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from turborotor.linear.unbalance import imbalance_forces
from turborotor.model import (
    ConnectionKind,
    RingKind,
    RingSupport,
    StationRef,
    Turbocharger,
)
from turborotor.nonlinear.static_estimate import STANDARD_GRAVITY, ShortFilm
from turborotor.nonlinear.system import FilmElement, TransientSystem
from turborotor.rotor import assemble
from turborotor.rotor.reduction import ReducedModel, Reduction, reduce_model

__all__ = [
    "FILM_KINDS",
    "TransientModel",
    "build_transient",
    "film_connections",
    "pin_spin_ratio",
    "polar_inertia",
    "thd_films",
]

#: the connection kinds that become nonlinear films
FILM_KINDS = (ConnectionKind.INNER_FILM, ConnectionKind.OUTER_FILM)


def film_connections(model: Turbocharger) -> tuple:
    """The model's film connections (inner and outer), in the model's order."""
    return tuple(c for c in model.system.connections if c.kind in FILM_KINDS)


def pin_spin_ratio(model: Turbocharger) -> float:
    """The outer-film spin ratio that stands for a pinned ring's pin (0 without one)."""
    b = model.bearing
    if b is None or b.system.ring_kind is not RingKind.SEMI_FLOATING:
        return 0.0
    if b.system.ring_support is RingSupport.EQUIVALENT_SPIN:
        return float(b.system.ring_spin_ratio)
    return 0.0


def polar_inertia(body) -> float:
    r"""Polar moment of inertia of a body about its axis, kg m^2.

    .. math::

        J_p = \sum_e \rho_e L_e \frac{\pi}{32} (D_e^4 - d_e^4) + \sum_d I_{p,d}

    over its shaft elements (hollow cylinders) and disks.
    """
    tubes = sum(e.rho * e.length * 2.0 * e.second_moment for e in body.elements)
    return float(tubes + sum(d.polar_inertia for d in body.disks))


def _geometry(model: Turbocharger) -> dict[str, tuple[float, float]]:
    """``{film connection name: (radius, length)}`` from the ``[bearing]`` section."""
    if model.bearing is None:
        raise ValueError("the transient needs the film geometry of a [bearing] section")
    bs = model.bearing.system
    by_name = {b.name: b for b in bs.bearings}
    out = {}
    for conn in film_connections(model):
        if conn.bearing not in by_name:
            known = ", ".join(by_name)
            raise ValueError(
                f"film {conn.name!r} names bearing {conn.bearing!r}, which [bearing] lacks "
                f"(bearings: {known})"
            )
        g = by_name[conn.bearing]
        if conn.kind is ConnectionKind.INNER_FILM:
            out[conn.name] = (0.5 * bs.shaft_diameter, g.inner_length)
        else:
            out[conn.name] = (0.5 * bs.ring_outer_diameter, g.outer_length)
    return out


def _at_speed(da: xr.DataArray, speed: float) -> float:
    w = np.asarray(da["speed_rad_s"].values, dtype=float)
    v = np.asarray(da.values, dtype=float)
    if w.size == 1:
        return float(v[0])
    return float(np.interp(speed, w, v))


def thd_films(
    model: Turbocharger, thd: xr.Dataset, speed: float
) -> tuple[dict[str, ShortFilm], float]:
    """The films at ``speed`` (rad/s) from a THD result: short films and ring speed ratio.

    Each film takes the THD's area-mean operating clearance and effective
    viscosity (``inner_clearance``, ``outer_clearance``, ``inner_viscosity``,
    ``outer_viscosity`` of its bearing), interpolated linearly in speed between the
    THD's speeds; radius and length come from the ``[bearing]`` section.

    Raises
    ------
    ValueError
        If ``speed`` lies outside the THD's speeds (beyond 1e-9 relative), or the
        result lacks a film's bearing.
    """
    w = np.asarray(thd["speed_rad_s"].values, dtype=float)
    if not (w.min() * (1 - 1e-9) <= speed <= w.max() * (1 + 1e-9)):
        raise ValueError(
            f"speed {speed:.6g} rad/s lies outside the THD result's speeds "
            f"({w.min():.6g} to {w.max():.6g} rad/s): extend the [bearing] speeds"
        )
    bearings = [str(b) for b in thd["bearing"].values]
    films = {}
    for conn in film_connections(model):
        if conn.bearing not in bearings:
            raise ValueError(f"the THD result has no bearing {conn.bearing!r} (film {conn.name!r})")
        part = "inner" if conn.kind is ConnectionKind.INNER_FILM else "outer"
        one = thd.sel(bearing=conn.bearing)
        radius, length = _geometry(model)[conn.name]
        films[conn.name] = ShortFilm(
            radius=radius,
            length=length,
            clearance=_at_speed(one[f"{part}_clearance"], speed),
            viscosity=_at_speed(one[f"{part}_viscosity"], speed),
        )
    ratio = _at_speed(thd["ring_speed_ratio"], speed) if "ring_speed_ratio" in thd else 0.0
    return films, ratio


@dataclass(frozen=True, slots=True, kw_only=True)
class TransientModel:
    """A built transient system and what maps it back to the model.

    Attributes
    ----------
    system : TransientSystem
    reduced : ReducedModel
    nodes : tuple of StationRef
        The stations whose ``x, y`` are kept (output stations, then film stations).
    node_rows : ndarray of int, shape (n_nodes, 2)
        Indices of their ``x, y`` in the coordinates ``q``.
    film_names : tuple of str
        The film connection of each of ``system.films``.
    ring_speed_ratio : float
        Ring spin over shaft speed of the films and of G.
    """

    system: TransientSystem
    reduced: ReducedModel = field(repr=False)
    nodes: tuple[StationRef, ...]
    node_rows: np.ndarray = field(repr=False)
    film_names: tuple[str, ...]
    ring_speed_ratio: float

    def coordinates(self, q_full: np.ndarray) -> np.ndarray:
        """Reduced coordinates ``p`` of full DOFs ``q`` (least squares on ``q = T p``)."""
        T = self.reduced.T.toarray()
        return np.linalg.lstsq(T, np.asarray(q_full, dtype=float), rcond=None)[0]

    def film_relative(self, q: np.ndarray) -> np.ndarray:
        """Inner member relative to outer of every film, shape (..., n_films, 2), m."""
        n = self.system.n
        D = np.array([f.difference_map(n) for f in self.system.films])
        return np.einsum("fkn,...n->...fk", D, q) + np.array([f.offset for f in self.system.films])


def _station_rows(reduced: ReducedModel, ref: StationRef, n: int) -> np.ndarray:
    rows = np.zeros((2, n))
    for k, d in enumerate(("x", "y")):
        rows[k, reduced.dof(ref.body, ref.station, d)] = 1.0
    return rows


def _film_element(
    conn, film: ShortFilm, reduced, ratio: float, pin: float, free: bool
) -> FilmElement:
    n = reduced.n_dof
    inner = conn.kind is ConnectionKind.INNER_FILM
    if free:  # the ring's surfaces turn with spin state 0
        speeds = (1.0 if inner else 0.0, 0.0)
        spins = (-1, 0) if inner else (0, -1)
    else:
        speeds = (1.0, ratio) if inner else (ratio if ratio > 0 else pin, 0.0)
        spins = (-1, -1)
    return FilmElement(
        inner_map=_station_rows(reduced, conn.a, n),
        outer_map=None if conn.b is None else _station_rows(reduced, conn.b, n),
        radius=film.radius,
        length=film.length,
        clearance=film.clearance,
        viscosity=film.viscosity,
        inner_speed_ratio=speeds[0],
        outer_speed_ratio=speeds[1],
        inner_spin=spins[0],
        outer_spin=spins[1],
    )


def _nodes(model: Turbocharger, outputs: tuple[StationRef, ...]) -> tuple[StationRef, ...]:
    refs = list(outputs)
    for conn in film_connections(model):
        refs += [r for r in (conn.a, conn.b) if r is not None]
    seen, out = set(), []
    for r in refs:
        if (r.body, r.station) not in seen:
            seen.add((r.body, r.station))
            out.append(StationRef(body=r.body, station=int(r.station)))
    return tuple(out)


def _ring_spin(model: Turbocharger, reduced: ReducedModel) -> dict:
    """The ring's spin state: its reduced gyroscopic matrix per unit spin and ``J_p``."""
    ring = model.system.ring
    G1 = assemble(model.system, ring_speed_ratio=1.0).G
    G0 = assemble(model.system, ring_speed_ratio=0.0).G
    T = reduced.T
    G_ring = T.T @ ((G1 - G0) @ T)
    G_ring = G_ring.toarray() if hasattr(G_ring, "toarray") else np.asarray(G_ring)
    G_ring = 0.5 * (G_ring - G_ring.T)  # skew, as projected G (round-off of the projection)
    return {"ring_gyroscopic": (G_ring,), "spin_inertia": (polar_inertia(ring),)}


def build_transient(
    model: Turbocharger,
    films: Mapping[str, ShortFilm],
    speed: float,
    *,
    ring_speed_ratio: float = 0.0,
    output_stations: tuple[StationRef, ...] = (),
    reduction_modes: int | None = None,
    reduction_rotations: bool = False,
    gravity: float = STANDARD_GRAVITY,
    linear_films: bool = False,
    free_ring: bool = False,
) -> TransientModel:
    """The transient system of ``model`` at shaft ``speed`` (rad/s).

    Parameters
    ----------
    model : Turbocharger
    films : mapping
        ``{film connection name: ShortFilm}`` at this speed (:func:`thd_films`).
    speed : float
    ring_speed_ratio : float
        Ring spin over shaft speed (0 for a pinned ring).
    output_stations : tuple of StationRef
        Kept physical besides the film stations.
    reduction_modes : int, optional
        Fixed-interface modes per body and plane.
    reduction_rotations : bool
        Keep the boundary stations' rotations physical (``Reduction.boundary_rotations``).
    gravity : float
        Along -y, m/s^2.
    linear_films : bool
        Keep the films as the model's linear coefficient tables (no
        :class:`FilmElement`): the linear limit of the same reduced model.
    free_ring : bool
        Give the ring its own spin state (a full floating ring; module notes);
        ``ring_speed_ratio`` is then its start, not held.

    Returns
    -------
    TransientModel
    """
    if not (np.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be positive and finite (rad/s), got {speed!r}")
    floating = ring_speed_ratio > 0 and not free_ring
    if free_ring and model.system.ring is None:
        raise ValueError("free_ring needs a ring body in the model")
    assembled = assemble(model.system, ring_speed_ratio=ring_speed_ratio if floating else 0.0)
    nodes = _nodes(model, tuple(output_stations))
    reduction = Reduction(
        n_modes=reduction_modes,
        output_stations=nodes,
        boundary_rotations=reduction_rotations,
    )
    reduced = reduce_model(assembled, reduction)
    K_conn, C_conn = reduced.pattern.coefficients(np.array([float(speed)]))
    conns = model.system.connections
    elements, names = [], []
    pin = pin_spin_ratio(model)
    for c, conn in enumerate(conns):
        if conn.kind not in FILM_KINDS or linear_films:
            continue
        K_conn[0, c] = 0.0
        C_conn[0, c] = 0.0
        if conn.name not in films:
            raise ValueError(f"no operating film given for {conn.name!r}")
        elements.append(
            _film_element(conn, films[conn.name], reduced, ring_speed_ratio, pin, free_ring)
        )
        names.append(conn.name)
    T = reduced.T
    r_y = np.zeros(reduced.n_full)
    r_y[1::4] = 1.0
    f0 = -gravity * (T.T @ (assembled.M @ r_y))
    u = T.T @ imbalance_forces(assembled, model.system.imbalances)
    system = TransientSystem(
        M=np.asarray(reduced.M),
        C=reduced.pattern.matrix(C_conn[0]).toarray(),
        K=np.asarray(reduced.K) + reduced.pattern.matrix(K_conn[0]).toarray(),
        G=np.asarray(reduced.G),
        speed=float(speed),
        static_force=np.asarray(f0, dtype=float),
        imbalance=np.asarray(u, dtype=complex),
        films=tuple(elements),
        **(_ring_spin(model, reduced) if free_ring else {}),
    )
    rows = np.array([[reduced.dof(r.body, r.station, d) for d in ("x", "y")] for r in nodes])
    return TransientModel(
        system=system,
        reduced=reduced,
        nodes=nodes,
        node_rows=rows.reshape(-1, 2),
        film_names=tuple(names),
        ring_speed_ratio=float(ring_speed_ratio),
    )
