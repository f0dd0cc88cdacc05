"""One self-contained HTML report of a results folder (a run or a study).

The page embeds everything it shows: static figures as PNG data URIs, zoomable
figures as plotly divs with plotly.js inline, tables with their numbers as CSV;
it opens offline and requests nothing. A section whose results are absent says
"not run".

=================  ===========================================================
module             contents
=================  ===========================================================
``build``          :func:`build_report`, :func:`write_report`, the section order
``results``        :func:`read_results`: the Datasets and model of a folder
``html``           page pieces: tables, embedded figures, sections, the page
``interactive``    plotly Campbell diagram and waterfall map
``critical``       :func:`critical_speeds`: modes crossing the 1X line
``sections``       one module per section (model, thd, campbell, unbalance,
                   transient, study)
=================  ===========================================================
"""

from turborotor.report.build import SECTIONS, build_report, write_report
from turborotor.report.critical import critical_speeds
from turborotor.report.results import Results, read_results
from turborotor.report.sections.study import STUDY_VIEWS, study_view

__all__ = [
    "SECTIONS",
    "STUDY_VIEWS",
    "Results",
    "build_report",
    "critical_speeds",
    "read_results",
    "study_view",
    "write_report",
]
