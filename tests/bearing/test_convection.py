"""Film-wall convection: cited Nusselt numbers, transition continuity and monotonicity."""

import numpy as np
import pytest

from turborotor.model.convection import (
    ConvectionModel,
    LaminarWallCondition,
    TurbulentCorrelation,
    nusselt_dittus_boelter,
    nusselt_gnielinski,
    prandtl_number,
    reynolds_number,
)

# Round-off of a few multiplications, with two orders of margin.
ROUNDOFF = 1e-13

MODELS = [
    ConvectionModel(laminar=wall, turbulent=turb)
    for wall in LaminarWallCondition
    for turb in TurbulentCorrelation
]


@pytest.mark.parametrize(
    ("wall", "published"),
    # Shah & London (1978), parallel plates, both walls heated, fully developed:
    # Nu_T = 7.541 (uniform wall temperature), Nu_H = 8.235 (uniform heat flux).
    [
        (LaminarWallCondition.UNIFORM_TEMPERATURE, 7.541),
        (LaminarWallCondition.UNIFORM_HEAT_FLUX, 8.235),
    ],
)
@pytest.mark.parametrize("pr", [5.0, 100.0, 600.0])
def test_laminar_limit_is_the_plane_channel_nusselt_number(wall, published, pr):
    model = ConvectionModel(laminar=wall)
    re = np.array([0.0, 1.0, 50.0, 500.0, 1149.0])  # Re_Dh = 2 Re <= 2300
    np.testing.assert_allclose(model.nusselt(re, pr), published, rtol=ROUNDOFF)
    # H = Nu kappa / D_h with D_h = 2 h: for h = 7.5 um, kappa = 0.12 W/(m K).
    h = 7.5e-6
    np.testing.assert_allclose(
        model.coefficient(re, pr, h, 0.12), published * 0.12 / (2 * h), rtol=ROUNDOFF
    )


def test_gnielinski_and_dittus_boelter_agree_within_their_stated_errors():
    # Two independent correlations of turbulent tube data. Incropera et al.
    # (Fundamentals of Heat and Mass Transfer, 6th ed., sec. 8.5) state errors up
    # to 25 % for Dittus-Boelter (0.6 <= Pr <= 160, Re >= 1e4) and below 10 % for
    # Gnielinski, so where both apply they must agree within 25 % + 10 %. Tested
    # over the decade above the default transition end, where the blend uses them.
    re = np.logspace(4, 5, 21)
    for pr in (0.7, 3.0, 10.0, 100.0, 160.0):
        ratio = nusselt_gnielinski(re, pr) / nusselt_dittus_boelter(re, pr)
        assert np.all(np.abs(ratio - 1.0) < 0.35)


@pytest.mark.parametrize("model", MODELS, ids=lambda m: f"{m.laminar.name}-{m.turbulent.name}")
@pytest.mark.parametrize("pr", [0.7, 5.0, 100.0, 1000.0])
def test_nusselt_continuous_and_monotone_through_transition(model, pr):
    # Re on h: the transition lies at Re_Dh = 2300..1e4, i.e. Re = 1150..5000.
    re = np.linspace(500.0, 20000.0, 20001)
    nu = model.nusselt(re, pr)
    assert np.all(np.diff(nu) >= 0)
    for edge in (model.transition_start / 2, model.transition_end / 2):
        below, above = model.nusselt([edge * (1 - 1e-12), edge * (1 + 1e-12)], pr)
        # Continuity: a jump across the edge would exceed this by orders; the
        # slope of Nu times the 2e-12 relative step is below 1e-8 Nu.
        assert above == pytest.approx(below, rel=1e-8)
    assert model.nusselt(model.transition_end, pr) > model.laminar.value


def test_transition_blend_is_linear_between_the_ends():
    model = ConvectionModel()
    pr = 50.0
    nu_end = nusselt_gnielinski(model.transition_end, pr)
    mid = 0.25 * (model.transition_start + model.transition_end)  # Re = Re_Dh / 2
    assert model.nusselt(mid, pr) == pytest.approx(0.5 * (7.541 + nu_end), rel=ROUNDOFF)


def test_fixed_coefficient_overrides_correlations():
    model = ConvectionModel(fixed_coefficient=2500.0)
    h = np.full((3, 4), 1e-5)
    np.testing.assert_array_equal(model.coefficient(1e5, 100.0, h, 0.12), 2500.0)


def test_dimensionless_groups():
    # Spec Case A at 240 krpm: rho U h / mu with U = 99.5 m/s / 2, h = c_i = 7.5 um.
    re = reynolds_number(875.0, 99.5 / 2, 7.5e-6, 6.39e-3)
    assert re == pytest.approx(875 * 49.75 * 7.5e-6 / 6.39e-3, rel=ROUNDOFF)
    assert prandtl_number(1901.0, 6.39e-3, 0.12) == pytest.approx(101.23, rel=1e-4)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"transition_start": 0.0}, "transition_start must be a positive"),
        ({"transition_end": 2000.0}, "transition_end .* must exceed transition_start"),
        ({"transition_start": 1000.0, "transition_end": 2500.0}, "lower limit of Gnielinski"),
        ({"fixed_coefficient": -1.0}, "fixed_coefficient must be a non-negative"),
        ({"laminar": 7.541}, "laminar must be a LaminarWallCondition"),
        ({"turbulent": "gnielinski"}, "turbulent must be a TurbulentCorrelation"),
    ],
)
def test_bad_input(kwargs, message):
    with pytest.raises(ValueError, match=message):
        ConvectionModel(**kwargs)
