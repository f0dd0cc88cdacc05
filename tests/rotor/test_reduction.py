"""Craig-Bampton reduction: frequencies, shapes, statics and the reduced model's layout.

The reference is the full finite element model of the same system (the reduction
is a Rayleigh-Ritz projection of it, so the full model is the exact answer the
reduced one must approach). Case B is ``examples/tc_sfrb.toml`` (rotor 60 + ring 20
elements, its placeholder film tables, top speed 240 krpm = 4 kHz), Case D is
``examples/simple_rotor.toml``. "Below twice the top speed" means an undamped
natural frequency ``|lambda| / 2 pi`` below 8 kHz: the film relaxation roots of the
full model at ``|lambda| ~ 9 MHz`` (a film damper against the local element
stiffness, mesh-dependent) have small ``Im(lambda)`` but are not modes in that range.
"""

import functools
import itertools
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.optimize import linear_sum_assignment

from turborotor.io import load_model
from turborotor.linear import EigenMethod, damped_modes, free_free_modes
from turborotor.model import StationRef
from turborotor.rotor import assemble
from turborotor.rotor.reduction import (
    DEFAULT_MODES,
    TRANSLATION_MODES,
    ReducedModel,
    Reduction,
    boundary_stations,
    craig_bampton,
    reduce_model,
)
from turborotor.units import rpm_to_rad_s

ROOT = Path(__file__).resolve().parents[2]
CASES = {"case_b": "tc_sfrb.toml", "case_d": "simple_rotor.toml"}
SPEEDS = rpm_to_rad_s(np.array([30e3, 120e3, 240e3]))
#: twice the top speed of Case B (240 krpm = 4 kHz), rad/s
W_MAX = 2.0 * np.pi * 8e3
#: the issue's accuracy target for the damped natural frequencies
FREQ_TOL = 1e-3


@functools.cache
def _load(name: str):
    tc = load_model(ROOT / "examples" / CASES[name])
    full = assemble(tc.system)
    # all roots of the full model (dense), the reference of every comparison
    ref = damped_modes(full, SPEEDS, 60, method=EigenMethod.DENSE)
    return tc, full, ref


@pytest.fixture(params=sorted(CASES))
def case(request):
    return (request.param, *_load(request.param))


def _matched_errors(ref, ds):
    """Per speed: reference roots with |lambda| < W_MAX and their reduced partners."""
    out = []
    for s in range(SPEEDS.size):
        lf = ref.eigenvalue.values[s]
        lr = ds.eigenvalue.values[s]
        lf, lr = lf[np.isfinite(lf)], lr[np.isfinite(lr)]
        a = lf[np.abs(lf) < W_MAX]
        assert lr.size >= a.size
        _, j = linear_sum_assignment(np.abs(a[:, None] - lr[None, :]))
        out.append((a, lr[j], lr))
    return out


def _worst_frequency_error(ref, reduced) -> float:
    ds = damped_modes(reduced, SPEEDS, 60, method=EigenMethod.DENSE)
    return max(np.max(np.abs(b.imag / a.imag - 1.0)) for a, b, _ in _matched_errors(ref, ds))


def test_damped_frequencies_below_twice_top_speed_match_the_full_model(case):
    # The default reduction reproduces every damped natural frequency below 8 kHz
    # at 30, 120 and 240 krpm within the 0.1 % of the issue (measured worst: Case B
    # 1.6e-4, on the zeta = 0.999 film mode whose Im(lambda) = |lambda| sqrt(1 - zeta^2)
    # magnifies the eigenvalue error 20-fold; Case D 7.1e-4, a 6 kHz bending mode).
    # Damping ratios: zeta = -Re(lambda) / |lambda| moves by at most about twice the
    # relative eigenvalue error, so 1e-3 absolute (measured 8e-5 and 4e-4).
    _, _, full, ref = case
    reduced = craig_bampton(full)
    ds = damped_modes(reduced, SPEEDS, 60)
    for a, b, lr in _matched_errors(ref, ds):
        assert a.size >= 10  # the comparison covers the range
        assert np.all(np.abs(b.imag / a.imag - 1.0) < FREQ_TOL)
        zeta_a, zeta_b = -a.real / np.abs(a), -b.real / np.abs(b)
        assert np.all(np.abs(zeta_b - zeta_a) < 1e-3)
        # no spurious root in the range: one reduced root per full one
        assert np.count_nonzero(np.abs(lr) < 0.99 * W_MAX) <= a.size


def test_translation_boundaries_also_match_the_full_model(case):
    # Without the boundary stations' rotations (the transient's reduction) the
    # rotations are interior DOFs; its defaults, 10 rotor modes per plane, hold the
    # damped frequencies below 8 kHz within the 0.1 % on both cases with the
    # film stations alone (measured worst: Case B 5.4e-4, its ring's 4 modes; Case D
    # 7.7e-4, where 8 rotor modes give 1.6e-3). The damping ratios as above.
    name, _, full, ref = case
    reduced = craig_bampton(full, boundary_rotations=False)
    assert reduced.n_modes["rotor"] == 2 * TRANSLATION_MODES["rotor"]
    ds = damped_modes(reduced, SPEEDS, 60)
    for a, b, lr in _matched_errors(ref, ds):
        assert a.size >= 10
        assert np.all(np.abs(b.imag / a.imag - 1.0) < FREQ_TOL), name
        assert np.all(np.abs(-b.real / np.abs(b) + a.real / np.abs(a)) < 1e-3)
        assert np.count_nonzero(np.abs(lr) < 0.99 * W_MAX) <= a.size


def test_translation_boundaries_keep_the_translations_physical():
    # Case B's films act on translations: every boundary station keeps x and y, none
    # its rotations. The static deflection under a film-station load is still exact
    # (the constraint modes), to round-off as above.
    tc = load_model(ROOT / "examples" / CASES["case_b"])
    full = assemble(tc.system)
    outputs = tc.analysis.unbalance.output_stations
    reduced = craig_bampton(full, output_stations=outputs, boundary_rotations=False)
    stations = boundary_stations(tc.system, outputs)
    expected = {(b, s, d) for b, ss in stations.items() for s in ss for d in ("x", "y")}
    assert set(reduced.dof_index) == expected
    nose = outputs[0]
    with pytest.raises(ValueError, match="not a physical DOF"):
        reduced.dof(nose.body, nose.station, "theta_x")
    Kc_full, _ = full.connection_matrices(SPEEDS[1])
    Kc_red, _ = reduced.connection_matrices(SPEEDS[1])
    conn = tc.system.connections[0]
    f = np.zeros(full.n_dof)
    f[full.dof_map.dof(conn.a.body, conn.a.station, "y")] = 1.0
    q_full = np.linalg.solve((full.K + Kc_full).toarray(), f)
    p = np.linalg.solve(reduced.K + Kc_red.toarray(), reduced.reduce_forces(f))
    assert np.allclose(reduced.expand(p), q_full, rtol=0, atol=1e-8 * np.abs(q_full).max())


def test_frequency_error_falls_as_fixed_interface_modes_are_added():
    # Rayleigh-Ritz: a larger basis contains the smaller one, so the error cannot grow
    # (up to round-off); from 2 to 8 rotor modes per plane it falls by more than 100x
    # (measured 9.4e-2, 8.9e-3, 4.6e-3, 1.6e-4 for 2, 4, 6, 8; the smallest count that
    # meets 0.1 % is 8, the default).
    _, full, ref = _load("case_b")
    errors = [_worst_frequency_error(ref, craig_bampton(full, {"rotor": n})) for n in (2, 4, 6, 8)]
    assert all(e1 < e0 * (1.0 + 1e-6) for e0, e1 in itertools.pairwise(errors))
    assert errors[-1] < errors[0] / 100.0
    assert errors[-1] < FREQ_TOL < errors[-2]
    assert DEFAULT_MODES["rotor"] == 8


def test_free_free_frequencies_of_each_body(case):
    # Each body's reduced M and K alone (boundary free) are a Ritz basis of the free
    # body: its frequencies bound the full ones from above, and those below 8 kHz
    # agree within 0.1 %. The free body is a harder case than the connected system
    # (its boundary moves freely, so more of the interior shape is carried by the
    # modes): with the default 8 rotor modes per plane Case B's 996.0 and 4328.2 Hz
    # match (against 996.0 and 4328.0 Hz), but Case D's longer rotor (lower fixed-
    # interface modes: the first one left out is at 30 kHz, against 62 kHz on Case B)
    # has its fourth mode, 6.97 kHz, 1.5e-3 high; with 12 modes per plane (first left
    # out 67 kHz) every mode below 8 kHz is within 1.5e-4 for both cases.
    _, tc, full, _ = case
    reduced = craig_bampton(full, {"rotor": 12})
    for body_name, body in tc.system.bodies.items():
        sl = reduced.body_coordinates[body_name]
        lam = sla.eigh(reduced.K[sl, sl], reduced.M[sl, sl], eigvals_only=True)
        # four rigid-body roots, then degenerate pairs: one of each pair
        f_red = np.sqrt(lam[4::2]) / (2.0 * np.pi)
        f_full = free_free_modes(body, 4).freefree_frequency.values
        k = min(f_red.size, f_full.size)
        assert np.all(f_red[:k] >= f_full[:k] * (1.0 - 1e-9))
        low = f_full[:k] < W_MAX / (2.0 * np.pi)
        assert np.all(np.abs(f_red[:k][low] / f_full[:k][low] - 1.0) < FREQ_TOL)
        # the first mode of every body, even far above the range (the Case B ring's
        # 30.4 kHz, 0.4 % high with 4 ring modes per plane), is within 1 %
        assert f_red[0] == pytest.approx(f_full[0], rel=1e-2)
    assert reduced.n_modes[tc.system.rotor.name] == 24


def test_expanded_mode_shapes_match_the_full_model(case):
    # MAC > 0.999 for every mode below 8 kHz at 120 krpm (measured > 0.99999 on Case B).
    _, _, full, ref = case
    reduced = craig_bampton(full)
    speed = SPEEDS[1:2]
    ds = damped_modes(reduced, speed, 60)
    a_all = ref.eigenvalue.values[1]
    for k in np.flatnonzero(np.abs(a_all) < W_MAX):
        j = int(np.nanargmin(np.abs(ds.eigenvalue.values[0] - a_all[k])))
        x = ref.mode_shape.values[1, k].ravel()
        y = ds.mode_shape.values[0, j].ravel()
        assert y.size == full.n_dof
        mac = np.abs(np.vdot(x, y)) ** 2 / (np.vdot(x, x).real * np.vdot(y, y).real)
        assert mac > 0.999
        assert ds.shape.values[0, j] == ref.shape.values[1, k]


def test_boundary_dofs_are_exactly_physical(case):
    # A unit force at a film station of the connected system (films at 120 krpm hold
    # both bodies) gives the full model's static deflection at every DOF: the
    # constraint modes are exact static solutions, so only round-off remains (the
    # systems' condition numbers ~1e8: tolerance 1e-8 of the largest deflection).
    _, tc, full, _ = case
    reduced = craig_bampton(full, output_stations=tc.analysis.unbalance.output_stations)
    speed = SPEEDS[1]
    Kc_full, _ = full.connection_matrices(speed)
    Kc_red, _ = reduced.connection_matrices(speed)
    for conn in tc.system.connections:
        for direction in ("x", "y"):
            ref = conn.a
            f = np.zeros(full.n_dof)
            f[full.dof_map.dof(ref.body, ref.station, direction)] = 1.0
            q_full = np.linalg.solve((full.K + Kc_full).toarray(), f)
            p = np.linalg.solve(reduced.K + Kc_red.toarray(), reduced.reduce_forces(f))
            q_red = reduced.expand(p)
            assert np.allclose(q_red, q_full, rtol=0, atol=1e-8 * np.abs(q_full).max())
            # and the reduced coordinate of a physical DOF is that DOF's deflection
            i = reduced.dof(ref.body, ref.station, direction)
            assert p[i] == pytest.approx(q_full[full.dof_map.dof(ref.body, ref.station, direction)])


def test_the_reduced_model_keeps_the_full_structure():
    tc = load_model(ROOT / "examples" / CASES["case_b"])
    full = assemble(tc.system, ring_speed_ratio=0.3)
    outputs = tc.analysis.unbalance.output_stations
    reduced = craig_bampton(full, output_stations=outputs)
    stations = boundary_stations(tc.system, outputs)
    assert stations == {"rotor": (3, 25, 37, 58), "ring": (2, 17)}
    # T keeps each physical DOF as a unit column: identity on the physical rows
    T = reduced.T.toarray()
    phys = T[reduced.physical_dofs][:, reduced.physical_index]
    assert np.array_equal(phys, np.eye(reduced.physical_dofs.size))
    assert np.count_nonzero(T[reduced.physical_dofs]) == reduced.physical_dofs.size
    for (body, station, direction), i in reduced.dof_index.items():
        assert (
            reduced.physical_index[
                list(reduced.physical_dofs).index(full.dof_map.dof(body, station, direction))
            ]
            == i
        )
    # projections: symmetric M, K; skew G, per unit shaft speed with the ring's spin
    M_proj = T.T @ full.M @ T
    assert np.allclose(reduced.M, M_proj, rtol=0, atol=1e-12 * np.abs(M_proj).max())
    assert np.array_equal(reduced.M, reduced.M.T)
    assert np.array_equal(reduced.G, -reduced.G.T)
    ring = reduced.body_coordinates["ring"]
    G_ring = T[:, ring].T @ full.G.toarray() @ T[:, ring]
    assert np.abs(reduced.G[ring, ring]).max() > 0.0
    assert np.allclose(reduced.G[ring, ring], G_ring, rtol=0, atol=1e-12 * np.abs(G_ring).max())
    # the connection matrices on the reduced coordinates are the full ones renumbered
    Kc_full, Cc_full = (m.toarray() for m in full.connection_matrices(SPEEDS[2]))
    Kc_red, Cc_red = (m.toarray() for m in reduced.connection_matrices(SPEEDS[2]))
    assert np.array_equal(T.T @ Kc_full @ T, Kc_red)
    assert np.array_equal(T.T @ Cc_full @ T, Cc_red)
    # defaults by role: 8 modes per plane for the rotor, 4 for the ring, both planes
    assert reduced.n_modes == {"rotor": 16, "ring": 8}
    assert reduced.n_dof == 4 * (4 + 2) + 16 + 8
    assert np.isfinite(reduced.frequency_limit)
    assert isinstance(reduce_model(full, Reduction(output_stations=outputs)), ReducedModel)


def test_ring_speed_ratio_enters_through_the_projected_gyroscopic_matrix():
    # A spinning ring (ratio 0.5): the reduced model still matches the full one.
    tc = load_model(ROOT / "examples" / CASES["case_b"])
    full = assemble(tc.system, ring_speed_ratio=0.5)
    speeds = SPEEDS[2:]
    ref = damped_modes(full, speeds, 40, method=EigenMethod.DENSE)
    ds = damped_modes(craig_bampton(full), speeds, 40)
    a = ref.eigenvalue.values[0]
    a = a[np.abs(a) < W_MAX]
    b = ds.eigenvalue.values[0]
    b = b[np.isfinite(b)]
    _, j = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    assert np.all(np.abs(b[j].imag / a.imag - 1.0) < FREQ_TOL)


def test_bad_inputs_are_refused():
    tc = load_model(ROOT / "examples" / CASES["case_d"])
    full = assemble(tc.system)
    with pytest.raises(ValueError, match="unknown bodies"):
        craig_bampton(full, {"shaft": 3})
    with pytest.raises(ValueError, match="integer >= 0"):
        craig_bampton(full, -1)
    with pytest.raises(ValueError, match="out of range"):
        craig_bampton(full, output_stations=(StationRef(body="rotor", station=99),))
    with pytest.raises(ValueError, match="not a physical DOF"):
        craig_bampton(full).dof("rotor", 0, "x")
    with pytest.raises(ValueError, match="integers >= 0"):
        Reduction(n_modes=1.5)
    with pytest.raises(TypeError, match="already reduced"):
        reduce_model(craig_bampton(full), Reduction())
    free = assemble(type(tc.system)(rotor=tc.system.rotor))
    with pytest.raises(ValueError, match="no connection and no output station"):
        craig_bampton(free)
    # a free body with an output station is reduced (its boundary removes the rigid motion
    # from the interior only)
    one = craig_bampton(free, 2, output_stations=(StationRef(body="rotor", station=0),))
    assert one.n_dof == 4 + 4
