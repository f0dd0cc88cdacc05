r"""The transient system: a (reduced) linear rotor-ring model plus a map of nonlinear films.

.. math::

    M \ddot q + \Big(C + \Omega G + \sum_k \omega_k G_k\Big) \dot q + K q
    = f_0 + \operatorname{Re}\!\left(u\,(\Omega^2 - i \alpha)\, e^{i \varphi}\right)
    + \sum_f D_f^T F_f(D_f q + d_f,\; D_f \dot q,\; \omega_{j,f}, \omega_{b,f}),

    J_k \dot\omega_k = \sum_f \left(T_{j,f}\,[\,j_f = k\,] + T_{b,f}\,[\,b_f = k\,]\right),

with ``q`` the generalised coordinates (physical DOFs, or modal / Craig-Bampton
ones), ``Omega`` the shaft speed, constant or a ramp of constant acceleration
``alpha`` (``Omega(t) = Omega_0 + alpha t``, shaft angle
``phi(t) = Omega_0 t + alpha t^2 / 2``; ``alpha = 0``: ``phi = Omega t``),
``omega_k`` the spin speeds of the full
floating rings (first order: their inertia ``J_k`` driven by the film torques),
``u`` the complex imbalance per unit ``Omega^2`` (a force ``m e Omega^2`` at phase
``phi_0`` is ``u_x = m e e^{i phi_0}``, ``u_y = -i m e e^{i phi_0}`` on its station, as
in :func:`~turborotor.linear.unbalance.imbalance_forces`). Under acceleration the
mass ``m`` at ``e [cos, sin](phi + phi_0)`` pushes the shaft with
``m e (Omega^2 [cos, sin] - alpha [-sin, cos])``: the centrifugal force and the
reaction to its tangential acceleration (the ``- i alpha`` above) [1]_. Each film ``f`` acts
between an inner member and an outer member: ``D_f`` (2 x n) is the difference
of the rows of the station map that pick the physical ``x, y`` of the inner
member and of the outer one (the casing is ground: no rows), so
``D_f q + d_f`` is the inner member's centre relative to the outer member's and
``D_f^T F_f`` applies the film force to the first and its reaction to the second.
Each surface of a film turns at ``ratio * Omega`` plus, if it belongs to a spin
state ``k``, ``omega_k``.

The state is ``y = [q, q', omega_1..omega_r]``.

References
----------
.. [1] T. Yamamoto, Y. Ishida, *Linear and Nonlinear Rotordynamics*, Wiley, 2001,
   ch. 3 (passage through the critical speed at constant acceleration).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from turborotor.nonlinear.films import FilmTier, FilmTierData, start_films, tier_data

__all__ = ["FilmElement", "SystemArrays", "TransientSystem"]


def _matrix(name: str, a, shape: tuple[int, ...]) -> np.ndarray:
    arr = np.ascontiguousarray(np.asarray(a, dtype=float))
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmElement:
    """One nonlinear film between an inner member and an outer member.

    Attributes
    ----------
    inner_map : ndarray, shape (2, n)
        Rows of the station map giving the inner member's ``x, y`` from ``q``.
    outer_map : ndarray, shape (2, n), optional
        Same for the outer member; ``None`` for the casing (ground).
    radius, length, clearance : float
        Film radius, length and (operating) radial clearance, m.
    viscosity : float
        Effective viscosity at the operating point, Pa s.
    tier : FilmTier
    inner_speed_ratio, outer_speed_ratio : float
        Surface speeds as a fraction of the shaft speed (1 for a journal, 0 for the
        casing or a pinned ring; a prescribed ring speed ratio otherwise).
    inner_spin, outer_spin : int
        Index of the ring spin state the surface belongs to, or -1 for none.
    offset : tuple of float
        ``d_f``, inner centre relative to outer at ``q = 0``, m.
    table : ForceTable, optional
        Tier ``FORCE_TABLE``: the film's table at these surface speeds
        (:func:`~turborotor.bearing.film.force_table_build.build_force_table`).
    kernel : FilmKernel, optional
        Tier ``REYNOLDS``: the film's compiled kernel at these surface speeds; its
        state is the warm start of the first evaluation.
    """

    inner_map: np.ndarray = field(repr=False)
    outer_map: np.ndarray | None = field(default=None, repr=False)
    radius: float
    length: float
    clearance: float
    viscosity: float
    tier: FilmTier = FilmTier.SHORT_BEARING
    inner_speed_ratio: float = 1.0
    outer_speed_ratio: float = 0.0
    inner_spin: int = -1
    outer_spin: int = -1
    offset: tuple[float, float] = (0.0, 0.0)
    table: object | None = field(default=None, repr=False)
    kernel: object | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        _check_tier_data(self)
        for name in ("radius", "length", "clearance", "viscosity"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"film {name} must be positive and finite, got {value!r}")
        if not isinstance(self.tier, FilmTier):
            raise TypeError(f"film tier must be a FilmTier, got {self.tier!r}")
        if self.inner_spin >= 0 and self.inner_spin == self.outer_spin:
            raise ValueError("the two surfaces of a film cannot belong to the same spin state")

    def difference_map(self, n: int) -> np.ndarray:
        """``D_f``, shape (2, n)."""
        d = _matrix("inner_map", self.inner_map, (2, n)).copy()
        if self.outer_map is not None:
            d -= _matrix("outer_map", self.outer_map, (2, n))
        return d


def _check_tier_data(film: FilmElement) -> None:
    """A finite-length tier needs its table or kernel, and fixed surface speeds."""
    needs = {
        FilmTier.FORCE_TABLE: ("table", film.table),
        FilmTier.REYNOLDS: ("kernel", film.kernel),
    }
    if film.tier in needs:
        name, value = needs[film.tier]
        if value is None:
            raise ValueError(f"a film of tier {film.tier.name} needs its {name}")
        if film.inner_spin >= 0 or film.outer_spin >= 0:
            raise ValueError(
                f"tier {film.tier.name} is built at fixed surface speeds: a film with a "
                "ring spin state needs tier SHORT_BEARING"
            )


class SystemArrays(NamedTuple):
    """The compiled form of a :class:`TransientSystem` (arrays and scalars only).

    ``n`` coordinates, ``r`` spin states, ``m`` films. Products with ``M^-1`` are
    precomputed and the matrices stored transposed (column ``j`` of a product
    contiguous), so that every mat-vec of a derivative is a sequence of
    contiguous ``axpy`` updates of the ``n`` accelerations, which the compiler
    vectorises without reordering any sum. The film maps ``D_f`` are stored
    sparse (the columns where either row is nonzero: four for two physical
    stations), so the films' kinematics cost a few multiply-adds.
    """

    n: int
    n_spin: int
    speed: float
    lin_t: np.ndarray  # (2n, n) -[M^-1 K, M^-1 (C + Omega G)] transposed
    gyro_t: np.ndarray  # (r, n, n) M^-1 G_k transposed
    g_active: np.ndarray  # (r,) bool: G_k has a nonzero entry
    b_static: np.ndarray  # (n,) M^-1 f_0
    b_cos: np.ndarray  # (n,) Omega^2 M^-1 Re(u)
    b_sin: np.ndarray  # (n,) -Omega^2 M^-1 Im(u)
    acceleration: float  # alpha, rad/s^2: Omega(t) = speed + alpha t (0: constant speed)
    gyro_shaft_t: np.ndarray  # (n, n) M^-1 G transposed (the ramp's alpha t G); (0, n) if G = 0
    u_cos: np.ndarray  # (n,) M^-1 Re(u) (per unit Omega^2)
    u_sin: np.ndarray  # (n,) -M^-1 Im(u)
    jz_lin: np.ndarray  # (n + r, N) rows n.. of df/dy of the linear part (no G_k)
    film_tier: np.ndarray  # (m,) int64
    film_params: np.ndarray  # (m, 4) mu, R, L, c
    film_nnz: np.ndarray  # (m,) int64 nonzero columns of D_f
    film_cols: np.ndarray  # (m, p) int64 their indices (first film_nnz[f] valid)
    film_rows: np.ndarray  # (m, 2, p) D_f at those columns
    film_gain_t: np.ndarray  # (m, 2, n) (M^-1 D_f^T) transposed
    film_offset: np.ndarray  # (m, 2)
    film_ratio: np.ndarray  # (m, 2) surface speed ratios (inner, outer)
    film_spin: np.ndarray  # (m, 2) int64 spin state of each surface, -1 none
    spin_inertia: np.ndarray  # (r,)
    film_out: np.ndarray  # (m, 4) scratch: last loads
    film_jac: np.ndarray  # (m, 4, 6) scratch: last Jacobians
    film_data: FilmTierData  # tables, Reynolds films and their states


def _sparse_maps(maps: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nonzero columns of each ``D_f`` (m, 2, n): counts, indices, values."""
    m = maps.shape[0]
    cols = [np.flatnonzero(np.any(d != 0.0, axis=0)) for d in maps]
    p = max([len(c) for c in cols] + [1])
    nnz = np.array([len(c) for c in cols], dtype=np.int64)
    idx = np.zeros((m, p), dtype=np.int64)
    rows = np.zeros((m, 2, p))
    for f, c in enumerate(cols):
        idx[f, : len(c)] = c
        rows[f, :, : len(c)] = maps[f][:, c]
    return nnz, idx, rows


@dataclass(frozen=True, slots=True, kw_only=True)
class TransientSystem:
    """Linear (reduced) model plus nonlinear films at one shaft speed.

    Attributes
    ----------
    M, C, K, G : ndarray, shape (n, n)
        Inertia, damping, stiffness and gyroscopic matrices in ``q`` (``G`` per unit
        shaft speed).
    speed : float
        Shaft speed ``Omega``, rad/s (at ``t = 0`` under acceleration).
    acceleration : float
        ``alpha``, rad/s^2: ``Omega(t) = speed + alpha t`` (0: constant speed).
    static_force : ndarray, shape (n,)
        ``f_0`` (gravity, static loads), N.
    imbalance : ndarray of complex, shape (n,)
        ``u``, kg m (force per unit ``Omega^2``).
    films : tuple of FilmElement
    ring_gyroscopic : tuple of ndarray, shape (n, n)
        ``G_k`` per unit spin speed of each spin state.
    spin_inertia : tuple of float
        Polar inertia ``J_k`` of each spin state, kg m^2.
    """

    M: np.ndarray = field(repr=False)
    C: np.ndarray = field(repr=False)
    K: np.ndarray = field(repr=False)
    G: np.ndarray = field(repr=False)
    speed: float
    acceleration: float = 0.0
    static_force: np.ndarray | None = field(default=None, repr=False)
    imbalance: np.ndarray | None = field(default=None, repr=False)
    films: tuple[FilmElement, ...] = ()
    ring_gyroscopic: tuple[np.ndarray, ...] = field(default=(), repr=False)
    spin_inertia: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        n = self.n
        for name in ("M", "C", "K", "G"):
            _matrix(name, getattr(self, name), (n, n))
        if not np.isfinite(self.speed):
            raise ValueError(f"speed must be finite, got {self.speed!r}")
        if not np.isfinite(self.acceleration):
            raise ValueError(f"acceleration must be finite, got {self.acceleration!r}")
        if len(self.ring_gyroscopic) != len(self.spin_inertia):
            raise ValueError("give one ring_gyroscopic matrix per spin_inertia")
        if any(not (np.isfinite(j) and j > 0) for j in self.spin_inertia):
            raise ValueError("spin_inertia must be positive")
        for k, film in enumerate(self.films):
            film.difference_map(n)
            for spin in (film.inner_spin, film.outer_spin):
                if not -1 <= spin < len(self.spin_inertia):
                    raise ValueError(f"film {k}: spin state {spin} does not exist")
        if np.linalg.cond(np.asarray(self.M, dtype=float)) > 1e14:
            raise ValueError("M is singular (or nearly): every coordinate needs inertia")

    @property
    def n(self) -> int:
        """Number of generalised coordinates."""
        return int(np.shape(self.M)[0])

    @property
    def n_state(self) -> int:
        """Length of the state ``[q, q', omega_k]``."""
        return 2 * self.n + len(self.spin_inertia)

    def start_films(self, s: SystemArrays, y: np.ndarray) -> None:
        """Solve the films that carry a state (tier ``REYNOLDS``) from scratch at the
        state ``y`` (shape (N,) or, the velocities zero, (n,)) into ``s``."""
        if not any(f.tier is FilmTier.REYNOLDS for f in self.films):
            return
        n = self.n
        y = np.asarray(y, dtype=float)
        v = y[n : 2 * n] if y.shape[0] >= 2 * n else np.zeros(n)
        kin = np.zeros((len(self.films), 4))
        for k, film in enumerate(self.films):
            d = film.difference_map(n)
            kin[k, :2] = d @ y[:n] + np.asarray(film.offset)
            kin[k, 2:] = d @ v
        start_films(self.films, s.film_data, kin)

    def arrays(self) -> SystemArrays:
        """The compiled form (fresh scratch buffers: one per thread)."""
        n, r, films = self.n, len(self.spin_inertia), self.films
        m_inv = np.linalg.inv(np.asarray(self.M, dtype=float))
        f0 = np.zeros(n) if self.static_force is None else _matrix("f", self.static_force, (n,))
        u = np.zeros(n, complex) if self.imbalance is None else np.asarray(self.imbalance, complex)
        if u.shape != (n,):
            raise ValueError(f"imbalance must have shape ({n},), got {u.shape}")
        maps = np.array([f.difference_map(n) for f in films]).reshape(len(films), 2, n)
        ring_g = [_matrix("ring_gyroscopic", g, (n, n)) for g in self.ring_gyroscopic]
        a_k = m_inv @ np.asarray(self.K, dtype=float)
        a_c = m_inv @ (np.asarray(self.C, dtype=float) + self.speed * np.asarray(self.G))
        jz_lin = np.zeros((n + r, 2 * n + r))
        jz_lin[:n, :n], jz_lin[:n, n : 2 * n] = -a_k, -a_c
        nnz, cols, rows = _sparse_maps(maps)
        w2 = self.speed**2
        c = np.ascontiguousarray
        return SystemArrays(
            n=n,
            n_spin=r,
            speed=float(self.speed),
            lin_t=c(np.hstack([-a_k, -a_c]).T),
            gyro_t=c(np.array([(m_inv @ g).T for g in ring_g]).reshape(r, n, n)),
            g_active=np.array([bool(np.any(g)) for g in ring_g], dtype=np.bool_),
            b_static=m_inv @ f0,
            b_cos=w2 * (m_inv @ u.real),
            b_sin=-w2 * (m_inv @ u.imag),
            acceleration=float(self.acceleration),
            gyro_shaft_t=c((m_inv @ np.asarray(self.G, dtype=float)).T)
            if np.any(self.G)
            else np.zeros((0, n)),
            u_cos=m_inv @ u.real,
            u_sin=-(m_inv @ u.imag),
            jz_lin=jz_lin,
            film_tier=np.array([f.tier.value for f in films], dtype=np.int64),
            film_params=np.array(
                [[f.viscosity, f.radius, f.length, f.clearance] for f in films]
            ).reshape(len(films), 4),
            film_nnz=nnz,
            film_cols=cols,
            film_rows=rows,
            film_gain_t=c(np.einsum("ij,fkj->fki", m_inv, maps)),
            film_offset=np.array([f.offset for f in films], dtype=float).reshape(len(films), 2),
            film_ratio=np.array(
                [[f.inner_speed_ratio, f.outer_speed_ratio] for f in films], dtype=float
            ).reshape(len(films), 2),
            film_spin=np.array(
                [[f.inner_spin, f.outer_spin] for f in films], dtype=np.int64
            ).reshape(len(films), 2),
            spin_inertia=np.array(self.spin_inertia, dtype=float),
            film_out=np.zeros((len(films), 4)),
            film_jac=np.zeros((len(films), 4, 6)),
            film_data=tier_data(films),
        )
