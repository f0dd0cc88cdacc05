r"""The short-bearing estimate of the static equilibrium (spec page 04): the transient's start.

The rotor's weight is shared by its two bearings as the reactions of a beam on
two supports, :math:`a_k W`. Each film carries its load at the eccentricity ratio
of the short (Ocvirk) bearing whose modified Sommerfeld number

.. math::

    \sigma = \frac{\mu \Omega L R}{4 F} \left(\frac{L}{c}\right)^2
           = \frac{(1 - \varepsilon^2)^2}
                  {\varepsilon \sqrt{16 \varepsilon^2 + \pi^2 (1 - \varepsilon^2)}}

it has (:math:`\Omega` the sum of the film's surface speeds), found by bisection,
at the attitude angle :math:`\phi = \arctan(\pi \sqrt{1 - \varepsilon^2} / (4
\varepsilon))` measured from the load line in the direction of rotation. The inner
film places the journal in the ring, the outer film the ring in the casing (a
pinned ring's outer film turning at its equivalent spin ratio, which stands for
the pin's stiffness); the journal's position relative to the casing is their
vector sum, with gravity along -y and rotation from +x to +y,

.. math::

    e_x = e_j \sin\phi_j + e_r \sin\phi_r, \qquad
    e_y = -e_j \cos\phi_j - e_r \cos\phi_r .

These bearing displacements are interpolated linearly along each body and the
rotor's elastic sag on rigid (pinned) supports at its journals is added. The
full nonlinear equilibrium is solved from this estimate (Newton on rotor, ring and
film forces); where the short-bearing theory holds the two agree.

References
----------
.. [1] F. W. Ocvirk, "Short-bearing approximation for full journal bearings",
   NACA TN 2808, 1952.
.. [2] J. M. Vance, F. J. Zeidan, B. Murphy, *Machinery Vibration and
   Rotordynamics*, Wiley, 2010, ch. 5 (modified Sommerfeld number of the short
   bearing).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from turborotor.model import Body, ConnectionKind, RotorSystem
from turborotor.rotor.assembly import body_matrices
from turborotor.rotor.dofmap import DofMap

__all__ = [
    "ShortFilm",
    "StaticEstimate",
    "elastic_sag",
    "modified_sommerfeld",
    "short_bearing_eccentricity",
    "static_estimate",
    "support_shares",
]

#: standard gravity, m/s^2
STANDARD_GRAVITY = 9.80665


@dataclass(frozen=True, slots=True, kw_only=True)
class ShortFilm:
    """One film as the short-bearing estimate sees it (at its operating condition).

    Parameters
    ----------
    radius, length, clearance : float
        Journal radius, axial length and radial clearance, m.
    viscosity : float
        Effective viscosity, Pa s.
    """

    radius: float
    length: float
    clearance: float
    viscosity: float

    def __post_init__(self) -> None:
        for name in ("radius", "length", "clearance", "viscosity"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"film {name} must be positive and finite, got {value!r}")

    def sommerfeld(self, omega: float, load: float) -> float:
        """The modified Sommerfeld number at entrainment ``omega`` (rad/s) and ``load`` (N)."""
        if load <= 0:
            return math.inf
        return (self.viscosity * omega * self.length * self.radius / (4.0 * load)) * (
            self.length / self.clearance
        ) ** 2


def modified_sommerfeld(eps: float | np.ndarray) -> float | np.ndarray:
    """The short bearing's modified Sommerfeld number at eccentricity ratio ``eps``."""
    eps = np.asarray(eps, dtype=float)
    with np.errstate(divide="ignore"):
        out = (1 - eps**2) ** 2 / (eps * np.sqrt(16 * eps**2 + np.pi**2 * (1 - eps**2)))
    return float(out) if out.ndim == 0 else out


def short_bearing_eccentricity(sigma: float, tol: float = 1e-14) -> tuple[float, int]:
    """The eccentricity ratio whose modified Sommerfeld number is ``sigma``, by bisection.

    ``sigma(eps)`` falls monotonically from infinity at 0 to 0 at 1, so bisection on
    (0, 1) halves the bracket each step: 47 steps reach ``tol = 1e-14``.

    Returns
    -------
    eps : float
    iterations : int
    """
    if not sigma > 0:
        raise ValueError(f"the modified Sommerfeld number must be positive, got {sigma!r}")
    if math.isinf(sigma):
        return 0.0, 0
    low, high, k = 0.0, 1.0, 0
    while high - low > tol:
        mid = 0.5 * (low + high)
        if modified_sommerfeld(mid) > sigma:
            low = mid
        else:
            high = mid
        k += 1
    return 0.5 * (low + high), k


def _short_attitude(eps: float) -> float:
    return math.atan2(math.pi * math.sqrt(1 - eps**2), 4 * eps)


def support_shares(body: Body, stations: tuple[int, int]) -> tuple[float, float]:
    """Shares of the body's weight carried at two support stations (beam reactions).

    The reactions of a body on two point supports balance its weight and its
    moment about either support, whatever its elasticity: ``a_1 = (z_2 - z_cm) /
    (z_2 - z_1)``, ``a_2 = 1 - a_1``.
    """
    z = body.positions
    z1, z2 = float(z[stations[0]]), float(z[stations[1]])
    if z1 == z2:
        raise ValueError(f"body {body.name!r}: the two supports are at the same position")
    a1 = (z2 - body.center_of_mass) / (z2 - z1)
    return a1, 1.0 - a1


def elastic_sag(body: Body, stations: tuple[int, int], gravity: float) -> np.ndarray:
    """Deflection of ``body`` under its weight on pinned supports at two stations.

    The translations x, y at the supports are held, the rotations free; gravity
    acts along -y as the consistent load ``-g M r_y`` of a unit y translation
    ``r_y``.

    Returns
    -------
    ndarray, shape (4 n_stations,)
        In the body's DOFs ``4 station + direction`` (x, y, theta_x, theta_y).
    """
    mats = body_matrices(body)
    n = mats.n_dof
    r_y = np.zeros(n)
    r_y[1::4] = 1.0
    load = -gravity * (mats.M @ r_y)
    held = [4 * s + d for s in stations for d in (0, 1)]
    free = np.setdiff1d(np.arange(n), held)
    K = mats.K.toarray()
    q = np.zeros(n)
    q[free] = np.linalg.solve(K[np.ix_(free, free)], load[free])
    return q


@dataclass(frozen=True, slots=True, kw_only=True)
class StaticEstimate:
    """The estimated static state.

    Attributes
    ----------
    displacement : ndarray, shape (n_dof,)
        Every DOF of the system in :class:`~turborotor.rotor.dofmap.DofMap` order, m
        and rad.
    journal_eccentricity, ring_eccentricity : dict
        Per bearing label: eccentricity ratio of the inner film (journal in the
        ring) and of the outer film (ring in the casing).
    journal_position, ring_position : dict
        Per bearing label: ``(x, y)`` of the journal and of the ring relative to the
        casing, m.
    loads : dict
        Per bearing label: ``(inner film load, outer film load)``, N.
    bisection_steps : int
        The most steps any film's bisection took.
    """

    displacement: np.ndarray
    journal_eccentricity: dict[str, float]
    ring_eccentricity: dict[str, float]
    journal_position: dict[str, np.ndarray]
    ring_position: dict[str, np.ndarray]
    loads: dict[str, tuple[float, float]]
    bisection_steps: int


def _film_position(film: ShortFilm, omega: float, load: float) -> tuple[np.ndarray, float, int]:
    """Journal-in-sleeve position ``(x, y)``, m, its eccentricity ratio and steps."""
    eps, steps = short_bearing_eccentricity(film.sommerfeld(omega, load))
    if eps == 0.0:
        return np.zeros(2), 0.0, steps
    phi = _short_attitude(eps)
    e = eps * film.clearance
    return np.array([e * math.sin(phi), -e * math.cos(phi)]), eps, steps


def _films_by_bearing(system: RotorSystem):
    inner, outer = {}, {}
    for conn in system.connections:
        if conn.kind is ConnectionKind.INNER_FILM:
            inner[conn.bearing] = conn
        elif conn.kind is ConnectionKind.OUTER_FILM:
            outer[conn.bearing] = conn
    if len(inner) != 2:
        raise ValueError(
            f"the static estimate needs two bearings with inner films, found {sorted(inner)}"
        )
    return inner, outer


def _rigid_line(z: np.ndarray, z_a: float, z_b: float, at_a, at_b) -> np.ndarray:
    """(n, 4) DOFs of the straight line through ``at_a`` at ``z_a`` and ``at_b`` at
    ``z_b`` (x, y linear in z; theta_x = -dy/dz, theta_y = dx/dz as in
    :mod:`turborotor.rotor.timoshenko`)."""
    at_a, at_b = np.asarray(at_a, dtype=float), np.asarray(at_b, dtype=float)
    w = ((z - z_a) / (z_b - z_a))[:, None]
    slope = (at_b - at_a) / (z_b - z_a)
    out = np.empty((z.size, 4))
    out[:, :2] = (1 - w) * at_a[None, :] + w * at_b[None, :]
    out[:, 2], out[:, 3] = -slope[1], slope[0]
    return out


def static_estimate(
    system: RotorSystem,
    films: Mapping[str, ShortFilm],
    speed: float,
    *,
    ring_speed_ratio: float = 0.0,
    outer_spin_ratio: float = 0.01,
    gravity: float = STANDARD_GRAVITY,
) -> StaticEstimate:
    """The short-bearing estimate of the static equilibrium at shaft ``speed`` (rad/s).

    Parameters
    ----------
    system : RotorSystem
        Rotor with two bearings; each bearing label has an inner film (rotor station
        to ring station) and, with a ring, an outer film (ring station to casing).
    films : mapping
        ``films[connection name]``: each film's :class:`ShortFilm` at this speed.
    speed : float
        Shaft speed, rad/s.
    ring_speed_ratio : float
        Ring speed over shaft speed: 0 for a pinned (semi-floating) ring.
    outer_spin_ratio : float
        The outer film's entrainment over the shaft speed for a pinned ring: the
        equivalent spin that stands for the pin's restraint (0.01 in the source).
    gravity : float
        Along -y, m/s^2.

    Returns
    -------
    StaticEstimate
    """
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be positive and finite (rad/s), got {speed!r}")
    inner, outer = _films_by_bearing(system)
    labels = sorted(inner, key=lambda b: float(system.rotor.positions[inner[b].a.station]))
    journal_stations = tuple(inner[b].a.station for b in labels)
    shares = support_shares(system.rotor, journal_stations)
    ring = system.ring
    ring_shares = (0.0, 0.0)
    if ring is not None:
        ring_shares = support_shares(ring, tuple(inner[b].b.station for b in labels))
    spin = ring_speed_ratio if ring_speed_ratio > 0 else outer_spin_ratio
    journal, ring_pos, eps_j, eps_r, loads, steps = {}, {}, {}, {}, {}, 0
    for label, share, ring_share in zip(labels, shares, ring_shares, strict=True):
        w_inner = share * system.rotor.mass * gravity
        rel, eps_j[label], k1 = _film_position(
            films[inner[label].name], speed * (1 + ring_speed_ratio), w_inner
        )
        at_ring, eps_r[label], k2 = np.zeros(2), 0.0, 0
        w_outer = w_inner + (ring_share * ring.mass * gravity if ring is not None else 0.0)
        if label in outer:
            at_ring, eps_r[label], k2 = _film_position(
                films[outer[label].name], speed * spin, w_outer
            )
        journal[label], ring_pos[label] = at_ring + rel, at_ring
        loads[label] = (w_inner, w_outer if label in outer else 0.0)
        steps = max(steps, k1, k2)
    dof_map = DofMap.from_bodies(list(system.bodies.values()))
    q = np.zeros(dof_map.n_dof)
    z = system.rotor.positions
    za, zb = (float(z[s]) for s in journal_stations)
    line = _rigid_line(z, za, zb, journal[labels[0]], journal[labels[1]])
    sag = elastic_sag(system.rotor, journal_stations, gravity)
    q[dof_map.body_dofs(system.rotor.name)] = line.ravel() + sag
    if ring is not None:
        zr = ring.positions
        ra, rb = (float(zr[inner[b].b.station]) for b in labels)
        line = _rigid_line(zr, ra, rb, ring_pos[labels[0]], ring_pos[labels[1]])
        q[dof_map.body_dofs(ring.name)] = line.ravel()
    return StaticEstimate(
        displacement=q,
        journal_eccentricity=eps_j,
        ring_eccentricity=eps_r,
        journal_position=journal,
        ring_position=ring_pos,
        loads=loads,
        bisection_steps=steps,
    )
