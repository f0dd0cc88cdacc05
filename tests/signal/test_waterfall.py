"""Waterfalls over speed and spectrograms of a continuous run-up (a chirp)."""

import numpy as np
import pytest
import xarray as xr

from turborotor.signal import (
    components,
    order_lines,
    rub_detection,
    sliding_windows,
    spectrogram,
    total_motion,
    waterfall,
    window_starts,
)
from turborotor.units import rad_s_to_rpm

N = 2048


def test_waterfall_layout_and_peaks(synth):
    shaft = np.array([1000.0, 2000.0, 3000.0])
    fs = 24_000.0
    one_x = np.array([[4e-6, -4e-6j], [1e-6, -1e-6j]])
    ds = synth.transient_dataset(shaft, fs, {1.0: one_x})
    wf = waterfall(ds)
    assert wf["amplitude"].dims == ("speed", "frequency", "node", "direction")
    assert wf["frequency"].attrs["units"] == "Hz"
    assert wf.attrs["bin_width_hz"] == pytest.approx(fs / N)
    # each speed's largest bin is its 1X (within half a bin), reading between
    # |W(1/2)| = 0.849 and 1 of the amplitude (the scalloping of the Hann window)
    peak = wf["amplitude"].isel(node=0, direction=0).argmax("frequency").values
    np.testing.assert_allclose(wf["frequency"].values[peak], shaft, atol=fs / N / 2)
    top = wf["amplitude"].isel(node=0, direction=0).max("frequency").values
    assert np.all((top > 0.849 * 4e-6) & (top <= 4e-6 * (1 + 1e-9)))
    lines = wf["order_frequency"]
    np.testing.assert_allclose(lines.sel(order=0.5).values, 0.5 * shaft)
    np.testing.assert_allclose(lines.sel(order=0.25).values, 0.25 * shaft)


def test_order_lines():
    lines = order_lines(2 * np.pi * np.array([500.0, 4000.0]))
    np.testing.assert_allclose(lines.values, [[500, 250, 125], [4000, 2000, 1000]])
    assert lines.attrs["units"] == "Hz"


def test_window_starts():
    np.testing.assert_array_equal(window_starts(10_000, 2048, 0.5), np.arange(0, 7953, 1024))
    np.testing.assert_array_equal(window_starts(4096, 2048, 0.0), [0, 2048])
    assert window_starts(2048, 2048, 0.9).size == 1
    with pytest.raises(ValueError, match="overlap"):
        window_starts(4096, 2048, 1.0)
    with pytest.raises(ValueError, match="window length"):
        window_starts(1000, 2048, 0.5)


def _chirp_runup(fs=25_000.0, duration=4.0, f0=500.0, rate=500.0, amp=3e-6):
    """A shaft accelerating from f0 at ``rate`` Hz/s; the 1X response is a linear
    chirp x = a cos(2 pi (f0 t + rate t^2 / 2)), y = a sin(...) (forward whirl)."""
    t = np.arange(round(duration * fs)) / fs
    phase = 2 * np.pi * (f0 * t + 0.5 * rate * t**2)
    q = np.zeros((t.size, 2, 2))
    q[:, 0, 0], q[:, 0, 1] = amp * np.cos(phase), amp * np.sin(phase)
    q[:, 1] = 0.3 * q[:, 0]
    omega = 2 * np.pi * (f0 + rate * t)
    return xr.Dataset(
        {
            "displacement": (("time", "node", "direction"), q, {"units": "m"}),
            "speed_rad_s": (("time",), omega, {"units": "rad/s"}),
        },
        coords={
            "time": t,
            "node": [0, 1],
            "body": ("node", ["rotor", "rotor"]),
            "station": ("node", [0, 1]),
            "direction": ["x", "y"],
        },
    )


def test_spectrogram_tracks_a_chirp():
    # 500 -> 2,500 Hz in 4 s at 25 kHz; windows of 2,048 samples (82 ms, 12.2 Hz bins)
    # sweep 41 Hz = 3.4 bins each. The peak bin of each window lies within one bin of
    # the instantaneous frequency at the window's centre (a linear chirp's mean
    # frequency over a symmetric window), and the window's speed is its mean
    fs, f0, rate = 25_000.0, 500.0, 500.0
    runup = _chirp_runup(fs=fs, f0=f0, rate=rate)
    sg = spectrogram(runup, length=N, overlap=0.75)
    assert sg["amplitude"].dims == ("speed", "frequency", "node", "direction")
    centre = sg["window_time"].values
    np.testing.assert_allclose(sg["speed_rad_s"].values, 2 * np.pi * (f0 + rate * centre))
    np.testing.assert_allclose(sg["speed"].values, rad_s_to_rpm(sg["speed_rad_s"].values))
    peak = sg["amplitude"].isel(node=0, direction=0).argmax("frequency").values
    track = sg["frequency"].values[peak]
    assert np.all(np.abs(track - (f0 + rate * centre)) <= fs / N)
    assert sg.sizes["speed"] == window_starts(runup.sizes["time"], N, 0.75).size
    assert sg.attrs["analysis"] == "spectrogram"


def test_sliding_windows_feed_the_stepped_analyses():
    # the windows have the stepped run-up's layout, so the components apply: 1X found
    # at every window's mean speed within the 2-bin tolerance. A linear chirp of rate r
    # seen through a window w over tau = t - t_c reads A |sum w e^{i pi r tau^2}| / sum w
    # (its quadratic phase decorrelates from the centre-frequency sinusoid): 0.92 A for
    # Hann and a sweep of 3.4 bins; the components match that within 1 %
    fs, rate, amp = 25_000.0, 500.0, 3e-6
    runup = _chirp_runup(fs=fs, rate=rate, amp=amp)
    windows = sliding_windows(runup, length=N, overlap=0.5)
    assert windows["displacement"].dims == ("speed", "node", "direction", "time")
    assert windows["time"].values[0] == 0.0
    comp = components(windows.isel(node=[0]))
    assert comp["has_1x"].all()
    n = np.arange(N)
    hann = 0.5 - 0.5 * np.cos(2 * np.pi * n / N)
    tau = (n - N / 2) / fs
    seen = amp * abs(np.sum(hann * np.exp(1j * np.pi * rate * tau**2))) / hann.sum()
    assert 0.9 * amp < seen < 0.95 * amp
    np.testing.assert_allclose(comp["amp_1x"].values, seen, rtol=0.01)


def test_spectra_file_layout(synth, tmp_path):
    # the pieces of the transient's spectra.nc share their coordinates: they merge
    # into one Dataset with dims speed, frequency, node, direction and the per-speed
    # summaries, and it reopens from netCDF (h5netcdf) unchanged
    shaft = np.array([1000.0, 2000.0])
    one_x = np.array([[4e-6, -4e-6j], [1e-6, -1e-6j]])
    ssv = np.array([[1e-6, -1e-6j], [0.5e-6, -0.5e-6j]])
    ds = synth.transient_dataset(shaft, 25_000.0, {1.0: one_x, 0.4: ssv}, noise=1e-9)
    eps = xr.DataArray(
        np.full((2, 3, 8), 0.5), dims=("speed", "film", "time"), coords={"speed": ds["speed"]}
    )
    film = rub_detection(xr.DataArray([10e-6, 10e-6, 40e-6], dims="film"), eccentricity=eps)
    out = xr.merge([waterfall(ds), components(ds), total_motion(ds), film], combine_attrs="drop")
    assert {"speed", "frequency", "node", "direction"} <= set(out["amplitude"].dims)
    for name in ("total_motion", "amp_1x", "amp_ssv", "freq_ssv", "min_film"):
        assert "speed" in out[name].dims
    path = tmp_path / "spectra.nc"
    out.to_netcdf(path, engine="h5netcdf")
    with xr.open_dataset(path, engine="h5netcdf") as back:
        xr.testing.assert_identical(back.load(), out)
