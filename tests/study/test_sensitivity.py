"""Rank-correlation sensitivities: the coefficient and the coverage of its interval."""

import numpy as np
import pytest
from scipy.stats import spearmanr

from turborotor.study import rank_correlation


def test_rank_correlation_is_spearmans_coefficient():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(40, 3))
    y = np.column_stack([x[:, 0] ** 3 + 0.3 * rng.normal(size=40), rng.normal(size=40)])
    rho, low, high, n = rank_correlation(x, y)
    for j in range(2):
        for i in range(3):
            expected = spearmanr(x[:, i], y[:, j]).statistic
            assert rho[j, i] == pytest.approx(expected, abs=1e-12)  # same coefficient
    assert np.all(low < rho)
    assert np.all(rho < high)
    np.testing.assert_array_equal(n, [40, 40])
    # a monotone function has rank correlation 1 whatever its shape
    assert rank_correlation(x[:, :1], np.exp(5 * x[:, :1]))[0][0, 0] == pytest.approx(1.0)


def test_the_95_percent_interval_covers_the_true_value_95_percent_of_the_time():
    """Bivariate normal with Pearson r = 0.6: Spearman's population value is
    (6/pi) asin(r/2) (Pearson 1907); over 2000 studies of 30 samples the Fisher-z
    interval with sigma = 1.06/sqrt(n-3) (Fieller et al. 1957) should cover it in
    95 % of them. Tolerance: 3 binomial standard errors of 2000 trials (1.5 %) plus
    the approximation's own error at n = 30 (about 1 %)."""
    r, n, trials = 0.6, 30, 2000
    truth = 6 / np.pi * np.arcsin(r / 2)
    rng = np.random.default_rng(7)
    cov = [[1.0, r], [r, 1.0]]
    covered = 0
    for _ in range(trials):
        s = rng.multivariate_normal([0.0, 0.0], cov, size=n)
        _, low, high, _ = rank_correlation(s[:, :1], s[:, 1:])
        covered += int(low[0, 0] <= truth <= high[0, 0])
    assert covered / trials == pytest.approx(0.95, abs=0.025)


def test_missing_outputs_are_left_out_and_too_few_samples_give_nan():
    x = np.arange(10.0)[:, None]
    y = np.column_stack([x[:, 0] ** 2, np.where(x[:, 0] < 7, np.nan, x[:, 0])])
    rho, low, high, n = rank_correlation(x, y)
    np.testing.assert_array_equal(n, [10, 3])
    assert rho[0, 0] == pytest.approx(1.0)
    assert np.isnan(rho[1, 0])
    assert np.isnan(low[1, 0])
    assert np.isnan(high[1, 0])


def test_a_tied_field_is_one_input_of_the_monte_carlo_sensitivities():
    import xarray as xr

    from turborotor.study.assemble import _sensitivities
    from turborotor.study.spec import Study

    rng = np.random.default_rng(3)
    bore = rng.uniform(6.012, 6.018, 12)
    temp = rng.uniform(110, 130, 12)
    names = ["base"] + [f"mc_{k:03d}" for k in range(11)]
    ds = xr.Dataset(
        {"summary_value": (("variant", "metric"), np.column_stack([bore, -temp]))},
        coords={
            "variant": names,
            "group": ("variant", ["base"] + ["mc"] * 11),
            "metric": ["a", "b"],
            "field__bearing.ring_bore": ("variant", bore),
            "field__ring.segments.0.inner_diameter": ("variant", bore),  # same_as the bore
            "field__bearing.operating.supply_temperature": ("variant", temp),
        },
    )
    study = Study(name="s", description="", path="s.toml", text="", base="b.toml", stages=(),
                  cases=(), monte_carlo="mc", seed=1)  # fmt: skip
    out = _sensitivities(study, ds)
    assert list(out["input"].values) == [
        "field__bearing.ring_bore",
        "field__bearing.operating.supply_temperature",
    ]
    assert out["sensitivity"].values[0, 0] == pytest.approx(1.0)
    assert out["sensitivity"].values[1, 1] == pytest.approx(-1.0)
