r"""The ring conduction step of the THD iteration: a kept factorisation, transmission conditions.

Each film (and thrust film) hands the ring the heat it delivers at the ring's last
wall temperatures, :math:`\dot q^{old}`. The ring solves with, on every face under
a film, the transmission condition

.. math::

    \dot q = \dot q^{old} + G\,(T_w^{old} - T_w)
           = G\,(T^* - T_w), \qquad T^* = T_w^{old} + \dot q^{old} / G,

a Robin condition with a conductance G that the operator keeps and a fluid
temperature T* that changes each iterate. At the fixed point
:math:`T_w = T_w^{old}` and the ring takes exactly the heat the film gives: the
converged result does not depend on G, which only sets how fast the iteration
converges. With the film's true response :math:`G_t = -d\dot q/dT_w` and the
ring's resistance R, one iterate multiplies the interface error by
:math:`R (G - G_t) / (1 + R G)`, so it converges for any :math:`G \ge G_t / 2`.
A film cell between two walls of coefficient H responds with
:math:`H/2 \le G_t \le H` (H/2 when the walls dominate, H when the flow carries
the heat away), and 0 where it is insulated (cavitated): G is taken as the
laminar H of each film cell's thickness times its exchange share
(:func:`~.films.exchange_share`), scaled by ``THDSettings.transmission_factor``;
a ring face under several film cells (a ring grid coarser than the film's, in z
or theta, see :mod:`.transfer_maps`) takes their area-weighted mean
(:meth:`~.layout.FilmLayout.to_ring`), the response of the face to a change of its
wall temperature. The heat the films
deliver reaches the ring faces by overlap (:meth:`~.layout.FilmLayout.spread`),
and sums back to each film cell's exactly.

The H of a film changes with its thickness, which varies strongly around an
eccentric ring (the Case A ring is pressed towards the casing by its supply
groove). The operator is therefore built for the films of the first iterate and
kept, for the whole operating point and the next speeds of a sweep, while every
film cell's G stays within :data:`SUITABLE` of the one its current film would
give (:func:`suits`); only then is it factorised again. Faces without a film are
bathed in supply oil (H_MB to T_SUP); the end faces carry the thrust transmission
over the whole face, with zero heat delivered between the pads, so that the gaps
between pads are insulated at convergence; an end face without a thrust film is
bathed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from turborotor.bearing.thd.layout import THDLayout
from turborotor.bearing.thd.ring_coupling import RingCoupling
from turborotor.bearing.thd.state import RingSurfaces
from turborotor.bearing.thermal.ring_conduction import factorize_ring_conduction
from turborotor.bearing.thermal.ring_temperature import RingTemperature
from turborotor.model.bearing import BearingSystem
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = [
    "SUITABLE",
    "FilmGaps",
    "RingCoupling",
    "RingHeat",
    "build_coupling",
    "solve_ring",
    "suits",
]


@dataclass(frozen=True, slots=True, kw_only=True)
class RingHeat:
    """Heat (W) the films deliver into the ring at its last wall temperatures.

    ``inner`` and ``outer`` hold, per bearing, film cell totals (n_theta, n_z) into the
    ring (the outer film's are negative: heat leaves the ring); ``thrust`` the total
    of each face's thrust film into the ring.
    """

    inner: tuple[np.ndarray, ...]
    outer: tuple[np.ndarray, ...]
    thrust: tuple[float, ...]


def _laminar_coefficient(settings: THDSettings, conductivity: float, gap) -> np.ndarray:
    """H of a laminar film of thickness ``gap`` (or the fixed coefficient), W/(m^2 K)."""
    fixed = settings.convection.fixed_coefficient
    if fixed is not None and fixed > 0:
        return np.full(np.shape(gap), float(fixed))
    return settings.convection.laminar.value * conductivity / (2.0 * np.asarray(gap))


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmGaps:
    """The films' thicknesses and wall-exchange shares that set the transmission conductances.

    ``inner`` and ``outer`` hold per bearing the film thickness fields (n_theta, n_z)
    of the film grids, m; ``inner_share`` and ``outer_share`` the share of each
    cell's area that exchanges heat with the walls (1 in the full film, less where
    a cavitated cell is insulated; None for 1 everywhere); ``thrust`` the mean film
    of each face's pads, m.
    """

    inner: tuple[np.ndarray, ...]
    outer: tuple[np.ndarray, ...]
    thrust: tuple[float, ...]
    inner_share: tuple[np.ndarray, ...] | None = None
    outer_share: tuple[np.ndarray, ...] | None = None

    @classmethod
    def nominal(cls, system: BearingSystem, layout: THDLayout) -> FilmGaps:
        """The cold clearances, and a land film of the inner clearance on the pads."""
        pad_film = system.inner_clearance + 0.5 * system.thrust.taper_height
        return cls(
            inner=tuple(
                np.full(b.inner.grid.shape, b.inner.template.clearance) for b in layout.bearings
            ),
            outer=tuple(
                np.full(b.outer.grid.shape, b.outer.template.clearance) for b in layout.bearings
            ),
            thrust=tuple(pad_film for _ in layout.bearings),
        )

    def shares(self, which: str) -> tuple[np.ndarray | float, ...]:
        given = self.inner_share if which == "inner" else self.outer_share
        films = self.inner if which == "inner" else self.outer
        return tuple(1.0 for _ in films) if given is None else given


def _surface_g(layout, settings, oil, gaps: FilmGaps, h_mb: float, *, exchange: bool = True):
    """Conductances of the ring's bore and outside faces, (n_theta_ring, n_z) each.

    ``exchange=False`` leaves out the exchange shares (the laminar H of the gap).
    """
    grid = layout.ring_grid
    factor = settings.transmission_factor
    g_bore = np.where(layout.bore_bathed, h_mb, 0.0)[None, :] * np.ones((grid.n_theta, 1))
    g_outer = np.where(layout.outer_bathed, h_mb, 0.0)[None, :] * np.ones((grid.n_theta, 1))
    for b, h_i, h_o, s_i, s_o in zip(
        layout.bearings,
        gaps.inner,
        gaps.outer,
        gaps.shares("inner"),
        gaps.shares("outer"),
        strict=True,
    ):
        h = _laminar_coefficient(settings, oil.conductivity, h_i) * (s_i if exchange else 1.0)
        g_bore[:, b.inner.cells] = factor * b.inner.to_ring(h)
        h = _laminar_coefficient(settings, oil.conductivity, h_o) * (s_o if exchange else 1.0)
        g_outer[:, b.outer.cells] = factor * b.outer.to_ring(h)
    return g_bore, g_outer


def build_coupling(
    system: BearingSystem,
    oil: Lubricant,
    settings: THDSettings,
    layout: THDLayout,
    gaps: FilmGaps,
    *,
    thrust: bool,
) -> RingCoupling:
    """Factorise the ring operator with transmission conductances for the films ``gaps``.

    G of a face under a film is ``transmission_factor`` times the laminar H of the
    film cell above it (``Nu kappa / (2 h)``, or the fixed coefficient) times the
    cell's exchange share (an insulated cavitated cell takes no heat, so a small G
    converges it fastest); bathed faces take H_MB; end faces the pads' H (uniform
    over the face) or H_MB.
    """
    grid = layout.ring_grid
    h_mb = system.main_body_htc
    g_bore, g_outer = _surface_g(layout, settings, oil, gaps, h_mb)
    faces = {}
    for b, film in zip(layout.bearings, gaps.thrust, strict=True):
        g = settings.transmission_factor * float(
            _laminar_coefficient(settings, oil.conductivity, film)
        )
        faces[b.face] = np.full((grid.n_r, grid.n_theta), g if thrust else h_mb)
    operator = factorize_ring_conduction(
        grid,
        system.ring.conductivity,
        bore=g_bore,
        outer=g_outer,
        face_min=faces["face_min"],
        face_max=faces["face_max"],
    )
    dz = grid.dz[None, :]
    return RingCoupling(
        operator=operator,
        g_bore=g_bore,
        g_outer=g_outer,
        g_face_min=faces["face_min"],
        g_face_max=faces["face_max"],
        area_bore=grid.r_edges[0] * grid.dtheta * dz * np.ones((grid.n_theta, 1)),
        area_outer=grid.r_edges[-1] * grid.dtheta * dz * np.ones((grid.n_theta, 1)),
        area_face=grid.face_area[:, None] * np.ones((1, grid.n_theta)),
        thrust=thrust,
    )


#: Range of G / H_film over which a factorised operator is kept (module notes: the
#: iteration converges for G >= G_t / 2 >= H / 4; beyond 2 H it only slows down).
SUITABLE = (0.3, 2.5)


def suits(
    coupling: RingCoupling,
    oil: Lubricant,
    settings: THDSettings,
    layout: THDLayout,
    gaps: FilmGaps,
    *,
    thrust: bool,
) -> bool:
    """Whether ``coupling`` still converges well for the films ``gaps``."""
    if coupling.thrust != thrust or coupling.g_bore.shape != (
        layout.ring_grid.n_theta,
        layout.ring_grid.n_z,
    ):
        return False
    # bathed faces keep H_MB: mark them NaN so that only the films' faces are compared;
    # conductances below a twentieth of the gap's laminar H (insulated, cavitated
    # cells) are compared as that floor, where their size hardly matters
    g_bore, g_outer = _surface_g(layout, settings, oil, gaps, math.nan)
    floors = _surface_g(layout, settings, oil, gaps, math.nan, exchange=False)
    lo, hi = SUITABLE
    for g_new, g_old, g_gap in (
        (g_bore, coupling.g_bore, floors[0]),
        (g_outer, coupling.g_outer, floors[1]),
    ):
        film = np.isfinite(g_new)
        floor = 0.05 * g_gap[film]
        ratio = np.maximum(g_old[film], floor) / np.maximum(g_new[film], floor)
        if np.any(ratio < lo) or np.any(ratio > hi):
            return False
    for b, film in zip(layout.bearings, gaps.thrust, strict=True):
        g_old = (coupling.g_face_min if b.face == "face_min" else coupling.g_face_max)[0, 0]
        g_new = settings.transmission_factor * float(
            _laminar_coefficient(settings, oil.conductivity, film)
        )
        if thrust and not lo <= g_old / g_new <= hi:
            return False
    return True


def _over(flux: np.ndarray, g: np.ndarray) -> np.ndarray:
    """flux / G, 0 where G is 0 (an insulated face: its fluid temperature is unused)."""
    flux, g = np.broadcast_arrays(np.asarray(flux, dtype=float), np.asarray(g, dtype=float))
    return np.divide(flux, g, out=np.zeros(flux.shape), where=g > 0)


def solve_ring(
    coupling: RingCoupling,
    layout: THDLayout,
    surfaces: RingSurfaces,
    heat: RingHeat,
    supply_temperature: float,
) -> RingTemperature:
    """Ring temperatures with the transmission conditions of the films' heat ``heat``.

    ``surfaces`` are the wall temperatures at which the films computed ``heat``.
    """
    bore = np.full(coupling.g_bore.shape, float(supply_temperature))
    outer = np.full(coupling.g_outer.shape, float(supply_temperature))
    faces = {
        "face_min": np.full(coupling.g_face_min.shape, float(supply_temperature)),
        "face_max": np.full(coupling.g_face_max.shape, float(supply_temperature)),
    }
    for b, q_in, q_out, q_th in zip(
        layout.bearings, heat.inner, heat.outer, heat.thrust, strict=True
    ):
        cells = b.inner.cells
        flux = b.inner.spread(q_in) / coupling.area_bore[:, cells]
        bore[:, cells] = surfaces.bore[:, cells] + _over(flux, coupling.g_bore[:, cells])
        cells = b.outer.cells
        flux = b.outer.spread(q_out) / coupling.area_outer[:, cells]
        outer[:, cells] = surfaces.outer[:, cells] + _over(flux, coupling.g_outer[:, cells])
        if coupling.thrust:
            g = coupling.g_face_min if b.face == "face_min" else coupling.g_face_max
            # the pads' heat over their area; a cell partly under a pad takes its share
            on = layout.pads > 0
            pad_area = float(np.sum(coupling.area_face[:, on] * layout.pads[on]))
            flux = np.where(on[None, :], (q_th / pad_area) * layout.pads[None, :], 0.0)
            faces[b.face] = surfaces.face(b.face) + _over(flux, g)
    return coupling.operator.solve(
        bore=bore, outer=outer, face_min=faces["face_min"], face_max=faces["face_max"]
    )
