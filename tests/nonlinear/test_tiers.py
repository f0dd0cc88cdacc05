"""The finite-length tiers of the run-up: films from the model, tables in the store."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry
from turborotor.io import load_model
from turborotor.io.store import DirectoryStore
from turborotor.model import ConnectionKind
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid
from turborotor.nonlinear import tiers
from turborotor.nonlinear.build import build_transient, thd_films
from turborotor.nonlinear.films import FilmTier
from turborotor.nonlinear.tiers import (
    TierFilm,
    film_tables,
    table_dataset,
    table_from_dataset,
    tier_films,
    with_tier,
)
from turborotor.store import MemoryStore
from turborotor.units import rpm_to_rad_s

ROOT = Path(__file__).parents[2]
SMALL_AXES = tiers.TableAxes(n_radius=4, n_angle=12, n_speed=3, n_direction=12)


@pytest.fixture(scope="module")
def case_b():
    return load_model(ROOT / "examples" / "tc_sfrb.toml")


def _plain_film(viscosity=0.01):
    return TierFilm(
        geometry=FilmGeometry(radius=0.01, length=0.005, clearance=20e-6),
        viscosity=viscosity,
        grid=FilmGrid(24, 4),
        cavitation=Cavitation.HALF_SOMMERFELD,
        tol=1e-8,
        omega_journal=1000.0,
        omega_bearing=0.0,
        reference_speed=1000.0,
        axes=SMALL_AXES,
    )


def test_tier_films_take_the_short_tier_condition_and_the_elements_speeds(case_b, held_thd):
    speed = rpm_to_rad_s(60e3)
    thd = held_thd(case_b, [30e3, 240e3])
    films, ratio = thd_films(case_b, thd, speed)
    tf = tier_films(case_b, films, speed, ratio)
    tm = build_transient(case_b, films, speed, ring_speed_ratio=ratio)
    for element, name in zip(tm.system.films, tm.film_names, strict=True):
        one = tf[name]
        assert one.geometry.clearance == films[name].clearance
        assert one.viscosity == films[name].viscosity
        assert one.geometry.radius == pytest.approx(films[name].radius, rel=1e-12)
        assert one.geometry.length == pytest.approx(films[name].length, rel=1e-12)
        assert one.geometry.grooves  # the layout's supply grooves
        assert one.omega_journal == pytest.approx(element.inner_speed_ratio * speed, rel=1e-12)
        assert one.omega_bearing == pytest.approx(element.outer_speed_ratio * speed, rel=1e-12)
    kinds = {c.name: c.kind for c in case_b.system.connections}
    outer = [n for n in tf if kinds[n] is ConnectionKind.OUTER_FILM]
    # the pinned ring's outer film turns at the equivalent spin, its table's velocity
    # unit is the shaft's c Omega
    assert all(tf[n].reference_speed == speed for n in outer)
    # each film's table spans the squeeze speeds of its kind (tiers.TABLE_AXES)
    assert all(tf[n].axes == tiers.TABLE_AXES[kinds[n]] for n in tf)
    assert {kinds[n] for n in tf} == set(tiers.TABLE_AXES)
    moved = {n: dataclasses.replace(f, omega_journal=2 * f.omega_journal) for n, f in tf.items()}
    with pytest.raises(ValueError, match="turn differently"):
        with_tier(tm, FilmTier.REYNOLDS, moved)


def test_tables_are_built_once_and_then_loaded_from_the_store(monkeypatch, tmp_path):
    calls = []
    build = tiers.build_force_table

    def counted(*args, **kw):
        calls.append(1)
        return build(*args, **kw)

    monkeypatch.setattr(tiers, "build_force_table", counted)
    store = DirectoryStore(tmp_path / "store")
    films = {"a": _plain_film(), "b": _plain_film(), "c": _plain_film(0.02)}
    first, built = film_tables(films, store)
    assert len(calls) == 2  # "a" and "b" share a fingerprint
    assert len(built) == 2
    again, built = film_tables(films, DirectoryStore(tmp_path / "store"))
    assert len(calls) == 2
    assert built == {}
    for name in films:
        a, b = first[name], again[name]
        assert a.fingerprint == b.fingerprint
        np.testing.assert_array_equal(a.coef, b.coef)
        state = ((5e-6, 2e-6), (1e-3, 0.0))
        np.testing.assert_array_equal(a(*state)[0], b(*state)[0])


def test_table_dataset_round_trip_is_exact():
    film = _plain_film()
    table = film_tables({"a": film})[0]["a"]
    store = MemoryStore()
    store.save("t", table_dataset(table), table.fingerprint)
    back = table_from_dataset(store.load("t", table.fingerprint))
    assert back.axes == table.axes
    np.testing.assert_array_equal(back.node_loads, table.node_loads)
    np.testing.assert_array_equal(back.coef, table.coef)
    for x, y in zip(back.data, table.data, strict=True):
        np.testing.assert_array_equal(x, y)
