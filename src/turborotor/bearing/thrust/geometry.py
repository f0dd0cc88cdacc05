"""Geometry of a tapered-land thrust pad and its film.

A pad is an annular sector ``R_i <= r <= R_o``, ``0 <= theta <= beta`` of a ring
end face, with ``theta`` measured from the pad's leading edge in the direction in
which the collar moves. The taper (a ramp of constant depth across the radius)
runs from the leading edge to ``theta = beta_T``; a flat land follows it.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from turborotor.model._validate import require_positive

__all__ = ["EdgeCondition", "ThrustPadGeometry"]

#: relative tolerance for the agreement of a taper angle and a taper height given together
_TAPER_AGREEMENT = 1e-9


class EdgeCondition(enum.Enum):
    """Pressure condition on a radial edge (inner or outer radius) of a pad.

    ``AMBIENT`` holds the ambient pressure, ``SUPPLY`` the supply pressure, and
    ``SEALED`` closes the edge to flow (zero pressure gradient). ``SEALED`` on both
    edges removes side leakage and so reproduces the infinitely wide pad of
    classical slider theory; real pads use ``AMBIENT`` or ``SUPPLY``.

    A ``SUPPLY`` edge meets the ambient grooves in a pressure jump at its two
    corners: the flow exchanged there with the grooves is singular, so the
    leading-edge inflow and that edge's inflow are grid dependent one by one
    (their sum, the other flows and the load converge).
    """

    AMBIENT = "ambient"
    SUPPLY = "supply"
    SEALED = "sealed"


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustPadGeometry:
    """A set of identical tapered-land thrust pads on one face, SI units.

    Film thickness, with ``C_MIN`` the land film (an operating quantity, not part
    of the geometry) and ``R_m = (R_i + R_o)/2``:

    .. math::

        h(\\theta) = C_{MIN} + \\alpha R_m (\\beta_T - \\theta),
            \\quad 0 \\le \\theta \\le \\beta_T; \\qquad
        h = C_{MIN}, \\quad \\beta_T < \\theta \\le \\beta

    The taper depth ``delta = alpha R_m beta_T`` is constant across the radius [1]_.

    Parameters
    ----------
    n_pads : int
        Number of identical pads on the face.
    inner_radius, outer_radius : float
        Pad radii R_i < R_o, m.
    pad_arc : float
        Pad arc beta, rad; the pads must fit on the face (``n_pads beta <= 2 pi``).
    taper_fraction : float
        beta_T / beta, in (0, 1]; 1 is a plane inclined pad without a land.
    taper_angle : float, optional
        Circumferential taper angle alpha, rad.
    taper_height : float, optional
        Taper depth delta at the leading edge, m. Give ``taper_angle`` or
        ``taper_height``; the other follows from ``delta = alpha R_m beta_T``. Both
        may be given if they agree (relative 1e-9). A negative value describes a
        taper that rises above the land (the film diverges in the direction of
        motion); the solver then rejects any ``C_MIN <= -delta``.
    inner_edge, outer_edge : EdgeCondition
        Conditions on the radial edges. The leading and trailing edges open onto
        the oil grooves between pads and are always at ambient pressure.
    ambient_pressure : float
        Pressure of the grooves and of ``AMBIENT`` edges, Pa (gauge 0 by default).
    supply_pressure : float
        Pressure of ``SUPPLY`` edges, Pa.

    References
    ----------
    .. [1] Spec page 05, Case A, note on the thrust pad; spec page 02, Thrust bearings.
    """

    n_pads: int
    inner_radius: float
    outer_radius: float
    pad_arc: float
    taper_fraction: float
    taper_angle: float | None = None
    taper_height: float | None = None
    inner_edge: EdgeCondition = EdgeCondition.AMBIENT
    outer_edge: EdgeCondition = EdgeCondition.AMBIENT
    ambient_pressure: float = 0.0
    supply_pressure: float = 0.0

    def __post_init__(self) -> None:
        if isinstance(self.n_pads, bool) or not isinstance(self.n_pads, int) or self.n_pads < 1:
            raise ValueError(f"n_pads must be a positive integer, got {self.n_pads!r}")
        require_positive("inner_radius", self.inner_radius)
        require_positive("outer_radius", self.outer_radius)
        if self.inner_radius >= self.outer_radius:
            raise ValueError(
                f"inner_radius ({self.inner_radius:g} m) must be smaller than "
                f"outer_radius ({self.outer_radius:g} m)"
            )
        require_positive("pad_arc", self.pad_arc)
        if self.n_pads * self.pad_arc > 2.0 * math.pi * (1.0 + 1e-12):
            raise ValueError(
                f"pad_arc ({self.pad_arc:g} rad) times n_pads ({self.n_pads}) exceeds 2 pi: "
                "the pads overlap"
            )
        require_positive("taper_fraction", self.taper_fraction)
        if self.taper_fraction > 1.0:
            raise ValueError(
                f"taper_fraction (beta_T/beta) must not exceed 1 (beta_T > beta), "
                f"got {self.taper_fraction:g}"
            )
        for name in ("ambient_pressure", "supply_pressure"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value)):
                raise ValueError(f"{name} must be a finite number, got {value!r}")
        for name in ("inner_edge", "outer_edge"):
            if not isinstance(getattr(self, name), EdgeCondition):
                raise ValueError(f"{name} must be an EdgeCondition, got {getattr(self, name)!r}")
        for name in ("inner_radius", "outer_radius", "pad_arc", "taper_fraction"):
            object.__setattr__(self, name, float(getattr(self, name)))
        for name in ("ambient_pressure", "supply_pressure"):
            object.__setattr__(self, name, float(getattr(self, name)))
        self._settle_taper()

    def _settle_taper(self) -> None:
        """Check the taper inputs and fill in the one that was not given."""
        alpha, delta = self.taper_angle, self.taper_height
        if alpha is None and delta is None:
            raise ValueError("give taper_angle (alpha, rad) or taper_height (delta, m)")
        for name, value in (("taper_angle", alpha), ("taper_height", delta)):
            if value is not None and not (isinstance(value, int | float) and math.isfinite(value)):
                raise ValueError(f"{name} must be a finite number, got {value!r}")
        lever = self.mean_radius * self.taper_fraction * self.pad_arc
        if alpha is None:
            alpha = delta / lever
        elif delta is None:
            delta = alpha * lever
        elif not math.isclose(alpha * lever, delta, rel_tol=_TAPER_AGREEMENT, abs_tol=1e-18):
            raise ValueError(
                f"taper_angle ({alpha:g} rad) and taper_height ({delta:g} m) disagree: "
                f"alpha R_m beta_T = {alpha * lever:g} m; give only one of them"
            )
        if abs(alpha) >= 0.5 * math.pi:
            raise ValueError(f"taper_angle must lie in (-pi/2, pi/2), got {alpha:g} rad")
        object.__setattr__(self, "taper_angle", float(alpha))
        object.__setattr__(self, "taper_height", float(delta))

    # --- derived quantities -------------------------------------------------------------
    @property
    def mean_radius(self) -> float:
        """R_m = (R_i + R_o)/2, m."""
        return 0.5 * (self.inner_radius + self.outer_radius)

    @property
    def taper_arc(self) -> float:
        """beta_T, rad."""
        return self.taper_fraction * self.pad_arc

    @property
    def pad_area(self) -> float:
        """Area of one pad, beta (R_o^2 - R_i^2)/2, m^2."""
        return 0.5 * self.pad_arc * (self.outer_radius**2 - self.inner_radius**2)

    @property
    def slope(self) -> float:
        """-dh/dtheta on the taper, alpha R_m, m/rad."""
        return self.taper_angle * self.mean_radius

    def min_film(self, c_min: float) -> float:
        """Smallest film over the pad for land film ``c_min``, m."""
        return c_min + min(0.0, self.taper_height)

    def check_film(self, c_min: float) -> None:
        """Raise ``ValueError`` unless ``c_min`` gives a positive film everywhere."""
        require_positive("c_min", c_min)
        if self.min_film(c_min) <= 0.0:
            raise ValueError(
                f"taper_angle {self.taper_angle:g} rad (taper_height {self.taper_height:g} m) "
                f"with c_min {c_min:g} m gives a non-positive film at the leading edge "
                f"(h = c_min + alpha R_m beta_T = {self.min_film(c_min):g} m)"
            )

    def film(self, theta: np.ndarray, c_min: float) -> np.ndarray:
        """Film thickness h(theta), m, for ``theta`` in [0, beta] (rad)."""
        theta = np.asarray(theta, dtype=float)
        return c_min + self.slope * np.clip(self.taper_arc - theta, 0.0, None)

    def film_integral(self, a: np.ndarray, b: np.ndarray, c_min: float, power: int) -> np.ndarray:
        """Exact integral of ``h(theta)**power`` from ``a`` to ``b`` (rad), for power 3 or -1.

        The film is piecewise linear with its kink at ``beta_T``; each piece is
        integrated in closed form, written so that it stays accurate as the taper
        vanishes.
        """
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
        kink = self.taper_arc
        lo_taper, hi_taper = np.minimum(a, kink), np.minimum(b, kink)
        lo_land, hi_land = np.maximum(a, kink), np.maximum(b, kink)
        taper = _linear_piece(
            hi_taper - lo_taper, self.film(lo_taper, c_min), self.film(hi_taper, c_min), power
        )
        return taper + (hi_land - lo_land) * float(c_min) ** power


def _linear_piece(length: np.ndarray, ha: np.ndarray, hb: np.ndarray, power: int) -> np.ndarray:
    """Integral of h**power over ``length`` where h varies linearly from ``ha`` to ``hb``."""
    if power == 3:
        # (ha^4 - hb^4) / (4 (ha - hb)) per unit length, without the 0/0 of a flat piece
        return length * (ha**3 + ha**2 * hb + ha * hb**2 + hb**3) / 4.0
    if power == -1:
        # ln(ha/hb)/(ha - hb) = log1p(x)/(x hb), x = (ha - hb)/hb; -> 1/hb as x -> 0
        x = (ha - hb) / hb
        small = np.abs(x) < 1e-8
        ratio = np.where(small, 1.0 - 0.5 * x, np.log1p(x) / np.where(small, 1.0, x))
        return length * ratio / hb
    raise ValueError(f"power must be 3 or -1, got {power}")
