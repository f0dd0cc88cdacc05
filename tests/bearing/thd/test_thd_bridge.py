"""The bridge to the transient: films rebuilt from a THD result reproduce its K and C."""

import numpy as np
import pytest

from turborotor.bearing.thd import CASE_A_SPEEDS_RPM, rpm_to_rad_s
from turborotor.bearing.thd.bridge import operating_films, result_settings
from turborotor.model.bearing import BearingModel
from turborotor.model.thd_settings import THDSettings


@pytest.fixture(scope="module")
def case_a_model(case_a_inputs) -> BearingModel:
    system, oil, conditions = case_a_inputs
    return BearingModel(
        system=system,
        lubricant=oil,
        conditions=conditions,
        speeds=rpm_to_rad_s(CASE_A_SPEEDS_RPM),
    )


def test_the_result_records_the_settings_it_was_computed_with(case_a_sweep):
    assert result_settings(case_a_sweep) == THDSettings()


@pytest.mark.parametrize("rpm", [30_000.0, 240_000.0])
def test_kernels_at_the_stored_state_reproduce_the_thds_coefficients(
    case_a_model, case_a_sweep, rpm
):
    """K and C of each film from its rebuilt kernel against the THD result's.

    Both come from the same discrete film (clearance and viscosity fields, grooves,
    supply pressure, grid, cavitation model) solved to the THD's film tolerance
    (1e-10 of the scaled residual) at the same position, so they agree to the
    Newton solution's precision: 1e-8 of the largest coefficient.
    """
    films = operating_films(case_a_model, case_a_sweep, rpm_to_rad_s(rpm))
    assert set(films) == {(b, f) for b in ("TB", "CB") for f in ("inner", "outer")}
    at = case_a_sweep.sel(speed=rpm)
    for (bearing, film), operating in films.items():
        kernel = operating.kernel()
        kernel.start(operating.eccentricity)
        _, K, C = kernel.force(operating.eccentricity, coefficients=True)
        want_K = at[f"K_{film}"].sel(bearing=bearing).transpose("row", "col").values
        want_C = at[f"C_{film}"].sel(bearing=bearing).transpose("row", "col").values
        np.testing.assert_allclose(K, want_K, rtol=0, atol=1e-8 * np.abs(want_K).max())
        np.testing.assert_allclose(C, want_C, rtol=0, atol=1e-8 * np.abs(want_C).max())


def test_a_result_of_other_inputs_or_speeds_is_refused(case_a_model, case_a_sweep):
    import dataclasses

    other = dataclasses.replace(
        case_a_model,
        conditions=dataclasses.replace(case_a_model.conditions, supply_temperature=90.0),
    )
    with pytest.raises(ValueError, match="other bearing inputs"):
        operating_films(other, case_a_sweep, rpm_to_rad_s(30_000.0))
    with pytest.raises(ValueError, match="has no speed"):
        operating_films(case_a_model, case_a_sweep, rpm_to_rad_s(31_000.0))
