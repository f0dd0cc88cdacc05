"""The study file: cases built from the base, and bad studies refused at their line."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.study import StudyError, load_study, parse_study

ROOT = Path(__file__).parents[2]
BASE = ROOT / "examples" / "tc_sfrb.toml"
STUDIES = ROOT / "examples" / "studies"

HEAD = f"""name = "t"
base = "{BASE}"
stages = ["campbell", "unbalance"]
"""


def _parse(body: str, tmp_path: Path):
    path = tmp_path / "s.toml"
    path.write_text(HEAD + body)
    return parse_study(path.read_text(), path=str(path))


def _refused(body: str, tmp_path: Path) -> StudyError:
    with pytest.raises(StudyError) as info:
        _parse(body, tmp_path)
    return info.value


def _line_of(text: str, tmp_path: Path) -> int:
    lines = (tmp_path / "s.toml").read_text().splitlines()
    return next(i for i, line in enumerate(lines, start=1) if text in line)


def test_a_variant_changes_exactly_its_fields_in_si(tmp_path):
    study = _parse(
        """
[[variants]]
name = "tight"
"bearing.ring_bore" = "6.012 mm"
"bearing.bearings[1].inner_length" = "5.6 mm"
"rotor.imbalances[2].phase" = "180 deg"
""",
        tmp_path,
    )
    base, tight = study.case("base").model, study.case("tight").model
    assert tight.bearing.system.ring_bore == pytest.approx(6.012e-3, rel=1e-12)
    tb, cb = tight.bearing.system.bearings
    assert tb.inner_length == 4.3e-3
    assert cb.inner_length == pytest.approx(5.6e-3)
    assert tight.system.imbalances[2].phase == pytest.approx(np.pi)
    # everything not named is the base's
    assert tight.system.imbalances[0] == base.system.imbalances[0]
    assert tight.bearing.lubricant == base.bearing.lubricant
    assert tight.system.rotor == base.system.rotor
    assert "extends" in tight.source.text
    assert "6.012 mm" in tight.source.text


def test_sweeps_grids_and_monte_carlo_expand_into_cases(tmp_path):
    study = _parse(
        """
[[sweeps]]
name = "oil"
fields = ["bearing.lubricant.preset"]
values = ["5W10", "10W40"]

[[grids]]
name = "g"
[grids.axes]
"bearing.ring_bore" = ["6.012 mm", "6.018 mm"]
"rotor.disks[0].mass" = ["21 g", "22 g", "23 g"]

[monte_carlo]
samples = 20
seed = 7
[monte_carlo.fields]
"bearing.ring_bore" = { distribution = "uniform", low = "6.012 mm", high = "6.018 mm" }
"ring.segments[0].inner_diameter" = { same_as = "bearing.ring_bore" }
"rotor.disks[1].mass" = { distribution = "normal", mean = "54 g", std = "2 g" }
""",
        tmp_path,
    )
    names = [c.name for c in study.cases]
    assert names[:3] == ["base", "oil_0", "oil_1"]
    assert len([n for n in names if n.startswith("g_")]) == 6  # 2 x 3, full factorial
    mc = [c for c in study.cases if c.group == "mc"]
    assert len(mc) == 20
    assert (study.monte_carlo, study.seed) == ("mc", 7)
    bores = np.array([c.model.bearing.system.ring_bore for c in mc])
    assert np.all((bores >= 6.012e-3) & (bores <= 6.018e-3))
    rings = np.array([c.model.system.bodies["ring"].elements[0].inner_diameter for c in mc])
    np.testing.assert_array_equal(rings, bores)  # tied to the sampled bore
    masses = np.array([c.model.system.rotor.disks[1].mass for c in mc])
    # sample mean of 20 normal draws: within 4 standard errors (2 g / sqrt 20)
    assert abs(masses.mean() - 54e-3) < 4 * 2e-3 / np.sqrt(20)
    again = _parse((tmp_path / "s.toml").read_text()[len(HEAD) :], tmp_path)
    assert [c.changes for c in again.cases] == [c.changes for c in study.cases]  # the seed


def test_shipped_studies_read(tmp_path):
    full = load_study(STUDIES / "tc_sfrb_full.toml")
    names = {c.name for c in full.cases}
    assert {"ci_6um", "ci_9um", "oil_5W10", "oil_10W40", "Li_3mm", "Di_8mm", "phase_couples",
            "imbalance_twice", "recommended"} <= names  # fmt: skip
    rec = full.case("recommended").model.bearing.system
    assert (rec.ring_bore - rec.shaft_diameter) / 2 == pytest.approx(6e-6, rel=1e-9)
    assert len(load_study(STUDIES / "tc_sfrb_short.toml").cases) >= 5
    assert load_study(STUDIES / "tc_sfrb_clearance_mc.toml").monte_carlo == "mc"


@pytest.mark.parametrize(
    ("body", "marker", "field", "words"),
    [
        ('[[variants]]\nname = "v"\n"bearing.ring_bor" = "6.012 mm"\n',
         '"bearing.ring_bor"', "bearing.ring_bor", "ring_bore"),
        ('[[variants]]\nname = "v"\n"bearingx.ring_bore" = "6.012 mm"\n',
         '"bearingx.ring_bore"', "bearingx.ring_bore", "no 'bearingx'"),
        ('[[variants]]\nname = "v"\n"bearing.ring_bore" = "6.012 kg"\n',
         '"bearing.ring_bore" =', "bearing.ring_bore", "wrong units"),
        ('[[variants]]\nname = "v"\n"bearing.ring_bore" = 6.012\n',
         '"bearing.ring_bore" =', "bearing.ring_bore", "quantity with a unit"),
        ('[[variants]]\nname = "v"\n"rotor.imbalances[7].phase" = "0 deg"\n',
         '"rotor.imbalances[7].phase"', "rotor.imbalances[7].phase", "4 entries"),
        ('[[variants]]\nname = "v"\n"bearing.lubricant.preset" = "15W99"\n',
         '"bearing.lubricant.preset"', "bearing.lubricant.preset", "15W99"),
        ('[[sweeps]]\nname = "v"\nfields = ["bearing.ring_bore"]\nvalues = []\n',
         "values = []", "values", "empty"),
        ('[[sweeps]]\nname = "v"\nfields = ["bearing.ring_bore"]\nvalues = ["6.02 mm", "2 s"]\n',
         "values = [", "bearing.ring_bore", "wrong units"),
        ('[[grids]]\nname = "v"\n[grids.axes]\n"rotor.disks[0].mass" = []\n',
         '"rotor.disks[0].mass"', "rotor.disks[0].mass", "empty"),
        ('[monte_carlo]\nname = "v"\nsamples = 4\nseed = 1\n[monte_carlo.fields]\n'
         '"bearing.ring_bore" = { distribution = "uniform", low = "6.02 mm", high = "6.01 mm" }\n',
         '"bearing.ring_bore"', "bearing.ring_bore", "low must lie below high"),
        ('[monte_carlo]\nname = "v"\nsamples = 4\nseed = 1\n[monte_carlo.fields]\n'
         '"rotor.disks[0].mass" = { distribution = "uniform", low = "21 g", high = "23 m" }\n',
         '"rotor.disks[0].mass"', "rotor.disks[0].mass", "one unit"),
    ],
)  # fmt: skip
def test_bad_fields_are_refused_naming_variant_field_file_and_line(
    tmp_path, body, marker, field, words
):
    error = _refused(body, tmp_path)
    case = "v_1" if '"2 s"' in body else "v"  # a sweep's cases are named by value index
    assert error.file == str(tmp_path / "s.toml")
    assert error.case == case
    assert error.field == field
    assert error.line == _line_of(marker, tmp_path)
    assert words in str(error)
    assert f"{tmp_path / 's.toml'}:{error.line}: variant {case!r}: {field}" in str(error)


def test_a_study_without_variants_is_refused(tmp_path):
    error = _refused("", tmp_path)
    assert "no variants" in str(error)
    assert "empty" in str(_refused("variants = []\n", tmp_path))


def test_unknown_stage_and_a_stage_the_model_cannot_run_are_refused(tmp_path):
    body = '[[variants]]\nname = "v"\n"rotor.disks[0].mass" = "21 g"\n'
    path = tmp_path / "s.toml"
    path.write_text(HEAD.replace('"unbalance"', '"unbalanse"') + body)
    with pytest.raises(StudyError, match="unknown stage 'unbalanse'") as info:
        load_study(path)
    assert info.value.line == 3
    # a base without the run-up section (the example less its last section)
    text = BASE.read_text()
    base = tmp_path / "base.toml"
    base.write_text(text[: text.index("\n[analysis.transient]")])
    head = HEAD.replace(str(BASE), str(base)).replace('"unbalance"', '"transient"')
    path.write_text(head + body)
    with pytest.raises(StudyError, match=r"needs \[analysis.transient\]"):
        load_study(path)


def test_duplicate_names_and_unknown_keys_are_refused(tmp_path):
    body = '[[variants]]\nname = "v"\n"rotor.disks[0].mass" = "21 g"\n'
    assert "used twice" in str(_refused(body + body, tmp_path))
    error = _refused("sweep = 1\n" + body, tmp_path)
    assert (error.field, error.line) == ("sweep", _line_of("sweep = 1", tmp_path))
