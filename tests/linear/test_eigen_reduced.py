"""Campbell diagram on a reduced model, against the same diagram on the full model."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import load_model
from turborotor.linear import campbell, unbalance_response
from turborotor.rotor import assemble
from turborotor.rotor.reduction import Reduction, craig_bampton
from turborotor.units import rpm_to_rad_s

ROOT = Path(__file__).resolve().parents[2]
#: twice the top speed of the examples (240 krpm = 4 kHz), rad/s
W_MAX = 2.0 * np.pi * 8e3


@pytest.mark.parametrize("example", ["tc_sfrb.toml", "simple_rotor.toml"])
def test_campbell_with_a_reduction_matches_the_full_campbell(example):
    # The full model's default solver (shift-invert Arnoldi) and the reduced model's
    # (dense) list the same 12 lowest modes; below 8 kHz each damped frequency agrees
    # within the reduction's 0.1 % target (tests/rotor/test_reduction.py), and its
    # whirl and shape label are the same.
    tc = load_model(ROOT / "examples" / example)
    full = assemble(tc.system)
    speeds = rpm_to_rad_s(np.linspace(30e3, 240e3, 5))
    ref = campbell(full, speeds, 12)
    red = campbell(full, speeds, 12, reduction=Reduction())
    # same layout: dimensions, coordinates and variables (shapes on every node)
    assert dict(red.sizes) == dict(ref.sizes)
    assert set(red.data_vars) == set(ref.data_vars)
    for name in ("node", "body", "station", "z", "speed", "direction"):
        assert np.array_equal(red[name].values, ref[name].values)
    in_range = np.abs(ref.eigenvalue.values) < W_MAX
    assert np.count_nonzero(in_range) >= 5 * 8
    f_ref = ref.natural_frequency.values[in_range]
    f_red = red.natural_frequency.values[in_range]
    assert np.all(np.abs(f_red / f_ref - 1.0) < 1e-3)
    zeta_ref = ref.damping_ratio.values[in_range]
    assert np.all(np.abs(red.damping_ratio.values[in_range] - zeta_ref) < 1e-3)
    assert np.array_equal(red.whirl.values[in_range], ref.whirl.values[in_range])
    assert np.array_equal(red.shape.values[in_range], ref.shape.values[in_range])
    assert red.attrs["model"].startswith("craig_bampton reduction")
    assert ref.attrs["model"] == f"full: {full.n_dof} DOFs"


def test_roots_beyond_the_reduced_models_limit_are_dropped():
    # The reduced model has roots far above its lowest omitted mode (film relaxation
    # against a truncated stiffness, |lambda| ~ 1e7 1/s on Case B, with Im(lambda)
    # near half the shaft speed). They are not roots of the full model, so the
    # analysis drops them and says where its list is complete.
    tc = load_model(ROOT / "examples" / "tc_sfrb.toml")
    reduced = craig_bampton(assemble(tc.system))
    ds = campbell(reduced, rpm_to_rad_s(np.array([30e3])), 24)
    lam = ds.eigenvalue.values[0]
    lam = lam[np.isfinite(lam)]
    assert np.all(np.abs(lam) < reduced.frequency_limit)
    assert ds.search_radius.values[0] == reduced.frequency_limit
    with pytest.raises(TypeError, match="already reduced"):
        campbell(reduced, 3000.0, reduction=Reduction())


def test_unbalance_response_on_a_reduced_model():
    # The wheels' imbalance acts on interior DOFs, carried by the reduced basis; the
    # response at the output stations (kept physical) follows the full model's to
    # within the reduction's frequency error near the resonances (0.1 %) and far
    # better between them: 1e-3 of the largest amplitude over the sweep (measured
    # 2.5e-4 on Case B at 15 speeds, 30-240 krpm).
    tc = load_model(ROOT / "examples" / "tc_sfrb.toml")
    full = assemble(tc.system)
    outputs = tc.analysis.unbalance.output_stations
    reduced = craig_bampton(full, output_stations=outputs)
    speeds = rpm_to_rad_s(np.linspace(30e3, 240e3, 15))
    a = unbalance_response(full, speeds).response.values
    b = unbalance_response(reduced, speeds).response.values
    assert b.shape == a.shape
    nodes = [full.dof_map.node(r.body, r.station) for r in outputs]
    scale = np.abs(a[:, nodes]).max()
    assert np.abs(b[:, nodes] - a[:, nodes]).max() < 1e-3 * scale
