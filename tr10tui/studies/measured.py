"""A measured flight beside the prediction: the overlay, the errors, the delay against the log.

:func:`compare_flight` puts one of a worksheet's ``[[flights]]``
(:mod:`tr10tui.studies.flights`) beside the prediction of a flight model
(:func:`tr10tui.studies.profile.predicted_flight`: ``"closed"``, ``"curve"`` or
``"atmosphere"``) and gives a :class:`FlightComparison`:

The measured trace
    A flight with a log: the log's samples (duplicates averaged, single-sample
    spikes replaced, the pad's level taken off) placed on the prediction's clock
    the way the trace fit places a prediction on a log
    (:func:`tr10tui.studies.trace_fit.align_log`, ``docs/model.md §7``): the
    prediction's lift-off goes where the prediction passes the alignment height
    H₁ = max(30 ft, 10σ) (at most half its first burnout altitude) when the log
    does, not at the log's own lift-off, which a first slow rise off the pad
    makes uncertain by tenths of a second.  A flight without a log (typed, or
    tracked) has only its apogee and time to apogee (from its own lift-off).
The errors
    Prediction − measurement: the apogee [ft] and as a share of the measured one
    [%]; the time from lift-off to apogee [s].  The measured apogee is the log's
    (:func:`~tr10tui.flightlog.analyse_flight`: the smoothed track's highest
    point, refined to the local quadratic's vertex) less the pad's level, its
    time counted from the aligned lift-off.
The delay against the log
    :func:`ejection_check`: the ejection before, near (within
    :data:`~tr10tui.worksheet.verdict.NEAR_APOGEE_S`, as the worksheet's delay
    verdict) or after the measured apogee, by how much.  With a log, both come
    from it (the ejection it marks, or its charge's pressure spike; else the
    flight's recorded ``ejection_time_s``); without one, from the flight's
    ``ejection_time_s`` and ``time_s``.  The gap needs no alignment: both times
    are on the same clock.

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from dataclasses import field
from pathlib import Path
from typing import ClassVar

import numpy as np

from tr10tui.errors import InputError, Tr10Error
from tr10tui.flightlog import analyse_flight, read_flight_log
from tr10tui.records import record
from tr10tui.studies.flights import FlightRecord, flights_from_table, log_path
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.profile import DEFAULT_STEP_S, predicted_flight
from tr10tui.studies.trace_fit import align_log
from tr10tui.worksheet.verdict import NEAR_APOGEE_S, VerdictKind

__all__ = ["MEASURED_COLUMN", "RECORD_AGREEMENT_FT", "SHOWN_PAST_S", "EjectionCheck",
           "FlightComparison", "MeasuredFlight", "check_flights", "compare_flight",
           "ejection_check", "flight_of", "measured_flight"]

#: The CSV column ``tr10tui profile --csv --flight N`` adds after the profile's own.
MEASURED_COLUMN = "measured_altitude_ft"
#: The measured trace is drawn this long past the last of the prediction's end, the
#: measured apogee and the measured ejection [s] (and no further than the log goes).
SHOWN_PAST_S = 0.5
#: A flight's recorded apogee may differ from its log's by this much before a warning
#: says so [ft] (the record keeps 0.1 ft).
RECORD_AGREEMENT_FT = 1.0
#: Bisection steps for the prediction's time to a height between two rows (2^-60 of a step).
_BISECTIONS = 60


# ----------------------------------------------------------------------------- the flight


@record(frozen=True, eq=False)
class MeasuredFlight:
    """One recorded flight and, when it has one, its log read and analysed."""

    number: int  #: 1-based, in the worksheet's [[flights]]
    record: FlightRecord
    analysis: object | None = None  #: the log's :class:`~tr10tui.flightlog.FlightAnalysis`
    log: object | None = None  #: the log (:class:`~tr10tui.flightlog.FlightLog`)

    @property
    def apogee_ft(self) -> float | None:
        """The measured apogee [ft]: the log's, else the recorded one."""
        return self.analysis.apogee_ft if self.analysis is not None else self.record.apogee_ft

    @property
    def apogee_time_s(self) -> float | None:
        """Lift-off to apogee [s]: the log's (from its own lift-off), else the recorded one."""
        return self.analysis.apogee_time_s if self.analysis is not None else self.record.time_s

    @property
    def ejection(self) -> tuple[float | None, str | None]:
        """(lift-off to ejection [s], where it comes from: "log", "pressure spike", "recorded")."""
        a = self.analysis
        if a is not None and a.ejection_time_s is not None:
            return a.ejection_time_s, a.ejection_source
        if self.record.ejection_time_s is not None:
            return self.record.ejection_time_s, "recorded"
        return None, None


def flight_of(worksheet, number: int) -> FlightRecord:
    """Flight ``number`` (1-based) of the worksheet's ``[[flights]]``.

    Raises
    ------
    tr10tui.errors.InputError
        No flights; a number out of range; a [[flights]] table the loader refuses.
    """
    flights = flights_from_table(worksheet.extra.get("flights"))
    if not flights:
        raise InputError("the worksheet keeps no [[flights]]: record one first (tr10tui flights "
                         "FILE --add LOG, or --add-tracking)", "flights")
    if isinstance(number, bool) or not isinstance(number, int) \
            or not 1 <= number <= len(flights):
        raise InputError(f"no flight {number}: the worksheet keeps {len(flights)} flight"
                         f"{'s' if len(flights) > 1 else ''} (1 to {len(flights)})", "flights")
    return flights[number - 1]


def measured_flight(flight: FlightRecord, base_dir=None, number: int = 1, *,
                    units: str | None = None) -> MeasuredFlight:
    """``flight`` with its log (if it keeps one) read from ``base_dir`` and analysed.

    Parameters
    ----------
    flight : FlightRecord
    base_dir : path, optional
        The worksheet's folder (its logs lie inside it); default the current folder.
    number : int
        The flight's place in [[flights]] (1-based), for the messages.
    units : {"ft", "m"}, optional
        The altitude unit of a log that does not state it.

    Raises
    ------
    tr10tui.errors.InputError
        A log path leading outside the folder (through a symbolic link).
    tr10tui.flightlog.FlightLogError
        A log that cannot be read, naming the file (and the line).
    """
    if not flight.log:
        return MeasuredFlight(number, flight)
    path = log_path(flight.log, Path(base_dir) if base_dir is not None else Path("."),
                    f"flights[{number}].log")
    log = read_flight_log(path, units=units)
    return MeasuredFlight(number, flight, analyse_flight(log), log)


# ----------------------------------------------------------------------------- the delay


@record(frozen=True)
class EjectionCheck:
    """Whether the ejection came before, near or after the measured apogee, and by how much."""

    flight: int  #: 1-based
    verdict: str | None  #: "before", "near" or "after"; None: nothing to check
    ejection_after_apogee_s: float | None  #: ejection − apogee [s]
    apogee_ft: float | None  #: the measured apogee the words quote [ft]
    apogee_time_s: float | None  #: [s] from lift-off
    ejection_time_s: float | None  #: [s] from lift-off
    ejection_source: str | None  #: "log" (marked), "pressure spike" or "recorded"
    words: str  #: "flight 2: ejection 1.30 s after the measured apogee (...)"

    JSON_FIELDS: ClassVar[tuple] = ("flight", "verdict", "ejection_after_apogee_s", "apogee_ft",
                                    "apogee_time_s", "ejection_time_s", "ejection_source",
                                    "words")

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


def ejection_check(measured: MeasuredFlight, *, apogee=None) -> EjectionCheck:
    """The delay against the measurement: ejection before, near or after the measured apogee.

    Near is within ±:data:`~tr10tui.worksheet.verdict.NEAR_APOGEE_S` of it, as the
    worksheet's own delay verdict; the gap is ejection − apogee, both from the log
    (or both recorded).

    Parameters
    ----------
    measured : MeasuredFlight
    apogee : (float, float), optional
        The apogee [ft] and its time from lift-off [s] to quote in the words in place
        of the log's own (the comparison's aligned and levelled ones); the gap is the same.
    """
    n, a = measured.number, measured.analysis
    whose = "the log's" if a is not None else "the recorded"
    top, top_s = measured.apogee_ft, measured.apogee_time_s
    eject_s, source = measured.ejection

    def nothing(why):
        return EjectionCheck(n, None, None, top, top_s, eject_s, source, f"flight {n}: {why}")

    if a is not None and a.apogee_ft is None:
        why = next((w for w in a.warnings if "apogee" in w or "climb" in w), "no apogee found")
        return nothing(f"the log shows no apogee ({why}): no ejection to check against it")
    if eject_s is None:
        return nothing("no ejection time (" + ("the log marks none and no pressure spike shows "
                       "one" if a is not None else "none recorded") + "): nothing to check "
                       "against the measured apogee")
    if top_s is None:
        return nothing(f"ejection {eject_s:.2f} s after lift-off, but no time to apogee "
                       "recorded: nothing to check it against")
    gap = float(eject_s - top_s)
    if apogee is not None:
        top, top_s = apogee
        eject_s = top_s + gap
    if gap < -NEAR_APOGEE_S:
        kind, said = VerdictKind.BEFORE, f"ejection {-gap:.2f} s before the measured apogee"
    elif gap > NEAR_APOGEE_S:
        kind, said = VerdictKind.AFTER, f"ejection {gap:.2f} s after the measured apogee"
    else:
        kind = VerdictKind.NEAR
        said = (f"ejection near the measured apogee (within {NEAR_APOGEE_S:g} s): "
                + ("at it" if gap == 0 else f"{abs(gap):.2f} s {'after' if gap > 0 else 'before'}"
                   " it"))
    quoted = f"{whose} apogee " + ("" if top is None else f"{top:.0f} ft ") + f"at {top_s:.2f} s"
    return EjectionCheck(n, kind.value, gap, top, top_s, eject_s, source,
                         f"flight {n}: {said} ({quoted})")


def check_flights(flights, base_dir=None, *, units: str | None = None) -> list[EjectionCheck]:
    """:func:`ejection_check` of each flight; a log that cannot be read says so in its words.

    Nothing is raised for a log: the listing of a worksheet's flights shows every one.
    """
    checks = []
    for k, flight in enumerate(flights, start=1):
        try:
            checks.append(ejection_check(measured_flight(flight, base_dir, k, units=units)))
        except Tr10Error as err:
            checks.append(EjectionCheck(k, None, None, None, None, None, None,
                                        f"flight {k}: its log cannot be read ({err}): nothing "
                                        "to check"))
    return checks


# ----------------------------------------------------------------------------- the comparison


@record(eq=False)
class FlightComparison:
    """A measured flight beside a model's prediction (see the module's description).

    Times ``*_t_s`` and the trace are on the prediction's clock (its profile's
    ``t_s``); ``*_time_s`` count from lift-off (the prediction's, placed on the log).
    Differences are prediction − measurement; None where the flight lacks the number.
    """

    flight: int  #: 1-based
    source: str  #: where the measurement comes from, in words ("log logs/f.csv")
    model: str  #: the prediction's flight model
    profile: object  #: the prediction (:class:`~tr10tui.studies.profile.Profile`)
    lift_off_s: float  #: the prediction's lift-off on its clock [s]
    predicted_apogee_ft: float
    predicted_apogee_time_s: float  #: [s] from lift-off
    measured_apogee_ft: float | None
    measured_apogee_time_s: float | None  #: [s] from the (aligned) lift-off
    ejection: EjectionCheck
    align_height_ft: float | None = None  #: H₁ [ft]; None: no log to align
    pad_level_ft: float = 0.0  #: the log's pad level, taken off its samples [ft]
    log_clock_s: float | None = None  #: the prediction's t = 0 on the log's clock [s]
    trace_t_s: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: [s], profile clock
    trace_altitude_ft: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: [ft]
    warnings: list[str] = field(default_factory=list)  #: about the comparison, in :meth:`lines`
    log_warnings: list[str] = field(default_factory=list)  #: the log analysis's own

    JSON_FIELDS: ClassVar[tuple] = (
        "flight", "source", "model", "predicted_apogee_ft", "predicted_apogee_time_s",
        "measured_apogee_ft", "measured_apogee_time_s", "apogee_difference_ft",
        "apogee_difference_percent", "time_difference_s", "align_height_ft", "pad_level_ft",
        "log_clock_s", ("ejection", "ejection_json"), "warnings", "log_warnings")

    @property
    def has_trace(self) -> bool:
        return self.trace_t_s.size > 0

    @property
    def apogee_difference_ft(self) -> float | None:
        m = self.measured_apogee_ft
        return None if m is None else self.predicted_apogee_ft - m

    @property
    def apogee_difference_percent(self) -> float | None:
        m = self.measured_apogee_ft
        return None if m is None or m <= 0 else 100.0 * (self.predicted_apogee_ft - m) / m

    @property
    def time_difference_s(self) -> float | None:
        m = self.measured_apogee_time_s
        return None if m is None else self.predicted_apogee_time_s - m

    @property
    def measured_apogee_t_s(self) -> float | None:
        """The measured apogee on the prediction's clock [s]."""
        m = self.measured_apogee_time_s
        return None if m is None else self.lift_off_s + m

    @property
    def ejection_json(self) -> dict:
        return self.ejection.to_json()

    @property
    def shown_until_s(self) -> float:
        """How far the drawing goes [s, prediction's clock] (:data:`SHOWN_PAST_S`)."""
        ends = [float(self.profile.t_s[-1])]
        top = self.measured_apogee_t_s
        if top is not None:
            ends.append(top)
            if self.ejection.ejection_after_apogee_s is not None:
                ends.append(top + self.ejection.ejection_after_apogee_s)
        until = max(ends) + SHOWN_PAST_S
        return min(until, float(self.trace_t_s[-1])) if self.has_trace else until

    def measured_at(self, t_s) -> np.ndarray:
        """The measured altitude at times ``t_s`` (prediction's clock) [ft]; NaN off the log."""
        t = np.asarray(t_s, dtype=float)
        if not self.has_trace:
            return np.full(t.shape, np.nan)
        h = np.interp(t, self.trace_t_s, self.trace_altitude_ft)
        return np.where((t >= self.trace_t_s[0]) & (t <= self.trace_t_s[-1]), h, np.nan)

    def points(self, until_s: float, count: int) -> tuple[np.ndarray, np.ndarray]:
        """What to draw for the measurement up to ``until_s`` [s]: at most ``count`` points.

        The trace resampled evenly from where it (or the clock) starts; without a log,
        the apogee point, or (an apogee without its time) a level row of points at it,
        or (a time without an apogee) a column of points at it up to the predicted apogee.
        """
        count = max(2, int(count))
        if self.has_trace:
            t = np.linspace(max(0.0, float(self.trace_t_s[0])),
                            min(until_s, float(self.trace_t_s[-1])), count)
            return t, self.measured_at(t)
        top, when = self.measured_apogee_ft, self.measured_apogee_t_s
        if top is not None and when is not None:
            return np.array([when]), np.array([top])
        if top is not None:
            return np.linspace(0.0, until_s, count), np.full(count, top)
        return np.full(count, when), np.linspace(0.0, self.predicted_apogee_ft, count)

    def lines(self) -> list[str]:
        """The comparison in words: what is measured, the two errors, the delay check."""
        said = f"measured: flight {self.flight}, {self.source}"
        if self.align_height_ft is not None:
            said += (f"; times from the prediction's lift-off, placed on the log where both "
                     f"pass {self.align_height_ft:.0f} ft")
        out = [said]
        d, pct = self.apogee_difference_ft, self.apogee_difference_percent
        out.append(f"apogee: predicted {self.predicted_apogee_ft:.0f} ft, " + (
            "not measured" if d is None else
            f"measured {self.measured_apogee_ft:.0f} ft: prediction − measurement {d:+.1f} ft"
            + ("" if pct is None else f" ({pct:+.1f} %)")))
        dt = self.time_difference_s
        out.append(f"time to apogee: predicted {self.predicted_apogee_time_s:.2f} s, " + (
            "not measured" if dt is None else
            f"measured {self.measured_apogee_time_s:.2f} s: prediction − measurement "
            f"{dt:+.2f} s"))
        out.append(self.ejection.words)
        return out + self.warnings

    def csv_lines(self):
        """The profile's CSV with :data:`MEASURED_COLUMN` last (empty off the log), line by line."""
        measured = self.measured_at(self.profile.t_s)
        for i, line in enumerate(self.profile.csv_lines()):
            if i == 0:
                yield line.rstrip("\n") + f",{MEASURED_COLUMN}\n"
                continue
            h = measured[i - 1]
            cell = "" if not math.isfinite(h) else f"{h:.2f}".replace("-0.00", "0.00")
            yield line.rstrip("\n") + f",{cell}\n"

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


def _time_to(profile, height: float) -> float | None:
    """When the profile first reaches ``height`` [s, its clock]: between the two rows, on the
    cubic through their altitudes and velocities (Hermite), by bisection; None: never."""
    t, h, v = profile.t_s, profile.altitude_ft, profile.velocity_fps
    above = np.flatnonzero(h >= height)
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return float(t[0])
    t0, step = float(t[k - 1]), float(t[k] - t[k - 1])
    h0, h1, m0, m1 = float(h[k - 1]), float(h[k]), float(v[k - 1]) * step, float(v[k]) * step

    def at(x):
        return ((2 * x**3 - 3 * x**2 + 1) * h0 + (x**3 - 2 * x**2 + x) * m0
                + (3 * x**2 - 2 * x**3) * h1 + (x**3 - x**2) * m1)

    lo, hi = 0.0, 1.0
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if at(mid) < height else (lo, mid)
    return t0 + hi * step


def compare_flight(solution, flight, base_dir=None, model: str = "closed", *,
                   step_s: float = DEFAULT_STEP_S, units: str | None = None) -> FlightComparison:
    """A measured flight beside the prediction of ``model`` (see the module's description).

    Parameters
    ----------
    solution : tr10tui.worksheet.Solution
        A solved worksheet (:func:`tr10tui.worksheet.solve`).
    flight : FlightRecord or int
        The flight, or its number (1-based) in the worksheet's [[flights]].
    base_dir : path, optional
        The worksheet's folder: its logs and motor files.
    model : str
        One of :data:`tr10tui.studies.profile.PROFILE_MODELS`.
    step_s : float
        The prediction's time step [s].
    units : {"ft", "m"}, optional
        The altitude unit of a log that does not state it.

    Returns
    -------
    FlightComparison

    Raises
    ------
    tr10tui.errors.InputError
        No such flight; a worksheet that cannot be flown by ``model``; a log leading
        outside the folder, showing no apogee, or never passing H₁.
    tr10tui.flightlog.FlightLogError
        A log that cannot be read (naming the file and the line).
    """
    number = 1
    if isinstance(flight, int) and not isinstance(flight, bool):
        number, flight = flight, flight_of(solution.worksheet, flight)
    elif not isinstance(flight, FlightRecord):
        raise InputError(f"a flight is a FlightRecord or its number, not {flight!r}", "flights")
    if flight.apogee_ft is None and flight.time_s is None and not flight.log:
        raise InputError(f"flight {number} holds no apogee, no time to apogee and no log: "
                         "nothing to compare", "flights")
    predicted = predicted_flight(solution, step_s, model=model, base_dir=base_dir)
    profile, lift_off = predicted
    top = profile.apogee
    if top is None:  # pragma: no cover - every model's profile reaches its apogee
        raise InputError(f"the {model} prediction has no apogee to compare", "model")
    measured = measured_flight(flight, base_dir, number, units=units)
    out = dict(flight=number, source=flight.source, model=model, profile=profile,
               lift_off_s=lift_off, predicted_apogee_ft=float(top.altitude_ft),
               predicted_apogee_time_s=float(top.t_s) - lift_off)
    if measured.analysis is None:
        return FlightComparison(**out, measured_apogee_ft=flight.apogee_ft,
                                measured_apogee_time_s=flight.time_s,
                                ejection=ejection_check(measured))
    return _against_log(measured, profile, lift_off, out)


def _against_log(measured, profile, lift_off, out) -> FlightComparison:
    """The comparison of a flight with a log: the log aligned on the prediction's clock."""
    a, n = measured.analysis, measured.number
    if a.apogee_ft is None:
        why = next((w for w in a.warnings if "apogee" in w or "climb" in w), "no apogee found")
        raise InputError(f"flight {n}: the log {measured.record.log} shows no apogee ({why}): "
                         "nothing to compare with the prediction", f"flights[{n}].log")
    burnout = profile.event("burnout")
    top_ft = float(profile.altitude_ft.max())
    burnout_ft = float(burnout.altitude_ft) if burnout is not None else top_ft

    def rise(height):
        found = _time_to(profile, height)
        return (found if found is not None else math.inf) - lift_off

    aligned = align_log(measured.log, a, rise, [burnout_ft])
    if aligned.crossing_s is None:
        raise InputError(f"flight {n}: the log {measured.record.log} never climbs through "
                         f"{aligned.height_ft:.0f} ft from below: no lift-off to align the "
                         "prediction at", f"flights[{n}].log")
    lift_off_log = aligned.lift_off_s(rise(aligned.height_ft))
    clock = lift_off_log - lift_off  # the prediction's t = 0 on the log's clock
    apogee_log = a.apogee_time_s + (a.lift_off_time_s or 0.0)
    level = aligned.pad_level_ft
    apogee_ft, apogee_s = a.apogee_ft - level, apogee_log - lift_off_log
    warnings = []
    recorded = measured.record.apogee_ft
    if recorded is not None and abs(recorded - a.apogee_ft) > RECORD_AGREEMENT_FT:
        warnings.append(f"the worksheet records {recorded:.1f} ft for flight {n}, its log gives "
                        f"{a.apogee_ft:.1f} ft: the log's is compared")
    return FlightComparison(
        **out, measured_apogee_ft=apogee_ft, measured_apogee_time_s=apogee_s,
        ejection=ejection_check(measured, apogee=(apogee_ft, apogee_s)),
        align_height_ft=aligned.height_ft, pad_level_ft=level, log_clock_s=clock,
        trace_t_s=aligned.time_s - clock, trace_altitude_ft=aligned.altitude_ft,
        warnings=warnings, log_warnings=list(a.warnings))
