"""Measured flights, kept in the worksheet file as an array of tables::

    [[flights]]
    apogee_ft = 520.0      # measured peak altitude (tracking, TR-3, or a log)
    time_s = 5.1           # lift-off to apogee: t_b + t_c (stopwatch, or a log)
    temperature_f = 72.0   # launch temperature, for Experiment 4 (optional)
    note = "calm morning"  # optional

    [[flights]]            # from an altimeter's log (``tr10tui flights FILE --add LOG``)
    apogee_ft = 1093.5
    time_s = 7.133
    ejection_time_s = 7.2  # lift-off to ejection [s]
    log = "logs/flight-3.csv"   # relative to the worksheet's folder, never outside it

    [[flights]]            # from a tracking reduction (``--add-tracking``)
    apogee_ft = 652.3      # the reduced altitude (checked against the angles on loading)
    tracking = "azimuth"   # "single", "azimuth" or "in-line"
    baseline_ft = 300.0
    elevation1_deg = 55.0
    azimuth1_deg = 60.0
    elevation2_deg = 52.0
    azimuth2_deg = 65.0

Every key, its kind and meaning is :data:`FLIGHT_FIELDS` (the one list);
:data:`TRACKING_KEYS` says which angles each tracking method takes (see
:mod:`tr10tui.flightlog.tracking`).  Each flight gives apogee_ft, time_s or both;
:func:`flights_from_table` checks them, :func:`flights_to_table` writes them back.
Experiments 1, 2 and 4 read them (:mod:`.drag_free`, :mod:`.measure_cd`,
:mod:`.temperature`).  :func:`log_path` finds a flight's log (only inside the
worksheet's folder) and :func:`relative_log` turns a log given on the command
line into the text a flight keeps; :func:`flight_from_log` and
:func:`flight_from_tracking` make a flight of a log or of a tracking reading.

numpy only (here: the standard library and :mod:`tr10tui.flightlog.tracking`).
"""

from __future__ import annotations

import math
import os
from pathlib import Path, PurePosixPath, PureWindowsPath

from tr10tui.catalog.motor_limits import MAX_PATH_CHARS
from tr10tui.errors import InputError
from tr10tui.flightlog.events import analyse_flight
from tr10tui.flightlog.formats import read_flight_log
from tr10tui.flightlog.tracking import single_station, two_station_azimuth, two_station_in_line
from tr10tui.records import record
from tr10tui.studies.checks import check_number
from tr10tui.studies.limits import TEMPERATURE_RANGE_F
from tr10tui.textsafe import is_control
from tr10tui.worksheet.limits import MAX_NOTE_CHARS
from tr10tui.worksheet.schema import read_flights

__all__ = ["FLIGHT_FIELDS", "FLIGHT_KEYS", "TRACKING_KEYS", "TRACKING_WORDS", "FlightRecord",
           "Tracking", "flight_from_log", "flight_from_tracking", "flights_from_table",
           "flights_to_table", "log_path", "relative_log"]

#: What each key of a [[flights]] table means, in the order a flight is written.  The keys
#: and their types are declared once, by :class:`tr10tui.worksheet.schema.FlightTable`.
FLIGHT_FIELDS = {
    "apogee_ft": "measured peak altitude [ft]",
    "time_s": "measured time from lift-off to apogee, t_b + t_c [s]",
    "ejection_time_s": "measured time from lift-off to ejection [s]",
    "temperature_f": "launch temperature [°F]",
    "note": "a note",
    "log": "the altimeter's log, relative to the worksheet's folder",
    "tracking": "how the apogee was tracked: single, azimuth or in-line",
    "distance_ft": "single station: its distance from the pad [ft]",
    "elevation_deg": "single station: the elevation angle at apogee [deg]",
    "baseline_ft": "two stations: the distance between them [ft]",
    "elevation1_deg": "station 1's elevation angle at apogee [deg]",
    "azimuth1_deg": "station 1's azimuth from the baseline [deg]",
    "elevation2_deg": "station 2's elevation angle at apogee [deg]",
    "azimuth2_deg": "station 2's azimuth from the baseline [deg]",
    "same_side": "in line: both stations on the same side of the rocket "
                 "(false: the rocket between them)",
}
#: The keys and what they mean (the same as :data:`FLIGHT_FIELDS`).
FLIGHT_KEYS = FLIGHT_FIELDS
#: The angles and lengths each tracking method takes, in its functions' order.
TRACKING_KEYS = {
    "single": ("distance_ft", "elevation_deg"),
    "azimuth": ("baseline_ft", "elevation1_deg", "azimuth1_deg", "elevation2_deg",
                "azimuth2_deg"),
    "in-line": ("baseline_ft", "elevation1_deg", "elevation2_deg", "same_side"),
}
_REDUCE = {"single": single_station, "azimuth": two_station_azimuth,
           "in-line": two_station_in_line}
_TRACKING_FIELDS = frozenset(k for keys in TRACKING_KEYS.values() for k in keys)
#: A tracked flight's apogee_ft may differ from its angles' reduction by this [ft].
TRACKING_AGREEMENT_FT = 0.5


#: The tracking methods in words, as the app's menu and a refusal name them.
TRACKING_WORDS = {"single": "one station (elevation)", "azimuth": "two stations (azimuth)",
                  "in-line": "two stations in line"}


@record(frozen=True)
class Tracking:
    """A tracking reading: the method and its readings (:data:`TRACKING_KEYS`)."""

    method: str  #: "single", "azimuth" or "in-line"
    readings: tuple  #: ((key, value), ...) in :data:`TRACKING_KEYS` order

    def reduce(self):
        """The altitude (:class:`tr10tui.flightlog.tracking.TrackingResult`).

        Raises
        ------
        tr10tui.errors.InputError
            An angle or length the reduction refuses, in its words, or readings
            whose altitude overflows (no finite number).
        """
        method = TRACKING_WORDS[self.method]
        try:
            result = _REDUCE[self.method](*(value for _, value in self.readings))
        except ValueError as err:
            raise InputError(f"{method}: {err}", "tracking") from None
        if not math.isfinite(result.altitude_ft):  # a length near the float's end overflows
            raise InputError(f"{method}: these readings give no finite altitude (check the "
                             "distance or baseline)", "tracking")
        return result


@record(frozen=True)
class FlightRecord:
    """One measured flight (any of the numbers may be missing, but not both measurements)."""

    apogee_ft: float | None = None  #: measured peak altitude [ft]
    time_s: float | None = None  #: lift-off to apogee, t_b + t_c [s]
    temperature_f: float | None = None  #: launch temperature [°F]
    note: str = ""
    ejection_time_s: float | None = None  #: lift-off to ejection [s]
    log: str | None = None  #: the log, relative to the worksheet's folder
    tracking: Tracking | None = None

    def __post_init__(self):
        if len(self.note) > MAX_NOTE_CHARS:  # what the worksheet file would refuse to read
            raise InputError(f"a flight's note is longer than {MAX_NOTE_CHARS:,} characters "
                             f"(it has {len(self.note):,})", "note")

    @property
    def source(self) -> str:
        """Where the numbers came from, in words."""
        if self.log:
            return f"log {self.log}"
        if self.tracking:
            return f"tracking ({self.tracking.method})"
        return "typed"


def _check_log_text(text: str, where: str) -> str:
    """A log path as a flight may keep it: relative, inside the folder, no ``..``."""
    if not text.strip() or len(text) > MAX_PATH_CHARS or any(map(is_control, text)):
        raise InputError(f"{where}: a log must be a file name relative to the worksheet's folder "
                         f"(at most {MAX_PATH_CHARS:,} characters, no control characters)", where)
    for pure in (PurePosixPath(text), PureWindowsPath(text)):
        if pure.is_absolute() or pure.drive or pure.root or ".." in pure.parts:
            raise InputError(f"{where}: {text!r} reaches outside the worksheet's folder: a log "
                             "must lie inside it (a relative path without '..')", where)
    return text


def flights_from_table(raw) -> list[FlightRecord]:
    """The flights of a worksheet's ``[[flights]]`` table (``Worksheet.extra["flights"]``).

    Parameters
    ----------
    raw : list of dict, or None
        As the TOML file gave it; None (no table) gives no flights.

    Raises
    ------
    tr10tui.errors.InputError
        For a table that is not an array of tables, an unknown key, a value of
        the wrong kind, a flight with neither apogee_ft nor time_s, a log path
        reaching outside the worksheet's folder, a tracking reading missing an
        angle (or holding another method's), or whose angles do not give its
        apogee_ft.  The message names the flight (1-based) and the key.
    """
    return [_flight(k, entry, table)
            for k, (entry, table) in enumerate(zip(raw or (), read_flights(raw), strict=True),
                                               start=1)]


def _flight(k: int, entry: dict, table) -> FlightRecord:
    """One flight: ``entry`` as the file gave it, ``table`` its checked types."""
    where = f"flights[{k}]"
    if table.log is not None:
        _check_log_text(table.log, f"{where}.log")
    tracking = _tracking(where, entry)
    return FlightRecord(
        apogee_ft=table.apogee_ft, time_s=table.time_s, temperature_f=table.temperature_f,
        note=table.note, ejection_time_s=table.ejection_time_s, log=table.log,
        tracking=tracking)


def _tracking(where: str, entry: dict) -> Tracking | None:
    given = sorted(_TRACKING_FIELDS & set(entry))
    method = entry.get("tracking")
    if method is None:
        if given:
            raise InputError(f"{where}.{given[0]}: a tracking angle needs tracking = \"single\", "
                             "\"azimuth\" or \"in-line\"", f"{where}.tracking")
        return None
    if method not in TRACKING_KEYS:
        raise InputError(f"{where}.tracking: {method!r} is not a tracking method: use "
                         + ", ".join(f'"{m}"' for m in TRACKING_KEYS), f"{where}.tracking")
    if "log" in entry:
        raise InputError(f"{where}: a flight comes from a log or from tracking, not both",
                         f"{where}.tracking")
    wanted = TRACKING_KEYS[method]
    missing = [key for key in wanted if key not in entry]
    other = [key for key in given if key not in wanted]
    if missing or other:
        key = (missing or other)[0]
        raise InputError(f"{where}.{key}: {method} tracking takes " + ", ".join(wanted)
                         + (f"; {key} is missing" if missing else f"; not {key}"),
                         f"{where}.{key}")
    if "apogee_ft" not in entry:
        raise InputError(f"{where}.apogee_ft: a tracked flight keeps its reduced altitude",
                         f"{where}.apogee_ft")
    reading = Tracking(method, tuple(
        (key, entry[key] if isinstance(entry[key], bool) else float(entry[key]))
        for key in wanted))
    try:
        altitude = reading.reduce().altitude_ft
    except InputError as err:
        raise InputError(f"{where}: {err}", f"{where}.tracking") from None
    if abs(altitude - float(entry["apogee_ft"])) > TRACKING_AGREEMENT_FT:
        raise InputError(f"{where}.apogee_ft: {entry['apogee_ft']:g} ft, but its {method} "
                         f"tracking angles give {altitude:.1f} ft", f"{where}.apogee_ft")
    return reading



def flights_to_table(flights) -> list[dict]:
    """The ``[[flights]]`` table for a worksheet's ``extra`` (missing values left out)."""
    table = []
    for f in flights:
        entry = {"apogee_ft": f.apogee_ft, "time_s": f.time_s,
                 "ejection_time_s": f.ejection_time_s, "temperature_f": f.temperature_f}
        entry = {k: float(v) for k, v in entry.items() if v is not None}
        if f.note:
            entry["note"] = f.note
        if f.log:
            entry["log"] = f.log
        if f.tracking:
            entry["tracking"] = f.tracking.method
            entry.update(f.tracking.readings)
        table.append({k: entry[k] for k in FLIGHT_FIELDS if k in entry})
    return table


def log_path(log: str, folder, where: str = "log") -> Path:
    """The file a flight's ``log`` names, which must lie inside the worksheet's ``folder``.

    Nothing is opened: the path is checked as text (relative, no ``..``) and then
    with every symbolic link followed (``os.path.realpath``).

    Raises
    ------
    tr10tui.errors.InputError
        For a path reaching outside ``folder``, by its text or through a link.
    """
    _check_log_text(log, where)
    base = Path(os.path.realpath(folder))
    real = Path(os.path.realpath(base / log))
    if not real.is_relative_to(base):
        raise InputError(f"{where}: {log!r} leads outside the worksheet's folder (a symbolic "
                         "link pointing out): a log must lie inside it", where)
    return real


def relative_log(path, folder) -> str:
    """The text a flight keeps for the log at ``path`` (a command line's): relative to ``folder``.

    Raises
    ------
    tr10tui.errors.InputError
        For a log outside the worksheet's folder (by its path or through a
        symbolic link): a worksheet keeps only logs inside its own folder.
    """
    base = Path(os.path.realpath(folder))
    real = Path(os.path.realpath(path))
    if not real.is_relative_to(base) or real == base:
        raise InputError(f"{path}: the log lies outside the worksheet's folder {base}: a "
                         "worksheet keeps only logs inside its own folder (copy it there)", "log")
    return real.relative_to(base).as_posix()


def _temperature(temperature_f):
    """A launch temperature in the workbook's range [°F], or None."""
    if temperature_f is None:
        return None
    low, high = TEMPERATURE_RANGE_F
    return check_number(temperature_f, "the launch temperature", "°F", low=low, high=high,
                        field="temperature_f")


def flight_from_log(path, folder, *, note: str = "", temperature_f: float | None = None,
                    units: str | None = None) -> tuple[FlightRecord, object]:
    """A flight of the altimeter's log at ``path``, for a worksheet in ``folder``.

    The log must lie inside ``folder`` (checked before it is opened:
    :func:`relative_log`); its apogee, time to apogee and ejection time are
    :func:`~tr10tui.flightlog.analyse_flight`'s, rounded as its JSON rounds
    them (0.1 ft, 1 ms).

    Returns
    -------
    FlightRecord, tr10tui.flightlog.FlightAnalysis

    Raises
    ------
    tr10tui.errors.InputError
        A log outside the folder, a log without an apogee, a temperature out of range.
    tr10tui.flightlog.FlightLogError
        A log that cannot be read (naming the file and the line).
    """
    temperature = _temperature(temperature_f)
    rel = relative_log(path, folder)
    real = log_path(rel, folder)
    analysis = analyse_flight(read_flight_log(real, units=units))
    shown = analysis.to_dict()
    if shown["apogee_ft"] is None or shown["apogee_time_s"] is None:
        why = next((w for w in analysis.warnings if "apogee" in w or "climb" in w),
                   "no apogee found")
        raise InputError(f"{path}: the log gives no apogee to record ({why})", "log")
    record = FlightRecord(apogee_ft=shown["apogee_ft"], time_s=shown["apogee_time_s"],
                          temperature_f=temperature, note=note,
                          ejection_time_s=shown["ejection_time_s"], log=rel)
    return record, analysis


def flight_from_tracking(method: str, readings: dict, *, time_s: float | None = None,
                         note: str = "", temperature_f: float | None = None,
                         keep_open: bool = False) -> tuple[FlightRecord, object]:
    """A flight of a tracking reading: ``readings`` holds :data:`TRACKING_KEYS` [``method``].

    Returns
    -------
    FlightRecord, tr10tui.flightlog.tracking.TrackingResult
        The flight keeps the reduced altitude (to 0.1 ft) and the readings.

    Raises
    ------
    tr10tui.errors.InputError
        An unknown method, a reading missing or out of range, a two-station track
        that does not close (unless ``keep_open``), a bad time or temperature.
    """
    if method not in TRACKING_KEYS:
        raise InputError(f"{method!r} is not a tracking method: use " + ", ".join(TRACKING_KEYS),
                         "tracking")
    missing = [key for key in TRACKING_KEYS[method] if readings.get(key) is None]
    if missing:
        raise InputError(f"{method} tracking needs " + ", ".join(TRACKING_KEYS[method])
                         + f": {missing[0]} is missing", missing[0])
    temperature = _temperature(temperature_f)
    if time_s is not None:
        time_s = check_number(time_s, "the time to apogee", "s", above=True, field="time_s")
    reading = Tracking(method, tuple((key, readings[key]) for key in TRACKING_KEYS[method]))
    result = reading.reduce()
    if result.closed is False and not keep_open:
        raise InputError(f"{result.warnings[0]}; not recorded (keep it anyway with the option "
                         "to keep an open track)", "tracking")
    record = FlightRecord(apogee_ft=round(result.altitude_ft, 1), time_s=time_s,
                          temperature_f=temperature, note=note, tracking=reading)
    return record, result
