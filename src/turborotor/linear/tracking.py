"""Mode tracking across speeds: one ``mode`` index per physical mode of a Campbell diagram.

:func:`~turborotor.linear.damped_modes` sorts the modes by damped natural
frequency at each speed, so where two Campbell curves cross the index of each
jumps to the other curve. :func:`track_modes` follows each mode by its shape
instead: between neighbouring speeds the modes are paired so that the sum of
their modal assurance criteria (MAC) [1]_ is largest,

.. math::

    \\mathrm{MAC}(\\phi_a, \\phi_b)
    = \\frac{|\\phi_a^H \\phi_b|^2}{(\\phi_a^H \\phi_a)(\\phi_b^H \\phi_b)},

with ``phi`` the complex translations ``(x, y)`` of every node (rotations are
left out: their scale differs from the translations' by a length). The complex
MAC tells a forward from a backward orbit of the same deflected line (a circular
forward and backward pair has MAC 0). A pair is kept only with
``MAC >= min_mac``; a mode with no partner at the speed before starts a new
branch (a mode entering the lowest ``n_modes``), and a branch with no partner at
the next speed ends there.

References
----------
.. [1] R. J. Allemang, The modal assurance criterion -- twenty years of use and
   abuse, Sound and Vibration 37 (8), 14-21 (2003).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

__all__ = ["DEFAULT_MIN_MAC", "best_pairing", "mac_matrix", "track_modes"]

#: pairs below this MAC are not the same mode: 0.5 is half-way between a mode
#: and an orthogonal one; neighbouring speeds of a sweep give MAC > 0.9 for one mode
DEFAULT_MIN_MAC = 0.5

#: variables of a damped-modes Dataset laid out along (speed, mode, ...)
_FILL = {"whirl": 0, "shape": "", "stable": False}


def mac_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Complex MAC between every shape of ``a`` and every shape of ``b``.

    Parameters
    ----------
    a : ndarray, complex, shape (n_a, n)
    b : ndarray, complex, shape (n_b, n)

    Returns
    -------
    ndarray, shape (n_a, n_b)
        In [0, 1]; 1 for shapes equal up to a complex factor.
    """
    a = np.asarray(a, dtype=complex)
    b = np.asarray(b, dtype=complex)
    cross = np.abs(np.conj(a) @ b.T) ** 2
    norms = np.sum(np.abs(a) ** 2, axis=1)[:, None] * np.sum(np.abs(b) ** 2, axis=1)[None, :]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(norms > 0, cross / norms, 0.0)


def _translations(ds: xr.Dataset) -> np.ndarray:
    """(speed, mode, 2 n_nodes) complex translations of ``mode_shape``."""
    shapes = ds["mode_shape"].sel(direction=["x", "y"]).transpose("speed", "mode", "node", ...)
    values = np.asarray(shapes.values)
    return values.reshape(values.shape[0], values.shape[1], -1)


def best_pairing(score: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r"""The pairing of rows and columns with the largest total ``score`` (each row and
    column used at most once): ``(rows, cols)``, rows ascending, as
    ``scipy.optimize.linear_sum_assignment(-score)`` gives them.

    Where every row's best column is a different column (with at most as many rows as
    columns; the transposed case likewise), that pairing attains the sum of the row
    maxima, which no pairing exceeds, so it is the optimum: the case along
    well-separated mode branches. Otherwise the Hungarian method with row and column
    potentials and shortest augmenting paths [1]_, :math:`O(n^2 m)`, vectorised over
    the columns (a dozen modes: a millisecond; importing scipy.optimize for it would
    take a quarter second of a short command).

    References
    ----------
    .. [1] H. W. Kuhn, "The Hungarian method for the assignment problem", Naval
       Research Logistics Quarterly 2 (1955) 83-97; J. Munkres, "Algorithms for the
       assignment and transportation problems", J. SIAM 5 (1957) 32-38.
    """
    score = np.asarray(score, dtype=float)
    if score.shape[0] > score.shape[1]:
        cols, rows = best_pairing(score.T)
        order = np.argsort(rows)
        return rows[order], cols[order]
    best = np.argmax(score, axis=1)
    if np.unique(best).size == best.size:
        return np.arange(score.shape[0]), best
    return _hungarian(-score)


def _hungarian(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-cost assignment of every row of ``cost`` (n <= m) to a distinct column."""
    n, m = cost.shape
    u, v = np.zeros(n + 1), np.zeros(m + 1)
    owner = np.zeros(m + 1, dtype=int)  # row (1-based) assigned to column j; 0: none
    way = np.zeros(m + 1, dtype=int)
    for i in range(1, n + 1):
        owner[0], j0 = i, 0
        minv = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, dtype=bool)
        while True:  # grow the tree of shortest alternating paths from row i
            used[j0] = True
            i0 = owner[j0]
            reduced = cost[i0 - 1] - u[i0] - v[1:]
            better = ~used[1:] & (reduced < minv[1:])
            minv[1:][better] = reduced[better]
            way[1:][better] = j0
            open_ = np.where(used[1:], np.inf, minv[1:])
            j1 = int(np.argmin(open_)) + 1
            delta = open_[j1 - 1]
            u[owner[used]] += delta
            v[used] -= delta
            minv[~used] -= delta
            j0 = j1
            if owner[j0] == 0:
                break
        while j0:  # augment along the path
            j1 = way[j0]
            owner[j0] = owner[j1]
            j0 = j1
    cols = np.flatnonzero(owner[1:])
    rows = owner[1:][cols] - 1
    order = np.argsort(rows)
    return rows[order], cols[order]


def _branches(phi: np.ndarray, found: np.ndarray, min_mac: float):
    """Branch index of every found (speed, mode) entry, and its MAC with the speed before.

    Returns ``(branch, mac, n_branches)``, ``branch`` -1 where nothing was found.
    """
    n_s, n_m = found.shape
    branch = np.full((n_s, n_m), -1)
    mac = np.full((n_s, n_m), np.nan)
    n_branches = 0
    for s in range(n_s):
        now = np.flatnonzero(found[s])
        before = np.flatnonzero(found[s - 1]) if s > 0 else np.array([], dtype=int)
        taken = np.zeros(now.size, dtype=bool)
        if before.size and now.size:
            m = mac_matrix(phi[s - 1, before], phi[s, now])
            rows, cols = best_pairing(m)
            for r, c in zip(rows, cols, strict=True):
                if m[r, c] >= min_mac:
                    branch[s, now[c]] = branch[s - 1, before[r]]
                    mac[s, now[c]] = m[r, c]
                    taken[c] = True
        for c in np.flatnonzero(~taken):
            branch[s, now[c]] = n_branches
            n_branches += 1
    return branch, mac, n_branches


def track_modes(ds: xr.Dataset, *, min_mac: float = DEFAULT_MIN_MAC) -> xr.Dataset:
    """The damped modes of ``ds`` re-indexed so that ``mode`` follows one mode along ``speed``.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`~turborotor.linear.damped_modes` (or :func:`~turborotor.linear.campbell`):
        variables on ``(speed, mode[, ...])`` with ``mode_shape`` (speed, mode,
        node, direction).
    min_mac : float
        Least MAC for two modes at neighbouring speeds to be one mode.

    Returns
    -------
    xarray.Dataset
        The same variables, with ``mode`` now a branch: entry ``(s, k)`` is the
        mode of branch k at speed s, NaN (``shape`` "", ``whirl`` 0, ``stable``
        false) where the branch is not among the modes found at that speed.
        Branches are numbered from the lowest mean damped natural frequency up, so
        there may be more of them than modes per speed. New variable
        ``tracking_mac`` (speed, mode): the MAC of each entry with its branch at
        the speed before (NaN where a branch starts). ``attrs["mode_tracking"]``
        says how modes were tracked.
    """
    if not 0.0 < min_mac <= 1.0:
        raise ValueError(f"min_mac must be in (0, 1], got {min_mac!r}")
    freq = np.asarray(ds["natural_frequency"].transpose("speed", "mode").values, dtype=float)
    found = np.isfinite(freq)
    branch, mac, n_b = _branches(_translations(ds), found, min_mac)
    mean_f = np.array([freq[branch == b].mean() for b in range(n_b)])
    number = np.empty(n_b, dtype=int)
    number[np.argsort(mean_f, kind="stable")] = np.arange(n_b)
    s_idx, m_idx = np.nonzero(found)
    target = number[branch[s_idx, m_idx]]

    data = {}
    for name, var in ds.data_vars.items():
        if var.dims[:2] != ("speed", "mode"):
            data[name] = var
            continue
        values = np.asarray(var.values)
        fill = _FILL.get(name, np.nan)
        out = np.full((values.shape[0], n_b, *values.shape[2:]), fill, dtype=values.dtype)
        out[s_idx, target] = values[s_idx, m_idx]
        data[name] = (var.dims, out, var.attrs)
    tracked_mac = np.full((freq.shape[0], n_b), np.nan)
    tracked_mac[s_idx, target] = mac[s_idx, m_idx]
    data["tracking_mac"] = (
        ("speed", "mode"),
        tracked_mac,
        {"units": "1", "description": "MAC with the same mode at the speed before"},
    )
    coords = {k: v for k, v in ds.coords.items() if "mode" not in v.dims}
    coords["mode"] = ("mode", np.arange(1, n_b + 1), ds["mode"].attrs)
    attrs = dict(ds.attrs)
    attrs["mode_tracking"] = (
        f"tracked along speed by the MAC of the node translations (pairs with MAC >= "
        f"{min_mac:g}); modes numbered by mean damped natural frequency"
    )
    return xr.Dataset(data, coords=coords, attrs=attrs)
