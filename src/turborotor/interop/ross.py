"""The ROSS rotor of a turborotor model, element by element.

ROSS [1]_ is an open-source rotordynamics code. :func:`to_ross` builds, from a
turborotor :class:`~turborotor.model.RotorSystem` (or a whole
:class:`~turborotor.model.Turbocharger`), the ROSS rotor that solves the same
linear equations of motion, so that a ROSS user can analyse a turborotor model
with ROSS's own tools, and so that the two codes can be checked against each other.

References
----------
.. [1] ROSS - Rotordynamic Open Source Software, J. Open Source Softw. 5 (2020) 2120.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from turborotor.model import Body, Connection, RotorSystem, Turbocharger

if TYPE_CHECKING:
    from types import ModuleType

__all__ = ["ross_node", "to_ross"]

_INSTALL = "pip install 'turborotor[ross]'"


def _import_ross() -> ModuleType:
    """ROSS, or an ImportError that says how to install it."""
    try:
        import ross
    except ImportError as exc:
        raise ImportError(
            f"turborotor.interop.to_ross needs ROSS (the package ross-rotordynamics), "
            f"which could not be imported ({exc}); install it with {_INSTALL}"
        ) from exc
    return ross


def _system(model: RotorSystem | Turbocharger) -> RotorSystem:
    if isinstance(model, Turbocharger):
        return model.system
    if isinstance(model, RotorSystem):
        return model
    raise TypeError(f"expected a RotorSystem or a Turbocharger, got {type(model).__name__}")


def _first_nodes(system: RotorSystem) -> dict[str, int]:
    """ROSS node number of each body's station 0: bodies one after another."""
    first, nodes = {}, 0
    for name, body in system.bodies.items():
        first[name] = nodes
        nodes += body.n_stations
    return first


def ross_node(model: RotorSystem | Turbocharger, body: str, station: int) -> int:
    """The ROSS node of ``station`` of ``body`` in the rotor of :func:`to_ross`.

    The bodies' nodes follow each other in the order of ``system.bodies`` (the
    rotor's first, so a rotor station is its own ROSS node; then the ring's).

    Examples
    --------
    >>> from turborotor.io import load_model
    >>> ross_node(load_model("examples/simple_rotor.toml"), "ring", 0)
    21
    """
    system = _system(model)
    if body not in system.bodies:
        raise ValueError(f"unknown body {body!r} (bodies: {', '.join(system.bodies)})")
    system.bodies[body].check_station(station, f"ross_node({body!r})")
    return _first_nodes(system)[body] + station


def _shaft_elements(rs: ModuleType, body: Body, first_node: int) -> list[Any]:
    materials: dict[tuple[float, float, float], Any] = {}
    elements = []
    for k, element in enumerate(body.elements):
        key = (element.rho, element.E, element.G)
        if key not in materials:
            materials[key] = rs.Material(
                name=f"{body.name}_{len(materials)}", rho=element.rho, E=element.E, G_s=element.G
            )
        elements.append(
            rs.ShaftElement(
                L=element.length,
                idl=element.inner_diameter,
                odl=element.outer_diameter,
                material=materials[key],
                n=first_node + k,
                shear_effects=True,
                rotary_inertia=True,
                gyroscopic=True,
                shear_method_calc="cowper",
            )
        )
    return elements


def _disk_elements(rs: ModuleType, body: Body, first_node: int) -> list[Any]:
    return [
        rs.DiskElement(
            n=first_node + d.station, m=d.mass, Id=d.transverse_inertia, Ip=d.polar_inertia
        )
        for d in body.disks
    ]


def _bearing_element(rs: ModuleType, connection: Connection, first: dict[str, int]) -> Any:
    table = connection.coefficients
    n = first[connection.a.body] + connection.a.station
    link = None if connection.b is None else first[connection.b.body] + connection.b.station
    kwargs: dict[str, Any] = {}
    for name, (i, j) in {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}.items():
        k, c = table.K[:, i, j], table.C[:, i, j]
        kwargs[f"k{name}"] = float(k[0]) if table.speeds.size == 1 else k.tolist()
        kwargs[f"c{name}"] = float(c[0]) if table.speeds.size == 1 else c.tolist()
    if table.speeds.size > 1:
        kwargs["frequency"] = table.speeds.tolist()
    return rs.BearingElement(n=n, n_link=link, tag=connection.name.replace(" ", "_"), **kwargs)


def to_ross(model: RotorSystem | Turbocharger) -> Any:
    """The ROSS rotor of a turborotor model: same elements, same equations.

    Parameters
    ----------
    model : RotorSystem or Turbocharger
        The structure to carry over (a Turbocharger's ``system``).

    Returns
    -------
    ross.Rotor or ross.CoAxialRotor
        A ``Rotor`` for a rotor alone, a ``CoAxialRotor`` for a rotor and ring.

    Raises
    ------
    ImportError
        If ROSS is not installed (``pip install 'turborotor[ross]'``).

    Notes
    -----
    What carries over, as ROSS elements:

    - each shaft element becomes a ``ShaftElement`` (Nelson's Timoshenko beam with
      shear deformation, Cowper's shear coefficient, rotary inertia and gyroscopic
      terms: the element of turborotor's :func:`~turborotor.rotor.assemble` with its
      defaults), with a ROSS ``Material`` per distinct density, E and G (the
      element's density override and stiffness factor applied);
    - each disk becomes a ``DiskElement(n, m, Id, Ip)`` (mass, transverse and polar
      inertia);
    - each film or spring becomes a ``BearingElement`` with its eight
      coefficients, tagged with the connection's name (spaces as underscores); a
      film between two bodies links their nodes (``n_link``), one to ground has
      none. A speed-dependent table is given as arrays over ``frequency`` (its
      speeds, rad/s);
    - the nodes are numbered body after body, the rotor's first
      (:func:`ross_node`); ROSS's six DOFs per node are ``[x, y, z, alpha, beta,
      theta]``, of which 0, 1, 3, 4 are turborotor's ``[x, y, theta_x, theta_y]``.

    What does not carry over, or differs:

    - a ring body spins in ROSS: ROSS turns every shaft of a ``CoAxialRotor`` at
      the shaft speed, so its ring has the gyroscopic terms that turborotor gives
      it only with ``assemble(..., ring_speed_ratio=1)``; a semi-floating ring
      (turborotor's default, ratio 0) or a ring turning at another ratio cannot
      be written in ROSS. The ring's gyroscopic terms are small beside the rotor's;
    - coefficient tables: ROSS fits a smoothing cubic spline to the tabulated
      points (scipy's ``UnivariateSpline`` with its default smoothing: the squared
      misfits at the n points sum to at most n, so each coefficient stays within
      sqrt(n) N/m or N s/m of the table there) and extrapolates it beyond the
      ends; turborotor interpolates linearly and holds the end values. Between
      the points the two differ by the curvature of the table, beyond the ends by
      the spline's slope;
    - the beam theory: the ROSS elements are always Timoshenko with Cowper's
      coefficient (not :class:`~turborotor.rotor.BeamTheory` ``RAYLEIGH`` or
      ``EULER_BERNOULLI``, nor Hutchinson's coefficient);
    - imbalances are not part of a ROSS rotor: pass them to ROSS's
      ``run_unbalance_response`` (the rotor's stations are its nodes, see the
      example);
    - the axial positions of the bodies (``z0``), station, disk and material
      names, connection kinds, bearing labels, the thermohydrodynamic bearing
      model and the analysis settings stay in turborotor.

    Examples
    --------
    >>> import numpy as np
    >>> from turborotor.interop import to_ross
    >>> from turborotor.io import load_model
    >>> from turborotor.units import rpm_to_rad_s
    >>> model = load_model("examples/simple_rotor.toml")
    >>> rotor = to_ross(model)  # doctest: +SKIP
    >>> imb = model.system.imbalances
    >>> response = rotor.run_unbalance_response(
    ...     [i.station for i in imb], [i.amount for i in imb], [i.phase for i in imb],
    ...     frequency=rpm_to_rad_s(np.linspace(20e3, 220e3, 51)),
    ... )  # doctest: +SKIP
    """
    system = _system(model)
    rs = _import_ross()
    first = _first_nodes(system)
    shafts, disks = [], []
    for name, body in system.bodies.items():
        shafts.append(_shaft_elements(rs, body, first[name]))
        disks += _disk_elements(rs, body, first[name])
    bearings = [_bearing_element(rs, c, first) for c in system.connections]
    if len(shafts) == 1:
        return rs.Rotor(shafts[0], disks, bearings)
    return rs.CoAxialRotor(shafts, disks, bearings)
