"""THD figures: TB and CB told apart, energy flow in watts, maps with units and one scale."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import parse_model
from turborotor.pipeline import run
from turborotor.plots import thd as p

ROOT = Path(__file__).parents[2]


@pytest.fixture(scope="module")
def thd():
    """The shipped example's bearing THD at two speeds."""
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    text = text.replace(
        'speeds = { start = "30 krpm", stop = "240 krpm", count = 15 }',
        'speeds = { start = "60 krpm", stop = "240 krpm", count = 2 }',
    )
    model = parse_model(text, path="tc.toml")
    return run(model, ["thd"])["thd"], model


def test_tb_and_cb_curves_have_distinct_styles_and_equal_ones_are_said_to_be(thd):
    ds, _ = thd
    ax = p.plot_thrust_c_min(ds).axes[0]
    lines = {line.get_label(): line for line in ax.lines}
    tb, cb = lines["TB C_MIN"], lines["CB C_MIN"]
    assert tb.get_linewidth() > 2 * cb.get_linewidth()  # the wide one beneath stays visible
    assert cb.get_markerfacecolor() == "white"
    # the thrust load is the same on both faces: the legend says so
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "CB load (= TB)" in labels


def test_energy_flow_in_watts_and_percent_without_loose_arrows(thd):
    ds, _ = thd
    fig = p.plot_energy_flow_diagram(ds)
    for ax in fig.axes:
        texts = [t.get_text() for t in ax.texts]
        flows = [t for t in texts if t.endswith("%)")]
        assert len(flows) >= 8
        assert all(" W (" in t for t in flows)
        # every drag arrow starts at a "drag" box, the oil leaves from its joint
        drag_boxes = texts.count("drag")
        assert drag_boxes == 3
        assert "oil out" in texts
        total = float(ax.get_title().split("total ")[1].split(" W")[0])
        watts = [float(t.split(" W")[0]) for t in flows]
        assert max(watts) <= total + 0.05


def test_maps_have_units_rotation_and_one_colour_scale(thd):
    ds, model = thd
    fig = p.plot_film_maps(ds, film="inner")
    maps = [ax for ax in fig.axes if ax.get_title()]  # not the colour bars
    meshes = [ax.collections[0] for ax in maps]
    pressure, temperature = meshes[0::2], meshes[1::2]
    assert len({m.get_clim() for m in pressure}) == 1  # TB and CB on one scale
    assert len({m.get_clim() for m in temperature}) == 1
    for ax in maps:
        assert "θ from +x" in ax.get_xlabel()
        assert "rotation" in ax.get_xlabel()
    ring = p.plot_ring_temperature_maps(ds)
    ring_meshes = [ax.collections[0] for ax in ring.axes if ax.get_title()]
    assert len({m.get_clim() for m in ring_meshes}) == 1
    taper = model.bearing.system.thrust.taper_fraction
    thrust = p.plot_thrust_pressure(ds, taper_fraction=taper)
    polar = [ax for ax in thrust.axes if ax.name == "polar"]
    assert len(polar) == 2
    arc = float(ds["theta_pad"].values[-1])
    for ax in polar:
        assert ax.get_xlabel() == "radius r, mm"
        assert "runner motion" in {t.get_text() for t in ax.texts}
        edges = [line for line in ax.lines if line.get_linestyle() == "--"]
        np.testing.assert_allclose(edges[0].get_xdata(), taper * arc)
