"""Model builders shared by the linear-analysis tests."""

from types import SimpleNamespace

import numpy as np
import pytest

from turborotor.model import (
    Body,
    CoefficientTable,
    Connection,
    ConnectionKind,
    Disk,
    Imbalance,
    Material,
    RotorSystem,
    ShaftElement,
    StationRef,
)
from turborotor.rotor import disk_from_geometry

#: Friswell et al. (2010) Example 5.9.1 steel
FRISWELL_STEEL = Material(name="steel", density=7810.0, young_modulus=211e9, shear_modulus=81.2e9)

#: an effectively rigid shaft: E 1e4 times steel's, so that shaft bending is ~1e-8 of
#: the support flexibility in the rigid-body tests below
RIGID = Material(name="rigid", density=7800.0, young_modulus=2e15, poisson_ratio=0.3)


def spring(name, body, station, K, C=None, b=None):
    """A constant connection from (body, station) to ground or to ``b``."""
    K = np.asarray(K, float) * (np.eye(2) if np.ndim(K) == 0 else 1.0)
    C = (
        np.zeros((2, 2))
        if C is None
        else np.asarray(C, float) * (np.eye(2) if np.ndim(C) == 0 else 1)
    )
    return Connection(
        name=name,
        kind=ConnectionKind.SPRING,
        a=StationRef(body=body, station=station),
        b=b,
        coefficients=CoefficientTable.constant(K, C),
    )


@pytest.fixture
def friswell_system() -> RotorSystem:
    """Friswell Example 5.9.1: 6 Timoshenko elements, two rigid disks, 1 MN/m bearings."""
    els = tuple(
        ShaftElement(length=0.25, outer_diameter=0.05, material=FRISWELL_STEEL) for _ in range(6)
    )
    disks = tuple(
        disk_from_geometry(
            station=s, density=7810.0, width=0.07, outer_diameter=od, inner_diameter=0.05
        )
        for s, od in ((2, 0.28), (4, 0.35))
    )
    rotor = Body(name="rotor", elements=els, disks=disks)
    conns = (spring("left", "rotor", 0, 1e6), spring("right", "rotor", 6, 1e6))
    return RotorSystem(rotor=rotor, connections=conns)


def rigid_rotor(k=1e6, q=0.0, c=0.0, length=0.3, diameter=0.05, n=6) -> RotorSystem:
    """A uniform rigid rotor on two identical bearings at its ends.

    Each bearing: K = [[k, q], [-q, k]], C = c I.
    """
    el = ShaftElement(length=length / n, outer_diameter=diameter, material=RIGID)
    rotor = Body(name="rotor", elements=(el,) * n)
    K = np.array([[k, q], [-q, k]])
    conns = (spring("A", "rotor", 0, K, c), spring("B", "rotor", n, K, c))
    return RotorSystem(rotor=rotor, connections=conns)


def rigid_rotor_and_ring(k_i, k_o, c_i=0.0, c_o=0.0) -> RotorSystem:
    """Rigid rotor (0.1 m) on two inner films to a rigid ring (0.04 m) on two outer films.

    Films at z = 0.03 and 0.07 m, symmetric about both centres of mass (z = 0.05 m).
    """
    rotor = Body(
        name="rotor",
        elements=(ShaftElement(length=0.01, outer_diameter=0.01, material=RIGID),) * 10,
        disks=(
            Disk(station=0, mass=0.02, polar_inertia=3e-6, transverse_inertia=2e-6),
            Disk(station=10, mass=0.02, polar_inertia=3e-6, transverse_inertia=2e-6),
        ),
    )
    ring_el = ShaftElement(length=0.01, outer_diameter=0.02, inner_diameter=0.012, material=RIGID)
    ring = Body(name="ring", elements=(ring_el,) * 4, z0=0.03)
    conns = []
    for rs, gs in ((3, 0), (7, 4)):
        ref = StationRef(body="ring", station=gs)
        conns.append(spring(f"inner {rs}", "rotor", rs, k_i, c_i, b=ref))
        conns.append(spring(f"outer {gs}", "ring", gs, k_o, c_o))
    return RotorSystem(rotor=rotor, ring=ring, connections=tuple(conns))


def rigid_inertia(body: Body) -> tuple[float, float, float]:
    """Mass, transverse inertia about the centre of mass and polar inertia (closed form)."""
    z, zc = body.positions, body.center_of_mass
    m = It = Ip = 0.0
    for k, e in enumerate(body.elements):
        zm = 0.5 * (z[k] + z[k + 1])
        r2 = (e.outer_diameter**2 + e.inner_diameter**2) / 4  # R^2 + r^2
        m += e.mass
        It += e.mass * (e.length**2 / 12 + r2 / 4 + (zm - zc) ** 2)
        Ip += e.mass * r2 / 2
    for d in body.disks:
        m += d.mass
        It += d.transverse_inertia + d.mass * (z[d.station] - zc) ** 2
        Ip += d.polar_inertia
    return m, It, Ip


#: overhung rotor: span a between supports, overhang b to the disk, shaft diameter d
OVERHUNG = {"a": 0.2, "b": 0.1, "d": 0.012, "E": 2e11, "k": 1e10, "m": 2.0, "It": 4e-3, "Ip": 7e-3}


def overhung_rotor(imbalance: float = 0.0) -> RotorSystem:
    """Massless shaft on two isotropic springs (z = 0, a), disk at the free end z = a + b."""
    p = OVERHUNG
    steel = Material(name="s", density=7800.0, young_modulus=p["E"], poisson_ratio=0.3)
    els = tuple(
        ShaftElement(length=L, outer_diameter=p["d"], material=steel, density=0.0)
        for L in (p["a"] / 2, p["a"] / 2, p["b"])
    )
    disk = Disk(station=3, mass=p["m"], polar_inertia=p["Ip"], transverse_inertia=p["It"])
    rotor = Body(name="rotor", elements=els, disks=(disk,))
    imbs = (Imbalance(station=3, amount=imbalance),) if imbalance else ()
    conns = (spring("A", "rotor", 0, p["k"]), spring("B", "rotor", 2, p["k"]))
    return RotorSystem(rotor=rotor, connections=conns, imbalances=imbs)


def overhung_tip_stiffness() -> np.ndarray:
    """2x2 stiffness of the disk station in (x, theta_y), Euler-Bernoulli shaft.

    Unit-load method: a tip force P and moment M bend the shaft,
      x = P b^2 (a+b) / 3EI + M b (2a+3b) / 6EI,  theta_y = P b (2a+3b) / 6EI + M (a+3b) / 3EI,
    and load the springs with R = P (-b/a, (a+b)/a) and R = M (-1/a, 1/a), adding
    sum R_i R_j / k to the flexibility.
    """
    p = OVERHUNG
    a, b, k = p["a"], p["b"], p["k"]
    EI = p["E"] * np.pi / 64 * p["d"] ** 4
    F = np.array(
        [
            [b**2 * (a + b) / (3 * EI), b * (2 * a + 3 * b) / (6 * EI)],
            [b * (2 * a + 3 * b) / (6 * EI), (a + 3 * b) / (3 * EI)],
        ]
    )
    R = np.array([[-b / a, (a + b) / a], [-1 / a, 1 / a]])
    return np.linalg.inv(F + R @ R.T / k)


@pytest.fixture
def models() -> SimpleNamespace:
    """The builders above, for test modules (conftest is not importable by name)."""
    return SimpleNamespace(
        spring=spring,
        rigid_rotor=rigid_rotor,
        rigid_rotor_and_ring=rigid_rotor_and_ring,
        rigid_inertia=rigid_inertia,
        overhung_rotor=overhung_rotor,
        overhung_tip_stiffness=overhung_tip_stiffness,
        overhung=OVERHUNG,
        steel=FRISWELL_STEEL,
    )
