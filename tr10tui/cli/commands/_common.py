"""Shared by the study commands (not a command itself: the name starts with ``_``).

A study command reads a worksheet file, merges its saved settings with the
command line (:func:`settings_for`), runs one study of :mod:`tr10tui.studies`
and prints its result: a table (the rows defined in :mod:`tr10tui.studies.tables`)
or, with ``--json``, the result's ``to_json()``.  Every error names the file
(:func:`file_errors`), and a setting's error names where it came from, the
option or the file's table and key (:func:`setting_errors`).

What a study command prints goes through :func:`say`: every line with its
control characters made visible (:func:`tr10tui.textsafe.visible`), so that a
title, a designation or a note from a file can neither split a line nor send
an escape to the terminal; a title is cut to :data:`TITLE_CHARS` characters
first (:func:`title`).  Bounds on the work: at most :data:`MAX_ROWS` table rows,
at most :data:`MAX_FLIGHTS` flights read (:func:`read_flights`).
"""

import argparse
import contextlib
import json
import math
import re
from pathlib import Path

from tr10tui.cli.options import add_worksheet_file
from tr10tui.cli.output import prose
from tr10tui.errors import InputError
from tr10tui.studies.limits import MAX_FLIGHTS, MAX_POINTS
from tr10tui.studies.settings import settings
from tr10tui.studies.tables import title_text
from tr10tui.textsafe import visible
from tr10tui.worksheet import load
from tr10tui.worksheet.where import in_file

#: Most rows a command computes for a table (temperatures, payloads): a sweep's most.
MAX_ROWS = MAX_POINTS


def say(*parts, wrap: bool = False) -> None:
    """Print one line of a study's output, control characters made visible; a sentence
    (``wrap=True``) wraps to the terminal when there is one and never when piped
    (:func:`tr10tui.cli.output.prose`), a table row never wraps.

    The line is the parts joined by nothing; a title in it should already be
    cut (:func:`title`), so the work is bounded by what is shown.
    """
    line = visible("".join(str(p) for p in parts), limit=None)
    if wrap:
        prose(line)
    else:
        print(line)


def title(text) -> str:
    """A rocket's title as a heading shows it (:func:`tr10tui.studies.tables.title_text`)."""
    return title_text(text)


def read_flights(ws) -> list:
    """The worksheet's ``[[flights]]``, refused unread when there are more than :data:`MAX_FLIGHTS`.

    Raises
    ------
    tr10tui.errors.InputError
        ``"[[flights]]: 5,000 flights: a study reads at most 1,000"``, or what
        :func:`tr10tui.studies.flights.flights_from_table` says of a flight.
    """
    from tr10tui.studies.flights import flights_from_table

    raw = ws.extra.get("flights")
    if isinstance(raw, list) and len(raw) > MAX_FLIGHTS:
        raise InputError(f"[[flights]]: {len(raw):,} flights: a study reads at most "
                         f"{MAX_FLIGHTS:,}", "flights")
    return flights_from_table(raw)


def add_file(parser) -> None:
    """The worksheet FILE and ``--motor-dir`` (:func:`tr10tui.cli.options.add_worksheet_file`)."""
    add_worksheet_file(parser)


def add_json(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")


@contextlib.contextmanager
def file_errors(path, title: str | None = None):
    """Re-raise an InputError of the block as one naming the worksheet file first.

    A worksheet file error already names its file (and line) and passes as it
    is; the rocket's ``title`` is taken off the front of a message that starts
    with it (a worksheet is named by its file, not its title).
    """
    try:
        yield
    except InputError as err:
        message = str(err)
        if title and message.startswith(f"{title}: "):
            message = message[len(title) + 2:]
        raise InputError(in_file(path, message), err.field) from None


def load_rocket(path, *, need_motor=True):
    """(path, worksheet, StudyRocket) of a worksheet file; an error names the file."""
    from tr10tui.studies.rocket import study_rocket

    path = Path(path)
    ws = load(path)  # a WorksheetFileError names the file and line itself
    with file_errors(path, ws.title):
        return path, ws, study_rocket(ws, base_dir=path.parent, need_motor=need_motor)


@contextlib.contextmanager
def setting_errors(args, saved: dict, keys: dict, table: str):
    """Name where a refused setting came from: ``--rod-ft: ...`` or ``[studies.rank_motors] rod_ft: ...``.

    For each ``{setting key: (argument name, default)}`` of :func:`merged`: an
    InputError of the block whose ``field`` is the setting key gets the option
    (when the command line gave the value) or the file's table and key (when
    the worksheet did) put in front.  ``table`` is ``"studies.rank_motors"``.
    """
    try:
        yield
    except InputError as err:
        if err.field not in keys:
            raise
        argument = keys[err.field][0]
        if getattr(args, argument, None) is not None:
            where = "--" + argument.replace("_", "-")
        elif err.field in saved:
            where = f"[{table}] {err.field}"
        else:
            raise
        raise InputError(f"{where}: {err}", err.field) from None


def merged(args, saved: dict, keys: dict) -> dict:
    """For each ``{setting key: (argument name, default)}``: the command line's value, else
    the one ``saved`` in the worksheet, else the default."""
    out = {}
    for key, (argument, default) in keys.items():
        value = getattr(args, argument)
        out[key] = saved.get(key, default) if value is None else value
    return out


def settings_for(args, ws, table: str, name: str, keys: dict) -> dict:
    """The settings of a study run: :func:`merged` over the worksheet's ``[table.name]``.

    Parameters
    ----------
    args : argparse.Namespace
        The command line (an option left out is None).
    ws : tr10tui.worksheet.Worksheet
    table, name : str
        The saved settings' table, e.g. ``("studies", "rank_motors")``.
    keys : dict
        ``{setting key: (argument name, default)}``.

    Raises
    ------
    tr10tui.errors.InputError
        For a saved table of the wrong shape (naming ``table.name.key``).
    """
    return merged(args, settings(ws, table, name), keys)


def print_json(data, *, readable: bool = False) -> None:
    """One JSON object on stdout; NaN is never printed (it is not JSON).

    ``readable``: letters beyond ASCII as they are ("·", "ø"), not as \\u escapes; the
    controls JSON leaves raw there (DEL, C1 such as U+009B, a terminal's CSI, and the
    line and paragraph separators) are escaped all the same, so no name from a file can
    reach a terminal as a control.
    """
    text = json.dumps(data, indent=2, allow_nan=False, ensure_ascii=not readable)
    print(_RAW_CONTROLS.sub(lambda m: f"\\u{ord(m.group()):04x}", text))


#: What json.dumps(ensure_ascii=False) leaves raw that a terminal may act on.
_RAW_CONTROLS = re.compile("[\x7f-\x9f\u2028\u2029]")


def number(text: str) -> float:
    """argparse type: a finite number (a bad one is argparse's usage error, exit 2)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def whole(text: str) -> int:
    """argparse type: a whole number."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
