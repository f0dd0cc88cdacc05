"""Post-processing of the nonlinear transient: spectra, components, motion, rubs.

================  ============================================================
module            contents
================  ============================================================
``spectrum``      windowed DFT 0-pk spectra (:func:`amplitude_spectrum`,
                  :class:`Window`); tone frequency and amplitude by interpolated
                  DFT and weighted least squares (:func:`estimate_tones`,
                  :func:`fit_sinusoids`)
``peaks``         the peak rules (:class:`PeakRules`) and :func:`find_tones`
``components``    1X, SSV and supersynchronous components, whirl frequency
                  ratio (:func:`extract_components`, :func:`components`)
``motion``        total motion 0-pk (:func:`total_motion`), orbits
                  (:func:`orbit`, :func:`select_node`), deflected shapes
                  (:func:`deflected_shape`, :func:`mode_shape`)
``waterfall``     spectra over speed (:func:`waterfall`, :func:`order_lines`);
                  run-up spectrograms from sliding windows
                  (:func:`sliding_windows`, :func:`spectrogram`)
``rub``           minimum film thickness and rub flag (:func:`rub_detection`)
================  ============================================================

Kernels take numpy arrays (time along the last axis); the Dataset functions read the
transient's ``speed``/``time``/``node``/``direction`` layout and return labelled
Datasets with ``units``.
"""

from turborotor.signal.components import (
    Components,
    classify_tones,
    components,
    extract_components,
)
from turborotor.signal.motion import (
    deflected_shape,
    mode_shape,
    orbit,
    orbit_radius,
    peak_excursion,
    select_node,
    total_motion,
)
from turborotor.signal.peaks import PeakRules, Tones, find_tones
from turborotor.signal.rub import (
    DEFAULT_RUB_FRACTION,
    eccentricity_ratio,
    min_film_from_eccentricity,
    min_film_from_thickness,
    rub_detection,
    rub_flag,
)
from turborotor.signal.spectrum import (
    Window,
    amplitude_spectrum,
    complex_spectrum,
    estimate_tones,
    fit_sinusoids,
    frequencies,
    interpolate_offset,
    window_response,
    window_samples,
)
from turborotor.signal.waterfall import (
    ORDERS,
    order_lines,
    sliding_windows,
    spectrogram,
    waterfall,
    window_starts,
)

__all__ = [
    "DEFAULT_RUB_FRACTION",
    "ORDERS",
    "Components",
    "PeakRules",
    "Tones",
    "Window",
    "amplitude_spectrum",
    "classify_tones",
    "complex_spectrum",
    "components",
    "deflected_shape",
    "eccentricity_ratio",
    "estimate_tones",
    "extract_components",
    "find_tones",
    "fit_sinusoids",
    "frequencies",
    "interpolate_offset",
    "min_film_from_eccentricity",
    "min_film_from_thickness",
    "mode_shape",
    "orbit",
    "orbit_radius",
    "order_lines",
    "peak_excursion",
    "rub_detection",
    "rub_flag",
    "select_node",
    "sliding_windows",
    "spectrogram",
    "total_motion",
    "waterfall",
    "window_response",
    "window_samples",
    "window_starts",
]
