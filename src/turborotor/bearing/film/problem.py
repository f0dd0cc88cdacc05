"""Build the constant arrays of the compiled kernels from typed inputs.

Everything checked here is checked once per film and operating point; the kernels
then run without validation.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from turborotor.bearing.film.geometry import FilmGeometry, Groove, groove_map
from turborotor.bearing.film.reynolds import FilmProblem
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["build_problem", "check_viscosity", "groove_edge_ratios", "pressure_scale"]

_TWO_PI = 2.0 * math.pi
#: smallest ratio s / d of a groove edge face: an edge closer than this to a land cell's
#: centre is taken at 0.05 d from it (the face conductance at most 20 times the
#: centre-to-centre one, so the Newton matrix stays well scaled; the edge then moves
#: by less than 0.05 d)
MIN_EDGE_RATIO = 0.05
# ratios within this of 1 are 1: an edge on a centre (up to round-off) keeps the
# centre-to-centre conductance exactly
_ON_CENTRE = 1e-9


def check_viscosity(viscosity: float | np.ndarray, grid: FilmGrid) -> np.ndarray:
    """Viscosity as a (n_theta, n_z) field, Pa s; ``ValueError`` naming the problem."""
    mu = np.asarray(viscosity, dtype=float)
    if mu.ndim == 0:
        mu = np.full(grid.shape, float(mu))
    if mu.shape != grid.shape:
        raise ValueError(
            f"viscosity must be a scalar or a {grid.shape} field, got shape {mu.shape}"
        )
    if not np.all(np.isfinite(mu)) or np.any(mu <= 0):
        raise ValueError(f"viscosity must be finite and > 0 Pa s everywhere (min {mu.min():g})")
    return mu


def _check_speed(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def pressure_scale(
    geometry: FilmGeometry, mu: np.ndarray, u_mean: float, squeeze_speed: float
) -> float:
    r"""Scale ``P_s`` of the universal variable, Pa.

    .. math::

        P_s = \max\left(\frac{6 \bar\mu |U_m| R}{c^2} \frac{\lambda^2}{1 + \lambda^2},
                          \frac{12 \bar\mu |\dot e| R^2}{c^3} \frac{\lambda^2}{1 + \lambda^2},
                          \max(p_{groove}, p_{end}) - p_{cav}, 1\,\mathrm{Pa}\right),
        \qquad \lambda = L / D,

    the orders of the wedge, squeeze and supply pressures (the factor in
    ``lambda`` bridges the long-bearing scale and the short-bearing one, which is
    smaller by ``(L/D)^2``). It fixes the units of the Newton residual: the
    tolerance is relative to it.
    """
    mu_bar = float(np.mean(mu))
    c, r = geometry.clearance, geometry.radius
    aspect = (geometry.length / (2 * r)) ** 2
    leakage = aspect / (1 + aspect)
    wedge = 6.0 * mu_bar * abs(u_mean) * r / c**2 * leakage
    squeeze = 12.0 * mu_bar * abs(squeeze_speed) * r**2 / c**3 * leakage
    held = [g.pressure for g in geometry.grooves] + list(geometry.end_pressures)
    supply = max(held) - geometry.cavitation_pressure
    return max(wedge, squeeze, supply, 1.0)


def _check_supply(geometry: FilmGeometry, cavitation: Cavitation) -> None:
    """A mass-conserving film needs oil: a groove or an end above cavitation pressure.

    Without either, every state with ``p = p_cav`` and ``vartheta h`` constant along
    the flow balances mass: the content is not determined (physically the film
    starves), so the request is refused rather than answered arbitrarily.
    """
    if cavitation is not Cavitation.JFO or geometry.grooves:
        return
    if max(geometry.end_pressures) <= geometry.cavitation_pressure:
        raise ValueError(
            "cavitation=JFO needs an oil supply: FilmGeometry.grooves, or an end pressure "
            "above cavitation_pressure; without one the film content is undetermined"
        )


def _contains_theta_centre(groove: Groove, grid: FilmGrid) -> bool:
    """Whether a cell centre lies inside the groove's angular extent (not a narrow region)."""
    offset = (grid.theta() - groove.theta_start) % _TWO_PI
    slack = 1e-9 * grid.d_theta
    return bool(np.any((offset <= groove.width + slack) | (offset >= _TWO_PI - slack)))


def _contains_z_centre(groove: Groove, grid: FilmGrid, length: float) -> bool:
    """Whether a cell centre lies inside the groove's axial extent (not a narrow region)."""
    z = grid.z(length)
    slack = 1e-9 * grid.dz(length)
    return bool(np.any((z >= groove.z_start - slack) & (z <= groove.z_end + slack)))


def _ratio(s: np.ndarray, d: float | np.ndarray) -> np.ndarray:
    ratio = np.clip(s / d, MIN_EDGE_RATIO, 1.0)
    return np.where(ratio > 1.0 - _ON_CENTRE, 1.0, ratio)


def groove_edge_ratios(
    geometry: FilmGeometry, grid: FilmGrid, owner: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    r"""Where each groove edge lies between a groove cell and its land neighbour.

    A groove cell (its centre inside the groove) holds the groove pressure; the
    groove's true edge lies between that centre and the centre of the land cell
    beside it, at the distance ``s`` from the land centre, ``0 < s <= d`` with ``d``
    the centre-to-centre distance (``R dtheta``, or ``(dz_{k-1} + dz_k) / 2`` across
    z-face ``k``, see :meth:`~.grid.FilmGrid.z_face_distances`). The Poiseuille flow
    through the face is that of the land between the land centre and the edge,

    .. math:: q = -\frac{h_f^3}{12 \mu_f} \frac{p_{land} - p_{groove}}{s}
                = -\frac{h_f^3}{12 \mu_f (s/d)} \frac{p_{land} - p_{groove}}{d},

    so the edge lies anywhere and land lengths converge at second order whatever
    the grid. ``s / d`` is clamped from below at :data:`MIN_EDGE_RATIO` (0.05). A
    region too narrow to contain a cell centre in a direction (a line, a small
    hole, see :class:`~.geometry.Groove`) keeps ``s = d`` in that direction.

    Returns
    -------
    r_theta : ndarray, shape (n_theta, n_z)
        ``s / d`` of the theta-face ``j - 1/2`` of cell ``j`` (1 away from groove edges).
    r_z : ndarray, shape (n_theta, n_z + 1)
        ``s / d`` of the z-face ``k - 1/2`` of cell ``k`` (1 away from groove edges and
        at the film ends).
    """
    if owner is None:
        owner = groove_map(geometry, grid)
    return _edge_ratios(geometry.grooves, geometry.radius, geometry.length, grid, owner)


def _edge_ratios(grooves, radius, length, grid, owner):
    """:func:`groove_edge_ratios` kept per (grooves, radius, length, grid): every film
    solve of an equilibrium search asks for them (``owner`` follows from the key)."""
    key = (grooves, radius, length, grid)
    if key not in _RATIOS:
        if len(_RATIOS) >= 64:
            _RATIOS.pop(next(iter(_RATIOS)))
        ratios = _compute_edge_ratios(grooves, radius, length, grid, owner)
        for arr in ratios:
            arr.setflags(write=False)
        _RATIOS[key] = ratios
    return _RATIOS[key]


_RATIOS: dict = {}


def _compute_edge_ratios(grooves, radius, length, grid, owner):
    n, m = grid.shape
    r_theta = np.ones((n, m))
    r_z = np.ones((n, m + 1))
    theta = grid.theta()[:, None] * np.ones((1, m))
    z = np.ones((n, 1)) * grid.z(length)[None, :]
    d_th = radius * grid.d_theta
    d_z = grid.z_face_distances(length)[None, 1:-1] * np.ones((n, 1))  # interior faces
    west = np.roll(owner, 1, axis=0)  # owner of cell j - 1, across face j - 1/2
    for i, g in enumerate(grooves):
        if g.width < _TWO_PI and _contains_theta_centre(g, grid):
            # groove before the face, land cell j after it: s from theta_end to theta_j
            after = (west == i) & (owner < 0)
            s = ((theta - (g.theta_start + g.width)) % _TWO_PI) * radius
            r_theta[after] = _ratio(s[after], d_th)
            # land cell j - 1 before the face, groove cell j after it
            before = (owner == i) & (west < 0)
            s_w = ((g.theta_start - np.roll(theta, 1, axis=0)) % _TWO_PI) * radius
            r_theta[before] = _ratio(s_w[before], d_th)
        if m > 1 and _contains_z_centre(g, grid, length):
            lo, hi = owner[:, :-1], owner[:, 1:]  # the cells k - 1 and k of faces 1..m-1
            inner = r_z[:, 1:-1]
            above = (lo == i) & (hi < 0)
            inner[above] = _ratio((z[:, 1:] - g.z_end)[above], d_z[above])
            below = (hi == i) & (lo < 0)
            inner[below] = _ratio((g.z_start - z[:, :-1])[below], d_z[below])
    return r_theta, r_z


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _face_means(c: np.ndarray, mu: np.ndarray) -> tuple[np.ndarray, ...]:
    """Clearance (arithmetic) and viscosity (harmonic) means at theta- and z-faces.

    Theta-face ``j`` lies between cells ``j - 1`` (periodic) and ``j``; the z-faces
    ``0`` and ``m`` (the film ends) take the end cell's values.
    """
    n, m = c.shape
    c_thf = np.empty((n, m))
    mu_thf = np.empty((n, m))
    c_zf = np.empty((n, m + 1))
    mu_zf = np.empty((n, m + 1))
    for j in range(n):
        w = (j - 1) % n
        for k in range(m):
            c_thf[j, k] = 0.5 * (c[j, k] + c[w, k])
            mu_thf[j, k] = 2.0 * mu[j, k] * mu[w, k] / (mu[j, k] + mu[w, k])
        c_zf[j, 0], mu_zf[j, 0] = c[j, 0], mu[j, 0]
        for k in range(1, m):
            c_zf[j, k] = 0.5 * (c[j, k] + c[j, k - 1])
            mu_zf[j, k] = 2.0 * mu[j, k] * mu[j, k - 1] / (mu[j, k] + mu[j, k - 1])
        c_zf[j, m], mu_zf[j, m] = c[j, m - 1], mu[j, m - 1]
    return c_thf, c_zf, mu_thf, mu_zf


def build_problem(
    geometry: FilmGeometry,
    grid: FilmGrid,
    *,
    viscosity: float | np.ndarray,
    omega_journal: float,
    omega_bearing: float,
    cavitation: Cavitation,
    squeeze_speed: float = 0.0,
) -> tuple[FilmProblem, np.ndarray]:
    """The kernel data of a film, and its groove map (see :func:`~.geometry.groove_map`)."""
    if not isinstance(grid, FilmGrid):
        raise ValueError(f"grid must be a FilmGrid, got {grid!r}")
    if not isinstance(cavitation, Cavitation):
        raise ValueError(f"cavitation must be a Cavitation member, got {cavitation!r}")
    omega_journal = _check_speed("omega_journal", omega_journal)
    omega_bearing = _check_speed("omega_bearing", omega_bearing)
    mu = check_viscosity(viscosity, grid)
    _check_supply(geometry, cavitation)
    c = geometry.clearance_cells(grid)
    owner = groove_map(geometry, grid)
    r = geometry.radius
    u_mean = 0.5 * r * (omega_journal + omega_bearing)
    p_s = pressure_scale(geometry, mu, u_mean, squeeze_speed)
    p_cav = geometry.cavitation_pressure
    u_fixed = np.zeros(grid.shape)
    for i, groove in enumerate(geometry.grooves):
        u_fixed[owner == i] = (groove.pressure - p_cav) / p_s
    c_thf, c_zf, mu_thf, mu_zf = _face_means(c, mu)
    # the groove's held pressure acts at its true edge: on a face between a groove
    # cell and a land cell the conductance is g d / s, i.e. mu_f scaled by s / d
    # (mu_thf, mu_zf enter only the Poiseuille conductances h_f^3 / (12 mu_f))
    r_theta, r_z = groove_edge_ratios(geometry, grid, owner)
    mu_thf = mu_thf * r_theta
    mu_zf = mu_zf * r_z
    theta, faces = grid.theta(), grid.theta_faces()
    problem = FilmProblem(
        radius=r,
        d_theta=grid.d_theta,
        dz=grid.dz(geometry.length),
        dz_f=grid.z_face_distances(geometry.length),
        cos_c=np.cos(theta),
        sin_c=np.sin(theta),
        cos_f=np.cos(faces),
        sin_f=np.sin(faces),
        c_cell=np.ascontiguousarray(c),
        c_thf=c_thf,
        c_zf=c_zf,
        mu_cell=np.ascontiguousarray(mu),
        mu_thf=mu_thf,
        mu_zf=mu_zf,
        groove=owner,
        u_fixed=u_fixed,
        u_end=np.array([(p - p_cav) / p_s for p in geometry.end_pressures]),
        u_mean=u_mean,
        u_rel=r * (omega_journal - omega_bearing),
        model=cavitation.value,
        p_scale=p_s,
        p_cav=p_cav,
        r_thf=np.asarray(r_theta),
        r_zf=np.asarray(r_z),
    )
    return problem, owner
