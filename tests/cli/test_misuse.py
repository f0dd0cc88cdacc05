"""Misuse of the command line: one-line errors with exit status 2, never a traceback."""

import os
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import open_dataset, parse_model

ROOT = Path(__file__).parents[2]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_an_out_folder_that_is_a_file_is_refused(tmp_path):
    blocked = tmp_path / "blocked"
    blocked.write_text("a file where the results folder should go")
    result = invoke("modes", SIMPLE, "--out", blocked)
    assert result.exit_code == 2
    assert "Invalid value for '--out'" in result.output
    # a folder below a file cannot be made either
    result = invoke("modes", SIMPLE, "--out", blocked / "results")
    assert result.exit_code == 2
    assert f"--out {blocked / 'results'}: cannot write results there" in result.output
    assert "Traceback" not in result.output


def test_a_thd_file_that_is_not_netcdf_is_refused(tmp_path):
    junk = tmp_path / "thd.nc"
    junk.write_text("not netCDF")
    result = invoke("campbell", SIMPLE, "--out", tmp_path, "--thd", junk)
    assert result.exit_code == 2
    assert f"--thd {junk}: not a netCDF result file" in result.output
    assert "Traceback" not in result.output


def test_a_result_that_is_not_a_thd_result_is_refused(tmp_path):
    assert invoke("modes", SIMPLE, "--out", tmp_path).exit_code == 0
    result = invoke("campbell", SIMPLE, "--out", tmp_path, "--thd", tmp_path / "modes.nc")
    assert result.exit_code == 2
    assert "not a THD result" in result.output


def test_console_flags_modes_by_the_datasets_stability_criterion(tmp_path):
    result = invoke("campbell", SIMPLE, "--out", tmp_path)
    assert result.exit_code == 0, result.output
    ds = open_dataset(tmp_path / "campbell.nc")
    ends = ds.isel(speed=[0, -1])
    found = np.isfinite(ends["natural_frequency"].values)
    flagged = result.output.count("UNSTABLE") - ("points UNSTABLE" in result.output)
    assert flagged == int(np.count_nonzero(~ends["stable"].values & found))
    unstable = ds.attrs["unstable_modes"]
    header = "every mode stable" if unstable == 0 else f"{unstable} (speed, mode) points UNSTABLE"
    assert header in result.output


# -- hostile model files: a located one-line error, exit status 2 ------------------
CASE_B = ROOT / "examples" / "tc_sfrb.toml"


def _edited(tmp_path, old, new, source=SIMPLE, name="bad.toml"):
    """``source`` with ``old`` (which must occur) replaced by ``new``, and the edit's line."""
    text = source.read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1))
    return path, text[: text.index(old)].count("\n") + 1


def _refused(path, *, line=None, field="", problem="", command="run", source=None):
    result = invoke(command, path, "--out", path.parent / "out")
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    message = result.output.strip()
    assert len(message.splitlines()) == 1, message  # one line
    where = f"error: {source or path}:{line if line is not None else ''}"
    assert message.startswith(where), message
    assert field in message
    assert problem in message, message
    return message


@pytest.mark.parametrize(
    ("old", "new", "field", "problem"),
    [
        # non-finite numbers, in a TOML float and in a quantity string
        ("kxx = [1.0,", "kxx = [nan,", "coefficient_tables.inner.kxx", "must be finite, got nan"),
        ('stop = "220 krpm"', 'stop = "inf krpm"', "analysis.speeds.stop", "cannot read a number"),
        ('length = "15 mm"', 'length = "1e400 mm"', "rotor.segments[0].length", "must be finite"),
        ("poisson_ratio = 0.3", "poisson_ratio = inf", "materials.steel.poisson_ratio", "finite"),
        # lengths no rotor has
        ('length = "15 mm"', 'length = "1e300 mm"', "rotor.segments[0].length", "physical range"),
        ('length = "15 mm"', 'length = "1e-300 mm"', "rotor.segments[0].length", "physical range"),
        # coefficients that would overflow the eigensolver
        ("cxx = 700", "cxx = 1e300", "coefficient_tables.outer.cxx", "physical range"),
        # sizes that cannot fit in memory, refused before anything is allocated
        ("n_elements = 9", "n_elements = 1000000000", "rotor.segments[2].n_elements", "at most"),
        ("count = 21", "count = 1000000000000", "analysis.speeds.count", "at most"),
        # an empty speed column
        (
            "speed = [20, 60, 100, 140, 180, 220]",
            "speed = []",
            "coefficient_tables.inner.speed",
            "",
        ),
        # a film that joins the wrong bodies
        (
            'b = "ring:CB"',
            'b = "rotor:0"',
            "films[0].b",
            "an inner film joins the rotor to the ring",
        ),
        (
            'a = "ring:CB"',
            'a = "rotor:0"',
            "films[1].a",
            "an outer film joins the ring to the casing",
        ),
        # a correct field is not called unknown because another differs only in case
        (
            'outer_diameter = "17.8 mm"\ninner_diameter',
            'OUTER_DIAMETER = "17.8 mm"\ninner_diameter',
            "ring.segments[0].OUTER_DIAMETER",
            "unknown field 'OUTER_DIAMETER' (did you mean 'outer_diameter'?)",
        ),
    ],
)
def test_hostile_values_are_refused_with_their_line(tmp_path, old, new, field, problem):
    path, line = _edited(tmp_path, old, new)
    _refused(path, line=line, field=field, problem=problem)


def test_a_temperature_below_absolute_zero_is_refused(tmp_path):
    old = 'supply_temperature = "120 degC"'
    path, line = _edited(tmp_path, old, 'supply_temperature = "-400 degC"', CASE_B)
    _refused(path, line=line, field="bearing.operating.supply_temperature", problem="absolute zero")


def test_a_massless_rotor_is_refused(tmp_path):
    text = SIMPLE.read_text().replace('density = "7833 kg/m^3"', 'density = "7833 kg/m^3"')
    for mass in ('"124.5 g"', '"346.7 g"'):
        text = text.replace(f"mass = {mass}", 'mass = "0 g"')
    text = text.replace('group = "shaft"', 'group = "shaft"\ndensity = "0 kg/m^3"')
    for group in ("compressor overhang", "turbine overhang"):
        text = text.replace(f'group = "{group}"', f'group = "{group}"\ndensity = "0 kg/m^3"')
    path = tmp_path / "massless.toml"
    path.write_text(text)
    _refused(path, field="rotor.segments", problem="has no mass")


@pytest.mark.parametrize("kind", ["fifo", "binary", "directory"])
def test_a_model_file_that_is_no_text_file_is_refused(tmp_path, kind):
    path = tmp_path / "model.toml"
    if kind == "fifo":
        os.mkfifo(path)  # reading it would block forever
        _refused(path, problem="is a named pipe (FIFO), not a model file")
    elif kind == "binary":
        path.write_bytes(b'name = "x"\n\x89PNG\r\n\x1a\n\x00\x00')
        _refused(path, line=2, problem="not a text file")
    else:
        path.mkdir()
        result = invoke("run", path)
        assert result.exit_code == 2
        assert "is a directory" in result.output
        assert "Traceback" not in result.output


@pytest.mark.parametrize("target", ["fifo", "binary", "directory", "missing"])
def test_an_extends_target_that_is_no_model_file_is_refused(tmp_path, target):
    base = tmp_path / "base"
    if target == "fifo":
        os.mkfifo(base)
    elif target == "binary":
        base.write_bytes(bytes(range(256)))
    elif target == "directory":
        base.mkdir()
    variant = tmp_path / "variant.toml"
    variant.write_text('name = "v"\nextends = "base"\n')
    _refused(variant, line=2, field="extends")


def test_long_extends_chains_and_cycles_are_refused(tmp_path):
    for n in range(2000):
        (tmp_path / f"{n}.toml").write_text(f'extends = "{n + 1}.toml"\n')
    # refused at the 16th file, where the chain grows too long
    _refused(
        tmp_path / "0.toml",
        line=1,
        field="extends",
        problem="a chain of more than 16",
        source=tmp_path / "15.toml",
    )
    (tmp_path / "a.toml").write_text('extends = "b.toml"\n')
    (tmp_path / "b.toml").write_text('name = "b"\nextends = "a.toml"\n')
    _refused(
        tmp_path / "a.toml", line=2, field="extends", problem="cycle", source=tmp_path / "b.toml"
    )


def test_deeply_nested_toml_is_refused(tmp_path):
    path = tmp_path / "nested.toml"
    path.write_text(SIMPLE.read_text() + "\nx = " + "[" * 100_000 + "]" * 100_000 + "\n")
    _refused(path, line=SIMPLE.read_text().count("\n") + 2, problem="nested deeper than 32")


def test_an_error_inside_an_extends_base_names_the_base_and_its_line(tmp_path):
    base, line = _edited(tmp_path, "n_elements = 9", 'n_elements = "nine"', name="base.toml")
    variant = tmp_path / "variant.toml"
    variant.write_text('extends = "base.toml"\nname = "variant"\n')
    _refused(
        variant,
        line=line,
        field="rotor.segments[2].n_elements",
        problem="expected an integer",
        source=base,
    )


@pytest.mark.parametrize(
    ("table", "field", "problem"),
    [
        ("[bearing.solver]\nfilm_theta_cells = 1000000000", "film_theta_cells", "at most 10000"),
        ("[bearing.solver]\ninner_axial_cells = [4, 99999999, 4]", "inner_axial_cells", "at most"),
        ("[analysis.transient]\nworkers = 100000000", "workers", "at most 1024"),
    ],
)
def test_solver_sizes_that_cannot_fit_are_refused(tmp_path, table, field, problem):
    path = tmp_path / "big.toml"
    text = CASE_B.read_text()
    # the example less its own [analysis.transient] (its last section)
    text = text[: text.index("\n[analysis.transient]")] + "\n" + table + "\n"
    path.write_text(text)
    _refused(path, line=text.count("\n"), field=field, problem=problem)


def test_the_transient_reads_its_reduction_basis_and_refuses_a_non_boolean(tmp_path):
    text = CASE_B.read_text()
    assert "reduction_rotations" not in text
    assert parse_model(text, path="tc.toml").analysis.transient.reduction_rotations is False
    kept = text.replace('forces = "short"', 'forces = "short"\nreduction_rotations = true')
    assert parse_model(kept, path="tc.toml").analysis.transient.reduction_rotations is True
    path = tmp_path / "bad.toml"
    bad = text.replace('forces = "short"', 'forces = "short"\nreduction_rotations = 1')
    path.write_text(bad)
    line = bad[: bad.index("reduction_rotations = 1")].count("\n") + 1
    _refused(path, line=line, field="reduction_rotations", problem="expected true or false")


def test_a_shaft_of_zero_density_between_its_wheels_ends(tmp_path):
    # the mass matrix is singular (the wheels carry all the mass): the free-free
    # solver once asked for more roots forever; now it reports the modes it finds
    text = SIMPLE.read_text()
    for group in ("compressor overhang", "shaft", "turbine overhang"):
        text = text.replace(f'group = "{group}"', f'group = "{group}"\ndensity = "0 kg/m^3"')
    path = tmp_path / "lumped.toml"
    path.write_text(text)
    result = invoke("modes", path, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    ds = open_dataset(tmp_path / "out" / "modes.nc")
    # two wheels (mass and transverse inertia) on a massless shaft: 4 degrees of
    # freedom with mass per plane, less 2 rigid-body modes, leave 2 elastic modes
    assert ds.sizes["mode"] == 2
    assert ds.attrs["status"] == "only 2 elastic modes in this mesh"


def test_a_study_without_dask_installed_names_the_extra(monkeypatch, tmp_path):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util,
        "find_spec",
        lambda name, *a: None if name == "distributed" else real(name, *a),
    )
    study = ROOT / "examples" / "studies" / "tc_sfrb_short.toml"
    r = CliRunner().invoke(main, ["study", str(study), "--out", str(tmp_path / "o")])
    assert r.exit_code == 2
    assert "pip install 'turborotor[study]'" in r.output
    assert not (tmp_path / "o").exists()
