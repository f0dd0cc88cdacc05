"""The typed state of the coupled THD iteration (one per iterate; frozen, replaced whole).

A state holds what the next iterate needs: the film temperatures that set the
viscosity, the ring surface temperatures that set the clearances and the wall
temperatures of the films, the last solutions (for warm starts) and the thrust
land films. :meth:`THDState.initial` is the cold guess; :meth:`THDState.from_dataset`
warm-starts from a saved result.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from turborotor.bearing.energy.solution import FilmEnergySolution
from turborotor.bearing.film import FilmSolution
from turborotor.bearing.thermal.ring_temperature import RingTemperature
from turborotor.bearing.thrust import ThrustEnergyBalance, ThrustPadSolution

if TYPE_CHECKING:
    import xarray as xr

    from turborotor.bearing.thd.layout import THDLayout
    from turborotor.bearing.thd.ring_coupling import RingCoupling
    from turborotor.model.bearing import OperatingConditions

__all__ = [
    "BearingState",
    "FilmState",
    "RingSurfaces",
    "THDState",
    "ThrustState",
    "pack_temperatures",
    "unpack_temperatures",
]


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmState:
    """One film at one iterate (fields (n_theta, n_z) on the film grid).

    Attributes
    ----------
    temperature : ndarray
        Film temperature that sets the viscosity (relaxed), degC.
    shear_rate : ndarray
        Shear rate that sets the Cross thinning, 1/s.
    viscosity, clearance : ndarray
        Pa s and m, used by ``solution``.
    solution : FilmSolution or None
        Reynolds solution at equilibrium (or at the imposed ring position).
    energy : FilmEnergySolution or None
        Energy transport of ``solution``.
    position : FilmSolution or None
        For the outer film of a pinned ring with the equivalent-spin support: the
        solve that located the ring.
    """

    temperature: np.ndarray
    shear_rate: np.ndarray
    viscosity: np.ndarray | None = None
    clearance: np.ndarray | None = None
    solution: FilmSolution | None = None
    energy: FilmEnergySolution | None = None
    position: FilmSolution | None = None


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustState:
    """The thrust pads of one face.

    ``mean_temperature`` (degC) sets the viscosity; ``c_min`` (m) is the land film of
    the last solve and ``log_slope`` the last d ln W / d ln C_MIN, the start of the
    next load search (a land-dominated pad has W ~ C_MIN^-2).
    """

    mean_temperature: float
    c_min: float | None = None
    solution: ThrustPadSolution | None = None
    energy: ThrustEnergyBalance | None = None
    log_slope: float = -2.0


@dataclass(frozen=True, slots=True, kw_only=True)
class BearingState:
    """Inner film, outer film and thrust face of one bearing section."""

    inner: FilmState
    outer: FilmState
    thrust: ThrustState


@dataclass(frozen=True, slots=True, kw_only=True)
class RingSurfaces:
    """Ring wall temperatures, degC, on the ring's cells: bore, outside
    (n_theta_ring, n_z_ring); faces (n_r, n_theta_ring)."""

    bore: np.ndarray
    outer: np.ndarray
    face_min: np.ndarray
    face_max: np.ndarray

    @classmethod
    def of(cls, ring: RingTemperature) -> RingSurfaces:
        """The wall temperatures of a ring solution."""
        return cls(
            bore=ring.bore_temperature,
            outer=ring.outer_temperature,
            face_min=ring.face_min_temperature,
            face_max=ring.face_max_temperature,
        )

    def face(self, name: str) -> np.ndarray:
        """``face_min`` or ``face_max``."""
        return self.face_min if name == "face_min" else self.face_max


@dataclass(frozen=True, slots=True, kw_only=True)
class THDState:
    """Everything the next coupled iterate starts from.

    Attributes
    ----------
    bearings : tuple of BearingState
        In the layout's bearing order.
    surfaces : RingSurfaces
    ring : RingTemperature or None
        The last ring solution (None before the first).
    ring_speed_ratio : float
        Omega_R / Omega_S of a floating ring (0 for a pinned one).
    coupling : RingCoupling or None
        The factorised ring operator, kept while its conductances suit the films.
    """

    bearings: tuple[BearingState, ...]
    surfaces: RingSurfaces
    ring: RingTemperature | None = None
    ring_speed_ratio: float = 0.0
    coupling: RingCoupling | None = None

    @classmethod
    def initial(
        cls, layout: THDLayout, conditions: OperatingConditions, ring_speed_ratio: float = 0.0
    ) -> THDState:
        r"""A cold guess: each temperature a fixed share of its section's shaft excess.

        With :math:`\Delta T = T_S - T_{SUP}` of the section, the guess is
        T_SUP + f ΔT with f = 0.68 (inner film), 0.42 (ring bore), 0.24 (ring
        outside), 0.33 (ring face), 0.04 (outer film) and 0.08 (thrust film), the
        shares Case A converges to within about 0.08 from 30 to 240 krpm; the main
        body takes the mean of the two sections. Only the number of iterations
        depends on this guess.
        """
        t_sup = conditions.supply_temperature
        grid = layout.ring_grid
        excess = {b.name: b.shaft_temperature - t_sup for b in layout.bearings}
        mean = float(np.mean(list(excess.values())))
        bore = np.full((grid.n_theta, grid.n_z), t_sup + 0.42 * mean)
        outer = np.full((grid.n_theta, grid.n_z), t_sup + 0.24 * mean)
        faces = {}
        bearings = []
        for b in layout.bearings:
            d = excess[b.name]
            bore[:, b.section] = t_sup + 0.42 * d
            outer[:, b.section] = t_sup + 0.24 * d
            faces[b.face] = np.full((grid.n_r, grid.n_theta), t_sup + 0.33 * d)
            bearings.append(
                BearingState(
                    inner=FilmState(
                        temperature=np.full(b.inner.grid.shape, t_sup + 0.68 * d),
                        shear_rate=np.zeros(b.inner.grid.shape),
                    ),
                    outer=FilmState(
                        temperature=np.full(b.outer.grid.shape, t_sup + 0.04 * d),
                        shear_rate=np.zeros(b.outer.grid.shape),
                    ),
                    thrust=ThrustState(mean_temperature=t_sup + 0.08 * d),
                )
            )
        surfaces = RingSurfaces(
            bore=bore, outer=outer, face_min=faces["face_min"], face_max=faces["face_max"]
        )
        return cls(bearings=tuple(bearings), surfaces=surfaces, ring_speed_ratio=ring_speed_ratio)

    @classmethod
    def from_dataset(cls, ds: xr.Dataset, layout: THDLayout) -> THDState:
        """Warm start from the result of one speed (a ``speed`` dim of length 1 or none).

        Takes the film, thrust and ring surface temperatures, the thrust land films
        and the ring speed ratio; the film solutions start cold (their universal
        variable is not stored).
        """
        one = ds.isel(speed=-1) if "speed" in ds.dims else ds
        grid = layout.ring_grid
        surfaces = RingSurfaces(
            bore=np.asarray(one["ring_bore_temperature_map"].values, dtype=float),
            outer=np.asarray(one["ring_outer_temperature_map"].values, dtype=float),
            face_min=_face(one, layout, "face_min"),
            face_max=_face(one, layout, "face_max"),
        )
        if surfaces.bore.shape != (grid.n_theta, grid.n_z):
            raise ValueError(
                f"the dataset's ring grid {surfaces.bore.shape} (theta x z cells) does not "
                f"match the settings' {(grid.n_theta, grid.n_z)} (ring_theta_cells, "
                f"ring_section_cells, ring_main_body_cells)"
            )
        bearings = []
        for b in layout.bearings:
            sel = one.sel(bearing=b.name)
            c_min = float(sel["thrust_c_min"])
            bearings.append(
                BearingState(
                    inner=FilmState(
                        temperature=np.asarray(sel["inner_temperature_map"].values, dtype=float),
                        shear_rate=np.asarray(sel["inner_shear_rate_map"].values, dtype=float),
                    ),
                    outer=FilmState(
                        temperature=np.asarray(sel["outer_temperature_map"].values, dtype=float),
                        shear_rate=np.asarray(sel["outer_shear_rate_map"].values, dtype=float),
                    ),
                    thrust=ThrustState(
                        mean_temperature=float(sel["thrust_temperature_mean"]),
                        c_min=c_min if np.isfinite(c_min) else None,
                    ),
                )
            )
        ratio = float(one["ring_speed_ratio"])
        return cls(bearings=tuple(bearings), surfaces=surfaces, ring_speed_ratio=ratio)


def _face(one: xr.Dataset, layout: THDLayout, face: str) -> np.ndarray:
    """The stored wall temperatures of the end face ``face`` (that of one bearing's pads)."""
    name = next(b.name for b in layout.bearings if b.face == face)
    return np.asarray(one["ring_face_temperature_map"].sel(bearing=name).values, dtype=float)


def pack_temperatures(state: THDState) -> np.ndarray:
    """The temperatures an iterate starts from, as one vector (films, thrust, ring walls)."""
    parts: list[np.ndarray] = []
    for bs in state.bearings:
        parts += [
            bs.inner.temperature.ravel(),
            bs.outer.temperature.ravel(),
            np.array([bs.thrust.mean_temperature]),
        ]
    s = state.surfaces
    parts += [s.bore.ravel(), s.outer.ravel(), s.face_min.ravel(), s.face_max.ravel()]
    return np.concatenate(parts)


def unpack_temperatures(state: THDState, x: np.ndarray) -> THDState:
    """``state`` with the temperatures of the vector ``x`` (see :func:`pack_temperatures`)."""
    pos = 0

    def take(shape: tuple[int, ...]) -> np.ndarray:
        nonlocal pos
        size = int(np.prod(shape))
        out = np.array(x[pos : pos + size]).reshape(shape)
        pos += size
        return out

    bearings = []
    for bs in state.bearings:
        inner = replace(bs.inner, temperature=take(bs.inner.temperature.shape))
        outer = replace(bs.outer, temperature=take(bs.outer.temperature.shape))
        thrust = replace(bs.thrust, mean_temperature=float(take((1,))[0]))
        bearings.append(BearingState(inner=inner, outer=outer, thrust=thrust))
    s = state.surfaces
    surfaces = RingSurfaces(
        bore=take(s.bore.shape),
        outer=take(s.outer.shape),
        face_min=take(s.face_min.shape),
        face_max=take(s.face_max.shape),
    )
    return replace(state, bearings=tuple(bearings), surfaces=surfaces)
