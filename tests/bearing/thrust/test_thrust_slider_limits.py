"""Wide-pad limit of the polar solver against infinitely wide slider theory.

How the infinitely wide slider is emulated: a pad of mean radius 1 m, 10 mm wide
and 10 mm long (beta = 0.01 rad), with both radial edges SEALED (zero pressure
gradient, so no side leakage). The slider of the closed forms then has
``U = R_m Omega``, ``B = R_m beta``, ``L = R_o - R_i``. Curvature leaves the
speed and pad length varying by +-0.5 % across the width, which changes the
integrated load by O((L / 2 R_m)^2) = 2.5e-5 only; the rest of the difference is
the O(dtheta^2) discretisation error, about 1e-4 on 200 intervals (measured).
Tolerance 1e-3: ten times what remains, well inside the 1 % the reference asks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from turborotor.bearing.thrust import (
    EdgeCondition,
    ThrustGrid,
    ThrustPadGeometry,
    solve_thrust_pad,
)

R_M, WIDTH, ARC = 1.0, 0.01, 0.01
MU, OMEGA, H0 = 0.01, 10.0, 10e-6
U, B = R_M * OMEGA, R_M * ARC
GRID = ThrustGrid(n_r=5, n_theta=201)
#: see the module docstring
WIDE_PAD_RTOL = 1e-3


def wide_pad(k: float, taper_fraction: float) -> ThrustPadGeometry:
    """A sealed-edge pad whose inlet film is ``k`` times its land film H0."""
    return ThrustPadGeometry(
        n_pads=1,
        inner_radius=R_M - WIDTH / 2,
        outer_radius=R_M + WIDTH / 2,
        pad_arc=ARC,
        taper_fraction=taper_fraction,
        taper_height=(k - 1.0) * H0,
        inner_edge=EdgeCondition.SEALED,
        outer_edge=EdgeCondition.SEALED,
    )


def slider_1d(k: float, taper_fraction: float, mu=lambda x: MU) -> tuple[float, float, float]:
    """1-D Reynolds solution of a taper-flat slider by quadrature: (W/L, F/L, q).

    ``dp/dx = 6 mu U / h^2 - 12 mu q / h^3`` with ``p(0) = p(B) = 0`` fixes the
    flow ``q``; then ``W/L = int (B - x) p' dx`` (by parts) and the runner friction
    ``F/L = int (mu U / h + h p' / 2) dx``.
    """
    a = taper_fraction * B

    def h(x):
        return H0 + (k - 1.0) * H0 * max(a - x, 0.0) / a

    def integral(f):
        return quad(f, 0.0, B, points=[a], epsabs=0.0, epsrel=1e-13, limit=200)[0]

    q = 0.5 * U * integral(lambda x: mu(x) / h(x) ** 2) / integral(lambda x: mu(x) / h(x) ** 3)

    def dp(x):
        return 6.0 * mu(x) * U / h(x) ** 2 - 12.0 * mu(x) * q / h(x) ** 3

    load = integral(lambda x: (B - x) * dp(x))
    friction = integral(lambda x: mu(x) * U / h(x) + 0.5 * h(x) * dp(x))
    return load, friction, q


@pytest.mark.parametrize(
    ("k", "published"), [(1.5, 0.13116), (2.0, 0.15888), (3.0, 0.14792), (2.189, 0.16024)]
)
def test_inclined_slider_load(k, published):
    sol = solve_thrust_pad(wide_pad(k, 1.0), c_min=H0, viscosity=MU, omega=OMEGA, grid=GRID)
    closed = 6.0 / (k - 1.0) ** 2 * (math.log(k) - 2.0 * (k - 1.0) / (k + 1.0))
    # the closed form against the table of the reference (5 digits)
    assert closed == pytest.approx(published, abs=0.5e-5)
    dimensionless = sol.load * H0**2 / (MU * U * B**2 * WIDTH)
    assert dimensionless == pytest.approx(closed, rel=WIDE_PAD_RTOL)


@pytest.mark.parametrize("k", [1.5, 2.0, 3.0])
def test_inclined_slider_friction_and_flow(k):
    sol = solve_thrust_pad(wide_pad(k, 1.0), c_min=H0, viscosity=MU, omega=OMEGA, grid=GRID)
    friction = (
        MU * U * B * WIDTH / (H0 * (k - 1.0)) * (4.0 * math.log(k) - 6.0 * (k - 1.0) / (k + 1.0))
    )
    if k == 2.0:  # the reference's printed value, 4 digits
        assert friction * H0 / (MU * U * B * WIDTH) == pytest.approx(0.7726, abs=0.5e-4)
    # friction force on the runner at the mean radius = torque / R_m
    assert sol.friction_torque / R_M == pytest.approx(friction, rel=WIDE_PAD_RTOL)
    flow = U * H0 * k / (k + 1.0) * WIDTH
    assert sol.flows.inflow_leading == pytest.approx(flow, rel=WIDE_PAD_RTOL)
    assert sol.flows.outflow_trailing == pytest.approx(flow, rel=WIDE_PAD_RTOL)
    # sealed edges: no side leakage beyond round-off of the edge flux balance
    assert abs(sol.flows.side_leakage) < 1e-12 * flow


def test_taper_flat_slider_load():
    sol = solve_thrust_pad(wide_pad(2.0, 0.8), c_min=H0, viscosity=MU, omega=OMEGA, grid=GRID)
    dimensionless = sol.load * H0**2 / (MU * U * B**2 * WIDTH)
    load, friction, q = slider_1d(2.0, 0.8)
    # the quadrature against the reference's printed 0.1897 (4 digits)
    assert load * H0**2 / (MU * U * B**2) == pytest.approx(0.1897, abs=0.5e-4)
    assert dimensionless == pytest.approx(0.1897, rel=WIDE_PAD_RTOL)
    assert sol.friction_torque / R_M == pytest.approx(friction * WIDTH, rel=WIDE_PAD_RTOL)
    assert sol.flows.inflow_leading == pytest.approx(q * WIDTH, rel=WIDE_PAD_RTOL)


def test_peak_of_taper_flat_slider_is_at_the_end_of_the_taper():
    geometry = wide_pad(2.0, 0.8)
    sol = solve_thrust_pad(geometry, c_min=H0, viscosity=MU, omega=OMEGA, grid=GRID)
    # 1-D theory: p' = 0 where h = 2q/U, which on a taper-flat pad with k = 2 lies on the
    # taper; the nearest node to the analytic maximum is the discrete peak (one node spacing)
    _, _, q = slider_1d(2.0, 0.8)
    h_star = 2.0 * q / U
    x_star = 0.8 * B * (1.0 - (h_star - H0) / H0)
    assert sol.peak_angle * R_M == pytest.approx(x_star, abs=B / (GRID.n_theta - 1))


def test_viscosity_field_along_the_pad():
    """A viscosity falling along the pad (oil heating as it flows) against 1-D quadrature."""

    def mu(x):
        return MU * math.exp(-0.8 * x / B)

    geometry = wide_pad(2.0, 0.8)
    r, theta = GRID.nodes(geometry)
    field = np.array([[mu(R_M * t) for t in theta] for _ in r])
    sol = solve_thrust_pad(geometry, c_min=H0, viscosity=field, omega=OMEGA, grid=GRID)
    load, friction, q = slider_1d(2.0, 0.8, mu)
    # face viscosity is the harmonic mean of its nodes: a further O(dtheta^2) error, still
    # ~1e-4 on this grid; same tolerance as the isoviscous pad
    assert sol.load == pytest.approx(load * WIDTH, rel=WIDE_PAD_RTOL)
    assert sol.friction_torque / R_M == pytest.approx(friction * WIDTH, rel=WIDE_PAD_RTOL)
    assert sol.flows.inflow_leading == pytest.approx(q * WIDTH, rel=WIDE_PAD_RTOL)
