"""The README's Python example runs and writes what it says."""

import re
from pathlib import Path

import numpy as np

from turborotor.io import open_dataset

ROOT = Path(__file__).parents[2]


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text()
    code = re.search(r"## From Python.*?```python\n(.*?)```", readme, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    code = code.replace('"examples/', f'"{ROOT}/examples/')
    exec(compile(code, "README.md", "exec"), {})
    campbell = open_dataset(tmp_path / "out" / "campbell.nc")
    assert campbell["natural_frequency"].dims == ("speed", "mode")
    assert (tmp_path / "out" / "unbalance.png").exists()
    printed_text = capsys.readouterr().out
    assert printed_text.split()[0] == "thd"  # the rotor analyses ran on the computed films
    first_array = re.search(r"\[([^\]]*)\]", printed_text).group(1)
    printed = np.array(first_array.split(), dtype=float)
    assert printed.size == 4
    assert np.all(np.diff(printed) > 0)  # ascending free-free frequencies, Hz
    thd = open_dataset(tmp_path / "out" / "thd.nc")
    assert thd["drag_power_inner"].dims == ("speed", "bearing")
    assert thd.attrs["converged"]
