"""Bad input stops with a message naming the file, the line, the field and the problem.

Each case edits one line of the shipped Case D file; the expected line number is
where the edit was made (or, for a missing field, the header of its table).
"""

from pathlib import Path

import pytest

from turborotor.io import ModelFileError, parse_model

TEXT = (Path(__file__).parents[2] / "examples" / "simple_rotor.toml").read_text()
FILE = "case.toml"


def edit(old: str, new: str, occurrence: int = 0) -> tuple[str, int]:
    """TEXT with the ``occurrence``-th ``old`` replaced by ``new``, and that line."""
    start = -1
    for _ in range(occurrence + 1):
        start = TEXT.index(old, start + 1)
    return TEXT[:start] + new + TEXT[start + len(old) :], TEXT[:start].count("\n") + 1


def error_of(text: str) -> ModelFileError:
    with pytest.raises(ModelFileError) as info:
        parse_model(text, path=FILE)
    return info.value


CASES = [
    # (old, new, occurrence, field, problem)
    (
        'outer_diameter = "11.5 mm"',
        'outer_diameter = "11.5 kg"',
        3,
        "rotor.segments[3].outer_diameter",
        "'11.5 kg' is not a length",
    ),
    ('length = "15 mm"', "length = 15", 0, "rotor.segments[0].length", "15 has no unit"),
    ('"29.4 mm"', '"29.4 mmm"', 0, "rotor.segments[1].length", "unknown unit 'mmm'"),
    ('"29.4 mm"', '"-29.4 mm"', 0, "rotor.segments[1].length", "must be positive"),
    (
        'group = "shaft"',
        'grup = "shaft"',
        0,
        "rotor.segments[1].grup",
        "unknown field 'grup' (did you mean 'group'?)",
    ),
    (
        "[analysis.campbell]",
        "[analysis.campbel]",
        0,
        "analysis.campbel",
        "unknown field 'campbel' (did you mean 'campbell'?)",
    ),
    ("TB = 14", "TB = 25", 0, "rotor.stations.TB", "station 25 is out of range for body 'rotor'"),
    (
        'station = "turbine_wheel"',
        "station = 21",
        0,
        "rotor.disks[1].station",
        "(stations 0 to 20)",
    ),
    ('a = "rotor:TB"', 'a = "rotor:TX"', 0, "films[2].a", "unknown station name 'TX'"),
    ('b = "ring:CB"', 'b = "rng:CB"', 0, "films[0].b", "unknown body 'rng'"),
    ('b = "ring:CB"', 'b = "ring:3"', 0, "films[0].b", "station 3 is out of range for body 'ring'"),
    (
        "speed = [20, 60, 100, 140, 180, 220]",
        "speed = [20, 60, 100, 90, 180, 220]",
        0,
        "coefficient_tables.inner.speed",
        "strictly increasing; entry 3 (90) does not exceed entry 2 (100)",
    ),
    (
        "kxx = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]",
        "kxx = [1.0, 2.0]",
        0,
        "coefficient_tables.inner.kxx",
        "expected an array of 6 numbers",
    ),
    (
        'stiffness_unit = "MN/m"',
        'stiffness_unit = "MN"',
        0,
        "coefficient_tables.inner.stiffness_unit",
        "'MN' is not a unit of stiffness",
    ),
    (
        'coefficients = "outer"',
        'coefficients = "outr"',
        0,
        "films[1].coefficients",
        "unknown coefficient table 'outr'",
    ),
    ('kind = "inner"', 'kind = "middle"', 0, "films[0].kind", "must be 'inner' or 'outer'"),
    (
        'material = "brass"',
        'material = "bronze"',
        0,
        "ring.material",
        "unknown material 'bronze' (defined: brass, steel)",
    ),
    (
        'inner_diameter = "11.534 mm"',
        'inner_diameter = "18 mm"',
        0,
        "ring.segments[0].inner_diameter",
        "must be smaller than outer_diameter",
    ),
    (
        "n_elements = 2",
        "n_elements = true",
        0,
        "rotor.segments[0].n_elements",
        "expected an integer",
    ),
    ("n_elements = 2", "n_elements = 0", 0, "rotor.segments[0].n_elements", "must be at least 1"),
    (
        'stop = "220 krpm", count = 21',
        'stop = "10 krpm", count = 21',
        0,
        "analysis.speeds.stop",
        "must exceed start",
    ),
    (
        'deflected_shape_speeds = ["60 krpm"',
        'deflected_shape_speeds = ["60 mm"',
        0,
        "analysis.unbalance.deflected_shape_speeds[0]",
        "'60 mm' is not a speed",
    ),
    (
        'allowed_station = "rotor:compressor_nose"',
        'allowed_station = "ground"',
        0,
        "analysis.unbalance.allowed_station",
        "must be a station, not 'ground'",
    ),
    (
        'speeds = { start = "20 krpm", stop = "220 krpm", count = 101 }',
        'speeds = ["3 krpm", "2 krpm"]',
        0,
        "analysis.unbalance.speeds",
        "strictly increasing; entry 1 ('2 krpm') does not exceed entry 0 ('3 krpm')",
    ),
    ('grade = "100 mm/s"', 'grade = "100 mm"', 0, "analysis.balance.grade", "is not a velocity"),
]


@pytest.mark.parametrize(("old", "new", "occurrence", "field", "problem"), CASES)
def test_bad_value_names_file_line_field_and_problem(old, new, occurrence, field, problem):
    text, line = edit(old, new, occurrence)
    error = error_of(text)
    assert (error.file, error.line, error.field) == (FILE, line, field)
    assert problem in error.problem
    assert str(error).startswith(f"{FILE}:{line}: {field}: ")


@pytest.mark.parametrize(
    ("old", "occurrence", "header", "header_occurrence", "field", "problem"),
    [
        ('mass = "124.5 g"\n', 0, "[[rotor.disks]]", 0, "rotor.disks[0]", "'mass'"),
        ('outer_diameter = "11.5 mm"\n', 2, "[[rotor.segments]]", 2, "rotor.segments[2]", "'outer"),
        ('kind = "outer"\n', 1, "[[films]]", 3, "films[3]", "'kind'"),
        # the first "[analysis.balance]" is in a comment of the file's header
        ('speed = "220 krpm"\n', 0, "[analysis.balance]", 1, "analysis.balance", "'speed'"),
    ],
)
def test_missing_field_points_at_its_table(
    old, occurrence, header, header_occurrence, field, problem
):
    text, _ = edit(old, "", occurrence)
    _, line = edit(header, header, header_occurrence)
    error = error_of(text)
    assert (error.line, error.field) == (line, field)
    assert f"missing required field {problem}" in error.problem


def test_misspelt_required_field_points_at_the_misspelling():
    text, line = edit("outer_diameter", "outer_diamter", 0)
    error = error_of(text)
    assert (error.field, error.line) == ("rotor.segments[0].outer_diamter", line)
    assert error.problem == "unknown field 'outer_diamter' (did you mean 'outer_diameter'?)"


def test_syntax_error_gives_the_line():
    text, line = edit("n_elements = 2", "n_elements = = 2", 1)
    error = error_of(text)
    assert (error.field, error.line) == ("(syntax)", line)
    assert "not valid TOML" in error.problem


def test_missing_rotor_section():
    text = '[materials.steel]\ndensity = "7850 kg/m^3"\nyoung_modulus = "200 GPa"\n'
    error = error_of(text)
    assert error.field == "(top level)"
    assert "missing required field 'rotor'" in error.problem


def test_segment_without_material_and_no_default():
    text, _ = edit('[rotor]\nmaterial = "steel"\n', "[rotor]\n", 0)
    _, line = edit("[[rotor.segments]]", "[[rotor.segments]]", 0)
    error = error_of(text)
    assert (error.field, error.line) == ("rotor.segments[0]", line - 1)
    assert "missing required field 'material'" in error.problem


def test_station_name_that_maps_to_a_name():
    text, line = edit("TB = 14", 'TB = "CB"', 0)
    error = error_of(text)
    assert (error.field, error.line) == ("rotor.stations.TB", line)
    assert "must map to a station number" in error.problem


def test_calibration_group_must_exist():
    pytest.importorskip("turborotor.calibration")
    text = (
        TEXT
        + """
[analysis.calibration]
targets = ["1000 Hz"]

[[analysis.calibration.parameters]]
group = "shft"
quantity = "stiffness_factor"
lower = 0.5
upper = 2.0
"""
    )
    error = error_of(text)
    assert error.field == "analysis.calibration.parameters[0].group"
    assert "no rotor segment has group 'shft'" in error.problem
    assert error.line == text.count("\n") - 3
