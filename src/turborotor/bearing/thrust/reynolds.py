"""Finite-volume Reynolds operator of a thrust pad in polar coordinates, with cavitation.

Steady, isoviscous-per-node Reynolds equation of a pad under a collar that turns
at ``Omega`` relative to the pad [1]_:

.. math::

    \\frac{1}{r}\\frac{\\partial}{\\partial r}\\left(\\frac{r h^3}{12\\mu}
        \\frac{\\partial p}{\\partial r}\\right)
    + \\frac{1}{r^2}\\frac{\\partial}{\\partial \\theta}\\left(\\frac{h^3}{12\\mu}
        \\frac{\\partial p}{\\partial \\theta}\\right)
    = \\frac{\\Omega}{2}\\frac{\\partial h}{\\partial \\theta}

Multiplied by ``r`` it is the divergence, in ``(r, theta)``, of the volume flux

.. math::

    q_r = -\\frac{h^3}{12\\mu}\\frac{\\partial p}{\\partial r}, \\qquad
    q_\\theta = -\\frac{h^3}{12\\mu r}\\frac{\\partial p}{\\partial \\theta}
        + \\frac{\\Omega r h}{2},

``d(r q_r)/dr + d(q_theta)/dtheta = 0``, which a vertex-centred finite-volume
scheme conserves face by face: every control volume exchanges with each of its
four neighbours a flux ``G (p_P - p_nb)`` plus, across the ``theta`` faces, the
Couette flux ``(Omega/2) h_f int r dr``. Film integrals over a volume are exact
for the piecewise-linear film, so the kink at the end of the taper needs no
special treatment.

Cavitation follows Swift-Stieber (Reynolds) conditions posed as the
complementarity problem [2]_

.. math::

    A p - b \\ge 0, \\quad p - p_{cav} \\ge 0, \\quad (A p - b)(p - p_{cav}) = 0,

solved exactly by a primal-dual active-set iteration (each step one direct
solve, a banded Cholesky factorisation of the free-node system); for the
M-matrix ``A`` of this scheme the iteration is monotone and ends in finitely
many steps [3]_. The operator is here, the complementarity solve in
:mod:`.complementarity`. The kernels are compiled; each keeps a readable NumPy/SciPy
``*_reference`` twin (:mod:`.numpy_reference`) that the tests hold it to.

References
----------
.. [1] Spec page 02, Thrust bearings.
.. [2] Cryer, C. W. (1971). The method of Christopherson for solving free boundary
   problems for infinite journal bearings by means of finite differences.
   Mathematics of Computation, 25(115), 435-443.
.. [3] Hintermüller, M., Ito, K., Kunisch, K. (2002). The primal-dual active set
   strategy as a semismooth Newton method. SIAM J. Optim., 13(3), 865-888.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numba
import numpy as np

from turborotor.bearing.thrust.geometry import ThrustPadGeometry
from turborotor.model.grids import ThrustGrid

__all__ = [
    "PadOperator",
    "PadStatics",
    "assemble_free_system",
    "build_operator",
    "control_volume_bounds",
    "film_at",
    "film_integral_at",
    "flux_residual",
    "operator_coefficients",
    "pad_statics",
]


@dataclass(frozen=True, slots=True)
class PadOperator:
    """Face coefficients of the discrete Reynolds operator of one pad.

    Attributes
    ----------
    theta_conductance : ndarray, shape (n_r, n_theta - 1)
        ``G`` of the face between nodes ``(i, j)`` and ``(i, j+1)``, m^3/(Pa s).
    radial_conductance : ndarray, shape (n_r - 1, n_theta)
        ``G`` of the face between nodes ``(i, j)`` and ``(i+1, j)``, m^3/(Pa s).
    couette_flux : ndarray, shape (n_r, n_theta - 1)
        Couette volume flux across the ``theta`` face, in the direction of
        increasing ``theta``, m^3/s.
    cell_area : ndarray, shape (n_r, n_theta)
        Area of each control volume, m^2.
    """

    theta_conductance: np.ndarray
    radial_conductance: np.ndarray
    couette_flux: np.ndarray
    cell_area: np.ndarray


def control_volume_bounds(
    geometry: ThrustPadGeometry, grid: ThrustGrid
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Radial bounds ``(r_s, r_n)`` (n_r,) and angular bounds ``(th_w, th_e)`` (n_theta,)."""
    r, theta = grid.nodes(geometry)
    dr = r[1] - r[0]
    dth = theta[1] - theta[0]
    r_s = np.maximum(r - 0.5 * dr, geometry.inner_radius)
    r_n = np.minimum(r + 0.5 * dr, geometry.outer_radius)
    th_w = np.maximum(theta - 0.5 * dth, 0.0)
    th_e = np.minimum(theta + 0.5 * dth, geometry.pad_arc)
    return r_s, r_n, th_w, th_e


@dataclass(frozen=True, slots=True)
class PadStatics:
    """What a pad solve needs of the geometry and grid alone (read-only arrays).

    Attributes
    ----------
    r, theta : ndarray (n_r,), (n_theta,)
        Node radii (m) and angles (rad).
    r_s, r_n, th_w, th_e : ndarray
        Control-volume bounds (:func:`control_volume_bounds`).
    cell_area : ndarray (n_r, n_theta)
        Area of each control volume, m^2.
    column_area : ndarray (n_theta,)
        Area of each column of volumes (``cell_area`` summed over ``r``), m^2.
    """

    r: np.ndarray
    theta: np.ndarray
    r_s: np.ndarray
    r_n: np.ndarray
    th_w: np.ndarray
    th_e: np.ndarray
    cell_area: np.ndarray
    column_area: np.ndarray


@functools.lru_cache(maxsize=64)
def pad_statics(geometry: ThrustPadGeometry, grid: ThrustGrid) -> PadStatics:
    """The :class:`PadStatics` of a pad on a grid, computed once per (frozen) pair."""
    r, theta = grid.nodes(geometry)
    r_s, r_n, th_w, th_e = control_volume_bounds(geometry, grid)
    area = 0.5 * (r_n**2 - r_s**2)[:, None] * (th_e - th_w)[None, :]
    out = PadStatics(r, theta, r_s, r_n, th_w, th_e, area, np.sum(area, axis=0))
    for name in out.__slots__:
        getattr(out, name).setflags(write=False)
    return out


@numba.njit(cache=True, nogil=True, inline="always")
def film_at(theta, c_min, slope, kink):  # pragma: no cover - compiled
    """Film ``h(theta)`` of :meth:`ThrustPadGeometry.film` for one angle, m."""
    return c_min + slope * max(kink - theta, 0.0)


@numba.njit(cache=True, nogil=True)
def film_integral_at(a, b, c_min, slope, kink, power):  # pragma: no cover - compiled
    """:meth:`ThrustPadGeometry.film_integral` from ``a`` to ``b`` for one interval.

    The same closed forms in the same order of operations (``power`` 3 or -1).
    """
    lo_taper, hi_taper = min(a, kink), min(b, kink)
    lo_land, hi_land = max(a, kink), max(b, kink)
    ha = film_at(lo_taper, c_min, slope, kink)
    hb = film_at(hi_taper, c_min, slope, kink)
    length = hi_taper - lo_taper
    if power == 3:
        taper = length * (ha**3 + ha**2 * hb + ha * hb**2 + hb**3) / 4.0
        return taper + (hi_land - lo_land) * c_min**3
    x = (ha - hb) / hb
    ratio = 1.0 - 0.5 * x if abs(x) < 1e-8 else np.log1p(x) / x
    return length * ratio / hb + (hi_land - lo_land) * (1.0 / c_min)


@numba.njit(cache=True, nogil=True)
def operator_coefficients(
    r, theta, r_s, r_n, th_w, th_e, c_min, slope, kink, fluidity, omega
):  # pragma: no cover - compiled
    """Compiled face coefficients ``(g_t, g_r, c_t)`` of :func:`build_operator_reference`."""
    n_r, n_t = r.size, theta.size
    dr = r[1] - r[0]
    dth = theta[1] - theta[0]
    g_t = np.empty((n_r, n_t - 1))
    c_t = np.empty((n_r, n_t - 1))
    g_r = np.empty((n_r - 1, n_t))
    h3_cv = np.empty(n_t)
    for j in range(n_t):
        h3_cv[j] = film_integral_at(th_w[j], th_e[j], c_min, slope, kink, 3) / 12.0
    for j in range(n_t - 1):
        h_face = film_at(0.5 * (theta[j + 1] + theta[j]), c_min, slope, kink)
        k_face = h_face**3 / 12.0
        for i in range(n_r):
            phi = 0.5 * (fluidity[i, j + 1] + fluidity[i, j])
            g_t[i, j] = phi * k_face * np.log(r_n[i] / r_s[i]) / dth
            c_t[i, j] = 0.5 * omega * h_face * (0.5 * (r_n[i] ** 2 - r_s[i] ** 2))
    for i in range(n_r - 1):
        r_face = 0.5 * (r[i + 1] + r[i])
        for j in range(n_t):
            phi = 0.5 * (fluidity[i + 1, j] + fluidity[i, j])
            g_r[i, j] = phi * r_face * h3_cv[j] / dr
    return g_t, g_r, c_t


def build_operator(
    geometry: ThrustPadGeometry,
    grid: ThrustGrid,
    *,
    c_min: float,
    fluidity: np.ndarray,
    omega: float,
) -> PadOperator:
    """Face coefficients for land film ``c_min`` (m), nodal ``1/mu`` (n_r, n_theta), ``omega``.

    The fluidity of a face is the mean of its two nodes (a harmonic mean of
    viscosity, the natural average for a conductance in series). Compiled
    (:func:`operator_coefficients`) on the cached :func:`pad_statics`;
    :func:`build_operator_reference` is the NumPy form.
    """
    st = pad_statics(geometry, grid)
    g_t, g_r, c_t = operator_coefficients(
        st.r,
        st.theta,
        st.r_s,
        st.r_n,
        st.th_w,
        st.th_e,
        float(c_min),
        geometry.slope,
        geometry.taper_arc,
        np.ascontiguousarray(fluidity, dtype=float),
        float(omega),
    )
    return PadOperator(g_t, g_r, c_t, st.cell_area)


@numba.njit(cache=True)
def assemble_free_system(g_t, g_r, c_t, fixed, p_fixed):  # pragma: no cover - compiled
    """Sparse system for the free nodes, fixed-node values moved to the right side.

    Parameters
    ----------
    g_t : ndarray (n_r, n_theta - 1)
    g_r : ndarray (n_r - 1, n_theta)
    c_t : ndarray (n_r, n_theta - 1)
    fixed : ndarray of bool (n_r, n_theta)
        Nodes whose pressure is prescribed (edges and cavitated nodes).
    p_fixed : ndarray (n_r, n_theta)
        Their pressures; entries of free nodes are ignored.

    Returns
    -------
    rows, cols : ndarray of int64 (nnz,)
    vals : ndarray (nnz,)
    rhs : ndarray (n_free,)
    index : ndarray of int64 (n_r, n_theta)
        Unknown number of each free node, -1 for fixed nodes.
    """
    n_r, n_t = fixed.shape
    index = -np.ones((n_r, n_t), dtype=np.int64)
    n_free = 0
    for i in range(n_r):
        for j in range(n_t):
            if not fixed[i, j]:
                index[i, j] = n_free
                n_free += 1
    rows = np.empty(5 * n_free, dtype=np.int64)
    cols = np.empty(5 * n_free, dtype=np.int64)
    vals = np.empty(5 * n_free)
    rhs = np.zeros(n_free)
    nnz = 0
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k < 0:
                continue
            diag = 0.0
            for di, dj in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                ii, jj = i + di, j + dj
                if ii < 0 or ii >= n_r or jj < 0 or jj >= n_t:
                    continue
                g = g_t[i, min(j, jj)] if di == 0 else g_r[min(i, ii), j]
                diag += g
                kk = index[ii, jj]
                if kk >= 0:
                    rows[nnz] = k
                    cols[nnz] = kk
                    vals[nnz] = -g
                    nnz += 1
                else:
                    rhs[k] += g * p_fixed[ii, jj]
            rows[nnz] = k
            cols[nnz] = k
            vals[nnz] = diag
            nnz += 1
            if j > 0:
                rhs[k] += c_t[i, j - 1]
            if j < n_t - 1:
                rhs[k] -= c_t[i, j]
    return rows[:nnz], cols[:nnz], vals[:nnz], rhs, index


@numba.njit(cache=True)
def flux_residual(g_t, g_r, c_t, p):  # pragma: no cover - compiled
    """Net volume outflow of each control volume through its interior faces, m^3/s.

    Zero at free nodes of a solved field; the Swift-Stieber multiplier at
    cavitated nodes; minus the flow leaving through the pad edge at edge nodes.
    Shape (n_r, n_theta), like ``p``.
    """
    n_r, n_t = p.shape
    out = np.zeros((n_r, n_t))
    for i in range(n_r):
        for j in range(n_t):
            f = 0.0
            if j < n_t - 1:
                f += g_t[i, j] * (p[i, j] - p[i, j + 1]) + c_t[i, j]
            if j > 0:
                f += g_t[i, j - 1] * (p[i, j] - p[i, j - 1]) - c_t[i, j - 1]
            if i < n_r - 1:
                f += g_r[i, j] * (p[i, j] - p[i + 1, j])
            if i > 0:
                f += g_r[i - 1, j] * (p[i, j] - p[i - 1, j])
            out[i, j] = f
    return out
