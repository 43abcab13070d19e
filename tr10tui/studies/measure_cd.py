"""Experiment 2 of TR-10's Appendix II: the drag coefficient from measured flights.

:func:`measure_cd` solves each measured apogee and time for C_D (``tr10tui
measure-cd``); :func:`measure_cd_traces` gathers the C_Ds fitted to whole
altitude traces of logged flights (:mod:`.trace_fit`, ``measure-cd --log``);
:func:`cd_curves` gives the report's Figures 12 and 13 (total altitude and total
flight time against C_D) and :func:`cd_grid` an axis for them.  See
``docs/model.md §7``.

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from dataclasses import field
from typing import ClassVar

import numpy as np

from tr10tui.errors import InputError
from tr10tui.physics import density_ratio
from tr10tui.physics.inverse import cd_each
from tr10tui.records import record
from tr10tui.studies.checks import check_numbers, range_words, require_area, require_single_stage
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import MAX_FLIGHTS, TEMPERATURE_RANGE_F
from tr10tui.studies.motors import single_stage_totals
from tr10tui.studies.rocket import StudyRocket

__all__ = ["MIN_FLIGHTS", "WHAT", "CdMeasurement", "Measurement", "TraceMeasurement", "cd_curves",
           "cd_grid", "measure_cd", "measure_cd_traces"]

#: The report: "it is best to make at least three good vertical flights".
MIN_FLIGHTS = 3
#: The experiment in words, as its refusals name it.
WHAT = "Experiment 2 (drag coefficient from flights)"


@record(frozen=True)
class Measurement:
    """One measured number and the C_D it gives (or why none can)."""

    flight: int  #: 1-based number of the flight
    kind: str  #: "apogee" or "time"
    measured: float  #: [ft] or [s]
    cd: float | None  #: [unitless]; None when refused
    refused: str | None = None  #: the reason no C_D can give the measurement

    #: The keys of one accepted measurement in ``measure-cd --json``.
    JSON_FIELDS: ClassVar[tuple] = ("flight", "kind", "measured", "cd")

    @property
    def unit(self) -> str:
        return "ft" if self.kind == "apogee" else "s"

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


@record
class CdMeasurement:
    """Experiment 2's result: a C_D for each measurement, their mean and spread.

    ``cd_std`` is the *sample* standard deviation (ddof = 1) of the accepted
    values, None when fewer than two were accepted.
    """

    measurements: list[Measurement]
    flights: int  #: number of flights with at least one accepted measurement
    cd_mean: float | None  #: [unitless]
    cd_std: float | None  #: [unitless]
    drag_free_apogee_ft: float  #: [ft]
    drag_free_time_s: float  #: t_b + t_c without drag [s]
    burn_s: float  #: t_b [s]
    warnings: list[str] = field(default_factory=list)

    #: What ``cd_std`` is, in the JSON beside it.
    STD_NOTE: ClassVar[str] = "sample standard deviation (ddof=1); null with fewer than two values"
    #: The ``measure-cd --json`` keys, in order: (key, attribute).
    JSON_FIELDS: ClassVar[tuple] = (
        ("cd_per_flight", "cd_values"), "cd_mean", "cd_std", ("std", "STD_NOTE"),
        ("measurements", "accepted"), "flights", "drag_free_apogee_ft", "drag_free_time_s",
        "warnings")

    @property
    def accepted(self) -> list[Measurement]:
        return [m for m in self.measurements if m.cd is not None]

    @property
    def refused(self) -> list[Measurement]:
        return [m for m in self.measurements if m.cd is None]

    @property
    def cd_values(self) -> list[float]:
        return [m.cd for m in self.accepted]

    def to_json(self) -> dict:
        """The ``measure-cd --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def measure_cd(rocket: StudyRocket, flights) -> CdMeasurement:
    """Experiment 2: solve each measured flight for the drag coefficient.

    Each apogee and each time (t_b + t_c, lift-off to apogee) is solved on its
    own (:func:`~tr10tui.physics.cd_from_apogee`, :func:`~tr10tui.physics.cd_from_flight_time`)
    with the worksheet's motor(s), cluster count and site σ; the C_D applies to
    the body diameter, C_DA = C_D·πd²/4.  A measurement no C_D can give (an
    apogee above the drag-free altitude, a time longer than the drag-free one or
    shorter than the burn) is kept with its reason in :attr:`Measurement.refused`
    and left out of the mean.  A flight that records its launch temperature is
    solved with the density at that temperature (the report's refinement of
    the experiment "including temperature and launch altitude effects"); the
    drag-free limits do not depend on density.

    Parameters
    ----------
    rocket : StudyRocket
        Single stage (clustered or not), with a body diameter.
    flights : sequence of FlightRecord

    Every measurement of a kind is solved in one vectorized bisection
    (:func:`tr10tui.physics.inverse.cd_each`): a thousand flights take what one does.

    Raises
    ------
    tr10tui.errors.InputError
        For no flights, more than :data:`~tr10tui.studies.limits.MAX_FLIGHTS`
        flights, a multi-stage rocket, or no body diameter.
    """
    require_single_stage(rocket, WHAT)
    area = require_area(rocket, WHAT)
    flights = list(flights)
    if not flights:
        raise InputError("no flights to measure C_D from: record at least one measured apogee or "
                         "flight time (the report advises three flights or more)", "flights")
    if len(flights) > MAX_FLIGHTS:
        raise InputError(f"{len(flights):,} flights: a study reads at most {MAX_FLIGHTS:,} "
                         "(measure the C_D of a few good flights)", "flights")
    w, wp, thrust, t_b = single_stage_totals(rocket)
    free = rocket.fly(cda_in2=0.0)
    free_apogee = float(free.apogee_ft)
    free_time = t_b + float(free.coast_time_s)
    measurements = []
    pending = {"apogee": [], "time": []}  # (position, flight, value, σ): solved together
    for k, f in enumerate(flights, start=1):  # at most MAX_FLIGHTS
        sigma = rocket.sigma
        if f.temperature_f is not None:  # the report's refinement: the flight's own density
            low, high = TEMPERATURE_RANGE_F
            if not low <= f.temperature_f <= high:
                for kind, value in (("apogee", f.apogee_ft), ("time", f.time_s)):
                    if value is not None:
                        measurements.append(Measurement(
                            k, kind, value, None, f"flight {k}: launch temperature "
                            f"{f.temperature_f:g} °F: must be {range_words('°F', low, high)}"))
                continue
            sigma = float(density_ratio(rocket.site_altitude_ft, f.temperature_f))
        for kind, value in (("apogee", f.apogee_ft), ("time", f.time_s)):
            if value is None:
                continue
            why = _refusal(kind, value, free_apogee, free_time, t_b)
            measurements.append(Measurement(k, kind, value, None, why and _words(k, kind, value,
                                                                                   why)))
            if why is None:
                pending[kind].append((len(measurements) - 1, k, value, sigma))
    for kind, rows in pending.items():
        _solve_all(measurements, kind, rows, (w, wp, thrust, t_b, area))
    values = np.array([m.cd for m in measurements if m.cd is not None])
    used = sorted({m.flight for m in measurements if m.cd is not None})
    warnings = []
    if values.size == 0:
        mean = std = None
        warnings.append("no measurement gives a drag coefficient: every one is refused")
    else:
        mean = float(values.mean())
        std = float(values.std(ddof=1)) if values.size > 1 else None
    if 0 < len(used) < MIN_FLIGHTS:
        warnings.append(f"only {len(used)} flight{'s' if len(used) > 1 else ''}: the report advises "
                        f"at least {MIN_FLIGHTS} good vertical flights, then the average C_D")
    return CdMeasurement(measurements, len(used), mean, std, free_apogee, free_time, t_b, warnings)


def _words(k, kind, value, reason) -> str:
    unit = "ft" if kind == "apogee" else "s"
    name = "apogee" if kind == "apogee" else "flight time"
    return f"flight {k}: {name} {value:g} {unit}: {reason}"


def _refusal(kind, value, free_apogee, free_time, t_b) -> str | None:
    """Why no C_D can give this measurement, known before solving; None to solve it."""
    unit = "ft" if kind == "apogee" else "s"
    name = "apogee" if kind == "apogee" else "flight time"
    if not (math.isfinite(value) and value > 0):
        return f"a measured {name} must be a positive number of {unit}"
    if kind == "apogee" and value >= free_apogee:
        return (f"above the drag-free altitude of {free_apogee:.0f} ft: no drag "
                "coefficient can give it (check the tracking, the weight and the motor)")
    if kind == "time" and value <= t_b:
        return (f"not longer than the motor's {t_b:g} s burn: the coast to apogee takes "
                "time too (time from lift-off to apogee, t_b + t_c)")
    if kind == "time" and value >= free_time:
        return (f"longer than the drag-free {free_time:.2f} s to apogee: no drag "
                "coefficient can give it")
    return None


def _solve_all(measurements, kind, rows, rocket_numbers) -> None:
    """Solve every pending measurement of ``kind`` in one vectorized bisection, in place."""
    if not rows:
        return
    w, wp, thrust, t_b, area = rocket_numbers
    values = np.array([r[2] for r in rows])
    sigmas = np.array([r[3] for r in rows])
    try:
        cds, reasons = cd_each(kind, values, w, wp, thrust, t_b, area, sigmas)
    except ValueError as err:  # the number domain: every one is refused with its words
        cds, reasons = np.full(len(rows), np.nan), [str(err)] * len(rows)
    for (position, k, value, _), cd, why in zip(rows, cds, reasons, strict=True):
        measurements[position] = (Measurement(k, kind, value, float(cd)) if why is None
                                  else Measurement(k, kind, value, None,
                                                   _words(k, kind, value, why)))


def cd_curves(rocket: StudyRocket, cd_values):
    """Figures 12 and 13: total altitude [ft] and total flight time t_b + t_c [s] against C_D.

    Parameters
    ----------
    rocket : StudyRocket
        With a body diameter (C_DA = C_D·πd²/4).
    cd_values : array_like
        Drag coefficients [unitless], each zero (no drag) or more.

    Returns
    -------
    apogee_ft, total_time_s : ndarray
        Arrays like ``cd_values`` (NaN where the rocket cannot fly).
    """
    area = require_area(rocket, "A plot against C_D")
    cd = np.asarray(cd_values, dtype=float)
    if cd.size:  # an empty axis draws nothing
        check_numbers(cd, "C_D value", field="cd")
    flight = rocket.fly(cda_in2=cd * area)
    return flight.apogee_ft, flight.burn_time_s + flight.coast_time_s


def cd_grid(measurement: CdMeasurement | None, current_cd: float | None, points: int = 201):
    """A C_D axis from 0 that shows the current C_D and every measured one, with room [unitless]."""
    top = 1.5
    for cd in ([] if measurement is None else measurement.cd_values) + [current_cd or 0.0]:
        top = max(top, 1.25 * cd)
    return np.linspace(0.0, top, points)


@record
class TraceMeasurement:
    """Experiment 2 from logged traces: one C_D per log (:func:`measure_cd_traces`).

    ``cd_per_flight`` and ``cd_uncertainty`` are the accepted logs' C_Ds and their
    standard errors (:mod:`.trace_fit`), in the order given; the mean and the
    sample standard deviation are over those C_Ds, as for typed flights.
    """

    method: str  #: "numerical" or "closed-form"
    traces: list  #: every log's :class:`~tr10tui.studies.trace_fit.TraceFit`
    cd_mean: float | None
    cd_std: float | None
    warnings: list[str] = field(default_factory=list)

    STD_NOTE: ClassVar[str] = CdMeasurement.STD_NOTE
    #: What ``cd_uncertainty`` is, in the JSON beside it.
    UNCERTAINTY_NOTE: ClassVar[str] = (
        "per flight: standard error of the least-squares C_D (residual scatter with the "
        "curvature of the sum of squares, and the lift-off alignment)")
    #: The ``measure-cd --log --json`` keys, in order: (key, attribute).
    JSON_FIELDS: ClassVar[tuple] = (
        ("cd_per_flight", "cd_values"), "cd_mean", "cd_std", ("std", "STD_NOTE"),
        "cd_uncertainty", ("uncertainty", "UNCERTAINTY_NOTE"), "method", "flights", "traces",
        "warnings")

    @property
    def accepted(self) -> list:
        return [f for f in self.traces if f.reason(self.method) is None]

    @property
    def refused(self) -> list[str]:
        """Each refused log's reason, in words."""
        return [f.reason(self.method) for f in self.traces if f.reason(self.method) is not None]

    @property
    def cd_values(self) -> list[float]:
        return [f.fits[self.method].cd for f in self.accepted]

    @property
    def cd_uncertainty(self) -> list[float]:
        return [f.fits[self.method].cd_uncertainty for f in self.accepted]

    @property
    def flights(self) -> int:
        return len(self.accepted)

    def to_json(self) -> dict:
        """The ``measure-cd --log --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def measure_cd_traces(fits, method: str = "numerical") -> TraceMeasurement:
    """Experiment 2 from whole traces: the C_D each log gives by ``method``, their mean, spread.

    Parameters
    ----------
    fits : sequence of :class:`~tr10tui.studies.trace_fit.TraceFit`
        One per log (:func:`~tr10tui.studies.trace_fit.fit_trace`).
    method : str
        The prediction whose C_Ds are gathered: ``"numerical"`` or ``"closed-form"``.

    Raises
    ------
    tr10tui.errors.InputError
        For no logs.
    """
    fits = list(fits)
    if not fits:
        raise InputError("no flight logs to fit C_D to", "log")
    result = TraceMeasurement(method, fits, None, None)
    values = np.array(result.cd_values)
    if values.size == 0:
        result.warnings.append("no log gives a drag coefficient: every one is refused")
    else:
        result.cd_mean = float(values.mean())
        result.cd_std = float(values.std(ddof=1)) if values.size > 1 else None
    if 0 < values.size < MIN_FLIGHTS:
        result.warnings.append(
            f"only {values.size} flight{'s' if values.size > 1 else ''}: the report advises at "
            f"least {MIN_FLIGHTS} good vertical flights, then the average C_D")
    for f in result.accepted:
        result.warnings.extend(f"{f.source}: {w}" for w in f.warnings
                               if w.startswith(f"the {method} prediction"))
    return result
