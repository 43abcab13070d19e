"""Where a worksheet's problem is: the line of its file that the value was read from.

The checks (:mod:`.checks`, :mod:`.plausible`) name a problem by its field, the
TOML path as a person reads it (``stage[2].thrust_oz``); they work on a
:class:`~tr10tui.worksheet.model.Worksheet` and know nothing of files.  A
worksheet loaded from a file keeps the text it was read from
(``Worksheet.source_text``), and :func:`field_line` finds the line of a field in
that text (:func:`tr10tui.worksheet.toml_text.key_lines`), so that a refusal
can name the file, the line and the field, like the loader's own refusals do::

    sheet.toml, line 24: stage[2].thrust_oz: stage 2: average thrust must be ...

A line is given only where it is where the value was read: the worksheet's
value of the field must still be the one the text gives there (or, for a key
the text leaves out, the schema's default, and then the line is its table's).
A worksheet built in memory has no text, and one edited since it was loaded (in
the workbook) may no longer match it: the field whose value changed, or every
field of a stage once stages were added or removed, gets no line.  No line is
never wrong; a wrong line would be.

:func:`problems_text` is the one place a list of problems becomes one line of
words; :func:`in_file` puts the file's name in front, ``path, line N: ...``
when the first problem has a line and ``path: ...`` otherwise.

Standard library and the worksheet's own modules only.
"""

from __future__ import annotations

import re
import tomllib

from tr10tui.worksheet import schema, toml_text
from tr10tui.worksheet.schema_words import value_at

__all__ = ["field_line", "file_problems", "in_file", "key_path", "problems_text"]

_FIELD = re.compile(r"(?P<name>[A-Za-z_][A-Za-z0-9_]*)(?:\[(?P<index>[0-9]{1,4})\])?")
_LINE_FIRST = re.compile(r"line [0-9]+: ")
#: The Worksheet attribute of each key of [site] (the model's names).
_SITE = {"altitude_ft": "site_altitude_ft", "temperature_f": "site_temperature_f",
         "rod_length_ft": "site_rod_length_ft"}
_MISSING = object()


def key_path(field: str) -> tuple | None:
    """The key path of a problem's field, as the schema and :mod:`.toml_text` write it.

    ``"stage[2].thrust_oz"`` → ``("stage", 1, "thrust_oz")`` (the index 0-based),
    ``"rocket.cd"`` → ``("rocket", "cd")``; None for a field that is no key path.
    """
    path: list = []
    for part in str(field).split("."):
        found = _FIELD.fullmatch(part)
        if found is None:
            return None
        path.append(found["name"])
        if found["index"] is not None:
            if int(found["index"]) < 1:
                return None
            path.append(int(found["index"]) - 1)
    return tuple(path)


def _value_of(ws, path: tuple):
    """The worksheet's value of the field at ``path``, or _MISSING for one it has no value for."""
    match path:
        case ("title",) | ("motor_data",):
            return getattr(ws, path[0], _MISSING)
        case ("rocket", str(key)) if key in ("body_tube", "diameter_in", "empty_weight_oz",
                                                "cd", "cda_in2"):
            return getattr(ws, key, _MISSING)
        case ("site", str(key)) if key in _SITE:
            return getattr(ws, _SITE[key], _MISSING)
        case ("stage", int(index), str(key)) if key in schema.StageTable.__struct_fields__:
            stages = list(getattr(ws, "stages", ()) or ())
            return getattr(stages[index], key, _MISSING) if index < len(stages) else _MISSING
    return _MISSING


def _same(a, b) -> bool:
    """The same value: equal numbers (1 and 1.0 alike; NaN and NaN), or equal other values."""
    numbers = [isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b)]
    if all(numbers):
        return a == b or (a != a and b != b)
    return not any(numbers) and type(a) is type(b) and a == b


class _Source:
    """A worksheet's source text, parsed once and only when a line is asked for."""

    def __init__(self, ws):
        self.ws = ws
        self.text = getattr(ws, "source_text", None)
        self._raw = None
        self._lines = None

    def line(self, field: str) -> int | None:
        if self.text is None:
            return None
        path = key_path(field)
        if path is None:
            return None
        current = _value_of(self.ws, path)
        if current is _MISSING:
            return None
        if self._raw is None:
            try:
                self._raw = tomllib.loads(self.text)
            except (tomllib.TOMLDecodeError, ValueError, RecursionError):
                self.text = None
                return None
            self._lines = toml_text.key_lines(self.text)
        stage_tables = value_at(self._raw, ("stage",), ())
        if path[0] == "stage" and len(stage_tables or ()) != len(self.ws.stages):
            return None  # stages added or removed since: indices no longer match the text
        read = value_at(self._raw, path, _MISSING)
        if read is _MISSING:  # left out: the schema's default, and the table's line
            default = schema.default_at(path)
            expected = None if default is schema.NO_DEFAULT else default
            if not _same(current, expected):
                return None
            return self._lines.get(path[:-1])
        return self._lines.get(path) if _same(current, read) else None


def field_line(ws, field: str) -> int | None:
    """The line (1-based) of ``ws``'s source text the value of ``field`` was read from.

    Parameters
    ----------
    ws : tr10tui.worksheet.Worksheet
    field : str
        A problem's field, ``"stage[2].thrust_oz"``.

    Returns
    -------
    int or None
        None for a worksheet with no source text, a field that is no input of
        the form, or a value that is no longer the one the text gives (see the
        module docstring).
    """
    return _Source(ws).line(field)


def problems_text(ws, problems) -> str:
    """Problems as one line: ``line 24: stage[2].thrust_oz: words; rocket.cd: words``.

    Parameters
    ----------
    ws : tr10tui.worksheet.Worksheet
        Where the problems were found (its source text gives the lines).
    problems : iterable
        :class:`tr10tui.worksheet.solution.Problem` (``.field``, ``.message``) or
        ``(field, words)`` pairs (:func:`tr10tui.worksheet.plausible.plausibility_problems`).
    """
    source = _Source(ws)
    parts = []
    for problem in problems:
        field, words = problem if isinstance(problem, tuple) else (problem.field, problem.message)
        line = source.line(field)
        parts.append(f"line {line}: {field}: {words}" if line else f"{field}: {words}")
    return "; ".join(parts)


def in_file(path, text: str) -> str:
    """``text`` (a refusal) naming the file ``path``: ``path, line 24: ...`` or ``path: ...``."""
    return f"{path}, {text}" if _LINE_FIRST.match(text) else f"{path}: {text}"


def file_problems(path, ws, problems) -> str:
    """The refusal of a worksheet file: :func:`problems_text` naming ``path`` (:func:`in_file`)."""
    return in_file(path, problems_text(ws, problems))
