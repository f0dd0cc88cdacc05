"""Lubricant properties: exponential viscosity-temperature law with Cross shear thinning.

The low-shear viscosity falls exponentially with temperature (spec page 02),

.. math::

    \\mu_0(T) = \\mu_R \\exp\\left[-a (T - T_R)\\right], \\qquad a > 0,

and a polymer-thickened (multigrade) oil thins with the shear rate
:math:`\\dot\\gamma` following the Cross equation [1]_,

.. math::

    \\mu(\\dot\\gamma, T) = \\mu_\\infty + \\frac{\\mu_0(T) - \\mu_\\infty}
                                      {1 + |\\dot\\gamma / \\dot\\gamma_c|},

so that :math:`\\dot\\gamma_c` is the shear rate at which :math:`\\mu` lies halfway
between :math:`\\mu_0` and :math:`\\mu_\\infty`.

Sign convention. This module writes the law with a *positive* coefficient ``a`` for
an oil that thins as it heats. The source's viscosity study (spec page 05, Case C)
writes :math:`\\mu = \\mu_R \\exp[\\alpha (T - T_R)]` with :math:`\\alpha < 0`; its
values convert as ``a = -alpha`` (Case C's -0.014 1/degC becomes a = 0.014 1/degC).

Temperatures are in degC, everything else SI.

References
----------
.. [1] M. M. Cross, "Rheology of non-Newtonian fluids: a new flow equation for
   pseudoplastic systems", J. Colloid Sci. 20 (1965) 417-437.
.. [2] S. Bair, "High Pressure Rheology for Quantitative Elastohydrodynamics",
   2nd ed., Elsevier (2019) (shear thinning of polymer-thickened oils: the
   second Newtonian plateau is the solvent (base-oil) viscosity, which follows the
   temperature of the solution).
"""

from __future__ import annotations

import enum
import math
import types
from dataclasses import dataclass
from typing import Any

import numpy as np

from turborotor.model._validate import require_nonnegative, require_positive

__all__ = [
    "DEFAULT_INFINITE_SHEAR_RATIO",
    "LUBRICANTS",
    "LUBRICANT_DIMENSIONS",
    "InfiniteShearLaw",
    "Lubricant",
    "lubricant",
]

#: mu_inf / mu_0 used by the presets whose source gives no mu_inf (all of them).
#: An assumption, not a published value: polymer-thickened multigrade oils lose a
#: few tens of per cent of their low-shear viscosity at high shear (the second
#: Newtonian plateau is close to the base-oil viscosity, [2]_); 0.7 stands for a
#: 30 % temporary viscosity loss. Vary it (``dataclasses.replace``) to show its
#: effect, as spec page 05 (Case C) asks.
DEFAULT_INFINITE_SHEAR_RATIO = 0.7


class InfiniteShearLaw(enum.Enum):
    """How the infinite-shear viscosity mu_inf depends on temperature.

    ``SCALED`` (default): mu_inf follows the same exponential law as mu_0, so the
    ratio mu_inf/mu_0 is the same at every temperature; the Cross law then stays
    shear *thinning* at any temperature (the plateau is the base oil, which thins
    with temperature as the solution does [2]_).
    ``CONSTANT``: mu_inf is a fixed number, the literal form of spec page 02. Where
    mu_0(T) falls below mu_inf (hot oil) this form makes the oil shear-thicken.
    """

    SCALED = "scaled"
    CONSTANT = "constant"


#: field -> dimension of :func:`turborotor.units.parse_quantity`, for readers of
#: model files and for :meth:`Lubricant.from_text`.
LUBRICANT_DIMENSIONS: types.MappingProxyType[str, str] = types.MappingProxyType(
    {
        "density": "density",
        "specific_heat": "specific_heat",
        "conductivity": "conductivity",
        "reference_viscosity": "viscosity",
        "reference_temperature": "temperature",
        "viscosity_coefficient": "expansion",  # 1/K: a per temperature difference
        "infinite_shear_viscosity": "viscosity",
        "critical_shear_rate": "shear_rate",
        "flash_point": "temperature",
    }
)


@dataclass(frozen=True, slots=True, kw_only=True)
class Lubricant:
    """An oil, SI units and degC.

    Parameters
    ----------
    name : str
        Label in results and error messages.
    density : float
        rho, kg/m^3.
    specific_heat : float
        c_p (the spec's C_v), J/(kg K).
    conductivity : float
        kappa, W/(m K).
    reference_viscosity : float
        mu_R, the low-shear viscosity at ``reference_temperature``, Pa s.
    reference_temperature : float
        T_R, degC.
    viscosity_coefficient : float
        a >= 0 in mu_0 = mu_R exp(-a (T - T_R)), 1/K (a > 0: thins as it heats).
        A source that writes exp(alpha (T - T_R)) with alpha < 0 gives a = -alpha.
    infinite_shear_viscosity : float or None
        mu_inf of the Cross law at ``reference_temperature``, Pa s, below mu_R;
        needed when ``critical_shear_rate`` is given (ignored otherwise).
    critical_shear_rate : float or None
        gamma_c of the Cross law, 1/s; ``None`` for a Newtonian oil.
    infinite_shear_law : InfiniteShearLaw
        Temperature dependence of mu_inf.
    flash_point : float or None
        degC, for warnings on film temperatures.
    description : str
        Source of the data and any assumption made.
    """

    name: str
    density: float
    specific_heat: float
    conductivity: float
    reference_viscosity: float
    reference_temperature: float
    viscosity_coefficient: float
    infinite_shear_viscosity: float | None = None
    critical_shear_rate: float | None = None
    infinite_shear_law: InfiniteShearLaw = InfiniteShearLaw.SCALED
    flash_point: float | None = None
    description: str = ""

    def __post_init__(self) -> None:
        who = f"lubricant {self.name!r}"
        require_positive(f"{who}: density", self.density)
        require_positive(f"{who}: specific_heat", self.specific_heat)
        require_positive(f"{who}: conductivity", self.conductivity)
        require_positive(f"{who}: reference_viscosity", self.reference_viscosity)
        if not (isinstance(self.reference_temperature, int | float)) or not math.isfinite(
            self.reference_temperature
        ):
            raise ValueError(f"{who}: reference_temperature must be a finite number (degC)")
        if isinstance(self.viscosity_coefficient, int | float) and self.viscosity_coefficient < 0:
            raise ValueError(
                f"{who}: viscosity_coefficient must be >= 0 (mu falls as T rises), got "
                f"{self.viscosity_coefficient!r}; a source that writes mu_R exp(alpha (T - T_R)) "
                f"with alpha < 0 gives viscosity_coefficient = -alpha"
            )
        require_nonnegative(f"{who}: viscosity_coefficient", self.viscosity_coefficient)
        if not isinstance(self.infinite_shear_law, InfiniteShearLaw):
            raise ValueError(f"{who}: infinite_shear_law must be an InfiniteShearLaw")
        if self.critical_shear_rate is not None:
            require_positive(f"{who}: critical_shear_rate", self.critical_shear_rate)
            if self.infinite_shear_viscosity is None:
                raise ValueError(
                    f"{who}: critical_shear_rate is given, so infinite_shear_viscosity (mu_inf "
                    f"of the Cross law) is needed too"
                )
        if self.infinite_shear_viscosity is not None:
            require_nonnegative(f"{who}: infinite_shear_viscosity", self.infinite_shear_viscosity)
            if self.infinite_shear_viscosity >= self.reference_viscosity:
                raise ValueError(
                    f"{who}: infinite_shear_viscosity ({self.infinite_shear_viscosity:g} Pa s) "
                    f"must be below reference_viscosity ({self.reference_viscosity:g} Pa s)"
                )
        if self.flash_point is not None and not math.isfinite(self.flash_point):
            raise ValueError(f"{who}: flash_point must be a finite number (degC) or None")

    @property
    def is_newtonian(self) -> bool:
        """True when the oil has no shear thinning (``critical_shear_rate is None``)."""
        return self.critical_shear_rate is None

    def low_shear_viscosity(self, temperature: Any) -> Any:
        """mu_0(T) = mu_R exp(-a (T - T_R)), Pa s; ``temperature`` in degC, any shape."""
        t = np.asarray(temperature, dtype=float)
        mu = self.reference_viscosity * np.exp(
            -self.viscosity_coefficient * (t - self.reference_temperature)
        )
        return float(mu) if mu.ndim == 0 else mu

    def viscosity(self, temperature: Any, shear_rate: Any = 0.0) -> Any:
        """Viscosity mu(gamma, T), Pa s.

        Parameters
        ----------
        temperature : float or array_like
            degC.
        shear_rate : float or array_like
            gamma, 1/s (the spec takes gamma = U / c); broadcast with ``temperature``.

        Returns
        -------
        float or ndarray
            The Cross law of the module docstring (mu_0 for a Newtonian oil);
            a float when both inputs are scalars.
        """
        t = np.asarray(temperature, dtype=float)
        gamma = np.asarray(shear_rate, dtype=float)
        thinning = np.exp(-self.viscosity_coefficient * (t - self.reference_temperature))
        mu_0 = self.reference_viscosity * thinning
        if self.critical_shear_rate is None:
            mu = np.broadcast_to(mu_0, np.broadcast_shapes(t.shape, gamma.shape)).copy()
        else:
            mu_inf = self.infinite_shear_viscosity
            if self.infinite_shear_law is InfiniteShearLaw.SCALED:
                mu_inf = mu_inf * thinning
            mu = mu_inf + (mu_0 - mu_inf) / (1.0 + np.abs(gamma / self.critical_shear_rate))
        return float(mu) if mu.ndim == 0 else mu

    @property
    def kernel_parameters(self) -> tuple[float, float, float, float, float, bool]:
        """Arguments of the compiled law after temperature and shear rate
        (:func:`turborotor.bearing.film.viscosity.cross_viscosity`).

        ``(mu_R, T_R, a, mu_inf, gamma_c, scaled)`` with ``gamma_c = 0`` for a
        Newtonian oil, so that numba kernels need no optional values.
        """
        return (
            float(self.reference_viscosity),
            float(self.reference_temperature),
            float(self.viscosity_coefficient),
            float(self.infinite_shear_viscosity or 0.0),
            float(self.critical_shear_rate or 0.0),
            self.infinite_shear_law is InfiniteShearLaw.SCALED,
        )

    @classmethod
    def from_text(cls, **fields: Any) -> Lubricant:
        """Build a lubricant from quantities written with units (``"6.39 cP"``).

        Fields listed in :data:`LUBRICANT_DIMENSIONS` are parsed with
        :func:`turborotor.units.parse_quantity`; the others pass unchanged.
        """
        from turborotor.units import parse_quantity

        parsed = {
            key: (
                parse_quantity(value, LUBRICANT_DIMENSIONS[key])
                if key in LUBRICANT_DIMENSIONS and value is not None
                else value
            )
            for key, value in fields.items()
        }
        return cls(**parsed)


def _case_c(name: str, cp: float, coefficient: float, gamma_c: float, note: str) -> Lubricant:
    """A Case C oil (spec page 05): viscosity and Cross gamma_c at 120 degC."""
    mu_r = cp * 1e-3
    return Lubricant(
        name=name,
        # Case C publishes no density, specific heat, conductivity or flash point:
        # assumed those of the SAE 10W30 of Case A (an input of each preset).
        density=875.0,
        specific_heat=1901.0,
        conductivity=0.12,
        reference_viscosity=mu_r,
        reference_temperature=120.0,
        viscosity_coefficient=-coefficient,  # the source's alpha < 0 convention
        infinite_shear_viscosity=DEFAULT_INFINITE_SHEAR_RATIO * mu_r,
        critical_shear_rate=gamma_c,
        flash_point=None,
        description=(
            f"SAE {name}, spec page 05 Case C (viscosity study): {cp} cP at 120 degC, "
            f"source coefficient {coefficient} 1/degC (a = {-coefficient}), gamma_c = "
            f"{gamma_c:g} 1/s. Assumed: thermal properties of Case A's 10W30; mu_inf = "
            f"{DEFAULT_INFINITE_SHEAR_RATIO} mu_0 (not published).{note}"
        ),
    )


def _presets() -> dict[str, Lubricant]:
    oils = [
        _case_c(
            "5W10",
            1.4,
            -0.011,
            1.0,
            " WARNING: gamma_c = 1 1/s is kept as published; it makes the oil fully "
            "shear-thinned (mu = mu_inf) at any bearing speed, so results with this oil "
            "depend on the assumed mu_inf.",
        ),
        _case_c("10W30", 6.4, -0.014, 1.58e5, ""),
        _case_c("10W40", 11.8, -0.018, 4.17e5, ""),
        Lubricant(
            name="10W30 THD",
            density=875.0,
            specific_heat=1901.0,
            conductivity=0.12,
            reference_viscosity=6.39e-3,
            reference_temperature=120.0,
            viscosity_coefficient=0.03,
            flash_point=230.0,
            description=(
                "SAE 10W30 of spec page 05 Case A (the THD chapter): 6.39 cP at 120 degC, "
                "a = 0.03 1/degC, flash point about 230 degC. Case A publishes no Cross "
                "parameters, so this preset is Newtonian; Case C's 10W30 gives gamma_c."
            ),
        ),
    ]
    return {oil.name: oil for oil in oils}


#: The lubricants of spec page 05 by name: ``"5W10"``, ``"10W30"``, ``"10W40"``
#: (Case C) and ``"10W30 THD"`` (Case A).
LUBRICANTS: types.MappingProxyType[str, Lubricant] = types.MappingProxyType(_presets())


def _normalise(name: str) -> str:
    text = " ".join(name.upper().replace("-", "").split())
    return text.removeprefix("SAE ").strip()


def lubricant(name: str) -> Lubricant:
    """The preset lubricant called ``name`` (case, an ``SAE`` prefix and a hyphen ignored).

    Raises
    ------
    ValueError
        If no preset has that name; the message lists the names.
    """
    wanted = _normalise(name) if isinstance(name, str) else None
    for key, oil in LUBRICANTS.items():
        if _normalise(key) == wanted:
            return oil
    raise ValueError(
        f"unknown lubricant {name!r}; the presets are: {', '.join(repr(k) for k in LUBRICANTS)}"
    )
