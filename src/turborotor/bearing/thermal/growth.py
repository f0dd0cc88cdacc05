r"""Operating clearances of the films from the cold clearances and the part temperatures.

Every radius grows freely and linearly with the temperature of the surface it
bounds (spec page 02, "Film thickness"):

.. math::

    R(T) = R\,\bigl(1 + \alpha\,(T - T_{ref})\bigr),

so that a radial clearance between an outer part (bore radius :math:`R_{out}`) and
an inner part (outside radius :math:`R_{in}`) becomes

.. math::

    c = c_0 + R_{out}\,\alpha_{out}\,(T_{out} - T_{ref})
            - R_{in}\,\alpha_{in}\,(T_{in} - T_{ref}).

For the two films of a (semi) floating ring bearing:

.. math::

    c_i &= c_{i0} + R_i\,\alpha_R\,(T_{Ri} - T_{ref}) - R_S\,\alpha_S\,(T_S - T_{ref}),\\
    c_o &= c_{o0} + R_C\,\alpha_C\,(T_C - T_{ref}) - R_o\,\alpha_R\,(T_{Ro} - T_{ref}),

with :math:`c_0` the cold clearances at the reference temperature
:math:`T_{ref}` (20 degC in the source), :math:`R` the cold radii, :math:`\alpha`
the linear expansion coefficients, and :math:`T_{Ri}`, :math:`T_{Ro}` the
temperatures of the ring bore and outside (fields over theta and z, or means).

Assumptions
-----------
* Free thermal expansion of each radius at its own surface temperature: no
  thermal stress, no constraint between the parts, no elastic (pressure or
  centrifugal) deformation. This is the source's model.
* A ring whose temperature varies through its wall is, as an elastic body,
  not free to grow each radius with its own surface temperature: a thin free
  annulus in plane stress with an axisymmetric profile :math:`T(r)` grows at
  both radii as if it were uniformly at the area mean
  :math:`\bar T = \int T r\,dr / \int r\,dr` [1]_. Passing that mean for both
  :math:`T_{Ri}` and :math:`T_{Ro}` gives this thermoelastic estimate; passing
  the local surface temperatures gives the source's model.
* Temperatures in degC (only differences enter).

References
----------
.. [1] S. P. Timoshenko and J. N. Goodier, *Theory of Elasticity*, 3rd ed.,
   McGraw-Hill, 1970, section 150 (thermal stresses in a thin circular disk).

Examples
--------
Case A (spec page 05): shaft radius 3 mm (steel, 1.24e-5 1/degC), ring bore
3.0075 mm and outside 5.46 mm (brass, 1.80e-5 1/degC), casing bore 5.5 mm (cast
iron, 1.25e-5 1/degC), cold clearances 7.5 and 40 um at 20 degC; shaft at
213 degC (TB) and 195 degC (CB), casing at 120 degC. The ring temperature is an
output of the THD analysis; with the whole ring at the supply temperature,
120 degC (the coolest it can be, being heated by its films), the hot shaft
closes the inner clearance by a quarter at the TB:

>>> c_tb = inner_clearance(7.5e-6, shaft_radius=3e-3, shaft_expansion=1.24e-5,
...     shaft_temperature=213.0, ring_bore_radius=3.0075e-3, ring_expansion=1.8e-5,
...     ring_bore_temperature=120.0, reference_temperature=20.0)
>>> print(f"{c_tb * 1e6:.3f} um")
5.734 um
>>> c_cb = inner_clearance(7.5e-6, shaft_radius=3e-3, shaft_expansion=1.24e-5,
...     shaft_temperature=195.0, ring_bore_radius=3.0075e-3, ring_expansion=1.8e-5,
...     ring_bore_temperature=120.0, reference_temperature=20.0)
>>> print(f"{c_cb * 1e6:.3f} um")
6.404 um
>>> c_o = outer_clearance(40e-6, ring_outer_radius=5.46e-3, ring_expansion=1.8e-5,
...     ring_outer_temperature=120.0, casing_radius=5.5e-3, casing_expansion=1.25e-5,
...     casing_temperature=120.0, reference_temperature=20.0)
>>> print(f"{c_o * 1e6:.3f} um")
37.047 um

Brass grows faster than steel, so a ring bore hotter than
:math:`T_{ref} + R_S \alpha_S (T_S - T_{ref}) / (R_i \alpha_R)` opens the inner
clearance instead; at the TB that break-even bore temperature is

>>> print(f"{20.0 + 3e-3 * 1.24e-5 * (213.0 - 20.0) / (3.0075e-3 * 1.8e-5):.1f} degC")
152.6 degC
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from turborotor.model._validate import require_positive

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from turborotor.model.bearing import BearingSystem

__all__ = [
    "ClearanceClosedError",
    "OperatingClearances",
    "grown_radius",
    "inner_clearance",
    "operating_clearances",
    "outer_clearance",
    "radial_clearance",
]


class ClearanceClosedError(ValueError):
    """A film clearance that thermal growth closes (c <= 0)."""


def _finite(name: str, value) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def _result(arr: np.ndarray) -> float | np.ndarray:
    return float(arr) if arr.ndim == 0 else arr


def grown_radius(
    radius: float, expansion: float, temperature: ArrayLike, *, reference_temperature: float
) -> float | np.ndarray:
    r"""A radius after free linear thermal expansion, m.

    .. math:: R(T) = R\,(1 + \alpha\,(T - T_{ref}))

    Parameters
    ----------
    radius : float
        Radius at ``reference_temperature``, m.
    expansion : float
        Linear expansion coefficient alpha, 1/K.
    temperature : float or array_like
        Temperature of the surface, degC.
    reference_temperature : float
        Temperature at which ``radius`` is given, degC.
    """
    require_positive("radius", radius)
    _finite("expansion", expansion)
    dt = _finite("temperature", temperature) - _finite(
        "reference_temperature", reference_temperature
    )
    return _result(radius * (1.0 + expansion * dt))


def radial_clearance(
    cold_clearance: float,
    *,
    outer_radius: float,
    outer_expansion: float,
    outer_temperature: ArrayLike,
    inner_radius: float,
    inner_expansion: float,
    inner_temperature: ArrayLike,
    reference_temperature: float,
    name: str = "clearance",
) -> float | np.ndarray:
    r"""Operating radial clearance between a bore and the part inside it, m.

    .. math::

        c = c_0 + R_{out}\,\alpha_{out}\,(T_{out} - T_{ref})
                - R_{in}\,\alpha_{in}\,(T_{in} - T_{ref})

    Parameters
    ----------
    cold_clearance : float
        c_0 at ``reference_temperature``, m, > 0.
    outer_radius, outer_expansion, outer_temperature
        The bore (outer part): cold radius (m), alpha (1/K), temperature (degC,
        scalar or field).
    inner_radius, inner_expansion, inner_temperature
        The part inside: cold outside radius, alpha, temperature.
    reference_temperature : float
        degC.
    name : str
        Used in the error message (``"inner clearance"``, ...).

    Returns
    -------
    float or ndarray
        c, broadcast over the temperature fields.

    Raises
    ------
    ClearanceClosedError
        If the clearance is <= 0 anywhere: the parts would touch, and no film
        model applies.
    """
    require_positive(f"{name}: cold clearance", cold_clearance)
    require_positive(f"{name}: outer_radius", outer_radius)
    require_positive(f"{name}: inner_radius", inner_radius)
    t_ref = _finite(f"{name}: reference_temperature", reference_temperature)
    t_out = _finite(f"{name}: outer_temperature", outer_temperature)
    t_in = _finite(f"{name}: inner_temperature", inner_temperature)
    grow_out = outer_radius * _finite(f"{name}: outer_expansion", outer_expansion) * (t_out - t_ref)
    grow_in = inner_radius * _finite(f"{name}: inner_expansion", inner_expansion) * (t_in - t_ref)
    c = cold_clearance + grow_out - grow_in
    if np.any(c <= 0.0):
        c, g_out, t_out, g_in, t_in = np.broadcast_arrays(c, grow_out, t_out, grow_in, t_in)
        k = np.unravel_index(int(np.argmin(c)), c.shape)
        where = f" (smallest at index {tuple(int(i) for i in k)})" if c.ndim else ""
        raise ClearanceClosedError(
            f"{name} closes: {c[k] * 1e6:.3f} um{where}; cold {cold_clearance * 1e6:.3f} um, "
            f"the bore grows {g_out[k] * 1e6:.3f} um at {t_out[k]:.1f} degC and the part "
            f"inside it {g_in[k] * 1e6:.3f} um at {t_in[k]:.1f} degC"
        )
    return _result(c)


def inner_clearance(
    cold_clearance: float,
    *,
    shaft_radius: float,
    shaft_expansion: float,
    shaft_temperature: ArrayLike,
    ring_bore_radius: float,
    ring_expansion: float,
    ring_bore_temperature: ArrayLike,
    reference_temperature: float,
) -> float | np.ndarray:
    r"""Operating inner-film clearance c_i, m.

    .. math::

        c_i = c_{i0} + R_i\,\alpha_R\,(T_{Ri} - T_{ref}) - R_S\,\alpha_S\,(T_S - T_{ref})

    ``ring_bore_temperature`` may be the bore field T_Ri(theta, z) of the ring
    conduction (then c_i is a field too) or a mean. Raises
    :class:`ClearanceClosedError` where c_i <= 0 (see :func:`radial_clearance`).
    """
    return radial_clearance(
        cold_clearance,
        outer_radius=ring_bore_radius,
        outer_expansion=ring_expansion,
        outer_temperature=ring_bore_temperature,
        inner_radius=shaft_radius,
        inner_expansion=shaft_expansion,
        inner_temperature=shaft_temperature,
        reference_temperature=reference_temperature,
        name="inner clearance",
    )


def outer_clearance(
    cold_clearance: float,
    *,
    ring_outer_radius: float,
    ring_expansion: float,
    ring_outer_temperature: ArrayLike,
    casing_radius: float,
    casing_expansion: float,
    casing_temperature: ArrayLike,
    reference_temperature: float,
) -> float | np.ndarray:
    r"""Operating outer-film clearance c_o, m.

    .. math::

        c_o = c_{o0} + R_C\,\alpha_C\,(T_C - T_{ref}) - R_o\,\alpha_R\,(T_{Ro} - T_{ref})

    ``ring_outer_temperature`` may be the outside field T_Ro(theta, z) or a
    mean. Raises :class:`ClearanceClosedError` where c_o <= 0.
    """
    return radial_clearance(
        cold_clearance,
        outer_radius=casing_radius,
        outer_expansion=casing_expansion,
        outer_temperature=casing_temperature,
        inner_radius=ring_outer_radius,
        inner_expansion=ring_expansion,
        inner_temperature=ring_outer_temperature,
        reference_temperature=reference_temperature,
        name="outer clearance",
    )


@dataclass(frozen=True, slots=True, kw_only=True)
class OperatingClearances:
    """Inner and outer film clearances at operating temperatures, m (scalars or fields)."""

    inner: float | np.ndarray
    outer: float | np.ndarray


def operating_clearances(
    system: BearingSystem,
    *,
    shaft_temperature: ArrayLike,
    ring_bore_temperature: ArrayLike,
    ring_outer_temperature: ArrayLike,
    casing_temperature: ArrayLike,
) -> OperatingClearances:
    """Both clearances of a bearing system from its cold geometry and materials.

    Radii, cold clearances, expansion coefficients and the reference temperature
    come from ``system``; the temperatures (degC, scalars or fields) are those of
    one bearing.
    """
    # BearingSystem has checked that every material carries an expansion coefficient
    alpha_s, alpha_r, alpha_c = (m.expansion for m in (system.shaft, system.ring, system.casing))
    t_ref = system.reference_temperature
    return OperatingClearances(
        inner=inner_clearance(
            system.inner_clearance,
            shaft_radius=0.5 * system.shaft_diameter,
            shaft_expansion=alpha_s,
            shaft_temperature=shaft_temperature,
            ring_bore_radius=0.5 * system.ring_bore,
            ring_expansion=alpha_r,
            ring_bore_temperature=ring_bore_temperature,
            reference_temperature=t_ref,
        ),
        outer=outer_clearance(
            system.outer_clearance,
            ring_outer_radius=0.5 * system.ring_outer_diameter,
            ring_expansion=alpha_r,
            ring_outer_temperature=ring_outer_temperature,
            casing_radius=0.5 * system.casing_bore,
            casing_expansion=alpha_c,
            casing_temperature=casing_temperature,
            reference_temperature=t_ref,
        ),
    )
