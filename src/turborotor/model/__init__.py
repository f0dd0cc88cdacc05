"""Frozen, validated SI inputs of a turbocharger model.

=================  ===========================================================
module             contents
=================  ===========================================================
``materials``      :class:`Material`
``rotor``          :class:`ShaftElement`, :class:`Disk`, :class:`Imbalance`,
                   :class:`Body`
``disk_geometry``  :func:`cylinder_disk`, :func:`cylinder_properties`: a disk's
                   mass and inertias from width, diameters and density
``connections``    :class:`CoefficientTable`, :class:`Connection`,
                   :class:`ConnectionKind`, :class:`StationRef`
``system``         :class:`RotorSystem`, :func:`replace_film_coefficients`
``analysis``       :class:`AnalysisSettings` and the settings of each analysis,
                   :class:`CalibrationParameter`, :class:`CalibrationQuantity`
``lubricant``      :class:`Lubricant` (exponential viscosity law, Cross shear
                   thinning), :class:`InfiniteShearLaw`, the presets
                   :data:`LUBRICANTS` and :func:`~.lubricant.lubricant`
``bearing``        :class:`BearingSystem`, :class:`BearingGeometry`,
                   :class:`ThrustGeometry`, :class:`OperatingConditions`,
                   :class:`BearingModel`
``cavitation``     :class:`Cavitation` models of a film, :class:`CavitationExchange`
``convection``     :class:`ConvectionModel`: film-wall coefficients from
                   plane-channel Nusselt correlations or a fixed value
``grids``          :class:`FilmGrid`, :class:`ThrustGrid`
``thd_settings``   :class:`THDSettings`, :class:`ThermalModel`,
                   :class:`RingGrowth`, :class:`ThrustInlet`
``turbocharger``   :class:`Turbocharger`, :class:`ModelSource`
``ramp``           :class:`TransientRamp` (continuous run-up), :class:`TransientMode`
=================  ===========================================================

Nothing here imports the solvers: the input types of the bearing analysis live
here so that a model (and the file reader) can hold them typed
(``docs/design/layers.md``).
"""

from turborotor.model.analysis import (
    AnalysisSettings,
    BalanceSettings,
    CalibrationParameter,
    CalibrationQuantity,
    CalibrationSettings,
    CampbellSettings,
    FilmForces,
    FreeFreeSettings,
    TransientMethod,
    TransientSettings,
    TransientStart,
    UnbalanceSettings,
)
from turborotor.model.bearing import (
    BearingGeometry,
    BearingModel,
    BearingSystem,
    OperatingConditions,
    RingKind,
    RingSupport,
    ThrustGeometry,
)
from turborotor.model.cavitation import Cavitation, CavitationExchange
from turborotor.model.connections import CoefficientTable, Connection, ConnectionKind, StationRef
from turborotor.model.convection import ConvectionModel
from turborotor.model.disk_geometry import cylinder_disk, cylinder_properties
from turborotor.model.grids import FilmGrid, ThrustGrid
from turborotor.model.lubricant import LUBRICANTS, InfiniteShearLaw, Lubricant
from turborotor.model.materials import Material
from turborotor.model.ramp import TransientMode, TransientRamp
from turborotor.model.rotor import Body, Disk, Imbalance, ShaftElement
from turborotor.model.system import RotorSystem, replace_film_coefficients
from turborotor.model.thd_settings import RingGrowth, THDSettings, ThermalModel, ThrustInlet
from turborotor.model.turbocharger import ModelSource, Turbocharger

__all__ = [
    "LUBRICANTS",
    "AnalysisSettings",
    "BalanceSettings",
    "BearingGeometry",
    "BearingModel",
    "BearingSystem",
    "Body",
    "CalibrationParameter",
    "CalibrationQuantity",
    "CalibrationSettings",
    "CampbellSettings",
    "Cavitation",
    "CavitationExchange",
    "CoefficientTable",
    "Connection",
    "ConnectionKind",
    "ConvectionModel",
    "Disk",
    "FilmForces",
    "FilmGrid",
    "FreeFreeSettings",
    "Imbalance",
    "InfiniteShearLaw",
    "Lubricant",
    "Material",
    "ModelSource",
    "OperatingConditions",
    "RingGrowth",
    "RingKind",
    "RingSupport",
    "RotorSystem",
    "ShaftElement",
    "StationRef",
    "THDSettings",
    "ThermalModel",
    "ThrustGeometry",
    "ThrustGrid",
    "ThrustInlet",
    "TransientMethod",
    "TransientMode",
    "TransientRamp",
    "TransientSettings",
    "TransientStart",
    "Turbocharger",
    "UnbalanceSettings",
    "cylinder_disk",
    "cylinder_properties",
    "replace_film_coefficients",
]
