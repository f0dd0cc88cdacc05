"""Cross-code check: the floating-ring Jeffcott run-up of gerritnowald/transient_rotordynamic.

The model is examples/frb_jeffcott_peer.toml (the peer's parameters, its films held
at its clearances and viscosities); the run-up goes from 10 Hz to 2000 Hz at
200 Hz/s as the peer's does from rest. The reference numbers are those measured by
running the peer's script (commit 1aaa61f), recorded in the project's note
``shared/reference/peer_frb_jeffcott.md``:

- its ring speed ratio oscillates (its ring speed equation is second order) about
  the torque balance; its mean over 1000-2000 Hz shaft speed is 0.147;
- large forward inner-film whirl (an SSV peak above 1X and above 5 um in 0.1 s Hann
  windows) sets in at 376 Hz at its tolerance (rtol = atol = 1e-6) and at 394 Hz at
  1e-8 / 1e-11 (the onset moves 8-10 Hz per decade of tolerance);
- whirl frequencies at 450 / 600 / 750 Hz shaft speed: 246 / 258 / 265 Hz.
"""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import load_model
from turborotor.nonlinear.continuous import continuous_run_up
from turborotor.nonlinear.held_films import held_films, petroff_ring_ratio
from turborotor.nonlinear.spectrogram import continuous_spectra, whirl_onset
from turborotor.units import rad_s_to_hz

ROOT = Path(__file__).parents[2]

PEER_RING_RATIO_1000_2000_HZ = 0.147
PEER_ONSET_HZ = {"its tolerance": 376.0, "converged": 394.0}
PEER_WHIRL_HZ = {450.0: 246.0, 600.0: 258.0, 750.0: 265.0}


@pytest.fixture(scope="module")
def peer_runup():
    model = load_model(ROOT / "examples" / "frb_jeffcott_peer.toml")
    inner, outer = (0.01, 0.0125, 0.02, 50e-6), (0.02, 0.02, 0.02, 70e-6)  # mu, R, L, c
    ramp = model.analysis.transient.ramp
    films = held_films(
        model, [ramp.start_speed, ramp.end_speed], inner_clearance=inner[3],
        outer_clearance=outer[3], inner_viscosity=inner[0], outer_viscosity=outer[0],
        ring_speed_ratio=petroff_ring_ratio(inner, outer),
    )  # fmt: skip
    ds = continuous_run_up(model, films)
    # 0.1 s Hann windows, as the note's criterion
    return ds, continuous_spectra(ds, length=round(0.1 * ds.attrs["sample_rate_hz"]))


@pytest.mark.slow
def test_ring_speed_ratio_and_whirl_onset_agree_with_the_peer(peer_runup):
    ds, spectra = peer_runup
    assert np.all(ds["integrator_ok"].values == 1)
    f = rad_s_to_hz(ds["speed_rad_s"].values)
    ratio = float(ds["ring_speed_ratio"].values[(f >= 1000) & (f <= 2000)].mean())
    # within 5 % (asked): our ring speed is first order and settles; the peer's mean
    # over its undamped oscillation about the same balance (the note)
    assert ratio == pytest.approx(PEER_RING_RATIO_1000_2000_HZ, rel=0.05)
    disc = int(np.flatnonzero(spectra["station"].values == 1)[0])
    onset, end = (rad_s_to_hz(w) for w in whirl_onset(spectra, node=disc))
    # within 5 % (asked) of both the peer's onsets: the window hop is 10 Hz of shaft
    # speed (2.5 %), and the peer's own onset moves by 18 Hz with its tolerance
    for hz in PEER_ONSET_HZ.values():
        assert onset == pytest.approx(hz, rel=0.05)
    assert end > 800.0  # the whirl spans 376-844 Hz at the journal in the peer
    one = spectra.isel(node=disc).sel(direction="y")
    w = rad_s_to_hz(spectra["speed_rad_s"].values)
    for shaft, whirl in PEER_WHIRL_HZ.items():
        k = int(np.argmin(np.abs(w - shaft)))
        # the bin width of a 0.1 s window is 10 Hz: within one bin
        assert float(one["freq_ssv"][k]) == pytest.approx(whirl, abs=10.0)
