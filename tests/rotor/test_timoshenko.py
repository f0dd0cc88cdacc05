"""The Timoshenko element against its defining equations and the classical matrices."""

import numpy as np
import pytest

from turborotor.rotor import BeamTheory, ShearCoefficient, element_matrices, shear_coefficient
from turborotor.rotor.timoshenko import planar_matrices, shape_functions

# a thick steel element (L/D = 1) so that shear matters
L, DO, DI = 0.02, 0.02, 0.008
E, G, RHO = 2.1e11, 8.1e10, 7800.0


@pytest.mark.parametrize("phi", [0.0, 0.3, 2.0])
def test_shape_functions_solve_the_static_timoshenko_equations(phi):
    # Nelson's interpolation is the exact homogeneous solution: the shear strain
    # w' - beta is constant along the element and EI beta'' + kGA (w' - beta) = 0
    # with kGA = 12 EI / (phi L^2). Tolerance: polynomial round-off, 1e-12 relative.
    xi = np.linspace(0.0, 1.0, 7)
    N_w, dN_w, N_b, dN_b = shape_functions(xi, np.array([L]), np.array([phi]))
    gamma = (dN_w - N_b)[0]
    assert np.allclose(gamma, gamma[0], atol=1e-12 / L)
    if phi > 0:
        EI = 1.0
        kGA = 12.0 * EI / (phi * L**2)
        # beta is quadratic: its second derivative is the slope of dN_b
        d2 = (dN_b[0, -1] - dN_b[0, 0]) / L
        assert np.allclose(EI * d2 + kGA * gamma[0], 0.0, atol=1e-9 * kGA / L)
    # nodal interpolation: w(0) = w1, beta(0) = beta1, w(L) = w2, beta(L) = beta2
    assert np.allclose(N_w[0, 0], [1, 0, 0, 0], atol=1e-14)
    assert np.allclose(N_b[0, 0], [0, 1, 0, 0], atol=1e-14)
    assert np.allclose(N_w[0, -1], [0, 0, 1, 0], atol=1e-14)
    assert np.allclose(N_b[0, -1], [0, 0, 0, 1], atol=1e-14)


@pytest.mark.parametrize("phi", [0.0, 0.05, 1.5])
def test_planar_stiffness_equals_the_closed_form(phi):
    # Przemieniecki (1968) / Friswell et al. (2010) eq. 5.44: the Timoshenko beam
    # stiffness EI/((1+phi) L^3) [[12, 6L, -12, 6L], [6L, (4+phi)L^2, ...]].
    # Exact Gauss integration: agreement to round-off (1e-12 relative).
    EI = 3.0
    kGA = np.inf if phi == 0 else 12 * EI / (phi * L**2)
    _, _, K = planar_matrices(np.array([L]), np.array([EI]), np.array([kGA]), [1.0], [0.0])
    table = np.array(
        [
            [12, 6 * L, -12, 6 * L],
            [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
            [-12, -6 * L, 12, -6 * L],
            [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2],
        ]
    )
    ref = EI / ((1 + phi) * L**3) * table
    assert np.allclose(K[0], ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())


def test_euler_bernoulli_mass_is_the_classical_consistent_mass():
    # phi = 0 and no rotary inertia: rho A L / 420 [[156, 22L, 54, -13L], ...]
    # (Przemieniecki 1968). Exact integration: round-off agreement.
    M_t, M_r, _ = planar_matrices(np.array([L]), [1.0], np.array([np.inf]), [2.0], [0.0])
    table = np.array(
        [
            [156, 22 * L, 54, -13 * L],
            [22 * L, 4 * L**2, 13 * L, -3 * L**2],
            [54, 13 * L, 156, -22 * L],
            [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
        ]
    )
    ref = 2.0 * L / 420 * table
    assert np.allclose(M_t[0], ref, rtol=1e-12, atol=1e-15)
    assert np.allclose(M_r[0], 0.0)


def test_rayleigh_rotary_inertia_is_the_classical_matrix():
    # rho I / (30 L) [[36, 3L, -36, 3L], [3L, 4L^2, -3L, -L^2], ...] (Przemieniecki)
    _, M_r, _ = planar_matrices(np.array([L]), [1.0], np.array([np.inf]), [0.0], [5.0])
    table = np.array(
        [
            [36, 3 * L, -36, 3 * L],
            [3 * L, 4 * L**2, -3 * L, -(L**2)],
            [-36, -3 * L, 36, -3 * L],
            [3 * L, -(L**2), -3 * L, 4 * L**2],
        ]
    )
    ref = 5.0 / (30 * L) * table
    assert np.allclose(M_r[0], ref, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("theory", list(BeamTheory))
def test_element_matrices_structure(theory):
    M, K, Gy = (a[0] for a in element_matrices(L, DO, DI, E, G, RHO, theory=theory))
    assert np.allclose(M, M.T, atol=0)
    assert np.allclose(K, K.T, rtol=1e-13, atol=0)
    assert np.allclose(Gy, -Gy.T, atol=0)
    np.linalg.cholesky(M)  # positive definite (raises otherwise)
    # rigid motions store no strain energy: x, y translation; rotations about y and x
    z = np.array([0.0, 0.0, 0.0, 0.0, L, L, L, L])
    r = np.zeros((8, 4))
    r[[0, 4], 0] = 1.0
    r[[1, 5], 1] = 1.0
    r[[0, 4], 2] = z[[0, 4]]
    r[[3, 7], 2] = 1.0  # theta_y = dx/dz
    r[[1, 5], 3] = -z[[1, 5]]
    r[[2, 6], 3] = 1.0  # theta_x = -dy/dz
    assert np.allclose(K @ r, 0.0, atol=1e-9 * np.abs(K).max())
    # the other four deformations all cost energy: rank 4
    assert np.linalg.matrix_rank(K, tol=1e-9 * np.abs(K).max()) == 4


def test_element_mass_and_inertia_sum_to_the_section_values():
    M, _, Gy = (a[0] for a in element_matrices(L, DO, DI, E, G, RHO))
    A = np.pi / 4 * (DO**2 - DI**2)
    Ip = np.pi / 32 * (DO**4 - DI**4)
    t = np.zeros(8)
    t[[0, 4]] = 1.0
    assert t @ M @ t == pytest.approx(RHO * A * L, rel=1e-13)
    # a uniform spin-axis tilt theta_x = theta_y = 1 picks up the polar inertia
    tx, ty = np.zeros(8), np.zeros(8)
    tx[[2, 6]] = 1.0
    tx[[1, 5]] = -np.array([0.0, L])
    ty[[3, 7]] = 1.0
    ty[[0, 4]] = np.array([0.0, L])
    assert tx @ Gy @ ty == pytest.approx(RHO * Ip * L, rel=1e-12)


def test_shear_coefficients_against_published_limits():
    nu = 0.3
    # solid section: Cowper 6(1+nu)/(7+6nu); Hutchinson 6(1+nu)^2/(7+12nu+4nu^2)
    assert shear_coefficient(nu, 0.0) == pytest.approx(6 * 1.3 / (7 + 1.8), rel=1e-14)
    hut = shear_coefficient(nu, 0.0, ShearCoefficient.HUTCHINSON)
    assert hut == pytest.approx(6 * 1.3**2 / (7 + 3.6 + 0.36), rel=1e-14)
    # thin-walled tube (m -> 1): Cowper's own thin-tube result 2(1+nu)/(4+3nu)
    assert shear_coefficient(nu, 1.0 - 1e-9) == pytest.approx(2.6 / 4.9, rel=1e-8)
    with pytest.raises(ValueError, match="ShearCoefficient"):
        shear_coefficient(nu, 0.0, "cowper")
