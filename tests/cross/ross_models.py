"""Builders of ROSS models equal to turborotor models, for cross-checks and benchmarks.

ROSS [1]_ is a peer rotordynamics code; these functions translate turborotor's frozen
model objects into ROSS objects element by element, so that both codes solve the
same equations:

- every turborotor shaft element becomes a ROSS ``ShaftElement`` with Timoshenko
  shear (Cowper's coefficient, ROSS's default and turborotor's), rotary inertia and
  gyroscopic terms; E and G (stiffness factor applied) and the element density are
  passed through a ROSS ``Material`` of their own;
- disks become ``DiskElement(n, m, Id=I_t, Ip=I_p)``;
- connections become ``BearingElement``s with the same eight coefficients (a film
  between two bodies links their nodes with ``n_link``); tables with more than one
  speed are given as ``frequency`` arrays (ROSS interpolates them with a smoothing
  cubic spline, which reproduces tables that are linear in speed exactly);
- a rotor with a ring becomes a ``CoAxialRotor`` (rotor nodes first, then ring
  nodes). ROSS spins every shaft of a co-axial rotor at the shaft speed, so the
  turborotor side of a comparison must use ``assemble(..., ring_speed_ratio=1)``.

ROSS has six DOFs per node ``[x, y, z, alpha, beta, theta]``; its axial and
torsional DOFs are free here (no axial or torsional support), so a comparison
takes its lateral DOFs only.

References
----------
.. [1] ROSS - Rotordynamic Open Source Software, J. Open Source Softw. 5 (2020) 2120.
"""

from __future__ import annotations

import contextlib
import io

import numpy as np

from turborotor.model import Body, Connection, RotorSystem

#: ROSS DOFs per node, and the lateral ones in turborotor's order [x, y, theta_x, theta_y]
#: (ROSS's alpha is the rotation about x, beta about y)
ROSS_DOF = 6
ROSS_LATERAL = (0, 1, 3, 4)


def import_ross():
    """Import ROSS quietly (it prints a REFPROP notice on import)."""
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        import ross

    return ross


def shaft_elements(rs, body: Body, first_node: int = 0) -> list:
    """ROSS shaft elements of ``body``, numbered from ``first_node``."""
    materials: dict[tuple[float, float, float], object] = {}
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


def disk_elements(rs, body: Body, first_node: int = 0) -> list:
    """ROSS disks of ``body``."""
    return [
        rs.DiskElement(
            n=first_node + d.station, m=d.mass, Id=d.transverse_inertia, Ip=d.polar_inertia
        )
        for d in body.disks
    ]


def bearing_element(rs, connection: Connection, first_node: dict[str, int]):
    """A ROSS bearing with the eight coefficients of ``connection``."""
    table = connection.coefficients
    n = first_node[connection.a.body] + connection.a.station
    link = None
    if connection.b is not None:
        link = first_node[connection.b.body] + connection.b.station
    names = ("xx", "xy", "yx", "yy")
    ij = ((0, 0), (0, 1), (1, 0), (1, 1))
    kwargs = {}
    for name, (i, j) in zip(names, ij, strict=True):
        k, c = table.K[:, i, j], table.C[:, i, j]
        kwargs[f"k{name}"] = float(k[0]) if table.speeds.size == 1 else k.tolist()
        kwargs[f"c{name}"] = float(c[0]) if table.speeds.size == 1 else c.tolist()
    if table.speeds.size > 1:
        kwargs["frequency"] = table.speeds.tolist()
    return rs.BearingElement(n=n, n_link=link, tag=connection.name.replace(" ", "_"), **kwargs)


def ross_rotor(system: RotorSystem):
    """The ROSS model of a turborotor ``RotorSystem`` (rotor, optional ring, connections)."""
    rs = import_ross()
    first_node = {system.rotor.name: 0}
    shafts = [shaft_elements(rs, system.rotor)]
    disks = disk_elements(rs, system.rotor)
    if system.ring is not None:
        first_node[system.ring.name] = system.rotor.n_stations
        shafts.append(shaft_elements(rs, system.ring, system.rotor.n_stations))
        disks += disk_elements(rs, system.ring, system.rotor.n_stations)
    bearings = [bearing_element(rs, c, first_node) for c in system.connections]
    if system.ring is None:
        return rs.Rotor(shafts[0], disks, bearings)
    return rs.CoAxialRotor(shafts, disks, bearings)


def free_body_rotor(body: Body):
    """A ROSS rotor of ``body`` alone, with no supports (for free-free modes)."""
    rs = import_ross()
    return rs.Rotor(shaft_elements(rs, body), disk_elements(rs, body), [])


def lateral_dofs(n_nodes: int) -> np.ndarray:
    """ROSS global indices of the lateral DOFs, node by node, as [x, y, theta_x, theta_y]."""
    base = ROSS_DOF * np.arange(n_nodes)[:, None]
    return (base + np.asarray(ROSS_LATERAL)[None, :]).ravel()


def lateral_share(rotor, vectors: np.ndarray) -> np.ndarray:
    """Share of each eigenvector's displacement part in the lateral DOFs of ``rotor``."""
    ndof = rotor.ndof
    disp = np.abs(vectors[:ndof]) ** 2
    idx = lateral_dofs(ndof // ROSS_DOF)
    return disp[idx].sum(axis=0) / disp.sum(axis=0)
