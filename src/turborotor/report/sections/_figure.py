"""A static figure of a section: the folder's current PNG, or drawn from the Dataset."""

from __future__ import annotations

from collections.abc import Callable

from turborotor.report.html import figure_from_matplotlib, figure_from_png, note
from turborotor.report.results import Results

__all__ = ["NOT_RUN", "static_figure"]

#: what a section says when its results are not in the folder
NOT_RUN = "not run: {file} is not in the results folder"

#: what a figure function raises on a Dataset that lacks what it draws
_DRAW_ERRORS = (ValueError, KeyError, IndexError, TypeError)


def static_figure(results: Results, stem: str, source: str, caption: str, draw: Callable) -> str:
    """The figure ``stem`` as an embedded PNG.

    ``draw()`` (a function of :mod:`turborotor.plots` bound to its Dataset) is
    called only when the folder has no ``stem.png`` as new as the result ``source``
    it shows. A figure that cannot be drawn from the results becomes a note, so
    that the page is still written.
    """
    try:
        path, fig = results.figure(stem, source, draw)
    except _DRAW_ERRORS as exc:
        return note(f"figure {stem} could not be drawn from the results: {exc}")
    if path is not None:
        return figure_from_png(path, stem, caption)
    return figure_from_matplotlib(fig, stem, caption)
