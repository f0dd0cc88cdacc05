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


def test_the_ring_bouncing_between_its_films_is_a_ring_mode(models):
    # rigid rotor (mass M) on two inner films k_i to a rigid ring (mass m) on two
    # outer films k_o, symmetric: the translational modes are those of the chain
    # ground - 2 k_o - m - 2 k_i - M, whose roots of
    # (2 k_i - M w^2)(2 k_i + 2 k_o - m w^2) = 4 k_i^2 are the rotor carried on
    # both films in series (the ring moves with it, less) and the ring oscillating
    # between the films against a nearly still rotor
    k_i, k_o = 1e5, 3e5
    system = models.rigid_rotor_and_ring(k_i, k_o)
    M, m = models.rigid_inertia(system.rotor)[0], models.rigid_inertia(system.ring)[0]
    w2 = np.roots([M * m, -(M * (2 * k_i + 2 * k_o) + 2 * k_i * m), 4 * k_i * k_o])
    rotor_hz, ring_hz = np.sort(np.sqrt(w2)) / (2 * np.pi)
    ds = damped_modes(assemble(system), 10.0, 8)
    labels = dict(zip(ds.natural_frequency.values[0], ds.shape.values[0], strict=True))
    cylindrical = {f: s for f, s in labels.items() if s.endswith("cylindrical")}
    freqs = np.sort(list(cylindrical))
    # four cylindrical modes (x and y of each root); 1e-6: eigen-solver round-off
    np.testing.assert_allclose(freqs[[0, -1]], [rotor_hz, ring_hz], rtol=1e-6)
    assert cylindrical[freqs[0]] == "rotor cylindrical"
    assert cylindrical[freqs[-1]] == "ring cylindrical"


def test_the_ring_mode_of_the_simple_rotor_is_named_so_on_its_mode_shapes():
    # examples/simple_rotor.toml at 100 krpm: the sixth mode (about 560 Hz) swings the
    # ring at the turbine bearing to more than twice the rotor's largest motion while
    # the journal inside it barely moves: the figure's panel must call it a ring mode
    from turborotor.io import load_model
    from turborotor.plots import plot_mode_shapes
    from turborotor.units import rpm_to_rad_s

    model = load_model("examples/simple_rotor.toml")
    speed = rpm_to_rad_s(100e3)
    ds = damped_modes(assemble(model.system), speed, 8)
    fig = plot_mode_shapes(ds, speed)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert titles[5].startswith("mode 6: 560 Hz")
    assert titles[5].endswith("forward ring conical")
    assert all("rotor" in t for t in titles[:5])
