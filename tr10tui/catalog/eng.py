"""Reading RASP ``.eng`` thrust-curve files (numpy only).

The format (ThrustCurve.org "RASP File Format"; the column notes of the 1990
RASP database):

* Lines whose first non-blank character is ``;`` are comments; blank lines are
  skipped.  Text after a ``;`` on a header or data line is a comment too.
* Each motor starts with a header of seven whitespace-separated fields::

      designation  diameter_mm  length_mm  delays  propellant_kg  total_kg  maker

  ``delays`` is a dash-separated list of whole seconds (``3-5-7``, ``0`` for a
  booster, odd ones such as ``3-100`` are kept as written) or ``P`` for a
  plugged motor (no ejection charge).
* Then ``time_s thrust_N`` pairs.  A (0, 0) start is implied and not written;
  the last pair has thrust 0 and its time is the burn time.  A zero thrust
  anywhere before the last point is an error.
* Several motors may follow one another in a file.

Tolerated because real published files do it: CRLF line endings, trailing
spaces, tabs and runs of spaces, float artefacts (``0.012480000000000002``), a
first point at t = 0 with a non-zero thrust (a step start, as in the US Rockets
entries of the 1990 database), a point repeating the previous point's time (a
vertical step, e.g. an instant cut-off ``2.28 12029.46`` / ``2.28 0``), and an
explicitly written ``0 0`` first point (it is the implied start and is dropped).
Times that go backwards are refused.

A file that breaks the format, or the limits of :mod:`.motor_limits` (thrust, time,
masses, points, names, size), raises :class:`EngFormatError` naming the file, line and reason.
"""

from __future__ import annotations

import functools
import os
import re

import numpy as np

from tr10tui.catalog.designations import impulse_class
from tr10tui.catalog.motor_limits import (
    MAX_DELAY_S,
    MAX_DIAMETER_MM,
    MAX_LENGTH_MM,
    MAX_MASS_KG,
    MAX_MOTOR_FILE_BYTES,
    MAX_POINTS,
    MAX_THRUST_N,
    MAX_TIME_S,
    MIN_BURN_S,
    MIN_IMPULSE_NS,
    name_problem,
    read_regular_bytes,
)
from tr10tui.errors import CatalogError, WorksheetFileError
from tr10tui.records import record
from tr10tui.textsafe import visible
from tr10tui.units import N_PER_LBF as LBF_N
from tr10tui.units import OZ_PER_KG, OZF_PER_N

__all__ = ["EngFileError", "EngFormatError", "EngMotor", "LBF_N", "OZF_PER_N", "decode_text",
           "find_motor", "impulse_class", "parse_eng", "read_eng"]

_HEADER_FIELDS = (
    "designation, diameter (mm), length (mm), delays, propellant (kg), total (kg), maker"
)

# A plain decimal number; float() alone would also take "nan", "inf" and "1_0".
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")


class EngFileError(WorksheetFileError):
    """An ``.eng`` file cannot be read (missing, unreadable, or malformed)."""

    def __init__(self, source: str, reason: str, line: int | None = None):
        shown = visible(source, limit=400)  # a path as a hostile worksheet wrote it
        where = f"{shown}, line {line}" if line is not None else shown
        super().__init__(f"{where}: {reason}")
        self.source = str(source)
        self.line = line
        self.reason = reason


class EngFormatError(EngFileError):
    """The file's text breaks the RASP format; names the file, line and reason."""


class MotorNotFoundError(CatalogError):
    """:func:`find_motor` found no motor of that name (not an ambiguous one)."""


@record(frozen=True)
class EngMotor:
    """One motor of a RASP file, as written, with the figures derived from its curve.

    ``times_s`` and ``thrusts_n`` are the file's data points, the final
    zero-thrust point included and the implied (0, 0) start not included.
    """

    designation: str
    diameter_mm: float
    length_mm: float
    delays: tuple[int, ...]  #: ejection delays [s]; () when plugged
    plugged: bool  #: ``P`` in the delay field: no ejection charge
    propellant_kg: float
    total_kg: float  #: loaded motor
    manufacturer: str
    times_s: tuple[float, ...]
    thrusts_n: tuple[float, ...]
    source: str = "<string>"  #: the file (path as given) or "<string>"
    line: int = 0  #: line number of the header in ``source``

    # -- the curve ------------------------------------------------------------
    def curve_n(self):
        """(times [s], thrusts [N]) as numpy arrays *with* the implied (0, 0) first."""
        t = np.concatenate(([0.0], np.asarray(self.times_s, dtype=float)))
        f = np.concatenate(([0.0], np.asarray(self.thrusts_n, dtype=float)))
        return t, f

    @property
    def thrusts_oz(self) -> np.ndarray:
        """The data points' thrusts in ounces-force (without the implied start)."""
        return np.asarray(self.thrusts_n, dtype=float) * OZF_PER_N

    @property
    def point_count(self) -> int:
        """Number of data points written in the file (the final zero included)."""
        return len(self.times_s)

    @functools.cached_property  # the curve is fixed: work it out once
    def total_impulse_ns(self) -> float:
        """Total impulse [N·s]: trapezoids from the implied (0, 0) to the final zero."""
        t, f = self.curve_n()
        return float(np.sum(np.diff(t) * (f[1:] + f[:-1])) * 0.5)

    @property
    def burn_s(self) -> float:
        """Burn time [s]: the time of the final zero-thrust point."""
        return float(self.times_s[-1])

    @functools.cached_property  # the curve is fixed: work it out once
    def average_thrust_n(self) -> float:
        """Total impulse / burn time [N]."""
        return self.total_impulse_ns / self.burn_s

    @functools.cached_property  # the curve is fixed: work it out once
    def average_thrust_oz(self) -> float:
        return self.average_thrust_n * OZF_PER_N

    @property
    def peak_thrust_n(self) -> float:
        return float(max(self.thrusts_n))

    @property
    def peak_thrust_oz(self) -> float:
        return self.peak_thrust_n * OZF_PER_N

    @property
    def propellant_oz(self) -> float:
        return self.propellant_kg * OZ_PER_KG

    @property
    def weight_oz(self) -> float:
        """Loaded motor weight [oz]."""
        return self.total_kg * OZ_PER_KG

    @property
    def impulse_class(self) -> str:
        return impulse_class(self.total_impulse_ns)

    @property
    def delay_text(self) -> str:
        """The delays as RASP writes them: ``"3-5-7"``, ``"0"`` or ``"P"``."""
        if self.plugged and not self.delays:
            return "P"
        text = "-".join(str(d) for d in self.delays)
        return f"{text}-P" if self.plugged else text


# -- parsing ----------------------------------------------------------------------

_DELAY = re.compile(r"[0-9]{1,4}\Z")


def _quoted(text: str) -> str:
    """A field of the file as a message shows it: in quotes, made visible, cut short."""
    return f"'{visible(text, limit=24)}'"


class _Reader:
    """Reads fields; quotes one only on a line already shaped like the format's."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, line: int | None, reason: str):
        raise EngFormatError(self.source, reason, line)

    def number(self, text: str, what: str, line: int, quote: bool, maximum: float,
               unit: str) -> float:
        shown = f"{what} {_quoted(text)}" if quote else what
        if not _NUMBER.match(text):
            self.fail(line, f"{shown} is not a number")
        value = float(text)
        if value < 0:
            self.fail(line, f"{shown} is negative")
        if not value <= maximum:  # inf too
            self.fail(line, f"{shown} is more than {maximum:,g} {unit}, beyond what a motor "
                            f"file may hold (see tr10tui.catalog.motor_limits)")
        return value

    def delays(self, text: str, line: int, quote: bool):
        delays = []
        plugged = False
        for part in text.split("-"):
            if part.upper() == "P":
                plugged = True
            elif _DELAY.match(part) and int(part) <= MAX_DELAY_S:
                delays.append(int(part))
            elif part.isascii() and part.isdigit():
                self.fail(line, f"a delay is more than {MAX_DELAY_S} s")
            else:
                shown = f"delays {_quoted(text)}" if quote else "the delay field"
                self.fail(line, f"{shown} are not whole seconds separated by dashes (or P for "
                                "plugged)")
        return tuple(delays), plugged

    def header(self, fields: list[str], line: int) -> dict:
        if len(fields) != 7:
            self.fail(
                line,
                f"a motor header needs 7 fields ({_HEADER_FIELDS}); this line has {len(fields)}",
            )
        name, dia, length, delays, prop, total, maker = fields
        # A line whose numbers are mostly numbers is a RASP header with a slip in it; its
        # fields may be quoted.  Anything else may not be a motor file at all: never quoted.
        numbers = sum(1 for k in (1, 2, 4, 5) if _NUMBER.match(fields[k]))
        quote = numbers >= 3
        if numbers < 2:
            self.fail(line, "is not a RASP motor header: its diameter, length and masses "
                            f"must be numbers ({_HEADER_FIELDS})")
        for text, what in ((name, "designation"), (maker, "manufacturer")):
            problem = name_problem(text, what)
            if problem:
                self.fail(line, problem)
        diameter_mm = self.number(dia, "diameter", line, quote, MAX_DIAMETER_MM, "mm")
        length_mm = self.number(length, "length", line, quote, MAX_LENGTH_MM, "mm")
        delay_tuple, plugged = self.delays(delays, line, quote)
        propellant_kg = self.number(prop, "propellant mass", line, quote, MAX_MASS_KG, "kg")
        total_kg = self.number(total, "total mass", line, quote, MAX_MASS_KG, "kg")
        if propellant_kg > total_kg:
            self.fail(
                line,
                f"propellant mass {propellant_kg:g} kg is more than the loaded motor's total "
                f"mass {total_kg:g} kg",
            )
        return dict(
            designation=name,
            diameter_mm=diameter_mm,
            length_mm=length_mm,
            delays=delay_tuple,
            plugged=plugged,
            propellant_kg=propellant_kg,
            total_kg=total_kg,
            manufacturer=maker,
            source=self.source,
            line=line,
        )

    def point(self, fields: list[str], line: int) -> tuple[float, float]:
        """A data line's (time [s], thrust [N]); a field is quoted when the other is a number."""
        t_text, f_text = fields
        t = self.number(t_text, "time", line, bool(_NUMBER.match(f_text)), MAX_TIME_S, "s")
        f = self.number(f_text, "thrust", line, bool(_NUMBER.match(t_text)), MAX_THRUST_N, "N")
        return t, f

    def finished(self, header: dict, times: list, thrusts: list, line: int) -> EngMotor:
        """The motor of a curve that just reached its final zero, checked against the limits."""
        motor = EngMotor(times_s=tuple(times), thrusts_n=tuple(thrusts), **header)
        name = header["designation"]
        if motor.burn_s < MIN_BURN_S:
            self.fail(line, f"the curve of {name} ends at {motor.burn_s:.3g} s, a burn shorter "
                            f"than {MIN_BURN_S:g} s")
        if not motor.total_impulse_ns >= MIN_IMPULSE_NS:
            self.fail(line, f"the curve of {name} delivers {motor.total_impulse_ns:.3g} N·s, "
                            f"less than {MIN_IMPULSE_NS:g} N·s")
        return motor


def _is_pair(fields: list[str]) -> bool:
    return len(fields) == 2 and all(_NUMBER.match(f) for f in fields)


def parse_eng(text: str, source: str = "<string>") -> list[EngMotor]:
    """Parse the text of a RASP ``.eng`` file into its motors, in file order.

    ``source`` names the text in error messages (and in each motor's ``source``).
    Every motor is checked against the limits of :mod:`tr10tui.catalog.motor_limits`.

    Raises
    ------
    EngFormatError
        For any breach of the format or of the limits, naming ``source``, the
        line and the reason.
    """
    source = str(source)
    reader = _Reader(source)
    if len(text) > MAX_MOTOR_FILE_BYTES:
        reader.fail(None, f"is longer than the {MAX_MOTOR_FILE_BYTES:,}-character limit for a "
                          "motor file")
    if text.startswith("\ufeff"):
        text = text[1:]
    motors: list[EngMotor] = []
    header = None  # the open motor's header fields, while reading its points
    times: list[float] = []
    thrusts: list[float] = []
    last_zero = None  # (line, designation, time) of the last finished curve's final zero
    last_line = 0
    for number, raw in enumerate(text.split("\n"), start=1):
        content = raw.split(";", 1)[0].strip()
        if not content:
            continue
        fields = content.split()
        if header is None:
            if last_zero is not None and _is_pair(fields):
                zline, zname, ztime = last_zero
                reader.fail(
                    zline,
                    f"thrust is zero at {ztime:g} s before the end of the curve of {zname} "
                    f"(more points follow on line {number}); only the last point may be zero",
                )
            header = reader.header(fields, number)
            times, thrusts = [], []
            last_line = number
            continue
        if len(fields) != 2:
            name, hline = header["designation"], header["line"]
            if len(fields) == 7:
                if not times:
                    reader.fail(
                        hline,
                        f"the header of {name} has no data points (another header follows on "
                        f"line {number})",
                    )
                reader.fail(
                    last_line,
                    f"the curve of {name} (header on line {hline}) ends without a final "
                    f"zero-thrust point (a new header follows on line {number})",
                )
            reader.fail(
                number,
                f"a data line needs 2 fields, a time (s) and a thrust (N); this line has {len(fields)}",
            )
        t, f = reader.point(fields, number)
        last_line = number
        if not times and t == 0.0 and f == 0.0:
            continue  # the implied (0, 0) start, written out
        previous = times[-1] if times else 0.0
        if t < previous:
            reader.fail(
                number,
                f"time {t:g} s is earlier than the previous point's {previous:g} s; "
                "times must increase",
            )
        if len(times) >= MAX_POINTS:
            reader.fail(number, f"the curve of {header['designation']} has more than "
                                f"{MAX_POINTS:,} points")
        if f == 0.0:
            if t == 0.0:
                reader.fail(number, "the final zero-thrust point is at 0 s: the curve has no burn")
            times.append(t)
            thrusts.append(f)
            motors.append(reader.finished(header, times, thrusts, number))
            last_zero = (number, header["designation"], t)
            header = None
            continue
        times.append(t)
        thrusts.append(f)
    if header is not None:
        name, hline = header["designation"], header["line"]
        if not times:
            reader.fail(hline, f"the header of {name} has no data points")
        reader.fail(
            last_line,
            f"the curve of {name} (header on line {hline}) ends without a final zero-thrust point",
        )
    if not motors:
        reader.fail(None, "no motor found (the file holds only comments or blank lines)")
    return motors


def read_eng(path) -> list[EngMotor]:
    """Read a RASP ``.eng`` file and return its motors, in file order.

    Only a regular file of at most
    :data:`~tr10tui.catalog.motor_limits.MAX_MOTOR_FILE_BYTES` is read (see
    :func:`~tr10tui.catalog.motor_limits.read_regular_bytes`).

    Raises
    ------
    EngFileError
        The file is missing, not a regular file, too large or cannot be read.
    EngFormatError
        The file breaks the format (names the file, the line and the reason).
    """
    name = os.fspath(path)
    data = read_regular_bytes(name, MAX_MOTOR_FILE_BYTES, EngFileError, "an .eng file")
    return parse_eng(decode_text(data, name), source=name)


def decode_text(data: bytes, source: str) -> str:
    """The text of a RASP file's bytes: UTF-8, else Latin-1 (old files' comments); no NULs."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")  # comments in old files; the numbers are ASCII
    if "\0" in text:
        raise EngFormatError(source, "is not a text file (it holds NUL bytes)")
    return text


def _base(designation: str) -> str:
    """The designation without a trailing ``-delay`` (``C6-0`` → ``C6``)."""
    head, sep, tail = designation.rpartition("-")
    if sep and head and (tail.isdigit() or tail.upper() == "P"):
        return head
    return designation


def find_motor(motors, name: str, manufacturer: str | None = None) -> EngMotor:
    """The motor called ``name`` among ``motors`` (case-insensitive).

    Tried in turn, the first rule that matches anything wins:

    1. the designation as written (``"C6-0"``, ``"b4-4"``);
    2. the designation without a trailing delay: ``"C6"`` matches ``C6`` and ``C6-0``;
    3. a name with a delay, ``"C6-5"``, matches ``C6`` whose delay list holds 5.

    ``manufacturer`` (case-insensitive, as written in the file) narrows the search.

    Raises
    ------
    CatalogError
        When nothing matches (the message lists the designations there are), or
        when several motors match equally well (it lists them).
    """
    pool = list(motors)
    if manufacturer is not None:
        pool = [m for m in pool if m.manufacturer.lower() == manufacturer.strip().lower()]
    want = name.strip().lower()
    rules = [lambda m: m.designation.lower() == want, lambda m: _base(m.designation).lower() == want]
    head, sep, tail = want.rpartition("-")
    if sep and head and _DELAY.match(tail):
        rules.append(lambda m: _base(m.designation).lower() == head and int(tail) in m.delays)
    for rule in rules:
        found = [m for m in pool if rule(m)]
        if len(found) == 1:
            return found[0]
        if found:
            listing = _some(f"{m.designation} ({m.manufacturer}, line {m.line})" for m in found)
            raise CatalogError(f"motor {_quoted(name)} is ambiguous: {len(found)} motors match: "
                               f"{listing}; give the manufacturer too", field="motor")
    choices = _some(dict.fromkeys(m.designation for m in pool)) or "none"
    where = f" by {_quoted(manufacturer)}" if manufacturer is not None else ""
    raise MotorNotFoundError(f"no motor {_quoted(name)}{where}; the choices are: {choices}",
                             field="motor")


def _some(names, most: int = 40) -> str:
    """The first ``most`` of ``names``, comma-separated, and how many more there are."""
    names = list(names)
    more = f" and {len(names) - most} more" if len(names) > most else ""
    return ", ".join(names[:most]) + more
