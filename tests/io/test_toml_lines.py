"""The line map finds the line of every table and key of a TOML text."""

import tomllib

import pytest

from turborotor.io._toml_lines import LineMap

TEXT = """\
name = "x"  # a comment with [brackets] and = signs
[rotor]
material = "steel"
stations = { CB = 1, TB = 2 }

[[rotor.segments]]
length = "1 mm"

[[rotor.segments]]
length = "2 mm"   # second
outer_diameter = "3 mm"

[ring]
z0 = "1 mm"

[[films]]
name = "a # not a comment"
[films.coefficients]
speed = [
  1, 2,
  3,
]
kxx = [1, 2, 3]

[[films]]
name = "b"
a = 'rotor:1'
"""


@pytest.mark.parametrize(
    ("path", "line"),
    [
        (("name",), 1),
        (("rotor",), 2),
        (("rotor", "stations"), 4),
        (("rotor", "stations", "CB"), 4),  # inside an inline table: the key's line
        (("rotor", "segments", 0), 6),
        (("rotor", "segments", 0, "length"), 7),
        (("rotor", "segments", 1, "length"), 10),
        (("rotor", "segments", 1, "outer_diameter"), 11),
        (("rotor", "segments", 1, "inner_diameter"), 9),  # absent: its table's header
        (("ring", "z0"), 14),
        (("films", 0, "coefficients", "speed"), 19),
        (("films", 0, "coefficients", "speed", 2), 19),
        (("films", 0, "coefficients", "kxx"), 23),  # after a multi-line array
        (("films", 1, "name"), 26),
        (("films", 1, "a"), 27),
        (("missing",), None),
    ],
)
def test_line_of_each_path(path, line):
    tomllib.loads(TEXT)  # the scanner is only asked about valid TOML
    assert LineMap(TEXT).line(path) == line


def test_multiline_string_does_not_hide_keys():
    text = 'a = """\nb = 1\n[x]\n"""\nc = 2\n'
    lines = LineMap(text)
    assert tomllib.loads(text)["c"] == 2
    assert lines.line(("c",)) == 5
    assert lines.line(("b",)) is None
