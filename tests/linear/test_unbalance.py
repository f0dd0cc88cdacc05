"""Synchronous imbalance response against the Jeffcott rotor closed form."""

import numpy as np
import pytest

from turborotor.linear import imbalance_forces, unbalance_response
from turborotor.model import Body, Disk, Imbalance, Material, RotorSystem, ShaftElement
from turborotor.rotor import assemble, shear_coefficient

STEEL = Material(name="steel", density=7800.0, young_modulus=2.0e11, shear_modulus=7.7e10)
SPAN, D = 0.4, 0.02
M_DISK, IP, IT = 5.0, 0.02, 0.012
K_B, C_B = 2e6, 300.0


def _jeffcott(imbalances) -> RotorSystem:
    # massless Timoshenko shaft, central disk, isotropic spring-dampers at both ends
    el = ShaftElement(length=SPAN / 2, outer_diameter=D, material=STEEL, density=0.0)
    rotor = Body(
        name="rotor",
        elements=(el, el),
        disks=(Disk(station=1, mass=M_DISK, polar_inertia=IP, transverse_inertia=IT),),
    )
    return RotorSystem(rotor=rotor, imbalances=tuple(imbalances))


def _closed_form(omega, u):
    """Disk and bearing response of the Jeffcott rotor (complex, x direction).

    Midspan shaft stiffness with shear, k_s = 1 / (L^3 / 48EI + L / 4 kGA); each
    support z_b = k_b + i Omega c_b carries half the shaft force P, so the disk
    sees k_eff = 1 / (1/k_s + 1/(2 z_b)) and X_d = u Omega^2 / (k_eff - m Omega^2),
    X_b = k_eff X_d / (2 z_b). The disk does not tilt (symmetry), so its I_p and
    I_t do not enter.
    """
    EI = STEEL.young_modulus * np.pi / 64 * D**4
    nu = STEEL.young_modulus / (2 * STEEL.shear_modulus) - 1
    kGA = shear_coefficient(nu, 0.0) * STEEL.shear_modulus * np.pi / 4 * D**2
    k_s = 1 / (SPAN**3 / (48 * EI) + SPAN / (4 * kGA))
    z_b = K_B + 1j * omega * C_B
    k_eff = 1 / (1 / k_s + 1 / (2 * z_b))
    X_d = u * omega**2 / (k_eff - M_DISK * omega**2)
    return X_d, k_eff * X_d / (2 * z_b)


def test_jeffcott_response_matches_the_closed_form(models):
    phase = np.radians(30.0)
    imb = Imbalance(station=1, amount=1e-4, phase=phase)
    system = _jeffcott([imb])
    system = RotorSystem(
        rotor=system.rotor,
        imbalances=system.imbalances,
        connections=(
            models.spring("A", "rotor", 0, K_B, C_B),
            models.spring("B", "rotor", 2, K_B, C_B),
        ),
    )
    speeds = np.linspace(50.0, 2000.0, 40)  # through the critical speed (~450 rad/s)
    ds = unbalance_response(assemble(system), speeds)
    X_d, X_b = _closed_form(speeds, 1e-4 * np.exp(1j * phase))
    disk = ds.response.sel(node=1)
    # the element is exact for a massless shaft: agreement to round-off, 1e-10
    assert np.allclose(disk.sel(direction="x"), X_d, rtol=1e-10, atol=0)
    assert np.allclose(ds.response.sel(node=0, direction="x"), X_b, rtol=1e-10, atol=0)
    # a forward circular orbit: Y = -i X at every node (isotropic system)
    assert np.allclose(ds.response.sel(direction="y"), -1j * ds.response.sel(direction="x"))
    assert np.allclose(ds.amplitude, np.abs(ds.response))
    assert np.allclose(np.radians(ds.phase.sel(node=1, direction="x")), np.angle(X_d))
    # no tilt at the symmetric midspan
    assert np.abs(ds.rotation.sel(node=1)).max() < 1e-12 * np.abs(disk).max()
    # the peak lies at the damped critical speed of the closed form
    assert int(np.argmax(ds.amplitude.sel(node=1, direction="x").values)) == int(
        np.argmax(np.abs(X_d))
    )


def test_response_is_linear_in_the_imbalances(models):
    conns = (models.spring("A", "rotor", 0, K_B, C_B), models.spring("B", "rotor", 2, K_B, C_B))
    imbs = (Imbalance(station=1, amount=2e-5, phase=0.3), Imbalance(station=2, amount=1e-5))
    system = RotorSystem(rotor=_jeffcott([]).rotor, imbalances=imbs, connections=conns)
    model = assemble(system)
    speeds = np.array([0.0, 300.0, 900.0])
    both = unbalance_response(model, speeds)
    parts = [unbalance_response(model, speeds, imbalances=(i,)) for i in imbs]
    assert np.allclose(both.response, parts[0].response + parts[1].response, rtol=1e-12)
    assert np.all(both.response.isel(speed=0) == 0)  # no force at rest
    # the force vector: m e e^{i phi} on x and -i times that on y
    F = imbalance_forces(model, imbs[:1])
    assert F[model.dof_map.dof("rotor", 1, "x")] == pytest.approx(2e-5 * np.exp(0.3j))
    assert F[model.dof_map.dof("rotor", 1, "y")] == pytest.approx(-2e-5j * np.exp(0.3j))
    assert both.response.attrs["units"] == "m"
    assert both.attrs["imbalance_total"] == pytest.approx(3e-5)


def test_gyroscopic_overhung_response_matches_the_forward_whirl_equation(models):
    # Overhung disk on a massless EB shaft: for a synchronous forward whirl at W the
    # tip equations are (r = x + iy, phi = theta_y - i theta_x)
    #   (k11 - m W^2) r + k12 phi = u W^2,  k12 r + (k22 - (I_t - I_p) W^2) phi = 0,
    # so the gyroscopic term stiffens the tilt. The element and the springs are
    # exact: agreement to round-off, 1e-9.
    from turborotor.rotor import BeamTheory

    p = models.overhung
    u = 1e-5
    model = assemble(models.overhung_rotor(imbalance=u), theory=BeamTheory.EULER_BERNOULLI)
    (k11, k12), (_, k22) = models.overhung_tip_stiffness()
    speeds = np.array([100.0, 1000.0, 3000.0])
    ds = unbalance_response(model, speeds)
    for s, W in enumerate(speeds):
        A = np.array([[k11 - p["m"] * W**2, k12], [k12, k22 - (p["It"] - p["Ip"]) * W**2]])
        r, phi = np.linalg.solve(A, [u * W**2, 0.0])
        tip = ds.sel(node=3).isel(speed=s)
        assert complex(tip.response.sel(direction="x")) == pytest.approx(r, rel=1e-9)
        # a forward circular tilt phi(t) = Phi e^{iWt} has theta_y = Re(Phi e^{iWt}) and
        # theta_x = -Im(Phi e^{iWt}), i.e. complex amplitudes Phi and i Phi
        theta_y = complex(tip.rotation.sel(angle="theta_y"))
        assert theta_y == pytest.approx(phi, rel=1e-9)
        assert complex(tip.rotation.sel(angle="theta_x")) == pytest.approx(1j * phi, rel=1e-9)
