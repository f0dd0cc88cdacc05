"""Each figure function returns a Figure that shows what its Dataset holds."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from turborotor.io import load_model
from turborotor.model import StationRef
from turborotor.plots import (
    draw_model,
    plot_campbell,
    plot_deflected_shapes,
    plot_free_free_modes,
    plot_mode_shapes,
    plot_unbalance_response,
)
from turborotor.plots._common import orbit_semi_major, snapshot


@pytest.mark.parametrize(
    ("u", "v", "radius"),
    [
        (1.0, -1j, 1.0),  # circular forward orbit
        (2.0, 0.0, 2.0),  # straight line
        (3.0, 2j, 3.0),  # ellipse with semi-axes 3 and 2
        (1j, 0.5, 1.0),  # the same ellipse shape, phase-shifted
        (1 + 1j, 1 + 1j, 2.0),  # straight line at 45 deg: |u| sqrt(2)
        (1 + 1j, 1 - 1j, np.sqrt(2)),  # x and y 90 deg apart, equal: a circle
    ],
)
def test_orbit_semi_major_of_analytic_orbits(u, v, radius):
    t = np.linspace(0, 2 * np.pi, 20001)
    brute = np.max(np.hypot(np.real(u * np.exp(1j * t)), np.real(v * np.exp(1j * t))))
    # 1e-12: the closed form is exact; the brute force max is sampled (1e-7 rel)
    assert orbit_semi_major(u, v) == pytest.approx(radius, rel=1e-12)
    assert brute == pytest.approx(radius, rel=1e-7)


def test_snapshot_recovers_a_real_shape_whatever_its_phase():
    z = np.linspace(0, 1, 21)
    shape = np.sin(1.3 * np.pi * z)  # has a node: sign change
    for phase in (0.0, 0.7, 2.5):
        c = np.exp(1j * phase)
        for u, v in ((shape * c, -1j * shape * c), (shape * c, 0 * shape)):
            got = snapshot(u, v)
            # scaled to 1, positive at the station of largest motion
            expected = shape / shape[np.argmax(np.abs(shape))]
            np.testing.assert_allclose(got, expected, atol=1e-12)


def test_draw_model_of_the_simple_rotor():
    model = load_model("examples/simple_rotor.toml")
    fig = draw_model(model)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    # 20 rotor + 2 ring elements, two halves each, plus two disks
    assert len(ax.patches) == 2 * 20 + 2 * 2 + 2 + 0
    # one spring line per connection (4 films)
    springs = [line for line in ax.lines if len(line.get_xdata()) > 10]
    assert len(springs) == 4
    assert "axial position z, mm" in ax.get_xlabel()


def test_free_free_modes(free_free):
    fig = plot_free_free_modes(free_free)
    ax = fig.axes[0]
    assert len(ax.lines) == 3  # two modes and the zero line
    np.testing.assert_allclose(ax.lines[0].get_xdata(), free_free["z"] * 1e3)
    assert max(np.abs(ax.lines[1].get_ydata())) == pytest.approx(1.0)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["mode 1: 1,000 Hz", "mode 2: 4,000 Hz"]


def test_campbell_has_1x_line_and_marks_unstable_modes(campbell):
    fig = plot_campbell(campbell)
    top, bottom = fig.axes
    one_x = next(line for line in top.lines if line.get_label().startswith("1X"))
    # the 1X line is the shaft speed in Hz: krpm * 1000 / 60
    np.testing.assert_allclose(one_x.get_ydata(), campbell["speed"] / 60.0)
    rings = [c for c in top.collections if c.get_label().startswith("unstable")]
    assert len(rings) == 1
    # mode 1 (forward, zeta = -0.01) is unstable at all 11 speeds
    assert len(rings[0].get_offsets()) == 11
    assert "11 unstable" in top.get_title()
    assert bottom.get_ylim()[0] < -0.01 < bottom.get_ylim()[1]
    assert "krpm" in bottom.get_xlabel()


def test_mode_shapes_show_rotor_and_ring(campbell):
    fig = plot_mode_shapes(campbell, speed_rad_s=100e3 * 2 * np.pi / 60, max_modes=4)
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 4
    labels = [line.get_label() for line in visible[0].lines[:2]]
    assert labels == ["rotor", "ring"]
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["rotor", "ring"]
    assert "100 krpm" in fig.get_suptitle()
    assert "UNSTABLE" in visible[1].get_title()  # mode 1 is the unstable forward one


def test_unbalance_response_with_allowed_line(unbalance):
    stations = [StationRef(body="rotor", station=0), StationRef(body="ring", station=1)]
    fig = plot_unbalance_response(
        unbalance, stations, allowed_amplitude=1.75e-4, allowed_station=stations[0]
    )
    top = fig.axes[0]
    allowed = [line for line in top.lines if line.get_label().startswith("allowed")]
    assert allowed[0].get_ydata()[0] == pytest.approx(175.0)  # um
    first = top.lines[0]
    expected = np.abs(unbalance["response"].isel(node=0).sel(direction="x")) * 1e6
    np.testing.assert_allclose(first.get_ydata(), expected)
    assert top.get_yscale() == "log"


def test_unbalance_response_rejects_a_station_not_in_the_result(unbalance):
    with pytest.raises(ValueError, match="station 9 of body 'ring'"):
        plot_unbalance_response(unbalance, [StationRef(body="ring", station=9)])


def test_deflected_shapes(unbalance):
    speeds = [50e3 * 2 * np.pi / 60, 150e3 * 2 * np.pi / 60]
    fig = plot_deflected_shapes(unbalance, speeds)
    ax = fig.axes[0]
    assert len(ax.lines) == 4  # two speeds x (rotor, ring)
    s = int(np.argmin(np.abs(unbalance["speed_rad_s"].values - speeds[0])))
    # circular orbits: the radius is |x|
    expected = np.abs(unbalance["response"].isel(speed=s, node=slice(0, 6)).sel(direction="x"))
    np.testing.assert_allclose(ax.lines[0].get_ydata(), expected * 1e6, rtol=1e-12)


def test_figures_save_as_png(tmp_path, campbell, unbalance, free_free):
    for k, fig in enumerate(
        (plot_campbell(campbell), plot_deflected_shapes(unbalance), plot_free_free_modes(free_free))
    ):
        path = tmp_path / f"{k}.png"
        fig.savefig(path)
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
