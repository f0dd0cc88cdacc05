"""ISO 1940 permissible imbalance: the spec's reference case (spec page 03)."""

import pytest

from turborotor.linear import balance_quality


def test_g100_at_280_krpm_reproduces_the_spec():
    # G100, 280 krpm (29,322 rad/s), 112 g, bearings 21.48 mm apart, wheels 65.89 mm:
    # e_lim = 3.4 um, U_lim = 0.382 g mm, adjusted 0.125 g mm (spec page 03, as
    # published to 2-3 significant figures; the tolerances are half a unit of the
    # last published digit)
    speed = 280e3 * 2 * 3.141592653589793 / 60
    q = balance_quality(100.0, speed, 0.112, 21.48e-3, 65.89e-3)
    assert speed == pytest.approx(29322, abs=0.5)
    assert q.e_lim == pytest.approx(3.4e-6, abs=0.05e-6)
    assert q.U_lim == pytest.approx(0.382e-6, abs=0.0005e-6)  # kg m (1 g mm = 1e-6)
    assert q.U_lim_adjusted == pytest.approx(0.125e-6, abs=0.0005e-6)
    assert q.to_dict()["U_lim"] == q.U_lim


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="speed"):
        balance_quality(100.0, 0.0, 0.1, 0.02, 0.06)
