"""The pipeline: stages in order, film coefficients carried from THD, provenance recorded."""

import itertools
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from turborotor.io import ModelFileError, load_model, parse_model
from turborotor.pipeline import ORDER, Stage, requested, run, stages

ROOT = Path(__file__).parents[1]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"


@pytest.fixture(scope="module")
def two_speed_tc() -> object:
    """The shipped turbocharger with its THD and Campbell sweeps cut to two speeds."""
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    text = text.replace(
        'speeds = { start = "30 krpm", stop = "240 krpm", count = 15 }',
        'speeds = { start = "60 krpm", stop = "240 krpm", count = 2 }',
    )
    text = text.replace(
        'speeds = { start = "30 krpm", stop = "240 krpm", count = 43 }',
        'speeds = { start = "60 krpm", stop = "240 krpm", count = 2 }',
    )
    return parse_model(text, path="tc_two_speeds.toml")


def test_run_gives_every_requested_analysis_in_order():
    model = load_model(SIMPLE)
    seen = [r.stage for r in stages(model)]
    assert seen == list(requested(model))
    assert seen == [s for s in ORDER if s in seen]
    assert seen[0] is Stage.FREE_FREE
    results = run(model)
    assert list(results) == [s.value for s in seen]
    assert all(isinstance(ds, xr.Dataset) for ds in results.values())


def test_results_that_use_films_say_where_their_coefficients_came_from():
    results = run(load_model(SIMPLE), ["campbell", "unbalance", "free_free"])
    assert results["campbell"].attrs["coefficient_source"] == "model_file"
    assert results["unbalance"].attrs["coefficient_source"] == "model_file"
    assert "coefficient_source" not in results["free_free"].attrs


def test_unknown_analysis_is_refused_by_name():
    with pytest.raises(ValueError, match="unknown analysis 'campbel'"):
        run(load_model(SIMPLE), ["campbel"])


def test_a_missing_analysis_section_names_the_section():
    text = SIMPLE.read_text().split("[analysis.campbell]")[0]
    with pytest.raises(ModelFileError, match=r"analysis\.campbell"):
        run(parse_model(text, path="cut.toml"), ["campbell"])


def test_progress_is_told_at_the_start_and_at_the_end_of_each_stage():
    calls = []
    run(load_model(SIMPLE), ["campbell"], progress=lambda *a: calls.append(a))
    assert calls[0][:2] == (Stage.CAMPBELL, 0)
    _, done, total, *_ = calls[-1]
    assert done == total > 1
    counts = [c[1] for c in calls]
    assert counts[0] == 0
    assert counts[-1] == total
    assert all(b > a for a, b in itertools.pairwise(counts))  # told as it goes


def test_chunks_are_sized_by_the_model_and_join_into_one_result():
    """A small model's speeds run in few calls, a large one's in up to ``chunks``;
    the sizes do not depend on timing, and both give the Dataset of one call."""
    from turborotor.pipeline import _CHUNK_DOF_SPEEDS, _chunked

    speeds = np.linspace(100.0, 2000.0, 21)
    calls = []

    def analysis(part):
        calls.append(part.size)
        return xr.Dataset({"f": ("speed", 2.0 * part)}, coords={"speed_rad_s": ("speed", part)})

    whole = analysis(speeds)
    for n_dof, expected in ((_CHUNK_DOF_SPEEDS // 20, [20, 1]), (10**6, [2] * 10 + [1])):
        calls.clear()
        ds = _chunked(analysis, speeds, Stage.CAMPBELL, lambda *a: None, n_dof=n_dof)
        assert calls == expected
        xr.testing.assert_identical(ds, whole)


def test_thd_feeds_the_rotor_analyses_and_a_saved_result_does_the_same(two_speed_tc):
    computed = run(two_speed_tc, ["thd", "campbell"])
    thd, campbell = computed["thd"], computed["campbell"]
    assert campbell.attrs["coefficient_source"] == "thd"
    assert campbell.attrs["thd_fingerprint"] == thd.attrs["inputs_hash"]
    # the same THD result handed in gives the same Campbell diagram, bit for bit
    again = run(two_speed_tc, ["campbell"], thd_result=thd)["campbell"]
    np.testing.assert_array_equal(
        again["natural_frequency"].values, campbell["natural_frequency"].values
    )
    # and the file's placeholder tables give another one (each speed's lowest modes
    # compared: modes are tracked along speed, so their numbering may differ)
    placeholder = run(two_speed_tc, ["campbell"])["campbell"]
    assert placeholder.attrs["coefficient_source"] == "model_file"
    n = two_speed_tc.analysis.campbell.n_modes
    assert not np.allclose(
        np.sort(placeholder["natural_frequency"].values, axis=1)[:, :n],
        np.sort(campbell["natural_frequency"].values, axis=1)[:, :n],
        rtol=1e-3,
    )
