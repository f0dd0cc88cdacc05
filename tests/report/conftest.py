"""The report tests' inputs: a small results folder, and headless chromium to open pages.

Chromium is driven over the DevTools protocol, on chromium's
``--remote-debugging-pipe`` (JSON messages ended by a NUL byte, commands on the
child's fd 3, answers and events on its fd 4), so no port is opened and nothing
beyond the standard library is needed.
"""

from __future__ import annotations

import base64
import contextlib
import fcntl
import json
import os
import queue
import shutil
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from turborotor.units import rpm_to_rad_s

FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-default-apps",
    "--disable-extensions",
    # any name lookup fails: a request the page makes cannot reach anything
    "--host-resolver-rules=MAP * ~NOTFOUND",
    "--proxy-server=127.0.0.1:9",
    "--window-size=1400,1000",
    "--remote-debugging-pipe",
]


def chromium() -> str | None:
    """The chromium executable, or None where it is not installed."""
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


@dataclass
class PageLoad:
    """What loading a page did."""

    console: list[dict] = field(default_factory=list)  # console.* calls (type, text)
    exceptions: list[str] = field(default_factory=list)  # uncaught JavaScript errors
    log: list[dict] = field(default_factory=list)  # browser log entries (CSP, network...)
    requests: list[str] = field(default_factory=list)  # URLs the page requested
    checks: dict = field(default_factory=dict)  # the result of the page script
    screenshot: Path | None = None


class _Pipe:
    """The DevTools protocol over two pipes: send a command, wait for its answer."""

    def __init__(self, process: subprocess.Popen, to_child: int, from_child: int) -> None:
        self.process = process
        self.to_child = to_child
        self.messages: queue.Queue = queue.Queue()
        self.events: list[dict] = []
        self.next_id = 0
        threading.Thread(target=self._read, args=(from_child,), daemon=True).start()

    def _read(self, fd: int) -> None:
        buffer = b""
        with os.fdopen(fd, "rb", buffering=0) as stream:
            while chunk := stream.read(1 << 16):
                buffer += chunk
                *messages, buffer = buffer.split(b"\0")
                for message in messages:
                    self.messages.put(json.loads(message))
        self.messages.put(None)

    def call(
        self,
        method: str,
        params: dict | None = None,
        session: str | None = None,
        timeout: float = 60.0,
    ) -> dict:
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session is not None:
            message["sessionId"] = session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self.messages.get(timeout=max(deadline - time.monotonic(), 0.01))
            if reply is None:
                raise RuntimeError("chromium closed the DevTools pipe")
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, event: str, timeout: float = 60.0) -> None:
        if any(e.get("method") == event for e in self.events):
            return
        deadline = time.monotonic() + timeout
        while True:
            reply = self.messages.get(timeout=max(deadline - time.monotonic(), 0.01))
            if reply is None:
                raise RuntimeError("chromium closed the DevTools pipe")
            self.events.append(reply)
            if reply.get("method") == event:
                return


def _start(executable: str, profile: str) -> _Pipe:
    commands_r, commands_w = os.pipe()
    answers_r, answers_w = os.pipe()

    def on_fds_3_and_4() -> None:
        # chromium reads commands on fd 3 and writes on fd 4; copy above 10 first,
        # so that neither copy overwrites the other
        a = fcntl.fcntl(commands_r, fcntl.F_DUPFD, 10)
        b = fcntl.fcntl(answers_w, fcntl.F_DUPFD, 10)
        os.dup2(a, 3)
        os.dup2(b, 4)

    process = subprocess.Popen(
        [executable, *FLAGS, f"--user-data-dir={profile}", "about:blank"],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        preexec_fn=on_fds_3_and_4,
        pass_fds=(3, 4),
    )
    os.close(commands_r)
    os.close(answers_w)
    threading.Thread(target=process.stderr.read, daemon=True).start()
    return _Pipe(process, commands_w, answers_r)


def _record(events: list[dict], load: PageLoad) -> None:
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            load.console.append({"type": params["type"], "text": text})
        elif method == "Runtime.exceptionThrown":
            details = params["exceptionDetails"]
            load.exceptions.append(details.get("exception", {}).get("description", details["text"]))
        elif method == "Log.entryAdded":
            entry = params["entry"]
            load.log.append(
                {"level": entry["level"], "text": entry["text"], "url": entry.get("url", "")}
            )
        elif method == "Network.requestWillBeSent":
            load.requests.append(params["request"]["url"])


def open_page(
    executable: str, page: Path, script: str, screenshot: Path, settle: float = 1.0
) -> PageLoad:
    """Load ``page`` (a file), run ``script`` in it, take a full-page screenshot.

    ``script`` is a JavaScript expression whose value (JSON) becomes ``checks``. The
    page is given ``settle`` seconds after its load event for its scripts to draw.
    """
    with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
        pipe = _start(executable, profile)
        try:
            target = pipe.call("Target.createTarget", {"url": "about:blank"})["targetId"]
            session = pipe.call("Target.attachToTarget", {"targetId": target, "flatten": True})[
                "sessionId"
            ]
            for domain in ("Page", "Runtime", "Log", "Network"):
                pipe.call(f"{domain}.enable", session=session)
            pipe.call("Page.navigate", {"url": page.resolve().as_uri()}, session=session)
            pipe.wait_for("Page.loadEventFired")
            time.sleep(settle)
            value = pipe.call(
                "Runtime.evaluate",
                {"expression": script, "returnByValue": True, "awaitPromise": True},
                session=session,
            )
            metrics = pipe.call("Page.getLayoutMetrics", session=session)["cssContentSize"]
            shot = pipe.call(
                "Page.captureScreenshot",
                {
                    "format": "png",
                    "captureBeyondViewport": True,
                    "clip": {
                        "x": 0,
                        "y": 0,
                        "width": metrics["width"],
                        "height": min(metrics["height"], 16000),
                        "scale": 1,
                    },
                },
                session=session,
            )
            screenshot.write_bytes(base64.b64decode(shot["data"]))
            load = PageLoad(screenshot=screenshot)
            load.checks = value.get("result", {}).get("value", {})
            pipe.call("Runtime.evaluate", {"expression": "1"}, session=session)  # flush events
            _record(pipe.events, load)
            return load
        finally:
            with contextlib.suppress(RuntimeError, queue.Empty):
                pipe.call("Browser.close", timeout=10.0)
            try:
                pipe.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                pipe.process.kill()
                pipe.process.wait()
            os.close(pipe.to_child)


# --- a small results folder ---------------------------------------------------------

ROOT = Path(__file__).parents[2]

#: the run-up of the synthetic transient: speeds (rpm), and the sub-synchronous
#: whirl that it carries below 150 krpm, as a fraction of the shaft speed
RUNUP_RPM = np.array([60e3, 120e3, 180e3])
SSV_RATIO = 0.42
SAMPLE_RATE = 20480.0
DURATION = 0.1


def synthetic_transient(nodes: list[tuple[str, int]]) -> xr.Dataset:
    """A stepped run-up whose time histories are known sums of sines.

    Each node moves as ``A_1 cos(Omega t) + A_s cos(r Omega t)`` in x and as the
    same delayed a quarter period in y (forward whirl), with ``A_s = 0`` from
    150 krpm; each film's eccentricity ratio swings about 0.4.
    """
    t = np.arange(int(SAMPLE_RATE * DURATION)) / SAMPLE_RATE
    omega = rpm_to_rad_s(RUNUP_RPM)
    a_1x = 3e-6 * np.ones(RUNUP_RPM.size)
    a_ssv = np.where(RUNUP_RPM < 150e3, 4e-6, 0.0)
    phase = omega[:, None] * t[None, :]
    x = a_1x[:, None] * np.cos(phase) + a_ssv[:, None] * np.cos(SSV_RATIO * phase)
    y = a_1x[:, None] * np.sin(phase) + a_ssv[:, None] * np.sin(SSV_RATIO * phase)
    motion = np.stack([x, y], axis=-1)  # (speed, time, direction)
    displacement = np.repeat(motion[:, :, None, :], len(nodes), axis=2)
    films = ["TB inner", "TB outer", "CB inner", "CB outer"]
    ecc = 0.4 + 0.1 * np.sin(phase)[:, :, None] * np.ones(len(films))
    n = RUNUP_RPM.size
    return xr.Dataset(
        {
            "displacement": (("speed", "time", "node", "direction"), displacement, {"units": "m"}),
            "eccentricity_ratio": (("speed", "time", "film"), ecc, {"units": "1"}),
            "clearance": ("film", [8e-6, 35e-6, 8e-6, 35e-6], {"units": "m"}),
            "steps": ("speed", np.full(n, 5000)),
            "rejected": ("speed", np.zeros(n, dtype=int)),
            "integrator_ok": ("speed", np.ones(n, dtype=np.int8)),
            "wall_time": ("speed", np.full(n, 1.0), {"units": "s"}),
        },
        coords={
            "speed": ("speed", RUNUP_RPM, {"units": "rpm"}),
            "speed_rad_s": ("speed", omega, {"units": "rad/s"}),
            "time": ("time", t, {"units": "s"}),
            "node": np.arange(len(nodes)),
            "body": ("node", [b for b, _ in nodes]),
            "station": ("node", [s for _, s in nodes]),
            "direction": ["x", "y"],
            "film": films,
        },
        attrs={
            "analysis": "transient",
            "method": "synthetic",
            "rtol": 3e-4,
            "forces": "short",
            "duration_s": DURATION,
        },
    )


def synthetic_study(variants: int = 3) -> xr.Dataset:
    """A study along ``variant``: one changed field, numbers per variant and per speed."""
    rpm = np.array([60e3, 120e3, 180e3])
    clearance = np.array([6.0, 7.5, 9.0])[:variants] * 1e-6
    rng = np.random.default_rng(1)
    return xr.Dataset(
        {
            "first_forward_frequency": ("variant", 100 + 10 * np.arange(variants), {"units": "Hz"}),
            "drag_power": (
                ("variant", "speed", "bearing"),
                rng.uniform(5, 50, (variants, rpm.size, 2)),
                {"units": "W"},
            ),
            "total_motion": (
                ("variant", "speed"),
                rng.uniform(2e-6, 8e-6, (variants, rpm.size)),
                {"units": "m"},
            ),
        },
        coords={
            "variant": [f"inner clearance {c * 1e6:g} um" for c in clearance],
            "inner_clearance": ("variant", clearance, {"units": "m"}),
            "speed": ("speed", rpm, {"units": "rpm"}),
            "bearing": ["TB", "CB"],
        },
        attrs={"base_variant": "inner clearance 7.5 um"},
    )


@pytest.fixture(scope="session")
def results_folder(tmp_path_factory) -> Path:
    """A results folder as ``turborotor run`` writes it, without its figures, made fast.

    The simple rotor's free-free modes, Campbell diagram, imbalance response and
    balance quality (examples/simple_rotor.toml); the Case A bearing THD at two
    speeds; the spectra of :func:`synthetic_transient` with the simple rotor's
    forward modes; a small study along ``variant``.
    """
    from turborotor.bearing.thd import case_a, thd_sweep
    from turborotor.io import load_model, save_dataset
    from turborotor.nonlinear.spectra import forward_mode_frequencies, runup_spectra
    from turborotor.pipeline import run

    folder = tmp_path_factory.mktemp("results")
    model = load_model(ROOT / "examples" / "simple_rotor.toml")
    names = {"free_free": "modes"}
    for stage, ds in run(model, ["free_free", "campbell", "unbalance", "balance"]).items():
        save_dataset(ds, folder / f"{names.get(stage, stage)}.nc", model)
    system, oil, conditions = case_a()
    save_dataset(
        thd_sweep(system, oil, conditions, rpm_to_rad_s(np.array([60e3, 240e3]))), folder / "thd.nc"
    )
    transient = synthetic_transient([("rotor", 0), ("rotor", 20)])
    modes = forward_mode_frequencies(model, transient["speed_rad_s"].values, n_modes=4)
    save_dataset(transient, folder / "transient.nc", model)
    save_dataset(runup_spectra(transient, forward_modes=modes), folder / "spectra.nc", model)
    save_dataset(synthetic_study(), folder / "study.nc")
    return folder


@pytest.fixture
def open_in_chromium():
    """``open_in_chromium(page, script, screenshot)``: see :func:`open_page`."""
    executable = chromium()
    if executable is None:
        pytest.skip("chromium is not installed (.ci/run installs Debian's chromium)")
    return lambda page, script, screenshot: open_page(executable, page, script, screenshot)


@pytest.fixture(scope="session")
def report_page(results_folder, tmp_path_factory) -> Path:
    """The report of :func:`results_folder` (its figures drawn from the Datasets)."""
    from turborotor.report import write_report

    return write_report(results_folder, tmp_path_factory.mktemp("report") / "report.html")
