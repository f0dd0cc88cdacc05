"""Transient cost and accuracy on the reduced Case B rotor: 0.5 s of motion per speed.

Case B (``examples/tc_sfrb.toml``): the rotor (60 elements) and its semi-floating
ring (20 elements) reduced by Craig-Bampton to 40 coordinates; four short-bearing
films (tier (i)): the inner films from the journal stations (rotor CB, TB) to the
ring stations (clearance 7.5 um, radius 3 mm, the model's inner lengths), the
outer films from the ring stations to the casing (clearance 40 um, radius
5.46 mm, the outer lengths). The ring is pinned (no spin state); as the model
file says (``ring_support = "equivalent_spin"``), the pin is represented by a
ring surface speed of ``ring_spin_ratio`` = 0.01 of the shaft speed in the outer
films (their small hydrodynamic stiffness; the inner films see a still ring),
as in :func:`~turborotor.nonlinear.static_estimate`.
Gravity, the model's four imbalances, structural damping ``C = beta K`` (1 % of
critical at the second free-free mode, 4328 Hz). The start is the static
equilibrium (Newton on the films, started from the short-bearing estimate).

For each speed (30, 120, 240 krpm by default) and integrator it prints the wall
and CPU time of 0.5 s of motion, steps per revolution, film evaluations per
second, and the total motion (0-pk, compressor nose, over the second half) and
SSV amplitude (largest DFT line between 0.05X and 0.9X) with their change
against a run at a tolerance ten times tighter (fresh Jacobians). ``--old`` adds
the settings used before (rtol 1e-6, atol 1e-10 m, a Jacobian every step).

This builder of a :class:`~turborotor.nonlinear.TransientSystem` from a model is
the benchmark's own (a stand-in until the pipeline provides one).

    PYTHONPATH=src python benchmarks/transient_case_b.py [--speeds 30 120 240] [--old]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from turborotor.io import load_model
from turborotor.linear.unbalance import imbalance_forces
from turborotor.nonlinear import (
    FilmElement,
    Method,
    ShortFilm,
    TransientSystem,
    integrate,
    static_equilibrium,
    static_estimate,
)
from turborotor.rotor import assemble
from turborotor.rotor.reduction import Reduction, reduce_model
from turborotor.units import rad_s_to_hz, rpm_to_rad_s

MODEL = Path(__file__).resolve().parents[1] / "examples" / "tc_sfrb.toml"
GRAVITY = 9.80665
VISCOSITY = {"inner": 5e-3, "outer": 6.4e-3}  # Pa s, hot inner films; outer near supply
ZETA, F_REF = 0.01, 4328.0  # structural damping ratio at the second free-free mode, Hz
DURATION = 0.5
SAMPLES_PER_REV = 20
#: tolerance of the runs, relative and as a fraction of the smallest clearance (the
#: position atol; velocities atol * 4 Omega): 3e-4 measured 2e-3 (60 krpm) and
#: 3e-4 (30, 240 krpm) error in total motion against 1e-5
TOL = 3e-4
JACOBIAN_AGE = 10


class CaseB:
    """The reduced model and what a speed's TransientSystem needs from it."""

    def __init__(self) -> None:
        model = load_model(MODEL)
        full = assemble(model.system)
        red = reduce_model(full, Reduction())
        self.red, self.model = red, model
        geom = model.bearing.system
        lengths = {b.name: (b.inner_length, b.outer_length) for b in geom.bearings}
        n = red.n_dof
        self.n = n
        ratio = self.ratio = geom.ring_spin_ratio
        films = []
        for conn in model.system.connections:
            inner = conn.b is not None
            length = lengths[conn.bearing][0 if inner else 1]
            pa = self._rows(conn.a)
            film = {"inner_map": pa, "length": length, "inner_speed_ratio": 1.0,
                    "outer_speed_ratio": 0.0}  # fmt: skip
            if inner:
                film.update(outer_map=self._rows(conn.b), radius=geom.shaft_diameter / 2,
                            clearance=(geom.ring_bore - geom.shaft_diameter) / 2,
                            viscosity=VISCOSITY["inner"])  # fmt: skip
            else:
                film.update(radius=geom.ring_outer_diameter / 2,
                            clearance=(geom.casing_bore - geom.ring_outer_diameter) / 2,
                            viscosity=VISCOSITY["outer"], inner_speed_ratio=ratio)  # fmt: skip
            films.append(film)
        self.films = films
        self.clearance_min = min(f["clearance"] for f in films)
        r_y = np.zeros(full.n_dof)
        for body in (model.system.rotor, model.system.ring):
            for st in range(body.n_stations):
                r_y[full.dof_map.dof(body.name, st, "y")] = 1.0
        self.f0 = red.reduce_forces(-GRAVITY * (full.M @ r_y))
        self.u = red.reduce_forces(imbalance_forces(full, model.system.imbalances))
        beta = 2 * ZETA / (2 * np.pi * F_REF)
        self.C = beta * np.asarray(red.K)
        nose = 3  # compressor nose face (the model file's rotor.stations)
        T = red.T.tocsr()
        self.nose = np.vstack([T[full.dof_map.dof("rotor", nose, d)].toarray() for d in "xy"])
        self.w_max = float(
            np.sqrt(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(red.M, red.K)))))
        )

    def _rows(self, ref) -> np.ndarray:
        p = np.zeros((2, self.n))
        p[0, self.red.dof(ref.body, ref.station, "x")] = 1.0
        p[1, self.red.dof(ref.body, ref.station, "y")] = 1.0
        return p

    def system(self, speed: float) -> TransientSystem:
        red = self.red
        return TransientSystem(M=red.M, C=self.C, K=red.K, G=red.G, speed=speed,
                               static_force=self.f0, imbalance=self.u,
                               films=tuple(FilmElement(**f) for f in self.films))  # fmt: skip

    def start(self, system: TransientSystem) -> np.ndarray:
        """Static equilibrium from the short-bearing estimate, zero velocities."""
        short = {}
        for conn, f in zip(self.model.system.connections, self.films, strict=True):
            short[conn.name] = ShortFilm(
                radius=f["radius"],
                length=f["length"],
                clearance=f["clearance"],
                viscosity=f["viscosity"],
            )
        est = static_estimate(self.model.system, short, system.speed,
                              outer_spin_ratio=self.ratio)  # fmt: skip
        q0 = np.zeros(system.n)
        for conn in self.model.system.connections:
            label = conn.bearing
            pos = est.journal_position[label] if conn.b is not None else est.ring_position[label]
            q0[self.red.dof(conn.a.body, conn.a.station, "x")] = pos[0]
            q0[self.red.dof(conn.a.body, conn.a.station, "y")] = pos[1]
        q = static_equilibrium(system, q0, tol=1e-8)  # 1e-12 is below the round-off here
        return np.r_[q, np.zeros(system.n)]

    def atol(self, system: TransientSystem, position: float) -> np.ndarray:
        """``position`` (m) on every coordinate, ``position * w`` on the velocities.

        ``w`` is the highest frequency the motion is resolved at: the larger of
        the shaft speed and the highest undamped frequency of the free-free model
        would make the tolerance on velocities needlessly loose for the slow modes;
        here the shaft speed times four (up to the 4X content of the orbit).
        """
        w = 4.0 * system.speed
        return np.r_[np.full(system.n, position), np.full(system.n, position * w)]

    def metrics(self, r, speed: float) -> tuple[float, float]:
        """Total motion (0-pk) and SSV amplitude at the compressor nose, m."""
        y = r.y.values
        keep = r.time.values >= 0.5 * float(r.time.values[-1])
        xy = y[keep, : self.n] @ self.nose.T
        z = xy[:, 0] + 1j * xy[:, 1]
        z = z - z.mean()
        total = float(np.abs(z).max())
        x = xy[:, 1] - xy[:, 1].mean()
        spec = 2 * np.abs(np.fft.rfft(x)) / x.size
        freq = np.fft.rfftfreq(x.size, d=float(r.time.values[1] - r.time.values[0]))
        f1 = rad_s_to_hz(speed)
        band = (freq > 0.05 * f1) & (freq < 0.9 * f1)
        ssv = float(spec[band].max()) if band.any() else 0.0
        return total, ssv


def run(case: CaseB, system, y0, method, rtol, atol, **kw):
    rate = SAMPLES_PER_REV * rad_s_to_hz(system.speed)
    c0 = time.process_time()
    r = integrate(system, y0, t1=DURATION, sample_rate=rate, rtol=rtol, atol=atol, method=method,
                  max_steps=5_000_000, **kw)  # fmt: skip
    r.attrs["cpu_time"] = time.process_time() - c0
    return r


def report(case, r, speed, ref=None, label=""):
    a = r.attrs
    revs = DURATION * rad_s_to_hz(speed)
    total, ssv = case.metrics(r, speed)
    nf = a["derivative_evaluations"] * len(case.films)
    line = (f"  {label:28s} wall {a['wall_time']:7.2f} s cpu {a['cpu_time']:7.2f} s "
            f"steps/rev {a['steps'] / revs:6.1f} rej {a['rejected']:5d} "
            f"us/step {1e6 * a['cpu_time'] / max(a['steps'], 1):6.1f} "
            f"film evals/s {nf / max(a['cpu_time'], 1e-9):.3g} "
            f"total {1e6 * total:7.3f} um ssv {1e6 * ssv:7.3f} um")  # fmt: skip
    if ref is not None:
        t_ref, s_ref = case.metrics(ref, speed)
        d_ssv = abs(ssv - s_ref) / max(t_ref, 1e-30)
        line += f" | d_total {abs(total / t_ref - 1):.1e} d_ssv {d_ssv:.1e}"
    if a["status"] != "ok":
        line += f" STATUS {a['status']}"
    print(line, flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+", default=[30, 120, 240], help="krpm")
    parser.add_argument("--old", action="store_true", help="also the earlier settings")
    parser.add_argument("--no-dopri", action="store_true", help="skip the explicit method")
    args = parser.parse_args()
    case = CaseB()
    print(f"reduced Case B: {case.n} coordinates, {len(case.films)} films, "
          f"highest free-free frequency {rad_s_to_hz(case.w_max):.0f} Hz; CPU times are "
          f"process times (the machine is shared), wall times as measured")  # fmt: skip
    pos = TOL * case.clearance_min
    methods = [Method.ROS34PW2] + ([] if args.no_dopri else [Method.DOPRI5])
    for krpm in args.speeds:
        speed = rpm_to_rad_s(1e3 * krpm)
        system = case.system(speed)
        y0 = case.start(system)
        for method in methods:  # compile or load the cache outside the timings
            integrate(system, y0, t1=1e-4, sample_rate=1e5, method=method)
        print(f"{krpm:.0f} krpm ({DURATION * rad_s_to_hz(speed):.0f} revolutions)")
        ref = run(case, system, y0, Method.ROS34PW2, 0.1 * TOL, case.atol(system, 0.1 * pos))
        report(case, ref, speed, label="ros34pw2 reference (tol/10)")
        for method in methods:
            r = run(case, system, y0, method, TOL, case.atol(system, pos),
                    jacobian_age=JACOBIAN_AGE)  # fmt: skip
            report(case, r, speed, ref, label=f"{method.value} tol {TOL:.0e}")
        if args.old:
            atol_old = np.r_[np.full(system.n, 1e-10), np.full(system.n, 1e-10 * speed)]
            r = run(case, system, y0, Method.ROS34PW2, 1e-6, atol_old)
            report(case, r, speed, ref, label="ros34pw2 old (1e-6, 1e-10 m)")


if __name__ == "__main__":
    main()
