"""Figures of the analyses: each function takes a Dataset (or the model) and returns a Figure.

matplotlib is imported inside the functions, and figures are built without pyplot
(no GUI backend, no global state); save them with ``fig.savefig(path)``.

==================  ==========================================================
module              contents
==================  ==========================================================
``model_drawing``   :func:`draw_model` (elements, disks, ring, films, stations)
``modes``           :func:`plot_free_free_modes`, :func:`plot_mode_shapes`
``campbell``        :func:`plot_campbell` (with damping ratios beneath)
``unbalance``       :func:`plot_unbalance_response`, :func:`plot_deflected_shapes`
``study``           :func:`study_figures` (the variants of a study side by side)
==================  ==========================================================
"""

from turborotor.plots.campbell import plot_campbell
from turborotor.plots.model_drawing import draw_model
from turborotor.plots.modes import plot_free_free_modes, plot_mode_shapes
from turborotor.plots.study import study_figures
from turborotor.plots.unbalance import plot_deflected_shapes, plot_unbalance_response

__all__ = [
    "draw_model",
    "plot_campbell",
    "plot_deflected_shapes",
    "plot_free_free_modes",
    "plot_mode_shapes",
    "plot_unbalance_response",
    "study_figures",
]
