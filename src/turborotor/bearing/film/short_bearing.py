r"""Compiled short-bearing (Ocvirk) film force with squeeze, its Jacobian and the torques.

The transient film force of tier (i): the short-bearing pressure of a plain
360 deg film, kept where it is positive (half-Sommerfeld, Gumbel), with the
positive region taken from the instantaneous combination of whirl and squeeze,
as in the classical transient short-bearing formulation [1]_ [2]_.

With ``h = c - e_x cos(theta) - e_y sin(theta)`` (journal centre relative to the
sleeve centre, ``theta`` from +x in the direction of rotation) and the sum of the
surface speeds ``omega = omega_j + omega_b``, the short-bearing Reynolds equation
gives

.. math::

    p = -\frac{6 \mu}{h^3}\, s(\theta)\, z (L - z), \qquad
    s = \frac{\omega}{2} \frac{\partial h}{\partial \theta}
        + \frac{\partial h}{\partial t} = \sigma \cdot n, \qquad
    n = (\cos\theta, \sin\theta),

    \sigma = \left(-\tfrac{\omega}{2} e_y - v_x,\; \tfrac{\omega}{2} e_x - v_y\right).

``s`` is a sinusoid, so the film (``p > 0``, ``s < 0``) is exactly a half circle,
``theta`` in ``(beta + pi/2, beta + 3 pi/2)`` with ``beta`` the direction of
``sigma``. The force on the journal ``F = -int p n R dtheta dz`` is

.. math::

    F = \mu R L^3\, T_2\, \sigma, \qquad
    T_2 = \int_{\text{film}} \frac{n n^T}{h^3} d\theta .

Because ``s`` vanishes on the edges of the film, moving the edges does not change
``F`` to first order, and the Jacobian is (``J_r`` the rotation by +90 deg)

.. math::

    \frac{\partial F}{\partial v} = -\mu R L^3 T_2, \qquad
    \frac{\partial F}{\partial e} = \mu R L^3 \left(\frac{\omega}{2} T_2 J_r
        + 3\, T_3 \cdot \sigma\right), \qquad
    T_3 = \int_{\text{film}} \frac{n \otimes n \otimes n}{h^4} d\theta,

    \frac{\partial F}{\partial \omega_j} = \frac{\partial F}{\partial \omega_b}
        = \tfrac{1}{2}\mu R L^3\, T_2 (-e_y, e_x).

The tensors are integrated in closed form in the frame of the line of centres,
``h = c (1 - eps cos(phi))``, with Sommerfeld's substitution (Kepler's
eccentric-to-true anomaly map)

.. math::

    \nu = \phi + 2 \arctan \frac{b \sin\phi}{1 - b \cos\phi}, \quad
    b = \frac{\varepsilon}{1 + \sqrt{1 - \varepsilon^2}}, \qquad
    \int \frac{g(\phi)\, d\phi}{(1 - \varepsilon\cos\phi)^{k}}
    = (1 - \varepsilon^2)^{1/2 - k} \int g\, (1 + \varepsilon\cos\nu)^{k-1} d\nu,

which turns every integrand into a trigonometric polynomial in ``nu``; ``nu(phi)``
is continuous and monotone, so no branch of ``tan(phi / 2)`` is ever chosen, and
the forms hold uniformly down to ``eps = 0``. The film's ends are reached from the
direction of ``sigma`` without any angle: ``sin nu`` and ``cos nu`` are rational in
``sin phi``, ``cos phi``, and the film's extent in ``nu`` is one arctangent (see
``_tensors``), so a force with its Jacobian costs two square roots and one
arctangent.

Friction torques (full film in shear over 360 deg, as usual for short-bearing
floating-ring models [3]_; the Couette integral
``int dtheta / h = 2 pi / (c sqrt(1 - eps^2))``, Petroff's law with the
eccentricity factor [4]_), positive in the direction of rotation:

.. math::

    T_j = -\Gamma - \tfrac{1}{2} (e \times F)_z, \qquad
    T_b = +\Gamma - \tfrac{1}{2} (e \times F)_z, \qquad
    \Gamma = \frac{2 \pi \mu R^3 L (\omega_j - \omega_b)}{c \sqrt{1 - \varepsilon^2}} .

The pressure term ``-(e x F)/2`` on each surface comes from the Poiseuille shear
``-(h/2) dp/(R dtheta)`` integrated by parts; it makes the torques balance the
moment of the force exactly, ``T_j + T_b = -(e x F)_z`` (the same split as
:func:`~.surface.film_loads`).

References
----------
.. [1] D. Childs, *Turbomachinery Rotordynamics*, Wiley, 1993, ch. 3 (short
   bearing, pi-film, transient and linearised forces).
.. [2] F. W. Ocvirk, "Short-bearing approximation for full journal bearings",
   NACA TN 2808, 1952.
.. [3] L. San Andres, J. C. Rivadeneira, M. Chinta, K. Gjika, G. LaRue,
   "Nonlinear rotordynamics of automotive turbochargers: predictions and
   comparisons to test data", J. Eng. Gas Turbines Power 129 (2007) 488-493.
.. [4] B. J. Hamrock, S. R. Schmid, B. O. Jacobson, *Fundamentals of Fluid Film
   Lubrication*, 2nd ed., 2004, ch. 8 and 10 (Petroff's law, journal friction).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from turborotor.bearing.film.force import OK, OUTSIDE_CLEARANCE

__all__ = ["OK", "OUTSIDE_CLEARANCE", "short_bearing_batch", "short_bearing_loads"]


@nb.njit(cache=True, nogil=True)
def _primitives(nu, s, c, eps):
    """Antiderivatives in ``nu`` of the seven film integrands, at ``nu``.

    ``s, c = sin(nu), cos(nu)``. Returns (cc3, sc3, ss3, ccc4, ccs4, css4, sss4)
    without the powers of ``1 - eps^2``; ``cc3`` is the primitive of
    ``cos^2 phi / u^3`` and so on.
    """
    s2 = 2.0 * s * c
    return (
        0.5 * nu + 0.25 * s2 + 2.0 * eps * s + eps * eps * nu,
        0.5 * s * s - eps * c,
        0.5 * nu - 0.25 * s2,
        s - s**3 / 3.0 + 3.0 * eps * (0.5 * nu + 0.25 * s2) + 3.0 * eps * eps * s + eps**3 * nu,
        -((c + eps) ** 3) / 3.0,
        s**3 / 3.0 + eps * (0.5 * nu - 0.25 * s2),
        -c + c**3 / 3.0,
    )


@nb.njit(cache=True, nogil=True)
def _tensors(eps, s1, c1):
    """Film tensors over ``phi`` in ``[phi1, phi1 + pi]`` in the line-of-centres frame.

    ``s1, c1 = sin(phi1), cos(phi1)``. Returns ``t2 = (cc, sc, ss)``, the entries of
    ``int n n / u^3`` (``t2[i + j]`` is entry ``(i, j)``), and
    ``t3 = (ccc, ccs, css, sss)``, those of ``int n n n / u^4`` (``t3[i + j + k]``),
    with ``u = 1 - eps cos(phi)`` (divide by ``c^3`` and ``c^4`` for ``h``).

    No angle is needed, only its sine and cosine: at each end
    ``cos nu = (cos phi - eps) / u``, ``sin nu = sqrt(1 - eps^2) sin phi / u``, and
    the film's extent in ``nu`` follows from ``nu - phi = 2 atan(b sin phi /
    (1 - b cos phi))`` at ``phi1`` and ``phi1 + pi``, whose difference of two
    arctangents of arguments with positive denominators is one arctangent:
    ``nu_2 - nu_1 = pi - 2 atan(2 b sin(phi1) / (1 - b^2))``.
    """
    q = 1.0 - eps * eps
    sq = math.sqrt(q)
    b = eps / (1.0 + sq)
    span = math.pi - 2.0 * math.atan(2.0 * b * s1 / (1.0 - b * b))
    u1 = 1.0 - eps * c1
    u2 = 1.0 + eps * c1
    lo = _primitives(0.0, sq * s1 / u1, (c1 - eps) / u1, eps)
    hi = _primitives(span, -sq * s1 / u2, (-c1 - eps) / u2, eps)
    t2 = (
        (hi[0] - lo[0]) / (q * q * sq),
        (hi[1] - lo[1]) / (q * q),
        (hi[2] - lo[2]) / (q * sq),
    )
    t3 = (
        (hi[3] - lo[3]) / (q * q * q * sq),
        (hi[4] - lo[4]) / (q * q * q),
        (hi[5] - lo[5]) / (q * q * sq),
        (hi[6] - lo[6]) / (q * q),
    )
    return t2, t3


@nb.njit(cache=True, nogil=True)
def _rotate(cp, sp, a00, a01, a10, a11):
    """``R a R^T`` of a 2 x 2 matrix, ``R`` the rotation by ``psi``."""
    b00 = cp * a00 - sp * a10
    b01 = cp * a01 - sp * a11
    b10 = sp * a00 + cp * a10
    b11 = sp * a01 + cp * a11
    return (
        b00 * cp - b01 * sp,
        b00 * sp + b01 * cp,
        b10 * cp - b11 * sp,
        b10 * sp + b11 * cp,
    )


@nb.njit(cache=True, nogil=True)
def short_bearing_loads(
    ex, ey, vx, vy, omega_j, omega_b, mu, radius, length, clearance, out, jac, want_jac
):
    """Short-bearing pi-film force and friction torques; optionally their Jacobian.

    Parameters
    ----------
    ex, ey : float
        Journal centre relative to the sleeve centre, m.
    vx, vy : float
        Its velocity relative to the sleeve, m/s.
    omega_j, omega_b : float
        Spin speeds of journal and sleeve, rad/s (the film is entrained by their sum).
    mu, radius, length, clearance : float
        Effective viscosity, Pa s; film radius, length and radial clearance, m.
    out : ndarray, shape (4,)
        Output ``(F_x, F_y, T_j, T_b)``: force on the journal, N; friction torques on
        journal and sleeve about their axes, N m, positive in the direction of rotation.
    jac : ndarray, shape (4, 6)
        Output when ``want_jac``: derivatives of ``out`` with respect to
        ``(e_x, e_y, v_x, v_y, omega_j, omega_b)``.
    want_jac : bool

    Returns
    -------
    status : int
        ``OK`` (0), or ``OUTSIDE_CLEARANCE`` (2) when ``eps >= 1`` (or not finite):
        then ``out`` (and ``jac``) are NaN and must not be used.
    """
    e = math.sqrt(ex * ex + ey * ey)
    eps = e / clearance
    if not eps < 1.0:
        out[:] = np.nan
        if want_jac:
            jac[:, :] = np.nan
        return OUTSIDE_CLEARANCE
    if e > 0.0:
        cp, sp = ex / e, ey / e
    else:
        cp, sp = 1.0, 0.0
    omega = omega_j + omega_b
    sig0 = -0.5 * omega * ey - vx
    sig1 = 0.5 * omega * ex - vy
    # sigma in the line-of-centres frame, and the film's leading edge there
    r0 = cp * sig0 + sp * sig1
    r1 = -sp * sig0 + cp * sig1
    # the film's leading edge phi1 = atan2(r1, r0) + pi / 2, by its sine and cosine
    rr = math.sqrt(r0 * r0 + r1 * r1)
    if rr > 0.0:
        s1, c1 = r0 / rr, -r1 / rr
    else:
        s1, c1 = 1.0, 0.0
    t2, t3 = _tensors(eps, s1, c1)
    scale = mu * radius * length**3 / clearance**3
    f0 = scale * (t2[0] * r0 + t2[1] * r1)
    f1 = scale * (t2[1] * r0 + t2[2] * r1)
    fx = cp * f0 - sp * f1
    fy = sp * f0 + cp * f1
    q = 1.0 - eps * eps
    k_shear = 2.0 * math.pi * mu * radius**3 * length / clearance
    shear = k_shear * (omega_j - omega_b) / math.sqrt(q)
    moment = ex * fy - ey * fx
    out[0] = fx
    out[1] = fy
    out[2] = -shear - 0.5 * moment
    out[3] = shear - 0.5 * moment
    if want_jac:
        _force_jacobian(cp, sp, r0, r1, omega, scale, clearance, t2, t3, ex, ey, jac)
        _torque_jacobian(ex, ey, fx, fy, omega_j - omega_b, k_shear, clearance, q, jac)
    return OK


@nb.njit(cache=True, nogil=True)
def _force_jacobian(cp, sp, r0, r1, omega, scale, clearance, t2, t3, ex, ey, jac):
    """Rows 0-1 of ``jac`` from the local tensors ``t2``, ``t3`` (line-of-centres frame).

    ``scale = mu R L^3 / c^3``: ``mu R L^3 T_2 = scale t2`` and
    ``mu R L^3 T_3 = (scale / c) t3``; ``(omega / 2) T2 J_r + 3 T3 . sigma`` with
    ``J_r = [[0, -1], [1, 0]]``.
    """
    w2 = 0.5 * omega
    k3 = 3.0 / clearance
    de00 = scale * (w2 * t2[1] + k3 * (t3[0] * r0 + t3[1] * r1))
    de01 = scale * (-w2 * t2[0] + k3 * (t3[1] * r0 + t3[2] * r1))
    de10 = scale * (w2 * t2[2] + k3 * (t3[1] * r0 + t3[2] * r1))
    de11 = scale * (-w2 * t2[1] + k3 * (t3[2] * r0 + t3[3] * r1))
    de = _rotate(cp, sp, de00, de01, de10, de11)
    dv = _rotate(cp, sp, scale * t2[0], scale * t2[1], scale * t2[1], scale * t2[2])
    for i in range(2):
        jac[i, 0] = de[2 * i]
        jac[i, 1] = de[2 * i + 1]
        jac[i, 2] = -dv[2 * i]
        jac[i, 3] = -dv[2 * i + 1]
        dw = 0.5 * (-dv[2 * i] * ey + dv[2 * i + 1] * ex)
        jac[i, 4] = dw
        jac[i, 5] = dw


@nb.njit(cache=True, nogil=True)
def _torque_jacobian(ex, ey, fx, fy, d_omega, k_shear, clearance, q, jac):
    """Rows 2-3 of ``jac`` (torques) from the force rows."""
    root = math.sqrt(q)
    dshear_de = k_shear * d_omega / (q * root * clearance**2)
    for k in range(6):
        dm = ex * jac[1, k] - ey * jac[0, k]
        ds = 0.0
        if k == 0:
            dm += fy
            ds = dshear_de * ex
        elif k == 1:
            dm -= fx
            ds = dshear_de * ey
        elif k == 4:
            ds = k_shear / root
        elif k == 5:
            ds = -k_shear / root
        jac[2, k] = -ds - 0.5 * dm
        jac[3, k] = ds - 0.5 * dm


@nb.njit(cache=True, nogil=True)
def short_bearing_batch(e, v, omega_j, omega_b, mu, radius, length, clearance, out, jac, want_jac):
    """:func:`short_bearing_loads` at a batch of states (a sampled orbit, a grid).

    Parameters
    ----------
    e, v : ndarray, shape (n, 2)
        Relative positions, m, and velocities, m/s.
    omega_j, omega_b : ndarray, shape (n,)
        Surface spin speeds, rad/s.
    mu, radius, length, clearance : float
    out : ndarray, shape (n, 4)
    jac : ndarray, shape (n, 4, 6)
        Written when ``want_jac``.
    want_jac : bool

    Returns
    -------
    status : ndarray of int64, shape (n,)
    """
    n = e.shape[0]
    status = np.empty(n, dtype=np.int64)
    for k in range(n):
        status[k] = short_bearing_loads(
            e[k, 0],
            e[k, 1],
            v[k, 0],
            v[k, 1],
            omega_j[k],
            omega_b[k],
            mu,
            radius,
            length,
            clearance,
            out[k],
            jac[k],
            want_jac,
        )
    return status
