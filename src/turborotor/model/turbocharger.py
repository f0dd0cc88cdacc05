"""A whole turbocharger model: structure, analyses asked for, and where it came from."""

from __future__ import annotations

from dataclasses import dataclass, field

from turborotor.model.analysis import AnalysisSettings
from turborotor.model.bearing import BearingModel
from turborotor.model.system import RotorSystem

__all__ = ["ModelSource", "Turbocharger"]


@dataclass(frozen=True, slots=True, kw_only=True)
class ModelSource:
    """The file a model was read from, kept so that results can store it.

    Parameters
    ----------
    path : str
        The path as given to the reader.
    text : str
        The full text of the file.
    """

    path: str
    text: str


@dataclass(frozen=True, slots=True, kw_only=True)
class Turbocharger:
    """A turbocharger model, SI units.

    Parameters
    ----------
    name : str
        Label used in results and figures.
    system : RotorSystem
        Rotor, ring, films, springs and imbalances.
    analysis : AnalysisSettings
        The analyses the model asks for.
    description : str
        Free text from the model file.
    source : ModelSource, optional
        The model file, if the model was read from one.
    bearing : BearingModel, optional
        The bearing system of the thermohydrodynamic analysis (``[bearing]`` of the
        model file); ``None`` while a model has none.
    """

    name: str
    system: RotorSystem
    analysis: AnalysisSettings = field(default_factory=AnalysisSettings)
    description: str = ""
    source: ModelSource | None = None
    bearing: BearingModel | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError("turbocharger name must be a non-empty string")
        if not isinstance(self.system, RotorSystem):
            raise TypeError(f"turbocharger system must be a RotorSystem, got {self.system!r}")
