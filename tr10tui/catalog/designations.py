"""Model rocket motor designations: ``"A8-3"``, ``"1/4A3-3T"``, ``"E15-4W"``, ``"137-G58-WH-13A"``.

Pure Python (no numpy): the bundled motor library resolves names with this module
while reading only its index.

What a designation says (NAR Standard Motor Codes; NFPA 1122 §4.19 as printed on
Estes and AeroTech motors; the Cesaroni "Pro" series codes):

* an **impulse class**: ``1/8A``, ``1/4A``, ``1/2A``, then ``A`` to ``Z``, each
  class holding twice the total impulse of the one before (see
  :data:`IMPULSE_CLASSES`);
* the **average thrust** in newtons, written right after the class: ``A8``,
  ``C6``, ``D2.3`` (AeroTech's ``C3.4``/``D2.3`` keep one decimal);
* optional **suffix** letters for the case or propellant: Estes writes ``T`` for
  its 13 mm "tiny" motors (``1/2A3T``, printed ``1/2A3-2T``: the letter after the
  delay), AeroTech a propellant letter (``E15W`` = White Lightning, printed
  ``E15-4W``), Cesaroni a propellant code after a dash (``G80-SK``);
* optional **delay**, after a dash, in whole seconds: ``C6-5``; ``-0`` is a
  booster (no delay, no ejection charge: it lights the next stage); ``-P`` is a
  *plugged* motor (no ejection charge at all); Cesaroni and AeroTech reloads
  print the longest setting of an adjustable delay with an ``A``: ``-13A``;
* Cesaroni prefixes the total impulse in N·s: ``137-G58-WH-13A`` or ``133G69``.

:func:`parse_designation` splits a designation into these parts
(:class:`Designation`); :func:`base_code` is a designation without its delay;
:func:`impulse_class` names the class of a total impulse; :func:`best_delay`
picks a motor's delay for a coast time; :func:`split_delays` reads the delay
lists of published thrust-curve files, whose odd codes (``100``, ``1000``) mean
"no ejection charge".
"""

from __future__ import annotations

import math
import re

from tr10tui.errors import CatalogError
from tr10tui.records import record

__all__ = [
    "IMPULSE_CLASSES",
    "NO_CHARGE_DELAY",
    "Designation",
    "DesignationError",
    "base_code",
    "best_delay",
    "class_bounds",
    "code_of",
    "delay_in",
    "impulse_class",
    "parse_designation",
    "split_delays",
    "with_delay",
]


class DesignationError(CatalogError):
    """A text that is not a motor designation (or a delay that cannot be chosen)."""

    def __init__(self, message: str):
        super().__init__(message, field="motor")


# -- impulse classes ---------------------------------------------------------------------

#: NAR total-impulse classes and the upper end of each [N·s], inclusive:
#: 1/8A ≤ 0.3125, 1/4A ≤ 0.625, 1/2A ≤ 1.25, A ≤ 2.5, then each letter doubles to Z
#: (B ≤ 5, C ≤ 10, D ≤ 20, E ≤ 40, F ≤ 80, G ≤ 160, ... Z ≤ 2.5·2^25 = 83 886 080).
#: A class's range excludes its lower end: 2.5 N·s is an A, 2.5000001 a B.
IMPULSE_CLASSES: tuple[tuple[str, float], ...] = (
    ("1/8A", 0.3125),
    ("1/4A", 0.625),
    ("1/2A", 1.25),
    *((chr(ord("A") + k), 2.5 * 2.0**k) for k in range(26)),
)

_CLASS_UPPER = dict(IMPULSE_CLASSES)
_CLASS_NAMES = tuple(name for name, _ in IMPULSE_CLASSES)

#: Relative allowance on a class's upper bound, so that a summed 2.5000000000004
#: N·s is still an A.
_CLASS_ALLOWANCE = 1e-9


def impulse_class(total_impulse_ns: float) -> str:
    """The NAR class of a total impulse [N·s]: ``"1/8A"``, ``"1/2A"``, ``"A"`` … ``"Z"``.

    Classes as in :data:`IMPULSE_CLASSES`.  Upper bounds are inclusive (A ≤ 2.5,
    B ≤ 5, C ≤ 10 N·s ...), with a relative allowance of 1e-9 for rounding in a
    summed curve.  Zero is a 1/8A.

    Raises
    ------
    ValueError
        For a negative, NaN or infinite impulse, or one beyond class Z.
    """
    value = float(total_impulse_ns)
    if not (math.isfinite(value) and value >= 0.0):
        raise ValueError(
            f"total impulse must be a finite number of N·s ≥ 0, not {total_impulse_ns!r}"
        )
    for name, upper in IMPULSE_CLASSES:
        if value <= upper * (1.0 + _CLASS_ALLOWANCE):
            return name
    raise ValueError(f"total impulse {value:g} N·s is beyond class Z")


def class_bounds(name: str) -> tuple[float, float]:
    """(lower, upper) total impulse [N·s] of a class: lower excluded, upper included.

    ``class_bounds("C") == (5.0, 10.0)``; the lower end of 1/8A is 0.

    Raises
    ------
    DesignationError
        For a name that is not a class (the message lists them).
    """
    key = str(name).strip().upper()
    if key not in _CLASS_UPPER:
        raise DesignationError(
            f"{name!r} is not an impulse class; the classes are {', '.join(_CLASS_NAMES)}"
        )
    index = _CLASS_NAMES.index(key)
    lower = 0.0 if index == 0 else IMPULSE_CLASSES[index - 1][1]
    return lower, _CLASS_UPPER[key]


# -- designations ------------------------------------------------------------------------

#: A delay field of this many seconds or more is not a delay: published files write
#: ``100`` (RASP, e.g. Estes ``A10T 3-100``, the plugged A10-PT) or ``1000``
#: (RockSim) for a motor with no ejection charge.  No model rocket motor has a
#: delay near 100 s.
NO_CHARGE_DELAY = 100

_HEAD = re.compile(
    r"(?:(?P<ns>\d+)-?)?"  # Cesaroni's total impulse prefix, "137-" or "133"
    r"(?P<cls>1/8A|1/4A|1/2A|[A-Z])"
    r"(?P<thrust>\d+(?:\.\d+)?)"
    r"(?P<rest>.*)\Z",
    re.IGNORECASE,
)
_LETTERS = re.compile(r"[A-Z_]*\Z", re.IGNORECASE)
_DELAY = re.compile(r"(?P<secs>\d+)(?P<adj>A?)(?P<after>[A-Z]*)\Z", re.IGNORECASE)
# "P" or Estes' "PT" (A10-PT); not "PK" (Cesaroni's Pink propellant).
_PLUG = re.compile(r"P(?P<after>T?)\Z", re.IGNORECASE)


@record(frozen=True)
class Designation:
    """A motor designation split into its parts (see the module docstring).

    Attributes
    ----------
    text : str
        The designation as given (stripped of surrounding blanks).
    impulse_class : str
        ``"1/4A"``, ``"A"`` … upper case.
    thrust : str
        The average thrust as written [N]: ``"6"``, ``"3.4"``.
    suffix : str
        Case/propellant letters, upper case, several joined by ``-``: ``"T"``,
        ``"W"``, ``"RC-SK"``, ``"SS"``; ``""`` when there are none.
    delay : int or None
        The delay [s] written in the designation; ``None`` when none is written
        (or for ``-P``).
    plugged : bool
        ``-P``: no ejection charge.
    adjustable : bool
        The delay carries an ``A`` (``-13A``): the longest setting of an
        adjustable delay.
    total_impulse_prefix : int or None
        Cesaroni's leading total impulse [N·s] (``137`` in ``137-G58-WH-13A``).
    base : str
        The designation without its delay, as written otherwise (:func:`base_code`):
        ``"1/4A3T"`` for ``"1/4A3-3T"``.
    """

    text: str
    impulse_class: str
    thrust: str
    suffix: str = ""
    delay: int | None = None
    plugged: bool = False
    adjustable: bool = False
    total_impulse_prefix: int | None = None
    base: str = ""

    @property
    def common_name(self) -> str:
        """Class and average thrust: ``"C6"``, ``"1/4A3"``, ``"D2.3"``."""
        return f"{self.impulse_class}{self.thrust}"

    @property
    def average_thrust_n(self) -> float:
        """The average thrust the designation names [N]."""
        return float(self.thrust)

    @property
    def has_delay(self) -> bool:
        """A delay (or ``-P``) is written."""
        return self.delay is not None or self.plugged


def parse_designation(text: str) -> Designation:
    """Split a motor designation into class, thrust, suffix and delay.

    Examples: ``"C6-5"`` → class C, thrust 6, delay 5; ``"1/4A3-3T"`` → 1/4A, 3,
    suffix T, delay 3 (base ``"1/4A3T"``); ``"A10-PT"`` → plugged, suffix T;
    ``"E15-4W"`` and ``"E15W-4"`` → suffix W, delay 4; ``"137-G58-WH-13A"`` →
    prefix 137 N·s, G58, suffix WH, delay 13 adjustable.  Letters may be in
    either case.

    Raises
    ------
    DesignationError
        When the text is not a designation: no class and thrust at the start, an
        empty part between dashes, two delays, or a Cesaroni impulse prefix
        outside the class it names.
    """
    raw = str(text).strip()
    match = _HEAD.match(raw)
    if not raw or not match:
        raise DesignationError(
            f"{text!r} is not a motor designation (a class and average thrust such as "
            "'C6', then an optional delay: 'C6-5', '1/4A3-3T', 'D12-0', 'A10-PT')"
        )
    cls = match["cls"].upper()
    thrust = match["thrust"]
    prefix = int(match["ns"]) if match["ns"] else None
    if prefix is not None:
        lower, upper = class_bounds(cls)
        if not lower < prefix <= upper:
            raise DesignationError(
                f"{text!r}: the total impulse {prefix} N·s written before the class is not "
                f"a class {cls} impulse ({lower:g} to {upper:g} N·s)"
            )
    parts = match["rest"].split("-")
    first = parts[0]
    if not _LETTERS.match(first):
        raise DesignationError(
            f"{text!r} is not a motor designation: {first!r} after {cls}{thrust} is "
            "neither suffix letters nor a dash and a delay"
        )
    suffixes = [first.upper()] if first else []
    base = first
    head = raw[: match.start("rest")]
    delay = None
    plugged = False
    adjustable = False
    for part in parts[1:]:
        if not part:
            raise DesignationError(
                f"{text!r} is not a motor designation: an empty part between dashes"
            )
        number = _DELAY.match(part)
        plug = _PLUG.match(part)
        if number or plug:
            if delay is not None or plugged:
                raise DesignationError(f"{text!r} names two delays; give one")
            if number:
                delay = int(number["secs"])
                adjustable = bool(number["adj"])
                after = number["after"]
            else:
                plugged = True
                after = plug["after"]
            if after:
                suffixes.append(after.upper())
                base += after
        elif _LETTERS.match(part):
            suffixes.append(part.upper())
            base += "-" + part
        else:
            raise DesignationError(
                f"{text!r} is not a motor designation: {part!r} is neither a delay "
                "(whole seconds, or P for plugged) nor suffix letters"
            )
    return Designation(
        text=raw,
        impulse_class=cls,
        thrust=thrust,
        suffix="-".join(suffixes),
        delay=delay,
        plugged=plugged,
        adjustable=adjustable,
        total_impulse_prefix=prefix,
        base=head + base,
    )


def base_code(text: str) -> str:
    """A designation without its delay: ``"C6-5"`` → ``"C6"``, ``"1/4A3-3T"`` → ``"1/4A3T"``,
    ``"A10-PT"`` → ``"A10T"``, ``"24-E22-SS-13A"`` → ``"24-E22-SS"``.

    Raises
    ------
    DesignationError
        When the text is not a designation (see :func:`parse_designation`).
    """
    return parse_designation(text).base


# -- delays ------------------------------------------------------------------------------


def split_delays(delays, plugged: bool = False) -> tuple[tuple[int, ...], bool]:
    """A file's delay list as (the real delays [s] sorted, without repeats; plugged).

    Codes of :data:`NO_CHARGE_DELAY` s or more (``100``, ``1000``) are not delays:
    they mark a version with no ejection charge and come back as ``plugged=True``,
    as does ``plugged`` given true.  ``split_delays((3, 100)) == ((3,), True)``.

    Raises
    ------
    ValueError
        For a negative or non-integer delay.
    """
    real = set()
    for value in delays:
        if isinstance(value, bool) or int(value) != value or value < 0:
            raise ValueError(f"a delay must be whole seconds ≥ 0, not {value!r}")
        if value >= NO_CHARGE_DELAY:
            plugged = True
        else:
            real.add(int(value))
    return tuple(sorted(real)), bool(plugged)


def best_delay(delays, coast_time_s, available=()) -> int | None:
    """The made delay closest to the coast time, as the report picks one (step 8) [s].

    Ties go to the longer delay (ejection a little after apogee is safer than
    before it, while the rocket still climbs); 0 (a booster delay) and the
    no-charge codes of :data:`NO_CHARGE_DELAY` s or more are never chosen
    (docs/model.md §5.2).  With ``available`` delays given, they are preferred
    to discontinued ones.

    Parameters
    ----------
    delays : iterable of int
        Every delay the motor is made with [s].
    coast_time_s : float
        Time from burnout to apogee t_c [s].
    available : iterable of int, optional
        The delays still made [s]; when some of ``delays`` are among them, only
        those are considered.

    Returns
    -------
    int or None
        None when the motor has no delay above 0 or t_c is not finite.
    """
    made = [d for d in delays if 0 < d < NO_CHARGE_DELAY]
    if available:
        made = [d for d in made if d in available] or made
    if not made or not math.isfinite(coast_time_s):
        return None
    # Closest first; of two equally close, the longer (hence -d).
    return min(made, key=lambda d: (abs(d - coast_time_s), -d))


# -- lenient forms, for names typed by a person or written in a file ----------------------


def delay_in(text: str) -> int | None:
    """The delay a name carries (``"C6-5"`` → 5), or None (none written, plugged, or not a
    designation at all)."""
    try:
        return parse_designation(text).delay
    except DesignationError:
        return None


def code_of(text: str) -> str:
    """A name without its delay, never refusing: :func:`base_code` for a designation,
    the text before a trailing ``-<delay>`` otherwise (a motor file may name its motor
    in words)."""
    try:
        return base_code(text)
    except DesignationError:
        head, sep, tail = str(text).strip().rpartition("-")
        return head if sep and head and (tail.isdigit() or tail.upper() == "P") else str(text)


def with_delay(text: str, delay: int) -> str:
    """A designation with the delay ``delay`` in place of its own, as printed on the motor:
    ``("A8-3", 5)`` → ``"A8-5"``, ``("1/4A3-3T", 2)`` → ``"1/4A3-2T"``, ``("C6", 7)`` →
    ``"C6-7"``."""
    try:
        d = parse_designation(text)
    except DesignationError:
        return f"{code_of(text)}-{delay}"
    prefix = f"{d.total_impulse_prefix}-" if d.total_impulse_prefix is not None else ""
    suffix = d.suffix.replace("-", "")
    return f"{prefix}{d.common_name}-{delay}{suffix}"
