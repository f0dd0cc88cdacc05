r"""Heat-flow accounting of the bearing system: every path, every balance, every share.

Sections are those of :mod:`.layout`: a bearing section (TB or CB) is the ring
between its end face and the plane at the inboard end of its longer film; the
main body (MB) lies between the two planes. Heat flows are in W, named from
where they come to where they go (a negative value flows the other way):

=========================  =================================================================
``shaft_to_inner``         shaft surface into the inner film, :math:`Q(S \to i)`
``inner_to_ring``          inner film into the ring bore, :math:`Q(i \to R)`
``ring_to_outer``          ring outside into the outer film, :math:`Q(R \to o)`
``outer_to_casing``        outer film into the casing bore, :math:`Q(o \to C)`
``shaft_to_thrust``        thrust collar into the thrust film, :math:`Q(S \to th)`
``thrust_to_ring``         thrust film into the ring face, :math:`Q(th \to R)`
``ring_to_main_body``      conduction through the section plane into the main body
                           (towards the other bearing), :math:`Q(R \to MB)`
``ring_to_bath``           the section's ring surfaces under no film (the strip of bore
                           or outside where its films differ in length; an end face
                           without thrust pads) into the supply oil
``carried_by_oil``         enthalpy rise of the oil through the section's three films,
                           :math:`E_i + E_o + E_{th}`
=========================  =================================================================

Balances (each a residual, W; zero for an exact solution):

- each film: :math:`E + Q_{out} - P - Q_{in}` (inner: out to the ring, in from the
  shaft; outer: out to the casing, in from the ring; thrust: out to the ring, in
  from the collar), P the film's drag power (integrated dissipation);
- each section: :math:`Q(i \to R) + Q(th \to R) - Q(R \to o) - Q(R \to MB) -
  Q(R \to bath)`;
- the ring: the heat the films deliver into it less what it gives the outer films
  and the bath (sections and main body),
  :math:`\sum_b [Q(i \to R) + Q(th \to R) - Q(R \to o) - Q_b(R \to bath)] - Q(MB \to bath)`;
- the whole system: :math:`\sum (P + Q_{S}) - \sum E - \sum Q(o \to C) - \sum Q(\to bath)`.

Film-side values (what the film energy solutions give the ring) enter the
interface flows, and the ring solution gives the conduction through the planes and
the bath losses, so the ring and section residuals measure how well the films and
the ring agree: the coupling error of the iteration. The film balances close to
round-off by construction of the film energy solutions; the whole-system
residual is the sum of the film and ring residuals.

The total energy flow of a section is its drag power plus the heat from the
shaft, :math:`P_i + P_o + P_{th} + Q(S \to i) + Q(S \to th)`, and the share of a
path is its heat flow divided by it (the energy-flow diagram of spec page 02).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from turborotor.bearing.energy.solution import FilmEnergySolution
from turborotor.bearing.thd.layout import BearingLayout, THDLayout
from turborotor.bearing.thermal.ring_temperature import RingTemperature
from turborotor.bearing.thrust import ThrustEnergyBalance

__all__ = ["PATHS", "HeatAccount", "SectionHeat", "account", "undefined_account"]

#: The heat paths of a section, in the order of the results' ``path`` coordinate.
PATHS = (
    "drag_inner",
    "drag_outer",
    "drag_thrust",
    "shaft_to_inner",
    "inner_to_ring",
    "ring_to_outer",
    "outer_to_casing",
    "shaft_to_thrust",
    "thrust_to_ring",
    "ring_to_main_body",
    "ring_to_bath",
    "carried_by_oil",
)


@dataclass(frozen=True, slots=True, kw_only=True)
class SectionHeat:
    """Heat flows (W) and balance residuals (W) of one bearing section (module notes)."""

    drag_inner: float
    drag_outer: float
    drag_thrust: float
    shaft_to_inner: float
    inner_to_ring: float
    ring_to_outer: float
    outer_to_casing: float
    shaft_to_thrust: float
    thrust_to_ring: float
    ring_to_main_body: float
    ring_to_bath: float
    carried_by_oil: float
    residual_inner: float
    residual_outer: float
    residual_thrust: float
    residual_section: float

    @property
    def total_energy_flow(self) -> float:
        """Drag power plus heat from the shaft, W."""
        return (
            self.drag_inner
            + self.drag_outer
            + self.drag_thrust
            + self.shaft_to_inner
            + self.shaft_to_thrust
        )

    def shares(self) -> np.ndarray:
        """Each path of :data:`PATHS` over the total energy flow, shape (len(PATHS),)."""
        total = self.total_energy_flow
        values = np.array([getattr(self, name) for name in PATHS])
        return values / total if total != 0 else np.full(values.shape, math.nan)


@dataclass(frozen=True, slots=True, kw_only=True)
class HeatAccount:
    """Heat flows of the whole system: the sections, the main body and the balances."""

    sections: tuple[SectionHeat, ...]
    main_body_to_bath: float
    ring_residual: float
    total_residual: float

    @property
    def total_energy_flow(self) -> float:
        """Drag power plus heat from the shaft of all sections, W."""
        return sum(s.total_energy_flow for s in self.sections)


def _bath_loss(heat: np.ndarray, cells: slice, bathed: np.ndarray) -> float:
    """Heat leaving the ring through the bathed faces of the z cells ``cells``, W."""
    mask = np.zeros(heat.shape[1], dtype=bool)
    mask[cells] = True
    return -float(np.sum(heat[:, mask & bathed]))


def _section(
    b: BearingLayout,
    layout: THDLayout,
    inner: FilmEnergySolution,
    outer: FilmEnergySolution,
    thrust: ThrustEnergyBalance | None,
    ring: RingTemperature,
) -> SectionHeat:
    bath = _bath_loss(ring.bore_heat, b.section, layout.bore_bathed)
    bath += _bath_loss(ring.outer_heat, b.section, layout.outer_bathed)
    face_heat = ring.face_min_heat_total if b.face == "face_min" else ring.face_max_heat_total
    if thrust is None:
        bath -= face_heat  # a face without pads is bathed
    to_mb = b.towards_main_body * ring.axial_heat_flow(b.plane)
    th = {
        "drag_thrust": 0.0,
        "shaft_to_thrust": 0.0,
        "thrust_to_ring": 0.0,
        "carried": 0.0,
    }
    if thrust is not None:
        th = {
            "drag_thrust": thrust.drag_power,
            "shaft_to_thrust": thrust.heat_from_collar,
            "thrust_to_ring": thrust.heat_to_ring,
            "carried": thrust.heat_carried,
        }
    inner_to_ring = -inner.total_heat_wall_2
    ring_to_outer = outer.total_heat_wall_1
    return SectionHeat(
        drag_inner=inner.drag_power,
        drag_outer=outer.drag_power,
        drag_thrust=th["drag_thrust"],
        shaft_to_inner=inner.total_heat_wall_1,
        inner_to_ring=inner_to_ring,
        ring_to_outer=ring_to_outer,
        outer_to_casing=-outer.total_heat_wall_2,
        shaft_to_thrust=th["shaft_to_thrust"],
        thrust_to_ring=th["thrust_to_ring"],
        ring_to_main_body=to_mb,
        ring_to_bath=bath,
        carried_by_oil=inner.energy_carried + outer.energy_carried + th["carried"],
        residual_inner=inner.balance_residual,
        residual_outer=outer.balance_residual,
        residual_thrust=0.0 if thrust is None else thrust.residual,
        residual_section=inner_to_ring + th["thrust_to_ring"] - ring_to_outer - to_mb - bath,
    )


def account(
    layout: THDLayout,
    inner: tuple[FilmEnergySolution, ...],
    outer: tuple[FilmEnergySolution, ...],
    thrust: tuple[ThrustEnergyBalance | None, ...],
    ring: RingTemperature,
) -> HeatAccount:
    """Every heat flow and balance of a THD solution (module notes); per bearing in layout order."""
    sections = tuple(
        _section(b, layout, i, o, t, ring)
        for b, i, o, t in zip(layout.bearings, inner, outer, thrust, strict=True)
    )
    mb = layout.main_body
    mb_bath = _bath_loss(ring.bore_heat, mb, layout.bore_bathed)
    mb_bath += _bath_loss(ring.outer_heat, mb, layout.outer_bathed)
    delivered = sum(s.inner_to_ring + s.thrust_to_ring - s.ring_to_outer for s in sections)
    ring_residual = delivered - sum(s.ring_to_bath for s in sections) - mb_bath
    inputs = sum(s.total_energy_flow for s in sections)
    outputs = sum(s.carried_by_oil + s.outer_to_casing + s.ring_to_bath for s in sections)
    return HeatAccount(
        sections=sections,
        main_body_to_bath=mb_bath,
        ring_residual=ring_residual,
        total_residual=inputs - outputs - mb_bath,
    )


def undefined_account(n_bearings: int) -> HeatAccount:
    """All heat flows NaN: an isothermal solution computes none."""
    nan = dict.fromkeys((f.name for f in fields(SectionHeat)), math.nan)
    return HeatAccount(
        sections=tuple(SectionHeat(**nan) for _ in range(n_bearings)),
        main_body_to_bath=math.nan,
        ring_residual=math.nan,
        total_residual=math.nan,
    )
