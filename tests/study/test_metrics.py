"""One case's results on the study's axes: the metrics read the stage results they name."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import parse_model
from turborotor.pipeline import stages
from turborotor.plots.study import plot_transient_comparison, plot_waterfalls
from turborotor.study.case import as_run
from turborotor.study.metrics import case_summary

ROOT = Path(__file__).parents[2]

SHORT = """
[analysis.transient]
speeds = ["60 krpm", "120 krpm", "180 krpm"]
duration = "0.02 s"
window = "0.01 s"
output_stations = ["rotor:compressor_nose", "rotor:TB"]
allowed_amplitude = "0.175 mm"
allowed_station = "rotor:compressor_nose"
"""


@pytest.fixture(scope="module")
def run_up(held_thd):
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    # the example less its own [analysis.transient] (its last section)
    text = text[: text.index("\n[analysis.transient]")] + SHORT
    model = as_run(parse_model(text, path="tc_short.toml"))  # speeds in this process
    thd = held_thd(model, [30e3, 240e3])
    return {
        r.stage.value: r.dataset for r in stages(model, ["transient", "spectra"], thd_result=thd)
    }


def test_transient_metrics_are_those_of_the_allowed_station(run_up):
    spectra = run_up["spectra"]
    summary = case_summary(run_up)
    # the compressor nose is station 3 of the rotor (examples/tc_sfrb.toml)
    assert spectra.attrs["allowed_station"] == "rotor:3"
    node = int(np.flatnonzero((spectra["body"] == "rotor") & (spectra["station"] == 3))[0])
    total = spectra["total_motion"].isel(node=node)
    total = total.max("direction") if "direction" in total.dims else total
    np.testing.assert_array_equal(summary["transient_total_motion"].values, total.values)
    assert float(summary["metric__total_motion_max"]) == float(total.max())
    assert summary["transient_speed"].values.tolist() == [60e3, 120e3, 180e3]  # rpm
    ssv = summary["transient_amp_ssv"].values
    assert float(summary["metric__ssv_amplitude_mean"]) == pytest.approx(
        np.nan_to_num(ssv).mean(), rel=1e-12
    )
    assert summary["waterfall"].dims == ("transient_speed", "frequency")
    np.testing.assert_array_equal(
        summary["waterfall"].values,
        spectra["amplitude"].isel(node=node).sel(direction="x").values,
    )


def test_unbalance_amplitude_is_read_at_the_allowed_station():
    from turborotor.linear import unbalance_response
    from turborotor.rotor import assemble

    model = parse_model((ROOT / "examples" / "tc_sfrb.toml").read_text(), path="tc.toml")
    ds = unbalance_response(assemble(model.system), np.array([1e4, 2e4]))
    ds.attrs["allowed_station"] = "rotor:3"
    summary = case_summary({"unbalance": ds})
    expected = ds["amplitude"].isel(node=3).max("direction")  # rotor nodes come first
    assert ds["station"].values[3] == 3
    np.testing.assert_array_equal(summary["unbalance_amplitude"].values, expected.values)


def test_transient_figures_draw_from_the_combined_layout(run_up):
    ds = case_summary(run_up).expand_dims(variant=["base"])
    ds = ds.assign_coords(group=("variant", ["base"]))
    assert plot_transient_comparison(ds) is not None
    assert plot_waterfalls(ds) is not None
