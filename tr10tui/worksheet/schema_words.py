"""msgspec's validation errors in the worksheet's words, with the exact key path.

msgspec says ``Expected `float`, got `str` - at `$.stage[1].count```; a person
should read ``stage[2].count: must be a number, not 'two'``.  :func:`convert`
checks data against a declared type and turns the first error into a
:class:`Problem`: the path as a tuple (0-based indices, for finding the line)
and the words, taken from the *declared* type at that path (msgspec's
``inspect`` type information), not from msgspec's message text, which is read
only for the kind of error and the path.

No textual, no rich: msgspec and the standard library.
"""

from __future__ import annotations

import functools
import re

import msgspec
from msgspec import inspect as mi

from tr10tui.records import record

__all__ = ["NO_DEFAULT", "Problem", "SchemaError", "child", "convert", "type_info", "value_at"]

#: What :func:`child` gives as the default of a key that has none.
NO_DEFAULT = object()


@record(frozen=True)
class Problem:
    """A refusal: the key path (0-based indices; () for the whole file) and the words."""

    path: tuple
    words: str

    @property
    def label(self) -> str | None:
        """The path as the messages write it: ``stage[2].count`` (1-based)."""
        if not self.path:
            return None
        out = ""
        for part in self.path:
            out += f"[{part + 1}]" if isinstance(part, int) else (f".{part}" if out else part)
        return out

    @property
    def message(self) -> str:
        """``label: words`` (or the words alone for the whole file)."""
        return f"{self.label}: {self.words}" if self.label else self.words


class SchemaError(ValueError):
    """A file's data does not fit the schema; ``problem`` says where and why."""

    def __init__(self, problem: Problem):
        super().__init__(problem.message)
        self.problem = problem


def convert(raw, kind, base: tuple = (), missing: dict | None = None):
    """``raw`` (plain data) as the declared type ``kind``.

    Parameters
    ----------
    raw : object
        Data as ``tomllib`` gives it, found at ``base`` in the file.
    kind : type
        A msgspec Struct or a type built of them (``list[FlightTable]``).
    base : tuple
        The path of ``raw`` in the file, put before every problem's path.
    missing : dict
        ``{(Struct class, field name): words}`` for a missing required key.

    Raises
    ------
    SchemaError
        For the first thing that does not fit, with its path and words.
    """
    try:
        return msgspec.convert(raw, kind)
    except msgspec.ValidationError as err:
        raise SchemaError(_explain(str(err), raw, kind, base, missing or {})) from None


_AT = re.compile(r"(?s)(?P<what>.*) - at `\$(?P<path>[\w.\[\]]*)`")
_PART = re.compile(r"\.(\w+)|\[(\d+)\]|\[\.\.\.\]")
_UNKNOWN = re.compile(r"(?s)Object contains unknown field `(?P<key>.*)`")
_REQUIRED = re.compile(r"(?s)Object missing required field `(?P<key>.*)`")
_TYPE = re.compile(r"Expected `|Invalid enum value|Number out of range")
_TOO_LONG = re.compile(r"Expected `str` of length <= (?P<limit>[0-9]+)")


def _explain(text: str, raw, kind, base: tuple, missing: dict) -> Problem:
    """A msgspec ValidationError's text, as a Problem in the worksheet's words."""
    found = _AT.fullmatch(text)
    what, rel = (found["what"], _parse_path(found["path"])) if found else (text, ())
    path = (*base, *rel)
    info = type_info(kind)
    for part in rel:
        info, _ = child(info, part)
    if m := _UNKNOWN.fullmatch(what):
        return Problem((*path, m["key"]), f"unknown key; {_takes(info, path)}")
    if m := _REQUIRED.fullmatch(what):
        cls = getattr(info, "cls", None)
        words = missing.get((_declaring(cls, m["key"]), m["key"]), f"the key {m['key']} is missing")
        return Problem(path, words)
    if (m := _TOO_LONG.fullmatch(what)) and isinstance(value := value_at(raw, rel), str):
        return Problem(path, f"is longer than {int(m['limit']):,} characters "
                             f"(it has {len(value):,})")
    if _TYPE.match(what) and info is not None:
        return Problem(path, f"must be {_words(info, path)}, not {_shown(value_at(raw, rel))}")
    return Problem(path, what)  # a __post_init__'s own words


def _parse_path(text: str) -> tuple:
    return tuple(m[1] if m[1] else (int(m[2]) if m[2] else "...") for m in _PART.finditer(text))


@functools.cache
def type_info(kind) -> mi.Type:
    """msgspec's type information of ``kind`` (cached)."""
    return mi.type_info(kind)


def _members(info) -> list:
    return [t for t in info.types if not isinstance(t, mi.NoneType)] \
        if isinstance(info, mi.UnionType) else [info]


def child(info, part):
    """(type info, default) of the child ``part`` of a value of type ``info``."""
    for member in _members(info):
        if isinstance(member, mi.StructType) and isinstance(part, str):
            for f in member.fields:
                if f.name == part:
                    return f.type, _default(f)
        elif isinstance(member, mi.ListType) and isinstance(part, int):
            return member.item_type, NO_DEFAULT
        elif isinstance(member, mi.TupleType) and isinstance(part, int) \
                and part < len(member.item_types):
            return member.item_types[part], NO_DEFAULT
        elif isinstance(member, mi.DictType):
            return member.value_type, NO_DEFAULT
    return None, NO_DEFAULT


def _default(field: mi.Field):
    if field.default is not msgspec.NODEFAULT:
        return field.default
    if field.default_factory is not msgspec.NODEFAULT:  # a table: as the data it stands for
        made = msgspec.structs.asdict(field.default_factory())
        return {k: v for k, v in made.items() if v is not None}
    return NO_DEFAULT


def _declaring(cls, name: str):
    """The class of the MRO that declares field ``name`` (FileHeader for format)."""
    for klass in getattr(cls, "__mro__", ()):
        if name in getattr(klass, "__annotations__", {}):
            return klass
    return cls


def _table_name(path: tuple) -> str:
    return ".".join(p for p in path if isinstance(p, str))


def _takes(info, path: tuple) -> str:
    names = [f.name for m in _members(info) if isinstance(m, mi.StructType) for f in m.fields]
    if not path:
        return "a worksheet has " + ", ".join(sorted(set(names) - {"results"}))
    return f"[{_table_name(path)}] takes " + ", ".join(names)


_COUNTS = {2: "two", 3: "three"}


def _words(info, path: tuple) -> str:
    """What a value of type ``info`` is, in words: "a number", "a table ([site])"."""
    words = []
    for m in _members(info):
        if isinstance(m, mi.FloatType):
            words.append("a number")
        elif isinstance(m, mi.IntType):
            words.append("a whole number")
        elif isinstance(m, mi.StrType):
            words.append("text in quotes")
        elif isinstance(m, mi.BoolType):
            words.append("true or false")
        elif isinstance(m, mi.LiteralType):
            words.append(" or ".join(f'"{v}"' for v in m.values))
        elif isinstance(m, (mi.StructType, mi.DictType)):
            words.append(f"a table ([{_table_name(path)}])")
        elif isinstance(m, mi.ListType) and isinstance(m.item_type, mi.StructType):
            words.append(f"an array of tables ([[{_table_name(path)}]])")
        elif isinstance(m, mi.TupleType):
            inner = {_words(t, path) for t in m.item_types}
            kind = "numbers" if inner == {"a number"} else "values"
            words.append(f"a list of {_COUNTS.get(len(m.item_types), len(m.item_types))} {kind}")
        else:
            words.append("a list" if isinstance(m, mi.ListType) else "a value")
    if "a whole number" in words and "a number" in words:
        words.remove("a whole number")
    return " or ".join(dict.fromkeys(words))


def value_at(raw, path: tuple, missing=None):
    """What plain data ``raw`` holds at key ``path`` (0-based indices), or ``missing``."""
    value = raw
    for part in path:
        try:
            value = value[part]
        except (KeyError, IndexError, TypeError):
            return missing
    return value


def _shown(value, limit: int = 60) -> str:
    """``repr(value)`` cut to one short line (a huge int is not printed)."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**limit:
        return "a very large number"
    try:
        text = repr(value)
    except ValueError:  # CPython's int-to-str digit limit
        return "a very large number"
    return text if len(text) <= limit else text[:limit - 3] + "..."
