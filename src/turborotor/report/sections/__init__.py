"""The sections of the report, one module each; each makes a Section from the Results.

===============  =============================================================
module           section
===============  =============================================================
``model``        bodies, films, imbalances, bearing system, drawing, free-free
                 modes, calibration
``thd``          bearing THD per speed and its figures
``campbell``     zoomable Campbell diagram, critical speeds, stability
``unbalance``    imbalance response, allowed amplitude, balance quality
``transient``    zoomable waterfall, 1X and SSV per speed, integration
``study``        comparisons of a study along ``variant`` (extensible views)
===============  =============================================================
"""

from turborotor.report.sections.campbell import campbell_section
from turborotor.report.sections.model import model_section
from turborotor.report.sections.study import STUDY_VIEWS, study_section, study_view
from turborotor.report.sections.thd import thd_section
from turborotor.report.sections.transient import transient_section
from turborotor.report.sections.unbalance import unbalance_section

__all__ = [
    "STUDY_VIEWS",
    "campbell_section",
    "model_section",
    "study_section",
    "study_view",
    "thd_section",
    "transient_section",
    "unbalance_section",
]
