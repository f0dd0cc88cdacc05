r"""Steady 3-D heat conduction in the bearing ring, with convective (Robin) surfaces.

The ring is the annulus :math:`R_i \le r \le R_o`, :math:`0 \le \theta < 2\pi`
(periodic), :math:`z_{min} \le z \le z_{max}`. It stores no heat, so its
temperature solves (spec page 02, "Ring heat conduction")

.. math::

    \frac{1}{r}\frac{\partial}{\partial r}\left(\kappa r
    \frac{\partial T}{\partial r}\right)
    + \frac{1}{r^2}\frac{\partial}{\partial \theta}\left(\kappa
    \frac{\partial T}{\partial \theta}\right)
    + \frac{\partial}{\partial z}\left(\kappa \frac{\partial T}{\partial z}\right) = 0,

with, on each of the four surfaces (bore, outside, the two end faces) and per
boundary face, the heat flux into the ring

.. math::

    \kappa \frac{\partial T}{\partial n} = H\,(T_f - T_w),

:math:`n` the outward normal, :math:`T_w` the surface temperature, :math:`T_f` the
fluid (film, thrust film or bath) temperature and :math:`H \ge 0` the convection
coefficient: :math:`H = 0` insulates (a cavitated film), :math:`H = \infty` fixes
:math:`T_w = T_f`.

Discretisation: cell-centred finite volumes with two-point fluxes. Radial and
circumferential conductances are those of exact cylindrical shells,

.. math::

    G_r = \frac{\kappa\,\Delta\theta\,\Delta z}{\ln(r_{i+1}/r_i)},\qquad
    G_\theta = \frac{\kappa\,\Delta z\,\ln(r_{i+1/2}/r_{i-1/2})}{\Delta\theta},

so that purely radial (:math:`a + b \ln r`) and purely circumferential
(:math:`a + b\theta`) conduction are reproduced exactly, and the half cell between
a cell centre and a boundary face is a conductance in series with the film's
:math:`H A` (the boundary temperature is eliminated, not guessed). The scheme is
second-order accurate in the cell temperatures, the surface temperatures and the
heat flows on smoothly graded grids and on grids refined by bisection [1]_; the
tests measure the order.

The matrix depends on the grid, :math:`\kappa` and the :math:`H` only; it is
symmetric positive definite and is factorised once by
:func:`factorize_ring_conduction`; each :meth:`RingConductionOperator.solve`
for new fluid temperatures is then one pair of triangular solves.

References
----------
.. [1] T. A. Manteuffel and A. B. White, "The numerical solution of second-order
   boundary value problems on nonuniform meshes", Math. Comp. 47 (1986) 511-535
   (supraconvergence of cell-centred schemes).
.. [2] S. V. Patankar, *Numerical Heat Transfer and Fluid Flow*, Hemisphere, 1980,
   ch. 4 (control volumes, series resistances at boundaries).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from turborotor.bearing.thermal.ring_grid import SURFACES, RingGrid, frozen_array
from turborotor.bearing.thermal.ring_temperature import RingTemperature
from turborotor.model._validate import require_positive

__all__ = [
    "Convection",
    "RingConductionOperator",
    "factorize_ring_conduction",
    "solve_ring_conduction",
]


@dataclass(frozen=True, slots=True, kw_only=True)
class Convection:
    """A convective boundary condition on one ring surface.

    Parameters
    ----------
    h : float or array_like
        Convection coefficient H, W/(m^2 K), >= 0 (``inf`` for a fixed surface
        temperature). Broadcast to the surface's faces: (n_theta, n_z) for the
        bore and the outside, (n_r, n_theta) for the end faces.
    fluid_temperature : float or array_like
        T_f, degC, broadcast likewise; ignored (may be NaN) where H = 0.
    """

    h: np.ndarray | float
    fluid_temperature: np.ndarray | float

    def __post_init__(self) -> None:
        object.__setattr__(self, "h", frozen_array(self.h))
        object.__setattr__(self, "fluid_temperature", frozen_array(self.fluid_temperature))


def _on_surface(grid: RingGrid, surface: str, value, what: str) -> np.ndarray:
    """``value`` broadcast to the faces of ``surface``, or a ValueError naming both."""
    shape = (grid.n_theta, grid.n_z) if surface in ("bore", "outer") else (grid.n_r, grid.n_theta)
    try:
        return np.broadcast_to(np.asarray(value, dtype=float), shape)
    except ValueError:
        raise ValueError(
            f"{surface}: {what} has shape {np.shape(value)}, which does not broadcast to {shape}"
        ) from None


def _checked_h(grid: RingGrid, surface: str, h) -> np.ndarray:
    arr = _on_surface(grid, surface, h, "h")
    if np.any(np.isnan(arr)) or np.any(arr < 0):
        raise ValueError(f"{surface}: h must be >= 0 (inf allowed) everywhere, no NaN")
    return frozen_array(arr)


def _checked_fluid(grid: RingGrid, surface: str, t_f, h: np.ndarray) -> np.ndarray:
    arr = _on_surface(grid, surface, t_f, "fluid temperature")
    active = h > 0
    if not np.all(np.isfinite(arr[active])):
        raise ValueError(f"{surface}: fluid temperature must be finite where h > 0")
    return np.where(active, arr, 0.0)


def _cell_index(grid: RingGrid) -> np.ndarray:
    return np.arange(grid.n_r * grid.n_theta * grid.n_z).reshape(grid.shape)


def _interior_links(grid: RingGrid, kappa: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell pairs (a, b) and conductances G (W/K) of every interior face."""
    idx = _cell_index(grid)
    r_c, r_e, dz, dth = grid.r, grid.r_edges, grid.dz, grid.dtheta
    a, b, g = [], [], []
    # radial faces: exact shell conductance between neighbouring centres
    g_r = kappa * dth * dz[None, :] / np.log(r_c[1:] / r_c[:-1])[:, None]
    a.append(idx[:-1].ravel())
    b.append(idx[1:].ravel())
    g.append(np.broadcast_to(g_r[:, None, :], (grid.n_r - 1, grid.n_theta, grid.n_z)).ravel())
    # circumferential faces, periodic: cell j joins cell j+1 (mod n_theta)
    if grid.n_theta > 1:
        g_t = kappa * dz[None, :] * np.log(r_e[1:] / r_e[:-1])[:, None] / dth
        a.append(idx.ravel())
        b.append(np.roll(idx, -1, axis=1).ravel())
        g.append(np.broadcast_to(g_t[:, None, :], grid.shape).ravel())
    # axial faces
    g_z = kappa * grid.face_area[:, None] / np.diff(grid.z)[None, :]
    a.append(idx[:, :, :-1].ravel())
    b.append(idx[:, :, 1:].ravel())
    g.append(np.broadcast_to(g_z[:, None, :], (grid.n_r, grid.n_theta, grid.n_z - 1)).ravel())
    return np.concatenate(a), np.concatenate(b), np.concatenate(g)


def _half_cells(grid: RingGrid, kappa: float) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per surface (``SURFACES`` order): adjacent cells, face areas (m^2), half-cell G (W/K).

    Each array has the surface's face shape.
    """
    idx = _cell_index(grid)
    r_c, r_e, dz, dth = grid.r, grid.r_edges, grid.dz, grid.dtheta
    ones_t = np.ones((grid.n_theta, 1))
    bore_a = r_e[0] * dth * dz[None, :] * ones_t
    outer_a = r_e[-1] * dth * dz[None, :] * ones_t
    bore_k = kappa * dth * dz[None, :] * ones_t / math.log(r_c[0] / r_e[0])
    outer_k = kappa * dth * dz[None, :] * ones_t / math.log(r_e[-1] / r_c[-1])
    face_a = grid.face_area[:, None] * np.ones((1, grid.n_theta))
    z_c, z_e = grid.z, grid.z_edges
    return [
        (idx[0], bore_a, bore_k),
        (idx[-1], outer_a, outer_k),
        (idx[:, :, 0], face_a, kappa * face_a / (z_c[0] - z_e[0])),
        (idx[:, :, -1], face_a, kappa * face_a / (z_e[-1] - z_c[-1])),
    ]


def _series(h: np.ndarray, area: np.ndarray, k_half: np.ndarray) -> np.ndarray:
    r"""Conductance of the film (H A) in series with the half cell, W/K.

    .. math:: G = \frac{H A K}{H A + K}, \qquad G(H{=}0) = 0,\quad G(H{=}\infty) = K.
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        g = h * area * k_half / (h * area + k_half)
    return np.where(np.isinf(h), k_half, np.where(h > 0, g, 0.0))


@dataclass(frozen=True, slots=True, kw_only=True)
class RingConductionOperator:
    """The factorised conduction matrix of one grid, conductivity and set of H.

    Build it with :func:`factorize_ring_conduction`; reuse it with :meth:`solve`
    while the H stay the same (only the fluid temperatures change).

    Attributes
    ----------
    grid : RingGrid
    conductivity : float
        kappa, W/(m K).
    h_bore, h_outer : ndarray, shape (n_theta, n_z)
        H on the bore and the outside, W/(m^2 K).
    h_face_min, h_face_max : ndarray, shape (n_r, n_theta)
        H on the end faces, W/(m^2 K).
    """

    grid: RingGrid
    conductivity: float
    h_bore: np.ndarray
    h_outer: np.ndarray
    h_face_min: np.ndarray
    h_face_max: np.ndarray
    #: per surface (in ``SURFACES`` order): adjacent cells, half-cell and boundary conductances
    _cells: tuple[np.ndarray, ...] = field(repr=False)
    _k_half: tuple[np.ndarray, ...] = field(repr=False)
    _g: tuple[np.ndarray, ...] = field(repr=False)
    _matrix: sp.csc_matrix = field(repr=False)
    _lu: spla.SuperLU = field(repr=False)

    def same_h(self, *, bore, outer, face_min, face_max) -> bool:
        """True if these H equal the factorised ones, so that :meth:`solve` applies."""
        own = (self.h_bore, self.h_outer, self.h_face_min, self.h_face_max)
        given = (bore, outer, face_min, face_max)
        return all(
            np.array_equal(np.broadcast_to(np.asarray(g, dtype=float), h.shape), h)
            for g, h in zip(given, own, strict=True)
        )

    def solve(self, *, bore, outer, face_min, face_max) -> RingTemperature:
        """Ring temperatures for new fluid temperatures T_f (degC) on each surface.

        Parameters
        ----------
        bore, outer : float or array_like, shape (n_theta, n_z)
            T_f at the bore and the outside surface.
        face_min, face_max : float or array_like, shape (n_r, n_theta)
            T_f at the end faces z = z_min and z = z_max.

        Returns
        -------
        RingTemperature
        """
        own_h = (self.h_bore, self.h_outer, self.h_face_min, self.h_face_max)
        given = (bore, outer, face_min, face_max)
        t_f = [
            _checked_fluid(self.grid, s, t, h)
            for s, t, h in zip(SURFACES, given, own_h, strict=True)
        ]
        n_cells = self._matrix.shape[0]
        rhs = np.zeros(n_cells)
        for cells, g, t in zip(self._cells, self._g, t_f, strict=True):
            rhs += np.bincount(cells.ravel(), (g * t).ravel(), n_cells)
        t = self._lu.solve(rhs)
        scale = max(float(np.max(np.abs(rhs))), np.finfo(float).tiny)
        residual = float(np.max(np.abs(self._matrix @ t - rhs))) / scale
        q = [g * (tf - t[c]) for c, g, tf in zip(self._cells, self._g, t_f, strict=True)]
        # the wall sits behind the half cell: T_w = T_c + Q / K_half (exact for H = 0 and inf)
        t_w = [t[c] + qs / k for c, qs, k in zip(self._cells, q, self._k_half, strict=True)]
        return RingTemperature(
            grid=self.grid,
            conductivity=self.conductivity,
            temperature=t.reshape(self.grid.shape),
            bore_temperature=t_w[0],
            outer_temperature=t_w[1],
            face_min_temperature=t_w[2],
            face_max_temperature=t_w[3],
            bore_heat=q[0],
            outer_heat=q[1],
            face_min_heat=q[2],
            face_max_heat=q[3],
            solver_residual=residual,
        )


def factorize_ring_conduction(
    grid: RingGrid,
    conductivity: float,
    *,
    bore: np.ndarray | float,
    outer: np.ndarray | float,
    face_min: np.ndarray | float,
    face_max: np.ndarray | float,
) -> RingConductionOperator:
    r"""Assemble and factorise the conduction matrix for given H on each surface.

    Parameters
    ----------
    grid : RingGrid
    conductivity : float
        Ring conductivity kappa, W/(m K).
    bore, outer : float or array_like, shape (n_theta, n_z)
        H on the bore and the outside, W/(m^2 K), >= 0, ``inf`` allowed.
    face_min, face_max : float or array_like, shape (n_r, n_theta)
        H on the end faces.

    Returns
    -------
    RingConductionOperator

    Notes
    -----
    The matrix is the graph Laplacian of the interior conductances plus the
    boundary conductances on its diagonal,

    .. math:: A = \sum_{faces} G_{ab} (e_a - e_b)(e_a - e_b)^T + \mathrm{diag}(G_b),

    symmetric positive definite as soon as one H is positive. It is factorised
    by SuperLU with a symmetric (minimum degree on A + A^T) ordering and no
    pivoting, which an SPD matrix does not need.
    """
    require_positive("ring conductivity", conductivity)
    h = [
        _checked_h(grid, s, value)
        for s, value in zip(SURFACES, (bore, outer, face_min, face_max), strict=True)
    ]
    if not any(np.any(hs > 0) for hs in h):
        raise ValueError(
            "ring conduction: every H is zero, so the ring is insulated all round and its "
            "temperature is undetermined; give at least one surface a positive H"
        )
    half = _half_cells(grid, conductivity)
    cells = tuple(c for c, _, _ in half)
    k_half = tuple(frozen_array(k) for _, _, k in half)
    g_b = tuple(
        frozen_array(_series(hs, area, k)) for hs, (_, area, k) in zip(h, half, strict=True)
    )
    n = grid.n_r * grid.n_theta * grid.n_z
    a, b, g = _interior_links(grid, conductivity)
    diag = np.zeros(n)  # bincount of empty input is integer: one cell has no interior faces
    diag += np.bincount(a, g, n) + np.bincount(b, g, n)
    for c, gs in zip(cells, g_b, strict=True):
        diag += np.bincount(c.ravel(), gs.ravel(), n)
    rows = np.concatenate([a, b, np.arange(n)])
    cols = np.concatenate([b, a, np.arange(n)])
    matrix = sp.csc_matrix((np.concatenate([-g, -g, diag]), (rows, cols)), shape=(n, n))
    # SPD: a symmetric ordering and no pivoting (Cholesky-like work with SuperLU)
    lu = spla.splu(
        matrix,
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )
    return RingConductionOperator(
        grid=grid,
        conductivity=float(conductivity),
        h_bore=h[0],
        h_outer=h[1],
        h_face_min=h[2],
        h_face_max=h[3],
        _cells=cells,
        _k_half=k_half,
        _g=g_b,
        _matrix=matrix,
        _lu=lu,
    )


def solve_ring_conduction(
    grid: RingGrid,
    conductivity: float,
    *,
    bore: Convection,
    outer: Convection,
    face_min: Convection,
    face_max: Convection,
) -> RingTemperature:
    r"""Steady ring temperature with a convective condition on each surface.

    Parameters
    ----------
    grid : RingGrid
    conductivity : float
        Ring conductivity kappa, W/(m K).
    bore, outer : Convection
        H and T_f on the bore (r = R_i) and the outside (r = R_o), shape (n_theta, n_z).
    face_min, face_max : Convection
        H and T_f on the end faces z = z_min and z = z_max, shape (n_r, n_theta).

    Returns
    -------
    RingTemperature

    See Also
    --------
    factorize_ring_conduction : factorise once and solve for many T_f.

    Examples
    --------
    A brass ring held at 150 degC on the bore and 120 degC outside (large H),
    insulated end faces: the 1-D radial heat flow
    :math:`2\pi\kappa L (T_i - T_o)/\ln(R_o/R_i)`.

    >>> import numpy as np
    >>> grid = RingGrid(inner_radius=3.0075e-3, outer_radius=5.46e-3, n_r=6, n_theta=8,
    ...                 z_edges=np.linspace(0.0, 0.01, 5))
    >>> res = solve_ring_conduction(
    ...     grid, 58.1, bore=Convection(h=np.inf, fluid_temperature=150.0),
    ...     outer=Convection(h=np.inf, fluid_temperature=120.0),
    ...     face_min=Convection(h=0.0, fluid_temperature=np.nan),
    ...     face_max=Convection(h=0.0, fluid_temperature=np.nan))
    >>> print(f"{res.bore_heat_total:.2f} W")
    183.65 W
    >>> print(f"{2 * np.pi * 58.1 * 0.01 * 30 / np.log(5.46 / 3.0075):.2f} W")
    183.65 W
    """
    sides = {"bore": bore, "outer": outer, "face_min": face_min, "face_max": face_max}
    op = factorize_ring_conduction(grid, conductivity, **{s: c.h for s, c in sides.items()})
    return op.solve(**{s: c.fluid_temperature for s, c in sides.items()})
