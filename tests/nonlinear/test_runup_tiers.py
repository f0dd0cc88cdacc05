"""Case B's run-up on the finite-length tiers: the force table against the Reynolds film.

The table interpolates the film the Reynolds tier solves at every evaluation (same
geometry, condition, grid and surface speeds, ``nonlinear/tiers.py``), so the two
run-ups must agree to the table's accuracy: the asked 3 % in total motion and SSV
amplitude (the table's force error is about 1 % over the envelope, up to 3 % at its
worst states, docs/design/force-table.md). Slow: each film's table takes minutes to
build (the outer films' most), and the Reynolds run solves four films per
evaluation.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from turborotor.io import parse_model
from turborotor.io.store import DirectoryStore
from turborotor.model import FilmForces
from turborotor.nonlinear.runup import run_up
from turborotor.nonlinear.spectra import runup_spectra

ROOT = Path(__file__).parents[2]

TWO_SPEEDS = """
[analysis.transient]
speeds = ["60 krpm", "240 krpm"]
duration = "0.05 s"
window = "0.025 s"
workers = 1
"""


@pytest.mark.slow
def test_table_and_reynolds_tiers_agree_on_case_b(held_thd, tmp_path):
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    # the example less its own [analysis.transient] (its last section)
    text = text[: text.index("\n[analysis.transient]")] + TWO_SPEEDS
    model = parse_model(text, path="tc_two_speeds.toml")
    thd = held_thd(model, [30e3, 240e3])
    store = DirectoryStore(tmp_path / "store")
    spectra = {}
    for forces in (FilmForces.TABLE, FilmForces.REYNOLDS):
        settings = dataclasses.replace(model.analysis.transient, forces=forces)
        ds = run_up(model, thd, settings, store=store)
        assert np.all(ds["integrator_ok"].values == 1)
        spectra[forces] = runup_spectra(ds).isel(node=0)  # the compressor nose
    table, reynolds = spectra[FilmForces.TABLE], spectra[FilmForces.REYNOLDS]
    for name in ("total_motion", "amp_ssv"):
        a, b = table[name].values, reynolds[name].values
        print(f"{name}: table {a}, Reynolds {b}, relative {(a - b) / b}")
        np.testing.assert_allclose(a, b, rtol=0.03)
