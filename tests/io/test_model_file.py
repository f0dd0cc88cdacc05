"""Reading model files: units, compact forms, the shipped examples."""

import re
from pathlib import Path

import numpy as np
import pytest

from turborotor.io import ModelFileError, load_model, parse_model
from turborotor.model import ConnectionKind, StationRef

ROOT = Path(__file__).parents[2]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"
G = 9.80665  # standard gravity, m/s^2

MINIMAL = """
[materials.steel]
density = "7850 kg/m^3"
young_modulus = "{modulus}"

[rotor]
material = "steel"

[[rotor.segments]]
length = "{length}"
n_elements = 2
outer_diameter = "6 mm"
inner_diameter = "{bore}"

[[rotor.disks]]
station = 1
mass = "{mass}"
polar_inertia = "{inertia}"

[[rotor.imbalances]]
station = 2
amount = "{imbalance}"
phase = "90 deg"

[analysis.campbell]
speeds = ["{speed}"]
"""


def minimal(**values):
    base = {
        "modulus": "205 GPa",
        "length": "100 mm",
        "bore": "0 mm",
        "mass": "22 g",
        "inertia": "28 g*cm^2",
        "imbalance": "0.015 g*mm",
        "speed": "240 krpm",
    }
    return parse_model(MINIMAL.format(**{**base, **values}), path="minimal.toml")


def test_units_as_engineers_write_them():
    model = minimal(bore="7.5 um")
    rotor = model.system.rotor
    element = rotor.elements[0]
    # exact decimal conversions; rtol 1e-12 is float round-off only
    assert element.inner_diameter == pytest.approx(7.5e-6, rel=1e-12)
    assert element.material.young_modulus == pytest.approx(205e9, rel=1e-12)
    assert rotor.disks[0].mass == pytest.approx(0.022, rel=1e-12)
    assert rotor.disks[0].polar_inertia == pytest.approx(28e-7, rel=1e-12)
    imbalance = model.system.imbalances[0]
    assert imbalance.amount == pytest.approx(1.5e-8, rel=1e-12)
    assert imbalance.phase == pytest.approx(np.pi / 2, rel=1e-12)
    # 240 krpm = 240e3 * 2 pi / 60 rad/s
    assert model.analysis.campbell.speeds[0] == pytest.approx(240e3 * 2 * np.pi / 60, rel=1e-12)


@pytest.mark.parametrize(
    ("length", "mass", "speed"),
    [
        ("0.1 m", "0.022 kg", "4000 rps"),
        ("100000 um", "22000 mg", "240000 rpm"),
        ("3.937007874015748 in", "0.04850169768067306 lb", "25132.741228718345 rad/s"),
    ],
)
def test_model_does_not_depend_on_the_units_of_its_file(length, mass, speed):
    reference = minimal()
    other = minimal(length=length, mass=mass, speed=speed)
    # rtol 1e-12: every spelling is exact to 16 digits, so only round-off differs
    assert other.system.rotor.length == pytest.approx(reference.system.rotor.length, rel=1e-12)
    assert other.system.rotor.mass == pytest.approx(reference.system.rotor.mass, rel=1e-12)
    assert other.analysis.campbell.speeds[0] == pytest.approx(
        reference.analysis.campbell.speeds[0], rel=1e-12
    )


def test_compact_segment_equals_the_elements_written_out():
    compact = minimal(length="100 mm").system.rotor
    written = parse_model(
        MINIMAL.format(
            modulus="205 GPa",
            length="50 mm",
            bore="0 mm",
            mass="22 g",
            inertia="28 g*cm^2",
            imbalance="0.015 g*mm",
            speed="240 krpm",
        ).replace("n_elements = 2", "n_elements = 1")
        + '\n[[rotor.segments]]\nlength = "50 mm"\nouter_diameter = "6 mm"\n'
    ).system.rotor
    assert len(compact.elements) == len(written.elements) == 2
    assert compact.elements == written.elements
    np.testing.assert_array_equal(compact.positions, [0.0, 0.05, 0.1])


def _doc_example(title: str) -> str:
    text = (ROOT / "docs" / "model-file.md").read_text()
    section = text.split(f"## {title}", 1)[1]
    return re.search(r"```toml\n(.*?)```", section, re.S).group(1)


def test_jeffcott_rotor_of_the_documentation():
    model = parse_model(_doc_example("A Jeffcott rotor"), path="jeffcott.toml")
    rotor = model.system.rotor
    assert model.name == "Jeffcott"
    assert rotor.n_stations == 5
    disk = rotor.disks[0]
    assert (disk.station, disk.mass) == (2, 5.0)
    assert rotor.positions[disk.station] == pytest.approx(0.25, rel=1e-12)
    springs = model.system.connections
    assert [c.kind for c in springs] == [ConnectionKind.SPRING] * 2
    assert [c.a for c in springs] == [StationRef(body="rotor", station=s) for s in (0, 4)]
    assert all(c.b is None for c in springs)
    for spring in springs:
        K, C = spring.coefficients.at(0.0)
        np.testing.assert_array_equal(K, np.eye(2) * 1e7)
        np.testing.assert_array_equal(C, 0.0)
    np.testing.assert_allclose(
        model.analysis.campbell.speeds, np.linspace(0, 6000, 13) * 2 * np.pi / 60, rtol=1e-12
    )


def test_lumped_jeffcott_with_point_mass_and_anisotropic_springs():
    text = """
name = "lumped"
[materials.stiff]
density = "1 kg/m^3"
young_modulus = "1000 GPa"
[rotor]
material = "stiff"
[[rotor.segments]]
length = "10 mm"
outer_diameter = "10 mm"
density = "0 kg/m^3"
[[rotor.point_masses]]
station = 0
mass = "2 kg"
[[springs]]
a = "rotor:0"
kxx = "1 MN/m"
kyy = "2 MN/m"
c = "30 N*s/m"
"""
    model = parse_model(text)
    assert model.system.rotor.mass == pytest.approx(2.0, rel=1e-12)  # the element adds none
    K, C = model.system.connections[0].coefficients.at(100.0)
    np.testing.assert_allclose(K, [[1e6, 0], [0, 2e6]], rtol=1e-12)
    np.testing.assert_allclose(C, np.eye(2) * 30, rtol=1e-12)


def test_simple_rotor_has_the_case_d_mass_and_centre_of_mass():
    model = load_model(SIMPLE)
    rotor = model.system.rotor
    assert len(rotor.elements) == 20  # spec 05 Case D: 20 beam elements
    assert len(model.system.ring.elements) == 2
    # spec 05 Case D: 616 g, 178 mm, centre of mass 114 mm from the compressor end;
    # 1 %: the acceptance tolerance (the file rounds wheel masses to 0.1 g)
    assert rotor.mass == pytest.approx(0.616, rel=0.01)
    assert rotor.length == pytest.approx(0.178, rel=1e-12)
    assert rotor.center_of_mass == pytest.approx(0.114, rel=0.01)


def test_simple_rotor_bearing_load_shares():
    model = load_model(SIMPLE)
    rotor = model.system.rotor
    inner = {c.bearing: c for c in model.system.connections if c.kind is ConnectionKind.INNER_FILM}
    z_cb, z_tb = (rotor.positions[inner[b].a.station] for b in ("CB", "TB"))
    z_g = rotor.center_of_mass
    # static reactions of a rigid rotor on two supports (lever rule)
    share_cb = (z_tb - z_g) / (z_tb - z_cb)
    share_tb = (z_g - z_cb) / (z_tb - z_cb)
    # spec 05 Case D: a_CB = 0.13, a_TB = 0.87 (1 %: the tolerance)
    assert share_cb == pytest.approx(0.13, rel=0.01)
    assert share_tb == pytest.approx(0.87, rel=0.01)
    weight = rotor.mass * G
    # spec 05 Case D: 0.78 N on the CB, 5.25 N on the TB, published to 2-3 digits
    assert share_cb * weight == pytest.approx(0.78, rel=0.01)
    assert share_tb * weight == pytest.approx(5.25, rel=0.01)


def test_simple_rotor_films_and_coefficients():
    model = load_model(SIMPLE)
    films = {c.name: c for c in model.system.connections}
    assert films["TB inner"].a == StationRef(body="rotor", station=14)
    assert films["TB inner"].b == StationRef(body="ring", station=2)
    assert films["CB outer"].b is None  # to ground
    ring = model.system.ring
    rotor = model.system.rotor
    for name in ("CB", "TB"):
        film = films[f"{name} inner"]
        # the ring station of each inner film lies under its rotor station
        assert ring.positions[film.b.station] == pytest.approx(
            rotor.positions[film.a.station], abs=1e-12
        )
    K, C = films["CB inner"].coefficients.at(100e3 * 2 * np.pi / 60)
    # the 100 krpm row of the table: kxy = 7.85 MN/m, cxx = 1500 N s/m
    assert K[0, 1] == pytest.approx(7.85e6, rel=1e-12)
    assert C[0, 0] == pytest.approx(1500.0, rel=1e-12)
    assert films["CB outer"].coefficients.speeds.size == 1  # constant table
    assert "PLACEHOLDER" in model.source.text


def test_simple_rotor_analysis_settings():
    settings = load_model(SIMPLE).analysis
    assert settings.requested == ("free_free", "campbell", "unbalance", "balance")
    assert settings.campbell.speeds.size == 21
    assert settings.unbalance.allowed_amplitude == pytest.approx(0.175e-3, rel=1e-12)
    assert settings.unbalance.allowed_station == StationRef(body="rotor", station=0)
    # G100 is 100 mm/s
    assert settings.balance.grade == pytest.approx(0.1, rel=1e-12)


def test_missing_file_is_a_model_file_error(tmp_path):
    with pytest.raises(ModelFileError, match="cannot read the file"):
        load_model(tmp_path / "nowhere.toml")
