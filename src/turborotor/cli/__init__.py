"""The ``turborotor`` command line.

================  ==================================================================
module            contents
================  ==================================================================
``main``          the click commands and the stages' loop (program :func:`console`)
``summaries``     what the console prints of each stage's result
``figures``       each stage's figures and their file names
``drawing``       the figures drawn in forked processes beside the stages
``precompiling``  the run-up's kernels compiled in a forked process beside the THD
``study``         the command ``study`` (a parametric study on Dask)
``lean``          xarray's pint and dask checks answered without importing them
================  ==================================================================
"""
