"""Where in a TOML text each table and key is written, for error messages.

``tomllib`` returns plain dicts and forgets line numbers. This light scanner
walks the text once and records the line of every table header and every key,
under the same path that the reader uses (keys as strings, indices of arrays of
tables as integers). It reads only valid TOML (``tomllib`` has checked the
text first), so it need not diagnose anything: it only has to find lines.
"""

from __future__ import annotations

__all__ = ["LineMap"]

Path = tuple[str | int, ...]


def _strip_strings_and_comment(line: str, in_multiline: str | None) -> tuple[str, str | None]:
    """``line`` with string contents blanked and any comment removed.

    Blanking strings keeps brackets, ``=`` and ``#`` inside them from being read
    as syntax. ``in_multiline`` is the open triple quote carried over from the
    previous line, if any; the one still open at the end is returned.
    """
    out: list[str] = []
    i, n = 0, len(line)
    quote = in_multiline
    while i < n:
        if quote is not None:
            if line.startswith(quote, i):
                out.append('""')
                i += len(quote)
                quote = None
            else:
                i += 2 if line[i] == "\\" and quote[0] == '"' else 1
            continue
        char = line[i]
        if char == "#":
            break
        if char in "\"'":
            triple = char * 3
            quote = triple if line.startswith(triple, i) else char
            i += len(quote)
            continue
        out.append(char)
        i += 1
    if quote is not None and len(quote) == 1:
        quote = None  # a one-line string cannot stay open (the text is valid TOML)
    return "".join(out), quote


def _split_key(key: str) -> list[str]:
    """Dotted key parts, quotes removed (their contents were blanked: keep raw)."""
    return [part.strip().strip("\"'") for part in key.split(".") if part.strip()]


class LineMap:
    """Line numbers (1-based) of the tables and keys of a TOML text.

    Parameters
    ----------
    text : str
        A TOML document that ``tomllib`` accepts.
    """

    def __init__(self, text: str) -> None:
        self._lines: dict[Path, int] = {}
        self._counts: dict[Path, int] = {}
        self._scan(text)

    def _header(self, parts: list[str], is_array: bool) -> Path:
        resolved: list[str | int] = []
        for i, part in enumerate(parts):
            resolved.append(part)
            prefix = tuple(resolved)
            if i == len(parts) - 1 and is_array:
                self._counts[prefix] = self._counts.get(prefix, -1) + 1
                resolved.append(self._counts[prefix])
            elif prefix in self._counts:
                resolved.append(self._counts[prefix])
        return tuple(resolved)

    def _scan(self, text: str) -> None:
        raw_lines = text.splitlines()
        current: Path = ()
        depth = 0
        open_quote: str | None = None
        for number, raw in enumerate(raw_lines, start=1):
            was_in_string = open_quote is not None
            line, open_quote = _strip_strings_and_comment(raw, open_quote)
            if depth > 0 or was_in_string:
                depth += line.count("[") + line.count("{") - line.count("]") - line.count("}")
                continue
            stripped = line.strip()
            if not stripped:
                continue
            if stripped.startswith("[") and "=" not in stripped.split("]")[0]:
                is_array = stripped.startswith("[[")
                name = stripped.strip("[] \t").split("]")[0]
                current = self._header(_split_key(name), is_array)
                self._lines.setdefault(current, number)
                continue
            if "=" in stripped:
                key, value = stripped.split("=", 1)
                path = current + tuple(_split_key(key))
                self._lines.setdefault(path, number)
                depth = value.count("[") + value.count("{") - value.count("]") - value.count("}")

    def line(self, path: Path) -> int | None:
        """The line of ``path``, or of its nearest written parent; ``None`` if none.

        Parameters
        ----------
        path : tuple
            Keys (str) and array-of-tables indices (int), e.g.
            ``("rotor", "segments", 3, "outer_diameter")``.
        """
        path = tuple(path)
        while path:
            if path in self._lines:
                return self._lines[path]
            path = path[:-1]
        return None


def too_deep(text: str, limit: int) -> int | None:
    """The first line where brackets and braces nest deeper than ``limit``, or ``None``.

    Run before ``tomllib``, whose recursive descent would otherwise exhaust the
    stack on a pathological file; strings and comments are skipped.
    """
    depth = 0
    open_quote: str | None = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line, open_quote = _strip_strings_and_comment(raw, open_quote)
        for char in line:
            depth += 1 if char in "[{" else -1 if char in "]}" else 0
            if depth > limit:
                return number
    return None


class Locations:
    """Where each key of a merged ``extends`` chain is written: file and line.

    Parameters
    ----------
    files : list of (str, LineMap)
        The files of the chain, the variant first: a key written in several of them
        is found in the first (the one whose value the merge kept).
    """

    def __init__(self, files: list[tuple[str, LineMap]]) -> None:
        self.files = files

    def where(self, path: Path) -> tuple[str, int | None]:
        """The file and line of ``path``, or of its nearest written parent (line 1 of
        the variant for the top level, which no line declares)."""
        path = tuple(path)
        while path:
            for file, lines in self.files:
                if path in lines._lines:
                    return file, lines._lines[path]
            path = path[:-1]
        return self.files[0][0], 1

    def line(self, path: Path) -> int | None:
        """The line of ``path`` (in whichever file :meth:`where` names)."""
        return self.where(path)[1]
