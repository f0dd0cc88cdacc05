"""Numerical settings of the coupled THD solution: grids, models, tolerances, relaxation."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

from turborotor.model.cavitation import Cavitation, CavitationExchange
from turborotor.model.convection import ConvectionModel
from turborotor.model.grids import FilmGrid, ThrustGrid

__all__ = ["RingGrowth", "THDSettings", "ThermalModel", "ThrustInlet"]


class ThermalModel(enum.Enum):
    """Which physics the operating point couples.

    ``THD`` (default): film energy transport, ring conduction, thrust film energy and
    thermal growth, iterated with the viscosity (spec page 02).
    ``ISOTHERMAL``: every film at the supply temperature and the cold clearances;
    no energy is solved, so temperatures equal the supply temperature and the heat
    flows are reported as NaN. For checks against isothermal closed forms.
    """

    THD = "thd"
    ISOTHERMAL = "isothermal"


class RingGrowth(enum.Enum):
    """Which ring temperature grows the ring's radii (see :mod:`turborotor.bearing.thermal.growth`).

    ``SURFACE`` (default, the source's model): the bore and the outside grow each
    with the local temperature of its own surface. ``MEAN``: both radii of a bearing
    section grow with the section's area-mean ring temperature, the plane-stress
    estimate for a free annulus.
    """

    SURFACE = "surface"
    MEAN = "mean"


class ThrustInlet(enum.Enum):
    """Where the fresh oil of the thrust pads comes from (spec page 02: the inner film exit).

    ``MAKE_UP`` (default): the inner film's outflow at the ring face, at its exit
    temperature, made up with oil at the supply temperature (the bath around the
    ring) to what the flooded pads draw when the film offers less (``thrust_starved``
    in the results). ``INNER_EXIT``: all fresh oil at the inner film's exit
    temperature, however much the pads draw (the spec's statement read literally;
    oil beyond the film's outflow then enters at the exit temperature).
    """

    MAKE_UP = "make_up"
    INNER_EXIT = "inner_exit"


def _positive_int(name: str, value: object, low: int) -> None:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ValueError(f"THDSettings.{name} must be an integer >= {low}, got {value!r}")


def _positive(name: str, value: object) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ValueError(f"THDSettings.{name} must be a positive number, got {value!r}")


#: default axial cells (land, groove span, land) of graded inner and outer films
_INNER_AXIAL_CELLS = (6, 6, 6)
_OUTER_AXIAL_CELLS = (6, 6, 6)


@dataclass(frozen=True, slots=True, kw_only=True)
class THDSettings:
    """How :func:`~turborotor.bearing.thd.solve_thd` discretises and iterates.

    Parameters
    ----------
    inner_grid, outer_grid : FilmGrid or None
        The grid of every inner / outer film. Defaults 180 x 28 and 180 x 26
        (uniform): on Case A every result lies within 0.7 % of the solution on
        252 x 68 / 252 x 34 film grids (the grid study in ``docs/design/thd.md``);
        2 deg cells put the edges of the bore grooves (35 and 55 deg + k 90 deg)
        on cell centres and the thrust pad edges on cell faces, and 28 / 26 axial
        cells the groove ends (0.125 L_i, 0.25 L_o) on centres. ``None``: a graded
        grid built for each film from its own geometry (``film_theta_cells``, the
        axial cells below). A grid given here takes precedence over those. All
        films must have the same ``n_theta`` (checked): the films' theta cells are
        one grid, mapped onto the ring's (``ring_theta_cells``).
    film_theta_cells : int
        Cells around the circumference of the graded film grids (those of a film
        whose grid is None), default 180.
    inner_axial_cells, outer_axial_cells : tuple of 3 int
        Axial cells ``(land, groove span, land)`` of the graded inner and outer
        films (default (6, 6, 6) each; used only where ``inner_grid`` /
        ``outer_grid`` is None): each film's grid (:meth:`film_grid`) is uniform
        within the three segments between its ends and its groove's axial edges
        (``BearingGeometry.inner_groove_length``, ``outer_groove_length``, centred),
        :meth:`FilmGrid.segments <turborotor.bearing.film.FilmGrid.segments>`. A
        groove over the whole film length leaves one segment of ``sum(cells)``
        uniform cells. On Case A the graded grids tried were no cheaper than the
        uniform defaults at their accuracy (``docs/design/thd.md``): the groove
        span is mostly land between the grooves and needs its cells too.
    ring_radial_cells : int
        Radial cells of the ring conduction grid. Default 4, graded towards the bore
        and the outside (``ring_wall_clustering`` 0.5): on Case A at 240 krpm every
        result within 0.52 % of 10 radial cells (3 uniform cells: 1.37 %, in the heat
        into the bore).
    ring_main_body_cells : int
        Axial cells of the main body between the two bearing sections.
    ring_section_cells : int or None
        Axial ring cells of each bearing section, independent of the film grids:
        edges at the ring's end face, the section plane and every film's start and
        end, each stretch between them cut into uniform cells, about this many in
        the section in all (at least one per stretch; see
        :mod:`turborotor.bearing.thd.ring_mesh`). Default
        16 (within 0.14 % of the union grid on Case A but for the hottest ring bore
        cell, 0.66 %); ``None``: the section takes the union of its films' cell
        edges, so that every ring surface cell lies in one film cell.
    ring_theta_cells : int or None
        Cells around the circumference of the ring conduction grid, independent of
        the films' (uniform, periodic, from theta = 0; the maps between the two grids
        share heat by overlap and carry fields linear in theta exactly, see
        :mod:`turborotor.bearing.thd.transfer_maps`; any count, not only a divisor of the
        films' ``n_theta``).
        Default 40: 9 deg cells, whose faces lie 1 deg from every edge of Case A's
        bore grooves (35 and 55 deg + k 90 deg); every result within 0.16 % of the
        films' 180 cells at 45 and 240 krpm, at half the factorisation cost of 72
        cells. The error depends on where the bore groove edges fall in the ring
        cells (the bore temperature drops by 3-4 K within 2 deg there) more than on
        the count: with Case A's bore grooves moved by 1.5 to 4.5 deg it reached
        0.65 % at 40 cells and 0.23 % at 72 (5 deg cells, whose faces hold every
        edge of Case A's grooves and pads), so a design whose groove edges lie
        mid-cell at 40 is better served by 72 or a count whose faces meet its edges
        (``docs/design/thd.md``). ``None``: the films'
        theta cells (:attr:`n_theta`), the maps of the axial direction alone.
    ring_wall_clustering : float
        Radial grading of the ring grid (see
        :class:`~turborotor.bearing.thermal.ring_grid.RingGrid`).
    thrust_grid : ThrustGrid
        Grid of one thrust pad.
    cavitation : Cavitation
        Cavitation model of the inner and outer films.
    cavitation_pressure : float
        Gauge pressure of the cavitated film, Pa; not above the ambient pressure.
    cavitation_exchange : CavitationExchange
        Wall exchange of cavitated film cells (insulated by default, spec page 02).
    insulation_ramp : float
        With insulated cavitated cells and the JFO model: content below which a
        cavitated cell is fully insulated; above it the exchange grows linearly to
        the full film's at content 1 (see :func:`~turborotor.bearing.thd.films.film_energy`).
    convection : ConvectionModel
        Film-wall convection coefficients of every film and thrust film.
    thermal_model : ThermalModel
    ring_growth : RingGrowth
    thrust_inlet : ThrustInlet
    temperature_tol : float
        Largest change of any film, thrust or ring temperature between two
        iterations at convergence, K.
    position_tol : float
        Largest change of an eccentricity, a clearance or the ring speed ratio
        between two iterations, relative to the clearance (or to 1), at convergence.
    heat_tol : float
        Largest mismatch between the heat the films give the ring and the heat the
        ring conducts, relative to the total energy flow, at convergence.
    max_iterations : int
        Coupled iterations before giving up (reported as not converged).
    relaxation : float
        Under-relaxation of the film temperatures that set the viscosity, in (0, 1].
    anderson_memory : int
        Iterates that Anderson acceleration combines (0: plain fixed-point iteration),
        see :mod:`turborotor.bearing.thd.acceleration`.
    transmission_factor : float
        Scale of the ring-side conductance of the film-ring coupling; changes the
        speed of convergence only (see ``docs/design/thd.md``).
    film_tol, load_tol : float
        Tolerances of :func:`~turborotor.bearing.film.solve_film` (residual and
        relative force imbalance).
    half_grid_start : bool
        Start a cold solve on film grids of half the cells each way
        (:mod:`turborotor.bearing.thd.predictor`): the iteration converges there to the
        loose :data:`~turborotor.bearing.thd.predictor.HALF_GRID_TOLERANCES` first, at
        about a tenth of the cost
        per film solve, and the settings' grids start from its temperatures, ring,
        thrust films and film positions. The converged result is that of the
        settings' grids either way (to the tolerances). It applies to THD solves
        (not isothermal ones) on uniform film grids with even cell counts of at
        least 72 theta cells and a ring grid of its own (``ring_theta_cells`` and
        ``ring_section_cells`` given).
    workers : int
        Threads that solve the bearings' films side by side (their compiled
        kernels release the GIL); 1 (the default) solves them in turn. It changes
        no result, so it is left out of the settings' ``repr`` and of the results'
        inputs hash. On the shared 2-core machine of ``benchmarks/thd.py`` two
        threads did not pay: the sweep 7.2-7.5 s against 5.2-6.1 s; a Case A point
        0.80 against 0.68 s at best of six, and 1.06, 0.90 and 0.90 times one
        thread's median in three benchmark runs (their best runs slower, 0.56-0.73
        against 0.58 s). Each film solve took about 1.5 times the CPU time with the
        two bearings solving at once, which points to the two factorisations
        contending for cache and memory bandwidth; other machines may gain.
    """

    inner_grid: FilmGrid | None = field(default_factory=lambda: FilmGrid(180, 28))
    outer_grid: FilmGrid | None = field(default_factory=lambda: FilmGrid(180, 26))
    film_theta_cells: int = 180
    inner_axial_cells: tuple[int, int, int] = _INNER_AXIAL_CELLS
    outer_axial_cells: tuple[int, int, int] = _OUTER_AXIAL_CELLS
    ring_radial_cells: int = 4
    ring_main_body_cells: int = 6
    ring_section_cells: int | None = 16
    ring_theta_cells: int | None = 40
    ring_wall_clustering: float = 0.5
    thrust_grid: ThrustGrid = field(default_factory=lambda: ThrustGrid(n_r=11, n_theta=51))
    cavitation: Cavitation = Cavitation.JFO
    cavitation_pressure: float = 0.0
    cavitation_exchange: CavitationExchange = CavitationExchange.INSULATED
    insulation_ramp: float = 0.3
    convection: ConvectionModel = field(default_factory=ConvectionModel)
    thermal_model: ThermalModel = ThermalModel.THD
    ring_growth: RingGrowth = RingGrowth.SURFACE
    thrust_inlet: ThrustInlet = ThrustInlet.MAKE_UP
    temperature_tol: float = 2e-2
    position_tol: float = 1e-3
    heat_tol: float = 1e-4
    max_iterations: int = 60
    relaxation: float = 1.0
    anderson_memory: int = 5
    transmission_factor: float = 1.0
    film_tol: float = 1e-10
    load_tol: float = 1e-6
    half_grid_start: bool = True
    workers: int = field(default=1, repr=False)

    def __post_init__(self) -> None:
        self._check_film_grids()
        if not isinstance(self.thrust_grid, ThrustGrid):
            raise ValueError("THDSettings.thrust_grid must be a ThrustGrid")
        _positive_int("ring_radial_cells", self.ring_radial_cells, 1)
        _positive_int("ring_main_body_cells", self.ring_main_body_cells, 1)
        for name in ("ring_section_cells", "ring_theta_cells"):
            n = getattr(self, name)
            if n is not None and (isinstance(n, bool) or not isinstance(n, int) or n < 1):
                raise ValueError(f"THDSettings.{name} must be an integer >= 1 or None, got {n!r}")
        _positive_int("max_iterations", self.max_iterations, 1)
        _positive_int("anderson_memory", self.anderson_memory, 0)
        _positive_int("workers", self.workers, 1)
        if not 0.0 <= self.ring_wall_clustering < 1.0:
            raise ValueError("THDSettings.ring_wall_clustering must lie in [0, 1)")
        for name, kind in (
            ("cavitation", Cavitation),
            ("cavitation_exchange", CavitationExchange),
            ("convection", ConvectionModel),
            ("thermal_model", ThermalModel),
            ("ring_growth", RingGrowth),
            ("thrust_inlet", ThrustInlet),
        ):
            if not isinstance(getattr(self, name), kind):
                raise ValueError(f"THDSettings.{name} must be a {kind.__name__}")
        if not 0.0 < self.insulation_ramp < 1.0:
            raise ValueError("THDSettings.insulation_ramp must lie in (0, 1)")
        if not math.isfinite(self.cavitation_pressure):
            raise ValueError("THDSettings.cavitation_pressure must be a finite number (Pa)")
        for name in (
            "temperature_tol",
            "position_tol",
            "heat_tol",
            "transmission_factor",
            "film_tol",
            "load_tol",
        ):
            _positive(name, getattr(self, name))
        if not isinstance(self.half_grid_start, bool):
            raise ValueError(
                f"THDSettings.half_grid_start must be true or false, got {self.half_grid_start!r}"
            )
        if not 0.0 < self.relaxation <= 1.0:
            raise ValueError(f"THDSettings.relaxation must lie in (0, 1], got {self.relaxation!r}")

    def _check_film_grids(self) -> None:
        _positive_int("film_theta_cells", self.film_theta_cells, 3)
        for name in ("inner_axial_cells", "outer_axial_cells"):
            cells = getattr(self, name)
            if isinstance(cells, str) or not isinstance(cells, tuple | list) or len(cells) != 3:
                raise ValueError(
                    f"THDSettings.{name} must be three cell counts (land, groove span, land), "
                    f"got {cells!r}"
                )
            for n in cells:
                if isinstance(n, bool) or not isinstance(n, int) or n < 1:
                    raise ValueError(
                        f"THDSettings.{name} must hold integers >= 1, got {tuple(cells)!r}"
                    )
            object.__setattr__(self, name, tuple(cells))
        for name in ("inner_grid", "outer_grid"):
            grid = getattr(self, name)
            if grid is not None and not isinstance(grid, FilmGrid):
                raise ValueError(f"THDSettings.{name} must be a FilmGrid or None, got {grid!r}")
        (a, n_a), (b, n_b) = (
            (f"{film}_grid.n_theta", grid.n_theta)
            if grid is not None
            else ("film_theta_cells", self.film_theta_cells)
            for film, grid in (("inner", self.inner_grid), ("outer", self.outer_grid))
        )
        if n_a != n_b:
            raise ValueError(
                f"THDSettings: {a} ({n_a}) and {b} ({n_b}) must be equal: the films share "
                f"one theta grid, mapped onto the ring's (ring_theta_cells)"
            )

    @property
    def n_theta(self) -> int:
        """Cells around the circumference of every film."""
        for grid in (self.inner_grid, self.outer_grid):
            if grid is not None:
                return grid.n_theta
        return self.film_theta_cells

    @property
    def ring_n_theta(self) -> int:
        """Cells around the circumference of the ring: ``ring_theta_cells``, or the
        films' :attr:`n_theta` where that is None."""
        return self.n_theta if self.ring_theta_cells is None else self.ring_theta_cells

    def film_grid(self, film: str, groove_length: float) -> FilmGrid:
        """The grid of an ``"inner"`` or ``"outer"`` film whose groove spans the central
        ``groove_length`` of its length (a fraction, as ``BearingGeometry`` gives it).

        The explicit ``inner_grid`` / ``outer_grid`` when given; otherwise
        ``film_theta_cells`` cells around and the film's axial cells, uniform within
        the lands and the groove span (breaks at ``(1 -+ groove_length) / 2``).
        """
        if film not in ("inner", "outer"):
            raise ValueError(f"film must be 'inner' or 'outer', got {film!r}")
        explicit = self.inner_grid if film == "inner" else self.outer_grid
        if explicit is not None:
            return explicit
        cells = self.inner_axial_cells if film == "inner" else self.outer_axial_cells
        if not 0.0 < groove_length < 1.0:
            return FilmGrid(self.film_theta_cells, sum(cells))
        breaks = (0.5 * (1.0 - groove_length), 0.5 * (1.0 + groove_length))
        return FilmGrid.segments(self.film_theta_cells, breaks, cells)
