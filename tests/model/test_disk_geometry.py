"""Disks from geometry: the mass and inertias of a hollow cylinder."""

import math

import numpy as np
import pytest

from turborotor.io import ModelFileError, parse_model
from turborotor.model import Material, ShaftElement, cylinder_disk, cylinder_properties


def _integrated(width, outer, inner, density, n=24):
    """m, I_p, I_t by Gauss-Legendre quadrature over the cylinder's volume.

    The integrands are polynomials in r and z (degree <= 3 in r, 2 in z), which
    n-point Gauss-Legendre integrates exactly; sin^2 over a full turn is integrated
    exactly by the n-point periodic midpoint rule (n > 2): the only error is round-off.
    """
    x, w = np.polynomial.legendre.leggauss(n)
    r = 0.25 * (outer - inner) * x + 0.25 * (outer + inner)
    wr = 0.25 * (outer - inner) * w
    z = 0.5 * width * x
    wz = 0.5 * width * w
    phi = (np.arange(n) + 0.5) * 2 * math.pi / n
    wphi = np.full(n, 2 * math.pi / n)
    R, Z, P = np.meshgrid(r, z, phi, indexing="ij")
    dm = density * R * np.einsum("i,j,k->ijk", wr, wz, wphi)
    mass = dm.sum()
    polar = (R**2 * dm).sum()
    transverse = (((R * np.sin(P)) ** 2 + Z**2) * dm).sum()
    return mass, polar, transverse


@pytest.mark.parametrize(
    ("width", "outer", "inner"),
    [(0.010, 0.040, 0.0), (0.012, 0.050, 0.008), (0.050, 0.006, 0.003), (0.001, 0.080, 0.07)],
)
def test_cylinder_equals_the_volume_integral(width, outer, inner):
    expected = _integrated(width, outer, inner, 7850.0)
    got = cylinder_properties(width=width, outer_diameter=outer, inner_diameter=inner,
                              density=7850.0)  # fmt: skip
    # quadrature exact for these integrands: agreement to round-off
    assert got == pytest.approx(expected, rel=1e-12)


def test_thin_disk_and_long_rod_limits():
    m, ip, it = cylinder_properties(width=1e-7, outer_diameter=0.1, density=2700.0)
    assert it == pytest.approx(ip / 2, rel=1e-10)  # thin disk: perpendicular-axis theorem
    m, ip, it = cylinder_properties(width=1.0, outer_diameter=1e-4, density=7850.0)
    assert it == pytest.approx(m * 1.0**2 / 12, rel=1e-8)  # slender rod about its centre


def test_mass_is_that_of_a_shaft_element_of_the_same_section():
    steel = Material(name="steel", density=7850.0, young_modulus=205e9)
    element = ShaftElement(length=0.02, outer_diameter=0.03, inner_diameter=0.01, material=steel)
    disk = cylinder_disk(station=0, width=0.02, outer_diameter=0.03, inner_diameter=0.01,
                         density=7850.0)  # fmt: skip
    assert disk.mass == pytest.approx(element.mass, rel=1e-14)


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        ("width = '0 mm'\nouter_diameter = '40 mm'\ndensity = '2700 kg/m3'", "must be positive"),
        ("width = '10 mm'\nouter_diameter = '40 mm'\ninner_diameter = '40 mm'\n"
         "density = '2700 kg/m3'", "must be smaller"),
        ("width = '10 mm'\nouter_diameter = '40 mm'", "exactly one of density or material"),
        ("width = '10 mm'\nouter_diameter = '40 mm'\nmaterial = 'alu'\nmass = '1 g'",
         "not both"),
        ("width = '10 mm'\nouter_diameter = '40 mm'\nmaterial = 'steel2'", "unknown material"),
    ],
)  # fmt: skip
def test_bad_disk_geometry_is_located(bad, message):
    with pytest.raises(ModelFileError, match=message) as err:
        parse_model(_model(bad), path="disk.toml")
    assert err.value.line is not None
    assert err.value.field.startswith("rotor.disks[0]")


def _model(disk: str) -> str:
    return f"""
[materials.steel]
density = "7850 kg/m^3"
young_modulus = "205 GPa"

[materials.alu]
density = "2700 kg/m^3"
young_modulus = "70 GPa"

[rotor]
material = "steel"

[[rotor.segments]]
length = "100 mm"
n_elements = 2
outer_diameter = "6 mm"

[[rotor.disks]]
station = 1
{disk}
"""


@pytest.mark.parametrize("density", ["material = 'alu'", "density = '2.7 g/cm^3'"])
def test_a_disk_by_geometry_in_the_model_file(density):
    model = parse_model(
        _model(f"width = '12 mm'\nouter_diameter = '50 mm'\ninner_diameter = '8 mm'\n{density}"),
        path="disk.toml",
    )
    disk = model.system.rotor.disks[0]
    m, ip, it = _integrated(0.012, 0.050, 0.008, 2700.0)
    assert (disk.mass, disk.polar_inertia, disk.transverse_inertia) == pytest.approx(
        (m, ip, it), rel=1e-12
    )
