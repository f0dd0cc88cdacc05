"""Frozen, validated SI inputs of a turbocharger model.

=================  ===========================================================
module             contents
=================  ===========================================================
``materials``      :class:`Material`
``rotor``          :class:`ShaftElement`, :class:`Disk`, :class:`Imbalance`,
                   :class:`Body`
``connections``    :class:`CoefficientTable`, :class:`Connection`,
                   :class:`ConnectionKind`, :class:`StationRef`
``system``         :class:`RotorSystem`
=================  ===========================================================
"""

from turborotor.model.connections import CoefficientTable, Connection, ConnectionKind, StationRef
from turborotor.model.materials import Material
from turborotor.model.rotor import Body, Disk, Imbalance, ShaftElement
from turborotor.model.system import RotorSystem

__all__ = [
    "Body",
    "CoefficientTable",
    "Connection",
    "ConnectionKind",
    "Disk",
    "Imbalance",
    "Material",
    "RotorSystem",
    "ShaftElement",
    "StationRef",
]
