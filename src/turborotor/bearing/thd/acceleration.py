r"""Anderson acceleration of the THD fixed point on its temperatures.

One coupled iterate maps the temperatures it starts from (films, thrust films,
ring surfaces), :math:`x_k`, to the temperatures it computes, :math:`g_k = G(x_k)`;
everything else (clearances, viscosities, positions) follows from them. Plain
iteration takes :math:`x_{k+1} = g_k` and converges linearly. Anderson's method
[1]_ (type II, as in [2]_) combines the last m + 1 iterates,

.. math::

    x_{k+1} = g_k - \sum_{i} \gamma_i\,(g_{i+1} - g_i), \qquad
    \gamma = \arg\min \Big\| f_k - \sum_i \gamma_i\,(f_{i+1} - f_i) \Big\|_2,
    \quad f = g - x,

which for a linear map is GMRES on the fixed-point residual. A step that would
move further from :math:`g_k` than ``guard`` times the residual's largest entry is
rejected (plain step, memory cleared), so an ill-conditioned history cannot throw
the temperatures somewhere unphysical.

References
----------
.. [1] D. G. Anderson, "Iterative procedures for nonlinear integral equations",
   J. ACM 12 (1965) 547-560.
.. [2] H. F. Walker and P. Ni, "Anderson acceleration for fixed-point iterations",
   SIAM J. Numer. Anal. 49 (2011) 1715-1735.
"""

from __future__ import annotations

import itertools

import numpy as np

__all__ = ["Anderson"]


class Anderson:
    """Anderson mixing with memory ``memory`` (0 gives plain iteration).

    Call :meth:`step` with each iterate's input ``x`` and output ``g`` (1-D arrays
    of one length); it returns the next input.
    """

    def __init__(self, memory: int = 5, guard: float = 3.0) -> None:
        if memory < 0:
            raise ValueError(f"Anderson memory must be >= 0, got {memory}")
        self.memory = memory
        self.guard = guard
        self._x: list[np.ndarray] = []
        self._g: list[np.ndarray] = []

    def reset(self) -> None:
        """Forget the history."""
        self._x.clear()
        self._g.clear()

    def step(self, x: np.ndarray, g: np.ndarray) -> np.ndarray:
        """The next input after the iterate ``x -> g``."""
        x, g = np.asarray(x, dtype=float), np.asarray(g, dtype=float)
        self._x.append(x)
        self._g.append(g)
        if len(self._x) > self.memory + 1:
            self._x.pop(0)
            self._g.pop(0)
        if len(self._x) < 2:
            return g
        f = [gi - xi for xi, gi in zip(self._x, self._g, strict=True)]
        d_f = np.stack([b - a for a, b in itertools.pairwise(f)], axis=1)
        d_g = np.stack([b - a for a, b in zip(self._g[:-1], self._g[1:], strict=True)], axis=1)
        gamma, *_ = np.linalg.lstsq(d_f, f[-1], rcond=1e-10)
        proposal = g - d_g @ gamma
        size = float(np.max(np.abs(f[-1])))
        if not np.all(np.isfinite(proposal)) or np.max(np.abs(proposal - g)) > self.guard * size:
            self.reset()
            return g
        return proposal
