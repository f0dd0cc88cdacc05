"""The continuous run-up: ramp forcing, quasi-static limit, resume bit for bit, settings."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from turborotor.io import ModelFileError, parse_model
from turborotor.linear import unbalance_response
from turborotor.model import TransientMode
from turborotor.nonlinear import TransientSystem, derivative
from turborotor.nonlinear.continuous import continuous_run_up
from turborotor.nonlinear.spectrogram import continuous_spectra
from turborotor.rotor import assemble
from turborotor.store import MemoryStore
from turborotor.units import RAD_S_PER_RPM

DATA = Path(__file__).parents[1] / "data"


class _StopError(Exception):
    pass


@pytest.fixture(scope="module")
def jeffcott():
    """A Jeffcott rotor on damped springs (no films), ramped 20 to 100 Hz at 5 Hz/s."""
    path = DATA / "jeffcott_springs_runup.toml"
    return parse_model(path.read_text(), path=str(path))


def test_ramp_forcing_is_centrifugal_plus_tangential_reaction():
    # one point mass m on a spring, imbalance m_u e at phase phi_0: the force on the
    # shaft is m_u e (Omega^2 [cos, sin] psi - alpha [-sin, cos] psi), psi = phi + phi_0,
    # phi = Omega_0 t + alpha t^2 / 2 (Yamamoto and Ishida 2001, ch. 3)
    m, me, phi0, w0, alpha = 2.0, 3e-4, 0.7, 150.0, 400.0
    u = me * np.exp(1j * phi0) * np.array([1.0, -1j])
    system = TransientSystem(
        M=m * np.eye(2), C=np.zeros((2, 2)), K=np.zeros((2, 2)), G=np.zeros((2, 2)),
        speed=w0, acceleration=alpha, imbalance=u,
    )  # fmt: skip
    out = np.empty(4)
    for t in (0.0, 0.013, 0.41):
        assert derivative(t, np.zeros(4), system.arrays(), out) == 0
        w, psi = w0 + alpha * t, w0 * t + 0.5 * alpha * t * t + phi0
        radial = w * w * np.array([math.cos(psi), math.sin(psi)])
        tangential = alpha * np.array([-math.sin(psi), math.cos(psi)])
        force = me * (radial - tangential)
        np.testing.assert_allclose(out[2:] * m, force, atol=1e-12 * np.abs(force).max())


def _errors(model, settings):
    ds = continuous_run_up(model, None, settings)
    spectra = continuous_spectra(ds)
    w = spectra["speed_rad_s"].values
    linear = unbalance_response(assemble(model.system), w)
    node = int(np.flatnonzero(linear["station"].values == 2)[0])
    a = spectra["amp_1x"].isel(node=0).values  # (speed, direction)
    ref = linear["amplitude"].isel(node=node).values
    return np.abs(a / ref - 1.0), ref


def test_slow_ramp_1x_follows_the_linear_unbalance_response(jeffcott):
    settings = jeffcott.analysis.transient
    err, ref = _errors(jeffcott, settings)
    assert ref.max() > 30 * ref[0].max()  # the ramp passes the resonance
    # measured 2.2 % at the resonance, a few 1e-4 away from it: the lag of the
    # response behind the sweep (the first-order term of the quasi-static
    # expansion, largest where the response turns fastest with speed). The window's
    # own loss, |sum w_n exp(i pi r tau_n^2)| / sum w_n for a Hann window of 0.2 s
    # on a sweep of 5 Hz/s, is 3e-4.
    assert err.max() < 0.03
    half = settings.ramp.acceleration / 2
    slower = dataclasses.replace(
        settings, ramp=dataclasses.replace(settings.ramp, acceleration=half)
    )
    err_half, _ = _errors(jeffcott, slower)
    # the quasi-static limit: half the acceleration, half the error (first order in
    # alpha; measured 1.1 %)
    assert 0.4 < err_half.max() / err.max() < 0.6


def _measured(ds: xr.Dataset) -> xr.Dataset:
    # wall times are measurements of this run, not results
    return ds.drop_vars(["wall_time", "integrate_time"])


def test_an_interrupted_continuous_run_resumes_bit_for_bit(jeffcott):
    settings = jeffcott.analysis.transient
    ramp = dataclasses.replace(settings.ramp, end_speed=40 * 2 * math.pi, chunk=1.0)
    settings = dataclasses.replace(settings, ramp=ramp)
    whole = continuous_run_up(jeffcott, None, settings)
    assert whole.sizes["chunk"] == 4
    store = MemoryStore()

    def stop_after_two(done, total, note=""):
        if done == 2 and note:
            raise _StopError

    with pytest.raises(_StopError):
        continuous_run_up(jeffcott, None, settings, store=store, progress=stop_after_two)
    assert len(store.keys()) == 2
    calls = []
    resumed = continuous_run_up(
        jeffcott, None, settings, store=store, progress=lambda *a: calls.append(a)
    )
    assert calls[0][:2] == (2, 4)  # two chunks found in the store
    xr.testing.assert_identical(_measured(resumed), _measured(whole))
    t = whole["time"].values
    np.testing.assert_allclose(np.diff(t), 1.0 / settings.sample_rate, rtol=1e-9)
    np.testing.assert_allclose(
        whole["speed_rad_s"].values, ramp.start_speed + ramp.acceleration * t, rtol=1e-14
    )


def test_the_model_file_reads_a_ramp_in_engineering_units(jeffcott):
    s = jeffcott.analysis.transient
    assert s.mode is TransientMode.CONTINUOUS
    assert s.ramp.start_speed == pytest.approx(20 * 2 * math.pi)
    assert s.ramp.acceleration == pytest.approx(5 * 2 * math.pi)  # "5 Hz/s"
    assert s.duration == pytest.approx(16.0)
    text = (DATA / "jeffcott_springs_runup.toml").read_text()
    by_rpm = parse_model(text.replace('"5 Hz/s"', '"300 rpm/s"'), path="a.toml")
    assert by_rpm.analysis.transient.ramp.acceleration == pytest.approx(300 * RAD_S_PER_RPM)
    by_time = parse_model(
        text.replace('acceleration = "5 Hz/s"', 'duration = "8 s"'), path="b.toml"
    )
    assert by_time.analysis.transient.ramp.acceleration == pytest.approx(10 * 2 * math.pi)


@pytest.mark.parametrize(
    ("edit", "where"),
    [
        (('acceleration = "5 Hz/s"', 'acceleration = "5 Hz/s"\nduration = "3 s"'), "exactly one"),
        (('end_speed = "100 Hz"', 'end_speed = "10 Hz"'), "end_speed"),
        (('acceleration = "5 Hz/s"', 'acceleration = "5 Hz"'), "acceleration"),
        (('mode = "continuous"', 'mode = "continuous"\nspeeds = ["1 krpm"]'), "speeds"),
        (("overlap = 0.5", "overlap = 1.0"), "overlap"),
        (('mode = "continuous"', 'mode = "ramp"'), "mode"),
    ],
)
def test_the_model_file_refuses_a_bad_ramp(edit, where):
    text = (DATA / "jeffcott_springs_runup.toml").read_text()
    assert edit[0] in text
    with pytest.raises(ModelFileError, match=where):
        parse_model(text.replace(*edit), path="bad.toml")
