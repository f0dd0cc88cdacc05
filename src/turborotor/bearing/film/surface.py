r"""Compiled integrals of a solved film: force, friction torques, dissipation, shear rate.

With ``y`` across the film from the bearing (speed ``U_b``) to the journal
(``U_j``), the Couette-Poiseuille profile gives the shear stresses in the
direction of rotation that the film exerts on the two surfaces [1]_:

.. math::

    \tau_j = -\frac{h}{2} \frac{\partial p}{R\,\partial\theta}
              - \vartheta \frac{\mu (U_j - U_b)}{h}, \qquad
    \tau_b = -\frac{h}{2} \frac{\partial p}{R\,\partial\theta}
              + \vartheta \frac{\mu (U_j - U_b)}{h},

and the dissipation per unit area (spec page 02, ``Phi``)

.. math::

    \Phi = \frac{h^3}{12 \mu} |\nabla p|^2 + \vartheta \frac{\mu (U_j - U_b)^2}{h},

where the film content ``vartheta`` confines the Couette shear of a cavitated
cell to its oil streamers (``vartheta = 1`` for the models without a content).
The dissipation-equivalent (root-mean-square over the film) shear rate is
``gamma = sqrt(Phi / (vartheta mu h))`` in the oil, i.e.

.. math:: \gamma = \sqrt{(U_j - U_b)^2 / h^2 + h^2 |\nabla p|^2 / (12 \mu^2)}.

Grooves are deep: their cells carry no shear and no dissipation. The film force
on the journal is ``F = -int p (cos theta, sin theta) R dtheta dz``, evaluated with
the same cell weights ``R dtheta dz_k`` as the squeeze term of the mass balance (so the damping
matrix of a full film is symmetric to round-off).

References
----------
.. [1] B. J. Hamrock, S. R. Schmid, B. O. Jacobson, *Fundamentals of Fluid Film
   Lubrication*, 2nd ed., Marcel Dekker, 2004, ch. 7.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from turborotor.bearing.film.reynolds import HALF_SOMMERFELD

__all__ = ["film_loads", "surface_fields"]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def effective_pressure(prob, work, j, k):
    """Pressure above cavitation that acts on the surfaces (clipped for Gumbel)."""
    p = work.p[j, k]
    if prob.model == HALF_SOMMERFELD and p < 0.0:
        return 0.0
    return p


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _gradient(prob, work, j, k):
    n, m = work.p.shape
    jp, jm = (j + 1) % n, (j - 1) % n
    pc = effective_pressure(prob, work, j, k)
    # one-sided differences over each face's distance (a groove's pressure acts at
    # its edge, s = r d from the land centre), averaged: centred away from grooves
    r_dth = prob.radius * prob.d_theta
    west = (pc - effective_pressure(prob, work, jm, k)) / (prob.r_thf[j, k] * r_dth)
    east = (effective_pressure(prob, work, jp, k) - pc) / (prob.r_thf[jp, k] * r_dth)
    # the z-faces over their centre distances (half cells to the end pressures)
    if k == 0:
        south = (pc - prob.p_scale * prob.u_end[0]) / prob.dz_f[0]
    else:
        p_s = effective_pressure(prob, work, j, k - 1)
        south = (pc - p_s) / (prob.r_zf[j, k] * prob.dz_f[k])
    if k == m - 1:
        north = (prob.p_scale * prob.u_end[1] - pc) / prob.dz_f[m]
    else:
        p_n = effective_pressure(prob, work, j, k + 1)
        north = (p_n - pc) / (prob.r_zf[j, k + 1] * prob.dz_f[k + 1])
    return 0.5 * (west + east), 0.5 * (south + north)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def surface_fields(prob, work, tau_j, tau_b, phi, gamma):
    """Shear stresses on journal and bearing, dissipation and shear rate per cell.

    Outputs, each of shape (n_theta, n_z): ``tau_j``, ``tau_b`` in Pa (positive in
    the direction of rotation), ``phi`` in W/m^2, ``gamma`` in 1/s. Needs the state
    of :func:`~.reynolds.evaluate`.
    """
    n, m = work.p.shape
    du = prob.u_rel
    for j in range(n):
        for k in range(m):
            if prob.groove[j, k] >= 0:
                tau_j[j, k] = 0.0
                tau_b[j, k] = 0.0
                phi[j, k] = 0.0
                gamma[j, k] = 0.0
                continue
            h = work.h[j, k]
            mu = prob.mu_cell[j, k]
            th = work.theta[j, k]
            px, pz = _gradient(prob, work, j, k)
            grad2 = px * px + pz * pz
            couette = mu * du / h
            poiseuille = 0.5 * h * px
            tau_j[j, k] = -poiseuille - th * couette
            tau_b[j, k] = -poiseuille + th * couette
            phi[j, k] = h * h * h / (12.0 * mu) * grad2 + th * couette * du
            gamma[j, k] = np.sqrt((du / h) ** 2 + h * h * grad2 / (12.0 * mu * mu))


@nb.njit(cache=True, error_model="numpy", nogil=True)
def film_loads(prob, work):
    """Film force on the journal and friction torques on journal and bearing.

    Returns ``(F_x, F_y, T_j, T_b)`` in N and N m; the torques act on each surface
    about its axis, positive in the direction of rotation.
    """
    n, m = work.p.shape
    r_dth = prob.radius * prob.d_theta
    fx = 0.0
    fy = 0.0
    tj = 0.0
    tb = 0.0
    du = prob.u_rel
    for j in range(n):
        sx = 0.0
        for k in range(m):
            dz = prob.dz[k]
            p = effective_pressure(prob, work, j, k)
            sx += p * dz
            if prob.groove[j, k] >= 0:
                continue
            px, _ = _gradient(prob, work, j, k)
            h = work.h[j, k]
            couette = work.theta[j, k] * prob.mu_cell[j, k] * du / h
            tj += (-0.5 * h * px - couette) * dz
            tb += (-0.5 * h * px + couette) * dz
        fx -= sx * prob.cos_c[j]
        fy -= sx * prob.sin_c[j]
    return fx * r_dth, fy * r_dth, tj * r_dth * prob.radius, tb * r_dth * prob.radius


@nb.njit(cache=True, error_model="numpy", nogil=True)
def film_flows(prob, work, n_grooves):
    """Side flows, groove flows and squeeze storage of the state's face flows.

    The side flows leave through the ends z = 0 and z = L (positive out, m^3/s);
    each groove supplies the net outflow of its cells (the face flows out of them
    less those in); the storage is the squeeze term of the film cells,
    :math:`\\sum \\vartheta\\, \\partial h / \\partial t\\, R\\,\\Delta\\theta\\,\\Delta z`.
    Returns ``(side (2,), grooves (n_grooves,), storage)``.
    """
    n, m = work.p.shape
    r_dth = prob.radius * prob.d_theta
    q_t, q_z = work.q_theta, work.q_z
    side = np.zeros(2)
    grooves = np.zeros(n_grooves)
    storage = 0.0
    for j in range(n):
        jp = (j + 1) % n
        side[0] -= q_z[j, 0] * r_dth
        side[1] += q_z[j, m] * r_dth
        for k in range(m):
            owner = prob.groove[j, k]
            if owner >= 0:
                out = (q_t[jp, k] - q_t[j, k]) * prob.dz[k] + (q_z[j, k + 1] - q_z[j, k]) * r_dth
                grooves[owner] += out
            else:
                storage += work.theta[j, k] * work.hdot[j, k] * prob.dz[k] * r_dth
    return side, grooves, storage
