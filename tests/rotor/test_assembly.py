"""Assembled matrices: structure, conservation of mass and inertia, DOF map, connections."""

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st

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
from turborotor.rotor import DIRECTIONS, assemble, body_matrices

STEEL = Material(name="steel", density=7833.0, young_modulus=2.05e11, poisson_ratio=0.29)
BRASS = Material(name="brass", density=8500.0, young_modulus=1.0e11, poisson_ratio=0.34)


def _rotor() -> Body:
    # stepped, hollow in part, with a low-density hub element and two wheels
    d = [8e-3, 8e-3, 6e-3, 6e-3, 6e-3, 6e-3, 10e-3, 12e-3]
    els = [ShaftElement(length=5e-3, outer_diameter=x, material=STEEL) for x in d]
    els[3] = ShaftElement(length=7e-3, outer_diameter=6e-3, inner_diameter=2e-3, material=STEEL)
    els[7] = ShaftElement(length=4e-3, outer_diameter=12e-3, material=STEEL, density=100.0)
    disks = (
        Disk(station=0, mass=0.022, polar_inertia=2.8e-6, transverse_inertia=1.9e-6),
        Disk(station=8, mass=0.054, polar_inertia=4.8e-6, transverse_inertia=4.0e-6),
    )
    return Body(name="rotor", elements=tuple(els), disks=disks)


def _ring() -> Body:
    el = ShaftElement(length=4e-3, outer_diameter=10.9e-3, inner_diameter=6.0e-3, material=BRASS)
    return Body(name="ring", elements=(el,) * 5, z0=8e-3)


def _film(name, kind, a, b, K, C):
    table = CoefficientTable.constant(np.asarray(K, float), np.asarray(C, float))
    return Connection(name=name, kind=kind, a=a, b=b, coefficients=table)


K_IN = [[3e6, 1.2e6], [-0.9e6, 2.5e6]]  # cross-coupled, non-symmetric film
C_IN = [[400.0, 30.0], [-20.0, 350.0]]
K_OUT = [[2e5, 0.0], [0.0, 1e5]]
C_OUT = [[900.0, 0.0], [0.0, 800.0]]


def _system() -> RotorSystem:
    r, g = "rotor", "ring"
    conns = []
    for rs, gs in ((2, 0), (6, 5)):
        a, b = StationRef(body=r, station=rs), StationRef(body=g, station=gs)
        conns.append(_film(f"inner {rs}", ConnectionKind.INNER_FILM, a, b, K_IN, C_IN))
        conns.append(_film(f"outer {gs}", ConnectionKind.OUTER_FILM, b, None, K_OUT, C_OUT))
    return RotorSystem(rotor=_rotor(), ring=_ring(), connections=tuple(conns))


def _rigid_motions(z: np.ndarray, z_ref: float) -> np.ndarray:
    """Columns: x translation, y translation, rotation about +y, rotation about +x."""
    n = z.size
    R = np.zeros((4 * n, 4))
    R[0::4, 0] = 1.0
    R[1::4, 1] = 1.0
    R[0::4, 2] = z - z_ref  # rotation about +y: x = (z - z_ref) theta_y
    R[3::4, 2] = 1.0
    R[1::4, 3] = -(z - z_ref)  # rotation about +x: y = -(z - z_ref) theta_x
    R[2::4, 3] = 1.0
    return R


def test_matrices_are_symmetric_definite_and_skew():
    model = assemble(_system())
    M, K, G = (m.toarray() for m in (model.M, model.K, model.G))
    assert np.array_equal(M, M.T)
    assert np.array_equal(K, K.T)
    assert np.array_equal(G, -G.T)
    np.linalg.cholesky(M)  # raises unless positive definite
    # structural K of two free bodies: positive semi-definite with 4 rigid modes each
    w = np.linalg.eigvalsh(0.5 * (K + K.T))
    assert np.count_nonzero(np.abs(w) < 1e-9 * w.max()) == 8
    assert w.min() > -1e-9 * w.max()


@pytest.mark.parametrize("body_name", ["rotor", "ring"])
def test_rigid_body_motions_are_strain_free(body_name):
    model = assemble(_system())
    body = model.system.bodies[body_name]
    R = _rigid_motions(body.positions, body.positions[0])
    K = model.body_matrices(body_name).K
    assert np.abs(K @ R).max() < 1e-9 * abs(K).max() * np.abs(R).max()


@pytest.mark.parametrize("body_name", ["rotor", "ring"])
def test_mass_centre_and_inertia_are_the_sums_of_the_parts(body_name):
    # Nelson's interpolation reproduces rigid motions exactly, so rigid-body mass,
    # mass moment, transverse and polar inertia from M and G equal the element and
    # disk sums (round-off: 1e-12).
    model = assemble(_system())
    body = model.system.bodies[body_name]
    z, zc = body.positions, body.center_of_mass
    R = _rigid_motions(z, zc)
    blocks = model.body_matrices(body_name)
    M = blocks.M.toarray()
    assert R[:, 0] @ M @ R[:, 0] == pytest.approx(body.mass, rel=1e-12)
    assert R[:, 1] @ M @ R[:, 1] == pytest.approx(body.mass, rel=1e-12)
    mass_moment = R[:, 0] @ M @ _rigid_motions(z, 0.0)[:, 2]
    assert mass_moment / body.mass == pytest.approx(zc, rel=1e-12)
    # inertia about the centre of mass, from the parts
    It = Ip = 0.0
    for k, e in enumerate(body.elements):
        zm = 0.5 * (z[k] + z[k + 1])
        rho_i = e.rho * e.second_moment * e.length
        It += e.mass * (e.length**2 / 12 + (zm - zc) ** 2) + rho_i
        Ip += 2 * rho_i
    for d in body.disks:
        It += d.transverse_inertia + d.mass * (z[d.station] - zc) ** 2
        Ip += d.polar_inertia
    assert R[:, 2] @ M @ R[:, 2] == pytest.approx(It, rel=1e-12)
    assert R[:, 3] @ M @ R[:, 3] == pytest.approx(It, rel=1e-12)
    G = body_matrices(body).G.toarray()
    assert R[:, 3] @ G @ R[:, 2] == pytest.approx(Ip, rel=1e-12)


def test_global_model_is_block_diagonal_by_body_and_ring_does_not_spin():
    model = assemble(_system())
    dm = model.dof_map
    for name in dm.bodies:
        s = dm.body_dofs(name)
        block = model.body_matrices(name)
        assert (model.M[s, s] != block.M).nnz == 0
        assert (model.K[s, s] != block.K).nnz == 0
    ring = dm.body_dofs("ring")
    assert model.G[ring, ring].nnz == 0
    assert model.M[dm.body_dofs("rotor"), ring].nnz == 0
    spinning = assemble(_system(), ring_speed_ratio=0.5)
    ring_g = body_matrices(_ring()).G
    assert abs(spinning.G[ring, ring] - 0.5 * ring_g).max() < 1e-15 * abs(ring_g).max()


def test_dof_map_numbers_rotor_stations_first():
    model = assemble(_system())
    dm = model.dof_map
    rotor, ring = model.system.rotor, model.system.ring
    assert dm.bodies == ("rotor", "ring")
    assert dm.n_nodes == rotor.n_stations + ring.n_stations
    assert dm.n_dof == 4 * dm.n_nodes == model.M.shape[0]
    assert dm.node("ring", 0) == rotor.n_stations
    assert dm.dof("ring", 2, "theta_y") == 4 * (rotor.n_stations + 2) + 3
    assert dm.dof("rotor", 3, 1) == dm.dof("rotor", 3, "y") == 13
    assert list(dm.node_body[[0, rotor.n_stations]]) == ["rotor", "ring"]
    assert np.array_equal(dm.node_station[rotor.n_stations :], np.arange(ring.n_stations))
    assert np.array_equal(dm.node_z, np.concatenate([rotor.positions, ring.positions]))
    assert DIRECTIONS == ("x", "y", "theta_x", "theta_y")
    with pytest.raises(ValueError, match="unknown body 'casing'"):
        dm.node("casing", 0)
    with pytest.raises(ValueError, match="station 9 is out of range for body 'rotor'"):
        dm.dof("rotor", 9, "x")
    with pytest.raises(ValueError, match="direction must be one of"):
        dm.dof("rotor", 0, "z")


def test_connection_matrices_follow_the_force_law():
    # f_a = -K (q_a - q_b) - C (q_a' - q_b'), f_b = -f_a, ground has no DOFs
    model = assemble(_system())
    dm = model.dof_map
    K_c, C_c = model.connection_matrices(1000.0)
    rng = np.random.default_rng(1)
    q = rng.standard_normal(dm.n_dof)
    force_K, force_C = -(K_c @ q), -(C_c @ q)
    expected_K = np.zeros(dm.n_dof)
    expected_C = np.zeros(dm.n_dof)
    for conn in model.system.connections:
        a = [dm.dof(conn.a.body, conn.a.station, d) for d in ("x", "y")]
        qa = q[a]
        qb = 0.0 if conn.b is None else q[[dm.dof(conn.b.body, conn.b.station, d) for d in "xy"]]
        Kf, Cf = conn.coefficients.at(1000.0)
        expected_K[a] += -Kf @ (qa - qb)
        expected_C[a] += -Cf @ (qa - qb)
        if conn.b is not None:
            b = [dm.dof(conn.b.body, conn.b.station, d) for d in ("x", "y")]
            expected_K[b] += Kf @ (qa - qb)
            expected_C[b] += Cf @ (qa - qb)
    assert np.allclose(force_K, expected_K, rtol=1e-14, atol=1e-9)
    assert np.allclose(force_C, expected_C, rtol=1e-14, atol=1e-12)
    # only translations carry film forces
    rot = np.r_[2 : dm.n_dof : 4, 3 : dm.n_dof : 4]
    assert abs(K_c[rot]).max() == 0
    assert abs(K_c[:, rot]).max() == 0


def test_rigid_translation_of_rotor_and_ring_loads_only_the_outer_films():
    model = assemble(_system())
    dm = model.dof_map
    K_c, _ = model.connection_matrices(0.0)
    for direction in (0, 1):
        q = np.zeros(dm.n_dof)
        q[direction::4] = 1e-6  # both bodies translate together
        f = -(K_c @ q)
        assert np.abs(f[dm.body_dofs("rotor")]).max() < 1e-20  # no inner-film force
        for gs in (0, 5):
            fx = f[dm.dof("ring", gs, "x") : dm.dof("ring", gs, "x") + 2]
            assert np.allclose(fx, -np.asarray(K_OUT)[:, direction] * 1e-6, rtol=1e-14)
    # and the connection matrices are not symmetric when the film is cross-coupled
    assert abs(K_c - K_c.T).max() > 1e6


def test_speed_dependent_tables_are_interpolated():
    speeds = np.array([0.0, 1000.0, 3000.0])
    Ktab = np.array([np.eye(2) * k for k in (1e5, 2e5, 6e5)])
    table = CoefficientTable(speeds=speeds, K=Ktab, C=0.01 * Ktab)
    conn = Connection(
        name="s",
        kind=ConnectionKind.SPRING,
        a=StationRef(body="rotor", station=0),
        b=None,
        coefficients=table,
    )
    model = assemble(RotorSystem(rotor=_rotor(), connections=(conn,)))
    for omega, k in ((500.0, 1.5e5), (2000.0, 4e5), (5000.0, 6e5)):
        K_c, C_c = model.connection_matrices(omega)
        assert K_c[0, 0] == pytest.approx(k, rel=1e-14)
        assert C_c[1, 1] == pytest.approx(0.01 * k, rel=1e-14)
        assert isinstance(K_c, sp.csr_matrix)


def test_elements_without_stiffness_are_refused():
    soft = Material(name="foam", density=30.0)
    body = Body(
        name="rotor", elements=(ShaftElement(length=0.01, outer_diameter=0.01, material=soft),)
    )
    with pytest.raises(ValueError, match=r"body 'rotor', element 0: material 'foam'"):
        assemble(RotorSystem(rotor=body))


@settings(max_examples=25, deadline=None)
@given(
    segments=st.lists(
        st.tuples(
            st.floats(1e-3, 2e-2),  # length
            st.floats(4e-3, 2e-2),  # outer diameter
            st.floats(0.0, 0.8),  # bore / outer diameter
            st.floats(50.0, 9000.0),  # density
        ),
        min_size=1,
        max_size=8,
    ),
    disk_mass=st.floats(0.0, 0.1),
)
def test_mass_and_centre_of_mass_are_conserved_for_any_stepped_body(segments, disk_mass):
    # property: for any stepped, hollow, mixed-density body the assembled M carries
    # exactly the parts' mass and first moment (rigid motions are interpolated exactly)
    els = tuple(
        ShaftElement(length=L, outer_diameter=d, inner_diameter=r * d, material=STEEL, density=rho)
        for L, d, r, rho in segments
    )
    body = Body(name="b", elements=els, disks=(Disk(station=len(els), mass=disk_mass),), z0=0.01)
    M = body_matrices(body).M.toarray()
    R = _rigid_motions(body.positions, 0.0)
    assert R[:, 0] @ M @ R[:, 0] == pytest.approx(body.mass, rel=1e-12)
    assert R[:, 0] @ M @ R[:, 2] / body.mass == pytest.approx(body.center_of_mass, rel=1e-12)


@pytest.mark.parametrize("ratio", [0.0, 0.37, 1.0])
def test_body_blocks_keep_each_body_its_own_gyroscopic_matrix(ratio):
    # BodyMatrices.G multiplies the body's own spin speed; the ring's spin over the
    # shaft's enters only the system G (same products: exact to round-off, 1e-15)
    model = assemble(_system(), ring_speed_ratio=ratio)
    dm = model.dof_map
    ring_g = body_matrices(_ring()).G
    rotor_g = body_matrices(_rotor()).G
    assert (ring_g != model.body_matrices("ring").G).nnz == 0
    assert (rotor_g != model.body_matrices("rotor").G).nnz == 0
    ring, rotor = dm.body_dofs("ring"), dm.body_dofs("rotor")
    assert abs(model.G[ring, ring] - ratio * ring_g).max() <= 1e-15 * abs(ring_g).max()
    assert (model.G[rotor, rotor] != rotor_g).nnz == 0


class _RingFirst(RotorSystem):
    """The same system with its bodies listed ring first."""

    @property
    def bodies(self) -> dict[str, Body]:
        return {self.ring.name: self.ring, self.rotor.name: self.rotor}


@pytest.mark.parametrize("ratio", [0.0, 0.37])
def test_bodies_listed_in_another_order_assemble_the_same_physics(ratio):
    base = _system()
    other = _RingFirst(rotor=base.rotor, ring=base.ring, connections=base.connections)
    a = assemble(base, ring_speed_ratio=ratio)
    b = assemble(other, ring_speed_ratio=ratio)
    assert b.dof_map.bodies == ("ring", "rotor")
    # the DOF of each (body, station, direction) of a in b's numbering
    perm = np.array(
        [
            b.dof_map.dof(name, station, d)
            for name, n in zip(a.dof_map.bodies, a.dof_map.n_stations, strict=True)
            for station in range(n)
            for d in DIRECTIONS
        ]
    )
    K_ca, C_ca = a.connection_matrices(2000.0)
    K_cb, C_cb = b.connection_matrices(2000.0)
    for mat_a, mat_b in ((a.M, b.M), (a.K, b.K), (a.G, b.G), (K_ca, K_cb), (C_ca, C_cb)):
        assert (mat_a != mat_b[perm][:, perm]).nnz == 0
