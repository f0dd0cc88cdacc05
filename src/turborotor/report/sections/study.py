"""Study comparisons: whatever a study folder holds, shown side by side per variant.

A study folder holds ``study.nc``, a Dataset along ``variant`` (the changed model
fields as coordinates on ``variant``), and may hold its own figures
(``study_*.png``, or PNGs in ``figures/``). The section is built from views: each
view is a function ``view(study) -> list of HTML blocks`` that shows what it
recognises and returns nothing otherwise. :data:`STUDY_VIEWS` lists them in page
order; :func:`study_view` adds one, so that a new kind of comparison is a new
function, not an edit of the others.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from turborotor.report.html import Section, figure_from_png, interactive_figure, note, table
from turborotor.report.results import Results

__all__ = ["STUDY_VIEWS", "study_section", "study_view"]

VARIANT = "variant"

StudyView = Callable[[xr.Dataset], list[str]]

#: the views of a study, in page order
STUDY_VIEWS: list[StudyView] = []

#: curves drawn per variable at most (beyond, the data are in the CSV of the table)
_MAX_EXTRA = 6


def study_view(view: StudyView) -> StudyView:
    """Add ``view`` to :data:`STUDY_VIEWS` (usable as a decorator)."""
    STUDY_VIEWS.append(view)
    return view


def _label(values) -> list[str]:
    return [str(v) for v in np.asarray(values).tolist()]


def _value(value) -> str:
    """A changed field's value as written: numbers to 6 significant digits."""
    if isinstance(value, np.number | float | int) and not isinstance(value, bool | np.bool_):
        return f"{float(value):.6g}"
    return str(value)


def _units(var: xr.DataArray) -> str:
    units = var.attrs.get("units", "")
    return f", {units}" if units and units != "1" else ""


def _base(study: xr.Dataset) -> int:
    """Index of the base variant: ``attrs["base_variant"]`` where given, else the first."""
    names = _label(study[VARIANT].values)
    base = str(study.attrs.get("base_variant", names[0]))
    return names.index(base) if base in names else 0


@study_view
def variants_table(study: xr.Dataset) -> list[str]:
    """The variants and the model fields each one changes."""
    fields = [name for name, c in study.coords.items() if c.dims == (VARIANT,) and name != VARIANT]
    rows = [
        (name, *(_value(study[f].values[k]) for f in fields))
        for k, name in enumerate(_label(study[VARIANT].values))
    ]
    header = ["variant", *(f"{f}{_units(study[f])}" for f in fields)]
    return [table(header, rows, caption=f"{len(rows)} variants", name="variants")]


@study_view
def scalars_table(study: xr.Dataset) -> list[str]:
    """Every number per variant, with its change in percent against the base variant."""
    names = [
        n
        for n, v in study.data_vars.items()
        if v.dims == (VARIANT,) and np.issubdtype(v.dtype, np.number)
    ]
    if not names:
        return []
    base = _base(study)
    header = ["variant"]
    for n in names:
        header += [f"{n}{_units(study[n])}", f"{n} change, %"]
    rows = []
    for k, variant in enumerate(_label(study[VARIANT].values)):
        row: list[object] = [variant]
        for n in names:
            values = np.asarray(study[n].values, dtype=float)
            ref = values[base]
            change = 100.0 * (values[k] - ref) / abs(ref) if ref not in (0.0,) else float("nan")
            row += [float(values[k]), float(change)]
        rows.append(tuple(row))
    return [
        table(
            header,
            rows,
            digits=4,
            name="study_summary",
            caption=f"Per variant, and change against the base "
            f"({_label(study[VARIANT].values)[base]})",
        )
    ]


def _speed_axis(study: xr.Dataset) -> tuple[np.ndarray, str]:
    speed = study["speed"]
    return np.asarray(speed.values, dtype=float), f"speed{_units(speed) or ', rpm'}"


def _curves(study: xr.Dataset, name: str) -> str | None:
    import plotly.graph_objects as go

    var = study[name]
    extra = [d for d in var.dims if d not in (VARIANT, "speed")]
    stacked = var.stack(curve=extra) if extra else var.expand_dims(curve=[0])
    if stacked.sizes["curve"] > _MAX_EXTRA:
        return None
    x, xlabel = _speed_axis(study)
    fig = go.Figure()
    for k, variant in enumerate(_label(study[VARIANT].values)):
        for c in range(stacked.sizes["curve"]):
            one = stacked.isel({VARIANT: k, "curve": c}).transpose("speed")
            tag = ", ".join(f"{d}={one[d].values}" for d in extra) if extra else ""
            fig.add_trace(
                go.Scatter(
                    x=x,
                    y=np.asarray(one.values, dtype=float),
                    mode="lines+markers",
                    name=f"{variant} {tag}".strip(),
                    legendgroup=variant,
                )
            )
    fig.update_layout(
        height=420,
        template="plotly_white",
        title=f"{name} per variant",
        xaxis={"title": xlabel},
        yaxis={"title": f"{name}{_units(var)}"},
        margin={"l": 60, "r": 20, "t": 40, "b": 50},
    )
    return interactive_figure(fig, f"study_{name}", f"{name} versus speed, one line per variant")


@study_view
def curves_per_variant(study: xr.Dataset) -> list[str]:
    """Each variable on (variant, speed[, small dims]) as lines over speed, one per variant."""
    if "speed" not in study.dims:
        return []
    out = []
    for name, var in study.data_vars.items():
        if {VARIANT, "speed"} <= set(var.dims) and np.issubdtype(var.dtype, np.number):
            block = _curves(study, str(name))
            if block is not None:
                out.append(block)
    return out


def _study_figures(results: Results) -> list[str]:
    folder = results.folder
    paths = sorted(folder.glob("study_*.png")) + sorted((folder / "figures").glob("*.png"))
    return [figure_from_png(p, p.stem, p.stem.replace("_", " ")) for p in paths]


def study_section(results: Results) -> Section | None:
    """The comparisons of a study folder; None for a folder that is not a study."""
    study = results.get("study")
    figures = _study_figures(results)
    if study is None and not figures:
        return None
    parts = []
    if study is None:
        parts.append(note("study.nc is not in the folder: only the study's figures are shown"))
    elif VARIANT not in study.dims:
        parts.append(note(f"study.nc has no '{VARIANT}' dimension: nothing to compare"))
    else:
        for view in STUDY_VIEWS:
            parts += view(study)
    parts += figures
    return Section(key="study", title="Study comparisons", body="".join(parts))
