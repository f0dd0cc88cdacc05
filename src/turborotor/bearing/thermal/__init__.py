"""Heat in the solid parts: conduction in the ring, thermal growth of the clearances.

====================  ===========================================================
module                contents
====================  ===========================================================
``ring_grid``         :class:`RingGrid`: the ring's cell-centred grid
``ring_conduction``   3-D conduction with convective surfaces:
                      :class:`Convection`, :func:`factorize_ring_conduction`
                      (:class:`RingConductionOperator`),
                      :func:`solve_ring_conduction`
``ring_temperature``  :class:`RingTemperature`: temperatures and face heat flows
``growth``            operating clearances from part temperatures:
                      :func:`operating_clearances`
====================  ===========================================================
"""

from turborotor.bearing.thermal.growth import (
    ClearanceClosedError,
    OperatingClearances,
    grown_radius,
    inner_clearance,
    operating_clearances,
    outer_clearance,
    radial_clearance,
)
from turborotor.bearing.thermal.ring_conduction import (
    Convection,
    RingConductionOperator,
    factorize_ring_conduction,
    solve_ring_conduction,
)
from turborotor.bearing.thermal.ring_grid import RingGrid
from turborotor.bearing.thermal.ring_temperature import RingTemperature

__all__ = [
    "ClearanceClosedError",
    "Convection",
    "OperatingClearances",
    "RingConductionOperator",
    "RingGrid",
    "RingTemperature",
    "factorize_ring_conduction",
    "grown_radius",
    "inner_clearance",
    "operating_clearances",
    "outer_clearance",
    "radial_clearance",
    "solve_ring_conduction",
]
