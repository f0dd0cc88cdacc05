"""The integrators on problems with known solutions: order, energy, stiffness, 1X response."""

import numpy as np
import pytest

from turborotor.nonlinear import Method, TransientSystem, integrate

W0 = 2 * np.pi * 10.0


def _oscillator(zeta=0.0):
    return TransientSystem(
        M=np.eye(1), C=np.array([[2 * zeta * W0]]), K=np.array([[W0**2]]), G=np.zeros((1, 1)),
        speed=0.0,
    )  # fmt: skip


@pytest.mark.parametrize(("method", "order"), [(Method.DOPRI5, 5), (Method.ROS34PW2, 3)])
def test_observed_order_on_a_linear_oscillator(method, order):
    zeta = 0.05
    wd = W0 * np.sqrt(1 - zeta**2)
    t1 = 0.1
    exact = np.exp(-zeta * W0 * t1) * (np.cos(wd * t1) + zeta * W0 / wd * np.sin(wd * t1))
    errors = []
    for n_steps in (40, 80, 160):
        h = t1 / n_steps
        # fixed steps: a tolerance that accepts every step, h0 = h_max = h
        r = integrate(
            _oscillator(zeta), np.array([1.0, 0.0]), t1=t1, sample_rate=1 / t1, rtol=0.5,
            atol=1e12, method=method, h0=h, h_max=h,
        )  # fmt: skip
        assert r.attrs["steps"] == n_steps
        errors.append(abs(r.y.values[-1, 0] - exact))
    observed = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # asymptotic range: the observed order within 0.25 of the method's order
    assert np.all(np.abs(observed - order) < 0.25), observed


def _gyroscopic_rotor():
    M = np.diag([2.0, 2.0, 0.02, 0.02])
    K = np.diag([2e6, 2e6, 1.5e4, 1.5e4])
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = 0.004, -0.004
    return M, K, G


@pytest.mark.parametrize("method", list(Method))
def test_undamped_gyroscopic_rotor_conserves_energy(method):
    M, K, G = _gyroscopic_rotor()
    system = TransientSystem(M=M, C=np.zeros((4, 4)), K=K, G=G, speed=3000.0)
    y0 = np.array([1e-5, 0.0, 2e-4, -1e-4, 0.0, 3e-3, 0.0, 0.0])
    rtol = 1e-9
    atol = np.r_[np.full(4, 1e-15), np.full(4, 1e-12)]
    r = integrate(system, y0, t1=0.1, sample_rate=20_000, rtol=rtol, atol=atol, method=method)
    q, v = r.y.values[:, :4], r.y.values[:, 4:]
    energy = 0.5 * np.einsum("ti,ij,tj->t", v, M, v) + 0.5 * np.einsum("ti,ij,tj->t", q, K, q)
    drift = np.abs(energy / energy[0] - 1).max()
    # G does no work: the energy changes only by the integration error, a global error
    # of ~ rtol per step over ~ 1e3 steps (and the Hermite samples): 1e3 rtol
    assert drift < 1e3 * rtol, (drift, r.attrs["steps"])


def _stiff_system():
    # a heavy, soft oscillator coupled to a light mass on a strong damper (a ring on
    # its squeeze film): eigenvalues near -1e6 1/s beside a 16 Hz mode
    M = np.diag([1.0, 1e-3])
    K = np.array([[1e4 + 1e5, -1e5], [-1e5, 1e5]])
    C = np.array([[0.0, 0.0], [0.0, 1e3]])
    return TransientSystem(M=M, C=C, K=K, G=np.zeros((2, 2)), speed=0.0)


def test_stiff_system_costs_the_explicit_method_many_more_steps():
    system = _stiff_system()
    y0 = np.array([1e-3, 0.0, 0.0, 0.0])
    runs = {
        m: integrate(system, y0, t1=0.05, sample_rate=2000, rtol=1e-6, atol=1e-12, method=m)
        for m in Method
    }
    rk, ros = runs[Method.DOPRI5], runs[Method.ROS34PW2]
    # the explicit step is bounded by stability, h < 3.3 / 1e6 s: > 1.5e4 steps
    assert rk.attrs["steps"] > 10 * ros.attrs["steps"], (rk.attrs["steps"], ros.attrs["steps"])
    scale = np.abs(rk.y.values[:, 0]).max()
    # both error-controlled at rtol 1e-6: agree far inside 1 %
    assert np.abs(rk.y.values[:, 0] - ros.y.values[:, 0]).max() < 1e-4 * scale


def test_imbalance_response_reaches_the_linear_1x_amplitude():
    M, _, G = _gyroscopic_rotor()
    # two supports (k = 1e6 N/m, c = 200 N s/m) at z = -0.1, +0.1 on q = (x, y, a_x, a_y)
    K, C = np.zeros((4, 4)), np.zeros((4, 4))
    for z in (-0.1, 0.1):
        for axis in (0, 1):
            d = np.zeros(4)
            d[axis], d[2 + axis] = 1.0, z
            K += 1e6 * np.outer(d, d)
            C += 200.0 * np.outer(d, d)
    speed = 700.0
    # 1 g mm at phase 30 deg on the station z = 0.15
    me, phase, z = 1e-6, np.radians(30.0), 0.15
    u = me * np.exp(1j * phase)
    imbalance = np.array([u, -1j * u, z * u, -1j * z * u])
    system = TransientSystem(M=M, C=C, K=K, G=G, speed=speed, imbalance=imbalance)
    # the linear unbalance analysis (turborotor.linear.unbalance): one complex solve
    Z = K - speed**2 * M + 1j * speed * (C + speed * G)
    Q = np.linalg.solve(Z, speed**2 * imbalance)
    r = integrate(
        system, np.zeros(8), t1=0.2, sample_rate=40 * speed / (2 * np.pi), rtol=1e-8,
        atol=1e-14, method=Method.ROS34PW2,
    )  # fmt: skip
    # the free motion decays as exp(-zeta w t), zeta w >= 50 1/s: e^-8 after 0.16 s;
    # fit the last 0.04 s (4.5 periods) with cos and sin at 1X
    keep = r.time.values >= 0.16
    t = r.time.values[keep]
    basis = np.column_stack([np.cos(speed * t), -np.sin(speed * t)])
    coef, *_ = np.linalg.lstsq(basis, r.y.values[keep, :4], rcond=None)
    Q_fit = coef[0] + 1j * coef[1]
    # the steady 1X response within 1 % (asked); the transient left is ~3e-4
    assert np.allclose(np.abs(Q_fit), np.abs(Q), rtol=1e-2, atol=0)
    assert np.allclose(Q_fit, Q, rtol=0, atol=1e-2 * np.abs(Q).max())


def test_column_oriented_lu_solve_matches_the_row_form_and_numpy():
    from turborotor.nonlinear.integrate.base import lu_factor, lu_solve, lu_solve_t, transpose_into

    rng = np.random.default_rng(3)
    a = rng.standard_normal((17, 17)) + 4 * np.eye(17)
    b = rng.standard_normal(17)
    lu, piv, lut = a.copy(), np.zeros(17, dtype=np.int64), np.empty((17, 17))
    lu_factor(lu, piv)
    transpose_into(lu, lut)
    x_row, x_col = b.copy(), b.copy()
    lu_solve(lu, piv, x_row)
    lu_solve_t(lut, piv, x_col)
    # the same operations in another order: round-off of a well-conditioned solve
    np.testing.assert_allclose(x_col, np.linalg.solve(a, b), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(x_col, x_row, rtol=1e-13, atol=1e-13)
