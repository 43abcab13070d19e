"""The flier's checks: what a rocketeer checks before flying, as warnings that never block.

docs/model.md §5.8.  :func:`flier_checks` makes each check it has the numbers for
and returns every one (:class:`~tr10tui.worksheet.solution.FlierCheck`, passed
or not); :func:`warnings_of` turns the failed ones into the solution's warnings.

* ``fit``: each stage's motor, or its cluster of N motors side by side (the
  circle-packing width :func:`tr10tui.catalog.tubes.cluster_width`), fits the body
  tube's inside diameter.  Not checked (``passed`` None, no warning) where the
  tube's inside diameter or the motor's diameter is not known.
* ``thrust-to-weight``: lift-off thrust N·T over the lift-off weight W_actual at
  least :data:`~tr10tui.worksheet.limits.MIN_THRUST_TO_WEIGHT` : 1.
* ``rod-speed``: the speed leaving the launch rod (``[site] rod_length_ft``, 3 ft
  by default) at least :data:`~tr10tui.worksheet.limits.MIN_ROD_SPEED_FPS`, by
  the closed form of :func:`tr10tui.physics.launch_rod.rod_exit_speed` (its scalar
  twin, so no numpy) on the first stage's β_t and a.
* ``v2-drag``: the fastest burnout speed at most
  :data:`~tr10tui.worksheet.limits.MAX_V2_DRAG_FPS`, up to which the report's V²
  drag holds.
* ``nar-lift-off-weight``, ``nar-propellant``, ``nar-impulse``: the NAR Model
  Rocket Safety Code's limits on the whole rocket (every motor of every stage).
* ``delay``: a delay flown that the motor's data do not list.

Also here: :func:`booster_warnings`, the warning for a lower stage whose motor is
not a booster (TR-10's assumption 9), in the words it always had.
"""

from __future__ import annotations

import math
from functools import partial

from tr10tui.catalog.tubes import CLUSTER_PACKING, cluster_width
from tr10tui.physics.scalar import rod_exit_speed
from tr10tui.units import G_PER_OZ, IN_PER_MM, N_PER_OZF
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.designated_motor import delay_words
from tr10tui.worksheet.limits import (
    MAX_V2_DRAG_FPS,
    MIN_ROD_SPEED_FPS,
    MIN_THRUST_TO_WEIGHT,
    NAR_MAX_IMPULSE_NS,
    NAR_MAX_LIFT_OFF_G,
    NAR_MAX_PROPELLANT_G,
)
from tr10tui.worksheet.solution import CheckedInputs, FlierCheck, SolutionWarning

__all__ = ["CHECK_KINDS", "booster_warnings", "flier_checks", "warnings_of"]

#: Every kind of check, in the order they are made.
CHECK_KINDS = ("fit", "thrust-to-weight", "rod-speed", "v2-drag", "nar-lift-off-weight",
               "nar-propellant", "nar-impulse", "delay")


def _stage(k: int, n: int) -> str:
    return "" if n == 1 else f"stage {k}: "


def flier_checks(inputs: CheckedInputs, flight=None, lift_off_oz=None) -> list[FlierCheck]:
    """Every check the inputs (and the flight, when there is one) allow.

    Parameters
    ----------
    inputs : CheckedInputs
        A stage whose motor or count is None is left out of the checks that need it.
    flight : tr10tui.physics.stack.StackFlight, optional
        The scalar flight (``ok``); without it the rod, drag and thrust checks are not made.
    lift_off_oz : float, optional
        W_actual, the lift-off weight [oz] (step 1's).
    """
    stages = [st for st in inputs.stages if st.motor is not None and st.count is not None]
    whole = len(stages) == len(inputs.stages) and bool(stages)
    out = [_fit(inputs, st, k) for k, st in enumerate(inputs.stages, start=1)
           if st.motor is not None and st.count is not None]
    flown = flight is not None and flight.ok
    if flown and lift_off_oz is not None:
        out.append(_thrust_to_weight(inputs, flight, lift_off_oz))
        if inputs.rod_length_ft is not None:  # None: a bad length, a problem of its own
            out.append(_rod_speed(inputs, flight))
        out.append(_v2_drag(flight))
    if whole and lift_off_oz is not None:
        out += _nar(stages, lift_off_oz)
    n = len(inputs.stages)
    for k, st in enumerate(inputs.stages, start=1):
        if st.motor is not None:
            check = _delay(st.motor, k, n)
            if check is not None:
                out.append(check)
    return out


def warnings_of(checks) -> list[SolutionWarning]:
    """The failed checks as the solution's warnings (their words, their kinds)."""
    return [SolutionWarning(c.kind, c.message) for c in checks if c.passed is False]


def _fit(inputs: CheckedInputs, st, k: int) -> FlierCheck:
    m, count, n = st.motor, st.count, len(inputs.stages)
    tube = inputs.tube
    if tube is None or tube.inside_diameter_in is None:
        return FlierCheck("fit", None, partial(_fit_words, k, n, m, count, tube, None, None))
    if m.diameter_mm is None or count not in CLUSTER_PACKING:
        return FlierCheck("fit", None, partial(_fit_words, k, n, m, count, tube, None, None))
    need_in = cluster_width(count, m.diameter_mm) * IN_PER_MM
    inside = tube.inside_diameter_in
    fits = need_in <= inside + 1e-9
    return FlierCheck("fit", fits, partial(_fit_words, k, n, m, count, tube, need_in, fits),
                      need_in, inside)


def _fit_words(k, n, m, count, tube, need_in, fits) -> str:
    head = _stage(k, n)
    what = f"the {m.code}" if count == 1 else f"{count} {m.code} motors side by side"
    if tube is None or tube.inside_diameter_in is None:
        name = "the body tube" if tube is None else f"the {tube.name}"
        return f"{head}the fit of {what} in {name} was not checked: its inside diameter is not known"
    if need_in is None:
        return (f"{head}the fit of {what} in the {tube.name} was not checked: the motor's "
                "diameter is not known")
    inside = tube.inside_diameter_in
    size = f"{fmt.given(m.diameter_mm)} mm"
    across = size if count == 1 else \
        f"{size} each, {need_in:.3f} in across packed as tightly as circles pack"
    fit, fail = ("fits", "does not fit") if count == 1 else ("fit", "do not fit")
    if fits:
        return f"{head}{what} ({across}) {fit} the {tube.name} ({fmt.given(inside)} in inside)"
    return (f"{head}{what} ({across}) {fail} the {tube.name}, {fmt.given(inside)} in inside: "
            "choose a wider tube or fewer, smaller motors")


def _thrust_to_weight(inputs, flight, lift_off_oz) -> FlierCheck:
    first = flight.stages[0]
    thrust = float(first.thrust_oz)  # N·T
    ratio = thrust / lift_off_oz
    passed = ratio >= MIN_THRUST_TO_WEIGHT
    return FlierCheck("thrust-to-weight", passed,
                      partial(_thrust_to_weight_words, ratio, thrust, lift_off_oz, passed),
                      ratio, MIN_THRUST_TO_WEIGHT)


def _thrust_to_weight_words(ratio, thrust, lift_off_oz, passed) -> str:
    words = (f"lift-off thrust-to-weight {ratio:.1f}:1 ({fmt.quantity(thrust, 'oz')} of average "
             f"thrust for {fmt.quantity(lift_off_oz, 'oz')})")
    if passed:
        return words
    return (f"{words} is below {MIN_THRUST_TO_WEIGHT:g}:1: the rocket leaves the pad slowly; "
            "choose a stronger motor or a lighter rocket")


def _rod_speed(inputs, flight) -> FlierCheck:
    rod = inputs.rod_length_ft
    first = flight.stages[0]
    one = len(flight.stages) == 1
    speed = rod_exit_speed(float(first.beta_t), float(first.a), rod,
                           float(first.gain_ft), float(first.burnout_velocity_fps),
                           float(flight.beta_c) if one else math.inf)
    if rod > float(first.gain_ft) and not one:
        speed = math.nan  # left while the second stage burns: not this closed form's case
    if not math.isfinite(speed):
        return FlierCheck("rod-speed", None, partial(_rod_words, rod, None, None))
    passed = speed >= MIN_ROD_SPEED_FPS
    return FlierCheck("rod-speed", passed, partial(_rod_words, rod, speed, passed), speed,
                      MIN_ROD_SPEED_FPS)


def _rod_words(rod, speed, passed) -> str:
    if speed is None:
        return (f"the speed leaving the {fmt.given(rod)} ft launch rod was not checked: the rod "
                "is longer than the first stage's climb")
    words = f"the rocket leaves the {fmt.given(rod)} ft launch rod at {speed:.0f} ft/s"
    if passed:
        return words
    return (f"{words}, below the {MIN_ROD_SPEED_FPS:g} ft/s its fins need to steer: use a "
            "longer rod, a stronger motor or a lighter rocket")


def _v2_drag(flight) -> FlierCheck:
    speeds = [float(s.burnout_velocity_fps) for s in flight.stages]
    fastest = max(speeds)
    k = speeds.index(fastest) + 1
    passed = fastest <= MAX_V2_DRAG_FPS
    return FlierCheck("v2-drag", passed, partial(_v2_words, fastest, k, len(speeds), passed),
                      fastest, MAX_V2_DRAG_FPS)


def _v2_words(fastest, k, n, passed) -> str:
    where = "" if n == 1 else f" (stage {k})"
    words = f"burnout speed {fastest:.0f} ft/s{where}"
    if passed:
        return words
    return (f"{words} is above the {MAX_V2_DRAG_FPS:g} ft/s up to which the report's V² drag "
            "holds ('quite reasonable up to 700 ft/sec'): the answer is less sure")


def _nar(stages, lift_off_oz) -> list[FlierCheck]:
    grams = lift_off_oz * G_PER_OZ
    propellant = sum(st.count * st.motor.propellant_oz for st in stages) * G_PER_OZ
    impulse = sum(st.count * st.motor.thrust_oz * st.motor.burn_s for st in stages) * N_PER_OZF
    return [FlierCheck(kind, value <= limit, partial(_nar_words, kind, value, limit, lift_off_oz),
                       value, limit)
            for kind, value, limit in (("nar-lift-off-weight", grams, NAR_MAX_LIFT_OFF_G),
                                       ("nar-propellant", propellant, NAR_MAX_PROPELLANT_G),
                                       ("nar-impulse", impulse, NAR_MAX_IMPULSE_NS))]


def _nar_words(kind, value, limit, lift_off_oz) -> str:
    if kind == "nar-lift-off-weight":
        words = f"lift-off weight {value:.0f} g ({fmt.quantity(lift_off_oz, 'oz')})"
    elif kind == "nar-propellant":
        words = f"propellant {value:.1f} g"
    else:
        words = f"total impulse {value:.1f} N·s"
    unit = "N·s" if kind == "nar-impulse" else "g"
    code = "the NAR Model Rocket Safety Code's"
    if value <= limit:
        return f"{words}, within {code} {limit:g} {unit}"
    return f"{words} is beyond {code} {limit:g} {unit}: this is not a model rocket"


def _delay(m, k: int, n: int) -> FlierCheck | None:
    """A delay flown that the motor's data do not list (None when none is flown)."""
    if m.plugged or m.delay_open or not math.isfinite(m.delay_s) or not m.delays:
        return None
    listed = m.delay_s in m.delays
    return FlierCheck("delay", listed, partial(_delay_words, m, k, n, listed), m.delay_s)


def _delay_words(m, k: int, n: int, listed: bool) -> str:
    if m.data_set == "current":
        where = f"today's {m.maker} {m.code} ({m.source_file})"
    elif m.data_set == "file":
        where = f"the {m.code} in {m.source_file}"
    else:
        where = f"the report's {m.code}"
    delay = fmt.given(m.delay_s)
    if listed:
        return f"{_stage(k, n)}{where} is made with a {delay} s delay"
    return (f"{_stage(k, n)}{where} is made with {delay_words(list(m.delays))}, not {delay} s: "
            f"the {delay} s delay is flown as given (drilled, or set on an adjustable delay?)")


def booster_warnings(inputs: CheckedInputs, flight) -> list[SolutionWarning]:
    """A lower stage that burnt out climbing with a motor that is not a booster (-0)."""
    n = len(inputs.stages)
    flown = n if flight.ok else flight.failed_stage - 1  # stages that burnt out climbing
    out = []
    for k, st in enumerate(inputs.stages[:-1], start=1):
        m = st.motor
        if k > flown:
            continue
        if m.delay_s > 0:
            out.append(SolutionWarning(
                "booster-delay",
                f"stage {k}'s {m.designation} has a {fmt.given(m.delay_s)} s delay: "
                "TR-10 assumes the next stage lights at burnout, which needs a booster (-0) "
                "motor"))
        elif m.delay_open and 0 not in m.delays:
            out.append(SolutionWarning(
                "booster-delay",
                f"stage {k}'s {m.code} is made with {delay_words(list(m.delays))}, none a "
                "booster: TR-10 assumes the next stage lights at burnout, which needs a "
                "booster (-0) motor"))
    return out
