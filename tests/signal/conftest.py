"""Synthetic time histories with known tones, shared by the signal tests."""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from turborotor.units import rad_s_to_rpm

#: samples per retained segment, as the source keeps (2,048 of 5,000 steps)
N = 2048

#: (order, amplitude m, phase rad): 1X, SSV at 0.45X and 0.23X, supersynchronous 2X
TONES = [(1.0, 10e-6, 0.3), (0.45, 6e-6, 1.1), (0.23, 3e-6, -2.0), (2.0, 2e-6, -1.0)]

#: white-noise standard deviation, m: its error on a weighted-least-squares amplitude
#: is about sigma sqrt(3 / N) = 2e-9 m (Hann), 0.1 % of the smallest tone (2 um)
NOISE = 0.05e-6


def tone_signal(fs, shaft_hz, tones, *, n=N, noise=0.0, seed=0, offset=0.0, t0=0.0):
    """Samples of ``offset + sum a cos(2 pi o f t + phi) + noise``, t = t0 + k / fs."""
    t = t0 + np.arange(n) / fs
    x = np.full(n, offset, dtype=float)
    for order, amp, phase in tones:
        x += amp * np.cos(2 * np.pi * order * shaft_hz * t + phase)
    if noise:
        x += noise * np.random.default_rng(seed).standard_normal(n)
    return x


def transient_dataset(shaft_hz, fs, shapes, *, n=N, noise=0.0, seed=0):
    """A stepped run-up laid out as the transient writes it.

    ``shapes`` maps an order to its complex shape, shape (node, direction), so that
    ``q = Re(shape e^{2 pi i o f t})`` at each speed; nodes on two bodies.
    """
    shaft_hz = np.asarray(shaft_hz, dtype=float)
    t = np.arange(n) / fs
    n_nodes = next(iter(shapes.values())).shape[0]
    q = np.zeros((shaft_hz.size, t.size, n_nodes, 2))
    rng = np.random.default_rng(seed)
    for s, f in enumerate(shaft_hz):
        for order, shape in shapes.items():
            rot = np.exp(2j * np.pi * order * f * t)
            q[s] += np.real(rot[:, None, None] * shape[None])
        q[s] += noise * rng.standard_normal(q[s].shape)
    omega = 2 * np.pi * shaft_hz
    body = np.array(["rotor"] * (n_nodes - 1) + ["ring_tb"])
    station = np.r_[np.arange(n_nodes - 1), 0]
    coords = {
        "speed": ("speed", rad_s_to_rpm(omega), {"units": "rpm"}),
        "speed_rad_s": ("speed", omega, {"units": "rad/s"}),
        "time": ("time", t, {"units": "s"}),
        "node": ("node", np.arange(n_nodes)),
        "body": ("node", body),
        "station": ("node", station),
        "z": ("node", np.linspace(0.0, 0.1, n_nodes)),
        "direction": ("direction", ["x", "y"]),
    }
    disp = (("speed", "time", "node", "direction"), q, {"units": "m"})
    return xr.Dataset({"displacement": disp}, coords=coords)


@pytest.fixture
def synth():
    return SimpleNamespace(
        N=N,
        TONES=TONES,
        NOISE=NOISE,
        tone_signal=tone_signal,
        transient_dataset=transient_dataset,
    )
