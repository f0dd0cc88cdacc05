"""Whirl direction and shape labels."""

import numpy as np

from turborotor.linear import ModeClassifier, damped_modes, whirl_direction
from turborotor.rotor import assemble


def _orbit(X, Y, n_nodes=3):
    shapes = np.zeros((1, n_nodes, 4), dtype=complex)
    shapes[0, 1, :2] = X, Y  # the dominant node
    shapes[0, 0, :2] = 0.1 * Y, 0.1 * X  # a smaller node turning the other way
    return shapes


def test_whirl_direction_of_orbits():
    # x = cos wt, y = sin wt is forward (X = 1, Y = -i); the dominant node decides
    assert whirl_direction(_orbit(1.0, -1j))[0] == 1
    assert whirl_direction(_orbit(1.0, 1j))[0] == -1
    assert whirl_direction(_orbit(1.0, -0.3j))[0] == 1  # elliptical, still forward
    assert whirl_direction(_orbit(1.0, 0.5))[0] == 0  # a straight line has no sense
    assert whirl_direction(_orbit(1.0 + 1j, 2.0 + 2j))[0] == 0


def test_bending_is_recognised_on_a_flexible_rotor(models):
    # soft supports under a flexible shaft: two rigid-body pairs, then bending pairs
    from turborotor.model import Body, RotorSystem, ShaftElement

    el = ShaftElement(length=0.05, outer_diameter=0.02, material=models.steel)
    rotor = Body(name="rotor", elements=(el,) * 20)
    conns = (models.spring("A", "rotor", 2, 1e4), models.spring("B", "rotor", 18, 1e4))
    ds = damped_modes(assemble(RotorSystem(rotor=rotor, connections=conns)), 100.0, 6)
    assert (
        list(ds.shape.values[0])
        == ["rotor cylindrical"] * 2 + ["rotor conical"] * 2 + ["rotor bending"] * 2
    )


def test_energy_shares_sum_to_one(models):
    system = models.rigid_rotor_and_ring(1e5, 3e5, 5.0, 20.0)
    model = assemble(system)
    ds = damped_modes(model, 1000.0, 6)
    shares = ModeClassifier(model).energy_shares(ds.mode_shape.values[0].reshape(6, -1))
    assert np.allclose(shares.sum(axis=1), 1.0)
    assert np.all(shares >= 0)
