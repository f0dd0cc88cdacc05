r"""Cavitation models of the film, the complementarity form that unites them, and the
wall heat exchange of cavitated cells.

Every model is solved on one universal variable ``u`` per cell (Elrod [1]_,
in the complementarity form of Woloszynski et al. [2]_), with ``P_s`` a pressure
scale:

.. math::

    p = p_{cav} + P_s \max(u, 0), \qquad
    \vartheta = 1 + \min(u, 0),

so ``u >= 0`` is the full film (``vartheta = 1``) and ``u < 0`` the cavitated film
at the cavitation pressure with film content ``vartheta < 1``. The pairs
``(p - p_cav, 1 - vartheta)`` then satisfy the complementarity conditions of the
Jakobsson-Floberg-Olsson (JFO) theory [3]_ by construction,

.. math::

    p - p_{cav} \ge 0, \quad 1 - \vartheta \ge 0, \quad
    (p - p_{cav})(1 - \vartheta) = 0,

and the only equation left per cell is its mass balance, a continuous piecewise
linear function of ``u`` solved by a semismooth Newton method with a line search.

- ``JFO``: the mass balance carries the partial film ``vartheta h`` across the
  cavitated region with the Couette velocity (upwinded), so the flow is conserved
  through rupture and reformation.
- ``SWIFT_STIEBER``: the Reynolds condition as a linear complementarity problem,
  ``p - p_cav >= 0``, full-film residual ``r(p) >= 0``, ``(p - p_cav) r = 0``; in
  the universal variable the cavitated rows read ``r(p) + kappa u = 0`` with
  ``kappa`` the row's conductance, so ``r = -kappa u >= 0`` there. This is the
  primal-dual active-set method, finite for M-matrices [4]_.
- ``HALF_SOMMERFELD``: the full-film solution with sub-cavitation pressures
  replaced by the cavitation pressure (Gumbel); for closed-form checks. Its flows
  are those of the clipped field and do not conserve mass.
- ``NONE``: the full-film (full Sommerfeld) solution, negative gauge pressures kept.

References
----------
.. [1] H. G. Elrod, "A cavitation algorithm", J. Lubr. Technol. 103 (1981) 350-354.
.. [2] T. Woloszynski, P. Podsiadlo, G. W. Stachowiak, "Efficient solution to the
   cavitation problem in hydrodynamic lubrication", Tribol. Lett. 58 (2015) 18.
.. [3] M. Giacopini, M. T. Fowell, D. Dini, A. Strozzi, "A mass-conserving
   complementarity formulation to study lubricant films in the presence of
   cavitation", J. Tribol. 132 (2010) 041702.
.. [4] M. Hintermueller, K. Ito, K. Kunisch, "The primal-dual active set strategy
   as a semismooth Newton method", SIAM J. Optim. 13 (2002) 865-888.
"""

from __future__ import annotations

import enum

__all__ = ["Cavitation", "CavitationExchange"]


class Cavitation(enum.Enum):
    """Treatment of the film where the pressure would fall below cavitation.

    The values are the codes the compiled kernels use.
    """

    NONE = 0
    HALF_SOMMERFELD = 1
    SWIFT_STIEBER = 2
    JFO = 3

    @property
    def conserves_mass(self) -> bool:
        """Whether the model's discrete flows balance in every cell."""
        return self in (Cavitation.JFO, Cavitation.NONE)


class CavitationExchange(enum.Enum):
    """Heat exchange of cavitated cells with the walls.

    ``INSULATED`` (default): none, as spec page 02 states for the ring bore under a
    cavitated film. ``SCALED``: the coefficient times the film fraction (the oil
    streamers touch the walls over that share of the area).
    """

    INSULATED = "insulated"
    SCALED = "scaled"
