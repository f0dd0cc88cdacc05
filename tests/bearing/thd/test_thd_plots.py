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


def test_ring_maps_on_the_rings_theta_cells(case_a_sweep):
    """The ring maps are drawn on the ring's own theta cells (not the films')."""
    fig = thd_plots.plot_ring_temperature_maps(case_a_sweep)
    mesh = fig.axes[0].collections[0]
    n_theta, n_z = case_a_sweep.sizes["theta_ring"], case_a_sweep.sizes["z_ring"]
    assert n_theta != case_a_sweep.sizes["theta"]
    assert mesh.get_array().shape in ((n_theta, n_z), (n_theta * n_z,))
    assert mesh.get_coordinates().shape == (n_theta + 1, n_z + 1, 2)
