"""The Campbell figure shows what an engineer reads: range, tracked modes, crossings."""

import numpy as np
import pytest

from turborotor.linear import track_modes
from turborotor.plots import plot_campbell


def _mode_lines(ax):
    return {line.get_label(): line for line in ax.lines if line.get_label().startswith("_mode")}


def test_frequency_axis_ends_at_1_3_times_the_top_speed_1x(campbell):
    top = plot_campbell(campbell).axes[0]
    # top speed 200 krpm: 1X = 200e3 / 60 Hz; default headroom 1.3
    assert top.get_ylim() == pytest.approx((0.0, 1.3 * 200e3 / 60))
    assert plot_campbell(campbell, max_frequency=1000.0).axes[0].get_ylim()[1] == 1000.0
    # with a 2X line the axis makes room for it
    assert plot_campbell(campbell, orders=(1, 2)).axes[0].get_ylim()[1] == pytest.approx(
        1.3 * 2 * 200e3 / 60
    )


def test_tracked_mode_lines_are_continuous_through_a_crossing(crossing):
    # stored sorted: mode 0 jumps from the rising curve to the falling one
    rpm = crossing["speed"].values
    t = (rpm - rpm[0]) / (rpm[-1] - rpm[0])
    rising, falling = 200 + 400 * t, 600 - 400 * t
    stored = crossing["natural_frequency"].values[:, 0]
    assert not np.allclose(stored, rising)
    assert not np.allclose(stored, falling)
    lines = _mode_lines(plot_campbell(crossing).axes[0])
    assert len(lines) == 2
    drawn = sorted((line.get_ydata() for line in lines.values()), key=lambda y: y[0])
    np.testing.assert_allclose(drawn[0], rising, rtol=1e-12)
    np.testing.assert_allclose(drawn[1], falling, rtol=1e-12)
    # the same when the Dataset comes tracked already (as campbell.nc does)
    tracked = _mode_lines(plot_campbell(track_modes(crossing)).axes[0])
    assert sorted(tuple(line.get_ydata()) for line in tracked.values()) == sorted(
        tuple(line.get_ydata()) for line in lines.values()
    )


def test_order_lines_and_their_crossings_are_marked(crossing):
    fig = plot_campbell(crossing, orders=(0.5, 1.0))
    top = fig.axes[0]
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert {"1X", "0.5X", "critical speed (table no.)"} <= set(labels)
    marks = next(c for c in top.collections if c.get_label().startswith("critical"))
    krpm = np.sort(marks.get_offsets()[:, 0])
    # n X = n N / 60 meets 200 + (N - 1e4) / 450 at N = (200 - 1e4 / 450) / (n / 60 - 1 / 450)
    # and 600 - (N - 1e4) / 450 at N = (600 + 1e4 / 450) / (n / 60 + 1 / 450), exactly
    # (all lines straight, so the interpolated crossing is exact)
    n = np.array([1.0, 1.0, 0.5, 0.5])
    rising = (200 - 1e4 / 450) / (n[::2] / 60 - 1 / 450)
    falling = (600 + 1e4 / 450) / (n[1::2] / 60 + 1 / 450)
    expected = np.sort(np.r_[rising, falling]) / 1e3
    np.testing.assert_allclose(krpm, expected, rtol=1e-9)
    texts = {t.get_text() for t in top.texts}
    assert {"C1", "C2", "C3", "C4", "1X", "0.5X", "1", "2"} <= texts


def test_damping_panel_has_the_stability_threshold(campbell):
    fig = plot_campbell(campbell)
    bottom = fig.axes[1]
    threshold = next(line for line in bottom.lines if line.get_label().startswith("stability"))
    assert np.all(np.asarray(threshold.get_ydata()) == 0.0)
    assert bottom.get_ylim()[0] < -0.01 < bottom.get_ylim()[1]  # the unstable mode shows
    assert "damping ratio" in bottom.get_ylabel()
    assert "krpm" in bottom.get_xlabel()
    # the forward mode of zeta = -0.01 is unstable at all 11 speeds
    assert "11 unstable" in fig.axes[0].get_title()
