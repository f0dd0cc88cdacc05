"""Tapered-land thrust pads: polar Reynolds solve, C_MIN for a load, film energy balance.

===================  ==========================================================
module               contents
===================  ==========================================================
``geometry``         :class:`ThrustPadGeometry`, :class:`EdgeCondition` (pad,
                     edge conditions, film)
``reynolds``         finite-volume Reynolds operator (numba kernels)
``complementarity``  the Swift-Stieber complementarity solve (active set,
                     banded Cholesky)
``solve``            :func:`solve_thrust_pad`, :func:`find_c_min`,
                     :class:`ThrustPadSolution`, :class:`ThrustPadFlows`
``energy``           :func:`thrust_energy`, :class:`ThrustEnergyBalance`
                     (global energy balance of a pad's film with carry-over)
``load_law``         :func:`thrust_load` (thrust load growing as a power of speed)
``numpy_reference``  readable NumPy/SciPy forms of the kernels, for the tests
===================  ==========================================================

The pad's grid (:class:`ThrustGrid`) is an input, defined in :mod:`turborotor.model.grids`
and re-exported here.
"""

from turborotor.bearing.thrust.energy import (
    OilThermalProperties,
    ThrustEnergyBalance,
    thrust_energy,
)
from turborotor.bearing.thrust.geometry import EdgeCondition, ThrustPadGeometry
from turborotor.bearing.thrust.load_law import thrust_load
from turborotor.bearing.thrust.solve import (
    ThrustPadFlows,
    ThrustPadSolution,
    ThrustSolveError,
    find_c_min,
    solve_thrust_pad,
)
from turborotor.model.grids import ThrustGrid

__all__ = [
    "EdgeCondition",
    "OilThermalProperties",
    "ThrustEnergyBalance",
    "ThrustGrid",
    "ThrustPadFlows",
    "ThrustPadGeometry",
    "ThrustPadSolution",
    "ThrustSolveError",
    "find_c_min",
    "solve_thrust_pad",
    "thrust_energy",
    "thrust_load",
]
