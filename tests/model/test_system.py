"""Putting computed film coefficients into the structural system."""

import numpy as np
import pytest

from turborotor.model import (
    Body,
    CoefficientTable,
    Connection,
    ConnectionKind,
    Material,
    RotorSystem,
    ShaftElement,
    StationRef,
    replace_film_coefficients,
)

STEEL = Material(name="steel", density=7800.0, young_modulus=2e11)


def _system():
    element = ShaftElement(length=0.01, outer_diameter=0.006, material=STEEL)
    rotor = Body(name="rotor", elements=(element,) * 4)
    ring = Body(name="ring", elements=(element,) * 2)
    placeholder = CoefficientTable.isotropic(1.0, 1.0)
    films = [
        Connection(
            name="TB inner",
            kind=ConnectionKind.INNER_FILM,
            a=StationRef(body="rotor", station=3),
            b=StationRef(body="ring", station=2),
            coefficients=placeholder,
            bearing="TB",
        ),
        Connection(
            name="TB outer",
            kind=ConnectionKind.OUTER_FILM,
            a=StationRef(body="ring", station=2),
            b=None,
            coefficients=placeholder,
            bearing="TB",
        ),
        Connection(
            name="pin",
            kind=ConnectionKind.SPRING,
            a=StationRef(body="ring", station=0),
            b=None,
            coefficients=placeholder,
        ),
    ]
    return RotorSystem(rotor=rotor, ring=ring, connections=tuple(films))


def test_matching_films_take_the_computed_tables():
    inner = CoefficientTable(speeds=[1.0, 2.0], K=np.ones((2, 2, 2)), C=np.zeros((2, 2, 2)))
    outer = CoefficientTable.isotropic(5.0, 6.0)
    new = replace_film_coefficients(_system(), {"TB": {"inner": inner, "outer": outer}})
    assert new.connections[0].coefficients is inner
    assert new.connections[1].coefficients is outer
    # the spring is not a film: it keeps its own table
    assert new.connections[2].coefficients.K[0, 0, 0] == 1.0


def test_unmatched_bearing_is_an_error():
    table = CoefficientTable.isotropic(5.0, 6.0)
    with pytest.raises(ValueError, match="CB inner"):
        replace_film_coefficients(_system(), {"CB": {"inner": table}})
