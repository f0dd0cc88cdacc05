"""Mode tracking by MAC and critical speeds, on a rigid rotor whose Campbell curves cross."""

import dataclasses

import numpy as np
import pytest

from turborotor.linear import campbell, critical_speeds, mac_matrix, separation_margin, track_modes
from turborotor.linear.tracking import best_pairing
from turborotor.rotor import assemble

# A short, thick rigid cylinder (L = D = 0.1 m, I_p = 0.86 I_t) on two anisotropic
# bearings at its ends: its conical modes start above the two cylindrical ones
# (which do not move with speed), and the backward conical mode falls with speed
# through both, so at each crossing the modes sorted by frequency swap curves.
L, D, KX, KY, C = 0.1, 0.1, 1.0e6, 1.6e6, 175.0
SPEEDS = np.linspace(1.0, 1000.0, 41)  # rad/s; no speed falls on the crossing


@pytest.fixture
def rotor(models):
    system = models.rigid_rotor(k=KX, length=L, diameter=D, n=4)
    K = np.diag([KX, KY])
    conns = (models.spring("A", "rotor", 0, K, C), models.spring("B", "rotor", 4, K, C))
    return dataclasses.replace(system, connections=conns)


def _closed_form(models, system) -> np.ndarray:
    """(speed, 4) eigenvalues with Im > 0: x and y cylindrical, backward and forward conical.

    Cylindrical: m s^2 + 2 c s + 2 k = 0 in x and in y. Conical, with a = L/2,
    k_t = 2 k a^2 and c_t = 2 c a^2:
    (I_t s^2 + c_t s + k_tx)(I_t s^2 + c_t s + k_ty) + (I_p Omega s)^2 = 0.
    """
    m, It, Ip = models.rigid_inertia(system.rotor)
    a2 = (L / 2) ** 2
    out = []
    for omega in SPEEDS:
        cyl = [np.roots([m, 2 * C, 2 * k]) for k in (KX, KY)]
        quartic = np.polyadd(
            np.polymul([It, 2 * C * a2, 2 * KX * a2], [It, 2 * C * a2, 2 * KY * a2]),
            [(Ip * omega) ** 2, 0, 0],
        )
        con = np.roots(quartic)
        con = con[con.imag > 0]
        con = con[np.argsort(con.imag)]  # backward (lower), then forward
        out.append([r[r.imag > 0][0] for r in cyl] + list(con))
    return np.array(out)


def test_mac_of_whirl_orbits():
    line = np.array([1.0, 0.5, -0.2])
    forward = np.concatenate([line, -1j * line])  # (x, y) with y = -i x: forward circle
    backward = np.concatenate([line, 1j * line])
    mac = mac_matrix(np.array([forward, 2j * forward]), np.array([forward, backward]))
    # equal up to a complex factor: 1; forward and backward circles are orthogonal: 0
    np.testing.assert_allclose(mac, [[1, 0], [1, 0]], atol=1e-15)


def test_tracked_modes_follow_each_curve_through_the_crossing(models, rotor):
    expected = _closed_form(models, rotor)
    f_expected = expected.imag / (2 * np.pi)
    ds = campbell(assemble(rotor), SPEEDS, n_modes=4)
    sorted_f = ds["natural_frequency"].values
    tracked = track_modes(ds)
    f = tracked["natural_frequency"].values
    assert tracked.sizes["mode"] == 4
    assert np.all(np.isfinite(f))

    def curve_of(column):  # which closed-form curve each speed's value lies on
        return np.argmin(np.abs(column[:, None] - f_expected), axis=1)

    # sorted by frequency, some index changes curve (the crossing): the test bites
    assert any(np.unique(curve_of(sorted_f[:, k])).size > 1 for k in range(4))
    # tracked, each mode stays on one curve at every speed; 1e-6: the "rigid" shaft's
    # own flexibility (E 1e4 x steel) moves the rigid-body roots by ~1e-8
    curves = [np.unique(curve_of(f[:, k])) for k in range(4)]
    assert all(c.size == 1 for c in curves)
    order = [int(c[0]) for c in curves]
    assert sorted(order) == [0, 1, 2, 3]
    np.testing.assert_allclose(f, f_expected[:, order], rtol=1e-6)
    zeta = -expected.real / np.abs(expected)
    np.testing.assert_allclose(tracked["damping_ratio"].values, zeta[:, order], rtol=1e-5)
    assert np.all(tracked["tracking_mac"].values[1:] > 0.9)
    # the backward conical mode falls through both cylindrical ones
    back = order.index(2)
    assert np.all(tracked["whirl"].values[:, back] == -1)
    assert f[-1, back] < f_expected[0, 0] < f_expected[0, 1] < f[0, back]


def test_critical_speeds_of_the_cylindrical_modes(models, rotor):
    expected = _closed_form(models, rotor)
    ds = track_modes(campbell(assemble(rotor), SPEEDS, n_modes=4))
    crit = critical_speeds(ds, orders=(1.0,), operating_range=(300.0, 650.0))
    # 1X meets the constant cylindrical frequencies at N_c = omega_d exactly (the
    # interpolated curve f - N / 2 pi is linear there); 1e-6 as above
    is_cyl = np.char.endswith(crit["critical_shape"].values.astype(str), "cylindrical")
    cyl = crit.isel(critical=np.flatnonzero(is_cyl))
    omega_d = expected[0, :2].imag
    np.testing.assert_allclose(np.sort(cyl["critical_speed"].values), omega_d, rtol=1e-6)
    zeta = -expected[0, :2].real / np.abs(expected[0, :2])
    np.testing.assert_allclose(cyl["amplification_factor"].values, 1 / (2 * zeta), rtol=1e-5)
    # x mode inside (300, 650) rad/s, y mode above: API 684 margin 100 (N_c - N_max) / N_max
    sm = cyl["separation_margin"].values
    assert sm[0] < 0
    assert sm[1] == pytest.approx(100 * (omega_d[1] - 650.0) / 650.0, rel=1e-6)
    assert np.all(np.diff(crit["critical_speed"].values) >= 0)


def test_separation_margin_on_both_sides():
    sm = separation_margin(np.array([80.0, 150.0, 230.0]), 100.0, 200.0)
    # 150 is 50 % above the low end and 25 % below the high end: the nearer, inside
    np.testing.assert_allclose(sm, [20.0, -25.0, 15.0])
    # a range from standstill: only the upper end counts
    np.testing.assert_allclose(separation_margin(np.array([150.0]), 0.0, 200.0), [-25.0])
    with pytest.raises(ValueError, match="operating range"):
        separation_margin(np.array([1.0]), 2.0, 1.0)


@pytest.mark.parametrize("shape", [(6, 6), (4, 7), (7, 4), (1, 3), (12, 12)])
def test_best_pairing_is_the_optimal_assignment(shape):
    # the optimum of scipy's Hungarian method, on random scores (rows' best columns
    # collide: the general path) and on near-diagonal ones (each row's best column
    # its own: the fast path, exact because it attains the sum of the row maxima)
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(sum(shape))
    scores = [rng.random(shape) for _ in range(20)]  # ties too: scores in tenths
    scores += [np.round(rng.random(shape), 1) for _ in range(20)]
    scores += [np.eye(*shape) + 0.3 * rng.random(shape)]
    for score in scores:
        rows, cols = best_pairing(score)
        ref_rows, ref_cols = linear_sum_assignment(-score)
        # the same total (with ties another optimum may pair other rows), as many
        # pairs, rows ascending, no row or column twice
        assert score[rows, cols].sum() == pytest.approx(score[ref_rows, ref_cols].sum(), rel=1e-12)
        assert rows.size == ref_rows.size == min(shape)
        assert np.all(np.diff(rows) > 0)
        assert np.unique(cols).size == cols.size
