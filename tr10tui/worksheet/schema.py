"""The worksheet file format (version 1), declared once as msgspec Structs.

Every table a worksheet file may hold is declared here, the worksheet's own
and those the studies keep beside it::

    format = "tr10tui-worksheet"   # FileHeader
    version = 1
    title = "..."                  # WorksheetFile
    motor_data = "report"          # the motor data set: "current" (default) or "report"
    [rocket]                       # RocketTable
    [site]                         # SiteTable
    [[stage]]                      # StageTable, one per stage, first stage first
    [report]                       # ReportTable (the report's chart readings)
    [openrocket]                   # OpenRocketTable (OpenRocket's stored results)
    [practice]                     # PracticeTable (a student's answers and score)
    [results]                      # for people; ignored when loading
    [[flights]]                    # FlightTable (measured flights)
    [studies.rank_motors]          # RankMotorsSettings  } SETTINGS_TABLES
    [studies.sweep]                # SweepSettings       }
    [experiments.cluster]          # ClusterSettings     }
    [experiments.staging]          # StagingSettings     }

The schema checks types, required keys, unknown keys and the length of every
text (see "How long a text may be" below).  Value ranges (a
negative weight, an unknown motor) are not its business: such a file loads, so
nothing a person typed is lost, and the worksheet's checker names the problem
in the report's words.  ``[[flights]]``, ``[studies]`` and ``[experiments]``
load as plain data and are checked by :func:`read_flights` and
:func:`read_settings` when a study reads them, so a typo in a study's settings
never stops a rocket from opening (as before).

How long a text may be
-----------------------
Every text of the file has a limit, far beyond what a person writes there, so
that no text can grow without bound through a command's output or a study's
work (the file itself is at most 1 MB, :data:`tr10tui.worksheet.file.MAX_FILE_BYTES`):

* the title: 1,000 characters (:data:`MAX_TITLE_CHARS`; a heading shows the
  first 200, :data:`tr10tui.studies.tables.TITLE_CHARS`);
* a name: 200 characters (:data:`MAX_NAME_CHARS`, twice a motor file's longest
  designation, :data:`tr10tui.catalog.motor_limits.MAX_NAME_CHARS`, so a motor
  file's name with a delay always fits): a stage's motor and manufacturer, the
  body tube, the motor data set, a flight's tracking method, a sweep's input,
  the staging study's motors, OpenRocket's configuration and simulation, a
  practice entry;
* a path: 4,096 characters (:data:`tr10tui.catalog.motor_limits.MAX_PATH_CHARS`,
  Linux's PATH_MAX): a stage's motor_file, a flight's log, OpenRocket's design file;
* a flight's note: 2,000 characters (:data:`MAX_NOTE_CHARS`, a paragraph).

A text over its limit is refused like every other schema error, naming the
file, the line and the key: ``t.toml, line 3: title: is longer than 1,000
characters (it has 10,000)``.

A refusal is a :class:`Problem`: the exact key path (``("stage", 1,
"count")``, 0-based index, from which :mod:`.toml_text` finds the line) and
the words (``stage[2].count: must be a number, not 'two'``, 1-based).

No textual, no rich: msgspec and the standard library.
"""

from __future__ import annotations

import re
import sys
from typing import Annotated, Any, Literal

import msgspec

from tr10tui.catalog.motor_limits import MAX_PATH_CHARS
from tr10tui.errors import InputError
from tr10tui.worksheet.limits import MAX_NAME_CHARS, MAX_NOTE_CHARS, MAX_STAGES, MAX_TITLE_CHARS
from tr10tui.worksheet.model import (
    OPENROCKET_KEYS,
    OPENROCKET_TEXT_KEYS,
    REPORT_KEYS,
    STANDARD_ALTITUDE_FT,
    STANDARD_TEMPERATURE_F,
)
from tr10tui.worksheet.schema_words import (
    NO_DEFAULT,
    Problem,
    SchemaError,
    child,
    convert,
    type_info,
)

__all__ = [
    "FORMAT",
    "MAX_NAME_CHARS",
    "MAX_NOTE_CHARS",
    "MAX_TITLE_CHARS",
    "SETTINGS_TABLES",
    "VERSION",
    "ClusterSettings",
    "FileHeader",
    "FlightTable",
    "OpenRocketTable",
    "Problem",
    "RankMotorsSettings",
    "ReportTable",
    "RocketTable",
    "SchemaError",
    "SiteTable",
    "StageTable",
    "StagingSettings",
    "SweepSettings",
    "WorksheetFile",
    "NO_DEFAULT",
    "PracticeTable",
    "check_integers",
    "default_at",
    "read_file",
    "read_flights",
    "read_header",
    "read_settings",
]

FORMAT = "tr10tui-worksheet"
VERSION = 1

#: A number that is not NaN or infinite (the studies' settings and flights).
FiniteNumber = Annotated[float, msgspec.Meta(ge=-sys.float_info.max, le=sys.float_info.max)]
Title = Annotated[str, msgspec.Meta(max_length=MAX_TITLE_CHARS)]
Name = Annotated[str, msgspec.Meta(max_length=MAX_NAME_CHARS)]
PathText = Annotated[str, msgspec.Meta(max_length=MAX_PATH_CHARS)]
Note = Annotated[str, msgspec.Meta(max_length=MAX_NOTE_CHARS)]
#: TOML integers are 64-bit (TOML 1.0, "Integer"); tomllib reads any size.
_INT64 = (-(2**63), 2**63 - 1)


class _Table(msgspec.Struct, forbid_unknown_fields=True, frozen=True):
    """A TOML table: unknown keys are refused (subclasses inherit this)."""


class FileHeader(_Table):
    """What says a TOML file is a worksheet, and which version of the format."""

    format: Literal["tr10tui-worksheet"]
    version: int


class RocketTable(_Table, kw_only=True):
    """``[rocket]``: the airframe [oz, in, unitless, in²]."""

    body_tube: Name | None = None
    diameter_in: float | None = None
    empty_weight_oz: float
    cd: float | None = None
    cda_in2: float | None = None

    def __post_init__(self):
        if self.diameter_in is None and self.body_tube is None:
            raise ValueError("give diameter_in or body_tube: both are missing")
        if self.cd is None and self.cda_in2 is None:
            raise ValueError("give cd or cda_in2: both are missing")


class SiteTable(_Table):
    """``[site]``: the launch site [ft, °F] and the launch rod [ft]; standard conditions
    and a 3 ft rod when left out."""

    altitude_ft: float = STANDARD_ALTITUDE_FT
    temperature_f: float = STANDARD_TEMPERATURE_F
    rod_length_ft: float | None = None


class StageTable(_Table):
    """``[[stage]]``: one stage, a designation or a RASP file, its maker, and overrides [oz, s]."""

    motor: Name | None = None
    manufacturer: Name | None = None
    count: int | float = 1
    airframe_oz: float | None = None
    motor_weight_oz: float | None = None
    propellant_oz: float | None = None
    thrust_oz: float | None = None
    burn_s: float | None = None
    motor_file: PathText | None = None
    delay_s: float | None = None

    def __post_init__(self):
        if self.motor is None and self.motor_file is None:
            raise ValueError('names no motor: give motor = "A8-3" or motor_file')


#: ``[report]``: the report's own chart readings, one optional number per key of
#: :data:`tr10tui.worksheet.model.REPORT_KEYS` (in that order).
ReportTable = msgspec.defstruct(
    "ReportTable", [(key, float | None, None) for key in REPORT_KEYS], bases=(_Table,),
    module=__name__)


#: ``[openrocket]``: OpenRocket's stored results, one optional value per key of
#: :data:`tr10tui.worksheet.model.OPENROCKET_KEYS` (in that order): text for where they
#: come from (:data:`~tr10tui.worksheet.model.OPENROCKET_TEXT_KEYS`), a finite number
#: (report units, the unit in the key's name) for the others.
OpenRocketTable = msgspec.defstruct(
    "OpenRocketTable",
    [(key, ((PathText if key == "file" else Name) if key in OPENROCKET_TEXT_KEYS
            else FiniteNumber) | None, None)
     for key in OPENROCKET_KEYS],
    bases=(_Table,), module=__name__)
#: A ``[practice]`` answer's key: the step ("7", "4.2") and the result ("apogee_ft").
PRACTICE_KEY = re.compile(rf"(?:[1-8]|4\.[2-{MAX_STAGES}])\.[a-z][a-z0-9_]{{0,40}}")
#: A count of the ``[practice]`` score: a whole number, 0 or more.
Count = Annotated[int, msgspec.Meta(ge=0)]


class PracticeTable(_Table):
    """``[practice]``: a student's practice mode on the worksheet: the answers checked
    (``"step.result" = value``, in the report's units), the results shown, and the
    score (answers asked, right, given as the report reads them, shown)."""

    asked: Count = 0
    right: Count = 0
    report_readings: Count = 0
    shown: Count = 0
    answers: dict[str, float] | None = None
    revealed: list[Name] | None = None

    def __post_init__(self):
        for key in (*(self.answers or ()), *(self.revealed or ())):
            if not PRACTICE_KEY.fullmatch(key):
                raise ValueError(f"{key[:60]!r} names no step and result of the work area "
                                 '(a key is "step.result", such as "7.apogee_ft")')
        for key, value in (self.answers or {}).items():
            if not -sys.float_info.max <= value <= sys.float_info.max:
                raise ValueError(f"answers: {key} = {value} is not a finite number")


class WorksheetFile(FileHeader, kw_only=True):
    """A whole worksheet file.  The studies' tables are kept as plain data here."""

    title: Title = "Untitled rocket"
    #: The motor data set: "current" or "report" (checked by the worksheet's checker, so an
    #: unknown name still loads and is named there); None: not given ("current").
    motor_data: Name | None = None
    rocket: RocketTable
    site: SiteTable = msgspec.field(default_factory=SiteTable)
    stage: list[StageTable]
    report: ReportTable = msgspec.field(default_factory=ReportTable)
    openrocket: OpenRocketTable = msgspec.field(default_factory=OpenRocketTable)
    practice: PracticeTable | None = None
    results: Any = None  #: written for people, ignored (recomputed) when loading
    flights: Any = None  #: list[FlightTable], read by read_flights
    studies: Any = None  #: {name: settings}, read by read_settings
    experiments: Any = None  #: {name: settings}, read by read_settings


class FlightTable(_Table):
    """``[[flights]]``: one measured flight [ft, s, °F]; apogee_ft, time_s or both."""

    apogee_ft: FiniteNumber | None = None
    time_s: FiniteNumber | None = None  #: lift-off to apogee, t_b + t_c
    ejection_time_s: FiniteNumber | None = None  #: lift-off to ejection
    temperature_f: FiniteNumber | None = None
    note: Note = ""
    log: PathText | None = None  #: the altimeter's log, relative to the worksheet's folder
    tracking: Name | None = None  #: "single", "azimuth" or "in-line"
    distance_ft: FiniteNumber | None = None
    elevation_deg: FiniteNumber | None = None
    baseline_ft: FiniteNumber | None = None
    elevation1_deg: FiniteNumber | None = None
    azimuth1_deg: FiniteNumber | None = None
    elevation2_deg: FiniteNumber | None = None
    azimuth2_deg: FiniteNumber | None = None
    same_side: bool | None = None

    def __post_init__(self):
        if self.apogee_ft is None and self.time_s is None:
            raise ValueError("give apogee_ft, time_s or both")


class RankMotorsSettings(_Table):
    """``[studies.rank_motors]`` [ft, ft/s, mm]."""

    rod_ft: FiniteNumber | None = None
    min_speed_fps: FiniteNumber | None = None
    mount_mm: FiniteNumber | None = None
    available_only: bool | None = None


class SweepSettings(_Table):
    """``[studies.sweep]``: the swept input, its range and points, the stage (1-based)."""

    parameter: Name | None = None
    start: FiniteNumber | None = None
    stop: FiniteNumber | None = None
    points: int | None = None
    stage: int | None = None


class ClusterSettings(_Table):
    """``[experiments.cluster]`` [oz]."""

    count: int | None = None
    max_payload_oz: FiniteNumber | None = None


class StagingSettings(_Table):
    """``[experiments.staging]``: the two motors and the two airframes [oz]."""

    lower: Name | None = None
    top: Name | None = None
    airframe_oz: tuple[FiniteNumber, FiniteNumber] | None = None


#: (top-level table, sub-table) -> its declared Struct.
SETTINGS_TABLES: dict[tuple[str, str], type[msgspec.Struct]] = {
    ("studies", "rank_motors"): RankMotorsSettings,
    ("studies", "sweep"): SweepSettings,
    ("experiments", "cluster"): ClusterSettings,
    ("experiments", "staging"): StagingSettings,
}

#: Words for a required key that is missing, where the plain "the key X is missing" is not enough.
_MISSING = {
    (FileHeader, "format"): f'not a tr10tui worksheet: the key format = "{FORMAT}" is missing',
    (FileHeader, "version"): f"the key version is missing (version = {VERSION})",
    (WorksheetFile, "rocket"): "the table [rocket] is missing",
    (WorksheetFile, "stage"): "no [[stage]] table: a worksheet needs at least one stage with its motor",
    (RocketTable, "empty_weight_oz"):
        "the key empty_weight_oz (the rocket's weight without motors) is missing",
}


def read_header(raw: dict) -> Problem | None:
    """Why ``raw`` (a parsed TOML file) is not a worksheet this tr10tui reads, or None.

    Checked before anything else, so that a newer file is told to upgrade
    rather than about the first key it does not know.
    """
    try:
        header = convert({k: raw[k] for k in ("format", "version") if k in raw}, FileHeader, (), _MISSING)
    except SchemaError as err:
        return err.problem
    if header.version > VERSION:
        return Problem(("version",), f"this file is version {header.version}, newer than this "
                       f"tr10tui reads (up to {VERSION}): upgrade tr10tui to open it")
    if header.version < 1:
        return Problem(("version",), f"must be 1 or more, not {header.version}")
    return None


def read_file(raw: dict) -> WorksheetFile:
    """The worksheet file's data checked against :class:`WorksheetFile`.

    Raises
    ------
    SchemaError
        The first key that does not fit, with its path.
    """
    problem = check_integers(raw) or read_header(raw)
    if problem:
        raise SchemaError(problem)
    return convert(raw, WorksheetFile, (), _MISSING)


def read_flights(raw) -> list[FlightTable]:
    """The measured flights of a worksheet (``Worksheet.extra.get("flights")``), checked.

    Parameters
    ----------
    raw : list of dict, or None
        As the file gave it; None (no table) gives no flights.

    Raises
    ------
    tr10tui.errors.InputError
        For anything but an array of tables, an unknown key, a value of the
        wrong type (numbers must be finite), or a flight with neither apogee_ft
        nor time_s.  The message and ``field`` name the flight (1-based) and key:
        ``flights[2].time_s: must be a number, not 'fast'``.
    """
    if raw is None:
        return []
    return _checked(raw, list[FlightTable], ("flights",))


def read_settings(extra: dict, table: str, name: str) -> msgspec.Struct | None:
    """The settings ``[table.name]`` from ``Worksheet.extra``, checked; None when absent.

    Other sub-tables of ``[table]`` are not looked at (each study reads its own).

    Raises
    ------
    tr10tui.errors.InputError
        For a table of the wrong shape, an unknown key or a value of the wrong
        type; the message and ``field`` name ``table.name.key``.
    KeyError
        For a (table, name) that :data:`SETTINGS_TABLES` does not declare.
    """
    kind = SETTINGS_TABLES[(table, name)]
    top = extra.get(table)
    if top is None:
        return None
    top = _checked(top, dict[str, Any], (table,))
    if top.get(name) is None:
        return None
    return _checked(top[name], kind, (table, name))


def check_integers(raw) -> Problem | None:
    """The first whole number outside TOML's 64-bit range in ``raw``, or None.

    ``tomllib`` reads integers of any size (and ``0x`` + 5000 digits is a
    20000-bit one that ``str()`` refuses to print): refuse them with the key.
    """
    stack = [((), raw)]
    while stack:  # bounded: each value is visited once
        path, value = stack.pop()
        if isinstance(value, dict):
            stack.extend(((*path, k), v) for k, v in reversed(value.items()))
        elif isinstance(value, list):
            stack.extend(((*path, k), v) for k, v in reversed(list(enumerate(value))))
        elif isinstance(value, int) and not isinstance(value, bool) \
                and not _INT64[0] <= value <= _INT64[1]:
            return Problem(path, "a whole number too large for a TOML file "
                           f"(they go from {_INT64[0]} to {_INT64[1]})")
    return None


def default_at(path: tuple):
    """What loading reads for the key at ``path`` when a worksheet file leaves it out.

    ``default_at(("site", "altitude_ft")) == 0.0``, ``default_at(("site",)) ==
    {"altitude_ft": 0.0, "temperature_f": 59.0}``, ``default_at(("stage", 0,
    "count")) == 1``; :data:`NO_DEFAULT` for a required key or one outside the
    worksheet's own tables.
    """
    info = type_info(WorksheetFile)
    default = NO_DEFAULT
    for part in path:
        info, default = child(info, part)
        if info is None:
            return NO_DEFAULT
    return default




def _checked(raw, kind, base: tuple):
    try:
        return convert(raw, kind, base, _MISSING)
    except SchemaError as err:
        raise InputError(err.problem.message, err.problem.label) from None
