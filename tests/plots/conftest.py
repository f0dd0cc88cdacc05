"""Small Datasets with the dimensions and variables of the linear analyses."""

import numpy as np
import pytest
import xarray as xr

from turborotor.units import rpm_to_rad_s

DIRECTIONS = ["x", "y", "theta_x", "theta_y"]


def node_coords(n_rotor: int = 6, n_ring: int = 3) -> dict:
    z_rotor = np.linspace(0.0, 0.1, n_rotor)
    z_ring = np.linspace(0.03, 0.07, n_ring)
    return {
        "node": ("node", np.arange(n_rotor + n_ring)),
        "body": ("node", np.array(["rotor"] * n_rotor + ["ring"] * n_ring)),
        "station": ("node", np.r_[np.arange(n_rotor), np.arange(n_ring)]),
        "z": ("node", np.r_[z_rotor, z_ring]),
        "direction": ("direction", DIRECTIONS),
    }


def speed_coords(rpm: np.ndarray) -> dict:
    return {
        "speed": ("speed", rpm, {"units": "rpm"}),
        "speed_rad_s": ("speed", rpm_to_rad_s(rpm), {"units": "rad/s"}),
    }


@pytest.fixture
def free_free() -> xr.Dataset:
    """Pinned-pinned-like sine shapes of a 0.1 m beam, frequencies 1 and 4 kHz."""
    z = np.linspace(0.0, 0.1, 11)
    shapes = np.array([np.sin((k + 1) * np.pi * z / 0.1) for k in range(2)])
    return xr.Dataset(
        {
            "freefree_frequency": ("mode", [1000.0, 4000.0], {"units": "Hz"}),
            "mode_shape": (("mode", "station"), shapes),
        },
        coords={"mode": [1, 2], "station": np.arange(11), "z": ("station", z, {"units": "m"})},
        attrs={"body": "rotor"},
    )


@pytest.fixture
def campbell() -> xr.Dataset:
    """Two whirl pairs splitting with speed; the lowest forward mode goes unstable."""
    rpm = np.linspace(0.0, 200e3, 11)
    n_modes = 4
    base = np.array([300.0, 300.0, 900.0, 900.0])
    whirl = np.array([-1, 1, -1, 1])
    freq = base[None, :] * (1 + 0.2 * whirl[None, :] * rpm[:, None] / rpm[-1])
    zeta = np.tile([0.05, -0.01, 0.08, 0.02], (rpm.size, 1))
    freq[0, 3] = np.nan  # a mode not found at one speed
    sigma = -zeta * 2 * np.pi * freq
    lam = sigma + 1j * 2 * np.pi * freq
    nodes = node_coords()
    n_nodes = nodes["node"][1].size
    z = nodes["z"][1]
    bend = np.sin(np.pi * z / 0.1)[None, None, :]
    shapes = np.zeros((rpm.size, n_modes, n_nodes, 4), complex)
    shapes[..., 0] = bend
    shapes[..., 1] = -1j * whirl[None, :, None] * bend
    return xr.Dataset(
        {
            "natural_frequency": (("speed", "mode"), freq, {"units": "Hz"}),
            "damping_ratio": (("speed", "mode"), zeta),
            "log_decrement": (("speed", "mode"), 2 * np.pi * zeta),
            "eigenvalue": (("speed", "mode"), lam),
            "whirl": (("speed", "mode"), np.tile(whirl, (rpm.size, 1))),
            "shape": (("speed", "mode"), np.full((rpm.size, n_modes), "bending")),
            "stable": (("speed", "mode"), np.isfinite(freq) & (zeta >= 0)),
            "mode_shape": (("speed", "mode", "node", "direction"), shapes),
        },
        coords={**speed_coords(rpm), "mode": np.arange(1, n_modes + 1), **nodes},
        attrs={"solver": "test", "status": "ok"},
    )


@pytest.fixture
def unbalance() -> xr.Dataset:
    """A single-degree-of-freedom resonance at 100 krpm, forward circular orbits."""
    rpm = np.linspace(10e3, 200e3, 40)
    omega = rpm * 2 * np.pi / 60
    omega_n, zeta = 100e3 * 2 * np.pi / 60, 0.1
    ratio = omega / omega_n
    amplitude = 1e-5 * ratio**2 / (1 - ratio**2 + 2j * zeta * ratio)
    nodes = node_coords()
    z = nodes["z"][1]
    shape = 0.5 + np.abs(z - 0.05) / 0.05
    response = np.zeros((rpm.size, z.size, 4), complex)
    response[..., 0] = amplitude[:, None] * shape[None, :]
    response[..., 1] = -1j * response[..., 0]
    return xr.Dataset(
        {
            "response": (("speed", "node", "direction"), response, {"units": "m"}),
            "amplitude": (("speed", "node", "direction"), np.abs(response), {"units": "m"}),
            "phase": (("speed", "node", "direction"), np.degrees(np.angle(response))),
        },
        coords={**speed_coords(rpm), **nodes},
        attrs={"solver": "test"},
    )


@pytest.fixture
def crossing() -> xr.Dataset:
    """Two modes whose curves cross at 100 krpm, stored sorted by frequency at each speed.

    A forward mode rising 200 -> 600 Hz with a circular forward orbit and a
    backward mode falling 600 -> 200 Hz with a circular backward orbit of another
    deflected line: as :func:`turborotor.linear.damped_modes` sorts them, index 0
    follows the rising curve up to the crossing and the falling one after it.
    """
    rpm = np.linspace(10e3, 190e3, 19)  # no speed on the crossing
    t = (rpm - rpm[0]) / (rpm[-1] - rpm[0])
    rising, falling = 200 + 400 * t, 600 - 400 * t
    nodes = node_coords()
    z = nodes["z"][1]
    lines = (np.sin(np.pi * z / 0.1), np.cos(np.pi * z / 0.1))
    modes = [(rising, 1, lines[0], 0.05), (falling, -1, lines[1], 0.10)]
    n_s, n_nodes = rpm.size, z.size
    freq = np.zeros((n_s, 2))
    zeta = np.zeros((n_s, 2))
    whirl = np.zeros((n_s, 2), int)
    shapes = np.zeros((n_s, 2, n_nodes, 4), complex)
    for s in range(n_s):
        order = sorted(modes, key=lambda m: m[0][s])
        for k, (f, w, line, z_) in enumerate(order):
            freq[s, k], zeta[s, k], whirl[s, k] = f[s], z_, w
            shapes[s, k, :, 0] = line * np.exp(0.3j * s)  # any phase: MAC ignores it
            shapes[s, k, :, 1] = -1j * w * line * np.exp(0.3j * s)
    lam = -zeta * 2 * np.pi * freq + 1j * 2 * np.pi * freq
    return xr.Dataset(
        {
            "natural_frequency": (("speed", "mode"), freq, {"units": "Hz"}),
            "damping_ratio": (("speed", "mode"), zeta),
            "log_decrement": (("speed", "mode"), 2 * np.pi * zeta),
            "eigenvalue": (("speed", "mode"), lam),
            "whirl": (("speed", "mode"), whirl),
            "shape": (("speed", "mode"), np.full((n_s, 2), "bending")),
            "stable": (("speed", "mode"), np.ones((n_s, 2), bool)),
            "mode_shape": (("speed", "mode", "node", "direction"), shapes),
        },
        coords={**speed_coords(rpm), "mode": np.arange(2), **nodes},
        attrs={"solver": "test", "status": "ok"},
    )
