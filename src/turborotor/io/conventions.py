"""CF-style attributes of saved results: ``Conventions``, ``long_name`` and ``units``.

Every result file follows the attribute conventions of CF 1.10 [1]_ as far as they
apply to tables that are not geophysical fields: the global attributes
``Conventions``, ``title``, ``source`` and ``history``, and on every variable and
coordinate a ``long_name`` and a ``units`` string in UDUNITS spelling [2]_.
Dimensionless numbers, flags, counts and text labels carry ``units = "1"``.

:func:`cf_attributes` fills in what a result's own attributes leave out, in this
order: the variable's ``long_name`` (or its ``description``, which the physics
modules write), then the table :data:`NAMES` of names shared by many results, then
the name itself read as words. A ``units`` it cannot find is left missing rather
than guessed (numeric variables without units are a defect of the module that made
them; the tests look for them). The real and imaginary parts that
:func:`~turborotor.io.results.split_complex` makes share the attributes of their
variable, their ``long_name`` saying which part they are.

References
----------
.. [1] B. Eaton et al., *NetCDF Climate and Forecast (CF) Metadata Conventions*,
   version 1.10, 2022, sections 2.6 (global attributes) and 3.1-3.2 (units,
   long_name). https://cfconventions.org/Data/cf-conventions/cf-conventions-1.10/
.. [2] Unidata, *UDUNITS-2* unit syntax, https://docs.unidata.ucar.edu/udunits/
"""

from __future__ import annotations

import datetime as _dt

import xarray as xr

__all__ = ["CONVENTIONS", "NAMES", "cf_attributes", "missing_attributes"]

#: the version of the conventions the files follow
CONVENTIONS = "CF-1.10"

#: names that recur across results -> (long_name, units)
NAMES: dict[str, tuple[str, str]] = {
    # dimensions and coordinates
    "speed": ("shaft speed", "rpm"),
    "speed_rad_s": ("shaft speed", "rad/s"),
    "mode": ("mode number (from 1)", "1"),
    "node": ("node number (rotor stations first, then ring stations)", "1"),
    "station": ("station number on its body (from 0 at the compressor end)", "1"),
    "station_name": ("station name from the model file", "1"),
    "body": ("body the node belongs to", "1"),
    "direction": ("lateral direction (x horizontal, y vertical up)", "1"),
    "angle": ("rotation about the lateral axes", "1"),
    "z": ("axial position in the machine frame, from the rotor's compressor end", "m"),
    "time": ("time", "s"),
    "frequency": ("frequency", "Hz"),
    "film": ("film name", "1"),
    "bearing": ("bearing name", "1"),
    "parameter": ("calibration parameter", "1"),
    "row": ("row of the 2 x 2 coefficient matrix (force direction)", "1"),
    "col": ("column of the 2 x 2 coefficient matrix (displacement direction)", "1"),
    "state": ("reduced state coordinate", "1"),
    # variables of several results
    "mode_shape": ("mode shape, largest translation scaled to 1", "1"),
    "freefree_frequency": ("free-free natural frequency", "Hz"),
    "natural_frequency": ("damped natural frequency", "Hz"),
    "damping_ratio": ("damping ratio zeta = -Re(lambda) / |lambda|", "1"),
    "log_decrement": ("logarithmic decrement", "1"),
    "eigenvalue": ("eigenvalue lambda", "1/s"),
    "whirl": ("whirl direction (+1 forward, -1 backward, 0 planar)", "1"),
    "shape": ("mode shape label", "1"),
    "stable": ("1 where the mode does not grow (dataset's criterion)", "1"),
    "n_found": ("number of underdamped modes found", "1"),
    "search_radius": ("radius of the eigenvalue search", "1/s"),
    "response": ("synchronous response, complex 0-pk amplitude", "m"),
    "amplitude": ("amplitude, 0-pk", "m"),
    "phase": ("phase from +x in the direction of rotation", "degree"),
    "rotation": ("synchronous rotation, complex 0-pk amplitude", "rad"),
    "converged": ("1 if the iteration converged", "1"),
    "group": ("segment group the parameter acts on", "1"),
    "quantity": ("what the parameter scales", "1"),
    "lower": ("lower bound of the factor", "1"),
    "upper": ("upper bound of the factor", "1"),
    "e_lim": ("permissible residual specific unbalance (ISO 1940)", "m"),
    "U_lim": ("permissible residual unbalance (ISO 1940)", "kg m"),
    "U_lim_adjusted": ("permissible residual unbalance per correction plane", "kg m"),
    "model_imbalance": ("total imbalance of the model", "kg m"),
    "equilibrium": ("static equilibrium status", "1"),
    "integrator_status": ("integrator status", "1"),
    "status": ("solver status", "1"),
    "message": ("solver message", "1"),
}

_PARTS = {"real": "real part", "imag": "imaginary part"}


def _is_text(var: xr.Variable) -> bool:
    return var.dtype.kind in "OUS"


def _long_name(name: str, var: xr.Variable) -> str:
    attrs = var.attrs
    part = attrs.get("complex_part")
    base = name[: -len(f"_{part}")] if part and name.endswith(f"_{part}") else name
    text = attrs.get("long_name") or attrs.get("description")
    if not text:
        text = NAMES[base][0] if base in NAMES else base.replace("_", " ")
    if part in _PARTS and not str(text).endswith(_PARTS[part]):
        text = f"{text}, {_PARTS[part]}"
    return str(text)


def _units(name: str, var: xr.Variable) -> str | None:
    part = var.attrs.get("complex_part")
    base = name[: -len(f"_{part}")] if part and name.endswith(f"_{part}") else name
    units = var.attrs.get("units")
    if units not in (None, ""):
        return str(units)
    if base in NAMES:
        return NAMES[base][1]
    if _is_text(var) or var.dtype.kind == "b":
        return "1"
    return None


def cf_attributes(ds: xr.Dataset, *, title: str | None = None) -> xr.Dataset:
    """``ds`` with CF-style global and variable attributes (see the module docstring).

    Parameters
    ----------
    ds : xarray.Dataset
        A result; its own attributes win over the table's.
    title : str, optional
        The global ``title``; by default from ``attrs["analysis"]`` and
        ``attrs["model_name"]``.

    Returns
    -------
    xarray.Dataset
        A shallow copy with ``Conventions``, ``title``, ``source`` and ``history``
        set, and ``long_name`` and ``units`` on every variable and coordinate that
        has (or can be given) them.

    Examples
    --------
    >>> out = cf_attributes(xr.Dataset(coords={"z": ("node", [0.0, 0.01])}))
    >>> out.attrs["Conventions"], out["z"].attrs["units"]
    ('CF-1.10', 'm')
    """
    import turborotor

    out = ds.copy()
    for name in list(out.variables):
        var = out.variables[name]
        attrs = dict(var.attrs)
        attrs["long_name"] = _long_name(str(name), var)
        units = _units(str(name), var)
        if units is not None:
            attrs["units"] = units
        var.attrs = attrs
    attrs = dict(out.attrs)
    version = f"turborotor {turborotor.__version__}"
    analysis = str(attrs.get("analysis", "")).replace("_", " ")
    model = str(attrs.get("model_name", ""))
    default_title = " of ".join(part for part in (analysis or "result", model) if part)
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    history = str(attrs.get("history", ""))
    attrs.update(
        Conventions=CONVENTIONS,
        title=title or str(attrs.get("title", "")) or default_title,
        source=version,
        history=f"{history}\n{stamp} written by {version}".strip(),
    )
    out.attrs = attrs
    return out


def missing_attributes(ds: xr.Dataset) -> list[str]:
    """Names of the variables and coordinates of ``ds`` without ``units`` or ``long_name``."""
    return [
        str(name)
        for name, var in ds.variables.items()
        if not var.attrs.get("long_name") or var.attrs.get("units") in (None, "")
    ]
