"""The report in a real browser: it loads offline, requests nothing, logs no error, and
every section and figure is there and drawn (headless chromium)."""

from __future__ import annotations

import json

#: the sections of a run with every stage, and of a study
SECTIONS = ["model", "thd", "campbell", "unbalance", "transient", "study"]

#: the figures of the results folder of conftest.results_folder
FIGURES = [
    "model",
    "modes",
    "thd_flows",
    "thd_drag_powers",
    "thd_heat_flows",
    "thd_temperatures",
    "thd_exit_temperatures",
    "thd_energy_flow",
    "thd_inner_film",
    "thd_outer_film",
    "thd_ring_temperature",
    "thd_thrust_pressure",
    "thd_thrust_c_min",
    "campbell",
    "mode_shapes",
    "unbalance",
    "deflected_shapes",
    "waterfall",
    "transient_total_motion",
    "transient_components",
    "transient_ssv_ratio",
    "transient_waterfall",
    "study_drag_power",
    "study_total_motion",
]

#: what the page reports of itself once drawn: its sections, and each figure with
#: whether it is drawn (an image decoded to a size, or a plotly plot with its SVG)
PAGE_SCRIPT = """(() => {
  const figures = {};
  for (const f of document.querySelectorAll('figure[data-figure]')) {
    const img = f.querySelector('img');
    const plot = f.querySelector('.js-plotly-plot');
    figures[f.dataset.figure] = img ? (img.complete && img.naturalWidth > 100)
                                    : !!(plot && plot.querySelector('svg.main-svg'));
  }
  return {
    sections: [...document.querySelectorAll('section[data-section]')].map(s => s.id),
    absent: [...document.querySelectorAll('section.absent')].map(s => s.id),
    figures: figures,
    tables: document.querySelectorAll('table[data-table]').length,
    text: document.body.innerText.length,
  };
})()"""


def test_the_report_opens_offline_with_every_section_and_figure(
    report_page, open_in_chromium, tmp_path
):
    page = report_page
    screenshot = tmp_path / "report.png"
    load = open_in_chromium(page, PAGE_SCRIPT, screenshot)
    print(f"screenshot of the report: {screenshot}")

    errors = [c for c in load.console if c["type"] in ("error", "assert", "warning")]
    assert not errors, errors
    assert not load.exceptions, load.exceptions
    assert not [e for e in load.log if e["level"] in ("error", "warning")], load.log
    # the page itself is the one file loaded; images are data: URIs
    requested = [u for u in load.requests if not u.startswith("data:")]
    assert requested == [page.resolve().as_uri()], requested

    checks = load.checks
    assert checks["sections"] == SECTIONS, json.dumps(checks)
    assert checks["absent"] == []
    assert sorted(checks["figures"]) == sorted(FIGURES)
    not_drawn = [name for name, drawn in checks["figures"].items() if not drawn]
    assert not not_drawn, not_drawn
    assert checks["tables"] >= 10
    assert screenshot.stat().st_size > 50_000
