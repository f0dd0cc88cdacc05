"""Rank-correlation sensitivities of a Monte Carlo study, with their sampling error.

The sensitivity of an output :math:`y` to an input :math:`x` over :math:`n`
samples is Spearman's rank correlation, the Pearson correlation of their ranks
(average ranks for ties),

.. math::

    \\rho_s = \\frac{\\sum_k (R_k - \\bar R)(S_k - \\bar S)}
                  {\\sqrt{\\sum_k (R_k - \\bar R)^2 \\sum_k (S_k - \\bar S)^2}},

monotone in each variable and unaffected by their units. Its sampling error is
stated as a 95 % interval through Fisher's transformation [1]_: :math:`z =
\\operatorname{artanh} \\rho_s` is nearly normal with standard error
:math:`\\sigma_z = 1.06 / \\sqrt{n - 3}` for Spearman's coefficient [2]_, so

.. math::

    \\rho_{\\mathrm{low, high}} = \\tanh\\left(z \\mp 1.96\\,\\sigma_z\\right).

An interval that contains 0 says that the samples cannot tell the sign of the
effect; more samples shrink it as :math:`1/\\sqrt{n}`.

References
----------
.. [1] R. A. Fisher, "On the probable error of a coefficient of correlation deduced
   from a small sample", Metron 1, 3-32 (1921).
.. [2] E. C. Fieller, H. O. Hartley, E. S. Pearson, "Tests for rank correlation
   coefficients. I", Biometrika 44, 470-481 (1957).
"""

from __future__ import annotations

import numpy as np
from scipy.stats import rankdata

__all__ = ["rank_correlation"]

#: the two-sided 95 % point of the standard normal distribution
_Z95 = 1.959963984540054


def _ranks(values: np.ndarray) -> np.ndarray:
    return rankdata(values, axis=0)


def rank_correlation(inputs: np.ndarray, outputs: np.ndarray) -> tuple[np.ndarray, ...]:
    """Spearman correlations of every output with every input, and their 95 % interval.

    Parameters
    ----------
    inputs : ndarray, shape (n_samples, n_inputs)
    outputs : ndarray, shape (n_samples, n_outputs)
        Samples with a NaN in any output are left out of that output's correlations.

    Returns
    -------
    rho, low, high : ndarray, shape (n_outputs, n_inputs)
        The correlation and the bounds of its 95 % interval (NaN where fewer than 4
        samples are left, or an input or output does not vary).
    n : ndarray of int, shape (n_outputs,)
        The samples each output used.
    """
    x = np.asarray(inputs, dtype=float)
    y = np.asarray(outputs, dtype=float)
    n_out, n_in = y.shape[1], x.shape[1]
    rho = np.full((n_out, n_in), np.nan)
    count = np.zeros(n_out, dtype=int)
    for j in range(n_out):
        keep = np.isfinite(y[:, j]) & np.all(np.isfinite(x), axis=1)
        count[j] = int(keep.sum())
        if count[j] < 4:
            continue
        ry = _ranks(y[keep, j]) - (count[j] + 1) / 2
        rx = _ranks(x[keep]) - (count[j] + 1) / 2
        norm = np.sqrt(np.sum(rx**2, axis=0) * np.sum(ry**2))
        with np.errstate(invalid="ignore", divide="ignore"):
            rho[j] = np.where(norm > 0, rx.T @ ry / norm, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        z = np.arctanh(np.clip(rho, -1 + 1e-15, 1 - 1e-15))
        sigma = 1.06 / np.sqrt(np.maximum(count - 3, 0))[:, None]
    return rho, np.tanh(z - _Z95 * sigma), np.tanh(z + _Z95 * sigma), count
