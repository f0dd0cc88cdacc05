"""Case B's run-up on the finite-length tiers: the force table against the Reynolds film.

The table interpolates the film the Reynolds tier solves at every evaluation (same
geometry, condition, grid and surface speeds, ``nonlinear/tiers.py``), so the two
run-ups must agree to the table's accuracy: the asked 3 % in total motion and SSV
amplitude. Along the run-ups' trajectories the tables lie within 0.16-0.67 %
(median) and 0.30-1.9 % (rms) of the film solved from scratch (the last test here;
docs/design/force-table.md).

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
from turborotor.nonlinear import runup
from turborotor.nonlinear.build import thd_films
from turborotor.nonlinear.runup import run_up
from turborotor.nonlinear.spectra import runup_spectra
from turborotor.nonlinear.tiers import tier_films
from turborotor.units import rpm_to_rad_s

ROOT = Path(__file__).parents[2]

ONE_SPEED = """
[analysis.transient]
speeds = ["{krpm} krpm"]
duration = "0.5 s"
window = "0.25 s"
workers = 1
"""


def _copy_tables(source: Path, target: Path) -> None:
    target.mkdir(parents=True, exist_ok=True)
    for path in source.glob("force_table_*"):
        if not (target / path.name).exists():
            shutil.copy2(path, target / path.name)


#: why the 240 krpm speed is expected to fail the 3 % check
GAP_AT_240_KRPM = (
    "measured with the run-up's table axes and the build's mending of nodes on another "
    "branch (tables within 0.21-0.67 % median, 0.30-1.9 % rms of the film from scratch along "
    "the table tier's trajectory), both tiers from the Newton "
    "equilibrium, 0.5 s, the last 0.25 s (compressor nose, x / y): the table's total motion "
    "is -11.6 % / -19.4 % and its SSV amplitude +1.4 % / +6.7 % off the Reynolds tier's "
    "(SSV at 133 / 800 Hz against 130 / 796 Hz), while the rms motion agrees within "
    "-0.9 % / +1.6 %: the Reynolds signal has more power outside its four strongest lines "
    "(13 % / 18 % against 9 % / 14 %), and so higher peaks. The Reynolds tier took the "
    "Swift-Stieber film in 5,849 and 1,619 evaluations of the outer films there (64 and 32 "
    "at 60 krpm, where the tiers agree within 0.1 %), each switch a jump of the force. With "
    "every film Swift-Stieber (no fallback, one solution) the tiers agree at 240 krpm within "
    "-2.4 % / +1.0 % (total) and +1.6 % / +3.9 % (SSV) (docs/design/film-tiers.md)"
)


@pytest.mark.slow
@pytest.mark.parametrize(
    "krpm",
    [60, pytest.param(240, marks=pytest.mark.xfail(reason=GAP_AT_240_KRPM, strict=False))],
)
def test_table_and_reynolds_tiers_agree_on_case_b(held_thd, tmp_path, request, krpm):
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    # the example less its own [analysis.transient] (its last section)
    text = text[: text.index("\n[analysis.transient]")] + ONE_SPEED.format(krpm=krpm)
    model = parse_model(text, path="tc_one_speed.toml")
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


def _table_trajectory(model, thd, speed, store):
    """The table tier's states over the last half of 0.5 s at ``speed`` (rad/s), as a
    speed of the run-up integrates them: ``(transient model, tier films, tables,
    y (time, 2 n))``."""
    settings = dataclasses.replace(model.analysis.transient, forces=FilmForces.TABLE)
    films, ratio = thd_films(model, thd, speed)
    job = runup._Job(
        index=0, model=model, settings=settings, films=films, ring_speed_ratio=ratio, speed=speed
    )
    (job,), _ = runup._job_tables(model, settings, [job], store)
    tm, q, _, converged = runup._speed_system(job)
    assert converged
    settings = dataclasses.replace(settings, duration=0.5)
    r = runup._integrate(tm, settings, runup._synchronous_start(tm, q))
    assert r.attrs["ok"]
    y = r["y"].values
    return tm, tier_films(model, films, speed, ratio), job.tables, y[len(y) // 2 :]


@pytest.mark.slow
@pytest.mark.parametrize("rpm", [60e3, 240e3])
def test_tables_follow_the_reynolds_film_along_the_run_up(held_thd, request, rpm):
    """Along Case B's settled run-up on the table tier (400 states of each film over
    0.25-0.5 s), each film's table gives the force of its Reynolds film solve: median
    error below 1 % of the force there (the issue's 1 %), and the rms of the error
    below 3 % of the rms force (the run-up check's 3 %). The reference is the film
    solved from scratch at each state: the quasi-static JFO film is not unique at some
    states near the wall (docs/design/force-table.md), and a solve warm-started along
    the trajectory can stay on another solution. With the generic axes
    (``rho_max = 1``) the CB films at 240 krpm gave median errors of 2.7 % and 4.5 %
    and worst ones of 37 % and 68 %; with the run-up's axes but without the build's
    mending of nodes on another branch, the CB outer film's rms error there was 5.5 %
    (worst 53 %)."""
    model = parse_model((ROOT / "examples" / "tc_sfrb.toml").read_text(), path="tc.toml")
    thd = held_thd(model, [30e3, 240e3])
    kept = Path(request.config.cache.mkdir("force-tables"))
    speed = rpm_to_rad_s(rpm)
    tm, films, tables, y = _table_trajectory(model, thd, speed, DirectoryStore(kept))
    n = tm.system.n
    pick = y[np.linspace(0, len(y) - 1, 400).astype(int)]
    positions = tm.film_relative(pick[:, :n])  # (state, film, 2)
    for k, (element, name) in enumerate(zip(tm.system.films, tm.film_names, strict=True)):
        pos, vel = positions[:, k], pick[:, n:] @ element.difference_map(n).T
        kernel = films[name].kernel()
        exact = np.empty((len(pick), 2))
        table = np.empty((len(pick), 2))
        for i in range(len(pick)):
            kernel.start(pos[i], vel[i])
            exact[i] = kernel.force(pos[i], vel[i])[:2]
            table[i] = tables[name](pos[i], vel[i])[0][:2]
        error = np.hypot(*(table - exact).T)
        size = np.hypot(*exact.T)
        relative = error / size
        rms = np.sqrt(np.mean(error**2) / np.mean(size**2))
        worst = int(np.argmax(relative))
        print(f"{name}, {rpm / 1e3:.0f} krpm: median {np.median(relative):.2%}, rms {rms:.2%}, "
              f"worst {relative[worst]:.1%} (|F| {size[worst]:.3g} N, eps "
              f"{np.hypot(*pos[worst]) / films[name].geometry.clearance:.3f})")  # fmt: skip
        assert np.median(relative) < 0.01
        assert rms < 0.03
