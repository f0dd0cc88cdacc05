"""Finite element model of the rotor and ring: elements, disks, assembly.

=================  ===========================================================
module             contents
=================  ===========================================================
``timoshenko``     Timoshenko beam element of a spinning hollow shaft
                   (:func:`element_matrices`, :class:`BeamTheory`,
                   :class:`ShearCoefficient`, :func:`shear_coefficient`);
                   the DOF sign convention
``disk``           rigid disks and point masses (:func:`disk_matrices`,
                   :func:`disk_from_geometry`)
``dofmap``         global node and DOF numbering (:class:`DofMap`)
``connections``    film and spring matrices from coefficient tables
                   (:class:`ConnectionPattern`)
``assembly``       :func:`assemble` -> :class:`AssembledModel`;
                   :func:`body_matrices` -> :class:`BodyMatrices`
=================  ===========================================================
"""

from turborotor.rotor.assembly import AssembledModel, BodyMatrices, assemble, body_matrices
from turborotor.rotor.connections import ConnectionPattern
from turborotor.rotor.disk import disk_from_geometry, disk_matrices
from turborotor.rotor.dofmap import DIRECTIONS, DofMap
from turborotor.rotor.timoshenko import (
    BeamTheory,
    ShearCoefficient,
    element_matrices,
    shear_coefficient,
)

__all__ = [
    "DIRECTIONS",
    "AssembledModel",
    "BeamTheory",
    "BodyMatrices",
    "ConnectionPattern",
    "DofMap",
    "ShearCoefficient",
    "assemble",
    "body_matrices",
    "disk_from_geometry",
    "disk_matrices",
    "element_matrices",
    "shear_coefficient",
]
