r"""Where every film, thrust face and bath surface lies on the ring, and the maps between grids.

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

Grids. Every film has its own finite-volume grid (:class:`FilmGrid`), by default
graded axially with its segment breaks at the film's groove edges
(:meth:`THDSettings.film_grid`); the ring grid has ``ring_theta_cells`` uniform
theta cells (the films' where None) and ``ring_main_body_cells`` uniform axial cells
in the main body. Its axial edges in the sections are either

- the union of the section's film cell edges (``ring_section_cells = None``): every
  ring surface cell then lies in one cell of the film above it, or
- its own (``ring_section_cells = n``): edges at the end face, the section plane and
  every film's start and end, and each stretch of length l between two of them cut
  into :math:`\max(1, \mathrm{round}(n\,l / L_{sec}))` uniform cells, so about n
  in a section of length :math:`L_{sec}`.

Either way a ring surface cell lies wholly under a film or wholly in the bath.

Maps (:class:`FilmLayout`). With :math:`\ell_{mk}` the axial overlap of ring cell m
(length :math:`\Delta z_m`) and film cell k (length :math:`\Delta z_k`), the
weights :math:`w_{mk} = \ell_{mk} / \Delta z_k` share out each film cell; their
columns sum to 1. Heat flows go by them (:meth:`FilmLayout.spread`: the ring cells
receive :math:`\sum_k w_{mk} Q_k`, which sums back to the film total exactly); film
fields reach a ring cell as their overlap-weighted mean
:math:`\sum_k \ell_{mk} f_k / \Delta z_m` (:meth:`FilmLayout.to_ring`); ring
fields reach a film cell as the length-weighted mean over the cell of the ring field
reconstructed linearly in each ring cell,
:math:`T_m + s_m (\bar z_{mk} - z_m)` with :math:`\bar z_{mk}` the centre of the
overlap and :math:`s_m` the central difference of the neighbouring ring cells under
the film (one-sided at the film's ends), so that a field linear in z reaches the
film exactly (:meth:`FilmLayout.to_film`); the reconstruction keeps each ring cell's
mean. On nested grids (a ring cell in one film cell) the overlap centre is the ring
cell's and the maps reduce to copying and length-weighted averaging.

Theta. The films' theta cells (uniform, periodic, one grid for all films) and the
ring's (``ring_theta_cells``, uniform, periodic, both starting at theta = 0) are
mapped alike: overlap weights :math:`w_{nj} = \ell_{nj} / \Delta\theta_f` of ring
cell n and film cell j (columns sum to 1) for heat, overlap means
:math:`\sum_j \ell_{nj} f_j / \Delta\theta_R` for film fields, and for ring fields
the mean over the film cell of :math:`T_n + s_n (\bar\theta_{nj} - \theta_n)`, the
slope :math:`s_n` the periodic central difference of ring cells n - 1 and n + 1. The
overlaps are exact (integers in units of :math:`2\pi / (n_f n_R)`), so any pair of
cell counts works, not only ring counts that divide the films'. Each map is the
product of its theta and its z map: a film field f (n_theta, n_z) reaches the ring
as :math:`S_\theta f S_z^T`, heat as :math:`W_\theta Q W_z^T`, and a ring field T
reaches the film as :math:`M_\theta^T T M_z`. The last is the film cell mean of the
ring field reconstructed in each ring cell as
:math:`T + s_\theta \delta\theta + s_z \delta z + s_{\theta z} \delta\theta\,\delta z`
(the cross slope the theta difference of the z slopes), which keeps each ring cell's
mean and passes fields linear in theta and in z, and their products, exactly (away
from the periodic seam, where a field linear in theta jumps). With the films' theta
cells (``ring_theta_cells`` None or equal to the films' count) the theta maps are the
identity and are not applied (:attr:`FilmLayout.theta_weights` None): the maps are
the axial ones alone, bit for bit those before the ring had theta cells of its own.

The thrust pads cover a share of each ring theta cell of the end faces
(:attr:`THDLayout.pads`, 1 or 0 where the pad edges lie on cell faces).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass

import numpy as np

from turborotor.bearing.film import FilmGeometry, Groove
from turborotor.bearing.ring_conduction import RingGrid
from turborotor.bearing.thd.grooves import land_fraction
from turborotor.bearing.thrust import ThrustPadGeometry
from turborotor.model.bearing import BearingGeometry, BearingSystem, OperatingConditions
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings

__all__ = ["GRAVITY", "BearingLayout", "FilmLayout", "THDLayout", "area_mean", "build_layout"]

#: Standard gravity, m/s^2 (the static load acts along -y).
GRAVITY = 9.80665
#: The bearing whose films start at the z = 0 face of the ring, and the other one.
_AT_ZERO, _AT_END = "CB", "TB"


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
        cell n, film theta cell j; module docstring); None where the ring has the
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


def _film_weights(grid: RingGrid, z_start: float, length: float, faces: np.ndarray) -> tuple:
    """Ring cells under a film and the three maps between them (module docstring).

    ``faces`` are the film's z-faces in its own frame (n_z + 1, from 0 to ``length``;
    uniform or graded). Returns ``(cells, weights, means, shares)``, see
    :class:`FilmLayout`.
    """
    cells = grid.axial_cells(z_start, z_start + length)
    lo, hi = grid.z_edges[cells.start : cells.stop], grid.z_edges[cells.start + 1 : cells.stop + 1]
    dz_ring = grid.dz[cells]
    film_lo = z_start + faces[:-1]
    film_hi = z_start + faces[1:]
    dz_film = np.diff(faces)[None, :]
    tol = 1e-9 * (grid.z_edges[-1] - grid.z_edges[0])
    overlap = np.minimum(hi[:, None], film_hi[None, :]) - np.maximum(lo[:, None], film_lo[None, :])
    overlap = np.where(overlap > tol, overlap, 0.0)
    # a ring cell inside one film cell covers its own length of it (exactly)
    inside = (lo[:, None] >= film_lo[None, :] - tol) & (hi[:, None] <= film_hi[None, :] + tol)
    overlap = np.where(inside, dz_ring[:, None], overlap)
    shares = overlap / np.sum(overlap, axis=1, keepdims=True)
    if np.all(np.any(inside, axis=1)):
        # nested grids: film cells hold whole ring cells, the mean needs no reconstruction
        weights = overlap / dz_film
        means = weights
    else:
        weights = overlap / np.sum(overlap, axis=0, keepdims=True)
        centre = 0.5 * (
            np.minimum(hi[:, None], film_hi[None, :]) + np.maximum(lo[:, None], film_lo[None, :])
        )
        offset = np.where(overlap > 0, centre - grid.z[cells][:, None], 0.0)
        offset[inside] = 0.0
        means = weights + _slopes(grid.z[cells]).T @ (weights * offset)
    for a in (weights, means, shares):
        a.setflags(write=False)
    return cells, weights, means, shares


def _slopes(z: np.ndarray) -> np.ndarray:
    """Matrix D with ``D @ T`` the axial gradient of a cell field T at the centres ``z``.

    Central differences (exact for linear fields on any spacing), one-sided at the ends;
    zero for a single cell.
    """
    n = z.size
    d = np.zeros((n, n))
    if n < 2:
        return d
    left = np.r_[0, np.arange(n - 1)]
    right = np.r_[np.arange(1, n), n - 1]
    step = 1.0 / (z[right] - z[left])
    d[np.arange(n), right] += step
    d[np.arange(n), left] -= step
    return d


def _periodic_slopes(n: int) -> np.ndarray:
    """Matrix D with ``D @ T`` the theta gradient (per rad) of a field of n uniform,
    periodic cells: central differences, zero for one or two cells."""
    d = np.zeros((n, n))
    step = 1.0 / (2.0 * (2.0 * math.pi / n))
    rows = np.arange(n)
    d[rows, (rows + 1) % n] += step
    d[rows, (rows - 1) % n] -= step
    return d


def _theta_maps(n_film: int, n_ring: int) -> tuple | None:
    r"""Theta weights, means and shares (n_ring, n_film) between uniform periodic grids
    of ``n_film`` film cells and ``n_ring`` ring cells (module docstring); None where
    the grids are one.

    In units of :math:`2\pi / (n_f n_R)` film cell j spans [j n_R, (j + 1) n_R] and ring
    cell n [n n_f, (n + 1) n_f]: the overlaps are integers, exact.
    """
    if n_film == n_ring:
        return None
    ring, film = np.arange(n_ring)[:, None], np.arange(n_film)[None, :]
    lo = np.maximum(ring * n_film, film * n_ring)
    hi = np.minimum((ring + 1) * n_film, (film + 1) * n_ring)
    overlap = np.maximum(hi - lo, 0)
    weights = overlap / n_ring
    shares = overlap / n_film
    unit = 2.0 * math.pi / (n_film * n_ring)
    offset = np.where(overlap > 0, 0.5 * (lo + hi) - (ring + 0.5) * n_film, 0) * unit
    means = weights + _periodic_slopes(n_ring).T @ (weights * offset)
    for a in (weights, means, shares):
        a.setflags(write=False)
    return weights, means, shares


def _pad_cover(n_theta: int, pads: ThrustPadGeometry) -> np.ndarray:
    """Share of each of ``n_theta`` uniform theta cells under a pad (pad k from
    k 2 pi / n_pads over ``pad_arc``); shares within 1e-9 of 0 or 1 are taken as such."""
    step = 2.0 * math.pi / n_theta
    lo = np.arange(n_theta) * step
    starts = np.arange(pads.n_pads) * (2.0 * math.pi / pads.n_pads)
    covered = np.minimum(lo[:, None] + step, starts[None, :] + pads.pad_arc) - np.maximum(
        lo[:, None], starts[None, :]
    )
    cover = np.sum(np.maximum(covered, 0.0), axis=1) / step
    cover[cover < 1e-9] = 0.0
    cover[cover > 1.0 - 1e-9] = 1.0
    return cover


def _groove(theta: tuple[float, float], z: tuple[float, float], pressure: float) -> Groove:
    """A groove where the bearing geometry draws it, its edges anywhere between cells.

    The film solver puts the held pressure at the true edges
    (:func:`~turborotor.bearing.film.problem.groove_edge_ratios`).
    """
    return Groove(
        theta_start=theta[0], theta_end=theta[1], z_start=z[0], z_end=z[1], pressure=pressure
    )


def _inner_template(
    system: BearingSystem,
    b: BearingGeometry,
    conditions: OperatingConditions,
    p_cav: float,
) -> FilmGeometry:
    length = b.inner_length
    supply = conditions.ambient_pressure + conditions.supply_pressure
    z = _centred(b.inner_groove_length, length)
    half = 0.5 * b.inner_groove_width
    grooves = tuple(
        _groove((centre - half, centre + half), z, supply)
        for centre in (
            b.inner_groove_offset + k * 2 * math.pi / b.inner_grooves
            for k in range(b.inner_grooves)
        )
    )
    return FilmGeometry(
        radius=0.5 * system.shaft_diameter,
        length=length,
        clearance=system.inner_clearance,
        grooves=grooves,
        ambient_pressure=conditions.ambient_pressure,
        cavitation_pressure=p_cav,
    )


def _centred(fraction: float, length: float) -> tuple[float, float]:
    """Axial extent of a groove covering ``fraction`` of a film, centred on it, m."""
    return 0.5 * (1.0 - fraction) * length, 0.5 * (1.0 + fraction) * length


def _outer_template(
    system: BearingSystem,
    b: BearingGeometry,
    conditions: OperatingConditions,
    p_cav: float,
) -> FilmGeometry:
    length = b.outer_length
    grooves = ()
    if b.outer_groove_extent > 0:
        half = 0.5 * b.outer_groove_extent
        z = _centred(b.outer_groove_length, length)
        supply = conditions.ambient_pressure + conditions.supply_pressure
        theta = (b.outer_groove_center - half, b.outer_groove_center + half)
        grooves = (_groove(theta, z, supply),)
    return FilmGeometry(
        radius=0.5 * system.ring_outer_diameter,
        length=length,
        clearance=system.outer_clearance,
        grooves=grooves,
        ambient_pressure=conditions.ambient_pressure,
        cavitation_pressure=p_cav,
    )


def _film_starts(system: BearingSystem, b: BearingGeometry) -> tuple[float, float, str]:
    """Ring-frame z of the inner and outer films' local z = 0, and their outboard end."""
    if b.name == _AT_ZERO:
        return 0.0, 0.0, "start"
    return system.ring_length - b.inner_length, system.ring_length - b.outer_length, "end"


def _section_planes(system: BearingSystem) -> tuple[float, float]:
    """z of the CB and TB section planes (see the module docstring), m."""
    cb, tb = system.bearing(_AT_ZERO), system.bearing(_AT_END)
    z_cb = max(cb.inner_length, cb.outer_length)
    z_tb = system.ring_length - max(tb.inner_length, tb.outer_length)
    if z_tb < z_cb:
        raise ValueError(
            f"the CB section (to z = {z_cb * 1e3:g} mm) and the TB section (from z = "
            f"{z_tb * 1e3:g} mm) overlap: ring_length ({system.ring_length * 1e3:g} mm) is "
            f"shorter than the longer films of both bearings together"
        )
    return z_cb, z_tb


def _merged(z: np.ndarray, length: float) -> np.ndarray:
    """Sorted edges, those that coincide up to round-off (1e-9 of the ring) as one."""
    z = np.sort(z)
    keep = np.concatenate([[True], np.diff(z) > 1e-9 * length])
    z = z[keep]
    z[0], z[-1] = 0.0, length
    return z


def _section_edges(fixed: np.ndarray, n: int, tol: float) -> np.ndarray:
    """Edges of a section with the edges ``fixed`` (its ends, film ends) and about n cells.

    Each stretch between two fixed edges (those closer than ``tol`` taken as one) takes
    max(1, round(n l / L_sec)) uniform cells.
    """
    fixed = np.sort(fixed)
    fixed = fixed[np.concatenate([[True], np.diff(fixed) > tol])]
    span = fixed[-1] - fixed[0]
    parts = [fixed]
    for a, b in itertools.pairwise(fixed):
        k = max(1, round(n * (b - a) / span))
        parts.append(np.linspace(a, b, k + 1)[1:-1])
    return np.concatenate(parts)


def _film_grids(settings: THDSettings, b: BearingGeometry) -> tuple[FilmGrid, FilmGrid]:
    """The inner and outer film grids of a bearing, graded at its own groove edges."""
    return (
        settings.film_grid("inner", b.inner_groove_length),
        settings.film_grid("outer", b.outer_groove_length),
    )


def _z_edges(system: BearingSystem, settings: THDSettings) -> np.ndarray:
    """Axial ring edges: sections (module docstring), section planes, main body cells."""
    length = system.ring_length
    z_cb, z_tb = _section_planes(system)
    edges = [np.array([0.0, z_cb, z_tb, length])]
    n = settings.ring_section_cells
    for b in system.bearings:
        zi, zo, _ = _film_starts(system, b)
        if n is None:
            inner, outer = _film_grids(settings, b)
            edges.append(zi + inner.z_faces(b.inner_length))
            edges.append(zo + outer.z_faces(b.outer_length))
            continue
        ends = [zi, zi + b.inner_length, zo, zo + b.outer_length]
        section = (0.0, z_cb) if b.name == _AT_ZERO else (z_tb, length)
        fixed = np.clip(np.array([*section, *ends]), *section)
        edges.append(_section_edges(fixed, n, 1e-9 * length))
    if z_tb > z_cb:
        edges.append(np.linspace(z_cb, z_tb, settings.ring_main_body_cells + 1))
    return _merged(np.concatenate(edges), length)


def _film_layout(
    label: str,
    surface: str,
    template: FilmGeometry,
    grid: FilmGrid,
    ring: RingGrid,
    z_start: float,
    outboard: str,
    theta_maps: tuple | None,
) -> FilmLayout:
    cells, weights, means, shares = _film_weights(
        ring, z_start, template.length, grid.z_faces(template.length)
    )
    land = land_fraction(template, grid)
    land.setflags(write=False)
    theta_weights, theta_means, theta_shares = theta_maps or (None, None, None)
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
    z_cb = 0.5 * system.bearing(_AT_ZERO).outer_length
    z_tb = system.ring_length - 0.5 * system.bearing(_AT_END).outer_length
    share_tb = min(max((0.5 * system.ring_length - z_cb) / (z_tb - z_cb), 0.0), 1.0)
    return weight, {_AT_END: share_tb, _AT_ZERO: 1.0 - share_tb}


def _check_inputs(system: BearingSystem, conditions: OperatingConditions, settings) -> None:
    names = sorted(b.name for b in system.bearings)
    if names != sorted([_AT_ZERO, _AT_END]):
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
    zi, zo, outboard = _film_starts(system, b)
    inner_grid, outer_grid = _film_grids(settings, b)
    theta_maps = _theta_maps(settings.n_theta, ring.n_theta)
    inner = _film_layout(
        f"{b.name} inner",
        "bore",
        _inner_template(system, b, conditions, p_cav),
        inner_grid,
        ring,
        zi,
        outboard,
        theta_maps,
    )
    outer = _film_layout(
        f"{b.name} outer",
        "outer",
        _outer_template(system, b, conditions, p_cav),
        outer_grid,
        ring,
        zo,
        outboard,
        theta_maps,
    )
    z_cb, z_tb = _section_planes(system)
    at_zero = b.name == _AT_ZERO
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
    """Films, thrust faces, ring grid and the maps between them (module docstring).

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
        z_edges=_z_edges(system, settings),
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
    on_pads = _pad_cover(ring.n_theta, pads)
    z_cb, z_tb = _section_planes(system)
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
