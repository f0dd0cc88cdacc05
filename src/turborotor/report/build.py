"""The report of one results folder: its sections in order, written as one HTML file."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path

import turborotor
from turborotor.report.html import Section, page
from turborotor.report.results import RESULT_FILES, Results, read_results
from turborotor.report.sections.campbell import campbell_section
from turborotor.report.sections.model import model_section
from turborotor.report.sections.study import study_section
from turborotor.report.sections.thd import thd_section
from turborotor.report.sections.transient import transient_section
from turborotor.report.sections.unbalance import unbalance_section

__all__ = ["SECTIONS", "build_report", "write_report"]

#: the sections in page order; each returns None where it has nothing to say
SECTIONS: tuple[Callable[[Results], Section | None], ...] = (
    model_section,
    thd_section,
    campbell_section,
    unbalance_section,
    transient_section,
    study_section,
)


def _header(results: Results) -> list[str]:
    model = results.model
    found = [f for name, f in RESULT_FILES.items() if name in results.datasets]
    lines = [
        f"results: {results.folder.resolve()}",
        f"files: {', '.join(found) or 'none'}",
        f"turborotor {turborotor.__version__}; written "
        f"{datetime.now(UTC).strftime('%Y-%m-%d %H:%M UTC')}",
    ]
    if model is not None and model.source is not None:
        lines.insert(0, f"model file: {model.source.path}")
    lines += [f"not read: {p}" for p in results.problems]
    return lines


def build_report(folder: str | Path, *, results: Results | None = None) -> str:
    """The HTML text of the report of ``folder`` (see :func:`write_report`)."""
    if results is None:
        results = read_results(folder)
    try:
        sections = [s for s in (make(results) for make in SECTIONS) if s is not None]
        title = results.model.name if results.model is not None else Path(folder).resolve().name
        return page(f"turborotor report: {title}", _header(results), sections)
    finally:
        results.close()


def write_report(folder: str | Path, out: str | Path, *, results: Results | None = None) -> Path:
    """Write the self-contained HTML report of a results folder.

    Parameters
    ----------
    folder : str or Path
        Written by ``turborotor run`` (or ``study``, or the single commands).
    out : str or Path
        The HTML file; its folder is created if needed.
    results : Results, optional
        ``read_results(folder)``, where it was opened already (it is closed here).

    Returns
    -------
    Path
        ``out``.
    """
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(build_report(folder, results=results), encoding="utf-8")
    return out
