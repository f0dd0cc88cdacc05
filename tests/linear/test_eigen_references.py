"""Damped modes against a published table and closed-form rotor models."""

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from turborotor.linear import EigenMethod, damped_modes
from turborotor.rotor import BeamTheory, assemble

RPM = np.pi / 30.0


@pytest.mark.parametrize("method", [EigenMethod.DENSE, EigenMethod.SPARSE])
def test_friswell_example_5_9_1(friswell_system, method):
    # Reference: /work/shared/reference/rotors.md (Friswell et al. 2010, Ex. 5.9.1, as
    # reproduced by ROSS), rad/s. ROSS's 650.41 rad/s is the first torsional mode of
    # its 6-DOF model (two disks' polar inertias on the 0.5 m shaft between them,
    # sqrt(GJ/0.5 (1/Ip1 + 1/Ip2)) ~ 652 rad/s), speed independent, absent from a
    # lateral model, so it is left out. Tolerance 0.1 % as the reference states.
    ref = {
        0.0: [86.66, 86.66, 274.31, 274.31, 716.78, 716.78],
        4000.0: [85.39, 87.80, 251.78, 294.71, 600.18],
    }
    model = assemble(friswell_system)
    ds = damped_modes(model, np.array([0.0, 4000.0]) * RPM, n_modes=6, method=method)
    for s, wn in enumerate(ref.values()):
        got = 2 * np.pi * ds.natural_frequency.isel(speed=s).values[: len(wn)]
        assert np.allclose(got, wn, rtol=1e-3), got
    # at speed the pairs split into backward (lower) and forward (upper) whirl
    assert list(ds.whirl.isel(speed=1).values[:4]) == [-1, 1, -1, 1]
    # undamped bearings: zero damping, all stable
    assert np.abs(ds.damping_ratio).max() < 1e-9
    assert bool(ds.stable.all())
    assert ds.attrs["unstable_modes"] == 0


def _closed_form_modes(P_coeffs):
    """Positive-frequency roots of a real system whose forward polynomial is P.

    The eigenvalues are the roots s of P and their conjugates; a root with Im s > 0
    is a forward whirl, the conjugate of a root with Im s < 0 a backward whirl.
    """
    roots = np.roots(P_coeffs)
    fwd = roots[roots.imag > 0]
    bwd = np.conj(roots[roots.imag < 0])
    lam = np.concatenate([fwd, bwd])
    whirl = np.concatenate([np.ones(fwd.size, int), -np.ones(bwd.size, int)])
    order = np.argsort(lam.imag)
    return lam[order], whirl[order]


def _match(got, expected):
    """Index into ``got`` pairing each expected root with one computed root."""
    _, idx = linear_sum_assignment(np.abs(expected[:, None] - got[None, :]))
    return idx


@pytest.mark.parametrize(("q", "c", "rpm"), [(0.0, 0.0, 0.0), (3e5, 200.0, 0.0), (3e5, 200.0, 1e4)])
def test_rigid_rotor_on_cross_coupled_bearings(models, q, c, rpm):
    # Rigid rotor (m, I_t, I_p) on two bearings at +-a with K = [[k, q], [-q, k]], C = cI.
    # With r = x + iy and the tilt phi = theta_y - i theta_x the forward equations are
    #   m s^2 + 2c s + 2(k - iq) = 0                              (cylindrical)
    #   I_t s^2 + (2a^2 c - i I_p Omega) s + 2a^2 (k - iq) = 0    (conical)
    # The shaft (E = 1e4 steel) is not quite rigid: the frequency shift of a rigid
    # mode is ~ k L^3 / (120 EI) = 4e-7, so the tolerance is 1e-6.
    k, a = 1e6, 0.15
    system = models.rigid_rotor(k=k, q=q, c=c)
    m, It, Ip = models.rigid_inertia(system.rotor)
    omega = rpm * RPM
    lam_cyl, w_cyl = _closed_form_modes([m, 2 * c, 2 * (k - 1j * q)])
    lam_con, w_con = _closed_form_modes(
        [It, 2 * a**2 * c - 1j * Ip * omega, 2 * a**2 * (k - 1j * q)]
    )
    expected = np.concatenate([lam_cyl, lam_con])
    ds = damped_modes(assemble(system), omega, n_modes=4)
    got = ds.eigenvalue.values[0]
    idx = _match(got, expected)
    assert np.allclose(got[idx], expected, rtol=1e-6, atol=0)
    if q or rpm:  # at rest without cross-coupling the pairs are degenerate: no whirl sense
        assert np.array_equal(ds.whirl.values[0][idx], np.concatenate([w_cyl, w_con]))
    shapes = ds.shape.values[0][idx]
    assert list(shapes) == ["rotor cylindrical"] * 2 + ["rotor conical"] * 2
    # cross-coupling beyond the damping destabilises forward modes only (undamped
    # roots have round-off real parts, 1e-9 of |lambda| is far above them)
    growing = expected.real > 1e-9 * np.abs(expected)
    assert np.array_equal(ds.stable.values[0][idx], ~growing)
    assert ds.attrs["unstable_modes"] == int(np.count_nonzero(growing))
    if q:
        assert np.count_nonzero(growing) >= 1
        assert np.all(np.concatenate([w_cyl, w_con])[growing] == 1)


def test_overhung_disk_gyroscopic_whirl(models):
    # Massless Euler-Bernoulli shaft on two springs, disk at the free end; with the
    # exact tip stiffness K (unit-load method, conftest) and the forward frequency
    # w (w < 0 for backward whirl):
    #   (k11 - m w^2)(k22 - I_t w^2 + I_p Omega w) - k12^2 = 0.
    # Element and springs are exact: agreement to round-off of the eigensolver, 1e-9.
    p = models.overhung
    model = assemble(models.overhung_rotor(), theory=BeamTheory.EULER_BERNOULLI)
    (k11, k12), (_, k22) = models.overhung_tip_stiffness()
    m, It, Ip = p["m"], p["It"], p["Ip"]
    conical = {}
    for rpm in (0.0, 3e3, 3e4):
        omega = rpm * RPM
        poly = [
            m * It,
            -m * Ip * omega,
            -(k11 * It + m * k22),
            k11 * Ip * omega,
            k11 * k22 - k12**2,
        ]
        w = np.real(np.roots(poly))
        exact = np.sort(np.abs(w))
        ds = damped_modes(model, omega, n_modes=4)
        got = ds.natural_frequency.values[0] * 2 * np.pi
        assert np.allclose(got, exact, rtol=1e-9)
        if rpm:
            expected_whirl = np.sign(w)[np.argsort(np.abs(w))]
            assert np.array_equal(ds.whirl.values[0], expected_whirl)
        conical[rpm] = (got[2], got[3])  # the second (tilt-dominated) pair
    # the gyroscopic moment stiffens forward and softens backward tilting whirl
    assert conical[3e4][1] > conical[0.0][1] > conical[3e4][0]
