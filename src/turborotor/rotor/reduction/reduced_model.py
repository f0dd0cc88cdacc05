"""The reduced linear model: projected matrices, the transformation and the force map.

A reduction replaces the physical DOFs ``q`` (n) of the assembled model by
reduced coordinates ``p`` (r << n) through a fixed transformation

.. math::

    q = T p, \\qquad
    M_r = T^T M T, \\quad K_r = T^T K T, \\quad G_r = T^T G T, \\quad f_r = T^T f,

and the equations of motion keep the form of the assembled model,
``M_r p'' + (C_c + Omega G_r) p' + (K_r + K_c) p = f_r``. The connections
(films, springs) act only on DOFs that the reduction keeps physical: the columns
of T that belong to them are unit vectors, so the connection matrices on ``p``
are those of the full model with their rows and columns renumbered, and the
speed-dependent film coefficients need no projection at any speed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from turborotor.model import RotorSystem
from turborotor.rotor.assembly import AssembledModel, BodyMatrices
from turborotor.rotor.connections import ConnectionPattern
from turborotor.rotor.dofmap import DIRECTIONS, DofMap, direction_index
from turborotor.rotor.timoshenko import BeamTheory, ShearCoefficient

__all__ = ["ReducedModel", "expand_shapes", "reduce_forces"]


@dataclass(frozen=True, slots=True, kw_only=True)
class ReducedModel:
    """A linear model in reduced coordinates ``p`` with ``q = T p``.

    It offers what the linear analyses read from an
    :class:`~turborotor.rotor.AssembledModel` (``n_dof``, ``M``, ``K``, ``G``,
    ``pattern``, ``connection_matrices``, ``system``, ``dof_map`` of the full
    nodes, ``body_matrices``, ``theory``, ``shear``), with ``n_dof`` the number of
    reduced coordinates. Build it with
    :func:`~turborotor.rotor.reduction.craig_bampton`.

    Attributes
    ----------
    full : AssembledModel
        The model that was reduced.
    method : str
        How it was reduced (e.g. ``"craig_bampton"``).
    M, K, G : ndarray, shape (n_reduced, n_reduced)
        Projected inertia, stiffness and gyroscopic matrices (G per unit shaft
        speed, rad/s, with the ring speed ratio of ``full``).
    T : scipy.sparse.csr_matrix, shape (n_full, n_reduced)
        Full DOFs from reduced coordinates.
    physical_dofs : ndarray of int, shape (n_physical,)
        Full DOF numbers kept as coordinates, ascending.
    physical_index : ndarray of int, shape (n_physical,)
        Reduced index of each of ``physical_dofs``.
    dof_index : dict
        ``(body, station, direction) -> reduced index`` of every physical DOF
        (direction as a name, ``"x"`` ... ``"theta_y"``).
    body_coordinates : dict
        ``body -> slice`` of the reduced coordinates of each body (its physical
        DOFs first, then its modal coordinates).
    n_modes : dict
        ``body -> number of modal coordinates`` kept.
    frequency_limit : float
        Lowest natural frequency (rad/s) of the modes that the reduction left
        out, over all bodies (inf if none was left out). The reduced model is
        accurate well below it; its roots above it are artefacts of the
        truncation, which the eigen analyses drop.
    pattern : ConnectionPattern
        The connections on the reduced coordinates.
    """

    full: AssembledModel = field(repr=False)
    method: str
    M: np.ndarray = field(repr=False, compare=False)
    K: np.ndarray = field(repr=False, compare=False)
    G: np.ndarray = field(repr=False, compare=False)
    T: sp.csr_matrix = field(repr=False, compare=False)
    physical_dofs: np.ndarray = field(repr=False, compare=False)
    physical_index: np.ndarray = field(repr=False, compare=False)
    dof_index: dict[tuple[str, int, str], int] = field(repr=False, compare=False)
    body_coordinates: dict[str, slice] = field(repr=False, compare=False)
    n_modes: dict[str, int]
    frequency_limit: float
    pattern: ConnectionPattern = field(repr=False, compare=False)

    def __post_init__(self) -> None:
        n_full, n_red = self.T.shape
        if n_full != self.full.n_dof:
            raise ValueError(f"T has {n_full} rows, the full model {self.full.n_dof} DOFs")
        for name in ("M", "K", "G"):
            mat = np.asarray(getattr(self, name), dtype=float)
            if mat.shape != (n_red, n_red):
                raise ValueError(f"{name} has shape {mat.shape}, expected ({n_red}, {n_red})")
            mat.setflags(write=False)
            object.__setattr__(self, name, mat)
        for name in ("physical_dofs", "physical_index"):
            arr = np.asarray(getattr(self, name), dtype=int)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def n_dof(self) -> int:
        """Number of reduced coordinates."""
        return int(self.T.shape[1])

    @property
    def n_full(self) -> int:
        """Number of DOFs of the full model."""
        return self.full.n_dof

    @property
    def system(self) -> RotorSystem:
        """The rotor system of the full model."""
        return self.full.system

    @property
    def dof_map(self) -> DofMap:
        """Node and DOF numbering of the full model (shapes are expanded onto it)."""
        return self.full.dof_map

    @property
    def theory(self) -> BeamTheory:
        """Beam theory of the full model."""
        return self.full.theory

    @property
    def shear(self) -> ShearCoefficient:
        """Shear coefficient of the full model."""
        return self.full.shear

    @property
    def ring_speed_ratio(self) -> float:
        """Ring spin over shaft speed in ``G`` (that of the full model)."""
        return self.full.ring_speed_ratio

    def body_matrices(self, body_name: str) -> BodyMatrices:
        """M, K and G of one body of the full model (its own DOF numbering)."""
        return self.full.body_matrices(body_name)

    def dof(self, body: str, station: int, direction: str | int) -> int:
        """Reduced index of a physical DOF.

        Raises
        ------
        ValueError
            If that DOF is not kept physical by the reduction.
        """
        key = (body, int(station), DIRECTIONS[direction_index(direction)])
        try:
            return self.dof_index[key]
        except KeyError:
            raise ValueError(
                f"{body!r} station {station} {key[2]} is not a physical DOF of the reduced "
                f"model (physical stations are those of connections and output stations)"
            ) from None

    def connection_matrices(self, speed: float) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """Connection stiffness K_c and damping C_c at shaft ``speed`` (rad/s).

        Returns
        -------
        K_c, C_c : scipy.sparse.csr_matrix, shape (n_reduced, n_reduced)
        """
        K, C = self.pattern.coefficients(np.array([float(speed)]))
        return self.pattern.matrix(K[0]), self.pattern.matrix(C[0])

    def expand(self, p: np.ndarray) -> np.ndarray:
        """Full DOFs ``q = T p`` of reduced coordinates.

        Parameters
        ----------
        p : ndarray, shape (n_reduced,) or (n_reduced, k)

        Returns
        -------
        ndarray, shape (n_full,) or (n_full, k)
        """
        p = np.asarray(p)
        if p.shape[0] != self.n_dof:
            raise ValueError(f"p has {p.shape[0]} rows, the reduced model {self.n_dof}")
        return self.T @ p

    def reduce_forces(self, f: np.ndarray) -> np.ndarray:
        """Generalised forces ``T^T f`` of full-DOF forces ``f`` (n_full,) or (n_full, k)."""
        f = np.asarray(f)
        if f.shape[0] != self.n_full:
            raise ValueError(f"f has {f.shape[0]} rows, the full model {self.n_full}")
        return self.T.T @ f


def expand_shapes(model: AssembledModel | ReducedModel, vectors: np.ndarray) -> np.ndarray:
    """Vectors (n_dof, k) of ``model`` on the full DOFs (unchanged for a full model)."""
    return model.expand(vectors) if isinstance(model, ReducedModel) else vectors


def reduce_forces(model: AssembledModel | ReducedModel, forces: np.ndarray) -> np.ndarray:
    """Full-DOF forces (n_full, ...) as forces on the coordinates of ``model``."""
    return model.reduce_forces(forces) if isinstance(model, ReducedModel) else forces
