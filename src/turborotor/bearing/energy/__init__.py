"""Energy transport in the bearing films: temperature field, wall heat, drag power.

=================  ==============================================================
module             contents
=================  ==============================================================
``solve``          :func:`solve_film_energy` (the equations), the dissipation
                   function :func:`dissipation_function`
``flow``           inputs: :class:`FilmFlow`, :class:`FilmThermalConditions`,
                   :class:`OilStream`
``solution``       :class:`FilmEnergySolution`, :class:`EnergyStatus`
``network``        the linear system: cells and grooves as a flow network
                   (compiled assembly, exponential cell weights)
``network_solve``  its solve: substitution along the flow with a feedback set,
                   sparse LU where that does not pay
``cells``          the cell fields and boundary streams of a solved network
=================  ==============================================================

The film-wall convection coefficients (:class:`~turborotor.model.ConvectionModel`)
and the wall exchange of cavitated cells
(:class:`~turborotor.model.CavitationExchange`) are inputs, in :mod:`turborotor.model`.
The design and its validation are in ``docs/design/film-energy.md``.
"""

from turborotor.bearing.energy.flow import FilmFlow, FilmThermalConditions, OilStream
from turborotor.bearing.energy.solution import EnergyStatus, FilmEnergySolution
from turborotor.bearing.energy.solve import dissipation_function, solve_film_energy

__all__ = [
    "EnergyStatus",
    "FilmEnergySolution",
    "FilmFlow",
    "FilmThermalConditions",
    "OilStream",
    "dissipation_function",
    "solve_film_energy",
]
