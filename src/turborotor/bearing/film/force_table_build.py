r"""Building force tables: node solves along a path, spline coefficients, a disk cache.

:func:`build_force_table` solves the film (:func:`~.force.film_force`, in one
compiled loop over the nodes) at every node of :class:`~.force_table.TableAxes` with
``xi >= 0`` and ``sigma >= 0``, each solve warm-started from the previous node
along a path that runs out and back along the rays of ``u`` (consecutive nodes
differ by one step of one coordinate); a solve whose warm start stalls is repeated
from scratch (nested grids), or reached by continuation in the surface speeds from
the same state without them (a pure squeeze film), or by continuation from a
neighbour, and the loop goes on. Every node is solved to the Newton tolerance of
the film itself, with one documented exception: where the JFO film equations have
no solution at all (a cavitated cell the squeeze closes faster than the Couette
flow fills, :func:`_fallback`) the node holds the Swift-Stieber film's loads,
solved to the same tolerance, and the build warns and counts such nodes
(``ForceTable.fallback_nodes``). A node that none of these solves stops the build
(``RuntimeError``), so no table holds an unconverged load. The nodes at ``xi < 0``
are the same states seen from ``phi + pi``,
those at ``sigma < 0`` mirror ``sigma > 0``. A film that is invariant under a turn of
``2 pi / N`` (equal, equally spaced grooves with uniform clearance and viscosity)
is solved over one sector only, and the rest of the table follows by turning
positions, velocities and forces. A film symmetric about its mid-plane is swept on
its axial half (:func:`~.symmetry.axial_half`, the same solution, each solve about
a quarter of the cost); the rescues solve the whole film.

The coefficients of the tensor cubic B-spline are found axis by axis: along each
non-periodic axis of ``n`` nodes the ``n + 2`` coefficients interpolate the ``n``
node values and meet the not-a-knot conditions (third derivative continuous at
the second and the last but one node); along ``phi`` and ``chi`` the spline is
periodic [1]_.

References
----------
.. [1] C. de Boor, *A Practical Guide to Splines*, rev. ed., Springer, 2001, ch. IV, IX.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math
import os
import tempfile
import time
import warnings
from functools import lru_cache
from pathlib import Path

import numba as nb
import numpy as np

from turborotor.bearing.film.force import OK as FILM_OK
from turborotor.bearing.film.force import film_force
from turborotor.bearing.film.force_table import (
    FORMAT_VERSION,
    ForceTable,
    TableAxes,
    load_force_table,
)
from turborotor.bearing.film.geometry import FilmGeometry
from turborotor.bearing.film.kernel import FilmKernel
from turborotor.bearing.film.problem import check_viscosity
from turborotor.bearing.film.reynolds import HALF_SOMMERFELD, make_work
from turborotor.bearing.film.symmetry import axial_half
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["ForceTableCache", "build_force_table", "spline_coefficients", "table_fingerprint"]


def _reference_speed(omega_journal: float, omega_bearing: float, reference: float | None) -> float:
    if reference is not None:
        value = float(reference)
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"reference_speed must be finite and > 0 rad/s, got {reference!r}")
        return value
    value = abs(float(omega_journal) + float(omega_bearing))
    if not value > 0:
        raise ValueError(
            "the film does not rotate (omega_journal + omega_bearing = 0): give "
            "reference_speed, the speed whose c * omega sets the table's velocity unit"
        )
    return value


def table_fingerprint(
    geometry: FilmGeometry,
    *,
    viscosity: float | np.ndarray,
    omega_journal: float,
    omega_bearing: float = 0.0,
    cavitation: Cavitation = Cavitation.JFO,
    grid: FilmGrid = FilmGrid(72, 16),  # noqa: B008 - frozen, so a shared default is safe
    tol: float = 1e-8,
    max_iter: int = 100,
    reference_speed: float | None = None,
    axes: TableAxes = TableAxes(),  # noqa: B008 - frozen
) -> tuple[str, str]:
    """SHA-256 of the inputs of :func:`build_force_table`, and the inputs in words (JSON).

    Floats enter exactly (``float.hex``), fields as their bytes, so any change of an
    input changes the fingerprint.
    """
    mu = check_viscosity(viscosity, grid)
    clearance = geometry.clearance_cells(grid)
    omega_ref = _reference_speed(omega_journal, omega_bearing, reference_speed)
    words = {
        "format": FORMAT_VERSION,
        "radius": geometry.radius,
        "length": geometry.length,
        "clearance": geometry.clearance,
        "clearance_field": geometry.clearance_field is not None,
        "grooves": [dataclasses.asdict(g) for g in geometry.grooves],
        "end_pressures": list(geometry.end_pressures),
        "cavitation_pressure": geometry.cavitation_pressure,
        "omega_journal": float(omega_journal),
        "omega_bearing": float(omega_bearing),
        "reference_speed": omega_ref,
        "cavitation": cavitation.name,
        "grid": [grid.n_theta, grid.n_z, grid.z_fractions],
        "tol": float(tol),
        "max_iter": int(max_iter),
        "axes": dataclasses.asdict(axes),
        "viscosity_mean": float(mu.mean()),
        "clearance_mean": float(clearance.mean()),
    }
    exact = json.dumps(_exact(words), sort_keys=True).encode()
    digest = hashlib.sha256(exact)
    digest.update(np.ascontiguousarray(mu).tobytes())
    digest.update(np.ascontiguousarray(clearance).tobytes())
    return digest.hexdigest(), json.dumps(words, sort_keys=True)


def _exact(value):
    """``value`` with every float written exactly."""
    if isinstance(value, float):
        return value.hex()
    if isinstance(value, dict):
        return {k: _exact(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_exact(v) for v in value]
    return value


@lru_cache(maxsize=32)
def _not_a_knot(n: int) -> np.ndarray:
    """Node values (n,) to coefficients (n + 2,) of a uniform cubic B-spline, not-a-knot."""
    a = np.zeros((n + 2, n + 2))
    for i in range(n):
        a[i, i : i + 3] = (1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0)
    fourth = (1.0, -4.0, 6.0, -4.0, 1.0)  # jump of the third derivative at a knot
    a[n, 0:5] = fourth
    a[n + 1, n - 3 : n + 2] = fourth
    inverse = np.linalg.inv(a)[:, :n]
    inverse.setflags(write=False)
    return inverse


@lru_cache(maxsize=32)
def _periodic(n: int) -> np.ndarray:
    """Node values (n,) to coefficients (n,) of a periodic uniform cubic B-spline."""
    a = np.zeros((n, n))
    for i in range(n):
        a[i, (i - 1) % n] += 1.0 / 6.0
        a[i, i] += 4.0 / 6.0
        a[i, (i + 1) % n] += 1.0 / 6.0
    inverse = np.linalg.inv(a)
    inverse.setflags(write=False)
    return inverse


def spline_coefficients(values: np.ndarray) -> np.ndarray:
    """Tensor B-spline coefficients of node values ``(n_xi, n_angle, n_sigma, n_direction, ...)``.

    Axes 1 and 3 are periodic; axes 0 and 2 gain a ghost coefficient at each end.
    """
    coef = np.asarray(values, dtype=float)
    for axis in range(4):
        n = coef.shape[axis]
        matrix = _periodic(n) if axis in (1, 3) else _not_a_knot(n)
        coef = np.moveaxis(np.tensordot(matrix, coef, axes=([1], [axis])), 0, axis)
    return np.ascontiguousarray(coef)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _sweep(prob, work, u, states, loads, start, stop, tol, max_iter, patience):
    """Solve the film at ``states[start:stop]`` (rows ``(e_x, e_y, v_x, v_y)``) in
    order, each from the state of the one before; loads into ``loads``.

    Returns ``(index, status)``: the first row whose solve did not succeed (or
    ``stop``) and its status.
    """
    k = np.empty((2, 2))
    c = np.empty((2, 2))
    out = np.empty(4)
    for i in range(start, stop):
        status, _, _ = film_force(
            prob,
            work,
            u,
            states[i, 0],
            states[i, 1],
            states[i, 2],
            states[i, 3],
            tol,
            max_iter,
            0,
            out,
            k,
            c,
            False,
            False,
            patience,
        )
        if status != FILM_OK:
            return i, status
        for o in range(4):
            loads[i, o] = out[o]
    return stop, FILM_OK


#: damped Newton steps of a warm-started node solve before it is solved from scratch
#: (a damped step moves a cavitation boundary a few cells; a nested-grid solve costs
#: about four fine-grid steps)
_PATIENCE = 2


def _symmetry(kernel: FilmKernel, axes: TableAxes) -> int:
    """Largest order ``N`` of the turns ``2 pi / N`` under which the film is invariant
    (to round-off) and which map the angle and direction nodes onto themselves (1:
    none)."""
    prob = kernel.problem
    n_theta = prob.c_cell.shape[0]
    fields = (prob.c_cell, prob.mu_cell, prob.groove >= 0, prob.u_fixed, prob.r_thf, prob.r_zf)
    for order in (12, 8, 6, 4, 3, 2):
        if n_theta % order or axes.n_angle % order or axes.n_direction % order:
            continue
        shift = n_theta // order
        # the edge ratios of equal grooves differ by round-off from groove to groove
        if all(np.allclose(np.roll(f, shift, axis=0), f, rtol=1e-12, atol=0) for f in fields):
            return order
    return 1


def _path(axes: TableAxes, n_sector: int, clearance: float, v_scale: float, half_omega: float):
    """Node states in solve order (serpentine) and their table indices ``(i, j, p, q)``.

    Only ``xi >= 0``, ``sigma >= 0`` and the angles of the first sector; at
    ``sigma = 0`` one direction stands for all.
    """
    n_r, n_s, n_psi = axes.n_radius, axes.n_speed, axes.n_direction
    index = []
    # along each ray of u outwards and back (a half-Sommerfeld film is self-similar
    # along a ray, so the warm start is close), then to the next direction
    for j in range(n_sector):
        radii = range(n_r) if j % 2 == 0 else range(n_r - 1, -1, -1)
        for i in radii:
            index.append((i, j, 0, 0))
            for q in range(n_psi):
                speeds = range(1, n_s) if q % 2 == 0 else range(n_s - 1, 0, -1)
                index.extend((i, j, p, q) for p in speeds)
    index = np.array(index, dtype=np.int64)
    eps = np.tanh(axes.xi_nodes()[n_r - 1 :])[index[:, 0]]
    phi = axes.angle_nodes()[index[:, 1]]
    rho = axes.rho_max * axes.sigma_nodes()[n_s - 1 :][index[:, 2]] ** 2
    psi = axes.direction(axes.direction_nodes()[index[:, 3]], phi, eps)
    ex, ey = eps * clearance * np.cos(phi), eps * clearance * np.sin(phi)
    ux, uy = rho * v_scale * np.cos(psi), rho * v_scale * np.sin(psi)
    states = np.stack([ex, ey, ux - half_omega * ey, uy + half_omega * ex], axis=1)
    return np.ascontiguousarray(states), index


def _anchors(index: np.ndarray) -> np.ndarray:
    """For each node of the path, the row of the node at its position with ``u = 0``."""
    anchors = np.empty(len(index), dtype=np.int64)
    last = -1
    for row, (_, _, p, _) in enumerate(index):
        if p == 0:
            last = row
        anchors[row] = last
    return anchors


def _solve_nodes(kernel: FilmKernel, alternates, states, anchors):
    """Loads at every state of the path; returns them, the number of rescued nodes
    and the rows that hold the fallback film's loads.

    A node whose warm start stalls is rescued by :func:`_rescue`; where no rescue
    solves a JFO film, the Swift-Stieber film is solved there instead
    (:func:`_fallback`); a node that neither solves to the tolerance stops the
    build. ``alternates(cavitation, omega_scale)``: a kernel of the same film with
    that cavitation model and surface speeds scaled (built on first use).
    """
    n = states.shape[0]
    loads = np.empty((n, 4))
    start, rescued, fallbacks = 0, 0, []
    kernel.start(states[0, :2], states[0, 2:])
    still = functools.partial(alternates, kernel.cavitation, 0.0)
    sweep = _Sweep(kernel)
    while start < n:
        stop, status = sweep(states, loads, start)
        if stop == n:
            break
        rescued += 1
        if not _rescue(kernel, still, states, loads, stop, (stop - 1, int(anchors[stop]))):
            if not _fallback(kernel, alternates, states[stop : stop + 1], loads[stop : stop + 1]):
                raise RuntimeError(
                    f"build_force_table: the film solve failed (status {status}) at the node "
                    f"e = ({states[stop, 0]:.4g}, {states[stop, 1]:.4g}) m, "
                    f"v = ({states[stop, 2]:.4g}, {states[stop, 3]:.4g}) m/s: warm, from "
                    f"scratch, by continuation in the surface speeds from the film without "
                    f"them, and by continuation from its neighbours"
                )
            fallbacks.append(stop)
        start = stop + 1
    return loads, rescued, fallbacks


class _Sweep:
    """The warm-started sweep of :func:`_solve_nodes`, on the film's axial half where
    the film is symmetric about its mid-plane (:mod:`.symmetry`: the same solution at
    about a quarter of the cost), its loads doubled.

    Rescues solve the whole film (``kernel``); a sweep starts from the kernel's state
    and leaves its own there (the half mirrored).
    """

    def __init__(self, kernel: FilmKernel) -> None:
        self.kernel = kernel
        self.half = axial_half(kernel.problem)
        if self.half is not None:
            n_theta, n_z = kernel.grid.shape
            self.work = make_work(n_theta, n_z // 2)
            self.state = np.empty((n_theta, n_z // 2))

    def __call__(self, states: np.ndarray, loads: np.ndarray, start: int) -> tuple[int, int]:
        k, n = self.kernel, states.shape[0]
        if self.half is None:
            return _sweep(
                k.problem, k.work, k.state, states, loads, start, n, k.tol, k.max_iter, _PATIENCE
            )  # fmt: skip
        m = self.state.shape[1]
        self.state[:] = k.state[:, :m]
        stop, status = _sweep(
            self.half, self.work, self.state, states, loads, start, n, k.tol, k.max_iter,
            _PATIENCE,
        )  # fmt: skip
        loads[start:stop] *= 2.0
        k.state[:, :m] = self.state
        k.state[:, m:] = self.state[:, ::-1]
        return stop, status


def _fallback(kernel: FilmKernel, alternates, state: np.ndarray, load: np.ndarray) -> bool:
    r"""The Swift-Stieber film's loads at a state where the JFO film has no solution.

    In a cavitated cell the JFO mass balance (quasi-static content) is
    ``vartheta_j (U_m h_{j+1/2} dz + \dot h A) = U_m h_{j-1/2} vartheta_{j-1} dz``:
    where the squeeze closes the film faster than the Couette flow fills it
    (``\dot h R d\theta < -U_m h``) the bracket is negative, the cell's residual is
    a V in ``u`` with its tip above zero (measured: Case B's outer film at
    240 krpm, eps 0.95), and no content balances it. The Swift-Stieber film
    (``p >= p_cav`` without content) has a solution there; its force differs from
    the JFO film's by the reformation it ignores.
    """
    if kernel.cavitation is not Cavitation.JFO:
        return False
    other = alternates(Cavitation.SWIFT_STIEBER, 1.0)
    try:
        other.start(state[0, :2], state[0, 2:])
    except ValueError:
        return False
    return _finish(other, state, load)


def _rescue(kernel: FilmKernel, still, states, loads, i: int, neighbours) -> bool:
    """Solve node ``i`` to the tolerance, or say it could not (``loads[i]``).

    In turn: from scratch (nested grids); by continuation in the surface speeds
    from the same state without them (:func:`_by_surface_speed`); by continuation
    in the state from a neighbour, in ever smaller steps.
    """
    kernel.start(states[i, :2], states[i, 2:])
    if _finish(kernel, states[i : i + 1], loads[i : i + 1]):
        return True
    if _by_surface_speed(kernel, still, states[i : i + 1], loads[i : i + 1]):
        return True
    for anchor in neighbours:
        if anchor < 0 or anchor == i:
            continue
        for substeps in (8, 32):
            kernel.start(states[anchor, :2], states[anchor, 2:])
            path = states[anchor] + np.linspace(0.0, 1.0, substeps + 1)[1:, None] * (
                states[i] - states[anchor]
            )
            through = np.empty((substeps, 4))
            if _finish(kernel, np.ascontiguousarray(path), through):
                loads[i] = through[-1]
                return True
    return False


#: smallest step of the surface-speed continuation, a share of the film's speeds
_SMALLEST_SPEED_STEP = 1.0 / 256.0


def _by_surface_speed(kernel: FilmKernel, still, state: np.ndarray, load: np.ndarray) -> bool:
    r"""Solve one state (``state``, shape (1, 4)) by continuation in the surface speeds.

    The film without surface speeds (a pure squeeze film, ``still()``) is solved at
    the state from scratch; then the speeds grow as ``s (omega_j, omega_b)`` from
    ``s = 0`` to 1, each step warm from the last, the step doubled after a solve and
    halved after a failure down to :data:`_SMALLEST_SPEED_STEP`. Only the solve at
    ``s = 1``, the film itself, to its tolerance, gives the load.

    A film of little Couette flow (the outer film of a pinned ring, which turns at
    about 0.01 of the shaft speed) can stall from every start of its own near the
    wall: in a cavitated cell the content equation's diagonal
    ``U_m h + \dot h R d	heta`` is small or changes sign where the squeeze closes
    the film, and the nested-grid start lands in a state from which the line
    search finds no descent. The same state without rotation solves at once, and
    its solution is a warm start close to the film's own.
    """
    prob = kernel.problem
    if prob.u_mean == 0.0 and prob.u_rel == 0.0:
        return False
    squeeze = still()
    try:
        squeeze.start(state[0, :2], state[0, 2:])
    except ValueError:
        return False
    if not _finish(squeeze, state, load):
        return False
    u = kernel.state
    u[:] = squeeze.state
    ratio = squeeze.problem.p_scale / prob.p_scale
    if ratio != 1.0:  # u is p / P_s where the film is full (everywhere in a linear film)
        linear = prob.model <= HALF_SOMMERFELD
        u[:] = np.where((u >= 0.0) | linear, u * ratio, u)
    done, step, last = 0.0, 1.0, u.copy()
    while done < 1.0:
        share = min(1.0, done + step)
        staged = prob._replace(u_mean=share * prob.u_mean, u_rel=share * prob.u_rel)
        kernel.work.flags[0] = 0  # a factorisation of other speeds is not current
        stop, _ = _sweep(
            staged, kernel.work, u, state, load, 0, 1, kernel.tol, 4 * kernel.max_iter, -1
        )
        if stop == 1:
            done, step = share, min(1.0, 2.0 * step)
            last[:] = u
            continue
        u[:] = last
        step *= 0.5
        if step < _SMALLEST_SPEED_STEP:
            return False
    kernel.work.flags[0] = 0
    return True


#: a node whose force lies further than this share of its neighbours' largest force
#: from their cubic prediction along the direction axis is solved again from them.
#: Of Case B's tables at 60 and 240 krpm (run-up axes), 0 of the inner films' nodes
#: and 0.2-0.4 % of the outer films' lie beyond 0.2; beyond 0.1 lie 0.7-1.5 % of the
#: inner films' nodes, where the force turns sharply with the direction near the wall
_BRANCH_JUMP = 0.2


def _mend_branches(kernel: FilmKernel, states, index, loads, n_psi: int, skip) -> int:
    r"""Nodes on another branch of the film's solutions, solved again from a neighbour.

    The quasi-static JFO film is not unique everywhere: near the wall, at small
    squeeze speeds, the pinned ring's outer film has two solutions at some states,
    and a warm start along the path can land on the other one. Measured on Case B's
    CB outer film at 240 krpm (eps 0.83, ``rho`` 0.0375): the node held
    ``F = (13.9, 2.1)`` N, while a solve from scratch, and one continued from either
    neighbour along the direction axis, gave ``(24.6, -21.2)`` N; the neighbours'
    cubic prediction, ``(-F_{q-2} + 4 F_{q-1} + 4 F_{q+1} - F_{q+2}) / 6``, gave
    ``(24.6, -21.1)`` N. One such node spoils the spline over a cell in every
    direction (53 % force error along the run-up's trajectory there).

    So along the periodic direction axis each node is held to that prediction:
    where ``|F - F_pred|`` exceeds :data:`_BRANCH_JUMP` of the four neighbours'
    largest ``|F|``, the node is solved again by continuation (four steps) from a
    neighbour solved from scratch (the one before it, else the one after), and that
    solution replaces it if it lies at most half as far from the prediction. Nodes
    of the Swift-Stieber fallback (``skip``) are left as they are. Returns the
    number of nodes replaced.
    """
    n_r, n_sector, n_s = (int(index[:, k].max()) + 1 for k in range(3))
    rows = np.full((n_r, n_sector, n_s, n_psi), -1, dtype=np.int64)
    rows[tuple(index.T)] = np.arange(len(index))
    ring = rows[:, :, 1:].reshape(-1, n_psi)  # every (i, j, p >= 1): its rows by q
    force = loads[ring, :2]
    near = [np.roll(force, shift, axis=1) for shift in (2, 1, -1, -2)]
    predicted = (-near[0] + 4.0 * near[1] + 4.0 * near[2] - near[3]) / 6.0
    scale = np.max([np.hypot(f[..., 0], f[..., 1]) for f in near], axis=0)
    jump = np.hypot(*(force - predicted).transpose(2, 0, 1))
    skip = set(skip)
    mended = 0
    for r, q in zip(*np.nonzero(jump > _BRANCH_JUMP * scale), strict=True):
        row = int(ring[r, q])
        if row in skip:
            continue
        for neighbour in (ring[r, (q - 1) % n_psi], ring[r, (q + 1) % n_psi]):
            kernel.start(states[neighbour, :2], states[neighbour, 2:])
            path = states[neighbour] + np.linspace(0.0, 1.0, 5)[1:, None] * (
                states[row] - states[neighbour]
            )
            through = np.empty((4, 4))
            if not _finish(kernel, np.ascontiguousarray(path), through):
                continue
            if np.hypot(*(through[-1, :2] - predicted[r, q])) < 0.5 * jump[r, q]:
                loads[row] = through[-1]
                mended += 1
            break
    return mended


def _finish(kernel: FilmKernel, states: np.ndarray, loads: np.ndarray) -> bool:
    """Solve along ``states`` from the kernel's state, no limit on damped steps."""
    n = states.shape[0]
    stop, _ = _sweep(
        kernel.problem, kernel.work, kernel.state, states, loads, 0, n,
        kernel.tol, 4 * kernel.max_iter, -1,
    )  # fmt: skip
    return stop == n


def _fill(axes: TableAxes, index: np.ndarray, loads: np.ndarray, order: int) -> np.ndarray:
    """Node loads over the whole table from the solved part (see :func:`_path`)."""
    n_xi, n_phi, n_sigma, n_psi = axes.shape
    n_r, n_s = axes.n_radius, axes.n_speed
    table = np.full((n_xi, n_phi, n_sigma, n_psi, 4), np.nan)
    i, j, p, q = index.T
    table[n_r - 1 + i, j, n_s - 1 + p, q] = loads
    table[:, :, n_s - 1, :] = table[:, :, n_s - 1, :1]  # u = 0: one state
    sector, turn_psi = n_phi // order, n_psi // order
    alpha = 2.0 * math.pi / order
    cos, sin = math.cos(alpha), math.sin(alpha)
    for turn in range(1, order):
        # turning the film by alpha turns e, u and F by alpha: phi and chi shift
        src = np.roll(table[:, (turn - 1) * sector : turn * sector], turn_psi, axis=3)
        dst = src.copy()
        dst[..., 0] = cos * src[..., 0] - sin * src[..., 1]
        dst[..., 1] = sin * src[..., 0] + cos * src[..., 1]
        table[:, turn * sector : (turn + 1) * sector] = dst
    # sigma < 0 mirrors sigma > 0 (rho = rho_max sigma^2); xi < 0 is xi > 0 at phi + pi
    # (the stretch of chi has the period pi in phi)
    table[:, :, : n_s - 1] = table[:, :, n_s:][:, :, ::-1]
    table[: n_r - 1] = np.roll(table[n_r:], -(n_phi // 2), axis=1)[::-1]
    return table


def build_force_table(
    geometry: FilmGeometry,
    *,
    viscosity: float | np.ndarray,
    omega_journal: float,
    omega_bearing: float = 0.0,
    cavitation: Cavitation = Cavitation.JFO,
    grid: FilmGrid = FilmGrid(72, 16),  # noqa: B008 - frozen, so a shared default is safe
    tol: float = 1e-8,
    max_iter: int = 100,
    reference_speed: float | None = None,
    axes: TableAxes = TableAxes(),  # noqa: B008 - frozen
) -> ForceTable:
    """Tabulate a film's force and torques over its state space.

    Parameters
    ----------
    geometry, viscosity, omega_journal, omega_bearing, cavitation, grid, tol, max_iter
        The film, as for :class:`~.kernel.FilmKernel` (the operating clearance field
        in ``geometry``, the effective viscosity field, the surface speeds, rad/s).
    reference_speed : float, optional
        ``omega_ref`` of the velocity unit ``c omega_ref``, rad/s; default
        ``|omega_journal + omega_bearing|`` (needed for a film that does not rotate).
    axes : TableAxes

    Returns
    -------
    ForceTable

    Raises
    ------
    RuntimeError
        If a node's film solve fails: warm, from scratch, by continuation in the
        surface speeds and by continuation from its neighbours.
    """
    t0 = time.perf_counter()
    fingerprint, words = table_fingerprint(
        geometry,
        viscosity=viscosity,
        omega_journal=omega_journal,
        omega_bearing=omega_bearing,
        cavitation=cavitation,
        grid=grid,
        tol=tol,
        max_iter=max_iter,
        reference_speed=reference_speed,
        axes=axes,
    )
    omega_ref = _reference_speed(omega_journal, omega_bearing, reference_speed)
    clearance = geometry.min_clearance(grid)
    v_scale = clearance * omega_ref

    @lru_cache(maxsize=3)
    def film(model: Cavitation, scale: float) -> FilmKernel:
        """A kernel of this film with cavitation ``model`` and surface speeds times
        ``scale`` (the film itself, and the alternates of the rescues)."""
        return FilmKernel(
            geometry,
            viscosity=viscosity,
            omega_journal=scale * omega_journal,
            omega_bearing=scale * omega_bearing,
            cavitation=model,
            grid=grid,
            tol=tol,
            max_iter=max_iter,
            velocity_scale=axes.rho_max * v_scale,
        )

    kernel = film(cavitation, 1.0)
    half_omega = 0.5 * (float(omega_journal) + float(omega_bearing))
    order = _symmetry(kernel, axes)
    states, index = _path(axes, axes.n_angle // order, clearance, v_scale, half_omega)
    anchors = _anchors(index)
    loads, cold, fallbacks = _solve_nodes(kernel, film, states, anchors)
    mended = _mend_branches(kernel, states, index, loads, axes.n_direction, fallbacks)
    if fallbacks:
        first = states[fallbacks[0]]
        warnings.warn(
            f"build_force_table: at {len(fallbacks)} of {len(states)} nodes the JFO film "
            f"has no solution; the table holds the Swift-Stieber film's loads there "
            f"(first at e = ({first[0]:.4g}, {first[1]:.4g}) m, "
            f"v = ({first[2]:.4g}, {first[3]:.4g}) m/s)",
            RuntimeWarning,
            stacklevel=2,
        )
    node_loads = _fill(axes, index, loads, order)
    force_scale = 2.0 * geometry.radius * geometry.length * kernel.problem.p_scale
    torque_scale = clearance * force_scale
    eps = np.tanh(axes.xi_nodes())
    weight = (1.0 - eps**2) ** axes.weight_exponent
    scaled = node_loads * weight[:, None, None, None, None]
    scaled[..., :2] /= force_scale
    scaled[..., 2:] /= torque_scale
    return ForceTable(
        axes=axes,
        node_loads=node_loads,
        coef=spline_coefficients(scaled),
        clearance=clearance,
        velocity_scale=v_scale,
        half_omega=half_omega,
        force_scale=force_scale,
        torque_scale=torque_scale,
        fingerprint=fingerprint,
        description=words,
        build_seconds=time.perf_counter() - t0,
        cold_starts=cold,
        fallback_nodes=len(fallbacks),
        mended_nodes=mended,
    )


class ForceTableCache:
    """Force tables kept in a folder, one ``.npz`` file per fingerprint.

    :meth:`get_or_build` loads the table of the given inputs if the folder holds it
    (its fingerprint checked on load) and otherwise builds and saves it, so a run-up
    builds each film's table once and later runs reuse it.
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)

    def path(self, fingerprint: str) -> Path:
        """The file of the table with this fingerprint."""
        return self.folder / f"force-table-{fingerprint[:24]}.npz"

    def get_or_build(self, geometry: FilmGeometry, **inputs) -> ForceTable:
        """The table of ``build_force_table(geometry, **inputs)``, from disk if there."""
        fingerprint, _ = table_fingerprint(geometry, **inputs)
        path = self.path(fingerprint)
        if path.exists():
            return load_force_table(path, fingerprint=fingerprint)
        table = build_force_table(geometry, **inputs)
        self.folder.mkdir(parents=True, exist_ok=True)
        # write then rename, so a reader never meets a half-written file
        fd, tmp = tempfile.mkstemp(dir=self.folder, suffix=".npz.tmp")
        os.close(fd)
        table.save(tmp)
        Path(tmp).replace(path)
        return table
