"""The study file: a base model and its variants, read and checked before anything runs.

A study file (TOML) names a base model file and the cases to run on it; every
case changes named fields of the model, by their path in the model file and with
values written as the model file writes them (``docs/design/study.md``)::

    name = "inner clearance"
    base = "../tc_sfrb.toml"                 # relative to the study file
    stages = ["thd", "campbell", "unbalance"]  # default: what the base asks for

    [common]                                 # set on every case, the base included
    "bearing.speeds" = ["60 krpm", "240 krpm"]

    [[variants]]                             # one case, any number of fields
    name = "recommended"
    "bearing.ring_bore" = "6.012 mm"
    "bearing.lubricant.preset" = "10W40"

    [[sweeps]]                               # one case per value (one at a time)
    name = "ci"
    fields = ["bearing.ring_bore"]           # every field takes the value
    values = ["6.012 mm", "6.018 mm"]
    names = ["ci_6um", "ci_9um"]             # optional

    [[grids]]                                # full factorial over its axes
    name = "g"
    [grids.axes]
    "bearing.ring_bore" = ["6.012 mm", "6.018 mm"]
    "bearing.operating.supply_temperature" = ["110 degC", "130 degC"]

    [monte_carlo]                            # samples from distributions
    name = "mc"
    samples = 40
    seed = 20261220
    [monte_carlo.fields]
    "bearing.ring_bore" = { distribution = "uniform", low = "6.012 mm", high = "6.018 mm" }
    "ring.segments[0].inner_diameter" = { same_as = "bearing.ring_bore" }

The case ``base`` (the base with ``[common]``) is always run first, the others in
the order the file lists them. Every case's
model is built and read here, so an unknown field, a value of the wrong units, an
empty list of variants or values, or a value the model reader refuses stops the
study with a :class:`StudyError` naming the study file, the line, the case and
the field, before any case runs.
"""

from __future__ import annotations

import itertools
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from turborotor.io import ModelFileError, parse_model
from turborotor.io._extends import load_toml
from turborotor.io._toml_lines import LineMap
from turborotor.model import Turbocharger
from turborotor.pipeline import Stage, requested
from turborotor.study.fields import FieldError, check_value, lookup, overlay_text, parse_path
from turborotor.study.sampling import Distribution, draw

__all__ = ["BASE", "Case", "Study", "StudyError", "load_study", "parse_study"]

#: the name of the case that is the base model (with the study's common changes)
BASE = "base"
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")
_TOP = ("name", "description", "base", "stages", "common", "variants", "sweeps", "grids")
_TOP_ALL = (*_TOP, "monte_carlo")
#: what each stage needs in the model
_NEEDS = {
    Stage.THD: ("bearing", "a [bearing] section"),
    Stage.CALIBRATION: ("calibration", "[analysis.calibration]"),
    Stage.CAMPBELL: ("campbell", "[analysis.campbell]"),
    Stage.UNBALANCE: ("unbalance", "[analysis.unbalance]"),
    Stage.BALANCE: ("balance", "[analysis.balance]"),
    Stage.TRANSIENT: ("transient", "[analysis.transient]"),
    Stage.SPECTRA: ("transient", "[analysis.transient]"),
}


class StudyError(ValueError):
    """A study that cannot run, with where and why.

    Attributes
    ----------
    file, line, case, field, problem
        The study file, the line (or None), the case (or None), the field path
        (or the study key) and what is wrong.
    """

    def __init__(
        self, file: str, line: int | None, case: str | None, field: str, problem: str
    ) -> None:
        self.file, self.line, self.case, self.field, self.problem = file, line, case, field, problem
        where = f"{file}:{line}" if line is not None else file
        who = f"variant {case!r}: " if case is not None else ""
        super().__init__(f"{where}: {who}{field}: {problem}")


@dataclass(frozen=True, slots=True, kw_only=True)
class Case:
    """One model of a study.

    Attributes
    ----------
    name : str
        The case's name (``base`` for the base model).
    group : str
        ``base``, ``variants``, or the name of its sweep, grid or Monte Carlo set.
    changes : tuple of (str, object)
        The fields it changes against the base file (``[common]`` included) and
        their values, as written in the study file.
    text : str
        Its model file (it ``extends`` the base file).
    model : Turbocharger
        That file, read.
    """

    name: str
    group: str
    changes: tuple[tuple[str, Any], ...]
    text: str
    model: Turbocharger


@dataclass(frozen=True, slots=True, kw_only=True)
class Study:
    """A checked study: its cases in the order they are listed, ``base`` first.

    Attributes
    ----------
    monte_carlo : str or None
        The group name of the Monte Carlo cases, if any; ``seed`` their seed.
    """

    name: str
    description: str
    path: str
    text: str
    base: str
    stages: tuple[Stage, ...]
    cases: tuple[Case, ...]
    monte_carlo: str | None = None
    seed: int | None = None

    def fields(self) -> list[str]:
        """Every field some case changes, in the order first written."""
        seen: dict[str, None] = {}
        for case in self.cases:
            for field, _ in case.changes:
                seen.setdefault(field, None)
        return list(seen)

    def case(self, name: str) -> Case:
        """The case called ``name``."""
        for c in self.cases:
            if c.name == name:
                return c
        raise KeyError(name)


class _Reader:
    """The study file being read: its tables, lines, and the base model's tables."""

    def __init__(self, text: str, path: str) -> None:
        self.path, self.text = path, text
        try:
            self.data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            match = re.search(r"line (\d+)", str(exc))
            line = int(match.group(1)) if match else None
            raise StudyError(path, line, None, "(syntax)", f"not valid TOML: {exc}") from None
        self.lines = LineMap(text)
        self.raw_lines = text.splitlines()

    def fail(self, table: tuple, key: str | None, problem: str, case: str | None = None):
        raise StudyError(self.path, self.line(table, key), case, key or _dotted(table), problem)

    def line(self, table: tuple, key: str | None = None) -> int | None:
        """The line of ``key`` in ``table`` (quoted field paths found by scanning)."""
        start = self.lines.line(table) if table else 1
        if key is None:
            return start
        found = self.lines.line((*table, key))
        if found is not None and found != start:
            return found
        pattern = re.compile(rf"""^\s*(["']?){re.escape(key)}\1\s*=""")
        for number in range(start or 1, len(self.raw_lines) + 1):
            if pattern.match(self.raw_lines[number - 1]):
                return number
        return start


def _dotted(table: tuple) -> str:
    return ".".join(str(p) for p in table) or "(top level)"


def _changes(reader: _Reader, table: tuple, data: dict, skip: tuple[str, ...], case: str) -> dict:
    out = {}
    for key, value in data.items():
        if key in skip:
            continue
        out[key] = (value, reader.line(table, key))
    return out


class _Builder:
    """Turns a case's changes into its model, refusing bad fields at their line."""

    def __init__(self, reader: _Reader, base_path: Path) -> None:
        self.reader, self.base_path = reader, base_path
        try:
            text = base_path.read_text(encoding="utf-8")
        except OSError as exc:
            reader.fail((), "base", f"cannot read the base model file {base_path}: {exc}")
        try:
            self.base_data = load_toml(text, str(base_path)).data
        except ModelFileError as exc:
            reader.fail((), "base", f"the base model file is not valid: {exc}")
        study = Path(reader.path)
        self.stem = study.parent / study.stem

    def check(self, case: str, field: str, value: Any, line: int | None) -> None:
        try:
            path = parse_path(field)
            check_value(lookup(self.base_data, path), value)
        except FieldError as exc:
            raise StudyError(self.reader.path, line, case, field, str(exc)) from None

    def build(self, name: str, group: str, changes: dict[str, tuple[Any, int | None]]) -> Case:
        for field, (value, line) in changes.items():
            self.check(name, field, value, line)
        written = {parse_path(f): v for f, (v, _) in changes.items()}
        text = overlay_text(
            str(self.base_path), written, f"case {name!r} of the study {self.reader.path}"
        )
        try:
            model = parse_model(text, path=f"{self.stem}.{name}.toml")
        except ModelFileError as exc:
            field = next((f for f in changes if exc.field.startswith(f)), None)
            line = changes[field][1] if field else None
            raise StudyError(
                self.reader.path, line, name, field or exc.field, exc.problem
            ) from None
        return Case(
            name=name,
            group=group,
            changes=tuple((f, v) for f, (v, _) in changes.items()),
            text=text,
            model=model,
        )


def _list(reader: _Reader, table: tuple, key: str, value: Any, what: str, case=None) -> list:
    if not isinstance(value, list):
        reader.fail(table, key, f"expected an array of {what}, got {value!r}", case)
    if not value:
        reader.fail(table, key, f"the array of {what} is empty: give at least one", case)
    return value


def _name(reader: _Reader, table: tuple, value: Any, taken: set[str]) -> str:
    if not isinstance(value, str) or _NAME.fullmatch(value) is None:
        reader.fail(table, "name", f"a case name is letters, digits, '_' and '-', got {value!r}")
    if value in taken:
        reader.fail(table, "name", f"the name {value!r} is used twice", value)
    taken.add(value)
    return value


def _variants(reader: _Reader, build: _Builder, common: dict, taken: set[str]) -> list:
    out = []
    entries = reader.data.get("variants", [])
    if "variants" in reader.data:
        _list(reader, (), "variants", entries, "variant tables")
    for i, entry in enumerate(entries):
        table = ("variants", i)
        name = _name(reader, table, entry.get("name"), taken)
        changes = _changes(reader, table, entry, ("name",), name)
        if not changes:
            reader.fail(table, "name", "the variant changes no field", name)
        out.append((reader.line(table), build.build(name, "variants", {**common, **changes})))
    return out


def _sweeps(reader: _Reader, build: _Builder, common: dict, taken: set[str]) -> list:
    out = []
    for i, entry in enumerate(reader.data.get("sweeps", [])):
        table = ("sweeps", i)
        unknown = sorted(set(entry) - {"name", "fields", "field", "values", "names"})
        if unknown:
            reader.fail(table, unknown[0], "unknown key (name, fields, values, names)")
        group = entry.get("name")
        fields = entry.get("fields", [entry["field"]] if "field" in entry else None)
        fields = _list(reader, table, "fields", fields, "field paths", group)
        values = _list(reader, table, "values", entry.get("values"), "values", group)
        names = entry.get("names", [f"{group}_{k}" for k in range(len(values))])
        if not isinstance(names, list) or len(names) != len(values):
            reader.fail(table, "names", f"give one name per value ({len(values)})", group)
        for value, name in zip(values, names, strict=True):
            _name(reader, table, name, taken)
            line = reader.line(table, "values")
            changes = dict.fromkeys(fields, (value, line))
            out.append((reader.line(table), build.build(name, str(group), {**common, **changes})))
    return out


def _grids(reader: _Reader, build: _Builder, common: dict, taken: set[str]) -> list:
    out = []
    for i, entry in enumerate(reader.data.get("grids", [])):
        table = ("grids", i)
        group = entry.get("name")
        axes = entry.get("axes")
        if not isinstance(axes, dict) or not axes:
            reader.fail(table, "axes", "a grid needs [grids.axes] with field = [values]", group)
        columns = []
        for field, values in axes.items():
            line = reader.line((*table, "axes"), field)
            _list(reader, (*table, "axes"), field, values, "values", group)
            columns.append([(field, v, line) for v in values])
        for k, combination in enumerate(itertools.product(*columns)):
            name = _name(reader, table, f"{group}_{k:03d}", taken)
            changes = {f: (v, line) for f, v, line in combination}
            out.append((reader.line(table), build.build(name, str(group), {**common, **changes})))
    return out


def _monte_carlo(reader: _Reader, build: _Builder, common: dict, taken: set[str]):
    entry = reader.data.get("monte_carlo")
    if entry is None:
        return [], None, None
    table = ("monte_carlo",)
    group = entry.get("name", "mc")
    samples, seed = entry.get("samples"), entry.get("seed")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
        reader.fail(table, "samples", f"expected an integer of at least 2, got {samples!r}", group)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        reader.fail(table, "seed", f"expected a non-negative integer seed, got {seed!r}", group)
    fields = entry.get("fields")
    if not isinstance(fields, dict) or not fields:
        reader.fail(table, "fields", "give [monte_carlo.fields] with field = {distribution}")
    distributions, tied, lines = {}, {}, {}
    for field, spec in fields.items():
        lines[field] = reader.line((*table, "fields"), field)
        if isinstance(spec, dict) and set(spec) == {"same_as"}:
            if spec["same_as"] not in distributions:
                reader.fail((*table, "fields"), field,
                            "same_as names a field sampled above it", group)  # fmt: skip
            tied[field] = spec["same_as"]
            continue
        try:
            distributions[field] = Distribution.read(spec)
        except FieldError as exc:
            raise StudyError(reader.path, lines[field], group, field, str(exc)) from None
        build.check(group, field, distributions[field].template(), lines[field])
    drawn = draw(distributions, samples, seed)
    out = []
    for k in range(samples):
        name = _name(reader, table, f"{group}_{k:03d}", taken)
        changes = {f: (d.written(float(drawn[f][k])), lines[f]) for f, d in distributions.items()}
        changes.update({f: (changes[other][0], lines[f]) for f, other in tied.items()})
        out.append((reader.line(table), build.build(name, str(group), {**common, **changes})))
    return out, str(group), seed


def _stages(reader: _Reader, base: Turbocharger) -> tuple[Stage, ...]:
    names = reader.data.get("stages")
    if names is None:
        return requested(base)
    _list(reader, (), "stages", names, "stage names")
    chosen = set()
    for name in names:
        try:
            chosen.add(Stage(name))
        except ValueError:
            known = ", ".join(s.value for s in Stage)
            reader.fail((), "stages", f"unknown stage {name!r} (known: {known})")
    if Stage.SPECTRA in chosen:
        chosen.add(Stage.TRANSIENT)
    return tuple(s for s in Stage if s in chosen)


def _check_stages(reader: _Reader, study_stages: tuple[Stage, ...], cases: list[Case]) -> None:
    for case in cases:
        for stage in study_stages:
            attr, what = _NEEDS.get(stage, (None, ""))
            if attr is None:
                continue
            holder = case.model if attr == "bearing" else case.model.analysis
            if getattr(holder, attr) is None:
                reader.fail(
                    (), "stages", f"stage {stage.value!r} needs {what} in the model", case.name
                )


def parse_study(text: str, *, path: str = "<string>") -> Study:
    """Read and check the study of TOML ``text``; ``path`` locates it and its base.

    Raises
    ------
    StudyError
        Naming the file, line, case and field of the first problem.
    """
    reader = _Reader(text, path)
    for key in reader.data:
        if key not in _TOP_ALL:
            reader.fail((), key, f"unknown key (known: {', '.join(_TOP_ALL)})")
    base_name = reader.data.get("base")
    if not isinstance(base_name, str):
        reader.fail((), "base", f"give the base model file (base = 'tc.toml'), got {base_name!r}")
    build = _Builder(reader, (Path(path).parent / base_name).resolve())
    common_data = reader.data.get("common", {})
    if not isinstance(common_data, dict):
        reader.fail((), "common", "expected a table [common] of field = value")
    common = _changes(reader, ("common",), common_data, (), BASE)
    taken = {BASE}
    base = build.build(BASE, BASE, common)
    listed = _variants(reader, build, common, taken)
    listed += _sweeps(reader, build, common, taken)
    listed += _grids(reader, build, common, taken)
    mc, group, seed = _monte_carlo(reader, build, common, taken)
    listed += mc
    # in the order the study file lists them (a stable sort keeps each set's order)
    cases = [base] + [case for _, case in sorted(listed, key=lambda item: item[0] or 0)]
    if len(cases) == 1:
        reader.fail(
            (),
            "variants",
            "the study has no variants: add [[variants]], [[sweeps]], [[grids]] or [monte_carlo]",
        )
    stages = _stages(reader, base.model)
    _check_stages(reader, stages, cases)
    name = reader.data.get("name", Path(path).stem)
    return Study(
        name=str(name),
        description=str(reader.data.get("description", "")),
        path=path,
        text=text,
        base=str(build.base_path),
        stages=stages,
        cases=tuple(cases),
        monte_carlo=group,
        seed=seed,
    )


def load_study(path: str | Path) -> Study:
    """Read and check the study file at ``path`` (:func:`parse_study`)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise StudyError(str(path), None, None, "(file)", f"cannot read the file: {exc}") from None
    return parse_study(text, path=str(path))
