"""The [bearing] section of the model file: Case A values and bad input."""

import math
from pathlib import Path

import pytest

from turborotor.bearing.thd import THDSettings
from turborotor.io import ModelFileError, parse_model
from turborotor.model.bearing import RingKind, RingSupport

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = (ROOT / "examples" / "tc_sfrb.toml").read_text()
# the rotor part of the example; its own [bearing] section is replaced by the fixture's
STRUCTURE = EXAMPLE.split("# The bearing system of spec page 05")[0]
SECTION = (Path(__file__).parent / "bearing_section.toml").read_text()


def _parse(section: str = SECTION):
    return parse_model(STRUCTURE + section, path="case_a.toml")


def test_case_a_section_reads_into_si():
    bearing = _parse().bearing
    system = bearing.system
    # spec page 05, Case A: c_i = 7.5 um and c_o = 40 um follow from the diameters
    assert system.inner_clearance == pytest.approx(7.5e-6, rel=1e-9)
    assert system.outer_clearance == pytest.approx(40e-6, rel=1e-9)
    assert system.bearing("TB").specific_load == pytest.approx(36e3)
    assert system.ring.conductivity == pytest.approx(58.1)
    assert system.ring_kind is RingKind.SEMI_FLOATING
    assert system.ring_support is RingSupport.EQUIVALENT_SPIN
    assert bearing.lubricant.reference_viscosity == pytest.approx(6.39e-3)
    assert bearing.speeds[-1] == pytest.approx(240e3 * 2 * math.pi / 60)
    # empirical shaft temperature of spec page 02: 120 + 0.16 (700 - 120) = 212.8 degC
    assert bearing.conditions.shaft_temperature(system.bearing("TB")) == pytest.approx(212.8)


def test_lubricant_preset_fields_can_be_overridden():
    section = SECTION.replace(
        'preset = "10W30 THD"', 'preset = "10W30 THD"\nviscosity_coefficient = "0.014 1/K"'
    )
    assert _parse(section).bearing.lubricant.viscosity_coefficient == pytest.approx(0.014)


@pytest.mark.parametrize(
    ("old", "new", "field", "problem"),
    [
        (
            'preset = "10W30 THD"',
            'preset = "20W50"',
            "bearing.lubricant.preset",
            "unknown lubricant",
        ),
        (
            'ring_bore = "6.015 mm"',
            'ring_bore = "5.9 mm"',
            "bearing",
            "inner clearance is not positive",
        ),
        (
            'ring_length = "26 mm"',
            'ring_length = "26 kg"',
            "bearing.ring_length",
            "is not a length",
        ),
        (
            'ring_material = "brass"',
            'ring_material = "bronze"',
            "bearing.ring_material",
            "unknown material",
        ),
        (
            "shaft_theta = 0.16\n",
            "",
            "bearing.bearings[0]",
            "shaft_temperature or a positive shaft_theta",
        ),
        (
            'inner_length = "4.3 mm"',
            'inner_length = "-4.3 mm"',
            "bearing.bearings[0].inner_length",
            "must be positive",
        ),
        ('casing_bore = "11 mm"', 'casing_bor = "11 mm"', "bearing.casing_bor", "did you mean"),
        (
            "[bearing.thrust]",
            '[bearing.thrust]\nring_kind = "x"',
            "bearing.thrust.ring_kind",
            "unknown field",
        ),
    ],
)
def test_bad_bearing_input_names_field_and_problem(old, new, field, problem):
    assert old in SECTION
    with pytest.raises(ModelFileError, match=problem) as info:
        _parse(SECTION.replace(old, new, 1))
    assert info.value.file == "case_a.toml"
    assert info.value.field == field
    assert info.value.line is not None


def test_unknown_ring_kind_lists_the_choices():
    section = SECTION.replace(
        'casing_material = "cast_iron"', 'casing_material = "cast_iron"\nring_kind = "spinning"'
    )
    with pytest.raises(ModelFileError, match="'semi_floating', 'floating'"):
        _parse(section)


def test_material_without_thermal_data_is_refused():
    section = SECTION.replace('shaft_material = "steel"', 'shaft_material = "plain"') + (
        '\n[materials.plain]\ndensity = "7800 kg/m^3"\nyoung_modulus = "200 GPa"\n'
    )
    with pytest.raises(ModelFileError, match="needs a conductivity"):
        _parse(section)


def test_example_bearing_section_is_case_a():
    """The shipped example's [bearing] section describes the Case A system of the tests."""
    from turborotor.bearing.thd import case_a

    bearing = parse_model(EXAMPLE, path="tc_sfrb.toml").bearing
    system, oil, conditions = case_a()
    assert bearing.conditions == conditions
    assert bearing.lubricant == oil
    for name in (
        "shaft_diameter",
        "ring_bore",
        "ring_outer_diameter",
        "casing_bore",
        "ring_length",
    ):
        assert getattr(bearing.system, name) == pytest.approx(getattr(system, name), rel=1e-12)
    for mine, theirs in zip(bearing.system.bearings, system.bearings, strict=True):
        assert mine == theirs
    assert bearing.system.thrust.taper_height == pytest.approx(system.thrust.taper_height, rel=1e-3)


def test_solver_section_sets_thd_settings():
    bearing = _parse(
        SECTION + "\n[bearing.solver]\nmax_iterations = 5\ntemperature_tol = 0.05\n"
    ).bearing
    assert bearing.settings.max_iterations == 5
    assert bearing.settings.temperature_tol == pytest.approx(0.05)


def test_solver_section_switches_are_booleans():
    bearing = _parse(SECTION + "\n[bearing.solver]\nhalf_grid_start = false\n").bearing
    assert bearing.settings.half_grid_start is False
    with pytest.raises(ModelFileError, match=r"half_grid_start.*true or false"):
        _parse(SECTION + "\n[bearing.solver]\nhalf_grid_start = 0\n")


def test_solver_section_typo_is_named():
    with pytest.raises(ModelFileError, match="did you mean 'max_iterations'"):
        _parse(SECTION + "\n[bearing.solver]\nmax_iteration = 5\n")


def test_solver_section_sets_ring_section_cells():
    bearing = _parse(SECTION + "\n[bearing.solver]\nring_section_cells = 8\n").bearing
    assert bearing.settings.ring_section_cells == 8
    # left out: the default of THDSettings
    unset = _parse(SECTION + "\n[bearing.solver]\nmax_iterations = 5\n").bearing.settings
    assert unset.ring_section_cells == THDSettings().ring_section_cells


def test_solver_section_ring_section_cells_typo_and_bad_value():
    with pytest.raises(ModelFileError, match="did you mean 'ring_section_cells'"):
        _parse(SECTION + "\n[bearing.solver]\nring_section_cell = 8\n")
    with pytest.raises(ModelFileError, match="ring_section_cells must be an integer >= 1"):
        _parse(SECTION + "\n[bearing.solver]\nring_section_cells = 2.5\n")


def test_solver_section_sets_ring_theta_cells():
    bearing = _parse(SECTION + "\n[bearing.solver]\nring_theta_cells = 45\n").bearing
    assert bearing.settings.ring_theta_cells == 45
    assert bearing.settings.ring_n_theta == 45
    unset = _parse(SECTION + "\n[bearing.solver]\nmax_iterations = 5\n").bearing.settings
    assert unset.ring_theta_cells == THDSettings().ring_theta_cells
    with pytest.raises(ModelFileError, match="did you mean 'ring_theta_cells'"):
        _parse(SECTION + "\n[bearing.solver]\nring_theta_cell = 45\n")
    with pytest.raises(ModelFileError, match="ring_theta_cells must be an integer >= 1"):
        _parse(SECTION + "\n[bearing.solver]\nring_theta_cells = 0\n")


def test_solver_section_sets_the_film_axial_cells():
    text = "\n[bearing.solver]\ninner_axial_cells = [5, 8, 5]\nouter_axial_cells = [4, 6, 4]\n"
    settings = _parse(SECTION + text + "film_theta_cells = 120\n").bearing.settings
    assert settings.inner_axial_cells == (5, 8, 5)
    assert settings.outer_axial_cells == (4, 6, 4)
    assert settings.n_theta == 120
    # the axial cells select the graded grids of each film's geometry
    assert settings.inner_grid is None
    assert settings.outer_grid is None
    unset = _parse(SECTION + "\n[bearing.solver]\nmax_iterations = 5\n").bearing.settings
    assert unset.inner_grid == THDSettings().inner_grid
    hash(settings)  # a frozen input: tuples, not lists
    with pytest.raises(ModelFileError, match="expected an array of integers"):
        _parse(SECTION + "\n[bearing.solver]\ninner_axial_cells = 6\n")
    with pytest.raises(ModelFileError, match="expected an array of integers"):
        _parse(SECTION + "\n[bearing.solver]\ninner_axial_cells = [6, 6.5, 6]\n")
    with pytest.raises(ModelFileError, match="three cell counts"):
        _parse(SECTION + "\n[bearing.solver]\nouter_axial_cells = [6, 6]\n")
