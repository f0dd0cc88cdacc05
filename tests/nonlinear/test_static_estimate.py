"""The short-bearing estimate of the static equilibrium (spec page 04)."""

import math
from pathlib import Path

import numpy as np
import pytest

from turborotor.bearing.film import short_bearing_force
from turborotor.io import load_model
from turborotor.model import Body, Material, ShaftElement
from turborotor.nonlinear.static_estimate import (
    ShortFilm,
    elastic_sag,
    modified_sommerfeld,
    short_bearing_eccentricity,
    static_estimate,
    support_shares,
)
from turborotor.rotor.assembly import body_matrices

ROOT = Path(__file__).parents[2]
STEEL = Material(name="steel", density=7800.0, young_modulus=210e9, poisson_ratio=0.3)


@pytest.mark.parametrize("eps", np.linspace(0.01, 0.99, 25))
def test_bisection_inverts_the_modified_sommerfeld_number(eps):
    found, steps = short_bearing_eccentricity(modified_sommerfeld(eps))
    # bisection to a 1e-14 bracket; sigma is smooth and monotone, so eps is exact to it
    assert found == pytest.approx(eps, abs=1e-12)
    assert steps < 100  # the spec: "converges in well under 100 iterations"


@pytest.mark.parametrize("load", [0.5, 5.0, 50.0])
def test_the_estimated_journal_position_carries_its_load(load):
    """The half-Sommerfeld film at the estimated position pushes up with the load.

    The position comes from the closed-form Sommerfeld number and attitude; the force
    from integrating the short-bearing pressure (midpoint rule on 20,000 points,
    error ~1e-8): they must agree to the quadrature's accuracy.
    """
    film = ShortFilm(radius=3e-3, length=4.3e-3, clearance=7.5e-6, viscosity=5e-3)
    omega = 12_000.0
    eps, _ = short_bearing_eccentricity(film.sommerfeld(omega, load))
    phi = math.atan2(math.pi * math.sqrt(1 - eps**2), 4 * eps)
    e = eps * film.clearance * np.array([math.sin(phi), -math.cos(phi)])
    force = short_bearing_force(
        radius=film.radius,
        length=film.length,
        clearance=film.clearance,
        viscosity=film.viscosity,
        omega=omega,
        eccentricity=tuple(e),
    )
    np.testing.assert_allclose(force, [0.0, load], atol=1e-6 * load)


def _uniform_shaft(length=0.5, diameter=0.01, n=20) -> Body:
    element = ShaftElement(length=length / n, outer_diameter=diameter, material=STEEL)
    return Body(name="shaft", elements=(element,) * n)


def test_support_shares_balance_weight_and_moment():
    body = load_model(ROOT / "examples" / "tc_sfrb.toml").system.rotor
    z = body.positions
    a1, a2 = support_shares(body, (25, 37))
    assert a1 + a2 == pytest.approx(1.0, abs=1e-15)
    assert a1 * z[25] + a2 * z[37] == pytest.approx(body.center_of_mass, rel=1e-12)


def test_sag_of_a_simply_supported_shaft_under_its_weight():
    """Mid-span deflection 5 w L^4 / (384 E I) + w L^2 / (8 kappa G A) (bending + shear).

    Nodal deflections of beam elements under their consistent load are exact for a
    uniform load; what remains is the rotary-inertia share of the consistent mass
    (order (D/L)^2 = 4e-4 here): hence 1e-3.
    """
    length, diameter, g = 0.5, 0.01, 9.81
    body = _uniform_shaft(length, diameter)
    q = elastic_sag(body, (0, 20), g)
    area, inertia = math.pi * diameter**2 / 4, math.pi * diameter**4 / 64
    w = STEEL.density * area * g
    nu = 0.3
    kappa = 6 * (1 + nu) / (7 + 6 * nu)
    shear_modulus = STEEL.young_modulus / (2 * (1 + nu))
    expected = 5 * w * length**4 / (384 * STEEL.young_modulus * inertia) + w * length**2 / (
        8 * kappa * shear_modulus * area
    )
    assert -q[4 * 10 + 1] == pytest.approx(expected, rel=1e-3)
    assert q[4 * 0 + 1] == 0.0
    assert q[4 * 20 + 1] == 0.0
    np.testing.assert_array_equal(q[0::4], 0.0)  # nothing moves sideways
    # the consistent load of a unit y translation is the body's weight
    mats = body_matrices(body)
    r_y = np.zeros(mats.n_dof)
    r_y[1::4] = 1.0
    assert float((mats.M @ r_y)[1::4].sum()) == pytest.approx(body.mass, rel=1e-12)


def test_case_b_estimate_places_journals_rings_and_loads():
    model = load_model(ROOT / "examples" / "tc_sfrb.toml")
    geometry = {b.name: b for b in model.bearing.system.bearings}
    films = {}
    for conn in model.system.connections:
        g = geometry[conn.bearing]
        inner = conn.name.endswith("inner")
        films[conn.name] = ShortFilm(
            radius=3e-3 if inner else 4.5e-3,
            length=g.inner_length if inner else g.outer_length,
            clearance=7.5e-6 if inner else 30e-6,
            viscosity=6e-3 if inner else 12e-3,
        )
    est = static_estimate(model.system, films, 120_000 * math.pi / 30)
    g = 9.80665
    total = sum(w_inner for w_inner, _ in est.loads.values())
    assert total == pytest.approx(model.system.rotor.mass * g, rel=1e-12)
    outer = sum(w_outer for _, w_outer in est.loads.values())
    assert outer == pytest.approx((model.system.rotor.mass + model.system.ring.mass) * g, rel=1e-12)
    for label in ("TB", "CB"):
        journal, ring = est.journal_position[label], est.ring_position[label]
        # rotation x -> y with gravity along -y: both films sit below and to +x
        assert journal[1] < ring[1] < 0
        assert ring[0] > 0
        assert 0 < est.journal_eccentricity[label] < 1
        assert 0 < est.ring_eccentricity[label] < 1
    # the journals' displacement is the vector sum there (the sag is zero at supports)
    q = est.displacement.reshape(-1, 4)
    np.testing.assert_allclose(q[37, :2], est.journal_position["TB"], rtol=1e-12)
    np.testing.assert_allclose(q[25, :2], est.journal_position["CB"], rtol=1e-12)
    ring_first = model.system.rotor.n_stations
    np.testing.assert_allclose(q[ring_first + 17, :2], est.ring_position["TB"], rtol=1e-12)
