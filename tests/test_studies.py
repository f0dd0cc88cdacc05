"""The studies of spec page 02, run from their model files (examples/studies/)."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.bearing.thd import solve_thd
from turborotor.io import ModelFileError, load_model, parse_model

STUDIES = Path(__file__).parents[1] / "examples" / "studies"


def _solve(name: str):
    bearing = load_model(STUDIES / name).bearing
    ds = solve_thd(bearing.system, bearing.lubricant, bearing.conditions, bearing.speeds[-1])
    assert ds.attrs["converged"], ds.attrs["status"]
    return bearing, ds


def test_outer_film_length_study_moves_heat_to_the_outer_film():
    """Longer outer films (6 -> 9 mm) take more heat from the ring and cool its outside.

    Direction only (no published numbers): the ring-to-outer-film conductance grows
    with the wetted area H_o * 2 pi R_o L_o, so Q(R->o) rises and the ring's outer
    surface, which sheds that heat, runs cooler.
    """
    short_model, short = _solve("outer_length_6mm.toml")
    long_model, long = _solve("outer_length_9mm.toml")
    assert [b.outer_length for b in short_model.system.bearings] == [6e-3, 6e-3]
    assert [b.outer_length for b in long_model.system.bearings] == pytest.approx([9e-3, 9e-3])
    assert np.all(long["heat_ring_to_outer"].values > short["heat_ring_to_outer"].values)
    assert np.all(
        long["ring_outer_temperature_mean"].values < short["ring_outer_temperature_mean"].values
    )


def test_ring_material_study_reads_the_steel_ring_and_closes_its_energy_balance():
    bearing, ds = _solve("ring_steel.toml")
    assert bearing.system.ring.conductivity == pytest.approx(73.0)
    assert bearing.system.ring.expansion == pytest.approx(1.2e-5)
    total = float(ds["drag_power_inner"].sum() + ds["heat_shaft_to_inner"].sum())
    # spec 02: the balance must close; 0.5 % of the total energy flow as in the issue
    assert np.max(np.abs(ds["energy_balance_residual"].values)) < 5e-3 * total


def test_variant_files_merge_into_their_base(tmp_path):
    base = tmp_path / "base.toml"
    base.write_text((STUDIES.parent / "tc_sfrb.toml").read_text())
    variant = tmp_path / "variant.toml"
    variant.write_text('extends = "base.toml"\n[[bearing.bearings]]\nouter_length = "8 mm"\n')
    model = load_model(variant)
    tb, cb = model.bearing.system.bearings
    assert (tb.name, tb.outer_length, tb.inner_length) == ("TB", 8e-3, 4.3e-3)  # merged by index
    assert (cb.name, cb.outer_length) == ("CB", 5e-3)  # untouched entry kept
    assert "extends" in model.source.text
    assert "[bearing]" in model.source.text  # the base text is kept with the variant


def test_variant_with_missing_base_names_the_problem(tmp_path):
    with pytest.raises(ModelFileError, match="cannot read the base file") as info:
        parse_model('extends = "nowhere.toml"\n', path=str(tmp_path / "v.toml"))
    assert info.value.field == "extends"


def test_variant_cycle_is_refused(tmp_path):
    (tmp_path / "a.toml").write_text('extends = "b.toml"\n')
    (tmp_path / "b.toml").write_text('extends = "a.toml"\n')
    with pytest.raises(ModelFileError, match="cycle"):
        load_model(tmp_path / "a.toml")
