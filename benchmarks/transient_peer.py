"""The floating-ring Jeffcott run-up against the open code gerritnowald/transient_rotordynamic.

Run: ``.venv/bin/python benchmarks/transient_peer.py [--rtol R] [--atol A]``, and with the peer:
``TURBOROTOR_PEER=/tmp/peer TURBOROTOR_PEER_PYTHON=/tmp/peer_venv/bin/python ...``.

Runs the continuous run-up of ``examples/frb_jeffcott_peer.toml`` (10 to 2000 Hz at
200 Hz/s, the peer's films held at its clearances and viscosities) once to compile
and once timed, and prints its wall and CPU times, the ring speed ratio over
1000-2000 Hz and the whirl onset (an SSV above 1X and above 5 um in 0.1 s Hann
windows at the disc). Where ``TURBOROTOR_PEER`` names a checkout of the peer (e.g.
``git --git-dir=<mirror> archive HEAD | tar -x -C /tmp/peer``; never inside this
repository), its script ``run_Jeffcott_journal_bearing_floating_ring_short.py``
runs in the same session with ``TURBOROTOR_PEER_PYTHON`` (a separate environment
with numpy, scipy, numba and matplotlib), and the speed-up is printed: the peer's
own timing of its integration (it prints it; here read in CPU time, as ours, so that
other load on a shared machine does not enter) over ours after compilation.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from turborotor.io import load_model
from turborotor.nonlinear.continuous import continuous_run_up
from turborotor.nonlinear.held_films import held_films, petroff_ring_ratio
from turborotor.nonlinear.spectrogram import continuous_spectra, whirl_onset
from turborotor.units import rad_s_to_hz

ROOT = Path(__file__).parents[1]
PEER_SCRIPT = "run_Jeffcott_journal_bearing_floating_ring_short.py"
INNER, OUTER = (0.01, 0.0125, 0.02, 50e-6), (0.02, 0.02, 0.02, 70e-6)  # mu, R, L, c


def _films(model):
    ramp = model.analysis.transient.ramp
    return held_films(
        model, [ramp.start_speed, ramp.end_speed], inner_clearance=INNER[3],
        outer_clearance=OUTER[3], inner_viscosity=INNER[0], outer_viscosity=OUTER[0],
        ring_speed_ratio=petroff_ring_ratio(INNER, OUTER),
    )  # fmt: skip


def ours(rtol: float | None, atol: float | None = None) -> tuple[float, float]:
    """Run the turborotor run-up (compiled first); its wall and CPU times, s."""
    model = load_model(ROOT / "examples" / "frb_jeffcott_peer.toml")
    settings = model.analysis.transient
    if rtol is not None:
        settings = dataclasses.replace(settings, rtol=rtol)
    if atol is not None:
        settings = dataclasses.replace(settings, atol=atol)
    films = _films(model)
    short = dataclasses.replace(settings.ramp, end_speed=settings.ramp.start_speed + 200.0)
    continuous_run_up(model, films, dataclasses.replace(settings, ramp=short))  # compile
    wall, cpu = time.perf_counter(), time.process_time()
    ds = continuous_run_up(model, films, settings)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    spectra = continuous_spectra(ds, length=round(0.1 * settings.sample_rate))
    f = rad_s_to_hz(ds["speed_rad_s"].values)
    ratio = float(ds["ring_speed_ratio"].values[(f >= 1000) & (f <= 2000)].mean())
    disc = int(np.flatnonzero(spectra["station"].values == 1)[0])
    onset, end = (rad_s_to_hz(w) for w in whirl_onset(spectra, node=disc))
    print(
        f"turborotor: rtol {settings.rtol:g}, atol {settings.atol:g} m, "
        f"{int(ds['steps'].sum())} steps, {wall:.2f} s wall, {cpu:.2f} s CPU "
        f"(integration {float(ds['integrate_time'].sum()):.2f} s)"
    )
    print(
        f"  ring speed ratio 1000-2000 Hz {ratio:.4f} (peer 0.147); whirl at the disc "
        f"{onset:.0f}-{end:.0f} Hz (peer onset 376 Hz at its tolerance, 394 Hz converged)"
    )
    return wall, cpu


#: runs the peer's script unchanged, its clock read as this process's CPU time: on a
#: shared machine the CPU time of its integration compares with ours
_PEER_CPU = (
    "import runpy, sys, time; time.time = time.process_time; "
    "runpy.run_path(sys.argv[1], run_name='__main__')"
)


def peer(checkout: Path, python: str) -> float | None:
    """Run the peer's script; the CPU time of its integration, s (None if it failed)."""
    env = {**os.environ, "MPLBACKEND": "Agg"}
    start = time.perf_counter()
    done = subprocess.run(
        [python, "-c", _PEER_CPU, PEER_SCRIPT], cwd=checkout, env=env,
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    total = time.perf_counter() - start
    found = re.search(r"elapsed time:\s*([0-9.eE+-]+)", done.stdout)
    if done.returncode != 0 or found is None:
        print(f"peer failed (exit {done.returncode}):\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
        return None
    elapsed = float(found.group(1))
    print(
        f"peer: integration {elapsed:.2f} s CPU (its own timing, its numba compile within), "
        f"{total:.1f} s wall for the whole script"
    )
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rtol", type=float, default=None, help="default: the model file's")
    parser.add_argument("--atol", type=float, default=None, help="m; default: the model file's")
    args = parser.parse_args()
    _, cpu = ours(args.rtol, args.atol)
    checkout = os.environ.get("TURBOROTOR_PEER")
    if not checkout:
        print("TURBOROTOR_PEER not set: the peer was not run")
        return
    elapsed = peer(Path(checkout), os.environ.get("TURBOROTOR_PEER_PYTHON", sys.executable))
    if elapsed is not None:
        print(f"speed-up in CPU time: {elapsed / cpu:.1f}x (target 20x)")


if __name__ == "__main__":
    main()
