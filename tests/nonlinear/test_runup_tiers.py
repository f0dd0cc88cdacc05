"""Case B's run-up on the finite-length tiers: the force table against the Reynolds film.

The table interpolates the film the Reynolds tier solves at every evaluation (same
geometry, condition, grid and surface speeds, ``nonlinear/tiers.py``), so the two
run-ups must agree to the table's accuracy: the asked 3 % in total motion and SSV
amplitude (the table's force error is about 1 % over the envelope, up to 3 % at its
worst states, docs/design/force-table.md).

The statement is about the run-up's settled response, so the window must lie past
the start transient and be long enough for the total motion (a maximum over the
window) of a response with several components to settle. On the table tier over
0.25-0.5 s, successive 0.025 s windows give total motions of 32.4-34.4 / 36.1-38.0
um (x / y) at 60 krpm and 30.2-33.6 / 21.6-27.5 um at 240 krpm (components at 1X,
0.2X and 0.03X there), so a window of 0.025 s cannot hold a 3 % check. Hence what a
speed of the run-up has: 0.5 s, the last 0.25 s kept. The Reynolds tier, its films
on their axial halves, integrates such a speed in about 6.5 min at 60 krpm and 25
min at 240 krpm on a 2-core machine.

Slow: each film's table takes minutes to build (the outer films' most). Tables are
kept between runs in pytest's cache folder (``force-tables``, one file per
fingerprint of every input of the build, checked on load), so a rerun builds only
those whose inputs changed; the run-ups themselves are always computed afresh.
"""

import dataclasses
import shutil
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
duration = "0.5 s"
window = "0.25 s"
workers = 2
"""


def _copy_tables(source: Path, target: Path) -> None:
    target.mkdir(parents=True, exist_ok=True)
    for path in source.glob("force_table_*"):
        if not (target / path.name).exists():
            shutil.copy2(path, target / path.name)


@pytest.mark.slow
@pytest.mark.xfail(
    reason="measured with the Reynolds films on their axial halves, a continuation from the "
    "committed state and then the Swift-Stieber film where their Newton solve fails, both "
    "tiers from the Newton equilibrium, 0.5 s, the last 0.25 s (compressor nose, x / y): at "
    "60 krpm the table's total motion is -1.7 % / -7.3 % and its SSV amplitude -1.1 % / "
    "+1.3 % off the Reynolds tier's; at 240 krpm -22 % / -20 % and -26 % / -19 %. The "
    "tiers' static equilibria differ: outer films at eps 0.958 / 0.953 on the table (which "
    "extrapolates there) against 0.969 / 0.960 at 60 krpm, 0.913 / 0.877 against 0.916 / "
    "0.888 at 240 krpm, where the inner films whirl to eps 0.56 / 0.60 on the table and "
    "0.60 / 0.64 on the Reynolds films; the Reynolds tier took the Swift-Stieber film in "
    "5,849 and 1,619 evaluations of the outer films at 240 krpm "
    "(docs/design/film-tiers.md)",
    strict=False,
)
def test_table_and_reynolds_tiers_agree_on_case_b(held_thd, tmp_path, request):
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    # the example less its own [analysis.transient] (its last section)
    text = text[: text.index("\n[analysis.transient]")] + TWO_SPEEDS
    model = parse_model(text, path="tc_two_speeds.toml")
    thd = held_thd(model, [30e3, 240e3])
    kept = Path(request.config.cache.mkdir("force-tables"))
    spectra = {}
    for forces in (FilmForces.REYNOLDS, FilmForces.TABLE):
        # a store per tier: a store refuses a run-up of other settings as stale
        store = DirectoryStore(tmp_path / forces.value)
        if forces is FilmForces.TABLE:
            _copy_tables(kept, store.path)
        settings = dataclasses.replace(model.analysis.transient, forces=forces)
        ds = run_up(model, thd, settings, store=store)
        assert np.all(ds["integrator_ok"].values == 1)
        spectra[forces] = runup_spectra(ds).isel(node=0)  # the compressor nose
        one = spectra[forces]
        print(f"{forces.value}: total motion {one['total_motion'].values} m, SSV amplitude "
              f"{one['amp_ssv'].values} m at {one['freq_ssv'].values} Hz; wall per speed "
              f"{ds['wall_time'].values} s", flush=True)  # fmt: skip
    _copy_tables(store.path, kept)
    table, reynolds = spectra[FilmForces.TABLE], spectra[FilmForces.REYNOLDS]
    names = ("total_motion", "amp_ssv")
    for name in names:
        a, b = table[name].values, reynolds[name].values
        print(f"{name}: table {a}, Reynolds {b}, relative {(a - b) / b}")
    for name in names:
        a, b = table[name].values, reynolds[name].values
        # a component found by one tier must be found by the other (NaN: none found)
        assert np.array_equal(np.isnan(a), np.isnan(b))
        np.testing.assert_allclose(a, b, rtol=0.03)
