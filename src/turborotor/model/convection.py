"""Heat transfer coefficients between a thin oil film and its two walls.

A bearing film is a narrow channel of height h between two walls, so its
convection coefficient is taken from channel-flow Nusselt correlations based on
the hydraulic diameter of a plane channel, :math:`D_h = 2h` (spec page 02 asks
for published thin-film correlations that a user can override):

.. math::

    H = \\frac{\\mathrm{Nu}\\,\\kappa}{D_h} = \\frac{\\mathrm{Nu}\\,\\kappa}{2 h},
    \\qquad
    \\mathrm{Re}_{D_h} = \\frac{\\rho\\,U\\,D_h}{\\mu} = 2\\,\\mathrm{Re},
    \\qquad
    \\mathrm{Re} = \\frac{\\rho\\,U\\,h}{\\mu}, \\quad
    \\mathrm{Pr} = \\frac{c_p\\,\\mu}{\\kappa},

where U is the mean (bulk) velocity of the film and H is the coefficient of
each wall, the heat flux at a wall being :math:`H (T_{wall} - T)` with T the
film's bulk temperature.

- Laminar (:math:`\\mathrm{Re}_{D_h} \\le` ``transition_start``): the fully
  developed Nusselt number of a plane channel with both walls heated, 7.541 for
  walls at uniform temperature and 8.235 for uniform heat flux [1]_.
- Turbulent (:math:`\\mathrm{Re}_{D_h} \\ge` ``transition_end``): Gnielinski [2]_
  with the Petukhov friction factor,

  .. math::

      \\mathrm{Nu} = \\frac{(f/8)(\\mathrm{Re}_{D_h} - 1000)\\,\\mathrm{Pr}}
                          {1 + 12.7 \\sqrt{f/8}\\,(\\mathrm{Pr}^{2/3} - 1)},
      \\qquad f = (0.790 \\ln \\mathrm{Re}_{D_h} - 1.64)^{-2},

  or Dittus-Boelter [3]_, :math:`\\mathrm{Nu} = 0.023\\,\\mathrm{Re}_{D_h}^{0.8}
  \\mathrm{Pr}^{0.4}` (the exponent of a heated fluid: dissipation heats the oil).
- In between, Nu is interpolated linearly in :math:`\\mathrm{Re}_{D_h}` between the
  laminar value and the turbulent value at ``transition_end``, as Gnielinski [4]_
  proposes for the transition range (2300 to 10^4), so that Nu is continuous and
  increases monotonically with Re.

The laminar value is that of a pressure-driven (Poiseuille) channel; a
shear-driven (Couette) film has a different velocity profile, so the constant is
an approximation for bearing films, which are laminar at the spec's operating
points (Re = rho U h / mu of order 100). That is why the coefficient can be
overridden by a fixed value.

References
----------
.. [1] R. K. Shah and A. L. London, "Laminar Flow Forced Convection in Ducts",
   Academic Press (1978) (parallel plates: Nu_T = 7.541, Nu_H = 8.235).
.. [2] V. Gnielinski, "New equations for heat and mass transfer in turbulent pipe
   and channel flow", Int. Chem. Eng. 16 (1976) 359-368.
.. [3] F. W. Dittus and L. M. K. Boelter, Univ. Calif. Publ. Eng. 2 (1930) 443;
   see R. H. S. Winterton, Int. J. Heat Mass Transfer 41 (1998) 809-810.
.. [4] V. Gnielinski, "On heat transfer in tubes", Int. J. Heat Mass Transfer 63
   (2013) 134-140.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from turborotor.model._validate import require_positive

__all__ = [
    "ConvectionModel",
    "LaminarWallCondition",
    "TurbulentCorrelation",
    "nusselt_dittus_boelter",
    "nusselt_gnielinski",
    "prandtl_number",
    "reynolds_number",
]


class LaminarWallCondition(enum.Enum):
    """Thermal condition of the walls that selects the laminar Nusselt number [1]_."""

    UNIFORM_TEMPERATURE = 7.541
    UNIFORM_HEAT_FLUX = 8.235


class TurbulentCorrelation(enum.Enum):
    """Turbulent channel-flow correlation above the transition."""

    GNIELINSKI = "gnielinski"
    DITTUS_BOELTER = "dittus_boelter"


def reynolds_number(density: Any, speed: Any, thickness: Any, viscosity: Any) -> Any:
    """Film Reynolds number Re = rho U h / mu (spec page 02), any broadcastable shapes."""
    return np.asarray(density) * np.abs(speed) * np.asarray(thickness) / np.asarray(viscosity)


def prandtl_number(specific_heat: Any, viscosity: Any, conductivity: Any) -> Any:
    """Prandtl number Pr = c_p mu / kappa, any broadcastable shapes."""
    return np.asarray(specific_heat) * np.asarray(viscosity) / np.asarray(conductivity)


def nusselt_gnielinski(re_dh: Any, pr: Any) -> np.ndarray:
    """Gnielinski's turbulent Nusselt number [2]_ on D_h (valid 3e3 <= Re_Dh <= 5e6)."""
    re_dh = np.asarray(re_dh, dtype=float)
    pr = np.asarray(pr, dtype=float)
    f8 = 0.125 / (0.790 * np.log(re_dh) - 1.64) ** 2
    return f8 * (re_dh - 1000.0) * pr / (1.0 + 12.7 * np.sqrt(f8) * (pr ** (2.0 / 3.0) - 1.0))


def nusselt_dittus_boelter(re_dh: Any, pr: Any) -> np.ndarray:
    """Dittus-Boelter turbulent Nusselt number [3]_ on D_h, fluid being heated."""
    return 0.023 * np.asarray(re_dh, dtype=float) ** 0.8 * np.asarray(pr, dtype=float) ** 0.4


@dataclass(frozen=True, slots=True, kw_only=True)
class ConvectionModel:
    """Film-to-wall convection coefficients (module docstring for the equations).

    Parameters
    ----------
    laminar : LaminarWallCondition
        Selects the laminar plane-channel Nusselt number.
    turbulent : TurbulentCorrelation
        Correlation above ``transition_end``.
    transition_start, transition_end : float
        Re_Dh = 2 Re (hydraulic diameter 2h) where the laminar value ends and the
        turbulent correlation takes over; Nu is linear in Re_Dh in between [4]_.
    fixed_coefficient : float or None
        If given, H in W/(m^2 K) for every cell and both walls, replacing the
        correlations (a user override).
    """

    laminar: LaminarWallCondition = LaminarWallCondition.UNIFORM_TEMPERATURE
    turbulent: TurbulentCorrelation = TurbulentCorrelation.GNIELINSKI
    transition_start: float = 2300.0
    transition_end: float = 1.0e4
    fixed_coefficient: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.laminar, LaminarWallCondition):
            raise ValueError("convection: laminar must be a LaminarWallCondition")
        if not isinstance(self.turbulent, TurbulentCorrelation):
            raise ValueError("convection: turbulent must be a TurbulentCorrelation")
        require_positive("convection: transition_start", self.transition_start)
        require_positive("convection: transition_end", self.transition_end)
        if self.transition_end <= self.transition_start:
            raise ValueError(
                f"convection: transition_end ({self.transition_end:g}) must exceed "
                f"transition_start ({self.transition_start:g})"
            )
        if self.turbulent is TurbulentCorrelation.GNIELINSKI and self.transition_end < 3000.0:
            raise ValueError(
                f"convection: transition_end ({self.transition_end:g}) lies below 3000, the "
                f"lower limit of Gnielinski's correlation"
            )
        if self.fixed_coefficient is not None and not (
            isinstance(self.fixed_coefficient, int | float)
            and math.isfinite(self.fixed_coefficient)
            and self.fixed_coefficient >= 0
        ):
            raise ValueError(
                f"convection: fixed_coefficient must be a non-negative number (W/(m^2 K)) or "
                f"None, got {self.fixed_coefficient!r}"
            )

    def _turbulent_nusselt(self, re_dh: Any, pr: Any) -> np.ndarray:
        if self.turbulent is TurbulentCorrelation.GNIELINSKI:
            return nusselt_gnielinski(re_dh, pr)
        return nusselt_dittus_boelter(re_dh, pr)

    def nusselt(self, re: Any, pr: Any) -> np.ndarray:
        """Nusselt number on D_h = 2h at film Reynolds number ``re`` (on h) and ``pr``.

        Ignores ``fixed_coefficient``. Shapes broadcast.
        """
        re_dh = 2.0 * np.abs(np.asarray(re, dtype=float))
        pr = np.asarray(pr, dtype=float)
        re_dh, pr = np.broadcast_arrays(re_dh, pr)
        nu = np.full(re_dh.shape, self.laminar.value)
        turbulent = re_dh >= self.transition_end
        nu[turbulent] = self._turbulent_nusselt(re_dh[turbulent], pr[turbulent])
        blend = (re_dh > self.transition_start) & ~turbulent
        if np.any(blend):
            weight = (re_dh[blend] - self.transition_start) / (
                self.transition_end - self.transition_start
            )
            nu_end = self._turbulent_nusselt(self.transition_end, pr[blend])
            nu[blend] = (1.0 - weight) * self.laminar.value + weight * nu_end
        return nu

    def coefficient(self, re: Any, pr: Any, thickness: Any, conductivity: float) -> np.ndarray:
        """Convection coefficient H of each wall, W/(m^2 K).

        Parameters
        ----------
        re, pr : array_like
            Film Reynolds number on h (:func:`reynolds_number`) and Prandtl number.
        thickness : array_like
            Film thickness h, m (> 0).
        conductivity : float
            Oil conductivity kappa, W/(m K).

        Returns
        -------
        ndarray
            ``Nu kappa / (2 h)`` broadcast over the inputs, or ``fixed_coefficient``.
        """
        h = np.asarray(thickness, dtype=float)
        shape = np.broadcast_shapes(np.shape(re), np.shape(pr), h.shape)
        if self.fixed_coefficient is not None:
            return np.full(shape, float(self.fixed_coefficient))
        return np.broadcast_to(self.nusselt(re, pr) * conductivity / (2.0 * h), shape).copy()
