"""Experiment 2 from the whole altitude trace: the C_D that best fits a logged coast.

TR-10's Experiment 2 solves one measured number (the apogee, or the time to it)
for C_D (:mod:`.measure_cd`).  An altimeter's log holds the whole climb, so here
the C_D is the one whose predicted altitude best follows the *coast* of the
trace, from burnout to apogee, sample by sample (``docs/model.md §7``; the coast
(B3) §2.5, the fullest flight §8.5, the density falling with height §4.4).

The predictions
    (a) ``closed-form``: TR-10's closed-form burnout state (A1), (A2) on the
    worksheet's motor figures, then the coast (B3) at each sample's time
    (:func:`~tr10tui.physics.coast_state`; past the model's apogee, the
    drag-limited fall).  (b) ``numerical``: the fullest flight tr10tui has,
    :func:`~tr10tui.physics.atmosphere_flight.fly_through_atmosphere`: the
    stage's real thrust curve (its motor file, else the bundled library's curve
    of its motor, else a constant-thrust curve of the worksheet's T and t_b),
    mass burning off, the air thinning with height; interpolated at the samples
    (past its apogee, a drag-free fall ½·g·τ²).
Time alignment at lift-off
    Each prediction's lift-off is placed on the log's clock where it must be
    for the prediction to pass the *alignment height* H₁ = max(30 ft, 10σ) (σ
    the log's noise; at most half the model's burnout altitude) when the log
    does (the first samples above H₁, interpolated).  A threshold crossing at
    speed is timed to about σ/V; the first rise off the pad, where the rocket
    barely moves, is not (the log's own lift-off, from a parabola fitted to the
    first feet of climb, can be a few tenths of a second off for a motor with
    a thrust spike), and the boost to H₁ hardly depends on C_D.  The pad is
    levelled first: the mean of the samples in the 2 s before the aligned
    lift-off, when they are quiet, is taken off every sample (a CSV's zero is the
    median of its first five rows only).
The window
    From the prediction's burnout plus ``WINDOW_MARGIN_S`` (at the worksheet's
    C_D) to the logged apogee, or to the sample before the ejection when that
    comes first.  The samples are the log's own (duplicate times averaged,
    single-sample spikes replaced: :mod:`tr10tui.flightlog.smoothing`), not
    the smoothed track, so that their errors are independent.
The fit
    Least squares, S(C_D) = Σ (h_logged − h_predicted)², over ``CD_RANGE``: a
    grid scan (``CLOSED_FORM_GRID`` C_Ds at once for (a), ``NUMERICAL_GRID``
    flights for (b)), then golden-section search between the grid points either
    side of the best one, until the bracket is narrower than ``GOLDEN_TOLERANCE``
    or after ``GOLDEN_ITERATIONS`` steps.  A best fit at the edge of the range is
    refused: no C_D in it gives the trace.
Its uncertainty
    The standard error of a one-parameter least-squares fit (Gauss–Newton):
    s·(Σ J²)^-½, s² = S_min/(n − 1) the residual scatter, J = ∂h/∂C_D at the fit
    (central differences, ±1 %); s² inflated by (1 + ρ)/(1 − ρ) for the
    residuals' lag-1 autocorrelation ρ (clipped to 0…0.9: a prediction that does
    not follow the trace leaves correlated residuals, fewer independent ones);
    combined in quadrature with what the alignment's timing error Δt = σ/V₁
    (V₁ the log's climb rate at H₁) moves the fit by, Δt·|Σ J·V|/Σ J².

A log the worksheet's rocket and motor cannot have flown is refused in words and
nothing is fitted: an apogee above ``APOGEE_LIMIT`` times what the motor gives
with no drag at all, a burnout far from the motor's (``BURNOUT_TOLERANCE_S``,
``BURNOUT_TOLERANCE``), or a best fit of the motor's own curve that lies at the
edge of the range or leaves residuals above the larger of ``RESIDUAL_NOISE_LIMIT``
times the noise and ``RESIDUAL_APOGEE_LIMIT`` of the apogee.  A constant-thrust
prediction (the closed forms; the numerical flight without a curve) is refused
alone above ``FLAT_RESIDUAL_APOGEE_LIMIT`` of the apogee, and its C_D comes
with a warning when its residuals exceed ten times the noise: it then also
absorbs what the average thrust gets wrong.  (The coast alone fixes only the coasting
ballistic coefficient W_c/(σ·C_D·A); a C_D from it needs the coasting weight,
which a worksheet for another motor does not have: the number would look like a
measurement and not be one.)

Single-stage rockets (clustered or not), as Experiment 2.  numpy only.
"""

from __future__ import annotations

import math
from dataclasses import field
from typing import ClassVar

import numpy as np

from tr10tui.errors import InputError
from tr10tui.flightlog.events import WINDOW_S, analyse_flight
from tr10tui.flightlog.smoothing import despike, merge_duplicates
from tr10tui.physics import density_ratio
from tr10tui.physics.atmosphere import Atmosphere
from tr10tui.records import record
from tr10tui.studies.checks import check_number, require_area, require_single_stage
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import TEMPERATURE_RANGE_F
from tr10tui.studies.rocket import StudyRocket
from tr10tui.studies.trace_predictions import (
    WHAT,
    ClosedFormPrediction,
    Curve,
    NumericalPrediction,
    first_crossing,
    flat_curve,
    worksheet_curve,
)

__all__ = ["CD_RANGE", "METHODS", "Curve", "LogAlignment", "MethodFit", "TraceFit", "align_log",
           "fit_trace", "flat_curve", "worksheet_curve"]

#: The C_Ds searched [unitless].
CD_RANGE = (0.05, 3.0)
#: C_Ds scanned at once by the closed forms; flights flown in the numerical scan.
CLOSED_FORM_GRID = 241
NUMERICAL_GRID = 9
#: Golden-section search: stop when the bracket is narrower than this [unitless] (a
#: quarter of the smallest standard error the tests' logs give) ...
GOLDEN_TOLERANCE = 5e-4
#: ... or after this many steps (the widest bracket, 3, is below 5e-4 after 19).
GOLDEN_ITERATIONS = 40
#: The alignment height: at least this [ft] and this many times the log's noise.
ALIGN_HEIGHT_FT = 30.0
ALIGN_NOISE = 10.0
#: The pad's level is the mean of the samples from this long before the aligned lift-off
#: to this long before it [s], when there are at least this many of them, and their mean
#: and spread are within this many times the log's noise, or this many feet, of zero
#: (a log that starts in a pressure disturbance, or in the air, keeps its own zero).
PAD_S = 2.0
PAD_GAP_S = 0.05
MIN_PAD_SAMPLES = 5
PAD_NOISE = 5.0
PAD_FLOOR_FT = 5.0
#: The window starts this long after the prediction's burnout [s].
WINDOW_MARGIN_S = 0.1
#: Fewest samples, and shortest span [s], of a coast window worth fitting.
MIN_WINDOW_SAMPLES = 10
MIN_WINDOW_S = 0.5
#: Not this motor's flight: a burnout further from the motor's than the larger of these
#: [s], [fraction of the motor's]; an apogee above this multiple of the drag-free one;
#: a best fit whose rms residual exceeds the larger of these multiples of the log's
#: noise and of its apogee [unitless].
BURNOUT_TOLERANCE_S = 0.3
BURNOUT_TOLERANCE = 0.2
APOGEE_LIMIT = 1.1
RESIDUAL_NOISE_LIMIT = 10.0
RESIDUAL_APOGEE_LIMIT = 0.02
#: A constant thrust cannot follow a real motor's coast that closely (the tests'
#: synthetic flights leave it 1 to 2.3 % of the apogee): its limit [unitless].
FLAT_RESIDUAL_APOGEE_LIMIT = 0.05
#: The two predictions, in the order they are reported.
METHODS = ("numerical", "closed-form")

_INVPHI = (math.sqrt(5.0) - 1.0) / 2.0


@record(frozen=True)
class MethodFit:
    """The C_D one prediction gives the logged coast (or why it gives none).

    Times are from the prediction's lift-off placed on the log (``lift_off_s``,
    on the log's clock).
    """

    method: str  #: "numerical" or "closed-form"
    flown_by: str  #: the prediction in words
    cd: float | None  #: [unitless]; None when refused
    cd_uncertainty: float | None  #: standard error, both terms [unitless]
    cd_noise_error: float | None  #: the residual-scatter term [unitless]
    cd_lift_off_error: float | None  #: the alignment term [unitless]
    lift_off_s: float | None  #: the aligned lift-off, on the log's clock [s]
    window_s: tuple | None  #: the fitted span, from lift-off [s]
    samples: int  #: samples in the window
    rms_ft: float | None  #: rms residual at the fit [ft]
    autocorrelation: float | None  #: lag-1 autocorrelation of the residuals [unitless]
    predicted_apogee_ft: float | None  #: the prediction's apogee at the fit [ft]
    predictions: int  #: C_Ds evaluated by the search
    iterations: int  #: golden-section steps taken
    refused: str | None = None

    JSON_FIELDS: ClassVar[tuple] = (
        "method", "flown_by", "cd", "cd_uncertainty", "cd_noise_error", "cd_lift_off_error",
        "lift_off_s", ("window_s", "window_list"), "samples", "rms_ft", "autocorrelation",
        "predicted_apogee_ft", "predictions", "iterations", "refused")

    @property
    def window_list(self):
        return None if self.window_s is None else list(self.window_s)

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


@record
class TraceFit:
    """One log fitted: what the log shows, each prediction's C_D, or why there is none.

    The log's events are :func:`~tr10tui.flightlog.analyse_flight`'s (times from
    the lift-off it finds).
    """

    source: str  #: the log's file
    apogee_ft: float | None  #: logged apogee [ft]
    apogee_time_s: float | None  #: [s]
    burnout_time_s: float | None  #: logged burnout (velocity peak) [s]
    ejection_time_s: float | None  #: [s]
    noise_ft: float | None  #: the log's noise σ [ft]
    align_height_ft: float | None = None  #: H₁ [ft]
    pad_level_ft: float = 0.0  #: the pad samples' mean, taken off every sample [ft]
    fits: dict[str, MethodFit] = field(default_factory=dict)
    refused: str | None = None  #: why the log cannot be fitted at all
    warnings: list[str] = field(default_factory=list)

    JSON_FIELDS: ClassVar[tuple] = (
        "source", "apogee_ft", "apogee_time_s", "burnout_time_s", "ejection_time_s",
        "noise_ft", "align_height_ft", "pad_level_ft", ("methods", "fit_list"), "refused", "warnings")

    def reason(self, method: str) -> str | None:
        """Why ``method`` gives no C_D; None when it gives one."""
        if self.refused:
            return self.refused
        found = self.fits.get(method)
        if found is None:
            return f"{self.source}: the {method} prediction was not flown"
        return found.refused

    @property
    def fit_list(self):
        return [self.fits[m] for m in METHODS if m in self.fits]

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


# ----------------------------------------------------------------------------- the fit


def fit_trace(log, rocket: StudyRocket, curve: Curve | None = None, *,
              temperature_f: float | None = None, cd_range=CD_RANGE,
              methods=METHODS, window_s: float = WINDOW_S) -> TraceFit:
    """The C_D that best fits the coast of a logged flight (see the module's description).

    Parameters
    ----------
    log : tr10tui.flightlog.FlightLog
        As :func:`~tr10tui.flightlog.read_flight_log` gives it.
    rocket : StudyRocket
        The worksheet's rocket: one stage (clustered or not), with a body diameter.
    curve : Curve, optional
        The stage's thrust curve for the numerical prediction (:func:`worksheet_curve`);
        without one it flies :func:`flat_curve`.
    temperature_f : float, optional
        The launch temperature [°F]; default: the worksheet's site temperature.
    cd_range : (float, float)
        The C_Ds searched [unitless].
    methods : sequence of str
        Any of :data:`METHODS`.
    window_s : float
        The smoothing window the log's events are found with [s].

    Returns
    -------
    TraceFit
        :attr:`TraceFit.refused` says why when the log cannot be this rocket's
        flight on this motor, or holds no coast to fit; each method's own refusal
        is in its :class:`MethodFit`.

    Raises
    ------
    tr10tui.errors.InputError
        A multi-stage rocket, no body diameter, a bad range or method.
    """
    require_single_stage(rocket, WHAT)
    area = require_area(rocket, WHAT)
    lo, hi = (float(x) for x in cd_range)
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo < hi):
        raise InputError(f"the C_D range must be two numbers 0 < low < high, not {cd_range!r}",
                         "cd_range")
    unknown = [m for m in methods if m not in METHODS]
    if unknown or not methods:
        raise InputError(f"unknown method {unknown[0] if unknown else '(none)'!r}: the methods "
                         f"are {', '.join(METHODS)}", "method")
    if temperature_f is not None:
        temperature_f = check_number(temperature_f, "the launch temperature", "°F",
                                     low=TEMPERATURE_RANGE_F[0], high=TEMPERATURE_RANGE_F[1],
                                     field="temperature_f")
    temp = rocket.site_temperature_f if temperature_f is None else temperature_f
    sigma = rocket.sigma if temperature_f is None else \
        float(density_ratio(rocket.site_altitude_ft, temp))
    models = [m for m in (NumericalPrediction(rocket, area, curve or flat_curve(rocket),
                                     Atmosphere(rocket.site_altitude_ft, temp)),
                          ClosedFormPrediction(rocket, area, sigma)) if m.method in methods]
    a = analyse_flight(log, window_s=window_s)
    out = TraceFit(str(log.source), a.apogee_ft, a.apogee_time_s, a.burnout_time_s,
                   a.ejection_time_s, a.noise_ft, warnings=list(a.warnings))
    nominal = min(max(rocket.cd or 0.75, lo), hi)
    try:
        boosts = [m.boost(nominal) for m in models]
        aligned = align_log(log, a, lambda x: float(models[0].rise(nominal, x)),
                            [b[1] for b in boosts])
        t, h, height, crossing = aligned.time_s, aligned.altitude_ft, aligned.height_ft, \
            aligned.crossing_s
        out.pad_level_ft = aligned.pad_level_ft
        lift_offs = [None if crossing is None else crossing - float(m.rise(nominal, height))
                     for m in models]
        why = _mismatch(a, rocket, models, boosts[0][2], lift_offs[0], height)
    except InputError as err:  # the worksheet's rocket cannot fly
        why = str(err)
    if why is not None:
        out.refused = f"{log.source}: {why}"
        return out
    out.align_height_ft = height
    origin = a.lift_off_time_s or 0.0
    end = a.apogee_time_s + origin
    if a.ejection_time_s is not None and a.ejection_time_s + origin < end:
        end = a.ejection_time_s + origin - float(np.median(np.diff(t)))
    near = np.abs(t - crossing) <= 0.1
    rate = np.polyfit(t[near], h[near], 1)[0] if np.count_nonzero(near) >= 3 else 0.0
    timing = a.noise_ft / rate if rate > 0 else 0.0
    for model, boost, lift_off in zip(models, boosts, lift_offs, strict=True):
        real = model.method == "numerical" and model.real
        share = RESIDUAL_APOGEE_LIMIT if real else FLAT_RESIDUAL_APOGEE_LIMIT
        limit = max(RESIDUAL_NOISE_LIMIT * a.noise_ft, share * a.apogee_ft)
        found = _fit(model, t, h, (lift_off + boost[0] + WINDOW_MARGIN_S, end), lift_off,
                     crossing, height, (lo, hi), limit, a.noise_ft, timing, log.source)
        out.fits[model.method] = found
        if real and found.refused and found.rms_ft is not None:
            # The motor's own curve cannot give this coast: the log is not its flight.
            out.refused = (f"{found.refused}; this log was not flown by this rocket on its "
                           f"{rocket.stages[0].designation}: no C_D fitted")
            return out
        if found.cd is not None and found.rms_ft > RESIDUAL_NOISE_LIMIT * a.noise_ft:
            out.warnings.append(
                f"the {model.method} prediction follows the trace only to {found.rms_ft:.0f} ft "
                f"rms (the log's noise is {a.noise_ft:.1f} ft): its C_D also absorbs what the "
                "prediction gets wrong" + ("" if real else " (here: a constant thrust in place "
                                           "of the motor's curve)"))
    return out


def _samples(log, analysis):
    """The log's samples on its own clock, duplicates averaged and spikes replaced."""
    t, h, _ = merge_duplicates(log.time_s, log.altitude_ft)
    h, _ = despike(h, analysis.noise_ft)
    return t, h


@record(frozen=True, eq=False)
class LogAlignment:
    """A log made ready for a prediction's lift-off to be placed on its clock (:func:`align_log`).

    A prediction that takes ``rise`` seconds from its lift-off to ``height_ft`` lifts
    off at ``crossing_s - rise`` on the log's clock (:meth:`lift_off_s`).
    """

    time_s: np.ndarray  #: the log's samples, its own clock [s]
    altitude_ft: np.ndarray  #: duplicates averaged, spikes replaced, the pad's level off [ft]
    height_ft: float  #: the alignment height H₁ [ft]
    crossing_s: float | None  #: when the samples first pass H₁ [s, log clock]; None: never
    pad_level_ft: float  #: the pad samples' mean, taken off every sample [ft]

    def lift_off_s(self, rise_s: float) -> float | None:
        """The lift-off, on the log's clock [s], of a prediction ``rise_s`` from lift-off to H₁."""
        return None if self.crossing_s is None else self.crossing_s - float(rise_s)


def align_log(log, analysis, rise, burnout_altitudes_ft) -> LogAlignment:
    """The log's samples and where they pass the alignment height (the module's description).

    Parameters
    ----------
    log : tr10tui.flightlog.FlightLog
    analysis : tr10tui.flightlog.FlightAnalysis
        ``analyse_flight(log)`` (its noise σ).
    rise : callable
        ``rise(height)``: the (first) prediction's time from its lift-off to ``height`` [s],
        to find the pad's samples before it.
    burnout_altitudes_ft : sequence of float
        The predictions' burnout altitudes [ft]: H₁ is at most half of each.

    Returns
    -------
    LogAlignment
        H₁ = max(``ALIGN_HEIGHT_FT``, ``ALIGN_NOISE``·σ), at most half a burnout altitude;
        the pad levelled when its samples are quiet, the crossing found again after.
    """
    t, h = _samples(log, analysis)
    height = min([max(ALIGN_HEIGHT_FT, ALIGN_NOISE * analysis.noise_ft)]
                 + [0.5 * float(b) for b in burnout_altitudes_ft])
    crossing = first_crossing(t, h, height)
    level = 0.0
    if crossing is not None:  # level the pad on its own samples, then align again
        before = crossing - float(rise(height))
        pad = (t >= before - PAD_S) & (t <= before - PAD_GAP_S)
        quiet = max(PAD_NOISE * analysis.noise_ft, PAD_FLOOR_FT)
        if np.count_nonzero(pad) >= MIN_PAD_SAMPLES and abs(h[pad].mean()) <= quiet \
                and h[pad].std() <= quiet:
            level = float(h[pad].mean())
            h = h - level
            crossing = first_crossing(t, h, height)
    return LogAlignment(t, h, height, crossing, level)


def _mismatch(a, rocket, models, peak, lift_off, height) -> str | None:
    """Why the log cannot be this rocket's flight on this motor, or None.

    ``peak`` is the first model's velocity peak from its lift-off, ``lift_off`` that
    lift-off aligned on the log's clock [s] (the first model is the real curve when it
    is flown: its burnout is the motor's).
    """
    if a.apogee_ft is None:
        return "the log shows no apogee (it ends climbing), so there is no coast to fit"
    if lift_off is None:
        return f"the log never climbs through {height:.0f} ft from below: no lift-off to align at"
    designation = rocket.stages[0].designation
    if a.burnout_time_s is not None:
        logged = a.burnout_time_s + (a.lift_off_time_s or 0.0) - lift_off
        if abs(logged - peak) > max(BURNOUT_TOLERANCE_S, BURNOUT_TOLERANCE * peak):
            return (f"the log burns out {logged:.2f} s after lift-off, the worksheet's "
                    f"{designation} at {peak:.2f} s (the velocity peak of its "
                    f"{models[0].method} flight): this log was not flown on this motor; no C_D "
                    "fitted (fit it against a worksheet of the motor it flew on)")
    free = 0.0
    for m in models:
        try:
            free = max(free, m.drag_free_apogee())
        except InputError:  # a drag-free curve flight leaving the troposphere: no bound
            free = math.inf
    if a.apogee_ft > APOGEE_LIMIT * free:
        return (f"the log's apogee of {a.apogee_ft:.0f} ft is above the {free:.0f} ft this rocket "
                f"reaches on its {designation} with no drag at all: this log was not flown by "
                "this rocket on this motor; no C_D fitted")
    return None


def _golden(f, lo, hi, tol=GOLDEN_TOLERANCE, steps=GOLDEN_ITERATIONS):
    """Golden-section search for a minimum of ``f`` on [lo, hi]: (x, f(x), steps taken)."""
    c, d = hi - _INVPHI * (hi - lo), lo + _INVPHI * (hi - lo)
    fc, fd = f(c), f(d)
    taken = 0
    while hi - lo > tol and taken < steps:
        taken += 1
        if fc < fd:
            hi, d, fd = d, c, fc
            c = hi - _INVPHI * (hi - lo)
            fc = f(c)
        else:
            lo, c, fc = c, d, fd
            d = lo + _INVPHI * (hi - lo)
            fd = f(d)
    return (c, fc, taken) if fc < fd else (d, fd, taken)


def _fit(model, t, h, window, lift_off, crossing, height, cd_range, limit, noise, timing,
         source) -> MethodFit:
    """Least squares of ``model`` against the log's samples in ``window`` (log clock)."""
    keep = (t >= window[0]) & (t <= window[1])
    t, h = t[keep], h[keep]
    n = int(t.size)
    lo, hi = cd_range
    count, taken = [0], 0
    span = (window[0] - lift_off, window[1] - lift_off)

    def sse(cds):
        count[0] += np.size(cds)
        heights, _, _ = model.predict(cds, t, crossing, height)
        return ((heights - h) ** 2).sum(axis=1)

    def refuse(reason, rms=None):
        return MethodFit(model.method, model.flown_by, None, None, None, None, lift_off, span, n,
                         rms, None, None, count[0], taken,
                         f"{source}: the {model.method} prediction: {reason}")

    if n < MIN_WINDOW_SAMPLES or span[1] - span[0] < MIN_WINDOW_S:
        return refuse(f"the coast from {span[0]:.2f} s to {span[1]:.2f} s after lift-off holds "
                      f"{n} samples: too little to fit (at least {MIN_WINDOW_SAMPLES} over "
                      f"{MIN_WINDOW_S:g} s)")
    try:
        grid = np.linspace(lo, hi, CLOSED_FORM_GRID) if model.method == "closed-form" \
            else np.geomspace(lo, hi, NUMERICAL_GRID)
        i = int(np.argmin(sse(grid)))
        cd, best, taken = _golden(lambda x: float(sse(x)[0]), grid[max(i - 1, 0)],
                                  grid[min(i + 1, grid.size - 1)])
        if cd - lo < 2 * GOLDEN_TOLERANCE or hi - cd < 2 * GOLDEN_TOLERANCE:
            return refuse(f"the best fit lies at the edge of the C_D range searched ({lo:g} to "
                          f"{hi:g}): no C_D in it gives the logged coast", math.sqrt(best / n))
        step = 0.01 * cd
        heights, velocity, tops = model.predict([cd - step, cd, cd + step], t, crossing, height)
    except InputError as err:
        return refuse(str(err))
    rms = math.sqrt(best / n)
    if rms > limit:
        return refuse(f"the best fit (C_D {cd:.3f}) leaves {rms:.0f} ft rms between the trace and "
                      f"the prediction, against the log's noise of {noise:.1f} ft: this rocket on "
                      "this motor does not fly this trace", rms)
    residual = h - heights[1]
    jac = (heights[2] - heights[0]) / (2.0 * step)
    jj = float(jac @ jac)
    if not (math.isfinite(jj) and jj > 0):
        return refuse(f"the prediction does not change with C_D near {cd:.3f}: no uncertainty "
                      "can be given", rms)
    rho = float(residual[:-1] @ residual[1:] / (residual @ residual)) if best > 0 else 0.0
    rho = min(max(rho, 0.0), 0.9)
    noise_error = math.sqrt(best / (n - 1) * (1.0 + rho) / (1.0 - rho) / jj)
    lift_off_error = timing * abs(float(jac @ velocity[1])) / jj
    return MethodFit(model.method, model.flown_by, float(cd),
                     math.hypot(noise_error, lift_off_error), noise_error, lift_off_error,
                     lift_off, span, n, rms, rho, float(tops[1]), count[0], taken)
