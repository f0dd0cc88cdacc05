"""Whirl direction and shape labels."""

import numpy as np

from turborotor.linear import ModeClassifier, damped_modes, whirl_direction
from turborotor.linear.classify import BENDING_FRACTION, STRAIN_ENERGY_FRACTION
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


# --- shape labels: straight line or bent, held by the supports or by the body ----------

#: roots of cos(bL) cosh(bL) = 1 (free-free Euler-Bernoulli beam; Blevins, Formulas for
#: Natural Frequency and Mode Shape, 1979, Table 8-1), to 7 digits
FREE_FREE_BETA_L = np.array([4.7300408, 7.8532046])


def _uniform_beam(models, n=32, length=1.5, diameter=0.05):
    from turborotor.model import Body, ShaftElement

    el = ShaftElement(length=length / n, outer_diameter=diameter, material=models.steel)
    return Body(name="rotor", elements=(el,) * n)


def _beam_constants(models, length=1.5, diameter=0.05):
    """sqrt(EI / (rho A L^4)), 1/s, of the uniform beam."""
    EI = models.steel.young_modulus * np.pi / 64 * diameter**4
    rhoA = models.steel.density * np.pi / 4 * diameter**2
    return np.sqrt(EI / (rhoA * length**4))


def _shares(model, ds, s=0):
    """Labels, elastic shares epsilon and strain-energy shares eta of the rotor at speed s."""
    Q = ds.mode_shape.values[s].reshape(ds.sizes["mode"], -1)
    c = ModeClassifier(model)
    whirl = ds.whirl.values[s]
    speed = np.full(Q.shape[0], ds.speed_rad_s.values[s])
    eps = c.elastic_shares(Q, whirl)[:, 0]
    eta = c.strain_energy_shares(Q, ds.eigenvalue.values[s], speed)[:, 0]
    return ds.shape.values[s], eps, eta


def _real_line(ds, k, s=0):
    """Mode k's lateral shape of the rotor as a real line (its complex phase removed)."""
    q = ds.mode_shape.values[s, k]
    q = q[ds.body.values == "rotor"]
    w = q[:, 0] + 1j * q[:, 1] if np.abs(q[:, 0] + 1j * q[:, 1]).max() > 1e-9 else q[:, 0]
    w = w / w[np.argmax(np.abs(w))]
    return w.real, np.abs(w.imag).max()


def test_the_elastic_modes_of_a_free_free_beam_are_bending(models):
    # uniform Euler-Bernoulli beam on 1 N/m springs at its ends: the springs give the
    # four rigid-body modes (0.05 and 0.08 Hz) and leave the elastic ones free
    from turborotor.model import RotorSystem
    from turborotor.rotor import BeamTheory

    beam = _uniform_beam(models)
    conns = (models.spring("A", "rotor", 0, 1.0), models.spring("B", "rotor", 32, 1.0))
    model = assemble(RotorSystem(rotor=beam, connections=conns), theory=BeamTheory.EULER_BERNOULLI)
    ds = damped_modes(model, 0.0, 8)
    labels, eps, eta = _shares(model, ds)
    assert list(labels[:4]) == ["rotor cylindrical"] * 2 + ["rotor conical"] * 2
    exact = FREE_FREE_BETA_L**2 * _beam_constants(models) / (2 * np.pi)
    f = ds.natural_frequency.values[0, 4:]
    # 32 cubic elements and the springs: 7e-7 and 2.6e-6 for the first two modes
    # (measured; h^4, as the free-free test shows); tolerance 1e-5
    np.testing.assert_allclose(f, np.repeat(exact, 2), rtol=1e-5)
    z = ds.z.values
    for k, beta_l in zip((4, 6), FREE_FREE_BETA_L, strict=True):
        b = beta_l / 1.5
        s = (np.cosh(beta_l) - np.cos(beta_l)) / (np.sinh(beta_l) - np.sin(beta_l))
        phi = np.cosh(b * z) + np.cos(b * z) - s * (np.sinh(b * z) + np.sin(b * z))
        w, imag = _real_line(ds, k)
        assert imag < 1e-6  # an undamped planar mode is a real line
        # the closed-form shape (largest at the ends), to the 7 digits of beta L
        np.testing.assert_allclose(w, phi / phi[0] * np.sign(w[0]), atol=1e-4)
        # 2 nodes for the first mode, 3 for the second
        assert np.count_nonzero(np.diff(np.sign(w))) == k // 2
    assert list(labels[4:]) == ["rotor bending"] * 4
    # orthogonal to rigid motion (epsilon = 1 for a uniform beam; the trapezoid
    # weights leave 3e-5 at 32 elements, measured) and free (eta = 1; the 1 N/m
    # springs hold 8e-7 of the strain energy, measured): tolerances 1e-4 and 1e-5
    np.testing.assert_allclose(eps[4:], 1.0, atol=1e-4)
    np.testing.assert_allclose(eta[4:], 1.0, atol=1e-5)


def test_the_first_mode_of_a_pinned_pinned_beam_is_bending(models):
    # the same beam on 1e12 N/m springs at its ends (1e7 times its modal stiffness,
    # pi^4 EI / 2 L^3 = 9e5 N/m): a half sine at (pi / L)^2 sqrt(EI / rho A)
    from turborotor.model import RotorSystem
    from turborotor.rotor import BeamTheory

    beam = _uniform_beam(models)
    conns = (models.spring("A", "rotor", 0, 1e12), models.spring("B", "rotor", 32, 1e12))
    model = assemble(RotorSystem(rotor=beam, connections=conns), theory=BeamTheory.EULER_BERNOULLI)
    ds = damped_modes(model, 0.0, 2)
    labels, eps, eta = _shares(model, ds)
    exact = np.pi**2 * _beam_constants(models) / (2 * np.pi)
    # 3e-7 measured (32 elements and the springs' compliance); tolerance 1e-6
    np.testing.assert_allclose(ds.natural_frequency.values[0], exact, rtol=1e-6)
    w, _ = _real_line(ds, 0)
    # shape error 6e-7 measured (the springs let the ends move ~1e-7); tolerance 1e-5
    np.testing.assert_allclose(w, np.sin(np.pi * ds.z.values / 1.5), atol=1e-5)
    assert list(labels) == ["rotor bending"] * 2
    # a half sine has epsilon = 1 - 8 / pi^2; the trapezoid weights' h^2 error is
    # 1.3e-3 at 32 elements (measured): tolerance 2e-3
    np.testing.assert_allclose(eps, 1 - 8 / np.pi**2, atol=2e-3)
    # the supports barely move: their energy is 8e-7 of the shaft's (measured)
    np.testing.assert_allclose(eta, 1.0, atol=1e-5)


def test_a_rigid_shaft_with_heavy_end_disks_on_soft_springs_is_cylindrical_and_conical(models):
    # a rigid shaft (E 1e4 x steel) carrying two heavy wheels at its ends on soft
    # isotropic springs k at the ends: m w^2 = 2k and I_t w^2 = 2 k (L/2)^2 at rest
    from turborotor.model import Body, Disk, Material, RotorSystem, ShaftElement

    rigid = Material(name="rigid", density=7800.0, young_modulus=2e15, poisson_ratio=0.3)
    el = ShaftElement(length=0.01, outer_diameter=0.006, material=rigid)
    wheel = {"mass": 0.05, "polar_inertia": 2e-5, "transverse_inertia": 1.2e-5}
    rotor = Body(
        name="rotor",
        elements=(el,) * 10,
        disks=(Disk(station=0, **wheel), Disk(station=10, **wheel)),
    )
    k = 1e4
    conns = (models.spring("A", "rotor", 0, k), models.spring("B", "rotor", 10, k))
    model = assemble(RotorSystem(rotor=rotor, connections=conns))
    ds = damped_modes(model, 0.0, 4)
    m, It, _ = models.rigid_inertia(rotor)
    f_cyl, f_con = np.sqrt([2 * k / m, 2 * k * 0.05**2 / It]) / (2 * np.pi)
    labels, eps, eta = _shares(model, ds)
    by_label = {s: ds.natural_frequency.values[0][labels == s] for s in set(labels)}
    assert set(by_label) == {"rotor cylindrical", "rotor conical"}
    # 1e-6: shaft bending is ~1e-8 of the spring flexibility, plus solver round-off
    np.testing.assert_allclose(by_label["rotor cylindrical"], f_cyl, rtol=1e-6)
    np.testing.assert_allclose(by_label["rotor conical"], f_con, rtol=1e-6)
    assert np.all(eps < 1e-6)  # a straight line ...
    assert np.all(eta < 1e-6)  # ... held by the springs


def test_heavy_wheels_on_a_thin_shaft_on_stiff_supports_swing_in_bending(models):
    # Case B in small: two 50 g wheels at the ends of a 6 mm x 100 mm steel shaft on
    # stiff bearings (1e8 N/m, 160 times the 6.3e5 N/m of each 40 mm overhang)
    # 20 mm apart in the middle. The wheels swing on the overhangs about nearly
    # still journals: in phase (a V) and in opposition (a Z through the bearings)
    from turborotor.model import Body, Disk, RotorSystem, ShaftElement

    el = ShaftElement(length=0.005, outer_diameter=0.006, material=models.steel)
    wheel = {"mass": 0.05, "polar_inertia": 2e-5, "transverse_inertia": 1.2e-5}
    rotor = Body(
        name="rotor",
        elements=(el,) * 20,
        disks=(Disk(station=0, **wheel), Disk(station=20, **wheel)),
    )
    conns = (models.spring("A", "rotor", 8, 1e8), models.spring("B", "rotor", 12, 1e8))
    model = assemble(RotorSystem(rotor=rotor, connections=conns))
    ds = damped_modes(model, 0.0, 4)
    labels, eps, eta = _shares(model, ds)
    v, _ = _real_line(ds, 0)
    z_shape, _ = _real_line(ds, 2)
    assert v[0] * v[-1] > 0  # V first ...
    assert z_shape[0] * z_shape[-1] < 0  # ... then the Z
    for w in (v, z_shape):
        assert np.all(np.abs(w[[8, 12]]) < 0.05)  # journals (nearly) at nodes
    # the V is what a mass-weighted rigid fit misses: the line through the wheels
    # holds more than 3/4 of the kinetic energy (so the bend would be under 1/4)
    M = model.body_matrices("rotor").M.tocsr()
    x = np.arange(0, M.shape[0], 4)
    mass = np.asarray(M[x][:, x].sum(axis=1)).ravel()
    zz = ds.z.values
    basis = np.stack([np.ones_like(zz), zz - zz.mean()], axis=-1) * np.sqrt(mass)[:, None]
    fit, *_ = np.linalg.lstsq(basis, np.sqrt(mass) * v, rcond=None)
    resid = np.sum((np.sqrt(mass) * v - basis @ fit) ** 2) / np.sum(mass * v**2)
    assert resid < 0.25
    assert eps[0] > 0.25  # the V, measured along the shaft
    # the Z is nearly straight through the bearings (epsilon 0.07): its strain energy
    # (the shaft holds 0.9 of it, the bearings 0.1) tells it from a conical mode
    assert eps[2] < BENDING_FRACTION
    assert np.all(eta > STRAIN_ENERGY_FRACTION)
    assert list(labels) == ["rotor bending"] * 4


def test_the_v_shaped_modes_of_case_b_are_bending():
    # examples/tc_sfrb.toml (its own film tables) at 150 krpm: the backward mode near
    # 327 Hz and the forward one near 695 Hz swing both wheels in phase while the
    # journals stay far below the straight line between the wheels (a V); the three
    # lowest modes are straight lines through the journals (conical)
    from turborotor.io import load_model
    from turborotor.units import rpm_to_rad_s

    model = assemble(load_model("examples/tc_sfrb.toml").system)
    ds = damped_modes(model, rpm_to_rad_s(150e3), 5)
    f = ds.natural_frequency.values[0]
    labels = ds.shape.values[0]
    rotor = ds.body.values == "rotor"
    z = ds.z.values[rotor]
    journals = np.flatnonzero(np.isin(ds.station_name.values[rotor], ["CB", "TB"]))
    off_chord = []
    for k in range(5):
        q = ds.mode_shape.values[0, k][rotor]
        w = q[:, 0] + 1j * np.where(ds.whirl.values[0, k] < 0, -1, 1) * q[:, 1]
        w = w / np.abs(w).max()
        chord = w[0] + (w[-1] - w[0]) * (z - z[0]) / (z[-1] - z[0])
        off_chord.append(np.abs(w - chord)[journals].min())
        if k >= 3:
            assert np.real(w[0] * np.conj(w[-1])) > 0  # both wheels in phase
    np.testing.assert_allclose(f[3:], [327.0, 695.0], atol=5.0)  # the modes of the figure
    assert max(off_chord[:3]) < 0.1  # straight lines
    assert min(off_chord[3:]) > 0.5  # the journals half a wheel amplitude off the line
    assert list(labels) == ["rotor conical"] * 3 + ["rotor bending"] * 2
