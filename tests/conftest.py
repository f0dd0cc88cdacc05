"""Inputs shared by the transient tests of several packages."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from turborotor.units import rpm_to_rad_s

ROOT = Path(__file__).parents[1]

#: operating films of the reference turbocharger's THD (examples/tc_sfrb.toml) at
#: 120 krpm, per bearing (TB, CB): area-mean clearances (m), effective viscosities
#: (Pa s), K (N/m) and C (N s/m) of the inner and outer films
REFERENCE_FILMS = {
    "inner_clearance": [8.0485e-06, 8.3524e-06],
    "outer_clearance": [3.5075e-05, 3.5159e-05],
    "inner_viscosity": [0.0010, 0.0013],
    "outer_viscosity": [0.0057, 0.0057],
    "K_inner": [[[-1.795e5, 2.330e6], [-2.340e6, -1.002e5]],
                [[-1.404e5, 2.900e6], [-2.909e6, -6.364e4]]],
    "C_inner": [[[369.3, -1.0], [-1.0, 371.0]], [[458.8, -1.2], [-1.2, 461.9]]],
    "K_outer": [[[1.199e5, -9.891e4], [-2.571e4, 1.981e5]],
                [[6.657e4, -4.526e4], [-1.971e4, 8.218e4]]],
    "C_outer": [[[1.933e4, -3.128e4], [-3.128e4, 7.056e4]],
                [[1.146e4, -2.359e4], [-2.359e4, 7.060e4]]],
}  # fmt: skip


def held_thd(model, speeds_rpm) -> xr.Dataset:
    """A THD result of ``model``'s bearings holding :data:`REFERENCE_FILMS` at every speed.

    It carries the fingerprint of the model's bearing inputs, so the pipeline takes
    it as this model's THD result; the transient reads only the films' clearances,
    viscosities and ring speed ratio, the linear analyses K and C.
    """
    from turborotor.bearing.thd import THDSettings
    from turborotor.bearing.thd.results import inputs_fingerprint

    rpm = np.asarray(speeds_rpm, dtype=float)
    n = rpm.size
    data = {}
    for name, values in REFERENCE_FILMS.items():
        v = np.asarray(values, dtype=float)
        dims = ("speed", "bearing") + (("row", "col") if v.ndim == 3 else ())
        data[name] = (dims, np.broadcast_to(v, (n, *v.shape)).copy())
    data["ring_speed_ratio"] = (("speed",), np.zeros(n))
    data["converged"] = (("speed",), np.ones(n, dtype=np.int8))
    b = model.bearing
    return xr.Dataset(
        data,
        coords={
            "speed": ("speed", rpm, {"units": "rpm"}),
            "speed_rad_s": ("speed", rpm_to_rad_s(rpm), {"units": "rad/s"}),
            "bearing": ["TB", "CB"],
            "row": ["x", "y"],
            "col": ["x", "y"],
        },
        attrs={
            "analysis": "thd",
            "status": "ok",
            "inputs_hash": inputs_fingerprint(
                b.system, b.lubricant, b.conditions, b.settings or THDSettings()
            ),
        },
    )


@pytest.fixture(scope="session", name="held_thd")
def held_thd_fixture():
    """``held_thd(model, speeds_rpm)``: see :func:`held_thd`."""
    return held_thd


@pytest.fixture(scope="session")
def tc_model():
    """The shipped reference turbocharger (examples/tc_sfrb.toml)."""
    from turborotor.io import load_model

    return load_model(ROOT / "examples" / "tc_sfrb.toml")
