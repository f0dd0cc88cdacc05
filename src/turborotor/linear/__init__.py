"""Linear rotordynamics of the assembled rotor + ring model.

=================  ===========================================================
module             contents
=================  ===========================================================
``freefree``       :func:`free_free_modes`: elastic modes of one body alone
``eigen``          :func:`damped_modes`, :func:`campbell`: complex modes,
                   damping and stability versus speed (:class:`EigenMethod`)
``tracking``       :func:`track_modes`: one mode index per mode along speed
                   (MAC of the shapes); :func:`mac_matrix`
``critical``       :func:`critical_speeds`: order-line crossings with amplification
                   factor and separation margin (API 684)
``unbalance``      :func:`unbalance_response`: synchronous response to the
                   imbalances; :func:`imbalance_forces`
``classify``       whirl direction and shape labels of modes
                   (:func:`whirl_direction`, :class:`ModeClassifier`)
``balance``        :func:`balance_quality`: ISO 1940 permissible imbalance
                   (:class:`BalanceQuality`)
=================  ===========================================================
"""

from typing import TYPE_CHECKING

# each name is imported from its module at first use, so that a figure that needs
# the critical speeds does not import the eigensolvers (scipy.sparse.linalg) too
_LAZY = {
    "BalanceQuality": "balance",
    "balance_quality": "balance",
    "ModeClassifier": "classify",
    "whirl_direction": "classify",
    "critical_speeds": "critical",
    "separation_margin": "critical",
    "EigenMethod": "eigen",
    "campbell": "eigen",
    "damped_modes": "eigen",
    "free_free_modes": "freefree",
    "mac_matrix": "tracking",
    "track_modes": "tracking",
    "imbalance_forces": "unbalance",
    "unbalance_response": "unbalance",
}

if TYPE_CHECKING:
    from turborotor.linear.balance import BalanceQuality, balance_quality
    from turborotor.linear.classify import ModeClassifier, whirl_direction
    from turborotor.linear.critical import critical_speeds, separation_margin
    from turborotor.linear.eigen import EigenMethod, campbell, damped_modes
    from turborotor.linear.freefree import free_free_modes
    from turborotor.linear.tracking import mac_matrix, track_modes
    from turborotor.linear.unbalance import imbalance_forces, unbalance_response


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


__all__ = [
    "BalanceQuality",
    "EigenMethod",
    "ModeClassifier",
    "balance_quality",
    "campbell",
    "critical_speeds",
    "damped_modes",
    "free_free_modes",
    "imbalance_forces",
    "mac_matrix",
    "separation_margin",
    "track_modes",
    "unbalance_response",
    "whirl_direction",
]
