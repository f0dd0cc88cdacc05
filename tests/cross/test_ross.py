"""Cross-checks of turborotor's linear rotordynamics against ROSS on the same models.

Two models are built in turborotor and carried over to ROSS element by element
(:func:`turborotor.interop.to_ross`):

- the Case B turbocharger of ``examples/tc_sfrb.toml``: the rotor alone (free-free
  modes) and the whole system, rotor + 20-element ring + inner and outer films
  (damped modes, imbalance response);
- the six-element rotor of Friswell et al. Example 5.9.1 [1]_ on anisotropic,
  cross-coupled, damped bearings (a smaller rotor on bearings).

ROSS spins every shaft of a co-axial rotor at the shaft speed, so turborotor
assembles the ring with ``ring_speed_ratio=1`` here. ROSS has six DOFs per node;
only modes whose displacement lies in the lateral DOFs are compared.

ROSS's ``run_modal`` wraps its eigenvalues in result objects whose orbit
calculation compiles an (uncached) numba function on first use, about 20 s on a
2-core machine; the eigenvalues are therefore taken from ROSS's own state matrix
``Rotor.A(speed)`` with the LAPACK solver that ROSS's dense path calls
(``scipy.linalg.eig``). The imbalance response is ROSS's ``run_unbalance_response``.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Example 5.9.1.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ross")

from turborotor.interop import ross_node, to_ross
from turborotor.io import load_model
from turborotor.linear import (
    EigenMethod,
    damped_modes,
    free_free_modes,
    unbalance_response,
)
from turborotor.model import (
    Body,
    CoefficientTable,
    Connection,
    ConnectionKind,
    Imbalance,
    Material,
    RotorSystem,
    ShaftElement,
    StationRef,
)
from turborotor.rotor import assemble, disk_from_geometry
from turborotor.units import rpm_to_rad_s

pytestmark = pytest.mark.ross

CASE_B = Path(__file__).resolve().parents[2] / "examples" / "tc_sfrb.toml"

#: ROSS DOFs per node, and the lateral ones in turborotor's order [x, y, theta_x, theta_y]
#: (ROSS's alpha is the rotation about x, beta about y)
ROSS_DOF = 6
ROSS_LATERAL = (0, 1, 3, 4)

#: Tolerances. Both codes discretise the same equations with the same element
#: (Nelson's Timoshenko beam, Cowper's shear coefficient, consistent mass): the
#: free-free frequencies agree to ~1e-8 and the damped ones to ~2e-4 at the highest
#: modes compared (the gyroscopic matrices of the two codes differ in round-off-
#: level details of their integration). FREQ_RTOL = 1e-3 is five times that and
#: inside the 0.5 % the project asks of a cross-check.
FREQ_RTOL = 1e-3
#: damping ratios: same origin, measured differences <= 1e-4 absolute
ZETA_ATOL = 1e-3
#: imbalance response: an error d(omega) / omega in a natural frequency becomes a
#: relative error of up to (d(omega) / omega) / zeta in the amplitude near a
#: resonance; with 2e-4 and zeta ~ 0.01 that is 2 %, the project's acceptance
UNBALANCE_RTOL = 2e-2


def lateral_share(rotor, vectors: np.ndarray) -> np.ndarray:
    """Share of each eigenvector's displacement part in the lateral DOFs of ``rotor``."""
    ndof = rotor.ndof
    disp = np.abs(vectors[:ndof]) ** 2
    lateral = (ROSS_DOF * np.arange(ndof // ROSS_DOF)[:, None] + np.asarray(ROSS_LATERAL)).ravel()
    return disp[lateral].sum(axis=0) / disp.sum(axis=0)


def ross_lateral_modes(rotor, speed: float, n_modes: int, min_hz: float = 1.0):
    """The lowest underdamped lateral modes of a ROSS rotor at ``speed`` (rad/s).

    Returns damped natural frequencies (Hz) and damping ratios, ascending.
    """
    import scipy.linalg as sla

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        lam, vec = sla.eig(rotor.A(speed=speed))
    # keep one root of each pair, modes in the lateral DOFs, above the rigid modes
    lateral = lateral_share(rotor, vec) > 0.99
    keep = lateral & (lam.imag > 2 * math.pi * min_hz)
    lam = lam[keep]
    lam = lam[np.argsort(lam.imag)][:n_modes]
    return lam.imag / (2 * math.pi), -lam.real / np.abs(lam)


# --- the Case B turbocharger ---------------------------------------------------------


@pytest.fixture(scope="module")
def case_b():
    return load_model(CASE_B)


@pytest.fixture(scope="module")
def case_b_ross(case_b):
    return to_ross(case_b)


@pytest.fixture(scope="module")
def case_b_model(case_b):
    return assemble(case_b.system, ring_speed_ratio=1.0)


def test_case_b_free_free_frequencies_agree(case_b) -> None:
    body = case_b.system.rotor
    ours = free_free_modes(body, 4)["freefree_frequency"].values
    pairs, zeta = ross_lateral_modes(to_ross(RotorSystem(rotor=body)), 0.0, 8, min_hz=10.0)
    # ROSS solves both planes: each free-free frequency comes as a degenerate pair
    # (resolved to ~1e-9 by the non-symmetric solve of the free body's state matrix)
    np.testing.assert_allclose(pairs[0::2], pairs[1::2], rtol=1e-7)
    theirs = pairs[0::2]
    np.testing.assert_allclose(ours, theirs, rtol=FREQ_RTOL)
    np.testing.assert_allclose(zeta, 0.0, atol=1e-9)  # undamped
    # and both reproduce the impact test that the model was calibrated to (spec 05)
    np.testing.assert_allclose(theirs[:2], [996.0, 4328.0], rtol=5e-3)


@pytest.mark.parametrize("krpm", [60.0, 240.0])
def test_case_b_damped_modes_agree(case_b_ross, case_b_model, krpm: float) -> None:
    speed = rpm_to_rad_s(krpm * 1e3)
    n = 12
    f, zeta = ross_lateral_modes(case_b_ross, speed, n)
    dense = damped_modes(case_b_model, [speed], n, method=EigenMethod.DENSE)
    np.testing.assert_allclose(dense["natural_frequency"].values[0], f, rtol=FREQ_RTOL)
    np.testing.assert_allclose(dense["damping_ratio"].values[0], zeta, atol=ZETA_ATOL)
    # the default (sparse, nearest-to-zero) path may skip modes whose |lambda| is far
    # above their damped frequency (the inner-film modes near 0.5X with zeta ~ 1);
    # every mode it does return must be one of ROSS's
    sparse = damped_modes(case_b_model, [speed], n, method=EigenMethod.SPARSE)
    f_sparse = sparse["natural_frequency"].values[0]
    f_sparse = f_sparse[np.isfinite(f_sparse) & (f_sparse <= f[-1] * (1 + FREQ_RTOL))]
    match = np.abs(f_sparse[:, None] / f[None, :] - 1.0) < FREQ_RTOL
    assert np.all(match.any(axis=1)), "a sparse-path mode that ROSS does not have"
    missed = ~match.any(axis=0)
    assert np.all(zeta[missed] > 0.99), f"sparse path missed modes with zeta {zeta[missed]}"


def test_case_b_unbalance_response_agrees(case_b, case_b_ross, case_b_model) -> None:
    speeds = rpm_to_rad_s(np.linspace(30e3, 240e3, 8))
    imbalances = case_b.system.imbalances
    ours = unbalance_response(case_b_model, speeds)["response"].values
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        theirs = case_b_ross.run_unbalance_response(
            [i.station for i in imbalances],
            [i.amount for i in imbalances],
            [i.phase for i in imbalances],
            frequency=speeds,
        ).forced_resp
    for station in (3, 25, 37, 58):  # compressor nose, CB, TB, turbine nose
        for d in (0, 1):
            theirs_sd = theirs[ROSS_DOF * ross_node(case_b, "rotor", station) + d]
            # complex amplitudes: both codes use F_x = U e^{i phi}, F_y = -i U e^{i phi}
            err = np.abs(ours[:, station, d] - theirs_sd) / np.abs(theirs_sd)
            assert np.all(err < UNBALANCE_RTOL), (station, d, err.max())
    # the ring follows too (its nodes come after the rotor's in ROSS)
    ring = ROSS_DOF * ross_node(case_b, "ring", 2)
    node = case_b_model.dof_map.node("ring", 2)
    err = np.abs(ours[:, node, 0] - theirs[ring]) / np.abs(theirs[ring])
    assert np.all(err < UNBALANCE_RTOL)


# --- a smaller rotor on bearings (Friswell et al. Example 5.9.1) -----------------------


def friswell_system(k_xx: float, k_yy: float, k_xy: float, c: float) -> RotorSystem:
    """Friswell 5.9.1: 1.5 m, 50 mm steel shaft, 6 elements, two disks, end bearings."""
    steel = Material(name="steel", density=7810.0, young_modulus=211e9, shear_modulus=81.2e9)
    shaft = ShaftElement(length=0.25, outer_diameter=0.05, material=steel)
    disks = (
        disk_from_geometry(
            station=2, density=7810.0, width=0.07, outer_diameter=0.28, inner_diameter=0.05
        ),
        disk_from_geometry(
            station=4, density=7810.0, width=0.07, outer_diameter=0.35, inner_diameter=0.05
        ),
    )
    rotor = Body(name="rotor", elements=(shaft,) * 6, disks=disks)
    table = CoefficientTable.constant([[k_xx, k_xy], [-k_xy, k_yy]], [[c, 0.0], [0.0, c]])
    bearings = tuple(
        Connection(
            name=f"bearing {s}",
            kind=ConnectionKind.SPRING,
            a=StationRef(body="rotor", station=s),
            b=None,
            coefficients=table,
        )
        for s in (0, 6)
    )
    imbalances = (
        Imbalance(station=2, amount=1e-4, phase=0.0),
        Imbalance(station=4, amount=2e-4, phase=math.pi / 2),
    )
    return RotorSystem(rotor=rotor, connections=bearings, imbalances=imbalances)


@pytest.mark.parametrize("rpm", [0.0, 4000.0])
def test_friswell_rotor_reproduces_the_published_frequencies(rpm: float) -> None:
    # Friswell 5.9.1, isotropic undamped 1 MN/m bearings, rad/s, as tabulated in
    # ROSS's test suite (/work/shared/reference/rotors.md). That table also lists
    # 650.41 rad/s at both speeds: a single, speed-independent root, i.e. one of
    # ROSS's torsional or axial modes; the lateral modes here leave it out
    published = {
        0.0: [86.66, 86.66, 274.31, 274.31, 716.78],
        4000.0: [85.39, 87.80, 251.78, 294.71, 600.18],
    }[rpm]
    system = friswell_system(1e6, 1e6, 0.0, 0.0)
    ours = damped_modes(assemble(system), [rpm_to_rad_s(rpm)], 5)["natural_frequency"].values[0]
    theirs, _ = ross_lateral_modes(to_ross(system), rpm_to_rad_s(rpm), 5)
    # published to 0.01 rad/s: 1e-4 relative covers the rounding of the table
    np.testing.assert_allclose(2 * math.pi * ours, published, rtol=1e-4)
    np.testing.assert_allclose(2 * math.pi * theirs, published, rtol=1e-4)


@pytest.mark.parametrize("rpm", [0.0, 2000.0, 6000.0])
def test_friswell_rotor_on_damped_cross_coupled_bearings(rpm: float) -> None:
    system = friswell_system(1.0e6, 1.5e6, 0.3e6, 300.0)
    ours = damped_modes(assemble(system), [rpm_to_rad_s(rpm)], 6)
    f, zeta = ross_lateral_modes(to_ross(system), rpm_to_rad_s(rpm), 6)
    np.testing.assert_allclose(ours["natural_frequency"].values[0], f, rtol=FREQ_RTOL)
    np.testing.assert_allclose(ours["damping_ratio"].values[0], zeta, atol=ZETA_ATOL)


def test_friswell_rotor_unbalance_response_agrees() -> None:
    system = friswell_system(1.0e6, 1.5e6, 0.3e6, 300.0)
    speeds = rpm_to_rad_s(np.linspace(100.0, 6000.0, 30))
    ours = unbalance_response(assemble(system), speeds)["response"].values
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        theirs = (
            to_ross(system)
            .run_unbalance_response([2, 4], [1e-4, 2e-4], [0.0, math.pi / 2], frequency=speeds)
            .forced_resp
        )
    for station in range(7):
        for d in (0, 1):
            ref = theirs[ROSS_DOF * station + d]
            err = np.abs(ours[:, station, d] - ref) / np.abs(ref)
            assert np.all(err < UNBALANCE_RTOL), (station, d, err.max())
