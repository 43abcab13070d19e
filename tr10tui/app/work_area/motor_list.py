"""The motor picker's rows: today's motors, the report's, and the user's motor files; its search.

No textual here (the picker screen is :mod:`.motor_picker`).  A row is one motor
(:class:`MotorRow`): its maker, class, average thrust, burn time, total impulse,
diameter and delays, and whether it is still made.  The lists:

* :func:`current_rows`, the ``"current"`` data set (docs/model.md §5.7): each motor
  of the bundled library (:func:`tr10tui.catalog.library.all_library_motors`, its
  default file), then the report's motors, or delays, the library does not have,
  which the data set flies on the report's figures, marked no longer made
  (:func:`tr10tui.catalog.no_longer_made.no_longer_made`);
* :func:`report_rows`, the ``"report"`` data set: TR-10's catalogue
  (:func:`tr10tui.catalog.all_motors`), its motors and delays no longer made marked;
* :func:`file_rows`, the .eng motors of the user's motor folder (either data set).

:func:`matching` keeps the rows a search asks for (:func:`parse_search`);
:meth:`MotorRow.designation_for` gives the worksheet's ``motor`` for a delay.
Reading the library's index is the caller's moment: the picker builds its rows
when it opens, never at start-up.
"""

from __future__ import annotations

import re
from dataclasses import field

from tr10tui.catalog.designations import (
    IMPULSE_CLASSES,
    DesignationError,
    code_of,
    delay_in,
    parse_designation,
    with_delay,
)
from tr10tui.errors import CatalogError
from tr10tui.records import record
from tr10tui.units import OZF_PER_N

__all__ = ["OPEN", "PLUGGED", "MotorRow", "Search", "current_rows", "delay_choices",
           "file_rows", "matching", "parse_search", "report_rows", "starting_delay"]

#: The delay choice "none: step 8 names the delay to fly" (today's motors only).
OPEN = "open"
#: The delay choice "plugged: no ejection charge" (a motor made plugged).
PLUGGED = "P"
#: A diameter searched matches motors within this [mm] (the files write 18, 24, 10.5 ...),
#: as ``tr10tui motors --diameter`` does (:func:`tr10tui.catalog.library.search`).
DIAMETER_TOLERANCE_MM = 0.5
_CLASS_NAMES = {name.upper(): name for name, _ in IMPULSE_CLASSES}
_DIAMETER = re.compile(r"(?P<mm>\d+(?:\.\d+)?)\s*(?:mm)?\Z", re.IGNORECASE)


@record(frozen=True)
class MotorRow:
    """One motor of the picker's list.

    ``kind`` is ``"library"`` (today's motor library), ``"report"`` (TR-10's
    figures: the report's data set, or a motor the library lacks) or ``"file"``
    (a motor file of the user's folder, ``file`` its path).
    """

    kind: str
    designation: str  #: without a delay: "C6", "1/4A3T", "E15W"
    maker: str
    class_: str
    thrust_n: float  #: average thrust = total impulse / burn time [N]
    burn_s: float
    impulse_ns: float
    diameter_mm: float | None
    delays: tuple[int, ...]  #: the delays it is made with, as listed [s]
    plugged: bool = False  #: also made without an ejection charge
    gone: bool = False  #: no longer made
    gone_delays: tuple[int, ...] = ()  #: delays no longer made, of a motor still made
    file: str | None = None  #: the library's file name, or the motor file's path
    note: str = ""  #: where the figures come from, in words
    #: The designation the worksheet's motor is built from (a delay put in its place).
    base: str = field(default="", compare=False)

    @property
    def thrust_oz(self) -> float:
        return self.thrust_n * OZF_PER_N

    @property
    def delays_text(self) -> str:
        """"0, 3, 5, 7", "3, P", "P", "—"."""
        words = [str(d) for d in self.delays] + (["P"] if self.plugged else [])
        return ", ".join(words) or "—"

    @property
    def status(self) -> str:
        """"no longer made", "not made: 4, 5 s" (delays no longer made), or ""."""
        if self.gone:
            return "no longer made"
        if self.gone_delays:
            return "not made: " + ", ".join(str(d) for d in self.gone_delays) + " s"
        return ""

    def designation_for(self, delay) -> str:
        """The worksheet's ``motor`` for ``delay`` (an int, :data:`OPEN` or :data:`PLUGGED`):
        "C6-5", "1/4A3-3T", "C6", "D11-P"."""
        base = self.base or self.designation
        if delay == OPEN or delay is None:
            return code_of(base) if self.kind != "file" else base
        if delay == PLUGGED:
            try:
                d = parse_designation(base)
            except DesignationError:
                return f"{code_of(base)}-P"
            return f"{d.common_name}-P{d.suffix.replace('-', '')}"
        if self.kind == "file":
            return f"{base}-{int(delay)}"
        return with_delay(base, int(delay))


# --------------------------------------------------------------------------- the lists


def current_rows() -> list[MotorRow]:
    """Today's motors: the library's (one row a motor), then the report's it lacks."""
    from tr10tui.catalog import all_motors
    from tr10tui.catalog.library import all_library_motors
    from tr10tui.catalog.no_longer_made import no_longer_made

    rows = [_library_row(m) for m in all_library_motors()]
    for motor, delays in no_longer_made(all_motors()):
        rows.append(_report_row(motor, delays=delays, gone=True,
                                note="not in today's library: flown on the report's figures"))
    return rows


def report_rows() -> list[MotorRow]:
    """TR-10's catalogue (the report's data set)."""
    from tr10tui.catalog import all_motors

    return [_report_row(m) for m in all_motors()]


def file_rows(found) -> list[MotorRow]:
    """The user's motor files: ``found`` is (path, EngMotor) pairs (the folder's scan)."""
    rows = []
    for path, motor in found:
        head, sep, tail = motor.designation.rpartition("-")
        base = head if sep and tail.isdigit() else motor.designation
        try:
            cls = motor.impulse_class
        except ValueError:
            cls = "?"
        rows.append(MotorRow("file", base, motor.manufacturer, cls, motor.average_thrust_n,
                             motor.burn_s, motor.total_impulse_ns, motor.diameter_mm,
                             tuple(motor.delays), motor.plugged, file=str(path),
                             note=f"your motor file {path}", base=base))
    return rows


def _library_row(m) -> MotorRow:
    note = f"{m.file}, {m.data_source} data"
    if m.production_note and m.out_of_production:
        note += f"; {m.production_note}"
    return MotorRow("library", code_of(m.designation), m.maker, m.class_,
                    m.total_impulse_ns / m.burn_time_s, m.burn_time_s, m.total_impulse_ns,
                    m.diameter_mm, tuple(m.delays), m.plugged, gone=m.out_of_production is True,
                    file=m.file, note=note, base=m.designation)


def _report_row(motor, *, delays=None, gone=None, note=None) -> MotorRow:
    shown = motor.code + motor.suffix
    figures = "/".join(motor.figures)
    return MotorRow(
        "report", shown, "Estes", motor.impulse_class, motor.thrust_oz / OZF_PER_N,
        motor.burn_s, motor.total_impulse_ns, motor.diameter_mm,
        tuple(motor.delays if delays is None else delays),
        gone=bool(motor.discontinued) if gone is None else gone,
        gone_delays=() if delays is not None else tuple(motor.discontinued_delays),
        file="motors.toml", note=note or (f"TR-10's figures (Figures {figures})" if figures
                                          else "TR-10's figures"), base=shown)


# --------------------------------------------------------------------------- the search


@record(frozen=True)
class Search:
    """A search, read from the words typed (:func:`parse_search`)."""

    classes: tuple[str, ...] = ()  #: impulse classes ("C", "1/2A")
    diameters: tuple[float, ...] = ()  #: [mm]
    makers: tuple[str, ...] = ()  #: canonical maker names
    words: tuple[str, ...] = ()  #: parts of a designation, maker or file name (case-folded)
    delay: int | None = None  #: the delay a designation typed names ("C6-5": 5)


def parse_search(text: str) -> Search:
    """The search the words of ``text`` make, each word one condition (all must hold).

    A number, with or without "mm" (``18``, ``24mm``, ``10.5``), is a diameter; a
    class name (``C``, ``1/2A``) a class; a maker's name or abbreviation
    (``Quest``, ``AT``, ``CTI``: two letters or more, a single letter being a class)
    a maker; anything else a part of the designation, maker or file name.  A
    designation with a delay (``C6-5``) searches its motor and names the delay.
    """
    from tr10tui.catalog.makers import canonical_maker  # no library index

    classes, diameters, makers, words = [], [], [], []
    delay = None
    for word in re.split(r"[\s,;]+", text.strip()):
        if not word or word.lower() == "mm":
            continue
        size = _DIAMETER.match(word)
        if size:
            diameters.append(float(size["mm"]))
            continue
        if word.upper() in _CLASS_NAMES:
            classes.append(_CLASS_NAMES[word.upper()])
            continue
        try:
            makers.append(canonical_maker(word))
            continue
        except CatalogError:
            pass
        named = delay_in(word)
        if named is not None:
            delay = named
            word = code_of(word)
        words.append(word.casefold())
    return Search(tuple(classes), tuple(diameters), tuple(makers), tuple(words), delay)


def _matches(row: MotorRow, search: Search) -> bool:
    if search.classes and row.class_ not in search.classes:
        return False
    for size in search.diameters:
        if row.diameter_mm is None or not abs(row.diameter_mm - size) <= DIAMETER_TOLERANCE_MM:
            return False
    if search.makers and row.maker not in search.makers:
        return False
    places = (row.designation.casefold(), row.base.casefold(), row.maker.casefold(),
              (row.file or "").casefold())
    return all(any(word in place for place in places) for word in search.words)


def matching(rows, text: str) -> list[MotorRow]:
    """The rows the search ``text`` keeps (:func:`parse_search`), in their order."""
    search = parse_search(text)
    return [row for row in rows if _matches(row, search)]


# --------------------------------------------------------------------------- the delay


def delay_choices(row: MotorRow) -> list[tuple[str, object]]:
    """The delays the picker offers for ``row``: (words, choice), choice an int,
    :data:`OPEN` or :data:`PLUGGED`."""
    out = []
    if row.kind == "library" or (row.kind == "file" and not row.delays):
        out.append(("none chosen: step 8 names the delay" if row.kind == "library"
                    else "as the file writes it", OPEN))
    for d in row.delays:
        gone = d in row.gone_delays or row.gone
        words = f"{d} s" + (" (booster: no delay)" if d == 0 else "") + \
            (" — no longer made" if gone and row.kind == "report" else "")
        out.append((words, d))
    if row.plugged:
        out.append(("plugged (P): no ejection charge", PLUGGED))
    return out


def starting_delay(row: MotorRow, current: str | None, booster: bool, typed: int | None = None):
    """The delay choice to start from: the delay ``typed`` in the search, else the current
    motor's (designation ``current``), when ``row`` offers it; a booster's 0 for a lower
    stage (``booster``); the only delay of a motor made with one; else none chosen (today's
    motors) or the first delay still made, past a booster's 0 for the top stage (its delay
    ejects the parachute: C6 picked for it was C6-0, which ejects at burnout)."""
    offered = [choice for _, choice in delay_choices(row)]
    wanted = typed
    if wanted is None and current:
        try:
            d = parse_designation(current)
            wanted = PLUGGED if d.plugged else d.delay
        except DesignationError:
            wanted = delay_in(current)
    if wanted in offered:
        return wanted
    if booster and 0 in offered:
        return 0
    if len(row.delays) == 1 and not row.plugged:
        return row.delays[0]
    if OPEN in offered:
        return OPEN
    made = [d for d in offered if isinstance(d, int) and d not in row.gone_delays]
    ejecting = [d for d in made if d != 0] if not booster else made
    return (ejecting or made or offered or [OPEN])[0]
