"""Beam natural frequencies from the assembled element matrices against closed forms.

Pinned-pinned beams: the x-z plane matrices of a body (DOFs x, theta_y per
station) with the end deflections removed. Closed forms: Euler-Bernoulli
``omega_n = (n pi / L)^2 sqrt(EI / rho A)``; Timoshenko (shear and rotary
inertia) the lower root of

    (kGA k^2 - rho A w^2)(EI k^2 + kGA - rho I w^2) = (kGA k)^2,  k = n pi / L

(Timoshenko 1921; e.g. Han, Benaroya & Wei, J. Sound Vib. 225 (1999) 935, eq. 62).
"""

import numpy as np
import pytest
import scipy.linalg as sla

from turborotor.model import Body, Material, ShaftElement
from turborotor.rotor import BeamTheory, ShearCoefficient, body_matrices, shear_coefficient

STEEL = Material(name="steel", density=7800.0, young_modulus=2.1e11, shear_modulus=8.1e10)
LENGTH, DO, DI = 0.5, 0.05, 0.02  # L/D = 10: shear lowers mode 3 by several percent


def _beam(n: int) -> Body:
    el = ShaftElement(length=LENGTH / n, outer_diameter=DO, inner_diameter=DI, material=STEEL)
    return Body(name="beam", elements=(el,) * n)


def _pinned_pinned(n: int, theory: BeamTheory, shear=ShearCoefficient.COWPER) -> np.ndarray:
    mats = body_matrices(_beam(n), theory=theory, shear=shear, spinning=False)
    idx = np.ravel(np.stack([4 * np.arange(n + 1), 4 * np.arange(n + 1) + 3], axis=1))
    free = np.setdiff1d(idx, [0, 4 * n])  # deflection fixed at both ends
    K = mats.K[free][:, free].toarray()
    M = mats.M[free][:, free].toarray()
    return np.sqrt(sla.eigh(K, M, eigvals_only=True))


def _closed_form(modes, theory: BeamTheory, shear=ShearCoefficient.COWPER) -> np.ndarray:
    A = np.pi / 4 * (DO**2 - DI**2)
    Iarea = np.pi / 64 * (DO**4 - DI**4)
    EI, rhoA, rhoI = STEEL.young_modulus * Iarea, STEEL.density * A, STEEL.density * Iarea
    k = np.asarray(modes) * np.pi / LENGTH
    if theory is BeamTheory.EULER_BERNOULLI:
        return k**2 * np.sqrt(EI / rhoA)
    nu = STEEL.young_modulus / (2 * STEEL.shear_modulus) - 1
    kGA = shear_coefficient(nu, DI / DO, shear) * STEEL.shear_modulus * A
    if theory is BeamTheory.RAYLEIGH:  # no shear: (rho A + rho I k^2) w^2 = EI k^4
        return np.sqrt(EI * k**4 / (rhoA + rhoI * k**2))
    a = rhoA * rhoI
    b = rhoA * (EI * k**2 + kGA) + rhoI * kGA * k**2
    c = kGA * EI * k**4
    return np.sqrt((b - np.sqrt(b**2 - 4 * a * c)) / (2 * a))


#: expected convergence order of the frequency error under mesh halving. Cubic
#: Hermite interpolation with consistent mass (phi = 0): h^4 (Strang & Fix, An
#: Analysis of the Finite Element Method, 1973, Sec. 6.3). Timoshenko: as h -> 0 the
#: shear parameter phi = 12 EI / (kappa G A h^2) grows without bound and Nelson's
#: interpolation tends to quadratic deflection with linear rotation, whose
#: rotation (energy) error is O(h), so frequency errors fall as h^2.
ORDER = {BeamTheory.EULER_BERNOULLI: 4, BeamTheory.RAYLEIGH: 4, BeamTheory.TIMOSHENKO: 2}


@pytest.mark.parametrize("theory", list(BeamTheory))
def test_pinned_pinned_converges_to_the_closed_form(theory):
    # modes 2 and 3: mode 1 at 64 elements is already at the round-off floor (~1e-9)
    # of the dense eigensolver for Euler-Bernoulli
    exact = _closed_form([2, 3], theory)
    f = {n: _pinned_pinned(n, theory)[1:3] for n in (16, 32, 64)}
    err = {n: np.abs(f[n] - exact) / exact for n in f}
    orders = np.log2(np.stack([err[16] / err[32], err[32] / err[64]]))
    p = ORDER[theory]
    # observed order within 0.1 of the theoretical one (measured: within 0.03)
    assert np.all(np.abs(orders - p) < 0.1), orders
    # the mesh converges to the closed form: the Richardson extrapolate of the 32-
    # and 64-element results leaves under 5 % of the 64-element error
    richardson = (2**p * f[64] - f[32]) / (2**p - 1)
    assert np.all(np.abs(richardson - exact) / exact < 0.05 * err[64])


def test_shear_and_rotary_inertia_lower_a_thick_beam():
    # Both effects add flexibility or inertia, so EB > Rayleigh > Timoshenko; the
    # Timoshenko/EB ratio matches the closed-form ratio (mode 3 of an L/D = 10 beam,
    # a drop of ~12 %) to the 64-element discretisation error of the Timoshenko
    # frequency, 1.7e-4 (h^2 convergence above), with margin: 3e-4.
    f = {t: _pinned_pinned(64, t)[2] for t in BeamTheory}
    assert f[BeamTheory.EULER_BERNOULLI] > f[BeamTheory.RAYLEIGH] > f[BeamTheory.TIMOSHENKO]
    ratio = f[BeamTheory.TIMOSHENKO] / f[BeamTheory.EULER_BERNOULLI]
    exact = (
        _closed_form([3], BeamTheory.TIMOSHENKO)[0]
        / _closed_form([3], BeamTheory.EULER_BERNOULLI)[0]
    )
    assert ratio == pytest.approx(exact, rel=3e-4)
    assert 1 - exact > 0.1


def test_hutchinson_section_is_stiffer_in_shear_than_cowper():
    # kappa_Hutchinson > kappa_Cowper for this section: less shear flexibility and
    # a higher frequency; the order-2 Richardson extrapolate matches the closed form
    # with Hutchinson's kappa to 1e-6 (measured 7e-7 for Cowper's, above).
    hut = ShearCoefficient.HUTCHINSON
    f32 = _pinned_pinned(32, BeamTheory.TIMOSHENKO, hut)[2]
    f64 = _pinned_pinned(64, BeamTheory.TIMOSHENKO, hut)[2]
    cow = _pinned_pinned(64, BeamTheory.TIMOSHENKO, ShearCoefficient.COWPER)[2]
    assert f64 > cow
    exact = _closed_form([3], BeamTheory.TIMOSHENKO, hut)[0]
    assert (4 * f64 - f32) / 3 == pytest.approx(exact, rel=1e-6)
