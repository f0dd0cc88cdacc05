"""The ``turborotor`` command line.

==========  ================================================================
module      contents
==========  ================================================================
``main``    the click commands ``modes``, ``campbell``, ``unbalance``,
            ``calibrate`` and ``run`` (entry point :func:`main`)
``jobs``    one function per analysis: compute, save netCDF and PNG, summarise
``study``   the command ``study`` (a parametric study on Dask)
==========  ================================================================
"""
