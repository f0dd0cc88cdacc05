"""Whirl direction and shape labels of complex modes.

A mode ``q(t) = Re(Q e^{lambda t})`` with ``lambda = -zeta omega + i omega``
(omega > 0) moves each station on an ellipse. With the complex amplitudes X and Y
of the translations, the motion splits into two circles,

.. math::

    x + i y = \\tfrac12 (X + iY) e^{i\\omega t}
            + \\tfrac12 \\overline{(X - iY)}\\, e^{-i\\omega t},

a forward one (turning positively about +z, with the shaft) of radius
``|X + iY| / 2`` and a backward one of radius ``|X - iY| / 2``. The orbit turns
forward when the forward circle is the larger, i.e. when ``Im(conj(X) Y) < 0``
(the mean angular momentum ``x y' - y x' = -omega Im(conj(X) Y)`` is positive).
The whirl of a mode is that of its dominant station, the node with the largest
translational amplitude ``|X|^2 + |Y|^2``; a straight-line orbit has none (0).

The shape label combines the body whose motion makes the mode with a shape of
that body's lateral motion ``w(z)`` (the dominant circle, ``X + iY`` for a
forward mode, ``X - iY`` for a backward one). With a ring, a mode is the ring's
when its dominant station (the one that decides the whirl) is on the ring and the
ring moves relative to the journal it surrounds by more than the journal moves
(mass-weighted over the ring's stations, the journal's motion interpolated at
them):

.. math::

    \\sum_r m_r |w_{ring}(z_r) - w_{rotor}(z_r)|^2 > \\sum_r m_r |w_{rotor}(z_r)|^2,

i.e. the ring oscillates between the two films instead of being carried by the
journal; the rotor's otherwise. (The rotor is the heavier body: by kinetic
energy ``Q^H M Q`` alone it would own nearly every mode, also those in which
the ring swings several times as far as the rotor.) Without a ring the body
holding most of the kinetic energy ``Q_b^H M_b Q_b`` owns the mode.

The owning body b is ``bending`` when it is held by its own elasticity or when its
centreline is visibly bent, i.e. when either of two shares exceeds its limit:

- the strain-energy share (limit :data:`STRAIN_ENERGY_FRACTION`)

  .. math::

      \\eta = \\frac{Q_b^H K_b Q_b}
                   {Q_b^H K_b Q_b + \\sum_c |u_c^H (K_c + \\lambda C_c)\\, u_c|},

  with ``K_b`` the body's assembled element stiffness, ``u_c`` the relative
  translations ``(x, y)`` across connection c (``a - b``, or ``a`` for one to
  ground) and ``K_c``, ``C_c`` its coefficients at the mode's speed; gyroscopic
  moments are not counted. For springs (``K_c`` symmetric, undamped mode
  ``lambda = i omega``) the denominator is twice the mode's mean potential energy,
  body plus supports, and ``eta`` is the body's share of it: 0 for a rigid body on
  springs, 1 for a free-free elastic mode, close to 1 for a mode of a shaft on
  stiff supports near its nodes (pinned-pinned), which store almost nothing.
  Oil films hold a rotor less by stored energy than by damping and cross-coupled
  forces (the THD inner films of examples/tc_sfrb.toml at 150 krpm: direct
  stiffness -0.15 MN/m, cross-coupled 3.5 MN/m), so their potential energy alone,
  ``Re u^H K_c u``, is next to nothing or negative in every mode and would call
  every mode elastic; the modulus of the film's dynamic stiffness
  ``K_c + lambda C_c`` counts the forces by which it holds the mode.
- the elastic share of the centreline (limit :data:`BENDING_FRACTION`)

  .. math::

      \\epsilon = \\frac{\\sum_s l_s \\, |w_s - a - b (z_s - z_c)|^2}
                       {\\sum_s l_s \\, |w_s|^2},

  with ``a + b (z - z_c)`` the least-squares line through ``w`` over the body's
  length (weights ``l_s`` the length each station stands for, half of each element
  beside it; ``z_c`` their centre). A rigid body's centreline is straight whatever
  its mass distribution, so ``epsilon`` is zero in every rigid-body mode; the
  weights decide only how a bent line is measured, and length weights measure it
  as it is drawn: a free-free elastic mode of a uniform beam is orthogonal to every
  line (``epsilon = 1``), a pinned-pinned half sine has ``1 - 8 / pi^2 = 0.19``, a
  V with its node at mid-span ``1/4``. (Mass weights, the kinetic energy outside
  the rigid fit, let heavy wheels at the ends of a thin shaft hide the bend: the
  line through the wheels carries nearly all the kinetic energy also when the
  shaft between them is V-shaped or arched.) ``epsilon`` names the modes that
  ``eta`` misses on films: a heavily damped mode in which the journal swings in
  its film and bends the shaft against nearly still wheels (film damping forces
  large, ``eta`` about 0.25), or a forward V whose wheels are held partly by
  gyroscopic moments (``eta`` about 0.5).

Otherwise the body is ``cylindrical`` when its line moves the two ends of the body
in phase (``Re(w_0 conj(w_1)) > 0``: no node between the ends), and ``conical``
when it moves them in opposition (a node between the ends).

These rules name the usual modes of a rotor on bearings and of a floating ring;
they are labels for plots and tables, not a modal decomposition.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from turborotor.rotor import AssembledModel

__all__ = [
    "BENDING_FRACTION",
    "PLANAR_TOL",
    "STRAIN_ENERGY_FRACTION",
    "ModeClassifier",
    "whirl_direction",
]

#: elastic share epsilon (length-weighted squared norm of w outside its straight
#: line) above which a shape is bending. 0.1: the bend's rms is a third of the
#: line's; a pinned-pinned half sine has 0.19, a V with its node at mid-span 0.25.
#: In examples/tc_sfrb.toml (THD films) at 30, 150 and 240 krpm the straight-line
#: modes have at most 0.023, the V- and arch-shaped ones at least 0.24; between
#: 50 and 110 krpm the forward cylindrical mode bends into the V continuously
#: (epsilon 0.05 -> 0.19) and changes its label at 70 krpm
BENDING_FRACTION = 0.1

#: strain-energy share eta above which a body is bending: 1/2, the body's own
#: stiffness holds more of the mode than its supports do. In examples/tc_sfrb.toml
#: (THD films or the file's tables, 30-240 krpm) no straight-line mode exceeds 0.37
STRAIN_ENERGY_FRACTION = 0.5


#: an orbit whose swept area 2 |Im(conj(X) Y)| is below this share of
#: |X|^2 + |Y|^2 is a straight line (no whirl sense); 1e-6 is far above round-off
#: and far below the ellipticity of any physical whirl
PLANAR_TOL = 1e-6


def whirl_direction(shapes: np.ndarray) -> np.ndarray:
    """+1 (forward) or -1 (backward) for each mode, from its dominant station.

    Parameters
    ----------
    shapes : ndarray, complex, shape (n_modes, n_nodes, 4)
        Mode shapes in the node DOFs ``[x, y, theta_x, theta_y]``.

    Returns
    -------
    ndarray of int, shape (n_modes,)
        +1 forward, -1 backward, 0 for a (nearly) straight-line orbit, which has no
        sense of whirl (a planar mode of a non-spinning isotropic system, whose
        degenerate pair the solver may return in any combination).
    """
    X, Y = shapes[..., 0], shapes[..., 1]
    dominant = np.argmax(np.abs(X) ** 2 + np.abs(Y) ** 2, axis=-1)
    Xd = np.take_along_axis(X, dominant[:, None], axis=-1)[:, 0]
    Yd = np.take_along_axis(Y, dominant[:, None], axis=-1)[:, 0]
    h = np.imag(np.conj(Xd) * Yd)
    planar = np.abs(h) <= PLANAR_TOL * (np.abs(Xd) ** 2 + np.abs(Yd) ** 2)
    return np.where(planar, 0, np.where(h < 0.0, 1, -1))


@dataclass(frozen=True, slots=True, kw_only=True)
class _BodyData:
    """What the labels need of one body, in the model's DOF numbering.

    Attributes
    ----------
    role : str
        ``"rotor"``, ``"ring"`` or the body's name.
    dofs : slice
        The body's DOFs (4 per station, contiguous).
    M, K : scipy.sparse.csr_matrix, shape (4 n_st, 4 n_st)
        The body's inertia and element stiffness.
    z : ndarray, shape (n_st,)
        Station positions, m, ascending.
    masses : ndarray, shape (n_st,)
        Each station's share of the translating mass (row sums of the x-x block of M), kg.
    lengths : ndarray, shape (n_st,)
        The length each station stands for (half of each element beside it), m.
    """

    role: str
    dofs: slice
    M: sp.csr_matrix = field(repr=False)
    K: sp.csr_matrix = field(repr=False)
    z: np.ndarray = field(repr=False)
    masses: np.ndarray = field(repr=False)
    lengths: np.ndarray = field(repr=False)


def _quadratic(A, q: np.ndarray) -> np.ndarray:
    """``Re(q_i^H A q_i)`` of each row ``q_i`` of ``q`` (n_modes, n), ``A`` sparse (n, n)."""
    return np.real(np.sum(np.conj(q) * (A @ q.T).T, axis=-1))


def _station_lengths(z: np.ndarray) -> np.ndarray:
    """Trapezoid weights of stations ``z`` (n_st,): half of each element beside each."""
    h = np.diff(z)
    return np.concatenate([h, [0.0]]) / 2 + np.concatenate([[0.0], h]) / 2


class ModeClassifier:
    """Whirl and shape labels of the modes of one model (body data computed once).

    Parameters
    ----------
    model : AssembledModel
    """

    def __init__(self, model: AssembledModel) -> None:
        dm = model.dof_map
        roles = {model.system.rotor.name: "rotor"}
        if model.system.ring is not None:
            roles[model.system.ring.name] = "ring"
        self._bodies = []
        for name in dm.bodies:
            mats = model.body_matrices(name)
            M = mats.M.tocsr()
            x = np.arange(0, M.shape[0], 4)
            z = dm.node_z[dm.body_nodes(name)]
            self._bodies.append(
                _BodyData(
                    role=roles.get(name, name),
                    dofs=dm.body_dofs(name),
                    M=M,
                    K=mats.K.tocsr(),
                    z=z,
                    masses=np.asarray(M[x][:, x].sum(axis=1)).ravel(),
                    lengths=_station_lengths(z),
                )
            )
        # x DOFs of the two ends of each connection (-1: ground)
        self._ends = np.full((len(model.system.connections), 2), -1, dtype=int)
        for c, conn in enumerate(model.system.connections):
            self._ends[c, 0] = dm.dof(conn.a.body, conn.a.station, 0)
            if conn.b is not None:
                self._ends[c, 1] = dm.dof(conn.b.body, conn.b.station, 0)
        self._pattern = model.pattern

    def energy_shares(self, shapes: np.ndarray) -> np.ndarray:
        """Share of each body in ``Q^H M Q`` for each mode.

        Parameters
        ----------
        shapes : ndarray, complex, shape (n_modes, n_dof)

        Returns
        -------
        ndarray, shape (n_modes, n_bodies)
            Rows sum to 1; columns in the order of the model's bodies.
        """
        energies = []
        for body in self._bodies:
            q = shapes[:, body.dofs]
            energies.append(_quadratic(body.M, q))
        e = np.stack(energies, axis=-1)
        return e / np.sum(e, axis=-1, keepdims=True)

    def ring_relative_motion(self, shapes: np.ndarray, whirl: np.ndarray) -> np.ndarray:
        """The ring's motion relative to the journal over the journal's own motion.

        Parameters
        ----------
        shapes : ndarray, complex, shape (n_modes, n_dof)
        whirl : ndarray of int, shape (n_modes,)

        Returns
        -------
        ndarray, shape (n_modes,)
            ``sqrt(sum m_r |w_ring - w_rotor|^2 / sum m_r |w_rotor|^2)`` over the ring's
            stations r (``inf`` where the journal stands still); NaN without a ring.
        """
        roles = [b.role for b in self._bodies]
        if "ring" not in roles or "rotor" not in roles:
            return np.full(shapes.shape[0], np.nan)
        rotor, ring = self._bodies[roles.index("rotor")], self._bodies[roles.index("ring")]
        w = {}
        for body in (rotor, ring):
            w[body.role] = _circle(shapes[:, body.dofs].reshape(shapes.shape[0], -1, 4), whirl)
        m = ring.masses
        journal = np.stack(
            [np.interp(ring.z, rotor.z, r.real) + 1j * np.interp(ring.z, rotor.z, r.imag)
             for r in w["rotor"]]
        )  # fmt: skip
        relative = np.sum(m * np.abs(w["ring"] - journal) ** 2, axis=-1)
        carried = np.sum(m * np.abs(journal) ** 2, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.sqrt(np.where(carried > 0, relative / carried, np.inf))

    def _owners(self, shapes: np.ndarray, whirl: np.ndarray) -> np.ndarray:
        """Index (into the model's bodies) of the body each mode is named after."""
        roles = [b.role for b in self._bodies]
        if "ring" in roles and "rotor" in roles:
            dofs = self._bodies[roles.index("ring")].dofs  # a contiguous slice, 4 per node
            q = shapes.reshape(shapes.shape[0], -1, 4)
            dominant = np.argmax(np.abs(q[..., 0]) ** 2 + np.abs(q[..., 1]) ** 2, axis=-1)
            on_ring = (dominant >= dofs.start // 4) & (dominant < dofs.stop // 4)
            ring_moves = on_ring & (self.ring_relative_motion(shapes, whirl) > 1.0)
            return np.where(ring_moves, roles.index("ring"), roles.index("rotor"))
        return np.argmax(self.energy_shares(shapes), axis=-1)

    def strain_energy_shares(
        self, shapes: np.ndarray, eigenvalues: np.ndarray, speeds: np.ndarray
    ) -> np.ndarray:
        """The strain-energy share eta of each body (see the module docstring).

        Parameters
        ----------
        shapes : ndarray, complex, shape (n_modes, n_dof)
        eigenvalues : ndarray, complex, shape (n_modes,)
            lambda of each mode, 1/s.
        speeds : ndarray, shape (n_modes,)
            Shaft speed of each mode, rad/s (the connections' coefficients are taken
            there).

        Returns
        -------
        ndarray, shape (n_modes, n_bodies)
            In [0, 1]; columns in the order of the model's bodies (NaN for a body
            and mode with neither strain nor connection forces).
        """
        speeds = np.asarray(speeds, dtype=float)
        grid, at = np.unique(speeds, return_inverse=True)
        K, C = self._pattern.coefficients(grid)  # (n_grid, n_conn, 2, 2)
        Z = K[at] + np.asarray(eigenvalues)[:, None, None, None] * C[at]
        padded = np.concatenate([shapes, np.zeros((shapes.shape[0], 2))], axis=1)
        a, b = self._ends[:, 0], np.where(self._ends[:, 1] < 0, shapes.shape[1], self._ends[:, 1])
        xy = np.arange(2)
        u = padded[:, a[:, None] + xy] - padded[:, b[:, None] + xy]  # (n_modes, n_conn, 2)
        supports = np.sum(np.abs(np.einsum("mci,mcij,mcj->mc", np.conj(u), Z, u)), axis=-1)
        out = []
        for body in self._bodies:
            q = shapes[:, body.dofs]
            strain = _quadratic(body.K, q)
            with np.errstate(invalid="ignore", divide="ignore"):
                out.append(strain / (strain + supports))
        return np.stack(out, axis=-1)

    def elastic_shares(self, shapes: np.ndarray, whirl: np.ndarray) -> np.ndarray:
        """The elastic share epsilon of each body's shape (see the module docstring).

        Parameters
        ----------
        shapes : ndarray, complex, shape (n_modes, n_dof)
        whirl : ndarray of int, shape (n_modes,)

        Returns
        -------
        ndarray, shape (n_modes, n_bodies)
            In [0, 1]; 0 for a straight line (and for a body that does not move);
            columns in the order of the model's bodies.
        """
        out = []
        for body in self._bodies:
            q = shapes[:, body.dofs].reshape(shapes.shape[0], -1, 4)
            out.append(_rigid_shape(_circle(q, whirl), body.z, body.lengths)[0])
        return np.stack(out, axis=-1)

    def shapes(
        self,
        shapes: np.ndarray,
        whirl: np.ndarray,
        eigenvalues: np.ndarray,
        speeds: np.ndarray,
    ) -> np.ndarray:
        """Labels such as ``"rotor conical"`` or ``"ring cylindrical"``.

        Parameters
        ----------
        shapes : ndarray, complex, shape (n_modes, n_dof)
        whirl : ndarray of int, shape (n_modes,)
            +1 forward, -1 backward, 0 planar (selects the circle ``X + iY`` or
            ``X - iY`` that describes each station).
        eigenvalues : ndarray, complex, shape (n_modes,)
            lambda of each mode, 1/s.
        speeds : ndarray, shape (n_modes,)
            Shaft speed of each mode, rad/s.

        Returns
        -------
        ndarray of str, shape (n_modes,)
        """
        owner = self._owners(shapes, whirl)
        held = self.strain_energy_shares(shapes, eigenvalues, speeds)
        labels = np.empty(shapes.shape[0], dtype=object)
        for b, body in enumerate(self._bodies):
            sel = np.flatnonzero(owner == b)
            if sel.size == 0:
                continue
            q = shapes[sel][:, body.dofs].reshape(sel.size, -1, 4)
            elastic, ends = _rigid_shape(_circle(q, whirl[sel]), body.z, body.lengths)
            bent = (elastic > BENDING_FRACTION) | (held[sel, b] > STRAIN_ENERGY_FRACTION)
            kind = np.where(bent, "bending", np.where(ends > 0.0, "cylindrical", "conical"))
            labels[sel] = [f"{body.role} {k}" for k in kind]
        return labels.astype(str)


def _circle(q: np.ndarray, whirl: np.ndarray) -> np.ndarray:
    """The dominant circle ``X + i sign Y`` of node shapes ``q`` (n_modes, n_st, 4)."""
    sign = np.where(whirl < 0, -1.0, 1.0)[:, None]
    return q[..., 0] + 1j * sign * q[..., 1]


def _rigid_shape(
    w: np.ndarray, z: np.ndarray, weights: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Elastic share epsilon and end-phase product of lateral shapes ``w`` (n_modes, n_st).

    ``weights`` (n_st,) are the station weights of the least-squares line.
    """
    z_c = np.sum(weights * z) / np.sum(weights)
    basis = np.stack([np.ones_like(z), z - z_c], axis=-1)  # (n_st, 2)
    sw = np.sqrt(weights)[:, None]
    coef, *_ = np.linalg.lstsq(sw * basis, (sw * w.T), rcond=None)  # (2, n_modes)
    fit = (basis @ coef).T
    norm = np.sum(weights * np.abs(w) ** 2, axis=-1)
    resid = np.sum(weights * np.abs(w - fit) ** 2, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        elastic = np.where(norm > 0.0, resid / norm, 0.0)
    ends = np.real(fit[:, 0] * np.conj(fit[:, -1]))
    return elastic, ends
