"""Materials of shaft, wheels, ring and casing."""

from __future__ import annotations

from dataclasses import dataclass

from turborotor.model._validate import require_positive

__all__ = ["Material"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Material:
    """An isotropic material, SI units.

    Parameters
    ----------
    name : str
        Label used in results and error messages.
    density : float
        Mass density rho, kg/m^3.
    young_modulus : float
        Young's modulus E, Pa.
    shear_modulus : float, optional
        Shear modulus G, Pa. Defaults to ``E / (2 (1 + poisson_ratio))``.
    poisson_ratio : float
        Used only when ``shear_modulus`` is not given.
    conductivity, expansion, specific_heat : float, optional
        Thermal conductivity (W/(m K)), linear expansion coefficient (1/K) and
        specific heat (J/(kg K)); needed by the bearing thermal model only.
    """

    name: str
    density: float
    young_modulus: float = 0.0
    shear_modulus: float | None = None
    poisson_ratio: float = 0.3
    conductivity: float | None = None
    expansion: float | None = None
    specific_heat: float | None = None

    def __post_init__(self) -> None:
        require_positive(f"material {self.name!r}: density", self.density)
        if self.young_modulus < 0:
            raise ValueError(f"material {self.name!r}: young_modulus must be >= 0")
        if not -1.0 < self.poisson_ratio < 0.5:
            raise ValueError(f"material {self.name!r}: poisson_ratio must lie in (-1, 0.5)")
        if self.shear_modulus is not None:
            require_positive(f"material {self.name!r}: shear_modulus", self.shear_modulus)

    @property
    def G(self) -> float:
        """Shear modulus, Pa."""
        if self.shear_modulus is not None:
            return self.shear_modulus
        return self.young_modulus / (2.0 * (1.0 + self.poisson_ratio))
