r"""Where every film, thrust face and bath surface lies on the ring.

Axial frame (that of :mod:`turborotor.model.bearing`): z runs from the CB end face
of the ring (z = 0) to the TB end face (z = L_ring). Both films of a bearing start
at the ring's end face and extend inwards by their lengths; the CB thrust pads sit
on the face z = 0, the TB pads on z = L_ring.

Sections. The CB section is the ring between z = 0 and the plane
:math:`z_{CB} = \max(L_{i,CB}, L_{o,CB})`, the TB section lies between
:math:`z_{TB} = L_{ring} - \max(L_{i,TB}, L_{o,TB})` and z = L_ring, and the main
body (MB) between the two planes. Each section therefore holds its two films, its
thrust face and, where its films differ in length, a strip of bore or outside
surface bathed in supply oil.

The ring's axial edges are in :mod:`.ring_mesh`, the maps between the film and
ring grids (:class:`FilmLayout`) in :mod:`.transfer_maps`, the films' grooves in
:mod:`.groove_templates`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from turborotor.bearing.film import FilmGeometry
from turborotor.bearing.thd.groove_templates import inner_template, outer_template
from turborotor.bearing.thd.grooves import land_fraction
from turborotor.bearing.thd.ring_mesh import (
    AT_END,
    AT_ZERO,
    film_grids,
    film_starts,
    ring_z_edges,
    section_planes,
)
from turborotor.bearing.thd.transfer_maps import film_weights, pad_cover, theta_maps
from turborotor.bearing.thermal.ring_grid import RingGrid
from turborotor.bearing.thrust import ThrustPadGeometry
from turborotor.model.bearing import BearingGeometry, BearingSystem, OperatingConditions
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings

__all__ = ["GRAVITY", "BearingLayout", "FilmLayout", "THDLayout", "area_mean", "build_layout"]

#: Standard gravity, m/s^2 (the static load acts along -y).
GRAVITY = 9.80665


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmLayout:
    """One film: its geometry template, grid and place on the ring.

    Attributes
    ----------
    label : str
        ``"TB inner"``, ...
    surface : str
        Ring surface under the film, ``"bore"`` or ``"outer"``.
    template : FilmGeometry
        Radius (the journal's: shaft or ring outside), length, cold clearance,
        grooves and end pressures; the operating clearance field replaces the
        clearance at each iteration (:meth:`geometry`).
    grid : FilmGrid
    z_start : float
        Ring-frame z of the film's local z = 0, m.
    cells : slice
        Ring z cells under the film.
    weights : ndarray, shape (n_cells, n_z)
        ``weights[m, k]`` is the share of film cell k's axial length that ring cell m
        covers (each column sums to 1).
    means : ndarray, shape (n_cells, n_z)
        ``means[m, k]``: the share of film cell k's mean that ring cell m's value
        takes in :meth:`to_film` (the weights plus the linear reconstruction's part;
        each column sums to 1).
    shares : ndarray, shape (n_cells, n_z)
        ``shares[m, k]`` is the share of ring cell m's axial length that film cell k
        covers (each row sums to 1).
    outboard_end : str
        ``"start"`` or ``"end"``: the film end at the ring's end face (the thrust side).
    land : ndarray, shape (n_theta, n_z)
        Share of each cell's area that is land (1 outside grooves, between 0 and 1
        in the cells a groove edge crosses), see :func:`.grooves.land_fraction`.
    theta_weights, theta_means, theta_shares : ndarray, shape (n_theta_ring, n_theta), or None
        The theta counterparts of ``weights``, ``means`` and ``shares`` (ring theta
        cell n, film theta cell j; :mod:`.transfer_maps`); None where the ring has the
        films' theta cells (the identity, not applied).
    """

    label: str
    surface: str
    template: FilmGeometry
    grid: FilmGrid
    z_start: float
    cells: slice
    weights: np.ndarray
    means: np.ndarray
    shares: np.ndarray
    outboard_end: str
    land: np.ndarray
    theta_weights: np.ndarray | None = None
    theta_means: np.ndarray | None = None
    theta_shares: np.ndarray | None = None

    @property
    def length(self) -> float:
        """Axial film length, m."""
        return self.template.length

    def z_ring(self) -> np.ndarray:
        """Film cell centres in the ring frame, m, shape (n_z,)."""
        return self.z_start + self.grid.z(self.length)

    def z_faces_ring(self) -> np.ndarray:
        """Film z-faces (cell edges) in the ring frame, m, shape (n_z + 1,)."""
        return self.z_start + self.grid.z_faces(self.length)

    def dz(self) -> np.ndarray:
        """Axial length of each film cell, m, shape (n_z,)."""
        return self.grid.dz(self.length)

    def geometry(self, clearance: np.ndarray) -> FilmGeometry:
        """The film geometry with an operating clearance field (n_theta, n_z), m.

        The nominal clearance is the field's largest value: the film solver accepts
        a journal position only within it, and with a clearance that varies around
        the film the journal may lie beyond the mean in the direction of the largest
        clearance (the film thickness is checked cell by cell). Eccentricity ratios
        are reported relative to the mean clearance (see :mod:`.results`).
        """
        return dataclasses.replace(
            self.template, clearance=float(np.max(clearance)), clearance_field=clearance
        )

    def to_film(self, surface: np.ndarray) -> np.ndarray:
        """Mean over each film cell (n_theta, n_z) of a ring surface field
        (n_theta_ring, n_z_ring), linear in theta and z in each ring cell (module
        docstring); exact for fields linear in theta and in z."""
        out = surface[:, self.cells] @ self.means
        return out if self.theta_means is None else self.theta_means.T @ out

    def to_ring(self, field: np.ndarray) -> np.ndarray:
        """Area-weighted mean of a film cell field (n_theta, n_z) over each ring cell
        under the film (n_theta_ring, n_cells)."""
        if self.theta_shares is not None:
            field = self.theta_shares @ field
        return field @ self.shares.T

    def spread(self, totals: np.ndarray) -> np.ndarray:
        """Film cell totals (e.g. W, (n_theta, n_z)) shared out to the ring cells
        (n_theta_ring, n_cells) by their overlap; the ring cells' totals sum back to
        each film cell's exactly (round-off)."""
        if self.theta_weights is not None:
            totals = self.theta_weights @ totals
        return totals @ self.weights.T


@dataclass(frozen=True, slots=True, kw_only=True)
class BearingLayout:
    """One bearing section: films, thrust face, loads and its part of the ring.

    Attributes
    ----------
    name : str
    inner, outer : FilmLayout
    thrust : ThrustPadGeometry
        Pads spanning the ring's end face from bore to outside.
    face : str
        ``"face_min"`` (z = 0) or ``"face_max"`` (z = L_ring): the ring face of its pads.
    journal_load : float
        Static load the inner film carries, specific load x L_i x D_S, N (along -y).
    ring_load : float
        Static load the outer film carries: the journal load plus the ring's weight
        share (lever rule between the outer films' centres), N (along -y).
    shaft_temperature : float
        degC.
    section : slice
        Ring z cells of the section.
    plane : float
        z of the plane between the section and the main body, m.
    towards_main_body : float
        +1 if the main body lies at larger z than the plane (the CB), else -1.
    """

    name: str
    inner: FilmLayout
    outer: FilmLayout
    thrust: ThrustPadGeometry
    face: str
    journal_load: float
    ring_load: float
    shaft_temperature: float
    section: slice
    plane: float
    towards_main_body: float


@dataclass(frozen=True, slots=True, kw_only=True)
class THDLayout:
    """Ring grid, bearings and the bath surfaces of one bearing system.

    Attributes
    ----------
    bearings : tuple of BearingLayout
        In the order of ``system.bearings``.
    ring_grid : RingGrid
    bore_bathed, outer_bathed : ndarray of bool, shape (n_z_ring,)
        Ring z cells whose bore / outside is not under a film (bathed in supply oil).
    pads : ndarray, shape (n_theta_ring,)
        Share of each ring theta cell of the end faces under a thrust pad, in
        [0, 1] (pad k starts at theta = k 2 pi / n_pads, the pads of both faces
        alike; 1 or 0 where the pad edges lie on cell faces).
    main_body : slice
        Ring z cells of the main body.
    ring_weight : float
        Weight of the ring (annulus R_i..R_o over its length), N.
    """

    bearings: tuple[BearingLayout, ...]
    ring_grid: RingGrid
    bore_bathed: np.ndarray
    outer_bathed: np.ndarray
    pads: np.ndarray
    main_body: slice
    ring_weight: float

    def bearing(self, name: str) -> BearingLayout:
        """The bearing called ``name``."""
        for b in self.bearings:
            if b.name == name:
                return b
        raise KeyError(name)


def area_mean(values: np.ndarray, dz: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Area mean of a film cell field (n_theta, n_z) with axial cell lengths ``dz``
    (the theta cells are alike); over the cells of ``mask`` only when given."""
    w = np.broadcast_to(np.asarray(dz, dtype=float)[None, :], np.shape(values))
    if mask is not None:
        w = np.where(mask, w, 0.0)
    return float(np.sum(np.asarray(values) * w) / np.sum(w))


def _film_layout(
    label: str,
    surface: str,
    template: FilmGeometry,
    grid: FilmGrid,
    ring: RingGrid,
    z_start: float,
    outboard: str,
    maps: tuple | None,
) -> FilmLayout:
    cells, weights, means, shares = film_weights(
        ring, z_start, template.length, grid.z_faces(template.length)
    )
    land = land_fraction(template, grid)
    land.setflags(write=False)
    theta_weights, theta_means, theta_shares = maps or (None, None, None)
    return FilmLayout(
        theta_weights=theta_weights,
        theta_means=theta_means,
        theta_shares=theta_shares,
        label=label,
        land=land,
        surface=surface,
        template=template,
        grid=grid,
        z_start=z_start,
        cells=cells,
        weights=weights,
        means=means,
        shares=shares,
        outboard_end=outboard,
    )


def _ring_weight_shares(system: BearingSystem) -> tuple[float, dict[str, float]]:
    """Ring weight (N) and the share each outer film carries (lever rule).

    The ring is taken as a uniform annulus (centre of mass at mid-length) resting
    on its two outer films, whose load centres are the films' mid-lengths.
    """
    r_i, r_o = 0.5 * system.ring_bore, 0.5 * system.ring_outer_diameter
    volume = math.pi * (r_o**2 - r_i**2) * system.ring_length
    weight = system.ring.density * GRAVITY * volume
    z_cb = 0.5 * system.bearing(AT_ZERO).outer_length
    z_tb = system.ring_length - 0.5 * system.bearing(AT_END).outer_length
    share_tb = min(max((0.5 * system.ring_length - z_cb) / (z_tb - z_cb), 0.0), 1.0)
    return weight, {AT_END: share_tb, AT_ZERO: 1.0 - share_tb}


def _check_inputs(system: BearingSystem, conditions: OperatingConditions, settings) -> None:
    names = sorted(b.name for b in system.bearings)
    if names != sorted([AT_ZERO, AT_END]):
        raise ValueError(
            f"the THD model needs exactly the bearings 'TB' (films at the ring's z = L end) "
            f"and 'CB' (films at z = 0), got {names}"
        )
    if not isinstance(settings, THDSettings):
        raise ValueError(f"settings must be a THDSettings, got {settings!r}")
    if settings.cavitation_pressure > conditions.ambient_pressure:
        raise ValueError(
            f"THDSettings.cavitation_pressure ({settings.cavitation_pressure:g} Pa) lies above "
            f"the ambient pressure ({conditions.ambient_pressure:g} Pa) of the film ends"
        )


def _pads(system: BearingSystem, conditions: OperatingConditions) -> ThrustPadGeometry:
    """The thrust pads of both faces, spanning the ring face from bore to outside."""
    thrust = system.thrust
    return ThrustPadGeometry(
        n_pads=thrust.n_pads,
        inner_radius=0.5 * system.ring_bore,
        outer_radius=0.5 * system.ring_outer_diameter,
        pad_arc=thrust.pad_arc,
        taper_fraction=thrust.taper_fraction,
        taper_height=thrust.taper_height,
        ambient_pressure=conditions.ambient_pressure,
        supply_pressure=conditions.ambient_pressure + conditions.supply_pressure,
    )


def _bearing(
    system: BearingSystem,
    b: BearingGeometry,
    conditions: OperatingConditions,
    settings: THDSettings,
    ring: RingGrid,
    ring_share: float,
    pads: ThrustPadGeometry,
) -> BearingLayout:
    """One bearing section: its films on the ring, loads, section and plane."""
    p_cav = settings.cavitation_pressure
    zi, zo, outboard = film_starts(system, b)
    inner_grid, outer_grid = film_grids(settings, b)
    maps = theta_maps(settings.n_theta, ring.n_theta)
    inner = _film_layout(
        f"{b.name} inner",
        "bore",
        inner_template(system, b, conditions, p_cav),
        inner_grid,
        ring,
        zi,
        outboard,
        maps,
    )
    outer = _film_layout(
        f"{b.name} outer",
        "outer",
        outer_template(system, b, conditions, p_cav),
        outer_grid,
        ring,
        zo,
        outboard,
        maps,
    )
    z_cb, z_tb = section_planes(system)
    at_zero = b.name == AT_ZERO
    journal_load = b.specific_load * b.inner_length * system.shaft_diameter
    return BearingLayout(
        name=b.name,
        inner=inner,
        outer=outer,
        thrust=pads,
        face="face_min" if at_zero else "face_max",
        journal_load=journal_load,
        ring_load=journal_load + ring_share,
        shaft_temperature=conditions.shaft_temperature(b),
        section=ring.axial_cells(0.0, z_cb)
        if at_zero
        else ring.axial_cells(z_tb, system.ring_length),
        plane=z_cb if at_zero else z_tb,
        towards_main_body=1.0 if at_zero else -1.0,
    )


def build_layout(
    system: BearingSystem, conditions: OperatingConditions, settings: THDSettings
) -> THDLayout:
    """Films, thrust faces, ring grid and the maps between them (module docstring,
    :mod:`.ring_mesh`, :mod:`.transfer_maps`).

    Raises
    ------
    ValueError
        If the bearings are not ``TB`` and ``CB``, the sections overlap, or the
        cavitation pressure lies above the ambient pressure.
    """
    _check_inputs(system, conditions, settings)
    ring = RingGrid(
        inner_radius=0.5 * system.ring_bore,
        outer_radius=0.5 * system.ring_outer_diameter,
        n_r=settings.ring_radial_cells,
        n_theta=settings.ring_n_theta,
        z_edges=ring_z_edges(system, settings),
        wall_clustering=settings.ring_wall_clustering,
    )
    weight, shares = _ring_weight_shares(system)
    pads = _pads(system, conditions)
    bearings = tuple(
        _bearing(system, b, conditions, settings, ring, shares[b.name] * weight, pads)
        for b in system.bearings
    )
    bore_bathed = np.ones(ring.n_z, dtype=bool)
    outer_bathed = np.ones(ring.n_z, dtype=bool)
    for b in bearings:
        bore_bathed[b.inner.cells] = False
        outer_bathed[b.outer.cells] = False
    on_pads = pad_cover(ring.n_theta, pads)
    z_cb, z_tb = section_planes(system)
    for arr in (bore_bathed, outer_bathed, on_pads):
        arr.setflags(write=False)
    return THDLayout(
        bearings=bearings,
        ring_grid=ring,
        bore_bathed=bore_bathed,
        outer_bathed=outer_bathed,
        pads=on_pads,
        main_body=slice(ring.edge_index(z_cb), ring.edge_index(z_tb)),
        ring_weight=weight,
    )
