"""Frozen, validated SI inputs of a turbocharger model.

=================  ===========================================================
module             contents
=================  ===========================================================
``materials``      :class:`Material`
``rotor``          :class:`ShaftElement`, :class:`Disk`, :class:`Imbalance`,
                   :class:`Body`
``connections``    :class:`CoefficientTable`, :class:`Connection`,
                   :class:`ConnectionKind`, :class:`StationRef`
``system``         :class:`RotorSystem`, :func:`replace_film_coefficients`
``analysis``       :class:`AnalysisSettings` and the settings of each analysis
``turbocharger``   :class:`Turbocharger`, :class:`ModelSource`
=================  ===========================================================
"""

from turborotor.model.analysis import (
    AnalysisSettings,
    BalanceSettings,
    CalibrationSettings,
    CampbellSettings,
    FreeFreeSettings,
    UnbalanceSettings,
)
from turborotor.model.connections import CoefficientTable, Connection, ConnectionKind, StationRef
from turborotor.model.materials import Material
from turborotor.model.rotor import Body, Disk, Imbalance, ShaftElement
from turborotor.model.system import RotorSystem, replace_film_coefficients
from turborotor.model.turbocharger import ModelSource, Turbocharger

__all__ = [
    "AnalysisSettings",
    "BalanceSettings",
    "Body",
    "CalibrationSettings",
    "CampbellSettings",
    "CoefficientTable",
    "Connection",
    "ConnectionKind",
    "Disk",
    "FreeFreeSettings",
    "Imbalance",
    "Material",
    "ModelSource",
    "RotorSystem",
    "ShaftElement",
    "StationRef",
    "Turbocharger",
    "UnbalanceSettings",
    "replace_film_coefficients",
]
