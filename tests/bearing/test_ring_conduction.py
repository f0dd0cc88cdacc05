"""Ring conduction against closed forms, a manufactured 3-D solution and conservation."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import xarray as xr
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.special import iv, ivp

from turborotor.bearing.thermal.ring_conduction import (
    Convection,
    factorize_ring_conduction,
    solve_ring_conduction,
)
from turborotor.bearing.thermal.ring_grid import RingGrid

# Case A ring (spec 05): bore 6.015 mm, outside 10.920 mm, brass
R_I, R_O, KAPPA = 3.0075e-3, 5.46e-3, 58.1

INSULATED = Convection(h=0.0, fluid_temperature=np.nan)


def _grid(n_r=6, n_theta=12, z_edges=None, clustering=0.0) -> RingGrid:
    z_edges = np.linspace(0.0, 7e-3, 9) if z_edges is None else z_edges
    return RingGrid(
        inner_radius=R_I,
        outer_radius=R_O,
        n_r=n_r,
        n_theta=n_theta,
        z_edges=z_edges,
        wall_clustering=clustering,
    )


# --- 1-D closed forms ------------------------------------------------------------------------
# The radial and circumferential conductances are those of exact cylindrical shells and the
# axial ones those of a slab, so the discrete solution of a 1-D problem is exact: the only error
# left is round-off, amplified by the condition number of the matrix (about 1e3 for these
# grids), hence a relative tolerance of 1e-11 (~ 1e3 * 1e4 * eps with margin for the
# ratio of the largest to the smallest conductance).
EXACT_RTOL = 1e-11


@pytest.mark.parametrize("n_r", [1, 3, 8])
@pytest.mark.parametrize("n_theta", [1, 12])
@pytest.mark.parametrize("clustering", [0.0, 0.6])
def test_radial_log_profile_with_fixed_surfaces(n_r, n_theta, clustering):
    grid = _grid(n_r=n_r, n_theta=n_theta, clustering=clustering)
    t_i, t_o = 160.0, 120.0
    res = solve_ring_conduction(
        grid,
        KAPPA,
        bore=Convection(h=np.inf, fluid_temperature=t_i),
        outer=Convection(h=np.inf, fluid_temperature=t_o),
        face_min=INSULATED,
        face_max=INSULATED,
    )
    exact = t_i + (t_o - t_i) * np.log(grid.r / R_I) / math.log(R_O / R_I)
    np.testing.assert_allclose(
        res.temperature, exact[:, None, None] + 0 * res.temperature, rtol=EXACT_RTOL
    )
    length = grid.z_edges[-1] - grid.z_edges[0]
    q_exact = 2 * math.pi * KAPPA * length * (t_i - t_o) / math.log(R_O / R_I)
    assert res.bore_heat_total == pytest.approx(q_exact, rel=EXACT_RTOL)
    assert res.outer_heat_total == pytest.approx(-q_exact, rel=EXACT_RTOL)
    np.testing.assert_allclose(res.bore_temperature, t_i, rtol=EXACT_RTOL)
    np.testing.assert_allclose(res.outer_temperature, t_o, rtol=EXACT_RTOL)


@pytest.mark.parametrize(("h_i", "h_o"), [(2e4, 3e3), (1e3, 1e5), (5e4, 5e4)])
def test_radial_series_resistance(h_i, h_o):
    grid = _grid(n_r=5, n_theta=4, clustering=0.4)
    t_fi, t_fo = 190.0, 120.0
    res = solve_ring_conduction(
        grid,
        KAPPA,
        bore=Convection(h=h_i, fluid_temperature=t_fi),
        outer=Convection(h=h_o, fluid_temperature=t_fo),
        face_min=INSULATED,
        face_max=INSULATED,
    )
    length = grid.z_edges[-1] - grid.z_edges[0]
    # film, wall and film resistances in series, per unit length: 1/(2 pi) of the sum below
    resistance = (1 / (h_i * R_I) + math.log(R_O / R_I) / KAPPA + 1 / (h_o * R_O)) / (
        2 * math.pi * length
    )
    q = (t_fi - t_fo) / resistance
    assert res.bore_heat_total == pytest.approx(q, rel=EXACT_RTOL)
    np.testing.assert_allclose(
        res.bore_temperature, t_fi - q / (h_i * 2 * math.pi * R_I * length), rtol=EXACT_RTOL
    )
    np.testing.assert_allclose(
        res.outer_temperature, t_fo + q / (h_o * 2 * math.pi * R_O * length), rtol=EXACT_RTOL
    )


def test_axial_slab_on_a_nonuniform_grid():
    rng = np.random.default_rng(3)
    z_edges = np.cumsum(np.r_[0.0, rng.uniform(0.2e-3, 2e-3, 11)])
    grid = _grid(n_r=3, n_theta=6, z_edges=z_edges)
    h1, h2, t1, t2 = 4e3, 1.5e4, 200.0, 110.0
    res = solve_ring_conduction(
        grid,
        KAPPA,
        bore=INSULATED,
        outer=INSULATED,
        face_min=Convection(h=h1, fluid_temperature=t1),
        face_max=Convection(h=h2, fluid_temperature=t2),
    )
    area = math.pi * (R_O**2 - R_I**2)
    length = z_edges[-1] - z_edges[0]
    q = area * (t1 - t2) / (1 / h1 + length / KAPPA + 1 / h2)
    assert res.face_min_heat_total == pytest.approx(q, rel=EXACT_RTOL)
    t_wall = t1 - q / (h1 * area)
    exact = t_wall - q / (KAPPA * area) * (grid.z - z_edges[0])
    np.testing.assert_allclose(res.temperature, np.broadcast_to(exact, grid.shape), rtol=EXACT_RTOL)
    # the axial flow through every internal plane is the same q
    for z in z_edges[1:-1]:
        assert res.axial_heat_flow(z) == pytest.approx(q, rel=EXACT_RTOL)


# --- manufactured 3-D solution ---------------------------------------------------------------
# T = 150 + 20 I0(kr) cos(kz)/I0(kR_o) + 25 (r/R_o)^3 cos(3 theta)(1 + z/L)
#         + 15 I2(kr) sin(2 theta + 0.3) sin(kz)/I2(kR_o)
# Each term is harmonic: I_n(kr) cos(n theta) cos(kz) solves Laplace's equation (modified
# Bessel), and r^n cos(n theta) times a linear function of z does too.
L_Z = 8e-3
K_Z = math.pi / L_Z


def _t_exact(r, th, z):
    return (
        150.0
        + 20.0 * iv(0, K_Z * r) * np.cos(K_Z * z) / iv(0, K_Z * R_O)
        + 25.0 * (r / R_O) ** 3 * np.cos(3 * th) * (1 + z / L_Z)
        + 15.0 * iv(2, K_Z * r) * np.sin(2 * th + 0.3) * np.sin(K_Z * z) / iv(2, K_Z * R_O)
    )


def _grad_exact(r, th, z):
    """(dT/dr, dT/dz)."""
    a, b = iv(0, K_Z * R_O), iv(2, K_Z * R_O)
    d_r = (
        20.0 * K_Z * ivp(0, K_Z * r) * np.cos(K_Z * z) / a
        + 75.0 * r**2 / R_O**3 * np.cos(3 * th) * (1 + z / L_Z)
        + 15.0 * K_Z * ivp(2, K_Z * r) * np.sin(2 * th + 0.3) * np.sin(K_Z * z) / b
    )
    d_z = (
        -20.0 * K_Z * iv(0, K_Z * r) * np.sin(K_Z * z) / a
        + 25.0 * (r / R_O) ** 3 * np.cos(3 * th) / L_Z
        + 15.0 * K_Z * iv(2, K_Z * r) * np.sin(2 * th + 0.3) * np.cos(K_Z * z) / b
    )
    return d_r, d_z


def _exact_heat_totals(z_min, z_max, z_plane):
    """Heat into the ring through each surface and the +z flow through z_plane, by quadrature.

    Gauss-Legendre in r and z (40 points, exact to far below the discretisation errors for
    these smooth integrands) and the trapezoidal rule in theta (spectral for periodic ones).
    """
    x, w = np.polynomial.legendre.leggauss(40)
    th = np.linspace(0.0, 2 * math.pi, 64, endpoint=False)
    w_th = 2 * math.pi / th.size
    z = 0.5 * (z_max - z_min) * x + 0.5 * (z_max + z_min)
    w_z = 0.5 * (z_max - z_min) * w
    r = 0.5 * (R_O - R_I) * x + 0.5 * (R_O + R_I)
    w_r = 0.5 * (R_O - R_I) * w
    TH, Z = np.meshgrid(th, z, indexing="ij")
    RR, TH2 = np.meshgrid(r, th, indexing="ij")
    area_side = w_th * w_z[None, :]
    area_face = (w_r * r)[:, None] * w_th
    return {
        "bore": np.sum(-KAPPA * _grad_exact(R_I, TH, Z)[0] * R_I * area_side),
        "outer": np.sum(KAPPA * _grad_exact(R_O, TH, Z)[0] * R_O * area_side),
        "face_min": np.sum(-KAPPA * _grad_exact(RR, TH2, z_min)[1] * area_face),
        "face_max": np.sum(KAPPA * _grad_exact(RR, TH2, z_max)[1] * area_face),
        "plane": np.sum(-KAPPA * _grad_exact(RR, TH2, z_plane)[1] * area_face),
    }


def _manufactured_errors(grid: RingGrid, z_plane: float) -> dict[str, float]:
    th, z, r = grid.theta, grid.z, grid.r
    z0, z1 = grid.z_edges[0], grid.z_edges[-1]
    TH, Z = np.meshgrid(th, z, indexing="ij")
    RR, TH2 = np.meshgrid(r, th, indexing="ij")
    # varying H on the bore, fixed temperature outside, finite H on the faces: every kind
    # of condition at once; T_f = T + kappa dT/dn / H makes the exact T satisfy the Robin law
    h_bore = 2e4 * (1 + 0.5 * np.cos(TH))
    h_face = 5e3 * (1 + 0.3 * np.sin(TH2))
    res = solve_ring_conduction(
        grid,
        KAPPA,
        bore=Convection(
            h=h_bore,
            fluid_temperature=_t_exact(R_I, TH, Z) - KAPPA * _grad_exact(R_I, TH, Z)[0] / h_bore,
        ),
        outer=Convection(h=np.inf, fluid_temperature=_t_exact(R_O, TH, Z)),
        face_min=Convection(
            h=h_face,
            fluid_temperature=_t_exact(RR, TH2, z0) - KAPPA * _grad_exact(RR, TH2, z0)[1] / h_face,
        ),
        face_max=Convection(
            h=h_face,
            fluid_temperature=_t_exact(RR, TH2, z1) + KAPPA * _grad_exact(RR, TH2, z1)[1] / h_face,
        ),
    )
    cells = _t_exact(*np.meshgrid(r, th, z, indexing="ij"))
    q = _exact_heat_totals(z0, z1, z_plane)
    return {
        "cells": np.max(np.abs(res.temperature - cells)),
        "bore_T": np.max(np.abs(res.bore_temperature - _t_exact(R_I, TH, Z))),
        "face_T": np.max(np.abs(res.face_min_temperature - _t_exact(RR, TH2, z0))),
        "bore_Q": abs(res.bore_heat_total - q["bore"]),
        "outer_Q": abs(res.outer_heat_total - q["outer"]),
        "face_Q": abs(res.face_min_heat_total - q["face_min"]),
        "plane_Q": abs(res.axial_heat_flow(z_plane) - q["plane"]),
    }


# Section-like axial edges (uneven, with size jumps as at film ends), refined by bisection.
_Z_BASE = np.array([-4.0, -3.1, -1.0, 0.5, 2.0, 4.3, 6.0, 8.0]) * 1e-3
_Z_PLANE = 0.5e-3


def _refined(edges: np.ndarray, m: int) -> np.ndarray:
    parts = [np.linspace(a, b, m + 1)[:-1] for a, b in itertools.pairwise(edges)]
    return np.r_[np.concatenate(parts), edges[-1]]


def _observed_orders(levels, clustering):
    errors = [
        _manufactured_errors(
            _grid(n_r=4 * m, n_theta=12 * m, z_edges=_refined(_Z_BASE, m), clustering=clustering),
            _Z_PLANE,
        )
        for m in levels
    ]
    return errors, {
        key: math.log(errors[-2][key] / errors[-1][key]) / math.log(levels[-1] / levels[-2])
        for key in errors[0]
    }


# Second order is the theory (two-point fluxes, supraconvergent on smooth and bisected grids
# [Manteuffel & White 1986]). On the levels 2 -> 4 of a 4 x 12 x 7 base grid the observed
# orders lie within 0.2 of 2 (pre-asymptotic terms; they climb towards 2 on finer levels, see
# the slow test); 1.75 separates second from first order with that margin.
MIN_ORDER = 1.75


@pytest.mark.parametrize("clustering", [0.0, 0.5])
def test_manufactured_solution_converges_at_second_order(clustering):
    errors, orders = _observed_orders([1, 2, 4], clustering)
    for key, order in orders.items():
        assert order > MIN_ORDER, f"{key}: observed order {order:.2f}, errors {errors}"
    # and the errors are small in absolute terms on the finest grid (16 x 48 x 28 cells,
    # temperatures of 90 to 210 degC): < 0.2 degC
    assert errors[-1]["cells"] < 0.2


@pytest.mark.slow
def test_manufactured_solution_order_on_finer_grids():
    _, orders = _observed_orders([2, 4, 6], 0.5)
    for key, order in orders.items():
        assert order > 1.9, f"{key}: observed order {order:.2f}"


# --- conservation and structure ---------------------------------------------------------------


def _random_bc(rng, shape):
    """H with cavitated (0) and fixed (inf) patches, and fluid temperatures of 100-220 degC."""
    h = rng.uniform(0.0, 1e5, shape)
    h[rng.random(shape) < 0.3] = 0.0
    h[rng.random(shape) < 0.05] = np.inf
    return h, rng.uniform(100.0, 220.0, shape)


@settings(max_examples=25, deadline=None)
@given(
    n_r=st.integers(1, 6),
    n_theta=st.integers(1, 20),
    n_z=st.integers(1, 12),
    seed=st.integers(0, 2**32 - 1),
)
@example(n_r=1, n_theta=1, n_z=1, seed=338459)  # one cell, flows that cancel (below)
def test_heat_flows_balance_to_round_off(n_r, n_theta, n_z, seed):
    rng = np.random.default_rng(seed)
    z_edges = np.cumsum(np.r_[0.0, rng.uniform(0.1e-3, 2e-3, n_z)])
    grid = _grid(n_r=n_r, n_theta=n_theta, z_edges=z_edges, clustering=rng.uniform(0, 0.8))
    bcs = {
        "bore": _random_bc(rng, (n_theta, n_z)),
        "outer": _random_bc(rng, (n_theta, n_z)),
        "face_min": _random_bc(rng, (n_r, n_theta)),
        "face_max": _random_bc(rng, (n_r, n_theta)),
    }
    bcs["outer"][0][0, 0] = 1e4  # at least one face exchanges heat
    res = solve_ring_conduction(
        grid, KAPPA, **{k: Convection(h=h, fluid_temperature=t) for k, (h, t) in bcs.items()}
    )
    # Each face's heat flow G (T_f - T_c) carries a relative round-off of about cond(A) eps
    # (cond(A) <= ~1e3 for these grids, so ~2e-13); their sum is then wrong by at most that
    # times the gross heat flow. 1e-12 leaves a margin of 5 (200 random cases give <= 6e-15);
    # a missing or doubled face would be wrong by O(1) of the gross flow.
    # Where the flows cancel (one cell whose only exchanging face sets its temperature,
    # say), the gross flow is itself round-off: its floor is that of one face's flow,
    # a difference of terms G T with G up to the half cell's conductance, of the order
    # of kappa times the ring's length.
    gross = sum(np.abs(getattr(res, f"{name}_heat")).sum() for name in bcs)
    t_max = max(float(np.max(t)) for _, t in bcs.values())
    tol = 1e-12 * max(gross, KAPPA * (z_edges[-1] - z_edges[0]) * t_max)
    assert abs(res.balance_residual) <= tol
    # every axial slab [z_0, z_k] balances through the plane at z_k as well
    for k in range(1, grid.n_z):
        slab = res.face_min_heat_total + res.bore_heat[:, :k].sum() + res.outer_heat[:, :k].sum()
        assert abs(slab - res.axial_heat_flow(grid.z_edges[k])) <= tol
    # cavitated faces pass no heat; fixed faces sit at the fluid temperature
    for name, (h, t) in bcs.items():
        heat = getattr(res, f"{name}_heat")
        wall = getattr(res, f"{name}_temperature")
        assert np.all(heat[h == 0] == 0)
        np.testing.assert_allclose(wall[np.isinf(h)], t[np.isinf(h)], rtol=1e-13)


def test_uniform_fluid_temperature_gives_a_uniform_ring():
    # A*1 = G_b for the matrix of the scheme, so T = T_f everywhere exactly up to round-off.
    rng = np.random.default_rng(7)
    grid = _grid(n_r=4, n_theta=10, z_edges=np.cumsum(np.r_[0, rng.uniform(1e-4, 1e-3, 6)]))
    sides = {
        "bore": (grid.n_theta, grid.n_z),
        "outer": (grid.n_theta, grid.n_z),
        "face_min": (grid.n_r, grid.n_theta),
        "face_max": (grid.n_r, grid.n_theta),
    }
    res = solve_ring_conduction(
        grid,
        KAPPA,
        **{
            k: Convection(h=rng.uniform(0, 1e5, s), fluid_temperature=137.0)
            for k, s in sides.items()
        },
    )
    # 137 degC carries 8 significant bits above the unit, so 1e-13 relative is ~ 500 eps
    np.testing.assert_allclose(res.temperature, 137.0, rtol=1e-13)


def test_rotating_the_boundary_data_rotates_the_solution():
    # The theta grid is periodic: shifting all data by one cell must shift T by one cell,
    # which fails if the wrap-around faces between the last and first cells were missing.
    rng = np.random.default_rng(11)
    grid = _grid(n_r=3, n_theta=9, z_edges=np.linspace(0, 4e-3, 5))
    h_b, t_b = _random_bc(rng, (9, 4))
    h_b[np.isinf(h_b)] = 1e5
    t_o = rng.uniform(100, 140, (9, 4))
    base, rolled = (
        solve_ring_conduction(
            grid,
            KAPPA,
            bore=Convection(h=np.roll(h_b, s, 0), fluid_temperature=np.roll(t_b, s, 0)),
            outer=Convection(h=3e3, fluid_temperature=np.roll(t_o, s, 0)),
            face_min=INSULATED,
            face_max=INSULATED,
        )
        for s in (0, 1)
    )
    np.testing.assert_allclose(rolled.temperature, np.roll(base.temperature, 1, axis=1), rtol=1e-12)


def test_factorised_operator_reused_for_new_fluid_temperatures():
    rng = np.random.default_rng(5)
    grid = _grid(n_r=4, n_theta=8, z_edges=np.linspace(0, 5e-3, 6))
    h = {"bore": 2e4, "outer": rng.uniform(1e3, 1e4, (8, 5)), "face_min": 0.0, "face_max": 8e3}
    op = factorize_ring_conduction(grid, KAPPA, **h)
    assert op.same_h(**h)
    assert not op.same_h(**{**h, "bore": 2.1e4})
    fluid = [
        {"bore": 180.0, "outer": 120.0, "face_min": 0.0, "face_max": 150.0},
        {"bore": rng.uniform(150, 200, (8, 5)), "outer": 125.0, "face_min": 0, "face_max": 140},
    ]
    for t_f in fluid:
        fresh = solve_ring_conduction(
            grid, KAPPA, **{k: Convection(h=h[k], fluid_temperature=t_f[k]) for k in h}
        )
        np.testing.assert_array_equal(op.solve(**t_f).temperature, fresh.temperature)
    # the problem is linear: the response to a sum of data is the sum of responses
    t_sum = op.solve(**{k: np.add(fluid[0][k], fluid[1][k]) for k in h}).temperature
    t_parts = op.solve(**fluid[0]).temperature + op.solve(**fluid[1]).temperature
    np.testing.assert_allclose(t_sum, t_parts, rtol=1e-12)


def test_large_h_approaches_the_fixed_temperature():
    grid = _grid(n_r=4, n_theta=6)
    results = [
        solve_ring_conduction(
            grid,
            KAPPA,
            bore=Convection(h=h, fluid_temperature=180.0),
            outer=Convection(h=2e3, fluid_temperature=120.0),
            face_min=INSULATED,
            face_max=INSULATED,
        )
        for h in (1e12, np.inf)
    ]
    # the film resistance 1/H is 1e-12 m^2 K/W against a half cell of ~ 1e-5: 1e-7 relative
    assert results[0].bore_heat_total == pytest.approx(results[1].bore_heat_total, rel=1e-6)


def test_dataset_round_trip(tmp_path):
    grid = _grid(n_r=2, n_theta=4, z_edges=np.linspace(0, 2e-3, 3))
    res = solve_ring_conduction(
        grid,
        KAPPA,
        bore=Convection(h=1e4, fluid_temperature=170.0),
        outer=Convection(h=np.inf, fluid_temperature=120.0),
        face_min=INSULATED,
        face_max=INSULATED,
    )
    ds = res.to_dataset()
    assert ds["temperature"].dims == ("r", "theta", "z")
    assert ds["bore_heat"].attrs["units"] == "W"
    path = tmp_path / "ring.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    back = xr.open_dataset(path, engine="h5netcdf")
    xr.testing.assert_identical(back.load(), ds)
    back.close()


# --- bad input ---------------------------------------------------------------------------------


def test_bad_input_is_named():
    grid = _grid(n_r=2, n_theta=4, z_edges=[0.0, 1e-3, 2e-3])
    ok = Convection(h=1e3, fluid_temperature=120.0)
    with pytest.raises(ValueError, match="every H is zero"):
        solve_ring_conduction(
            grid, KAPPA, bore=INSULATED, outer=INSULATED, face_min=INSULATED, face_max=INSULATED
        )
    with pytest.raises(ValueError, match="outer: h must be >= 0"):
        solve_ring_conduction(
            grid,
            KAPPA,
            bore=ok,
            outer=Convection(h=-1.0, fluid_temperature=1.0),
            face_min=ok,
            face_max=ok,
        )
    with pytest.raises(ValueError, match=r"bore: h has shape \(3,\)"):
        solve_ring_conduction(
            grid,
            KAPPA,
            bore=Convection(h=np.ones(3), fluid_temperature=1.0),
            outer=ok,
            face_min=ok,
            face_max=ok,
        )
    with pytest.raises(ValueError, match="face_max: fluid temperature must be finite"):
        solve_ring_conduction(
            grid,
            KAPPA,
            bore=ok,
            outer=ok,
            face_min=ok,
            face_max=Convection(h=1.0, fluid_temperature=np.nan),
        )
    with pytest.raises(ValueError, match="ring conductivity"):
        solve_ring_conduction(grid, 0.0, bore=ok, outer=ok, face_min=ok, face_max=ok)
    res = solve_ring_conduction(grid, KAPPA, bore=ok, outer=ok, face_min=ok, face_max=ok)
    with pytest.raises(ValueError, match="not a cell edge"):
        res.axial_heat_flow(0.7e-3)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"outer_radius": 2e-3}, "outer_radius"),
        ({"n_r": 0}, "n_r must be a positive integer"),
        ({"n_theta": 2.5}, "n_theta must be a positive integer"),
        ({"wall_clustering": 1.0}, "wall_clustering"),
        ({"z_edges": [0.0, 2e-3, 1e-3]}, "z_edges must be strictly increasing"),
        ({"z_edges": [0.0]}, "z_edges"),
    ],
)
def test_bad_grid_is_named(kwargs, message):
    base = {
        "inner_radius": R_I,
        "outer_radius": R_O,
        "n_r": 2,
        "n_theta": 4,
        "z_edges": [0.0, 1e-3],
    }
    with pytest.raises(ValueError, match=message):
        RingGrid(**{**base, **kwargs})


def test_theta_grid_matches_the_film_grid():
    grid = _grid(n_theta=36)
    np.testing.assert_allclose(grid.theta, (np.arange(36) + 0.5) * 2 * np.pi / 36)
    assert grid.axial_cells(grid.z_edges[2], grid.z_edges[5]) == slice(2, 5)
