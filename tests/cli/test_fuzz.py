"""Hostile model files: seeded mutants of the shipped examples are refused cleanly.

Each mutant of ``examples/*.toml`` and ``examples/studies/*.toml`` (a key deleted,
duplicated, retyped or renamed; a unit swapped; a number made 0, -1, 1e300,
1e-300, nan, inf or a huge integer; an array emptied; the text truncated; binary
junk; a broken ``extends`` target) is read by the model loader and by the command
line's loading path, each under a time limit. A mutant must either load or be
refused with a :class:`~turborotor.io.ModelFileError` whose message starts with
``file:line:``; any other exception (a traceback for the user) or a hang fails.
"""

from __future__ import annotations

import os
import random
import re
import signal
import stat
from dataclasses import dataclass
from pathlib import Path

import pytest

from turborotor.cli.main import EXIT_BAD_INPUT, _load
from turborotor.io import ModelFileError, load_model

ROOT = Path(__file__).parents[2]
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))
STUDIES = sorted((ROOT / "examples" / "studies").glob("*.toml"))

#: seconds one mutant may take to be read (the Case B file reads in about 0.02 s on
#: a quiet machine; 10 s leaves room for a loaded 2-core one and pint's first import)
TIME_LIMIT = 10.0

_KEY = re.compile(r"^(\s*)([A-Za-z0-9_\"'.-]+)(\s*=\s*)(.+?)\s*$")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_EXTREMES = [
    "0",
    "-1",
    "1e300",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "1e400",
    str(10**30),
    str(10**400),
    "-0",
]
_UNITS = ["mm", "kg", "krpm", "Hz", "rpm", "degC", "K", "N/m", "bar", "", "furlong", "m^-1"]
_VALUES = ['"x"', "1", "1.5", "true", "[]", "{}", '["a"]', "[1, 2]", "{ a = 1 }", '"1 mm"']
_TARGETS = ["nowhere.toml", ".", "junk.bin", "fifo", "self", "deep/0.toml"]


class HangError(Exception):
    """A mutant that took longer than :data:`TIME_LIMIT`."""


@dataclass(frozen=True)
class Mutant:
    """A mutated model file: where it comes from, what was done, its text."""

    source: str
    change: str
    text: str | bytes
    base_text: str | None = None  # a mutated base for a study variant


def _key_lines(lines: list[str]) -> list[int]:
    return [
        i for i, line in enumerate(lines) if _KEY.match(line) and not line.lstrip().startswith("#")
    ]


def _mutate_line(rng: random.Random, lines: list[str]) -> tuple[str, list[str]]:
    """One edit of one key line (or of the text's shape)."""
    keys = _key_lines(lines)
    i = rng.choice(keys)
    indent, key, eq, value = _KEY.match(lines[i]).groups()
    out = list(lines)
    kind = rng.choice(
        ["delete", "duplicate", "retype", "unit", "extreme", "extreme", "empty", "rename", "case"]
    )
    if kind == "delete":
        del out[i]
    elif kind == "duplicate":
        out.insert(i, lines[i])
    elif kind == "retype":
        out[i] = f"{indent}{key}{eq}{rng.choice(_VALUES)}"
    elif kind == "unit":
        match = re.match(r'"\s*(' + _NUMBER.pattern + r")\s*[^\"]*\"", value)
        unit = rng.choice(_UNITS)
        number = match.group(1) if match else "1"
        out[i] = f'{indent}{key}{eq}"{number} {unit}"'
    elif kind == "extreme":
        numbers = list(_NUMBER.finditer(value))
        extreme = rng.choice(_EXTREMES)
        if numbers:
            m = rng.choice(numbers)
            new = value[: m.start()] + extreme + value[m.end() :]
        else:
            new = extreme
        out[i] = f"{indent}{key}{eq}{new}"
    elif kind == "empty":
        out[i] = f"{indent}{key}{eq}[]"
    elif kind == "rename":
        pos = rng.randrange(len(key))
        out[i] = f"{indent}{key[:pos]}{rng.choice('xyz_')}{key[pos + 1 :]}{eq}{value}"
    else:
        out[i] = f"{indent}{key.upper() if key.islower() else key.lower()}{eq}{value}"
    return f"{kind} line {i + 1}", out


def _mutate(rng: random.Random, source: Path) -> Mutant:
    text = source.read_text()
    lines = text.splitlines()
    roll = rng.random()
    if roll < 0.05:
        cut = rng.randrange(len(text))
        return Mutant(source.name, f"truncated at {cut}", text[:cut])
    if roll < 0.08:
        junk = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64)))
        at = rng.randrange(len(text))
        raw = text.encode()
        return Mutant(source.name, "binary junk", raw[:at] + junk + raw[at:])
    if roll < 0.10:
        count = rng.choice([40, 2000, 100_000])
        nested = "x = " + "[" * count + "]" * count
        return Mutant(source.name, f"nested {count}", text + "\n" + nested + "\n")
    if source.parent.name == "studies" and roll < 0.25:
        target = rng.choice(_TARGETS)
        new = re.sub(r'^extends = ".*"$', f'extends = "{target}"', text, flags=re.M)
        return Mutant(source.name, f"extends {target}", new)
    if source.parent.name == "studies" and roll < 0.45:
        change, base = _mutate_line(
            rng, (ROOT / "examples" / "tc_sfrb.toml").read_text().splitlines()
        )
        return Mutant(source.name, f"base: {change}", text, "\n".join(base) + "\n")
    change, out = _mutate_line(rng, lines)
    for _ in range(rng.choice([0, 0, 0, 1, 2])):  # a few mutants carry several edits
        more, out = _mutate_line(rng, out)
        change += f", {more}"
    return Mutant(source.name, change, "\n".join(out) + "\n")


def mutants(seed: int, count: int) -> list[Mutant]:
    """``count`` mutants of the shipped examples, the same for the same ``seed``."""
    rng = random.Random(seed)
    sources = EXAMPLES + STUDIES
    return [_mutate(rng, sources[i % len(sources)]) for i in range(count)]


def _layout(folder: Path) -> None:
    """The files a study's ``extends`` may be pointed at, beside its folder."""
    (folder / "studies").mkdir(parents=True)
    (folder / "tc_sfrb.toml").write_text((ROOT / "examples" / "tc_sfrb.toml").read_text())
    (folder / "studies" / "junk.bin").write_bytes(bytes(range(256)) * 4)
    os.mkfifo(folder / "studies" / "fifo")
    deep = folder / "studies" / "deep"
    deep.mkdir()
    for n in range(2000):  # a 2000-deep extends chain
        (deep / f"{n}.toml").write_text(
            f'extends = "{n + 1}.toml"\n' if n < 1999 else 'name = "x"\n'
        )


def _write(folder: Path, mutant: Mutant, n: int) -> Path:
    if mutant.base_text is not None:
        (folder / "tc_sfrb.toml").write_text(mutant.base_text)
    else:
        (folder / "tc_sfrb.toml").write_text((ROOT / "examples" / "tc_sfrb.toml").read_text())
    sub = folder / "studies" if mutant.source in {p.name for p in STUDIES} else folder
    path = sub / f"mutant_{n}_{mutant.source}"
    text = mutant.text
    if isinstance(text, str):
        text = text.replace('extends = "self"', f'extends = "{path.name}"')
        path.write_text(text)
    else:
        path.write_bytes(text)
    return path


def _alarm(signum, frame):
    raise HangError


def _verdict(path: Path, read) -> tuple[str | None, bool]:
    """(None if ``read(path)`` loads or is refused as documented, else what went
    wrong; whether it was refused)."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, TIME_LIMIT)
    try:
        read(path)
    except ModelFileError as exc:
        if exc.line is None or not re.match(rf"^{re.escape(exc.file)}:\d+: ", str(exc)):
            return f"refusal without file:line: {exc}", True
        if not Path(exc.file).exists():
            return f"refusal names a file that does not exist: {exc}", True
        return None, True
    except SystemExit as exc:
        if exc.code != EXIT_BAD_INPUT:
            return f"command line exit status {exc.code}", True
        return None, True
    except HangError:
        return f"hang (over {TIME_LIMIT} s)", True
    except Exception as exc:  # any other exception is a traceback for the user
        return f"{type(exc).__name__}: {exc}"[:300], True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return None, False


def _run(tmp_path: Path, seed: int, count: int, capsys) -> dict[str, int]:
    _layout(tmp_path)
    failures, tally = [], {"loaded": 0, "refused": 0}
    for n, mutant in enumerate(mutants(seed, count)):
        path = _write(tmp_path, mutant, n)
        problem, refused = _verdict(path, load_model)
        if problem is None and n % 5 == 0:  # the command line's own path, on a share
            problem, cli_refused = _verdict(path, _load)
            capsys.readouterr()
            if problem is None and cli_refused != refused:
                problem = "the command line and the loader disagree"
        if problem is not None:
            failures.append(f"{mutant.source} [{mutant.change}]: {problem}")
        tally["refused" if refused else "loaded"] += 1
        if path.is_file() and not stat.S_ISFIFO(path.stat().st_mode):
            path.unlink()
    assert not failures, f"{len(failures)} of {count} mutants:\n" + "\n".join(failures[:30])
    return tally


def test_mutants_are_loaded_or_refused_with_file_and_line(tmp_path, capsys):
    tally = _run(tmp_path, seed=12, count=300, capsys=capsys)
    # the generator must exercise both outcomes, mostly refusals
    assert tally["refused"] > 150, tally
    assert tally["loaded"] > 5, tally


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_many_mutants_are_loaded_or_refused_with_file_and_line(tmp_path, capsys, seed):
    tally = _run(tmp_path, seed=seed, count=800, capsys=capsys)
    assert tally["refused"] > 400, tally
