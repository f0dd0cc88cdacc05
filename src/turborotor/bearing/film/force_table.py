r"""A precomputed force table of one film: tensor cubic B-splines over its state space.

The transient evaluates a film's force, friction torques and force Jacobian at the
journal's relative position ``e`` and velocity ``de/dt`` millions of times per run-up;
:func:`~.force.film_force` costs a Newton solve each. A :class:`ForceTable` holds that
function sampled once per film geometry and operating condition
(:func:`~.force_table_build.build_force_table`) and :func:`table_force` evaluates it
in compiled code in about a microsecond.

Axes. With ``h = c - e cos(theta - phi)`` the quasi-static Reynolds equation reads

.. math::

    \nabla \cdot \left(\frac{h^3}{12 \mu} \nabla p\right)
    = \frac{\Omega}{2} \frac{\partial h}{\partial \theta} + \frac{\partial h}{\partial t}
    = -\mathbf{u} \cdot \mathbf{n}(\theta) + \frac{\Omega}{2}\frac{\partial c}{\partial\theta},
    \qquad \mathbf{u} = \dot{\mathbf{e}} - \frac{\Omega}{2}\, \hat z \times \mathbf{e},

(``Omega = omega_j + omega_b``, ``n = (cos theta, sin theta)``): the position and
the velocity act on a full film only through ``u``, the journal's velocity
relative to a forward whirl at half the entrainment speed (exactly for the
Reynolds and half-Sommerfeld films; the JFO content is carried by the surface speed,
so there approximately). A half-Sommerfeld film without supply pressure is then
positively homogeneous in ``u``: its force is a cone, ``|u| G(e, u / |u|)``, kinked
at ``u = 0``, which supply pressure rounds over a small region. The table's
coordinates follow that structure,

.. math::

    \xi = \operatorname{artanh}\varepsilon, \quad \varepsilon = |e| / c, \qquad
    \phi = \operatorname{atan2}(e_y, e_x), \qquad
    \sigma = \sqrt{\rho / \rho_{max}}, \quad \rho = |\mathbf{u}| / V, \qquad
    \psi = \operatorname{atan2}(u_y, u_x) = \chi + \frac{\beta}{2} \sin 2(\chi - \phi),
    \quad \beta = \beta_0 \varepsilon^2,

with ``c`` the smallest clearance of the film (every node lies inside the film
everywhere), ``V = c omega_ref`` and ``omega_ref = |Omega|`` (or a reference speed
for a film that does not rotate, the pinned ring's outer film). ``xi`` clusters the
nodes towards the wall as ``1 - eps^2 = 1 / cosh^2 xi``: the forces grow like
``(1 - eps^2)^{-k}`` there, which is ``exp(2 k xi)``, smooth in ``xi``. In
``(rho, psi)`` the cone is linear along each ray, and ``sigma`` clusters nodes
towards ``u = 0``, where supply pressure rounds it. Near the wall the force changes
fastest with the direction of ``u`` where ``u`` is tangential (the pressure zone
swings across the minimum film): ``chi`` puts up to ``1 / (1 - beta_0)`` times more
nodes there, and none of this stretch at the centre, where the position angle must
drop out (so that the Jacobian stays finite through ``e = 0``). The ``xi`` axis runs
over the whole diameter (the point ``(-xi, phi)`` is ``(xi, phi + pi)``) and the
``sigma`` axis over ``[-1, 1]`` (even), so the centre of the film and ``u = 0`` are
interior points of the table; the mirrored nodes are copies, not solves. ``phi`` and
``chi`` are periodic. Grooves, feed pressure and clearance or viscosity fields break
the rotational symmetry of the film, so the position needs both coordinates.

Values. The table holds ``g = (F_x / F_s, F_y / F_s, T_j / T_s, T_b / T_s)
(1 - eps^2)^k`` with ``F_s = 2 R L P_s`` (``P_s`` the film's pressure scale, which
covers wedge, squeeze and supply pressures), ``T_s = c F_s`` and ``k`` the weight
exponent (2: the short-bearing radial wedge force and most of the squeeze force
grow with that power), and interpolates it with a tensor product of uniform cubic
B-splines (not-a-knot ends, periodic in ``phi`` and ``chi``): fourth order, twice
continuously differentiable, so the Jacobian of the interpolant is continuous
(a Rosenbrock integrator differentiates the force).

Outside the table. Beyond ``eps_max`` (in ``xi``) and beyond ``rho_max`` (in
``rho``) the spline continues linearly from the table's edge (value and slope kept,
the interpolant stays continuously differentiable) and the call returns
:data:`EXTRAPOLATED`; from ``eps_limit`` (0.999) on, the state is evaluated at
``eps_limit`` on the same ray and the call returns :data:`OUTSIDE_CLEARANCE`;
non-finite input gives NaN outputs and :data:`INVALID`. Nothing is returned
silently out of range.

Smoothness. The Reynolds film with half-Sommerfeld or JFO cavitation is smooth in
the state except where the cavitated region appears or vanishes, where its force
has a kink (one-sided derivatives); there the spline rounds the kink over about one
node spacing. The discrete film force also has the small steps of cells changing
side of cavitation. The measured errors are in the tests and the benchmark.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numba as nb
import numpy as np

__all__ = [
    "EXTRAPOLATED",
    "INVALID",
    "OK",
    "OUTSIDE_CLEARANCE",
    "ForceTable",
    "TableAxes",
    "TableData",
    "load_force_table",
    "table_force",
    "table_forces",
]

#: status codes of :func:`table_force`
OK, EXTRAPOLATED, OUTSIDE_CLEARANCE, INVALID = 0, 1, 2, 3

#: version of the table layout and file format (part of every fingerprint); 2: the
#: build mends nodes on another branch of the film's solutions
#: (``force_table_build._mend_branches``), so tables of version 1 are built again
FORMAT_VERSION = 2


@dataclass(frozen=True, slots=True, kw_only=True)
class TableAxes:
    """Nodes of a force table.

    Parameters
    ----------
    n_radius : int
        Nodes from the centre to ``eps_max``, both included (>= 3); the ``xi`` axis
        holds ``2 n_radius - 1`` nodes over the diameter.
    eps_max : float
        Largest eccentricity ratio of the nodes, in (0, 0.999).
    n_angle : int
        Nodes of the position angle around the circumference (even, >= 8).
    n_speed : int
        Nodes of ``sigma = sqrt(rho / rho_max)`` from 0 to 1, both included (>= 3).
    n_direction : int
        Nodes of the direction ``psi`` of the relative squeeze velocity (>= 8).
    rho_max : float
        Largest relative squeeze speed ``|u| / (c omega_ref)`` of the nodes (> 0).
    direction_stretch : float
        ``beta_0`` of the direction coordinate ``chi``,
        ``psi = chi + (beta / 2) sin 2 (chi - phi)`` with ``beta = beta_0 eps^2``, in
        [0, 1): towards the wall the nodes are up to ``1 / (1 - beta_0)`` times denser
        where ``u`` is tangential to ``e`` than where it is radial.
    weight_exponent : float
        ``k`` of the weight ``(1 - eps^2)^k`` of the tabulated values (>= 0).
    """

    n_radius: int = 7
    eps_max: float = 0.95
    n_angle: int = 40
    n_speed: int = 4
    n_direction: int = 36
    rho_max: float = 1.0
    direction_stretch: float = 0.9
    weight_exponent: float = 2.0

    def __post_init__(self) -> None:
        _int_at_least("n_radius", self.n_radius, 3)
        _int_at_least("n_angle", self.n_angle, 8)
        _int_at_least("n_speed", self.n_speed, 3)
        _int_at_least("n_direction", self.n_direction, 8)
        for name in ("n_angle", "n_direction"):
            if getattr(self, name) % 2:
                raise ValueError(f"TableAxes.{name} must be even, got {getattr(self, name)}")
        beta = self.direction_stretch
        if not (isinstance(beta, int | float) and 0.0 <= beta < 1.0):
            raise ValueError(f"TableAxes.direction_stretch must lie in [0, 1), got {beta!r}")
        for name, low, high in (("eps_max", 0.0, EPS_LIMIT), ("rho_max", 0.0, math.inf)):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and low < value < high):
                raise ValueError(f"TableAxes.{name} must lie in ({low}, {high}), got {value!r}")
        k = self.weight_exponent
        if not (isinstance(k, int | float) and math.isfinite(k) and k >= 0):
            raise ValueError(f"TableAxes.weight_exponent must be finite and >= 0, got {k!r}")

    @property
    def xi_max(self) -> float:
        """Outermost node of the radial coordinate, ``artanh(eps_max)``."""
        return math.atanh(self.eps_max)

    def xi_nodes(self) -> np.ndarray:
        """Radial coordinate of the nodes over the diameter, shape (2 n_radius - 1,)."""
        return np.linspace(-self.xi_max, self.xi_max, 2 * self.n_radius - 1)

    def angle_nodes(self) -> np.ndarray:
        """Position angles of the nodes, shape (n_angle,), rad."""
        return np.arange(self.n_angle) * (2.0 * math.pi / self.n_angle)

    def sigma_nodes(self) -> np.ndarray:
        """Speed coordinate of the nodes over ``[-1, 1]``, shape (2 n_speed - 1,)."""
        return np.linspace(-1.0, 1.0, 2 * self.n_speed - 1)

    def direction_nodes(self) -> np.ndarray:
        """Nodes of the direction coordinate ``chi``, shape (n_direction,), rad."""
        return np.arange(self.n_direction) * (2.0 * math.pi / self.n_direction)

    def direction(self, chi, phi, eps):
        """Direction ``psi`` of ``u`` at ``chi`` for the position ``(eps, phi)``, rad."""
        beta = self.direction_stretch * np.asarray(eps) ** 2
        return chi + 0.5 * beta * np.sin(2.0 * (chi - phi))

    @property
    def shape(self) -> tuple[int, int, int, int]:
        """Nodes along the four axes (mirrored halves included)."""
        return (2 * self.n_radius - 1, self.n_angle, 2 * self.n_speed - 1, self.n_direction)

    @property
    def solves(self) -> int:
        """Film solves of a build without rotational symmetry (``xi, sigma >= 0``; the
        nodes at ``sigma = 0`` are one state for every direction)."""
        return self.n_radius * self.n_angle * ((self.n_speed - 1) * self.n_direction + 1)


def _int_at_least(name: str, value: object, low: int) -> None:
    if not isinstance(value, int) or isinstance(value, bool) or value < low:
        raise ValueError(f"TableAxes.{name} must be an integer >= {low}, got {value!r}")


#: eccentricity ratio from which a state is clamped (:data:`OUTSIDE_CLEARANCE`)
EPS_LIMIT = 0.999


class TableData(NamedTuple):
    """What :func:`table_force` reads: the spline coefficients and the scales.

    ``coef`` has shape ``(n_xi + 2, n_angle, n_sigma + 2, n_direction, 4)``
    (``n_xi = 2 n_radius - 1``, ``n_sigma = 2 n_speed - 1``; the non-periodic axes
    carry one ghost coefficient at each end); the last axis is
    ``(F_x, F_y, T_j, T_b)`` in the table's units.
    """

    coef: np.ndarray
    xi_max: float
    xi_step: float
    rho_max: float  # largest |u| / V of the nodes
    direction_stretch: float  # beta of chi
    clearance: float  # c, m
    velocity_scale: float  # V = c omega_ref, m/s
    half_omega: float  # (omega_j + omega_b) / 2, rad/s
    force_scale: float  # F_s, N
    torque_scale: float  # T_s, N m
    weight_exponent: float
    eps_limit: float


@dataclass(frozen=True, slots=True, kw_only=True)
class ForceTable:
    """A film's force table: nodes, spline coefficients, scales and what built it.

    Attributes
    ----------
    axes : TableAxes
    node_loads : ndarray, shape ``axes.shape + (4,)``
        ``(F_x, F_y, T_j, T_b)`` at the nodes, N and N m, from
        :func:`~.force.film_force` (``[i, j, p, q]``: ``xi_i``, ``phi_j``, ``sigma_p``,
        ``psi_q``).
    coef : ndarray
        B-spline coefficients of the weighted, scaled values (:class:`TableData`).
    clearance, velocity_scale, half_omega, force_scale, torque_scale : float
        ``c`` (m), ``V`` (m/s), ``(omega_j + omega_b) / 2`` (rad/s), ``F_s`` (N),
        ``T_s`` (N m).
    fingerprint : str
        SHA-256 of everything that built the table (geometry, viscosity and
        clearance fields, speeds, cavitation, grid, tolerance, axes, format).
    description : str
        The same inputs in words (JSON), for a person reading the file.
    build_seconds : float
        Wall time of the build.
    cold_starts : int
        Nodes whose warm-started solve stalled and that were solved from scratch or
        by continuation.
    fallback_nodes : int
        Nodes where the mass-conserving (JFO) film equations have no solution and
        the table holds the Swift-Stieber film's loads instead
        (:func:`~.force_table_build.build_force_table`).
    mended_nodes : int
        Nodes whose first solution lay on another branch of the film's solutions than
        their neighbours' and that were solved again from a neighbour
        (:func:`~.force_table_build._mend_branches`).
    """

    axes: TableAxes
    node_loads: np.ndarray
    coef: np.ndarray
    clearance: float
    velocity_scale: float
    half_omega: float
    force_scale: float
    torque_scale: float
    fingerprint: str
    description: str = ""
    build_seconds: float = math.nan
    cold_starts: int = 0
    fallback_nodes: int = 0
    mended_nodes: int = 0

    def __post_init__(self) -> None:
        n_xi, n_phi, n_sigma, n_psi = self.axes.shape
        expect = {
            "node_loads": (n_xi, n_phi, n_sigma, n_psi, 4),
            "coef": (n_xi + 2, n_phi, n_sigma + 2, n_psi, 4),
        }
        for name, shape in expect.items():
            arr = np.ascontiguousarray(getattr(self, name), dtype=float)
            if arr.shape != shape:
                raise ValueError(f"ForceTable.{name} must have shape {shape}, got {arr.shape}")
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def data(self) -> TableData:
        """The arguments of :func:`table_force` in compiled code."""
        a = self.axes
        return TableData(
            coef=self.coef,
            xi_max=a.xi_max,
            xi_step=2.0 * a.xi_max / (2 * a.n_radius - 2),
            rho_max=float(a.rho_max),
            direction_stretch=float(a.direction_stretch),
            clearance=self.clearance,
            velocity_scale=self.velocity_scale,
            half_omega=self.half_omega,
            force_scale=self.force_scale,
            torque_scale=self.torque_scale,
            weight_exponent=float(a.weight_exponent),
            eps_limit=EPS_LIMIT,
        )

    def __call__(self, eccentricity, velocity=(0.0, 0.0)) -> tuple[np.ndarray, np.ndarray, int]:
        """``(loads (4,), J (2, 4), status)`` at one state, from Python."""
        out, jac = np.empty(4), np.empty((2, 4))
        ex, ey = (float(x) for x in eccentricity)
        vx, vy = (float(x) for x in velocity)
        status = table_force(self.data, ex, ey, vx, vy, out, jac)
        return out, jac, int(status)

    def save(self, path: str | Path) -> Path:
        """Write the table to one ``.npz`` file (no pickles); returns its path."""
        path = Path(path)
        meta = {
            "format": FORMAT_VERSION,
            "axes": dataclasses.asdict(self.axes),
            "scales": [
                self.clearance,
                self.velocity_scale,
                self.half_omega,
                self.force_scale,
                self.torque_scale,
            ],
            "fingerprint": self.fingerprint,
            "description": self.description,
            "build_seconds": self.build_seconds,
            "cold_starts": self.cold_starts,
            "fallback_nodes": self.fallback_nodes,
            "mended_nodes": self.mended_nodes,
        }
        with path.open("wb") as f:
            np.savez(f, node_loads=self.node_loads, coef=self.coef, meta=np.array(json.dumps(meta)))
        return path


def load_force_table(path: str | Path, *, fingerprint: str | None = None) -> ForceTable:
    """Read a table written by :meth:`ForceTable.save`.

    Raises ``ValueError`` if the file's format is not this one's, or if
    ``fingerprint`` is given and the file's differs (a table of other inputs).
    """
    with np.load(Path(path), allow_pickle=False) as f:
        meta = json.loads(str(f["meta"]))
        if meta.get("format") != FORMAT_VERSION:
            raise ValueError(
                f"{path}: force table format {meta.get('format')!r}, expected {FORMAT_VERSION}"
            )
        if fingerprint is not None and meta["fingerprint"] != fingerprint:
            raise ValueError(
                f"{path}: the table was built from other inputs (fingerprint "
                f"{meta['fingerprint'][:12]}..., expected {fingerprint[:12]}...)"
            )
        clearance, v_scale, half_omega, f_scale, t_scale = meta["scales"]
        return ForceTable(
            axes=TableAxes(**meta["axes"]),
            node_loads=f["node_loads"],
            coef=f["coef"],
            clearance=clearance,
            velocity_scale=v_scale,
            half_omega=half_omega,
            force_scale=f_scale,
            torque_scale=t_scale,
            fingerprint=meta["fingerprint"],
            description=meta["description"],
            build_seconds=meta["build_seconds"],
            cold_starts=meta["cold_starts"],
            fallback_nodes=meta["fallback_nodes"],
            mended_nodes=meta["mended_nodes"],
        )


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _weights(s, n, w, dw):
    """Uniform cubic B-spline weights at table coordinate ``s`` (in node steps from the
    first node) of an axis of ``n`` nodes with a ghost coefficient at each end.

    Writes ``w``, ``dw`` (d/ds) of the four coefficients from the returned index;
    beyond the end nodes the spline continues linearly. Returns ``(index, outside)``.
    """
    outside = False
    shift = 0.0
    if s < 0.0:
        shift, s, outside = s, 0.0, True
    elif s > n - 1.0:
        shift, s, outside = s - (n - 1.0), n - 1.0, True
    i = min(int(s), n - 2)
    t = s - i
    _basis(t, w, dw)
    if outside:
        for q in range(4):
            w[q] += shift * dw[q]
    return i, outside


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _basis(t, w, dw):
    u = 1.0 - t
    t2 = t * t
    w[0] = u * u * u / 6.0
    w[1] = (3.0 * t2 * t - 6.0 * t2 + 4.0) / 6.0
    w[2] = (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0) / 6.0
    w[3] = t2 * t / 6.0
    dw[0] = -0.5 * u * u
    dw[1] = 1.5 * t2 - 2.0 * t
    dw[2] = -1.5 * t2 + t + 0.5
    dw[3] = 0.5 * t2


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _speed_weights(rho, data, w, dw):
    """Weights of the speed axis at ``rho = |u| / V``, their derivatives d/d rho.

    ``sigma = sqrt(rho / rho_max)`` on a uniform axis over ``[-1, 1]``; beyond
    ``rho_max`` the spline continues linearly in ``rho``. Returns ``(index, outside)``.
    """
    n = data.coef.shape[2] - 2
    step = 2.0 / (n - 1)
    rho = max(rho, 1e-12)
    outside = rho > data.rho_max
    sigma = 1.0 if outside else math.sqrt(rho / data.rho_max)
    s = (sigma + 1.0) / step
    i = min(int(s), n - 2)
    _basis(s - i, w, dw)
    dsdrho = 1.0 / (step * 2.0 * sigma * data.rho_max)
    for q in range(4):
        dw[q] *= dsdrho
        if outside:
            w[q] += (rho - data.rho_max) * dw[q]
    return i, outside


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _contract(coef, i0, j0, p0, q0, w, dw, acc):
    """Tensor sum of the 4^4 coefficients from ``(i0, j0, p0, q0)`` (``j``, ``q`` periodic).

    ``w``, ``dw``: (4, 4) weights and their derivatives per axis. ``acc`` (5, 4):
    value and its derivatives along the four axes of each of the four outputs.
    """
    n_phi = coef.shape[1]
    n_psi = coef.shape[3]
    s0 = np.empty(4)
    s1 = np.empty(4)
    for r in range(5):
        for o in range(4):
            acc[r, o] = 0.0
    for a in range(4):
        for b in range(4):
            j = (j0 - 1 + b) % n_phi
            wab = w[0, a] * w[1, b]
            dab = dw[0, a] * w[1, b]
            adb = w[0, a] * dw[1, b]
            for p in range(4):
                for o in range(4):
                    s0[o] = 0.0
                    s1[o] = 0.0
                for d in range(4):
                    q = (q0 - 1 + d) % n_psi
                    wq, dq = w[3, d], dw[3, d]
                    for o in range(4):
                        c = coef[i0 + a, j, p0 + p, q, o]
                        s0[o] += wq * c
                        s1[o] += dq * c
                wp, dp = w[2, p], dw[2, p]
                for o in range(4):
                    acc[0, o] += wab * wp * s0[o]
                    acc[1, o] += dab * wp * s0[o]
                    acc[2, o] += adb * wp * s0[o]
                    acc[3, o] += wab * dp * s0[o]
                    acc[4, o] += wab * wp * s1[o]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def table_force(data, ex, ey, vx, vy, out, J):
    """Film force, friction torques and force Jacobian from a table.

    Parameters
    ----------
    data : TableData
        ``ForceTable.data``.
    ex, ey, vx, vy : float
        Journal centre relative to the bearing centre, m, and its velocity, m/s.
    out : ndarray, shape (4,)
        Output ``(F_x, F_y, T_j, T_b)``, N and N m, as :func:`~.force.film_force`.
    J : ndarray, shape (2, 4)
        Output ``dF / d(e_x, e_y, v_x, v_y)`` of the interpolant (so ``K = -J[:, :2]``,
        ``C = -J[:, 2:]``), N/m and N s/m.

    Returns
    -------
    status : int
        ``OK`` (0); ``EXTRAPOLATED`` (1: beyond ``eps_max`` or ``rho_max``, the
        table's edges continued linearly); ``OUTSIDE_CLEARANCE`` (2: ``eps >=
        eps_limit``, evaluated at ``eps_limit`` on the same ray, radial derivative
        zero); ``INVALID`` (3: non-finite input, NaN outputs).
    """
    if not (math.isfinite(ex) and math.isfinite(ey) and math.isfinite(vx) and math.isfinite(vy)):
        out[:] = np.nan
        J[:, :] = np.nan
        return INVALID
    c = data.clearance
    r = math.hypot(ex, ey)
    phi = math.atan2(ey, ex) if r > 0.0 else 0.0
    # at the very centre the angle derivative is divided by r: a floor keeps it finite
    eps = max(r / c, 1e-9)
    status = OK
    clamped = eps >= data.eps_limit
    if clamped:
        eps = data.eps_limit
        status = OUTSIDE_CLEARANCE
    xi = math.atanh(eps)
    # the squeeze velocity relative to the half-speed forward whirl, units of V
    ux = (vx + data.half_omega * ey) / data.velocity_scale
    uy = (vy - data.half_omega * ex) / data.velocity_scale
    rho = math.hypot(ux, uy)
    psi = math.atan2(uy, ux) if rho > 0.0 else 0.0
    w = np.empty((4, 4))
    dw = np.empty((4, 4))
    i0, out_xi = _weights((xi + data.xi_max) / data.xi_step, data.coef.shape[0] - 2, w[0], dw[0])
    j0 = _periodic_weights(phi, data.coef.shape[1], w[1], dw[1])
    p0, out_rho = _speed_weights(rho, data, w[2], dw[2])
    beta = data.direction_stretch * eps * eps
    y, dchi = _direction(psi - phi, beta)
    q0 = _periodic_weights(y + phi, data.coef.shape[3], w[3], dw[3])
    # d chi / d xi at fixed psi and phi (beta = beta_0 tanh^2 xi)
    dbeta = 2.0 * data.direction_stretch * eps * (1.0 - eps * eps)
    chain = (dchi, -0.5 * dbeta * math.sin(2.0 * y) * dchi)
    if status == OK and (out_xi or out_rho):
        status = EXTRAPOLATED
    acc = np.empty((5, 4))
    _contract(data.coef, i0, j0, p0, q0, w, dw, acc)
    _to_physical(data, acc, chain, xi, eps, phi, max(rho, 1e-12), psi, clamped, out, J)
    return status


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _direction(angle, beta):
    """``chi`` with ``chi + (beta / 2) sin 2 chi = angle`` (Newton), and d chi / d angle."""
    chi = angle
    for _ in range(30):
        g = chi + 0.5 * beta * math.sin(2.0 * chi) - angle
        chi -= g / (1.0 + beta * math.cos(2.0 * chi))
        if abs(g) < 1e-15:
            break
    return chi, 1.0 / (1.0 + beta * math.cos(2.0 * chi))


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _periodic_weights(angle, n, w, dw):
    """Weights of a periodic axis of ``n`` nodes at ``angle``, d/d angle; returns the cell."""
    step = 2.0 * math.pi / n
    s = (angle % (2.0 * math.pi)) / step
    j = int(s)
    _basis(s - j, w, dw)
    for q in range(4):
        dw[q] /= step
    return j


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _to_physical(data, acc, chain, xi, eps, phi, rho, psi, clamped, out, J):
    """Undo the weight and the scales; chain rule from table to Cartesian coordinates.

    ``acc`` rows: value, d/d(xi node steps), d/d phi, d/d rho, d/d chi (each at fixed
    other table coordinates); ``chain``: ``d chi / d psi`` and ``d chi / d xi`` (and
    ``d chi / d phi = 1 - d chi / d psi``).
    """
    k2 = 2.0 * data.weight_exponent
    grow = math.cosh(xi) ** k2  # 1 / (1 - eps^2)^k
    slope = k2 * math.tanh(xi)  # d ln(grow) / d xi
    for o in range(4):
        scale = data.force_scale if o < 2 else data.torque_scale
        out[o] = scale * grow * acc[0, o]
    c = data.clearance
    r = eps * c
    dxi_dr = 0.0 if clamped else 1.0 / (c * (1.0 - eps * eps))
    cos, sin = math.cos(phi), math.sin(phi)
    cpsi, spsi = math.cos(psi), math.sin(psi)
    v = data.velocity_scale
    for o in range(2):
        f = data.force_scale * grow
        d_chi = f * acc[4, o]
        d_xi = f * (acc[1, o] / data.xi_step + slope * acc[0, o]) + d_chi * chain[1]
        d_r = d_xi * dxi_dr
        d_psi = d_chi * chain[0]
        d_phi = f * acc[2, o] + d_chi * (1.0 - chain[0])  # at fixed psi
        d_rho = f * acc[3, o] / v  # per m/s of |u|
        # dF/du (= dF/dv)
        dux = d_rho * cpsi - d_psi * spsi / (rho * v)
        duy = d_rho * spsi + d_psi * cpsi / (rho * v)
        J[o, 2] = dux
        J[o, 3] = duy
        # dF/de at fixed v: at fixed u, plus u's dependence on e
        J[o, 0] = d_r * cos - d_phi * sin / r - data.half_omega * duy
        J[o, 1] = d_r * sin + d_phi * cos / r + data.half_omega * dux


@nb.njit(cache=True, error_model="numpy", nogil=True)
def table_forces(data, states, out, J, status):
    """:func:`table_force` over a batch of states (a sampled orbit, many rotor variants).

    ``states`` (N, 4) rows ``(e_x, e_y, v_x, v_y)``; outputs ``out`` (N, 4), ``J``
    (N, 2, 4) and ``status`` (N,) int, as :func:`table_force` per row.
    """
    for i in range(states.shape[0]):
        status[i] = table_force(
            data, states[i, 0], states[i, 1], states[i, 2], states[i, 3], out[i], J[i]
        )
