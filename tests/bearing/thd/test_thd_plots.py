"""Every THD figure draws from a sweep and saves (the figures were checked by eye)."""

from __future__ import annotations

import pytest

import turborotor.plots.thd as thd_plots


@pytest.mark.parametrize("name", thd_plots.__all__)
def test_figure(case_a_sweep, tmp_path, name):
    fig = getattr(thd_plots, name)(case_a_sweep)
    assert fig.axes
    fig.savefig(tmp_path / f"{name}.png")
    assert (tmp_path / f"{name}.png").stat().st_size > 10_000


def test_maps_at_a_chosen_speed(case_a_sweep, tmp_path):
    fig = thd_plots.plot_film_maps(case_a_sweep, speed=60e3, film="outer")
    assert "60 krpm" in fig.axes[0].get_title()
    with pytest.raises(ValueError, match="film must be"):
        thd_plots.plot_film_maps(case_a_sweep, film="thrust")
