r"""The ring grid's axial edges: sections, film ends and the main body.

Sections and the axial frame are those of :mod:`.layout`.

Grids. Every film has its own finite-volume grid (:class:`FilmGrid`), by default
graded axially with its segment breaks at the film's groove edges
(:meth:`THDSettings.film_grid`); the ring grid has ``ring_theta_cells`` uniform
theta cells (the films' where None) and ``ring_main_body_cells`` uniform axial cells
in the main body. Its axial edges in the sections are either

- the union of the section's film cell edges (``ring_section_cells = None``): every
  ring surface cell then lies in one cell of the film above it, or
- its own (``ring_section_cells = n``): edges at the end face, the section plane and
  every film's start and end, and each stretch of length l between two of them cut
  into :math:`\max(1, \mathrm{round}(n\,l / L_{sec}))` uniform cells, so about n
  in a section of length :math:`L_{sec}`.

Either way a ring surface cell lies wholly under a film or wholly in the bath.
"""

from __future__ import annotations

import itertools

import numpy as np

from turborotor.model.bearing import BearingGeometry, BearingSystem
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings

__all__ = ["AT_END", "AT_ZERO", "film_grids", "film_starts", "ring_z_edges", "section_planes"]

#: The bearing whose films start at the z = 0 face of the ring, and the other one.
AT_ZERO, AT_END = "CB", "TB"


def film_starts(system: BearingSystem, b: BearingGeometry) -> tuple[float, float, str]:
    """Ring-frame z of the inner and outer films' local z = 0, and their outboard end."""
    if b.name == AT_ZERO:
        return 0.0, 0.0, "start"
    return system.ring_length - b.inner_length, system.ring_length - b.outer_length, "end"


def section_planes(system: BearingSystem) -> tuple[float, float]:
    """z of the CB and TB section planes (see :mod:`.layout`), m."""
    cb, tb = system.bearing(AT_ZERO), system.bearing(AT_END)
    z_cb = max(cb.inner_length, cb.outer_length)
    z_tb = system.ring_length - max(tb.inner_length, tb.outer_length)
    if z_tb < z_cb:
        raise ValueError(
            f"the CB section (to z = {z_cb * 1e3:g} mm) and the TB section (from z = "
            f"{z_tb * 1e3:g} mm) overlap: ring_length ({system.ring_length * 1e3:g} mm) is "
            f"shorter than the longer films of both bearings together"
        )
    return z_cb, z_tb


def _merged(z: np.ndarray, length: float) -> np.ndarray:
    """Sorted edges, those that coincide up to round-off (1e-9 of the ring) as one."""
    z = np.sort(z)
    keep = np.concatenate([[True], np.diff(z) > 1e-9 * length])
    z = z[keep]
    z[0], z[-1] = 0.0, length
    return z


def _section_edges(fixed: np.ndarray, n: int, tol: float) -> np.ndarray:
    """Edges of a section with the edges ``fixed`` (its ends, film ends) and about n cells.

    Each stretch between two fixed edges (those closer than ``tol`` taken as one) takes
    max(1, round(n l / L_sec)) uniform cells.
    """
    fixed = np.sort(fixed)
    fixed = fixed[np.concatenate([[True], np.diff(fixed) > tol])]
    span = fixed[-1] - fixed[0]
    parts = [fixed]
    for a, b in itertools.pairwise(fixed):
        k = max(1, round(n * (b - a) / span))
        parts.append(np.linspace(a, b, k + 1)[1:-1])
    return np.concatenate(parts)


def film_grids(settings: THDSettings, b: BearingGeometry) -> tuple[FilmGrid, FilmGrid]:
    """The inner and outer film grids of a bearing, graded at its own groove edges."""
    return (
        settings.film_grid("inner", b.inner_groove_length),
        settings.film_grid("outer", b.outer_groove_length),
    )


def ring_z_edges(system: BearingSystem, settings: THDSettings) -> np.ndarray:
    """Axial ring edges: sections (:mod:`.layout`), section planes, main body cells."""
    length = system.ring_length
    z_cb, z_tb = section_planes(system)
    edges = [np.array([0.0, z_cb, z_tb, length])]
    n = settings.ring_section_cells
    for b in system.bearings:
        zi, zo, _ = film_starts(system, b)
        if n is None:
            inner, outer = film_grids(settings, b)
            edges.append(zi + inner.z_faces(b.inner_length))
            edges.append(zo + outer.z_faces(b.outer_length))
            continue
        ends = [zi, zi + b.inner_length, zo, zo + b.outer_length]
        section = (0.0, z_cb) if b.name == AT_ZERO else (z_tb, length)
        fixed = np.clip(np.array([*section, *ends]), *section)
        edges.append(_section_edges(fixed, n, 1e-9 * length))
    if z_tb > z_cb:
        edges.append(np.linspace(z_cb, z_tb, settings.ring_main_body_cells + 1))
    return _merged(np.concatenate(edges), length)
