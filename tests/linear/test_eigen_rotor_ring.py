"""Rotor + ring systems: two-body closed form, solver agreement, the Dataset."""

import numpy as np
import pytest
import xarray as xr
from scipy.optimize import linear_sum_assignment

from turborotor.linear import EigenMethod, campbell, damped_modes
from turborotor.model import (
    Body,
    CoefficientTable,
    Connection,
    ConnectionKind,
    Disk,
    Material,
    RotorSystem,
    ShaftElement,
    StationRef,
)
from turborotor.rotor import assemble

K_I, K_O, C_I, C_O = 1e5, 3e5, 5.0, 20.0
A = 0.02  # films at +-A from both centres of mass


def _positive_roots(poly):
    roots = np.roots(poly)
    return np.concatenate([roots[roots.imag > 0], np.conj(roots[roots.imag < 0])])


def test_rigid_rotor_and_ring_match_the_two_body_closed_form(models):
    # Both bodies rigid (E = 1e4 steel) and symmetric about z = 0.05 m, so cylindrical
    # and conical motions decouple. With film impedances z = k + c s (two films each):
    #   cyl: (m_R s^2 + 2 z_i)(m_r s^2 + 2 z_i + 2 z_o) - 4 z_i^2 = 0
    #   con: (I_R s^2 - i I_pR Omega s + 2a^2 z_i)(I_r s^2 + 2a^2 (z_i + z_o)) - 4a^4 z_i^2 = 0
    # (the ring does not spin). A wrong sign in the rotor-ring coupling changes every
    # root. Residual flexibility of the "rigid" bodies: ~1e-6 (overhung disks,
    # m w^2 b^3 / 3EI = 7e-7), so the tolerance is 1e-5.
    system = models.rigid_rotor_and_ring(K_I, K_O, C_I, C_O)
    mR, IR, IpR = models.rigid_inertia(system.rotor)
    mr, Ir, _ = models.rigid_inertia(system.ring)
    zi, zo = np.array([C_I, K_I]), np.array([C_O, K_O])
    omega = 2000.0
    cyl = np.polysub(
        np.polymul(np.polyadd([mR, 0, 0], 2 * zi), np.polyadd([mr, 0, 0], 2 * (zi + zo))),
        4 * np.polymul(zi, zi),
    )
    con = np.polysub(
        np.polymul(
            np.polyadd([IR, -1j * IpR * omega, 0], 2 * A**2 * zi),
            np.polyadd([Ir, 0, 0], 2 * A**2 * (zi + zo)),
        ),
        4 * A**4 * np.polymul(zi, zi),
    )
    lam_cyl, lam_con = _positive_roots(cyl), _positive_roots(con)
    expected = np.concatenate([lam_cyl, lam_con])
    ds = damped_modes(assemble(system), omega, n_modes=8)
    got = ds.eigenvalue.values[0]
    _, idx = linear_sum_assignment(np.abs(expected[:, None] - got[None, :]))
    assert np.allclose(got[idx], expected, rtol=1e-5, atol=0)
    # the body with more kinetic energy names the mode: ring/rotor amplitude ratio
    # from the first row of each 2x2 system
    ratio_cyl = (mR * lam_cyl**2 + 2 * np.polyval(zi, lam_cyl)) / (2 * np.polyval(zi, lam_cyl))
    ring_cyl = mr * np.abs(ratio_cyl) ** 2 > mR
    poly_con = IR * lam_con**2 - 1j * IpR * omega * lam_con + 2 * A**2 * np.polyval(zi, lam_con)
    ring_con = Ir * np.abs(poly_con / (2 * A**2 * np.polyval(zi, lam_con))) ** 2 > IR
    owner = np.where(np.concatenate([ring_cyl, ring_con]), "ring", "rotor")
    kind = ["cylindrical"] * lam_cyl.size + ["conical"] * lam_con.size
    expected_labels = [f"{o} {k}" for o, k in zip(owner, kind, strict=True)]
    assert list(ds.shape.values[0][idx]) == expected_labels
    assert "ring cylindrical" in expected_labels  # the test covers both owners
    assert "rotor conical" in expected_labels


def _tc_like(n_rotor=24, n_ring=8) -> RotorSystem:
    """A flexible turbocharger-like rotor on a flexible ring, speed-dependent films."""
    steel = Material(name="steel", density=7833.0, young_modulus=2.05e11, poisson_ratio=0.29)
    brass = Material(name="brass", density=8500.0, young_modulus=1.0e11, poisson_ratio=0.34)
    z = np.linspace(0.0, 0.1, n_rotor + 1)
    zm = 0.5 * (z[1:] + z[:-1])
    d = np.where((zm > 0.02) & (zm < 0.05), 6e-3, 8e-3)
    rotor = Body(
        name="rotor",
        elements=tuple(
            ShaftElement(length=0.1 / n_rotor, outer_diameter=x, material=steel) for x in d
        ),
        disks=(
            Disk(station=3, mass=0.022, polar_inertia=2.8e-6, transverse_inertia=1.9e-6),
            Disk(station=n_rotor - 2, mass=0.054, polar_inertia=4.8e-6, transverse_inertia=4e-6),
        ),
    )
    ring_el = ShaftElement(
        length=0.03 / n_ring, outer_diameter=10.9e-3, inner_diameter=6e-3, material=brass
    )
    ring = Body(name="ring", elements=(ring_el,) * n_ring, z0=0.025)
    speeds = np.linspace(0.0, 25000.0, 6)

    def film(a, b, k, kxy, c):
        K = np.array([[[k, kxy * s / speeds[-1]], [-kxy * s / speeds[-1], k]] for s in speeds])
        C = np.broadcast_to(np.eye(2) * c, (speeds.size, 2, 2))
        kind = ConnectionKind.INNER_FILM if b is not None else ConnectionKind.OUTER_FILM
        return Connection(
            name=f"{a}-{b}",
            kind=kind,
            a=a,
            b=b,
            coefficients=CoefficientTable(speeds=speeds, K=K, C=C),
        )

    conns = []
    for rs, gs in ((int(0.025 / 0.1 * n_rotor), 0), (int(0.055 / 0.1 * n_rotor), n_ring)):
        ra, ga = StationRef(body="rotor", station=rs), StationRef(body="ring", station=gs)
        conns += [film(ra, ga, 2e6, 1.5e6, 150.0), film(ga, None, 1e5, 0.0, 400.0)]
    return RotorSystem(rotor=rotor, ring=ring, connections=tuple(conns))


def test_sparse_and_dense_solvers_agree_on_a_damped_rotor_ring_model():
    # Same operator, two eigensolvers (ARPACK vs LAPACK). The sparse one guarantees
    # every root within its search radius; the dense one finds all, including
    # near-critically damped ring modes (|lambda| ~ 2e5 1/s here) outside it. Within
    # the radius the two agree to round-off amplified by the condition numbers of
    # the eigenvalues of this non-normal (damped, cross-coupled) operator: measured
    # 2.4e-8 relative, tolerance 1e-7.
    model = assemble(_tc_like())
    speeds = np.array([5000.0, 20000.0])
    dense = damped_modes(model, speeds, n_modes=12, method=EigenMethod.DENSE)
    sparse = damped_modes(model, speeds, n_modes=8, method=EigenMethod.SPARSE)
    assert np.all(np.isinf(dense.search_radius))
    for s in range(speeds.size):
        radius = float(sparse.search_radius[s])
        inside = np.abs(dense.eigenvalue.values[s]) < radius
        lam_d = dense.eigenvalue.values[s][inside][:8]
        assert lam_d.size == 8
        assert np.allclose(sparse.eigenvalue.values[s], lam_d, rtol=5e-8, atol=0)
        pick = np.flatnonzero(inside)[:8]
        assert np.array_equal(sparse.whirl.values[s], dense.whirl.values[s][pick])
        assert np.array_equal(sparse.shape.values[s], dense.shape.values[s][pick])
        # shapes agree once both are normalised (largest translation 1): to the
        # eigenvector accuracy, ~eps / gap relative (measured 2e-6 for the closest pair)
        diff = np.abs(sparse.mode_shape.values[s] - dense.mode_shape.values[s][pick])
        assert diff.max() < 1e-5 * np.abs(dense.mode_shape.values[s]).max()
    # the heavily damped roots the sparse search leaves out lie outside its radius
    missed = np.abs(dense.eigenvalue.values[0]) >= float(sparse.search_radius[0])
    assert np.all(dense.damping_ratio.values[0][missed] > 0.99)


def test_eigenpairs_satisfy_the_equations_of_motion():
    model = assemble(_tc_like())
    omega = 15000.0
    ds = damped_modes(model, omega, n_modes=10)
    K_c, C_c = model.connection_matrices(omega)
    K, C, M = model.K + K_c, C_c + omega * model.G, model.M
    norm = {name: abs(X).sum(axis=1).max() for name, X in (("M", M), ("C", C), ("K", K))}
    for lam, shape in zip(ds.eigenvalue.values[0], ds.mode_shape.values[0], strict=True):
        q = shape.ravel()
        residual = lam**2 * (M @ q) + lam * (C @ q) + K @ q
        # normwise backward error of the quadratic eigenpair (Tisseur, Linear Algebra
        # Appl. 309 (2000) 339). ARPACK converges the Ritz values to machine precision
        # and the vectors to ~eps / gap: measured 1.7e-12; tolerance 1e-10 (a sign
        # error or a missing term in any matrix gives O(1)).
        scale = (abs(lam) ** 2 * norm["M"] + abs(lam) * norm["C"] + norm["K"]) * np.abs(q).max()
        assert np.abs(residual).max() < 1e-10 * scale


def test_dataset_layout_and_round_trip(tmp_path):
    model = assemble(_tc_like())
    speeds = np.array([0.0, 10000.0, 20000.0])
    ds = campbell(model, speeds, n_modes=6)
    assert ds.natural_frequency.dims == ("speed", "mode")
    assert ds.mode_shape.dims == ("speed", "mode", "node", "direction")
    assert np.allclose(ds.speed, speeds * 30 / np.pi)
    assert np.array_equal(ds.speed_rad_s, speeds)
    assert ds.natural_frequency.attrs["units"] == "Hz"
    assert ds.eigenvalue.attrs["units"] == "1/s"
    assert list(ds.direction.values) == ["x", "y", "theta_x", "theta_y"]
    assert list(np.unique(ds.body.values)) == ["ring", "rotor"]
    assert ds.attrs["status"] == "ok"
    assert np.all(ds.n_found == 6)
    # frequencies sorted at each speed; damping ratio and log decrement consistent
    assert np.all(np.diff(ds.natural_frequency.values, axis=1) >= 0)
    zeta = ds.damping_ratio.values
    delta = ds.log_decrement.values
    assert np.allclose(delta, 2 * np.pi * zeta / np.sqrt(1 - zeta**2), rtol=1e-10)
    # the largest translation of each shape is 1
    trans = np.abs(ds.mode_shape.sel(direction=["x", "y"]).values)
    assert np.allclose(trans.max(axis=(2, 3)), 1.0)
    path = tmp_path / "modes.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    back = xr.open_dataset(path, engine="h5netcdf").load()
    assert np.array_equal(back.eigenvalue, ds.eigenvalue)
    assert np.array_equal(back.shape, ds.shape)


def test_a_free_rotor_uses_a_shifted_factorisation():
    # no connections: K is singular; the rigid-body roots (lambda = 0) are dropped and
    # the first free-free bending pair appears (checked against free_free_modes)
    from turborotor.linear import free_free_modes

    system = _tc_like()
    free = RotorSystem(rotor=system.rotor)
    ds = damped_modes(assemble(free), 0.0, n_modes=2, method=EigenMethod.SPARSE)
    assert ds.attrs["shift"] < 0
    ff = free_free_modes(system.rotor, 1)
    # the shifted matrix K + sigma^2 M has a condition number ~ (w_max / sigma)^2
    # ~ 1e6, so round-off grows to ~1e-9 (measured 1.1e-9 between the two members
    # of the degenerate pair): tolerance 1e-8
    assert np.allclose(ds.natural_frequency.values[0], ff.freefree_frequency.values[0], rtol=1e-8)


def test_bad_arguments_are_refused():
    model = assemble(_tc_like())
    with pytest.raises(ValueError, match="n_modes must be a positive integer"):
        damped_modes(model, 0.0, n_modes=0)
    with pytest.raises(ValueError, match="speeds must be"):
        damped_modes(model, [np.nan])
