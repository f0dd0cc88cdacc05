"""Global energy balance of the thrust film of each pad, with hot-oil carry-over.

Spec page 02 balances, for every film, the energy the oil carries away plus the
heat it gives its walls against the drag power plus the heat it receives [1]_:

.. math::

    E_{th} + Q_{th \\to R} = P_{th} + Q_{S \\to th}

For a pad whose film is lumped into one bulk temperature rise (oil enters at
``T_in``, leaves every edge at ``T_ex``, and meets both walls at the mean
``T_m = (T_in + T_ex)/2``), with convection coefficients ``H_S`` (collar) and
``H_R`` (ring face) over the pad area ``A``:

.. math::

    Q_{S \\to th} = H_S A (T_S - T_m), \\qquad Q_{th \\to R} = H_R A (T_m - T_R).

The leading edge draws ``Q_lead``: the fraction ``k`` of the previous pad's
trailing outflow ``Q_trail`` (identical pads, so at this pad's ``T_ex``) and
fresh oil ``Q_f = Q_lead - k Q_trail`` at ``T_f`` from the inner film exit [1]_:

.. math::

    T_{in} = T_f + m\\,\\Delta T, \\quad m = k Q_{trail}/Q_{lead}, \\quad
    \\Delta T = T_{ex} - T_f, \\qquad E_{th} = \\rho C_v Q_f \\Delta T,

the last because the oil that leaves the face (side leakage and the share of the
trailing flow not carried over) is exactly the fresh oil, heated by
``Delta T``. The balance is linear in ``Delta T``:

.. math::

    \\Delta T \\left[\\rho C_v Q_f + \\tfrac{1 + m}{2} A (H_S + H_R)\\right]
        = P_{th} + H_S A (T_S - T_f) - H_R A (T_f - T_R).

References
----------
.. [1] Spec page 02, Energy transport in the films (thrust film) and Thrust
   bearings (carry-over from pad to pad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import xarray as xr

from turborotor.bearing.thrust.solve import ThrustPadSolution
from turborotor.model._validate import require_nonnegative, require_positive

__all__ = ["OilThermalProperties", "ThrustEnergyBalance", "thrust_energy"]


@runtime_checkable
class OilThermalProperties(Protocol):
    """What the energy balance needs of an oil: density (kg/m^3), specific heat (J/(kg K))."""

    density: float
    specific_heat: float


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustEnergyBalance:
    """Temperatures (degC), heat flows and power (W, all pads) of a thrust film.

    ``residual = heat_carried + heat_to_ring - drag_power - heat_from_collar``
    closes to round-off. ``starved`` is True when the fresh oil offered
    (``inlet_flow``) is less than the pads draw, so the flooded film that was
    solved overstates the oil present; ``bypass_flow`` is the fresh oil offered
    beyond what the pads draw, which leaves at the inlet temperature.
    """

    inlet_temperature: float
    mixed_inlet_temperature: float
    mean_temperature: float
    exit_temperature: float
    drag_power: float
    heat_from_collar: float
    heat_to_ring: float
    heat_carried: float
    fresh_flow: float
    carried_over_flow: float
    bypass_flow: float
    starved: bool

    @property
    def temperature_rise(self) -> float:
        """T_exit - T_inlet (fresh oil), K."""
        return self.exit_temperature - self.inlet_temperature

    @property
    def residual(self) -> float:
        """E_th + Q(th->R) - P_th - Q(S->th), W."""
        return self.heat_carried + self.heat_to_ring - self.drag_power - self.heat_from_collar

    def to_dataset(self) -> xr.Dataset:
        """The balance as an ``xarray.Dataset`` of scalars with units in attrs."""
        units = {
            "inlet_temperature": "degC",
            "mixed_inlet_temperature": "degC",
            "mean_temperature": "degC",
            "exit_temperature": "degC",
            "drag_power": "W",
            "heat_from_collar": "W",
            "heat_to_ring": "W",
            "heat_carried": "W",
            "fresh_flow": "m^3/s",
            "carried_over_flow": "m^3/s",
            "bypass_flow": "m^3/s",
        }
        data = {k: ((), getattr(self, k), {"units": u}) for k, u in units.items()}
        data["residual"] = ((), self.residual, {"units": "W"})
        attrs = {"analysis": "thrust film global energy balance", "starved": int(self.starved)}
        return xr.Dataset(data, attrs=attrs)


def _oil_value(oil: OilThermalProperties, name: str) -> float:
    try:
        value = float(getattr(oil, name))
    except (AttributeError, TypeError, ValueError) as err:
        raise TypeError(f"oil must have a numeric {name!r} attribute ({err})") from None
    require_positive(f"oil {name}", value)
    return value


def _require_finite(name: str, value: float) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value)):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


def _check_inputs(*, temperatures, h_collar, h_ring, carry_over, inlet_flow) -> None:
    for name, value in temperatures.items():
        _require_finite(name, value)
    require_nonnegative("h_collar", h_collar)
    require_nonnegative("h_ring", h_ring)
    if not (isinstance(carry_over, int | float) and 0.0 <= carry_over <= 1.0):
        raise ValueError(f"carry_over must lie in [0, 1], got {carry_over!r}")
    if inlet_flow is not None:
        require_nonnegative("inlet_flow", inlet_flow)


def _pad_inflows(solution: ThrustPadSolution, carry_over: float) -> tuple[float, float, float]:
    """Leading-edge inflow, trailing outflow and fresh inflow of one pad, m^3/s."""
    q_lead, q_trail = solution.pad_flows.inflow_leading, solution.pad_flows.outflow_trailing
    if not q_lead > 0.0:
        raise ValueError(
            f"the pad draws no oil at its leading edge (inflow {q_lead:g} m^3/s); the "
            "balance needs the collar running from leading to trailing edge (omega > 0)"
        )
    q_fresh = q_lead - carry_over * q_trail
    if not q_fresh > 0.0:
        raise ValueError(
            f"carry_over {carry_over:g} of the trailing outflow ({q_trail:g} m^3/s) meets or "
            f"exceeds the leading-edge inflow ({q_lead:g} m^3/s): no fresh oil enters"
        )
    return q_lead, q_trail, q_fresh


def thrust_energy(
    solution: ThrustPadSolution,
    *,
    inlet_temperature: float,
    carry_over: float,
    collar_temperature: float,
    ring_temperature: float,
    h_collar: float,
    h_ring: float,
    oil: OilThermalProperties,
    inlet_flow: float | None = None,
) -> ThrustEnergyBalance:
    """Film temperatures and heat flows of the pads of ``solution`` (see module notes).

    Parameters
    ----------
    solution : ThrustPadSolution
        A pad solve with the collar running from leading to trailing edge.
    inlet_temperature : float
        T_f, the fresh oil from the inner film exit, degC.
    carry_over : float
        k, the fraction of a pad's trailing outflow that enters the next pad, in [0, 1].
    collar_temperature, ring_temperature : float
        T_S of the collar (shaft) face and T_R of the ring's thrust face, degC.
    h_collar, h_ring : float
        Convection coefficients film-collar and film-ring, W/(m^2 K), over the pad area.
    oil : OilThermalProperties
        Any object with ``density`` and ``specific_heat`` (e.g. the lubricant).
    inlet_flow : float, optional
        Fresh oil offered to the face (all pads), m^3/s; flags starvation and
        bypass. The pads draw what their flooded solution asks for regardless.
    """
    _check_inputs(
        temperatures={
            "inlet_temperature": inlet_temperature,
            "collar_temperature": collar_temperature,
            "ring_temperature": ring_temperature,
        },
        h_collar=h_collar,
        h_ring=h_ring,
        carry_over=carry_over,
        inlet_flow=inlet_flow,
    )
    rho_c = _oil_value(oil, "density") * _oil_value(oil, "specific_heat")
    q_lead, q_trail, q_fresh = _pad_inflows(solution, carry_over)
    n = solution.geometry.n_pads
    area = solution.geometry.pad_area
    power = solution.drag_power / n
    m = carry_over * q_trail / q_lead
    g = 0.5 * (1.0 + m)
    t_f = inlet_temperature
    drive = (
        power
        + h_collar * area * (collar_temperature - t_f)
        - h_ring * area * (t_f - ring_temperature)
    )
    rise = drive / (rho_c * q_fresh + g * area * (h_collar + h_ring))
    t_mean = t_f + g * rise
    offered = math.inf if inlet_flow is None else inlet_flow
    values = {
        "inlet_temperature": t_f,
        "mixed_inlet_temperature": t_f + m * rise,
        "mean_temperature": t_mean,
        "exit_temperature": t_f + rise,
        "drag_power": n * power,
        "heat_from_collar": n * h_collar * area * (collar_temperature - t_mean),
        "heat_to_ring": n * h_ring * area * (t_mean - ring_temperature),
        "heat_carried": n * rho_c * q_fresh * rise,
        "fresh_flow": n * q_fresh,
        "carried_over_flow": n * carry_over * q_trail,
        "bypass_flow": 0.0 if inlet_flow is None else max(offered - n * q_fresh, 0.0),
    }
    # plain floats, whatever scalar types (e.g. NumPy) the inputs came as
    return ThrustEnergyBalance(
        **{key: float(value) for key, value in values.items()},
        starved=bool(offered < n * q_fresh),
    )
