r"""The axial half of a film that is symmetric about its mid-plane.

A film whose data (cell sizes, clearance, viscosity, grooves and their edges,
end pressures) are mirror images about ``z = L / 2`` has, for journal states
``(e_x, e_y, de_x/dt, de_y/dt)`` (no tilt), a mirror-symmetric solution: the
axial flow through the mid-plane is zero. On an even number of axial cells the
mid-plane is the z-face ``m / 2``, so the cells ``k < m / 2`` with that face
closed form the same discrete problem: its equations are those of the full film
restricted to symmetric states, cell for cell. The face is closed by an infinite
centre distance (``dz_f = inf``): its Poiseuille flow, its conductance in the
Newton matrix and its axial pressure gradient are then exactly zero, as they are
at the mid-plane of the symmetric full solution.

The half's force, torques, flows and force coefficients are half the film's.
A Newton solve on the half factors ``m / 2``-wide blocks (a cost in
``n (m / 2)^3``, an eighth of the film's, :mod:`.blocksolve`).
"""

from __future__ import annotations

import numpy as np

from turborotor.bearing.film.reynolds import FilmProblem

__all__ = ["axial_half", "is_axially_symmetric"]

#: relative tolerance of the mirror test (grid positions carry round-off)
_RTOL = 1e-12

_CELL_FIELDS = ("c_cell", "c_thf", "mu_cell", "mu_thf", "u_fixed", "r_thf")
_FACE_FIELDS = ("c_zf", "mu_zf", "r_zf")


def _mirrored(a: np.ndarray) -> bool:
    return bool(np.allclose(a, a[..., ::-1], rtol=_RTOL, atol=0.0))


def _part(a: np.ndarray, columns: int) -> np.ndarray:
    """The first ``columns`` columns of ``a`` as a contiguous copy, read-only where ``a``
    is (a compiled problem's type includes the flag)."""
    out = np.array(a[:, :columns], order="C")
    out.setflags(write=a.flags.writeable)
    return out


def is_axially_symmetric(problem: FilmProblem) -> bool:
    """Whether every axial datum of ``problem`` is its own mirror image about the
    mid-plane, on an even number of axial cells (module notes)."""
    m = problem.dz.shape[0]
    if m < 2 or m % 2:
        return False
    if problem.u_end[0] != problem.u_end[1]:
        return False
    if not (_mirrored(problem.dz) and _mirrored(problem.dz_f)):
        return False
    if not np.array_equal(problem.groove >= 0, (problem.groove >= 0)[:, ::-1]):
        return False
    return all(_mirrored(getattr(problem, f)) for f in _CELL_FIELDS + _FACE_FIELDS)


def axial_half(problem: FilmProblem) -> FilmProblem | None:
    """The cells ``z < L / 2`` of a symmetric film, its mid-plane face closed; None
    where the film is not axially symmetric (:func:`is_axially_symmetric`).

    Solve it on an ``(n_theta, n_z / 2)`` state (the full film's first ``n_z / 2``
    columns) and double its loads.
    """
    if not is_axially_symmetric(problem):
        return None
    h = problem.dz.shape[0] // 2
    dz_f = np.array(problem.dz_f[: h + 1], dtype=float)
    dz_f[h] = np.inf
    cells = {f: _part(getattr(problem, f), h) for f in _CELL_FIELDS}
    faces = {f: _part(getattr(problem, f), h + 1) for f in _FACE_FIELDS}
    return problem._replace(
        dz=np.array(problem.dz[:h], dtype=float),
        dz_f=dz_f,
        groove=np.ascontiguousarray(problem.groove[:, :h]),
        **cells,
        **faces,
    )
