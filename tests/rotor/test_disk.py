"""Rigid disk matrices and disks from geometry."""

import numpy as np
import pytest

from turborotor.model import Disk
from turborotor.rotor import disk_from_geometry, disk_matrices


def test_disk_from_geometry_is_a_thick_annulus():
    # Friswell et al. (2010) Example 5.9.1, disk 1: 70 mm thick, 280 mm OD, 50 mm
    # bore, steel 7810 kg/m^3; closed forms of a uniform annulus
    d = disk_from_geometry(
        station=2, density=7810.0, width=0.07, outer_diameter=0.28, inner_diameter=0.05
    )
    m = 7810.0 * np.pi / 4 * (0.28**2 - 0.05**2) * 0.07
    assert d.mass == pytest.approx(m, rel=1e-14)
    assert d.mass == pytest.approx(32.59, abs=0.01)  # the book's 32.59 kg
    Ip = m * (0.28**2 + 0.05**2) / 8
    assert d.polar_inertia == pytest.approx(Ip, rel=1e-14)
    assert d.transverse_inertia == pytest.approx(Ip / 2 + m * 0.07**2 / 12, rel=1e-14)
    with pytest.raises(ValueError, match="inner_diameter"):
        disk_from_geometry(station=0, density=1.0, width=1.0, outer_diameter=1.0, inner_diameter=2)


def test_disk_matrices_sign_convention():
    # I_t theta_x'' + Omega I_p theta_y' = M_x ; I_t theta_y'' - Omega I_p theta_x' = M_y
    M, G = disk_matrices(Disk(station=0, mass=2.0, polar_inertia=0.3, transverse_inertia=0.2))
    assert np.array_equal(np.diag(M), [2.0, 2.0, 0.2, 0.2])
    assert G[2, 3] == 0.3
    assert G[3, 2] == -0.3
    assert np.array_equal(G, -G.T)
