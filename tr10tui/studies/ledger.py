"""What each TR-10 assumption costs: a ledger from the report's closed-form answer to the best one.

:func:`ledger` takes a solved worksheet and relaxes the report's assumptions one
at a time, each row flying the rocket once more (docs/model.md §4.5, §8.6):

1. ``closed``: TR-10's closed form on the worksheet's motor figures (the report's
   for a catalogue motor, a motor file's totals): the work area's own answer;
2. ``closed-today``: when a stage flies a catalogue motor (the report's 1970s
   figures), the same closed form on today's measured totals of that motor (the
   bundled library's curve: its impulse over its burn time, its weights);
3. ``curve``: the real thrust curve with the mass burning off
   (:func:`tr10tui.physics.thrust_curve.fly_stages`, the site's density all the way up);
4. ``atmosphere``: the density falling with height as in the standard atmosphere,
   with the launch rod (:func:`tr10tui.physics.atmosphere_flight.fly_through_atmosphere`).

Each row gives the apogee, the coast time and the change from the row above
(ft and %).  Beside the chain, ``closed-average-altitude`` is the report's own
refinement of the closed form (the density at the flight's average altitude,
:func:`tr10tui.physics.average_altitude.average_altitude_flight`), its change
measured from row 1, the answer it refines.  A row that cannot be computed (no
measured curve for a stage, a flight the model refuses) is listed with the reason.

The best estimate is the fullest row computed, with its burnout, the speed off
the rod, and the delay it recommends; :attr:`BestEstimate.delay_advice` says in a
sentence when that delay is not the one the report's method picks, and why.

numpy only (through the physics); no textual, no rich.
"""

from __future__ import annotations

import math
from dataclasses import asdict, replace
from typing import NamedTuple

from tr10tui.catalog.designations import best_delay, code_of, with_delay
from tr10tui.errors import InputError, Tr10Error
from tr10tui.physics.atmosphere import Atmosphere
from tr10tui.physics.atmosphere_flight import fly_through_atmosphere
from tr10tui.physics.average_altitude import average_altitude_flight
from tr10tui.physics.launch_rod import rod_exit_speed
from tr10tui.physics.stack import StageNumbers, Why, fly_stack, ignition_weights
from tr10tui.physics.thrust_curve import StageCurve, fly_stages
from tr10tui.records import record
from tr10tui.worksheet.verdict import _discontinued_delays

__all__ = ["DEFAULT_ROD_LENGTH_FT", "MODELS", "BestEstimate", "Ledger", "LedgerRow",
           "NotComputed", "air_of", "ledger", "measured_stages", "rod_length_ft", "stage_curve"]

#: The launch rod when the worksheet names none [ft].
DEFAULT_ROD_LENGTH_FT = 3.0

#: The rows' models, in the ledger's order; the refinement last, beside the chain.
MODELS = ("closed", "closed-today", "curve", "atmosphere", "closed-average-altitude")

_WORDS = {
    "closed-today": "today's measured motor totals",
    "curve": "real thrust curve, mass burning off",
    "atmosphere": "air thinning with height, {rod:g} ft rod",
    "closed-average-altitude": "refinement of 1: K at the average altitude",
}
#: Each model in a few words, for the best estimate.
_NAMES = {"closed": "TR-10's closed form", "closed-today": "the closed form on today's totals",
          "curve": "the real thrust curve", "atmosphere": "real curve, thinning air"}
#: What a row relaxes, for the delay sentence ("… +0.4 s from the real thrust curve").
_CAUSES = {"closed-today": "today's measured totals", "curve": "the real thrust curve",
           "atmosphere": "the thinning air"}


@record(frozen=True)
class LedgerRow:
    """One row: a model's flight, and how far it moves the answer from the row it follows."""

    model: str  #: one of :data:`MODELS`
    assumption: str  #: the row in words
    apogee_ft: float
    coast_time_s: float  #: top-stage burnout to apogee [s]
    burnout_altitude_ft: float
    burnout_velocity_fps: float
    change_ft: float | None  #: apogee − the compared row's apogee [ft] (None: the first row)
    change_percent: float | None  #: that, in % of the compared row's apogee
    compared_with: str | None  #: the model the change is measured from
    note: str | None = None  #: where its numbers came from, in words


@record(frozen=True)
class NotComputed:
    """A row the ledger could not compute, and why."""

    model: str
    assumption: str
    reason: str


@record(frozen=True)
class BestEstimate:
    """The fullest model computed: its flight and the delay it recommends."""

    model: str
    apogee_ft: float
    coast_time_s: float
    burnout_altitude_ft: float
    burnout_velocity_fps: float
    rod_exit_speed_fps: float | None  #: None: the rocket never climbs the rod's length
    rod_length_ft: float
    rod_exit_model: str  #: the model the rod speed comes from ("atmosphere" or "closed")
    recommended_delay_s: float | None  #: the made delay closest to this coast time [s]
    recommended_motor: str | None
    #: The report marks the recommended motor (or its delay) no longer made.
    recommended_no_longer_made: bool
    #: A sentence when this delay is not the one the report's method picks, else None.
    delay_advice: str | None

    @property
    def recommended_words(self) -> str | None:
        """"the A8-4 (no longer made)", as step 8 writes a recommendation."""
        if self.recommended_motor is None:
            return None
        return f"the {self.recommended_motor}" + (" (no longer made)"
                                                   if self.recommended_no_longer_made else "")


@record(frozen=True)
class Ledger:
    """Result of :func:`ledger`."""

    rows: tuple  #: :class:`LedgerRow` of the chain, report's answer first, fullest last
    refinement: LedgerRow | None  #: the report's average-altitude refinement of row 1
    not_computed: tuple  #: :class:`NotComputed`, in :data:`MODELS` order
    best_estimate: BestEstimate

    def row(self, model: str) -> LedgerRow | None:
        """The row of ``model`` (the refinement too), or None when it was not computed."""
        return next((r for r in self.all_rows if r.model == model), None)

    @property
    def all_rows(self) -> tuple:
        """The chain, then the refinement."""
        return self.rows + ((self.refinement,) if self.refinement else ())

    def to_json(self) -> dict:
        """``"ledger"`` (rows, refinement last), ``"ledger_not_computed"``, ``"best_estimate"``."""
        return {"ledger": [asdict(r) for r in self.all_rows],
                "ledger_not_computed": [asdict(n) for n in self.not_computed],
                "best_estimate": asdict(self.best_estimate)}

    def page_lines(self) -> list[tuple[str, str]]:
        """The solution page's "What each assumption costs" (kinds as the page's ``page_lines``).

        The chain's rows numbered 1, 2, …, each change from the row above; the
        refinement last, its change from row 1.
        """
        rows = self.all_rows
        width = max(len(r.assumption) for r in rows) + 3
        out = [("step", "What each assumption costs"),
               ("line", f"{'':<{width}}  apogee  coast  change"),
               ("line", f"{'':<{width}}  {'[ft]':>6}  {'[s]':>5}  [ft] (%)")]
        for k, r in enumerate(rows, start=1):
            label = (f"{k:<3}" if r in self.rows else "   ") + r.assumption
            change = ("" if r.change_ft is None else
                      f"{r.change_ft:+5.0f} ({r.change_percent:+.1f}%)")
            out.append(("line", f"{label:<{width}}  {r.apogee_ft:>6.0f}  {r.coast_time_s:>5.1f}  "
                                f"{change}".rstrip()))
        out += [("note", f"{r.assumption}: {r.note}") for r in rows if r.note]
        reasons = dict.fromkeys(n.reason for n in self.not_computed)
        out += [("note", "Not computed: " + ", ".join(n.assumption for n in self.not_computed
                                                      if n.reason == why) + f": {why}")
                for why in reasons]
        b = self.best_estimate
        rod = ("" if b.rod_exit_speed_fps is None else
               f"; off the {b.rod_length_ft:g} ft rod at {b.rod_exit_speed_fps:.0f} ft/s"
               + (" (by the closed form)" if b.rod_exit_model != b.model else ""))
        delay = "" if b.recommended_motor is None else f"; fly {b.recommended_words}"
        out.append(("result", f"Best estimate ({_NAMES[b.model]}): apogee {b.apogee_ft:.0f} ft, coast "
                              f"{b.coast_time_s:.1f} s{rod}{delay}"))
        if b.delay_advice:
            out.append(("note", b.delay_advice))
        return out


def rod_length_ft(ws) -> float:
    """The launch rod [ft]: the worksheet's ``[site] rod_length_ft``, else 3 ft.

    The one place the ledger reads it (the key is being added to the file schema:
    read whichever spelling the worksheet carries).

    Raises
    ------
    InputError
        A length that is not a finite number of 0 ft or more.
    """
    site = getattr(ws, "site", None)
    for value in (getattr(ws, "rod_length_ft", None), getattr(ws, "site_rod_length_ft", None),
                  getattr(site, "rod_length_ft", None)):
        if value is not None:
            break
    else:
        return DEFAULT_ROD_LENGTH_FT
    try:
        length = float(value)
    except (TypeError, ValueError):
        length = math.nan
    if not (math.isfinite(length) and length >= 0):
        raise InputError(f"site.rod_length_ft must be a number of feet, 0 or more, not {value!r}",
                         field="site.rod_length_ft")
    return length


def stage_curve(stage, checked, base_dir=None):
    """A stage's measured thrust curve: ``(EngMotor, where from)``, or ``(None, why not)``.

    ``stage`` is the worksheet's :class:`~tr10tui.worksheet.model.Stage`, ``checked``
    its :class:`~tr10tui.worksheet.solution.CheckedStage`.  A stage on today's motors or
    a motor file flies the curve its numbers came from
    (:func:`tr10tui.worksheet.stage_motor.stage_curve`); a stage on the report's 1970s
    figures flies the bundled library's Estes curve of the same motor (with the stage's
    delay when a file lists it, else any).  A stage that overrides the thrust or the burn
    time has no curve: no measurement is that motor.
    """
    from tr10tui.catalog.library import find_library_motor
    from tr10tui.worksheet.stage_motor import stage_curve as measured_curve

    motor = checked.motor
    if stage.thrust_oz is not None or stage.burn_s is not None:
        return None, (f"the {motor.designation}'s thrust or burn time is overridden "
                      "(thrust_oz, burn_s), so no measured curve is its motor")
    try:
        curve = measured_curve(checked)
        if curve is not None:
            return curve, f"{motor.source}"
        try:
            found = find_library_motor(motor.designation, "Estes")
        except Tr10Error:  # the curve does not depend on the delay: any file of the motor
            found = find_library_motor(code_of(motor.designation), "Estes")
    except (Tr10Error, OSError, ValueError) as err:
        return None, f"no measured curve of the {motor.designation} in the bundled library ({err})"
    return found.curve(), f"{found.file}, {found.data_source} data"


class _Stacks(NamedTuple):
    """A solved worksheet's stages as the ledger's rows fly them."""

    curves: list  #: (EngMotor or None, where from or why not) per stage
    today: list  #: StageNumbers: a catalogue motor's on its library totals (overrides kept)
    notes: list  #: today's totals beside the report's, per catalogue motor
    flown: list  #: StageCurve per stage ([] when a stage has no curve)
    blocked: str  #: why the curve rows cannot be flown ("" when they can)
    blocked_today: str  #: why the closed form on today's totals cannot be ("" when it can)


def _stacks(solution, base_dir) -> _Stacks:
    if not getattr(solution, "ok", False) or solution.results is None:
        first = solution.first_problem() if hasattr(solution, "first_problem") else ""
        raise InputError(f"the worksheet cannot be flown: {first or 'it is not complete'}")
    ws, inputs = solution.worksheet, solution.inputs
    curves = [stage_curve(s, c, base_dir) for s, c in zip(ws.stages, inputs.stages, strict=True)]

    def lacking(catalogue_only):
        return "; ".join(f"stage {k}: {why}" if len(curves) > 1 else why
                         for k, ((curve, why), c) in enumerate(zip(curves, inputs.stages,
                                                                   strict=True), start=1)
                         if curve is None and (c.motor.source == "catalogue" or not catalogue_only))

    today, notes = _today(ws, inputs, curves)
    blocked = lacking(False)
    weights = ignition_weights(inputs.empty_weight_oz,
                               [st.count * st.motor_weight_oz + st.airframe_oz for st in today])
    flown = [] if blocked else [
        StageCurve(w, st.propellant_oz, curve.times_s, tuple(curve.thrusts_oz), st.count)
        for w, st, (curve, _) in zip(weights, today, curves, strict=True)]
    return _Stacks(curves, today, notes, flown, blocked, lacking(True))


def measured_stages(solution, base_dir=None) -> list[StageCurve]:
    """The solved worksheet's stages on their measured curves, as the ledger's rows 3–4 fly them.

    Each stage's curve from :func:`stage_curve`; the weights today's (a catalogue
    motor's from its library file, the worksheet's overrides kept).

    Raises
    ------
    InputError
        The worksheet did not solve, or a stage has no measured curve (the message says why).
    """
    stacks = _stacks(solution, base_dir)
    if stacks.blocked:
        raise InputError(f"no measured thrust curve to fly: {stacks.blocked}", field="stage")
    return stacks.flown


def air_of(solution, uniform=False) -> Atmosphere:
    """The standard atmosphere above the worksheet's site (its altitude and temperature)."""
    inputs = solution.inputs
    return Atmosphere(inputs.site_altitude_ft, inputs.site_temperature_f, uniform=uniform)


def ledger(solution, base_dir=None, *, uniform_air=False) -> Ledger:
    """The ledger of a solved worksheet (module docstring).

    Parameters
    ----------
    solution : tr10tui.worksheet.solution.Solution
        ``solve(ws, base_dir)``'s result, without problems.
    base_dir : path, optional
        The worksheet's folder (motor files are relative to it).
    uniform_air : bool
        Hold the site's density in the ``atmosphere`` row too (a check: the row is
        then the ``curve`` row's flight, integrated through the coast).

    Raises
    ------
    InputError
        The worksheet did not solve; a bad launch-rod length.
    """
    stacks = _stacks(solution, base_dir)
    ws, inputs, results = solution.worksheet, solution.inputs, solution.results
    rod = rod_length_ft(ws)
    sources = {st.motor.source for st in inputs.stages}
    figures = ("the report's figures" if sources == {"catalogue"} else
               "the motor file's totals" if "catalogue" not in sources else
               "the worksheet's figures")
    rows = [LedgerRow("closed", f"TR-10's closed form, {figures}", float(results.apogee_ft),
                      float(results.coast_time_s), float(results.burnout_altitude_ft),
                      float(results.burnout_velocity_fps), None, None, None)]
    missing = []

    def attempt(model, words, fly, blocked):
        if blocked:
            missing.append(NotComputed(model, words, blocked))
            return None
        try:
            return fly()
        except (Tr10Error, ValueError) as err:
            missing.append(NotComputed(model, words, str(err)))
            return None

    if "catalogue" in sources:
        words = _WORDS["closed-today"]
        flight = attempt("closed-today", words, lambda: _closed(inputs, stacks.today),
                         stacks.blocked_today)
        if flight is not None:
            rows.append(_row("closed-today", words, flight, rows, note="; ".join(stacks.notes)))
    flight = attempt("curve", _WORDS["curve"],
                     lambda: fly_stages(stacks.flown, inputs.cda_in2, inputs.sigma),
                     stacks.blocked)
    if flight is not None:
        rows.append(_row("curve", _WORDS["curve"], flight, rows))
    words = _WORDS["atmosphere"].format(rod=rod)
    full = attempt("atmosphere", words, lambda: fly_through_atmosphere(
        stacks.flown, inputs.cda_in2, air_of(solution, uniform_air), rod), stacks.blocked)
    if full is not None:
        rows.append(_row("atmosphere", words, full, rows))
    refinement = _refinement(solution, rows[0], missing)
    best = _best_estimate(solution, rows, full, rod)
    return Ledger(tuple(rows), refinement, tuple(missing), best)


def _today(ws, inputs, curves):
    """The stages' numbers, a catalogue motor's from its library curve (overrides kept), and
    a note for each such motor: today's totals beside the report's."""
    out, notes = [], []
    for stage, checked, (curve, where) in zip(ws.stages, inputs.stages, curves, strict=True):
        m = checked.motor
        if m.source == "catalogue" and curve is not None:
            weight = m.weight_oz if stage.motor_weight_oz is not None else curve.weight_oz
            prop = m.propellant_oz if stage.propellant_oz is not None else curve.propellant_oz
            numbers = (weight, prop, curve.average_thrust_oz, curve.burn_s)
            notes.append(f"{m.code} from {where}: T {numbers[2]:.1f} oz for {numbers[3]:.2f} s, "
                         f"W_p {prop:.3f} oz, motor {weight:.3f} oz (the report's: "
                         f"{m.thrust_oz:g} oz for {m.burn_s:g} s, W_p {m.propellant_oz:g} oz, "
                         f"motor {m.weight_oz:.3f} oz)")
        else:
            numbers = (m.weight_oz, m.propellant_oz, m.thrust_oz, m.burn_s)
        out.append(StageNumbers(checked.count, *(float(x) for x in numbers), checked.airframe_oz))
    return out, list(dict.fromkeys(notes))


def _closed(inputs, stages):
    flight = fly_stack(inputs.empty_weight_oz, stages, inputs.cda_in2, inputs.sigma)
    if flight.why == Why.NO_LIFT_OFF:
        raise InputError("on these totals the closed form cannot lift the rocket off: the "
                         "average thrust does not exceed the average weight", field="stage")
    if not flight.ok:
        raise InputError(f"on these totals stage {flight.failed_stage} stops climbing before "
                         "it burns out", field="stage")
    return flight


def _row(model, words, flight, rows, note=None) -> LedgerRow:
    before = rows[-1]
    apogee = float(flight.apogee_ft)
    change = apogee - before.apogee_ft
    return LedgerRow(model, words, apogee, float(flight.coast_time_s),
                     float(flight.burnout_altitude_ft), float(flight.burnout_velocity_fps),
                     change, 100.0 * change / before.apogee_ft, before.model, note)


def _refinement(solution, first: LedgerRow, missing) -> LedgerRow | None:
    """The report's average-altitude refinement of row 1 (the worksheet's own figures)."""
    inputs = solution.inputs
    words = _WORDS["closed-average-altitude"]
    stages = [StageNumbers(st.count, st.motor.weight_oz, st.motor.propellant_oz,
                           st.motor.thrust_oz, st.motor.burn_s, st.airframe_oz)
              for st in inputs.stages]
    try:
        flight = average_altitude_flight(inputs.empty_weight_oz, stages, inputs.cda_in2,
                                         air_of(solution))
    except (Tr10Error, ValueError) as err:
        missing.append(NotComputed("closed-average-altitude", words, str(err)))
        return None
    note = (f"the report's own suggestion, the closed form of 1 with K {flight.density_ratio:.4f}"
            f" at {flight.average_height_ft:.0f} ft above the site, half the apogee (K "
            f"{flight.site_density_ratio:.4f} at the site; {flight.iterations} "
            f"pass{'es' if flight.iterations > 1 else ''}); its change "
            "is from row 1")
    return _row("closed-average-altitude", words, flight, [first], note=note)


def _best_estimate(solution, rows, full, rod) -> BestEstimate:
    best = rows[-1]
    if full is not None:
        speed, rod_model = full.rod_exit_speed_fps, "atmosphere"
    else:
        first = solution.stages[0]
        speed = float(rod_exit_speed(first.beta_t, first.a, rod, first.altitude_gain_ft,
                                     first.burnout_velocity_fps, solution.results.beta_c))
        speed, rod_model = (None if not math.isfinite(speed) or rod == 0 else speed), "closed"
    top = solution.inputs.stages[-1].motor
    delay = None if math.isnan(top.delay_s) else best_delay(top.delays, best.coast_time_s)
    motor = None if delay is None else with_delay(top.designation, delay)
    gone = motor is not None and (top.discontinued or delay in _discontinued_delays(top))
    estimate = BestEstimate(best.model, best.apogee_ft, best.coast_time_s,
                            best.burnout_altitude_ft, best.burnout_velocity_fps, speed, rod,
                            rod_model, None if delay is None else float(delay), motor, gone, None)
    return replace(estimate, delay_advice=_delay_advice(solution, rows, estimate))


def _delay_advice(solution, rows, estimate: BestEstimate) -> str | None:
    """A sentence when the fullest model picks another delay than the report's method."""
    picked = solution.results.recommended_motor
    if estimate.recommended_motor is None or picked in (None, estimate.recommended_motor):
        return None
    best, first = rows[-1], rows[0]
    parts = []
    for before, row in zip(rows, rows[1:], strict=False):
        shift = row.coast_time_s - before.coast_time_s
        if abs(shift) >= 0.05:
            parts.append(f"{shift:+.1f} s from {_CAUSES[row.model]}")
    why = ", ".join(parts) if parts else "small changes that add up"
    return (f"The fullest model ({_NAMES[best.model]}) gives a coast of {best.coast_time_s:.1f} s, not the "
            f"{first.coast_time_s:.1f} s of the report's method: fly {estimate.recommended_words},"
            f" not the {picked} the report's method picks, because the coast moves by "
            f"{best.coast_time_s - first.coast_time_s:+.1f} s ({why}).")
