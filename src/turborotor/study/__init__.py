"""Parametric studies: a base model and its variants, run on Dask, saved as they go.

=================  ================================================================
module             contents
=================  ================================================================
``spec``           :func:`load_study`, :func:`parse_study`, :class:`Study`,
                   :class:`Case`, :class:`StudyError` (the study file, checked)
``fields``         field paths into the model file, value checks, variant files
``sampling``       Monte Carlo distributions of fields, seeded
``case``           :func:`run_case`: one case on a worker; its fingerprint
``execute``        :func:`run_study`: cases on a Dask cluster, saved at once,
                   resumed from the output folder
``metrics``        one case's results on the study's common axes and metrics
``assemble``       :func:`assemble`: the combined Dataset (``study.nc``)
``sensitivity``    rank correlations with their 95 % intervals (Fisher z)
=================  ================================================================
"""

from turborotor.study.assemble import assemble, open_study
from turborotor.study.case import CaseOutcome, run_case
from turborotor.study.execute import StudyRun, journal, run_study
from turborotor.study.sensitivity import rank_correlation
from turborotor.study.spec import BASE, Case, Study, StudyError, load_study, parse_study

__all__ = [
    "BASE",
    "Case",
    "CaseOutcome",
    "Study",
    "StudyError",
    "StudyRun",
    "assemble",
    "journal",
    "load_study",
    "open_study",
    "parse_study",
    "rank_correlation",
    "run_case",
    "run_study",
]
