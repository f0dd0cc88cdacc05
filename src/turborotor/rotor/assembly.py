"""Assembly of the structural matrices of a rotor system.

The equations of motion of the assembled linear model are

.. math::

    M \\ddot q + \\left(C_c(\\Omega) + \\Omega G\\right) \\dot q
    + \\left(K + K_c(\\Omega)\\right) q = F(t),

with the structural inertia M, stiffness K and gyroscopic matrix G of the
bodies (speed independent; G multiplies the shaft speed Omega) and the
speed-dependent stiffness K_c and damping C_c of the connections (films,
springs), see :mod:`turborotor.rotor.connections`. The bodies are not coupled
structurally, so M, K and G are block diagonal by body in the numbering of
:class:`~turborotor.rotor.dofmap.DofMap`.

Each body's own G (:class:`BodyMatrices`) multiplies its own spin speed. The
system G multiplies the shaft speed, so each body's block enters it scaled by
the body's spin speed over the shaft speed: 1 for the rotor, ``ring_speed_ratio``
for every other body. The ring of a semi-floating ring bearing does not spin, so
its block of the system G is zero unless ``ring_speed_ratio`` says otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from turborotor.model import Body, RotorSystem
from turborotor.rotor.connections import ConnectionPattern
from turborotor.rotor.disk import disk_matrices
from turborotor.rotor.dofmap import DofMap
from turborotor.rotor.timoshenko import BeamTheory, ShearCoefficient, element_matrices

__all__ = ["AssembledModel", "BodyMatrices", "assemble", "body_matrices"]


@dataclass(frozen=True, slots=True, kw_only=True)
class BodyMatrices:
    """M, K and G of one body alone, in its own DOFs ``4 * station + direction``.

    Attributes
    ----------
    body : Body
    M, K, G : scipy.sparse.csr_matrix, shape (4 n_stations, 4 n_stations)
        G multiplies the body's own spin speed (zero for a body that does not spin).
    """

    body: Body = field(repr=False)
    M: sp.csr_matrix = field(repr=False, compare=False)
    K: sp.csr_matrix = field(repr=False, compare=False)
    G: sp.csr_matrix = field(repr=False, compare=False)

    @property
    def n_dof(self) -> int:
        """Number of DOFs of the body."""
        return 4 * self.body.n_stations


def _check_elements(body: Body) -> None:
    for k, element in enumerate(body.elements):
        if not (element.E > 0.0 and element.G > 0.0):
            raise ValueError(
                f"body {body.name!r}, element {k}: material {element.material.name!r} needs a "
                f"positive young_modulus and shear modulus for a beam element "
                f"(got E = {element.E:g} Pa, G = {element.G:g} Pa)"
            )
        nu = element.E / (2.0 * element.G) - 1.0
        if not -1.0 < nu < 0.5:
            raise ValueError(
                f"body {body.name!r}, element {k}: E / (2 G) - 1 = {nu:.3g} is not a Poisson "
                f"ratio in (-1, 0.5); check young_modulus and shear_modulus of material "
                f"{element.material.name!r}"
            )


def body_matrices(
    body: Body,
    *,
    theory: BeamTheory = BeamTheory.TIMOSHENKO,
    shear: ShearCoefficient = ShearCoefficient.COWPER,
    spinning: bool = True,
) -> BodyMatrices:
    """Assemble the elements and disks of one body.

    Parameters
    ----------
    body : Body
    theory : BeamTheory
    shear : ShearCoefficient
    spinning : bool
        False for a body that does not spin (G is then zero).

    Returns
    -------
    BodyMatrices
    """
    _check_elements(body)
    els = body.elements
    M_e, K_e, G_e = element_matrices(
        [e.length for e in els],
        [e.outer_diameter for e in els],
        [e.inner_diameter for e in els],
        [e.E for e in els],
        [e.G for e in els],
        [e.rho for e in els],
        theory=theory,
        shear=shear,
    )
    idx = 4 * np.arange(len(els))[:, None] + np.arange(8)[None, :]
    rows = np.broadcast_to(idx[:, :, None], M_e.shape).ravel()
    cols = np.broadcast_to(idx[:, None, :], M_e.shape).ravel()
    M_vals, K_vals, G_vals = [M_e.ravel()], [K_e.ravel()], [G_e.ravel()]
    d_rows, d_cols = [rows], [cols]
    for disk in body.disks:
        M_d, G_d = disk_matrices(disk)
        local = 4 * disk.station + np.arange(4)
        d_rows.append(np.repeat(local, 4))
        d_cols.append(np.tile(local, 4))
        M_vals.append(M_d.ravel())
        G_vals.append(G_d.ravel())
        K_vals.append(np.zeros(16))
    n = 4 * body.n_stations
    r, c = np.concatenate(d_rows), np.concatenate(d_cols)

    def build(vals: list[np.ndarray]) -> sp.csr_matrix:
        mat = sp.csr_matrix((np.concatenate(vals), (r, c)), shape=(n, n))
        mat.eliminate_zeros()
        return mat

    G = build(G_vals) if spinning else sp.csr_matrix((n, n))
    return BodyMatrices(body=body, M=build(M_vals), K=build(K_vals), G=G)


@dataclass(frozen=True, slots=True, kw_only=True)
class AssembledModel:
    """The assembled linear model of a rotor system.

    Build it with :func:`assemble`. Equations of motion:
    ``M q'' + (C_c + Omega G) q' + (K + K_c) q = F``, with ``(K_c, C_c) =
    connection_matrices(Omega)``.

    Attributes
    ----------
    system : RotorSystem
    dof_map : DofMap
    M, K, G : scipy.sparse.csr_matrix, shape (n_dof, n_dof)
        Structural inertia, stiffness and gyroscopic matrices (G per unit shaft
        speed, rad/s: each body's G scaled by its spin speed over the shaft speed).
    theory, shear : BeamTheory, ShearCoefficient
        How the shaft elements were built.
    ring_speed_ratio : float
        Ring spin speed over shaft speed used in G (0 for a semi-floating ring).
    blocks : dict of str to BodyMatrices
        Each body's own M, K and G (G per unit of the body's own spin speed).
    pattern : ConnectionPattern
    """

    system: RotorSystem = field(repr=False)
    dof_map: DofMap
    M: sp.csr_matrix = field(repr=False, compare=False)
    K: sp.csr_matrix = field(repr=False, compare=False)
    G: sp.csr_matrix = field(repr=False, compare=False)
    theory: BeamTheory = BeamTheory.TIMOSHENKO
    shear: ShearCoefficient = ShearCoefficient.COWPER
    ring_speed_ratio: float = 0.0
    blocks: dict[str, BodyMatrices] = field(repr=False, compare=False)
    pattern: ConnectionPattern = field(repr=False, compare=False)

    @property
    def n_dof(self) -> int:
        """Number of DOFs."""
        return self.dof_map.n_dof

    def body_matrices(self, body_name: str) -> BodyMatrices:
        """M, K and G of one body alone (its own DOF numbering; G per its own spin speed)."""
        try:
            return self.blocks[body_name]
        except KeyError:
            known = ", ".join(self.blocks)
            raise ValueError(f"unknown body {body_name!r} (known: {known})") from None

    def connection_matrices(self, speed: float) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """Connection stiffness K_c and damping C_c at shaft ``speed`` (rad/s).

        Returns
        -------
        K_c, C_c : scipy.sparse.csr_matrix, shape (n_dof, n_dof)
        """
        K, C = self.pattern.coefficients(np.array([float(speed)]))
        return self.pattern.matrix(K[0]), self.pattern.matrix(C[0])


def assemble(
    system: RotorSystem,
    *,
    theory: BeamTheory = BeamTheory.TIMOSHENKO,
    shear: ShearCoefficient = ShearCoefficient.COWPER,
    ring_speed_ratio: float = 0.0,
) -> AssembledModel:
    """Assemble the structural matrices of ``system`` and its connection pattern.

    Parameters
    ----------
    system : RotorSystem
    theory : BeamTheory
        Beam theory of the shaft elements (Timoshenko by default).
    shear : ShearCoefficient
        Shear coefficient formula (Cowper by default, as in Friswell et al.).
    ring_speed_ratio : float
        Spin speed of the ring (every body other than ``system.rotor``) as a
        fraction of the shaft speed; 0 for a semi-floating ring (the default),
        which does not spin. It scales the ring's block of the system G only;
        ``blocks[ring].G`` stays the ring's own.

    Returns
    -------
    AssembledModel
    """
    if not np.isfinite(ring_speed_ratio):
        raise ValueError(f"ring_speed_ratio must be finite, got {ring_speed_ratio!r}")
    bodies = list(system.bodies.values())
    dof_map = DofMap.from_bodies(bodies)
    mats = {b.name: body_matrices(b, theory=theory, shear=shear, spinning=True) for b in bodies}
    spin = {b.name: 1.0 if b.name == system.rotor.name else float(ring_speed_ratio) for b in bodies}
    M = sp.block_diag([m.M for m in mats.values()], format="csr")
    K = sp.block_diag([m.K for m in mats.values()], format="csr")
    G = sp.block_diag([spin[name] * m.G for name, m in mats.items()], format="csr")
    G.eliminate_zeros()
    return AssembledModel(
        system=system,
        dof_map=dof_map,
        M=M,
        K=K,
        G=G,
        theory=theory,
        shear=shear,
        ring_speed_ratio=float(ring_speed_ratio),
        blocks=mats,
        pattern=ConnectionPattern.from_system(system, dof_map),
    )
