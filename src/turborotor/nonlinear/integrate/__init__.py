"""Time integrators of the transient, one method a file, behind one interface.

==============  ==================================================================
module          contents
==============  ==================================================================
``base``        work arrays, error norm, PI step control, Hermite output at a
                fixed rate, statistics record, dense LU; the init/step/commit
                interface
``dopri5``      explicit Dormand-Prince 5(4) (FSAL), compiled step loop
``rosenbrock``  linearly implicit Rosenbrock-W ROS34PW2 (L-stable, order 3),
                compiled step loop
``driver``      :func:`integrate`, :class:`Method`: one run, samples + statistics
==============  ==================================================================
"""

from turborotor.nonlinear.integrate.base import STAT_NAMES
from turborotor.nonlinear.integrate.driver import Method, integrate

__all__ = ["STAT_NAMES", "Method", "integrate"]
