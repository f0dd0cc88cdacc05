"""Each figure function returns a Figure that shows what its Dataset holds."""

import numpy as np
import pytest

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


def test_draw_model_names_bearings_imbalances_and_stations():
    from turborotor.cli.figures import station_names

    model = load_model("examples/simple_rotor.toml")
    fig = draw_model(model, station_names(model))
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.texts]
    # the bearings by name, under the ground
    assert texts.count("CB") >= 1
    assert texts.count("TB") >= 1
    # the two 0.7 g*mm imbalances at 0 deg, the disks and the named stations
    assert sum(t == "0.7 g·mm\n∠0°" for t in texts) == 2
    assert {"compressor wheel", "turbine wheel", "compressor_nose", "turbine_nose"} <= set(texts)
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == ["rotor", "ring", "inner film", "outer film", "imbalance"]
    assert "axial position z, mm" in ax.get_xlabel()
    assert model.name in ax.get_title()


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


def _signed_area(x, y):
    return 0.5 * np.sum(x[:-1] * y[1:] - x[1:] * y[:-1])


def test_mode_shapes_show_shapes_orbits_and_bearings(campbell):
    bearings = {"CB": 0.04, "TB": 0.06}
    fig = plot_mode_shapes(campbell, speed_rad_s=100e3 * 2 * np.pi / 60, bearings=bearings)
    visible = [ax for ax in fig.axes if ax.get_visible()]
    shapes = [ax for ax in visible if ax.get_title()]
    orbits = [ax for ax in visible if ax.get_ylabel() == "orbits"]
    assert len(shapes) == 4
    assert len(orbits) == 4
    assert [line.get_label() for line in shapes[0].lines[:2]] == ["rotor", "ring"]
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["rotor", "ring"]
    assert "100 krpm" in fig.get_suptitle()
    # sorted by frequency: 270 Hz backward, 330 Hz forward (unstable), 810, 990 Hz
    assert shapes[0].get_title().startswith("mode 1: 270 Hz")
    assert "forward" in shapes[1].get_title()
    assert "UNSTABLE" in shapes[1].get_title()
    for ax in shapes:
        assert {"CB", "TB"} <= {t.get_text() for t in ax.texts}
        marks = [line.get_xdata()[0] for line in ax.lines if line.get_linestyle() == ":"]
        np.testing.assert_allclose(sorted(marks), [40.0, 60.0])  # mm
    # orbits: closed ellipses, counter-clockwise (seen from the turbine end) when forward
    for ax, forward in zip(orbits, (False, True, False, True), strict=True):
        rings = [line for line in ax.lines if len(line.get_xdata()) > 10]
        assert len(rings) >= 2  # the rotor's two ends at least
        # (the fixture's sine shape has nodes at the rotor's ends: those orbits are points)
        moving = [r for r in rings if np.ptp(r.get_ydata()) > 1e-9]
        assert len(moving) >= 2  # the rotor at the two bearings
        for line in moving:
            x, y = np.asarray(line.get_xdata()), np.asarray(line.get_ydata())
            assert (x[0], y[0]) == pytest.approx((x[-1], y[-1]))
            assert (_signed_area(x, y) > 0) == forward


def test_unbalance_bode_names_stations_and_shows_both_directions(unbalance):
    stations = [StationRef(body="rotor", station=0), StationRef(body="ring", station=1)]
    names = {("rotor", 0): "compressor_nose", ("ring", 1): "ring middle"}
    fig = plot_unbalance_response(
        unbalance,
        stations,
        allowed_amplitude=1.75e-4,
        allowed_station=stations[0],
        station_names=names,
    )
    top, bottom = fig.axes
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend[:4] == [
        "compressor_nose, x",
        "compressor_nose, y",
        "ring middle, x",
        "ring middle, y",
    ]
    # the allowed line in um, on the um axis, and said so in um
    assert legend[4] == "allowed at compressor_nose: 175 µm 0-pk"
    allowed = [line for line in top.lines if line.get_label().startswith("allowed")]
    assert allowed[0].get_ydata()[0] == pytest.approx(175.0)
    assert "µm" in top.get_ylabel()
    response = unbalance["response"].isel(node=0)
    np.testing.assert_allclose(top.lines[0].get_ydata(), np.abs(response.sel(direction="x")) * 1e6)
    np.testing.assert_allclose(top.lines[1].get_ydata(), np.abs(response.sel(direction="y")) * 1e6)
    assert top.get_yscale() == "log"
    # phase of x and of y: y lags x by 90 deg on a forward circular orbit
    assert len(bottom.lines) == 4
    lag = np.asarray(bottom.lines[0].get_ydata()) - np.asarray(bottom.lines[1].get_ydata())
    np.testing.assert_allclose(np.mod(lag, 360.0), 90.0, atol=1e-9)
    # a station the model does not name: by body and number
    fig = plot_unbalance_response(unbalance, [StationRef(body="rotor", station=2)])
    assert fig.legends[0].get_texts()[0].get_text() == "rotor station 2, x"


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
