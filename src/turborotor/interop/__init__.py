"""Carry turborotor models over to other rotordynamics codes.

=========  ===============================================================
module     contents
=========  ===============================================================
``ross``   :func:`to_ross`: the ROSS rotor of a turborotor model, element
           by element; :func:`ross_node` (station -> ROSS node number)
=========  ===============================================================

The other codes are optional dependencies, imported only when a function here is
called (``pip install 'turborotor[ross]'`` for ROSS).
"""

from turborotor.interop.ross import ross_node, to_ross

__all__ = ["ross_node", "to_ross"]
