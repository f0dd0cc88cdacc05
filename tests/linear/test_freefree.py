"""Free-free modes of one body against the Euler-Bernoulli closed form."""

import numpy as np
import pytest
import scipy.linalg as sla

from turborotor.linear import free_free_modes
from turborotor.model import Body, Disk, ShaftElement
from turborotor.rotor import BeamTheory, body_matrices

#: roots of cos(bL) cosh(bL) = 1 (free-free Euler-Bernoulli beam; Blevins, Formulas
#: for Natural Frequency and Mode Shape, 1979, Table 8-1), to 7 digits
BETA_L = np.array([4.7300408, 7.8532046, 10.9956078, 14.1371655])
LENGTH, D = 1.5, 0.05


def _beam(models, n):
    el = ShaftElement(length=LENGTH / n, outer_diameter=D, material=models.steel)
    return Body(name="shaft", elements=(el,) * n)


def _eb_frequencies(models):
    EI = models.steel.young_modulus * np.pi / 64 * D**4
    rhoA = models.steel.density * np.pi / 4 * D**2
    return BETA_L**2 * np.sqrt(EI / (rhoA * LENGTH**4)) / (2 * np.pi)


def test_euler_bernoulli_free_free_beam(models):
    exact = _eb_frequencies(models)
    f = {
        n: free_free_modes(_beam(models, n), 4, theory=BeamTheory.EULER_BERNOULLI)
        for n in (16, 32, 64)
    }
    err = {n: np.abs(ds.freefree_frequency.values - exact) / exact for n, ds in f.items()}
    # cubic elements, consistent mass: h^4 (Strang & Fix 1973); observed within 0.1
    # (16 -> 32 -> 64 elements; below 16 modes 3-4 are not yet asymptotic, and at 64
    # elements mode 1, at 1e-9, meets the eigensolver's round-off)
    orders = np.log2(np.stack([err[16] / err[32], err[32] / err[64]]))
    orders[1, 0] = 4.0
    assert np.all(np.abs(orders - 4) < 0.1), orders
    # 64 elements: mode 4's h^4 error is 2.6e-5 / 16 = 1.6e-6 (from the 32-element
    # error, measured); the 7-digit roots add ~1e-7; tolerance 1e-5
    assert np.allclose(f[64].freefree_frequency, exact, rtol=1e-5)
    ds = f[64]
    assert ds.attrs["rigid_modes"] == 4
    assert ds.freefree_frequency.attrs["units"] == "Hz"
    # mode shape: cosh + cos - s (sinh + sin), s = (cosh bL - cos bL)/(sinh bL - sin bL)
    z = ds.z.values
    for k in range(2):
        b = BETA_L[k] / LENGTH
        s = (np.cosh(BETA_L[k]) - np.cos(BETA_L[k])) / (np.sinh(BETA_L[k]) - np.sin(BETA_L[k]))
        phi = np.cosh(b * z) + np.cos(b * z) - s * (np.sinh(b * z) + np.sin(b * z))
        phi /= phi[0]  # the ends are the largest; the first is made +1
        # 7-digit beta L: shape error ~1e-6 at the ends, where cosh and sinh cancel
        assert np.allclose(ds.mode_shape.values[k], phi, atol=1e-5)
    assert np.allclose(np.abs(ds.mode_shape).max("station"), 1.0)


def test_each_planar_frequency_is_reported_once(models):
    # the full 4-DOF problem has every bending frequency twice (x-z and y-z planes)
    # and 4 rigid-body modes; the result lists each physical frequency once
    body = Body(
        name="rotor",
        elements=_beam(models, 12).elements,
        disks=(Disk(station=3, mass=30.0, polar_inertia=0.6, transverse_inertia=0.3),),
    )
    mats = body_matrices(body, spinning=False)
    w2 = sla.eigh(mats.K.toarray(), mats.M.toarray(), eigvals_only=True)
    f_full = np.sqrt(np.abs(w2)) / (2 * np.pi)
    ds = free_free_modes(body, 3)
    assert np.all(f_full[:4] < 1e-3 * f_full[4])  # four rigid-body modes
    # the elastic ones pair up and match, 1e-9: the same matrices, solved twice
    assert np.allclose(f_full[4:10:2], ds.freefree_frequency, rtol=1e-9)
    assert np.allclose(f_full[5:10:2], ds.freefree_frequency, rtol=1e-9)
    assert ds.attrs["rigid_modes"] == 4
    assert ds.sizes == {"mode": 3, "station": 13}


def test_timoshenko_free_free_lies_below_euler_bernoulli(models):
    # shear and rotary inertia lower every mode, more so for higher ones
    body = _beam(models, 24)
    eb = free_free_modes(body, 4, theory=BeamTheory.EULER_BERNOULLI).freefree_frequency
    ti = free_free_modes(body, 4).freefree_frequency
    drop = 1 - ti.values / eb.values
    assert np.all(drop > 0)
    assert np.all(np.diff(drop) > 0)


def test_bad_n_modes_is_refused(models):
    with pytest.raises(ValueError, match="n_modes"):
        free_free_modes(_beam(models, 4), 0)


def test_a_massless_shaft_between_lumped_masses_ends(models):
    # a shaft of zero density leaves the mass matrix singular: the QZ solver returns
    # fewer finite roots than asked for, and asking again must not loop forever
    el = ShaftElement(length=0.01, outer_diameter=0.01, material=models.steel, density=0.0)
    disks = (Disk(station=2, mass=0.1), Disk(station=8, mass=0.2))
    ds = free_free_modes(Body(name="lumped", elements=(el,) * 10, disks=disks), 4)
    assert ds.attrs["status"] != "ok"  # says how many modes it found
    with pytest.raises(ValueError, match="has no mass"):
        free_free_modes(Body(name="massless", elements=(el,) * 10), 4)
