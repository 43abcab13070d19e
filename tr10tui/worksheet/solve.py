"""Fill in a worksheet's work area: the report's numbered steps, with words.

:func:`solve` checks every input first (:func:`tr10tui.worksheet.checks.check`),
flies what the inputs allow (:func:`tr10tui.physics.stack.fly_stack`, the one
stage chainer), and writes out the steps of :mod:`tr10tui.worksheet.steps`.
It never raises for bad input: each problem is a :class:`Problem` naming its
field, and a step that depends on a bad value is *blocked* with the reason,
while the steps that do not depend on it are still filled in.
"""

from __future__ import annotations

from pathlib import Path

from tr10tui.physics.scalar import STOPS_CLIMBING_MESSAGE
from tr10tui.physics.stack import StageNumbers, Why, fly_stack, ignition_weights
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.checks import check
from tr10tui.worksheet.flier_checks import booster_warnings, flier_checks, warnings_of
from tr10tui.worksheet.limits import MAX_MOTORS_PER_STAGE, MAX_STAGES
from tr10tui.worksheet.model import Worksheet
from tr10tui.worksheet.solution import (
    CheckedInputs,
    InputGroup,
    MotorData,
    Problem,
    Quantity,
    Results,
    Solution,
    StageResult,
    Step,
    Verdict,
    VerdictKind,
)
from tr10tui.worksheet.stage_motor import stage_words
from tr10tui.worksheet.steps import blocking_problem, cda_far, spec_for, write_steps
from tr10tui.worksheet.verdict import NEAR_APOGEE_S, delay_check

__all__ = [
    "MAX_MOTORS_PER_STAGE",
    "MAX_STAGES",
    "NEAR_APOGEE_S",
    "MotorData",
    "Problem",
    "Quantity",
    "Solution",
    "StageResult",
    "Step",
    "Verdict",
    "VerdictKind",
    "solve",
]

_FLIGHT = (InputGroup.WEIGHTS, InputGroup.MOTOR, InputGroup.DRAG, InputGroup.SITE,
           InputGroup.THRUST)
_STEP2, _STEP8 = spec_for("2"), spec_for("8")


def solve(ws: Worksheet, base_dir: str | Path | None = None) -> Solution:
    """Check ``ws`` and fill in its work area (see the module docstring).

    ``base_dir`` is the folder motor files are relative to (the worksheet's).  The
    numbers, verdict, warnings and flier's checks are worked out here; the steps'
    words when first read (``sol.steps``, ``sol.step("2")``: :class:`Solution`).
    """
    inputs, problems = check(ws, base_dir)
    sol = Solution(worksheet=ws, problems=problems, steps=[], sigma=inputs.sigma, inputs=inputs,
                   motor_data=inputs.motor_data)
    groups = {p.group for p in problems}
    weights = flight = None
    if not groups & {InputGroup.WEIGHTS, InputGroup.MOTOR}:
        weights = ignition_weights(
            inputs.empty_weight_oz, [st.count * st.motor.weight_oz + st.airframe_oz
                                     for st in inputs.stages])
    stage_warnings = []
    if not groups & set(_FLIGHT):
        flight = _fly(inputs, problems)
        stage_warnings = booster_warnings(inputs, flight)
    # Step 8 is worked out exactly when nothing blocks it (a flight that failed is a problem).
    if blocking_problem(_STEP8, problems) is None:
        _delay_check(sol, flight, inputs)
    # The steps', in the order they would write them: step 2's far C_DA.
    far = cda_far(inputs) if blocking_problem(_STEP2, problems) is None else None
    lift_off = weights[0] if weights else None
    # A flier's check of numbers the checks refused would judge nonsense (an impulse of
    # 1e308 oz × 1e308 s): the checks wait until the inputs are right.
    sol.checks = [] if sol.problems else flier_checks(inputs, flight, lift_off)
    # The steps' (typed C_DA), then the stages', then the flier's checks.
    sol.warnings = ([far] if far is not None else []) + stage_warnings + warnings_of(sol.checks)
    if flight is not None and flight.ok:
        sol.stages = _stage_results(inputs, flight)
    # The words of the steps when they are read, from what the solve saw (copies of the
    # lists a caller may change afterwards).
    sol.defer_steps(write_steps(inputs, dict(ws.report), tuple(problems), weights, flight,
                                sol.verdict))
    return sol


def _fly(inputs: CheckedInputs, problems: list[Problem]):
    """The stack's flight; a stage it cannot fly becomes a problem (group ``thrust``)."""
    stages = [StageNumbers(st.count, st.motor.weight_oz, st.motor.propellant_oz,
                           st.motor.thrust_oz, st.motor.burn_s, st.airframe_oz)
              for st in inputs.stages]
    flight = fly_stack(inputs.empty_weight_oz, stages, inputs.cda_in2, inputs.sigma)
    n = len(stages)
    if flight.why == Why.NO_LIFT_OFF:
        first = flight.stages[0]
        problems.append(Problem(
            "stage[1].motor",
            f"the rocket cannot lift off: {fmt.given(first.thrust_oz)} oz of average thrust does "
            f"not exceed its {fmt.quantity(first.thrust_weight_oz, 'oz3')} average weight while "
            "thrusting", InputGroup.THRUST))
    elif flight.why == Why.STOPS_CLIMBING:
        k = flight.failed_stage  # an upper stage: (A1) flies whatever lifts off
        problems.append(Problem(f"stage[{k}].motor", f"{stage_words(k, n)}{STOPS_CLIMBING_MESSAGE}",
                                InputGroup.THRUST))
    return flight


def _delay_check(sol: Solution, flight, inputs: CheckedInputs) -> None:
    """Step 8's verdict, and the solution's numbers with it."""
    top = inputs.stages[-1].motor
    verdict = delay_check(top, flight.burnout_altitude_ft, flight.beta_c,
                          flight.burnout_velocity_fps, flight.coast_time_s, flight.apogee_ft)
    sol.verdict = verdict
    plugged = verdict.kind == VerdictKind.PLUGGED
    sol.results = Results(
        burnout_altitude_ft=flight.burnout_altitude_ft,
        burnout_velocity_fps=flight.burnout_velocity_fps,
        beta_c=flight.beta_c,
        coast_altitude_ft=flight.coast_altitude_ft,
        coast_time_s=flight.coast_time_s,
        apogee_ft=flight.apogee_ft,
        # A plugged motor has no delay: null, and when to deploy by other means.
        delay_s=None if plugged else verdict.delay_s,
        deploy_at_s=verdict.delay_s if plugged else None,
        recommended_delay_s=verdict.recommended_delay_s,
        recommended_motor=verdict.recommended_designation,
        ejection_altitude_ft=verdict.ejection_altitude_ft,
        ejection_velocity_fps=verdict.ejection_velocity_fps,
        delay_chosen=verdict.delay_chosen,
    )


def _stage_results(inputs: CheckedInputs, flight) -> list[StageResult]:
    out = []
    for k, (st, f) in enumerate(zip(inputs.stages, flight.stages, strict=True), start=1):
        m = st.motor
        out.append(StageResult(
            number=k, motor=m.designation, count=st.count, motor_weight_oz=m.weight_oz,
            propellant_oz=m.propellant_oz, thrust_oz=m.thrust_oz, burn_s=m.burn_s,
            ignition_weight_oz=f.ignition_weight_oz, w_i_oz=f.ignition_weight_oz / st.count,
            beta_t=f.beta_t, a=f.a, ignition_velocity_fps=f.ignition_velocity_fps,
            altitude_gain_ft=f.gain_ft, burnout_velocity_fps=f.burnout_velocity_fps,
            motor_data=m.data_set, motor_source=m.source_file, maker=m.maker,
            total_impulse_ns=m.total_impulse_ns))
    return out

