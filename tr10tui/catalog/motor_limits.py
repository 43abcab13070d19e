"""What a thrust-curve file may hold, and how one is read off the disk (numpy-free).

One place for the limits both readers (:mod:`.eng` for RASP, :mod:`.rse` for
RockSim) enforce, so that a file either is refused in one line or gives finite
figures that every later calculation can use, in bounded time.

The plausibility limits, in words
---------------------------------
A motor file describes one or more model- or high-power-rocket motors.  The
largest motor in the 1990 RASP database (``tests/data/rasp_robnee.eng``), the
N9600, peaks at 12,224 N, burns 20 s at most and weighs 13.3 kg loaded; the
354 bundled thrustcurve.org files stay below 1,000 N and 10 s.  A file is
refused when any motor in it goes beyond these, each well above anything
flown:

* a thrust point of more than :data:`MAX_THRUST_N` (100,000 N);
* a time of more than :data:`MAX_TIME_S` (60 s), so a burn of at most 60 s;
* a burn (the final zero-thrust point's time) under :data:`MIN_BURN_S`
  (0.01 s), or a total impulse under :data:`MIN_IMPULSE_NS` (0.01 N·s: a
  thirtieth of the smallest class, 1/8A, which ends at 0.3125 N·s);
* a propellant or loaded mass of more than :data:`MAX_MASS_KG` (100 kg);
* a diameter of more than :data:`MAX_DIAMETER_MM` (1,000 mm) or a length of
  more than :data:`MAX_LENGTH_MM` (10,000 mm);
* more than :data:`MAX_POINTS` (10,000) data points in one motor's curve;
* an ejection delay of more than :data:`MAX_DELAY_S` (1,000 s: RockSim writes
  1000 for "no ejection charge");
* a designation or manufacturer longer than :data:`MAX_NAME_CHARS` (100)
  characters, or holding a character that is not printable (a control
  character, an escape, a bidirectional override);
* a file of more than :data:`MAX_MOTOR_FILE_BYTES` (1,000,000 bytes: the
  whole 1990 database is 110 kB), refused before it is read.

So a motor that is read has a total impulse of at most 6,000,000 N·s (class
W, inside the classes :func:`tr10tui.catalog.eng.impulse_class` names), an
average thrust of at most 100,000 N, and every figure finite.

Reading (:func:`read_regular_bytes`): only a regular file is read, never a
FIFO, device, socket or directory; the type and size are checked with
``os.stat`` before the file is opened, and again (``fstat``) on the open file,
which is opened non-blocking so that a FIFO swapped in between cannot hang;
at most ``limit + 1`` bytes are ever read.
"""

from __future__ import annotations

import os
import stat

__all__ = [
    "MAX_DELAY_S",
    "MAX_DIAMETER_MM",
    "MAX_LENGTH_MM",
    "MAX_MASS_KG",
    "MAX_MOTOR_FILE_BYTES",
    "MAX_NAME_CHARS",
    "MAX_PATH_CHARS",
    "MAX_POINTS",
    "MAX_THRUST_N",
    "MAX_TIME_S",
    "MIN_BURN_S",
    "MIN_IMPULSE_NS",
    "name_problem",
    "read_regular_bytes",
]

#: Larger motor files are refused unread [bytes].
MAX_MOTOR_FILE_BYTES = 1_000_000
#: Most thrust of any data point [N].
MAX_THRUST_N = 100_000.0
#: Latest time of any data point, hence the longest burn [s].
MAX_TIME_S = 60.0
#: Shortest burn: the final zero-thrust point's time [s].
MIN_BURN_S = 0.01
#: Least total impulse of a motor [N·s].
MIN_IMPULSE_NS = 0.01
#: Most propellant or loaded-motor mass [kg].
MAX_MASS_KG = 100.0
#: Widest motor [mm].
MAX_DIAMETER_MM = 1_000.0
#: Longest motor [mm].
MAX_LENGTH_MM = 10_000.0
#: Most data points in one motor's curve.
MAX_POINTS = 10_000
#: Longest ejection delay [s].
MAX_DELAY_S = 1_000
#: Longest designation or manufacturer [characters].
MAX_NAME_CHARS = 100
#: Longest path taken to a motor file (or any file a worksheet names) [characters]:
#: Linux's PATH_MAX, the longest path its system calls take.
MAX_PATH_CHARS = 4096


def name_problem(text: str, what: str) -> str | None:
    """Why ``text`` cannot be a motor's ``what`` (designation, manufacturer), or None.

    The reason never quotes ``text``: a name that is refused is not shown.
    """
    if len(text) > MAX_NAME_CHARS:
        return f"the {what} is {len(text):,} characters long, more than {MAX_NAME_CHARS}"
    for ch in text:
        if not ch.isprintable():
            return (f"the {what} holds a character that is not printable (U+{ord(ch):04X}: "
                    "a control character, escape or override); a motor's names are plain text")
    return None


def read_regular_bytes(path, limit: int, error, what: str = "a motor file",
                       follow: bool = True) -> bytes:
    """The bytes of ``path``, read only if it is a regular file of at most ``limit`` bytes.

    Parameters
    ----------
    path : path-like
    limit : int
        Most bytes [bytes].
    error : callable
        ``error(name, reason)`` builds the exception raised (e.g.
        :class:`~tr10tui.catalog.eng.EngFileError`).
    what : str
        What the file should be, in words, for the messages.
    follow : bool
        False: refuse a symbolic link as the last part of ``path`` when opening
        (``O_NOFOLLOW``), for a path already resolved and checked.

    Raises
    ------
    Exception
        ``error(...)``: missing, a directory, not a regular file, too large or
        unreadable (the reason in words; nothing of the file's content).
    """
    name = os.fspath(path)
    try:
        info = os.stat(name)
    except FileNotFoundError:
        raise error(name, "no such file") from None
    except (OSError, ValueError) as err:  # ValueError: a NUL in the name
        raise error(name, f"cannot be read ({_reason(err)})") from None
    _check_regular(name, info, limit, error, what)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
    if not follow:
        flags |= getattr(os, "O_NOFOLLOW", 0)
    try:
        fd = os.open(name, flags)
    except OSError as err:
        raise error(name, f"cannot be read ({_reason(err)})") from None
    try:
        with os.fdopen(fd, "rb") as handle:
            _check_regular(name, os.fstat(handle.fileno()), limit, error, what)
            data = handle.read(limit + 1)
    except OSError as err:
        raise error(name, f"cannot be read ({_reason(err)})") from None
    if len(data) > limit:
        raise error(name, f"is larger than the {limit:,}-byte limit for {what}")
    return data


def _reason(err: Exception) -> str:
    return getattr(err, "strerror", None) or type(err).__name__


def _check_regular(name: str, info: os.stat_result, limit: int, error, what: str) -> None:
    if stat.S_ISDIR(info.st_mode):
        raise error(name, f"is a directory, not {what}")
    if not stat.S_ISREG(info.st_mode):
        raise error(
            name, "is not a regular file (a FIFO, device or socket); only regular files are read"
        )
    if info.st_size > limit:
        raise error(
            name, f"is {info.st_size:,} bytes, larger than the {limit:,}-byte limit for {what}"
        )
