"""Permissible residual imbalance after ISO 1940-1 (ISO 21940-11).

For a balance quality grade G (the product e Omega, mm/s) the permissible
specific imbalance (eccentricity of the centre of mass) at the maximum service
speed Omega is

.. math::

    e_{lim} = \\frac{G}{\\Omega}, \\qquad U_{lim} = m\\, e_{lim},

for the rotor mass m. When the correction planes (here the wheels) lie outside
the bearings, the standard's allocation to the planes scales it by the ratio of
the bearing span to the distance between the planes:

.. math::

    U_{lim,adj} = U_{lim} \\frac{L_{bearings}}{L_{wheels}} .

References
----------
.. [1] ISO 1940-1:2003, Mechanical vibration -- Balance quality requirements for
   rotors in a constant (rigid) state, Part 1 (now ISO 21940-11:2016).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from turborotor.model._validate import require_positive

__all__ = ["BalanceQuality", "balance_quality"]


@dataclass(frozen=True, slots=True, kw_only=True)
class BalanceQuality:
    """Permissible residual imbalance, SI units.

    Attributes
    ----------
    e_lim : float
        Permissible eccentricity, m.
    U_lim : float
        Permissible residual imbalance of the rotor, kg m.
    U_lim_adjusted : float
        ``U_lim`` scaled by bearing span / wheel span, kg m.
    """

    e_lim: float
    U_lim: float
    U_lim_adjusted: float

    def to_dict(self) -> dict[str, float]:
        """The three values as a dict."""
        return asdict(self)


def balance_quality(
    grade_mm_s: float,
    speed: float,
    rotor_mass: float,
    bearing_span: float,
    wheel_span: float,
) -> BalanceQuality:
    """Permissible residual imbalance for ISO 1940 grade ``G grade_mm_s``.

    Parameters
    ----------
    grade_mm_s : float
        Balance quality grade G, mm/s (e.g. 100 for G100).
    speed : float
        Maximum service speed Omega, rad/s.
    rotor_mass : float
        kg.
    bearing_span, wheel_span : float
        Distance between the bearings and between the correction planes
        (wheels), m.

    Returns
    -------
    BalanceQuality
    """
    for name, value in (
        ("grade_mm_s", grade_mm_s),
        ("speed", speed),
        ("rotor_mass", rotor_mass),
        ("bearing_span", bearing_span),
        ("wheel_span", wheel_span),
    ):
        require_positive(f"balance_quality {name}", value)
    e_lim = grade_mm_s * 1e-3 / speed
    U_lim = rotor_mass * e_lim
    return BalanceQuality(
        e_lim=e_lim, U_lim=U_lim, U_lim_adjusted=U_lim * bearing_span / wheel_span
    )
