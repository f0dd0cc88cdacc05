"""The compiled viscosity law of the film kernels.

:func:`cross_viscosity` is the scalar form of :meth:`Lubricant.viscosity
<turborotor.model.lubricant.Lubricant.viscosity>` (exponential temperature law with
Cross shear thinning) for numba kernels, which take the oil as the plain numbers of
:attr:`Lubricant.kernel_parameters <turborotor.model.lubricant.Lubricant.kernel_parameters>`.
"""

from __future__ import annotations

import math

import numba

__all__ = ["cross_viscosity"]


@numba.njit(cache=True)
def cross_viscosity(
    temperature: float,
    shear_rate: float,
    reference_viscosity: float,
    reference_temperature: float,
    viscosity_coefficient: float,
    infinite_shear_viscosity: float,
    critical_shear_rate: float,
    scaled: bool,
) -> float:
    """Viscosity of one point, Pa s: the compiled scalar form for numba kernels.

    Same law as :meth:`Lubricant.viscosity`; the arguments are those of
    :attr:`Lubricant.kernel_parameters` after ``temperature`` and ``shear_rate``.
    ``critical_shear_rate <= 0`` means a Newtonian oil.
    """
    thinning = math.exp(-viscosity_coefficient * (temperature - reference_temperature))
    mu_0 = reference_viscosity * thinning
    if critical_shear_rate <= 0.0:
        return mu_0
    mu_inf = infinite_shear_viscosity * thinning if scaled else infinite_shear_viscosity
    return mu_inf + (mu_0 - mu_inf) / (1.0 + abs(shear_rate / critical_shear_rate))
