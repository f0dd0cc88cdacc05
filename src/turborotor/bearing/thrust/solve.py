"""Solve a thrust pad for a land film, or find the land film that carries a load.

The pad pressure comes from :mod:`turborotor.bearing.thrust.reynolds`; this module
sets the edge conditions, integrates load, friction and flows, and wraps the
result in a frozen :class:`ThrustPadSolution`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numba
import numpy as np
import scipy.optimize as so
import xarray as xr

from turborotor.bearing.thrust.complementarity import solve_complementarity
from turborotor.bearing.thrust.geometry import EdgeCondition, ThrustPadGeometry
from turborotor.bearing.thrust.reynolds import (
    PadOperator,
    build_operator,
    control_volume_bounds,
    film_at,
    film_integral_at,
    flux_residual,
    pad_statics,
)
from turborotor.model._validate import require_positive
from turborotor.model.grids import ThrustGrid

__all__ = [
    "ThrustPadFlows",
    "ThrustPadSolution",
    "ThrustSolveError",
    "find_c_min",
    "solve_thrust_pad",
]


_DEFAULT_GRID = ThrustGrid()


class ThrustSolveError(RuntimeError):
    """A thrust pad solve or load search that could not deliver a valid answer."""


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustPadFlows:
    """Volume flows of a pad (or of all pads), m^3/s.

    ``inflow_leading`` enters at the leading edge; ``outflow_trailing`` leaves at
    the trailing edge; ``leakage_inner`` and ``leakage_outer`` leave through the
    inner and outer radius (negative where oil enters, e.g. from a supplied inner
    edge). ``imbalance = inflow - outflow - leakages`` is round-off for a full
    film; with cavitation it is minus the oil that the Swift-Stieber condition
    creates in the ruptured zone (that condition does not conserve mass).
    """

    inflow_leading: float
    outflow_trailing: float
    leakage_inner: float
    leakage_outer: float

    @property
    def imbalance(self) -> float:
        """inflow - outflow - side leakages, m^3/s."""
        return self.inflow_leading - self.outflow_trailing - self.leakage_inner - self.leakage_outer

    @property
    def side_leakage(self) -> float:
        """Leakage through both radial edges, m^3/s."""
        return self.leakage_inner + self.leakage_outer

    def scaled(self, factor: float) -> ThrustPadFlows:
        """All flows times ``factor`` (e.g. the number of pads)."""
        return ThrustPadFlows(
            inflow_leading=factor * self.inflow_leading,
            outflow_trailing=factor * self.outflow_trailing,
            leakage_inner=factor * self.leakage_inner,
            leakage_outer=factor * self.leakage_outer,
        )


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustPadSolution:
    """Pressure field and integral results of a set of identical thrust pads, SI.

    Load, torque, power and :attr:`flows` are for all pads; :attr:`pad_flows`
    for one. Arrays are read-only; ``pressure[i, j]`` is at ``r[i]``, ``theta[j]``.
    """

    geometry: ThrustPadGeometry
    grid: ThrustGrid
    c_min: float
    omega: float
    cavitation_pressure: float
    r: np.ndarray
    theta: np.ndarray
    film: np.ndarray
    viscosity: np.ndarray
    pressure: np.ndarray
    cavitated: np.ndarray
    load: float
    peak_pressure: float
    peak_radius: float
    peak_angle: float
    friction_torque: float
    pad_flows: ThrustPadFlows
    iterations: int
    converged: bool

    def __post_init__(self) -> None:
        for name in ("r", "theta", "film", "viscosity", "pressure", "cavitated"):
            getattr(self, name).setflags(write=False)

    @property
    def load_per_pad(self) -> float:
        """Axial load of one pad, N."""
        return self.load / self.geometry.n_pads

    @property
    def drag_power(self) -> float:
        """Viscous drag power of all pads, ``friction_torque * omega``, W."""
        return self.friction_torque * self.omega

    @property
    def flows(self) -> ThrustPadFlows:
        """Flows of all pads, m^3/s."""
        return self.pad_flows.scaled(self.geometry.n_pads)

    @property
    def specific_load(self) -> float:
        """Load over total pad area, W/(A_pad N_pad), Pa."""
        return self.load / (self.geometry.pad_area * self.geometry.n_pads)

    @property
    def mean_viscosity(self) -> float:
        """Area-weighted mean viscosity over the pad, Pa s."""
        # np.average's own arithmetic, without its overheads
        area = _cell_area(self)
        return float(np.multiply(self.viscosity, area).sum() / area.sum())

    @property
    def mean_film(self) -> float:
        """Area-weighted mean film thickness, m."""
        weights = pad_statics(self.geometry, self.grid).column_area
        return float(np.multiply(self.film, weights).sum() / weights.sum())

    @property
    def mean_shear_rate(self) -> float:
        """Couette shear rate at the mean radius and mean film, Omega R_m / h_mean, 1/s."""
        return abs(self.omega) * self.geometry.mean_radius / self.mean_film

    def to_dataset(self) -> xr.Dataset:
        """The solution as an ``xarray.Dataset`` with dims ``("r", "theta")``, SI units."""
        dims = ("r", "theta")
        scalars = {
            "c_min": (self.c_min, "m"),
            "omega": (self.omega, "rad/s"),
            "load": (self.load, "N"),
            "peak_pressure": (self.peak_pressure, "Pa"),
            "peak_radius": (self.peak_radius, "m"),
            "peak_angle": (self.peak_angle, "rad"),
            "friction_torque": (self.friction_torque, "N m"),
            "drag_power": (self.drag_power, "W"),
        }
        for name in ("inflow_leading", "outflow_trailing", "leakage_inner", "leakage_outer"):
            scalars[name] = (getattr(self.flows, name), "m^3/s")
        scalars["flow_imbalance"] = (self.flows.imbalance, "m^3/s")
        data = {name: ((), value, {"units": unit}) for name, (value, unit) in scalars.items()}
        data["pressure"] = (dims, np.array(self.pressure), {"units": "Pa"})
        data["viscosity"] = (dims, np.array(self.viscosity), {"units": "Pa s"})
        data["cavitated"] = (dims, np.array(self.cavitated))
        data["film_thickness"] = (("theta",), np.array(self.film), {"units": "m"})
        coords = {
            "r": ("r", np.array(self.r), {"units": "m"}),
            "theta": ("theta", np.array(self.theta), {"units": "rad"}),
        }
        attrs = {
            "analysis": "thrust pad Reynolds (polar finite volumes, Swift-Stieber)",
            "n_pads": self.geometry.n_pads,
            "converged": int(self.converged),
            "active_set_iterations": self.iterations,
            "note": "load, torque, power and flows are for all pads",
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)


def _cell_area(solution: ThrustPadSolution) -> np.ndarray:
    return pad_statics(solution.geometry, solution.grid).cell_area


def _viscosity_field(viscosity: float | np.ndarray, grid: ThrustGrid) -> np.ndarray:
    shape = (grid.n_r, grid.n_theta)
    if isinstance(viscosity, float | int) and not isinstance(viscosity, bool):
        if not (math.isfinite(viscosity) and viscosity > 0):
            raise ValueError("viscosity must be positive and finite everywhere")
        return np.full(shape, float(viscosity))
    mu = np.array(viscosity, dtype=float)  # a copy: the solution freezes its own
    if mu.ndim == 0:
        mu = np.full(shape, float(mu))
    elif mu.shape != shape:
        raise ValueError(f"viscosity field has shape {mu.shape}, the grid needs {shape}")
    if not np.all(np.isfinite(mu) & (mu > 0)):
        raise ValueError("viscosity must be positive and finite everywhere")
    return mu


@functools.lru_cache(maxsize=64)
def _edge_pressures(geometry: ThrustPadGeometry, grid: ThrustGrid) -> tuple[np.ndarray, np.ndarray]:
    """Mask and values of the nodes with prescribed pressure (read-only, cached).

    The leading and trailing edges (grooves) are ambient, corners included: a
    supplied inner edge meets the grooves at ambient pressure.
    """
    shape = (grid.n_r, grid.n_theta)
    fixed = np.zeros(shape, dtype=bool)
    values = np.full(shape, geometry.ambient_pressure)
    level = {EdgeCondition.AMBIENT: geometry.ambient_pressure}
    level[EdgeCondition.SUPPLY] = geometry.supply_pressure
    for row, edge in ((0, geometry.inner_edge), (-1, geometry.outer_edge)):
        if edge is not EdgeCondition.SEALED:
            fixed[row, :] = True
            values[row, :] = level[edge]
    fixed[:, 0] = fixed[:, -1] = True
    values[:, 0] = values[:, -1] = geometry.ambient_pressure
    fixed.setflags(write=False)
    values.setflags(write=False)
    return fixed, values


def _pad_flows(op: PadOperator, pressure: np.ndarray, fixed: np.ndarray) -> ThrustPadFlows:
    """Edge flows from the flux balance of the edge control volumes.

    The outflow through an edge node's boundary faces is minus the net outflow
    through its interior faces, so the sum over the pad closes discretely. A
    corner volume is booked to the leading or trailing edge.
    """
    lead, trail, inner, outer = _edge_flows(
        op.theta_conductance, op.radial_conductance, op.couette_flux, pressure, fixed
    )
    return ThrustPadFlows(
        inflow_leading=float(lead),
        outflow_trailing=float(trail),
        leakage_inner=float(inner),
        leakage_outer=float(outer),
    )


@numba.njit(cache=True, nogil=True)
def _edge_flows(g_t, g_r, c_t, pressure, fixed):  # pragma: no cover - compiled
    """(leading inflow, trailing outflow, inner, outer leakage) of :func:`_pad_flows`."""
    net = flux_residual(g_t, g_r, c_t, pressure)
    n_r, n_t = net.shape
    lead = trail = inner = outer = 0.0
    for i in range(n_r):
        if fixed[i, 0]:
            lead += net[i, 0]
        if fixed[i, n_t - 1]:
            trail -= net[i, n_t - 1]
    for j in range(1, n_t - 1):
        if fixed[0, j]:
            inner -= net[0, j]
        if fixed[n_r - 1, j]:
            outer -= net[n_r - 1, j]
    return lead, trail, inner, outer


def _friction_torque_reference(
    geometry: ThrustPadGeometry,
    grid: ThrustGrid,
    *,
    c_min: float,
    omega: float,
    viscosity: np.ndarray,
    pressure: np.ndarray,
) -> float:
    """Torque of one pad on the collar, N m (positive opposes the collar's motion).

    .. math::

        T = \\iint \\left[\\frac{\\mu \\Omega r^3}{h}
            + \\frac{h r}{2}\\frac{\\partial p}{\\partial \\theta}\\right] dr\\, d\\theta

    the shear stress on the collar times ``r`` (spec 02 gives the power
    ``P_th = T Omega``). The Couette part uses exact film integrals per volume;
    the pressure part a midpoint rule on the faces between nodes. The full film
    is assumed also where the Swift-Stieber zone is cavitated.
    """
    r_s, r_n, th_w, th_e = control_volume_bounds(geometry, grid)
    r4 = 0.25 * (r_n**4 - r_s**4)
    inv_h = geometry.film_integral(th_w, th_e, c_min, -1)
    couette = omega * np.sum(viscosity * r4[:, None] * inv_h[None, :])
    _, theta = grid.nodes(geometry)
    h_face = geometry.film(0.5 * (theta[1:] + theta[:-1]), c_min)
    r_int = 0.5 * (r_n**2 - r_s**2)
    poiseuille = np.sum(0.5 * h_face[None, :] * r_int[:, None] * np.diff(pressure, axis=1))
    return float(couette + poiseuille)


@numba.njit(cache=True, nogil=True)
def _torque_kernel(
    theta, r_s, r_n, th_w, th_e, c_min, slope, kink, omega, viscosity, pressure
):  # pragma: no cover - compiled
    """Compiled :func:`_friction_torque_reference` (same quadratures), N m per pad."""
    n_r, n_t = pressure.shape
    couette = 0.0
    for j in range(n_t):
        inv_h = film_integral_at(th_w[j], th_e[j], c_min, slope, kink, -1)
        for i in range(n_r):
            r4 = 0.25 * (r_n[i] ** 4 - r_s[i] ** 4)
            couette += viscosity[i, j] * r4 * inv_h
    poiseuille = 0.0
    for j in range(n_t - 1):
        h_face = film_at(0.5 * (theta[j + 1] + theta[j]), c_min, slope, kink)
        for i in range(n_r):
            r_int = 0.5 * (r_n[i] ** 2 - r_s[i] ** 2)
            poiseuille += 0.5 * h_face * r_int * (pressure[i, j + 1] - pressure[i, j])
    return omega * couette + poiseuille


def _friction_torque(
    geometry: ThrustPadGeometry,
    grid: ThrustGrid,
    *,
    c_min: float,
    omega: float,
    viscosity: np.ndarray,
    pressure: np.ndarray,
) -> float:
    """Torque of one pad on the collar, N m: :func:`_friction_torque_reference`, compiled."""
    st = pad_statics(geometry, grid)
    return float(
        _torque_kernel(
            st.theta,
            st.r_s,
            st.r_n,
            st.th_w,
            st.th_e,
            float(c_min),
            geometry.slope,
            geometry.taper_arc,
            float(omega),
            viscosity,
            pressure,
        )
    )


def solve_thrust_pad(
    geometry: ThrustPadGeometry,
    *,
    c_min: float,
    viscosity: float | np.ndarray,
    omega: float,
    grid: ThrustGrid | None = None,
    cavitation_pressure: float | None = None,
) -> ThrustPadSolution:
    """Pressure, load, friction and flows of the pads for land film ``c_min``.

    Parameters
    ----------
    geometry : ThrustPadGeometry
    c_min : float
        Land (minimum) film thickness C_MIN, m.
    viscosity : float or ndarray (n_r, n_theta)
        Viscosity, Pa s, uniform or at the grid nodes.
    omega : float
        Collar speed relative to the pad, rad/s (shaft speed for a semi-floating
        ring, ``Omega_S - Omega_R`` for a floating ring). A negative speed runs
        the collar from the trailing to the leading edge.
    grid : ThrustGrid, optional
    cavitation_pressure : float, optional
        Swift-Stieber floor of the pressure, Pa; the ambient pressure by default.

    Returns
    -------
    ThrustPadSolution
        ``converged`` is False, and the field the last iterate, if the cavitation
        set did not settle.
    """
    grid = grid or _DEFAULT_GRID
    geometry.check_film(c_min)
    if not math.isfinite(omega):
        raise ValueError(f"omega must be finite, got {omega!r}")
    p_cav = geometry.ambient_pressure if cavitation_pressure is None else cavitation_pressure
    if not math.isfinite(p_cav) or p_cav > geometry.ambient_pressure:
        raise ValueError(
            f"cavitation_pressure ({p_cav!r} Pa) must be finite and not above the "
            f"ambient pressure ({geometry.ambient_pressure:g} Pa)"
        )
    mu = _viscosity_field(viscosity, grid)
    op = build_operator(geometry, grid, c_min=c_min, fluidity=1.0 / mu, omega=omega)
    fixed, p_edge = _edge_pressures(geometry, grid)
    result = solve_complementarity(op, fixed, p_edge, p_cav=p_cav)
    p = result.pressure
    st = pad_statics(geometry, grid)
    r, theta = st.r, st.theta  # read-only, shared by the solutions on this pad and grid
    peak = np.unravel_index(int(np.argmax(p)), p.shape)
    torque = _friction_torque(geometry, grid, c_min=c_min, omega=omega, viscosity=mu, pressure=p)
    n = geometry.n_pads
    return ThrustPadSolution(
        geometry=geometry,
        grid=grid,
        c_min=float(c_min),
        omega=float(omega),
        cavitation_pressure=float(p_cav),
        r=r,
        theta=theta,
        film=geometry.film(theta, c_min),
        viscosity=mu,
        pressure=p,
        cavitated=result.cavitated,
        load=n * float(np.sum((p - geometry.ambient_pressure) * op.cell_area)),
        peak_pressure=float(p[peak]),
        peak_radius=float(r[peak[0]]),
        peak_angle=float(theta[peak[1]]),
        friction_torque=n * torque,
        pad_flows=_pad_flows(op, p, fixed),
        iterations=result.iterations,
        converged=result.converged,
    )


def find_c_min(
    geometry: ThrustPadGeometry,
    *,
    load: float,
    viscosity: float | np.ndarray,
    omega: float,
    grid: ThrustGrid | None = None,
    cavitation_pressure: float | None = None,
    bounds: tuple[float, float] = (1e-8, 1e-3),
    rtol: float = 1e-10,
) -> ThrustPadSolution:
    """The solution whose pads together carry ``load`` (N).

    The load falls monotonically as the land film ``C_MIN`` opens, so the root
    of ``ln W(C_MIN) - ln W_target`` in ``ln C_MIN`` is bracketed (expanding by a
    factor 4 from the taper depth within ``bounds``, m) and then refined by
    Brent's method to ``rtol`` on ``C_MIN``.

    Raises
    ------
    ThrustSolveError
        If no land film inside ``bounds`` carries the load, or a pad solve fails
        to converge.
    """
    require_positive("load", load)
    lo_bound = max(bounds[0], -geometry.taper_height * (1.0 + 1e-9))
    hi_bound = bounds[1]
    if not 0.0 < lo_bound < hi_bound:
        raise ValueError(f"bounds must satisfy 0 < low < high, got {bounds!r}")
    cache: dict[float, ThrustPadSolution] = {}

    def residual(log_c: float) -> float:
        c = math.exp(log_c)
        sol = solve_thrust_pad(
            geometry,
            c_min=c,
            viscosity=viscosity,
            omega=omega,
            grid=grid,
            cavitation_pressure=cavitation_pressure,
        )
        if not sol.converged:
            raise ThrustSolveError(f"pad solve did not converge at c_min = {c:g} m")
        cache[log_c] = sol
        if sol.load <= 0.0:
            return -1e3  # a finite stand-in for ln(0): keeps Brent's method well defined
        return math.log(sol.load / load)

    a, b = _bracket(residual, geometry, lo_bound, hi_bound, load, cache)
    log_c = so.brentq(residual, a, b, xtol=rtol * 0.1, rtol=rtol, maxiter=200)
    if log_c not in cache:
        residual(log_c)
    return cache[log_c]


def _bracket(residual, geometry, lo_bound, hi_bound, load, cache) -> tuple[float, float]:
    """Expand ``[c, 4 c]`` from the taper depth until the load residual changes sign."""
    lo, hi = math.log(lo_bound), math.log(hi_bound)
    start = min(max(abs(geometry.taper_height), lo_bound * 4.0), hi_bound / 4.0)
    a = b = math.log(start)
    f_a = f_b = residual(a)
    step = math.log(4.0)
    while f_a < 0.0 and a > lo:
        b, f_b = a, f_a
        a = max(a - step, lo)
        f_a = residual(a)
    while f_b > 0.0 and b < hi:
        a, f_a = b, f_b
        b = min(b + step, hi)
        f_b = residual(b)
    if f_a < 0.0 or f_b > 0.0:
        loads = ", ".join(f"{math.exp(k):.3g} m: {s.load:.4g} N" for k, s in sorted(cache.items()))
        raise ThrustSolveError(
            f"no c_min in [{lo_bound:g}, {hi_bound:g}] m carries {load:g} N (loads found: {loads})"
        )
    return a, b
