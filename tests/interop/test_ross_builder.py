"""to_ross: what it asks for, how it numbers nodes, and what it carries over."""

import sys
from pathlib import Path

import numpy as np
import pytest

from turborotor.interop import ross_node, to_ross
from turborotor.io import load_model

SIMPLE = Path(__file__).parents[2] / "examples" / "simple_rotor.toml"


@pytest.fixture(scope="module")
def simple():
    return load_model(SIMPLE)


def test_without_ross_the_error_says_how_to_install_it(simple, monkeypatch):
    monkeypatch.setitem(sys.modules, "ross", None)  # makes ``import ross`` fail
    with pytest.raises(ImportError, match=r"pip install 'turborotor\[ross\]'"):
        to_ross(simple)


def test_only_models_are_carried_over():
    with pytest.raises(TypeError, match="expected a RotorSystem or a Turbocharger"):
        to_ross("examples/simple_rotor.toml")


def test_nodes_follow_body_after_body(simple):
    rotor, ring = simple.system.rotor, simple.system.ring
    assert [ross_node(simple, "rotor", s) for s in range(rotor.n_stations)] == list(
        range(rotor.n_stations)
    )
    assert ross_node(simple.system, "ring", ring.n_stations - 1) == (
        rotor.n_stations + ring.n_stations - 1
    )
    with pytest.raises(ValueError, match="unknown body 'casing'"):
        ross_node(simple, "casing", 0)
    with pytest.raises(ValueError, match="out of range"):
        ross_node(simple, "ring", ring.n_stations)


def test_elements_and_films_carry_over(simple):
    pytest.importorskip("ross")
    rotor = to_ross(simple)
    system = simple.system
    n_elements = sum(len(b.elements) for b in system.bodies.values())
    assert len(rotor.shaft_elements) == n_elements
    assert len(rotor.disk_elements) == sum(len(b.disks) for b in system.bodies.values())
    masses = sorted(d.m for d in rotor.disk_elements)
    assert masses == sorted(d.mass for b in system.bodies.values() for d in b.disks)
    films = {b.tag: b for b in rotor.bearing_elements}
    for conn in system.connections:
        film = films[conn.name.replace(" ", "_")]
        assert film.n == ross_node(simple, conn.a.body, conn.a.station)
        link = None if conn.b is None else ross_node(simple, conn.b.body, conn.b.station)
        assert film.n_link == link
        # at the tabulated speeds: ROSS's smoothing spline (scipy UnivariateSpline,
        # s = number of points) keeps the sum of squared misfits <= n, so each
        # coefficient is within sqrt(n) N/m (N s/m) of the table
        table = conn.coefficients
        atol = np.sqrt(table.speeds.size)
        for speed, K, C in zip(table.speeds, table.K, table.C, strict=True):
            np.testing.assert_allclose(film.K(speed)[:2, :2], K, rtol=1e-12, atol=atol)
            np.testing.assert_allclose(film.C(speed)[:2, :2], C, rtol=1e-12, atol=atol)
