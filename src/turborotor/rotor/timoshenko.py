"""Timoshenko beam finite element of a spinning hollow circular shaft.

Degrees of freedom and sign convention
--------------------------------------
The spin axis is +z (from the compressor end, station 0, to the turbine end);
x is horizontal and y vertical, so (x, y, z) is right-handed. Each node carries
four degrees of freedom in the order ``[x, y, theta_x, theta_y]``: two
translations and two small rotations of the cross-section about +x and +y by the
right-hand rule. For a bent shaft without shear the slopes are therefore

.. math::

    \\theta_y = \\frac{\\partial x}{\\partial z}, \\qquad
    \\theta_x = -\\frac{\\partial y}{\\partial z},

and the tilt of the section's axis is the vector ``(theta_y, -theta_x)`` in the
(x, y) plane. With this convention a forward whirl (an orbit turning the same way
as the shaft, positive about +z) turns both the translation ``(x, y)`` and the
rotation vector ``(theta_x, theta_y)`` positively about +z. The shaft spins
positively about +z at the speed ``Omega``.

Element
-------
The element is the two-node Timoshenko element of Nelson [1]_ (the form in
Friswell et al. [2]_, Section 5.4): cubic deflection and quadratic rotation with
interdependent interpolation, exact for the static homogeneous Timoshenko
equations, so a massless shaft's stiffness is exact for any element length. In
each plane, with the planar coordinates ``w`` (deflection) and ``beta`` (rotation,
``beta = dw/dz`` without shear) and the nodal vector ``[w1, beta1, w2, beta2]``,

.. math::

    M_t = \\int_0^L \\rho A\\, N_w^T N_w\\, dz, \\quad
    M_r = \\int_0^L \\rho I\\, N_\\beta^T N_\\beta\\, dz, \\quad
    K = \\int_0^L E I\\, N_\\beta'^T N_\\beta' + \\kappa G A\\,
        (N_w' - N_\\beta)^T (N_w' - N_\\beta)\\, dz,

and the gyroscopic matrix follows from the spin part of the kinetic energy of
the sections, ``Omega I_p' theta_x' theta_y`` per unit length with the polar
inertia per length ``I_p' = 2 rho I`` (a rigid disk's equations
``I_t theta_x'' + Omega I_p theta_y' = M_x``,
``I_t theta_y'' - Omega I_p theta_x' = M_y`` in this convention):

.. math::

    G = \\int_0^L 2 \\rho I \\left(N_{\\theta_x}^T N_{\\theta_y}
        - N_{\\theta_y}^T N_{\\theta_x}\\right) dz .

The integrands are polynomials of degree six at most, so the four-point
Gauss-Legendre rule used here integrates them exactly. The shear parameter is
``phi = 12 E I / (kappa G A L^2)``.

References
----------
.. [1] H. D. Nelson, "A finite rotating shaft element using Timoshenko beam
   theory", J. Mech. Des. 102 (1980) 793-803.
.. [2] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Chapter 5.
.. [3] G. R. Cowper, "The shear coefficient in Timoshenko's beam theory",
   J. Appl. Mech. 33 (1966) 335-340.
.. [4] J. R. Hutchinson, "Shear coefficients for Timoshenko beam theory",
   J. Appl. Mech. 68 (2001) 87-92.
"""

from __future__ import annotations

import enum

import numpy as np

__all__ = [
    "BeamTheory",
    "ShearCoefficient",
    "element_matrices",
    "planar_matrices",
    "shape_functions",
    "shear_coefficient",
]

#: element DOF indices of the x-z plane [x1, theta_y1, x2, theta_y2]
_X_PLANE = np.array([0, 3, 4, 7])
#: element DOF indices of the y-z plane [y1, theta_x1, y2, theta_x2]
_Y_PLANE = np.array([1, 2, 5, 6])
#: planar rotation of the y-z plane is beta = -theta_x (see module docstring)
_Y_SIGN = np.array([1.0, -1.0, 1.0, -1.0])

_GAUSS_XI, _GAUSS_W = np.polynomial.legendre.leggauss(4)
_GAUSS_XI = 0.5 * (_GAUSS_XI + 1.0)  # on [0, 1]
_GAUSS_W = 0.5 * _GAUSS_W


class BeamTheory(enum.Enum):
    """Which effects the beam element includes.

    ``TIMOSHENKO``: shear deformation, rotary inertia and gyroscopic terms.
    ``RAYLEIGH``: rotary inertia and gyroscopic terms, no shear deformation.
    ``EULER_BERNOULLI``: neither shear deformation nor rotary inertia (and so no
    gyroscopic terms from the shaft; disks keep theirs).
    """

    TIMOSHENKO = "timoshenko"
    RAYLEIGH = "rayleigh"
    EULER_BERNOULLI = "euler_bernoulli"


class ShearCoefficient(enum.Enum):
    """Formula for the shear coefficient kappa of a hollow circular section.

    ``COWPER`` is Cowper's [3]_ (used by Friswell et al. [2]_); ``HUTCHINSON`` is
    Hutchinson's [4]_, closer to three-dimensional elasticity for short beams.
    """

    COWPER = "cowper"
    HUTCHINSON = "hutchinson"


def shear_coefficient(
    poisson_ratio: float | np.ndarray,
    diameter_ratio: float | np.ndarray,
    method: ShearCoefficient = ShearCoefficient.COWPER,
) -> np.ndarray:
    """Shear coefficient kappa of a hollow circular section.

    With ``m = d_i / d_o`` and Poisson's ratio ``nu``, Cowper [3]_ gives

    .. math::

        \\kappa = \\frac{6 (1 + \\nu)(1 + m^2)^2}
                       {(7 + 6\\nu)(1 + m^2)^2 + (20 + 12\\nu) m^2}

    and Hutchinson [4]_

    .. math::

        \\kappa = \\frac{6 (1 + \\nu)^2 (1 + m^2)^2}
                       {(7 + 12\\nu + 4\\nu^2)(1 + m^2)^2 + 4 (5 + 6\\nu + 2\\nu^2) m^2}.

    Parameters
    ----------
    poisson_ratio : float or ndarray
        nu, in (-1, 0.5).
    diameter_ratio : float or ndarray
        d_i / d_o in [0, 1).
    method : ShearCoefficient

    Returns
    -------
    ndarray
        kappa, same shape as the broadcast inputs.
    """
    nu = np.asarray(poisson_ratio, dtype=float)
    m2 = np.asarray(diameter_ratio, dtype=float) ** 2
    s = (1.0 + m2) ** 2
    if method is ShearCoefficient.COWPER:
        return 6.0 * (1.0 + nu) * s / ((7.0 + 6.0 * nu) * s + (20.0 + 12.0 * nu) * m2)
    if method is ShearCoefficient.HUTCHINSON:
        num = 6.0 * (1.0 + nu) ** 2 * s
        den = (7.0 + 12.0 * nu + 4.0 * nu**2) * s + 4.0 * (5.0 + 6.0 * nu + 2.0 * nu**2) * m2
        return num / den
    raise ValueError(f"method must be a ShearCoefficient, got {method!r}")


def shape_functions(
    xi: np.ndarray, length: np.ndarray, phi: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Planar Timoshenko shape functions and their z-derivatives.

    .. math::

        N_w = \\tfrac{1}{1+\\phi}\\left[1 - 3\\xi^2 + 2\\xi^3 + \\phi(1-\\xi),\\;
              L\\left(\\xi - 2\\xi^2 + \\xi^3 + \\tfrac{\\phi}{2}(\\xi - \\xi^2)\\right),\\;
              3\\xi^2 - 2\\xi^3 + \\phi\\xi,\\;
              L\\left(-\\xi^2 + \\xi^3 - \\tfrac{\\phi}{2}(\\xi - \\xi^2)\\right)\\right]

        N_\\beta = \\tfrac{1}{1+\\phi}\\left[\\tfrac{6}{L}(\\xi^2 - \\xi),\\;
              1 - 4\\xi + 3\\xi^2 + \\phi(1-\\xi),\\;
              \\tfrac{6}{L}(\\xi - \\xi^2),\\; -2\\xi + 3\\xi^2 + \\phi\\xi\\right]

    with ``xi = z / L`` ([1]_, [2]_ eq. 5.47).

    Parameters
    ----------
    xi : ndarray, shape (q,)
        Points in [0, 1].
    length, phi : ndarray, shape (n,)
        Element lengths (m) and shear parameters.

    Returns
    -------
    N_w, dN_w, N_b, dN_b : ndarray, shape (n, q, 4)
        Deflection and rotation interpolation and their derivatives d/dz.
    """
    x = np.asarray(xi, dtype=float)[None, :]
    L = np.asarray(length, dtype=float)[:, None]
    p = np.asarray(phi, dtype=float)[:, None]
    f = 1.0 / (1.0 + p)
    one = np.ones_like(x * L)
    N_w = np.stack(
        [
            1 - 3 * x**2 + 2 * x**3 + p * (1 - x),
            L * (x - 2 * x**2 + x**3 + 0.5 * p * (x - x**2)),
            3 * x**2 - 2 * x**3 + p * x,
            L * (-(x**2) + x**3 - 0.5 * p * (x - x**2)),
        ],
        axis=-1,
    )
    dN_w = np.stack(
        [
            (-6 * x + 6 * x**2 - p) / L,
            1 - 4 * x + 3 * x**2 + 0.5 * p * (1 - 2 * x),
            (6 * x - 6 * x**2 + p) / L,
            -2 * x + 3 * x**2 - 0.5 * p * (1 - 2 * x),
        ],
        axis=-1,
    )
    N_b = np.stack(
        [
            6 * (x**2 - x) / L,
            1 - 4 * x + 3 * x**2 + p * (1 - x),
            6 * (x - x**2) / L,
            -2 * x + 3 * x**2 + p * x,
        ],
        axis=-1,
    )
    dN_b = np.stack(
        [
            6 * (2 * x - 1) / L**2,
            (-4 + 6 * x - p * one) / L,
            6 * (1 - 2 * x) / L**2,
            (-2 + 6 * x + p * one) / L,
        ],
        axis=-1,
    )
    fx = f[..., None]
    return N_w * fx, dN_w * fx, N_b * fx, dN_b * fx


def planar_matrices(
    length: np.ndarray,
    EI: np.ndarray,
    kGA: np.ndarray,
    rhoA: np.ndarray,
    rhoI: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mass, rotary-inertia and stiffness matrices of planar elements.

    Parameters
    ----------
    length, EI, rhoA, rhoI : ndarray, shape (n,)
        Element length (m), bending stiffness (N m^2), mass per length (kg/m) and
        rotary inertia per length (kg m).
    kGA : ndarray, shape (n,)
        Shear stiffness kappa G A (N); ``inf`` for no shear deformation.

    Returns
    -------
    M_t, M_r, K : ndarray, shape (n, 4, 4)
        Translational mass, rotary inertia and stiffness in the planar DOFs
        ``[w1, beta1, w2, beta2]``.
    """
    L = np.asarray(length, dtype=float)
    EI = np.asarray(EI, dtype=float)
    kGA = np.asarray(kGA, dtype=float)
    with np.errstate(divide="ignore"):
        phi = np.where(np.isinf(kGA), 0.0, 12.0 * EI / (kGA * L**2))
    N_w, dN_w, N_b, dN_b = shape_functions(_GAUSS_XI, L, phi)
    wL = _GAUSS_W[None, :] * L[:, None]  # quadrature weights in z, shape (n, q)
    M_t = np.einsum("nq,nqi,nqj->nij", wL, N_w, N_w) * np.asarray(rhoA)[:, None, None]
    M_r = np.einsum("nq,nqi,nqj->nij", wL, N_b, N_b) * np.asarray(rhoI)[:, None, None]
    K = np.einsum("nq,nqi,nqj->nij", wL, dN_b, dN_b) * EI[:, None, None]
    gamma = dN_w - N_b  # shear strain per nodal DOF; zero when phi = 0
    finite = np.isfinite(kGA)
    if np.any(finite):
        K_s = np.einsum("nq,nqi,nqj->nij", wL, gamma, gamma)
        K[finite] += K_s[finite] * kGA[finite, None, None]
    # exact symmetry (the quadrature sums differ in the last bit between i-j and j-i)
    return _sym(M_t), _sym(M_r), _sym(K)


def _sym(a: np.ndarray) -> np.ndarray:
    return 0.5 * (a + np.swapaxes(a, -1, -2))


def element_matrices(
    length: np.ndarray,
    outer_diameter: np.ndarray,
    inner_diameter: np.ndarray,
    E: np.ndarray,
    G: np.ndarray,
    rho: np.ndarray,
    *,
    theory: BeamTheory = BeamTheory.TIMOSHENKO,
    shear: ShearCoefficient = ShearCoefficient.COWPER,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mass, stiffness and gyroscopic matrices of spinning shaft elements.

    Parameters
    ----------
    length, outer_diameter, inner_diameter : array_like, shape (n,)
        Element geometry, m.
    E, G, rho : array_like, shape (n,)
        Young's and shear moduli (Pa) and density (kg/m^3) of each element.
    theory : BeamTheory
    shear : ShearCoefficient
        Shear coefficient formula (Timoshenko theory only).

    Returns
    -------
    M, K, Gy : ndarray, shape (n, 8, 8)
        In the element DOFs ``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2,
        theta_y2]``. ``Gy`` multiplies the spin speed Omega (rad/s) in
        ``M q'' + Omega Gy q' + K q = F``; it is skew-symmetric.
    """
    L = np.atleast_1d(np.asarray(length, dtype=float))
    do = np.atleast_1d(np.asarray(outer_diameter, dtype=float))
    di = np.atleast_1d(np.asarray(inner_diameter, dtype=float))
    E = np.atleast_1d(np.asarray(E, dtype=float))
    G = np.atleast_1d(np.asarray(G, dtype=float))
    rho = np.atleast_1d(np.asarray(rho, dtype=float))
    A = np.pi / 4.0 * (do**2 - di**2)
    Iarea = np.pi / 64.0 * (do**4 - di**4)
    if theory is BeamTheory.TIMOSHENKO:
        kappa = shear_coefficient(E / (2.0 * G) - 1.0, di / do, shear)
        kGA = kappa * G * A
    else:
        kGA = np.full_like(L, np.inf)
    rhoI = rho * Iarea if theory is not BeamTheory.EULER_BERNOULLI else np.zeros_like(L)
    M_t, M_r, K_p = planar_matrices(L, E * Iarea, kGA, rho * A, rhoI)
    M_p = M_t + M_r
    n = L.size
    D = _Y_SIGN
    M = np.zeros((n, 8, 8))
    K = np.zeros((n, 8, 8))
    Gy = np.zeros((n, 8, 8))
    ix, iy = np.ix_(_X_PLANE, _X_PLANE), np.ix_(_Y_PLANE, _Y_PLANE)
    M[:, ix[0], ix[1]] = M_p
    M[:, iy[0], iy[1]] = D[:, None] * M_p * D[None, :]
    K[:, ix[0], ix[1]] = K_p
    K[:, iy[0], iy[1]] = D[:, None] * K_p * D[None, :]
    # theta_x = -beta_y interpolates as -D N_b on the y-plane DOFs and theta_y as N_b on
    # the x-plane DOFs, so 2 rho I (N_tx^T N_ty - N_ty^T N_tx) gives these two blocks.
    two_Mr = 2.0 * M_r
    Gy[:, _Y_PLANE[:, None], _X_PLANE[None, :]] = -D[:, None] * two_Mr
    Gy[:, _X_PLANE[:, None], _Y_PLANE[None, :]] = two_Mr * D[None, :]
    return M, K, Gy
