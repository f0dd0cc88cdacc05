"""Cost of the transient core: 0.5 s of motion of a ~40-DOF rotor on 4 short-bearing films.

A lumped rotor of 19 stations (x, y each; 0.11 kg, neighbour springs) on two full
floating rings (2 DOF and a spin state each), inner films journal-ring and outer
films ring-casing (short bearing, tier (i)), gravity and imbalance, at 240 krpm,
sampled at 20 samples per revolution. Prints, per integrator, the first call in
this process (compilation or cache load included) and a second call, with the
settings used before (``old``: rtol 1e-6, atol 1e-10 m, a Jacobian every step)
and the present ones (``new``: rtol and position atol 3e-4 of the smallest
clearance, velocities atol * 4 Omega, a Jacobian held up to 10 steps), and the
change of the largest journal excursion in the second half between the two.

    PYTHONPATH=src python benchmarks/transient_core.py
"""

from __future__ import annotations

import time

import numpy as np

from turborotor.nonlinear import FilmElement, Method, TransientSystem, integrate
from turborotor.units import rpm_to_rad_s

N_STATIONS, BEARINGS = 19, (4, 14)
SPEED = rpm_to_rad_s(240_000.0)
RATIO = 0.3  # starting ring speed ratio


def build() -> tuple[TransientSystem, np.ndarray]:
    n_rotor = 2 * N_STATIONS
    n = n_rotor + 4
    m_station, k_link, m_ring = 0.11 / N_STATIONS, 5e7, 3e-3
    M = np.diag(np.r_[np.full(n_rotor, m_station), np.full(4, m_ring)])
    K = np.zeros((n, n))
    for s in range(N_STATIONS - 1):
        for a in range(2):
            i, j = 2 * s + a, 2 * (s + 1) + a
            K[np.ix_([i, j], [i, j])] += k_link * np.array([[1, -1], [-1, 1]])
    C = 1e-5 * K  # light structural damping
    G = np.zeros((n, n))
    films, ring_g = [], []
    for b, station in enumerate(BEARINGS):
        pj, pr = np.zeros((2, n)), np.zeros((2, n))
        pj[0, 2 * station], pj[1, 2 * station + 1] = 1.0, 1.0
        pr[0, n_rotor + 2 * b], pr[1, n_rotor + 2 * b + 1] = 1.0, 1.0
        films.append(FilmElement(inner_map=pj, outer_map=pr, radius=3e-3, length=4.3e-3,
                                 clearance=7.5e-6, viscosity=5e-3, outer_spin=b))  # fmt: skip
        films.append(FilmElement(inner_map=pr, radius=5e-3, length=6e-3, clearance=30e-6,
                                 viscosity=5e-3, inner_speed_ratio=0.0, inner_spin=b))  # fmt: skip
        ring_g.append(np.zeros((n, n)))
    f0 = -9.81 * np.diag(M) * (np.arange(n) % 2 == 1)
    u = np.zeros(n, complex)
    for station, me in ((0, 0.6e-7), (N_STATIONS - 1, 0.6e-7)):
        u[2 * station], u[2 * station + 1] = me, -1j * me
    system = TransientSystem(M=M, C=C, K=K, G=G, speed=SPEED, static_force=f0, imbalance=u,
                             films=tuple(films), ring_gyroscopic=tuple(ring_g),
                             spin_inertia=(5e-8, 5e-8))  # fmt: skip
    y0 = np.zeros(system.n_state)
    y0[2 * n :] = RATIO * SPEED
    return system, y0


SETTINGS = {
    "old": (1e-6, 1e-10, 1e-10 * SPEED, 1),
    "new": (3e-4, 3e-4 * 7.5e-6, 3e-4 * 7.5e-6 * 4 * SPEED, 10),
}


def main() -> None:
    system, y0 = build()
    n_state = system.n_state
    rate = 20 * SPEED / (2 * np.pi)
    print(f"{system.n} DOFs, {len(system.films)} films, state {n_state}, 240 krpm, "
          f"0.5 s at {rate:.0f} samples/s")  # fmt: skip
    excursion = {}
    for method in (Method.ROS34PW2, Method.DOPRI5):
        for name, (rtol, a_q, a_v, age) in SETTINGS.items():
            atol = np.r_[np.full(system.n, a_q), np.full(system.n, a_v), np.full(2, 1e-3)]
            for _call in ("first", "second"):
                start = time.perf_counter()
                cpu = time.process_time()
                r = integrate(system, y0, t1=0.5, sample_rate=rate, rtol=rtol, atol=atol,
                              method=method, max_steps=3_000_000, jacobian_age=age)  # fmt: skip
                total = time.perf_counter() - start
                cpu = time.process_time() - cpu
            a = r.attrs
            nf = a["derivative_evaluations"] * len(system.films)
            keep = r.time.values >= 0.25
            excursion[method, name] = np.abs(r.y.values[keep, 8:10]).max()
            print(f"{method.value:9s} {name} second call {total:6.2f} s (cpu {cpu:6.2f} s)"
                  f" steps {a['steps']} rejected {a['rejected']} f-evals"
                  f" {a['derivative_evaluations']} jac {a['jacobian_evaluations']}"
                  f" us/step {1e6 * cpu / a['steps']:.1f} film evals/s {nf / cpu:.3g}"
                  f" ring ratio {r.y.values[-1, -1] / SPEED:.3f} status {a['status']}")  # fmt: skip
        change = excursion[method, "new"] / excursion[method, "old"] - 1
        print(f"{method.value:9s} journal excursion new vs old: {change:+.1e}")


if __name__ == "__main__":
    main()
