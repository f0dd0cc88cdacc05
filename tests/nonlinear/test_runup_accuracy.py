"""Integrator accuracy of Case B's run-up at the default tolerance (the issue's check).

Halving the tolerances (``rtol`` and ``atol``) must change the total motion and the
SSV amplitude by less than 1 % at 60 and 240 krpm, 0.5 s of motion per speed, the
last 0.2 s kept (the defaults of ``[analysis.transient]``): a result that moves by
more when the error control tightens is not converged. The films are the
reference films of :func:`tests.conftest.held_thd` at every speed (the check is of
the integration, not of the THD), on the short-bearing tier.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from turborotor.io import parse_model
from turborotor.nonlinear.runup import run_up
from turborotor.nonlinear.spectra import runup_spectra

ROOT = Path(__file__).parents[2]

TWO_SPEEDS = """
[analysis.transient]
speeds = ["60 krpm", "240 krpm"]
"""


@pytest.fixture(scope="module")
def case_b():
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    text = text[: text.index("\n[analysis.transient]")] + TWO_SPEEDS
    return parse_model(text, path="tc_two_speeds.toml")


def test_halving_the_tolerance_changes_motion_and_ssv_by_under_one_percent(case_b, held_thd):
    thd = held_thd(case_b, [30e3, 240e3])
    settings = case_b.analysis.transient
    halved = dataclasses.replace(settings, rtol=settings.rtol / 2, atol=settings.atol / 2)
    runs = [run_up(case_b, thd, s) for s in (settings, halved)]
    assert all(np.all(ds["integrator_ok"].values == 1) for ds in runs)
    # the tighter run takes more steps: the control did tighten
    assert np.all(runs[1]["steps"].values > runs[0]["steps"].values)
    spectra = [runup_spectra(ds) for ds in runs]
    total = [sp["total_motion"].values for sp in spectra]
    np.testing.assert_array_less(np.abs(total[1] / total[0] - 1.0), 0.01)
    ssv = [sp["amp_ssv"].values for sp in spectra]
    has = np.isfinite(ssv[0]) & np.isfinite(ssv[1])
    assert has.any()  # an SSV to compare (the held films whirl at 60 krpm)
    np.testing.assert_array_equal(np.isfinite(ssv[0]), np.isfinite(ssv[1]))
    np.testing.assert_array_less(np.abs(ssv[1][has] / ssv[0][has] - 1.0), 0.01)
