"""The work area's steps: one table the solver, the workbook and the figures read, and a
builder per step that writes it out in the report's words.

:data:`STEPS` lists the eight steps of TR-10's work area (and
:func:`upper_stage_spec` the report's per-stage (C1)/(C2) step 4.k of a
multi-stage rocket): number, name, the figures F7 opens, the results with their
units (shown as "S_B = —" while the step is blocked) and the input groups it
depends on.  :func:`blocking_problem` is the one rule for what is blocked: a
step is blocked exactly when an input group it depends on has a problem.

The builders take a :class:`Work` (the checked inputs and the flight) and return
a filled :class:`~tr10tui.worksheet.solution.Step`; the numbers come from
:func:`tr10tui.physics.stack.fly_stack`, never from here.
"""

from __future__ import annotations

import math
from dataclasses import field

from tr10tui.records import record
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet import substituted as sub
from tr10tui.worksheet.limits import MAX_STAGES
from tr10tui.worksheet.solution import (
    CheckedInputs,
    InputGroup,
    Problem,
    Quantity,
    SolutionWarning,
    Step,
)

__all__ = [
    "MOTOR_CHARTS",
    "STEPS",
    "StepSpec",
    "Work",
    "blocked_step",
    "blocking_problem",
    "build",
    "cda_far",
    "figure_text",
    "spec_for",
    "step_specs",
    "upper_stage_spec",
    "write_steps",
]

#: In :attr:`StepSpec.figures` and ``reads``: the first stage's motor charts ("5A", "5B"), or
#: for a motor the report has no chart for, "motor-A" / "motor-B" (figures only).
MOTOR_CHARTS = "motor"

_W, _M, _D, _S, _T, _DELAY = (InputGroup.WEIGHTS, InputGroup.MOTOR, InputGroup.DRAG,
                             InputGroup.SITE, InputGroup.THRUST, InputGroup.DELAY)
_FLIGHT = (_W, _M, _D, _S, _T)


@record(frozen=True)
class StepSpec:
    """One step of the work area, as the report's form lays it out."""

    number: str  #: "1" … "8"; "4.2", "4.3" for the upper stages
    name: str
    figures: tuple[str, ...]  #: the figures F7 opens, the first first (see MOTOR_CHARTS)
    reads: tuple[str, ...]  #: the charts the step's text reads off (named in its heading)
    results: tuple[tuple[str, str], ...]  #: (label, unit) of each result
    depends: tuple[InputGroup, ...]  #: in InputGroup order
    formula: str = ""  #: the heading's formula while the step is not worked out


STEPS = (
    StepSpec("1", "Weights", (), (), (("W_I", "oz"),), (_W, _M),
             "W_I = rocket empty weight + engine weight"),
    StepSpec("2", "Drag form factor", ("2",), ("2",), (("C_DA", "in²"),), (_D,),
             "C_DA = C_D × πd²/4"),
    StepSpec("3", "Thrusting β", ("1",), (), (("β_t", "oz/in²"),), _FLIGHT,
             "β_t = (W_I − ½W_p)/(C_DA × K)"),
    StepSpec("4", "Burnout altitude and velocity", (MOTOR_CHARTS,), (MOTOR_CHARTS,),
             (("S_B", "ft"), ("V_B", "ft/s")), _FLIGHT),
    StepSpec("5", "Coasting β", ("1",), (), (("β_c", "oz/in²"),), _FLIGHT),
    StepSpec("6", "Coasting altitude", ("11A", "11B"), ("11A",), (("S_C", "ft"),), _FLIGHT),
    StepSpec("7", "Apogee point", (), (), (("Apogee", "ft"),), _FLIGHT),
    StepSpec("8", "Coasting time and the delay check", ("11B", "11A"), ("11B",),
             (("t_c", "s"),), _FLIGHT + (_DELAY,)),
)
_BY_NUMBER = {s.number: s for s in STEPS}


def upper_stage_spec(k: int) -> StepSpec:
    """Step 4.k: stage ``k``'s (C1), (C2) from the burnout of the stage below (k ≥ 2)."""
    return StepSpec(f"4.{k}", f"Stage {k} thrusting", (), (),
                    ((f"S_B{k}", "ft"), (f"V_B{k}", "ft/s")), _FLIGHT)


def spec_for(number: str) -> StepSpec:
    """The spec of step ``number`` ("1" … "8", "4.2", "4.3").

    Raises
    ------
    KeyError
        For a step the work area does not have.
    """
    number = str(number).strip()
    if number in _BY_NUMBER:
        return _BY_NUMBER[number]
    major, _, minor = number.partition(".")
    if major == "4" and minor.isdigit() and 2 <= int(minor) <= MAX_STAGES:
        return upper_stage_spec(int(minor))
    raise KeyError(f"no step {number!r}")


def step_specs(n_stages: int) -> tuple[StepSpec, ...]:
    """The steps of a rocket of ``n_stages`` stages, in order (4.2 … after 4)."""
    uppers = tuple(upper_stage_spec(k) for k in range(2, min(n_stages, MAX_STAGES) + 1))
    return STEPS[:4] + uppers + STEPS[4:]


def blocking_problem(spec: StepSpec, problems: list[Problem]) -> Problem | None:
    """The problem that blocks the step: of the first group it depends on that has one.

    None when the step can be worked out.
    """
    for group in spec.depends:
        for p in problems:
            if p.group == group:
                return p
    return None


def figure_text(spec: StepSpec, inputs: CheckedInputs | None) -> str | None:
    """The heading's "Figure 5A / Figure 5B": the charts the step reads, or None."""
    if not spec.reads:
        return None
    if MOTOR_CHARTS not in spec.reads:
        return " / ".join(f"Figure {k}" for k in spec.reads)
    keys = []
    for key in spec.reads:
        if key == MOTOR_CHARTS:
            first = inputs.stages[0].motor if inputs is not None and inputs.stages else None
            keys.extend(first.figures if first is not None else ())
        else:
            keys.append(key)
    return " / ".join(f"Figure {k}" for k in keys) if keys else None


def blocked_step(spec: StepSpec, reason: str, inputs: CheckedInputs | None) -> Step:
    """The step, not worked out: its heading and why."""
    return Step(spec.number, spec.name, spec.formula, figure=figure_text(spec, inputs),
                blocked=reason, depends=spec.depends)


@record
class Work:
    """What the builders read: the checked inputs, the flight, the report's readings."""

    inputs: CheckedInputs
    report: dict
    ignition_weights: list | None = None  #: from tr10tui.physics.stack.ignition_weights
    flight: object | None = None  #: a scalar tr10tui.physics.stack.StackFlight
    #: The symbols defined so far: each is defined once, where the work area first uses it.
    defs: sub.Definitions = field(default_factory=sub.Definitions)
    _below: str | None = field(default=None, repr=False)

    @property
    def n(self) -> int:
        return len(self.inputs.stages)

    @property
    def standard(self) -> bool:
        return self.inputs.standard_site

    def cda_decimals(self) -> int:
        """A typed C_DA is shown as the report prints it (0.55); a computed one with 3 places."""
        typed = self.inputs.typed_cda_in2
        if typed is None:
            return 3
        return max(2, len(fmt.given(typed).partition(".")[2]))

    def below(self) -> str:
        """The β denominator: "0.33 in²", or "(0.1955 in² × 0.785)" off the standard site."""
        if self._below is None:
            cda = fmt.quantity(self.inputs.cda_in2, "in²", self.cda_decimals())
            self._below = cda if self.standard else f"({cda} × {self.inputs.sigma:.3f})"
        return self._below

    def k_mark(self) -> str:
        """The β formula's denominator: "C_DA", or "(C_DA × K)" off the standard site."""
        return "C_DA" if self.standard else "(C_DA × K)"

    def k_text(self) -> str:
        i = self.inputs
        return (f"K = {i.sigma:.3f} (the density factor at {fmt.given(i.site_altitude_ft)} ft and "
                f"{fmt.given(i.site_temperature_f)} °F; 1 at sea level and 59 °F)")


def write_steps(inputs: CheckedInputs, report: dict, problems, ignition_weights=None,
                flight=None, verdict=None):
    """The work area's steps in order, each written when the iterator reaches it.

    Parameters
    ----------
    inputs : CheckedInputs
    report : dict
        The report's readings (``Worksheet.report``), shown beside the results.
    problems : sequence of Problem
        Every problem of the solution: they decide which steps are blocked.
    ignition_weights, flight
        As :class:`Work` holds them (None where the problems allow no flight).
    verdict : Verdict, optional
        Step 8's delay check (:func:`tr10tui.worksheet.verdict.delay_check`), its last line.

    Yields
    ------
    Step
        "1" … "4", "4.2" … and "5" … "8" (:func:`step_specs`), blocked or worked out.
    """
    work = Work(inputs, report, ignition_weights, flight)
    for spec in step_specs(len(inputs.stages)):
        problem = blocking_problem(spec, problems)
        if problem is not None:
            yield blocked_step(spec, problem.message, inputs)
            continue
        step = build(spec, work)
        if spec.number == "8":
            step.verdict = verdict
            step.lines.append(verdict.message)
        yield step


def build(spec: StepSpec, work: Work) -> Step:
    """The worked-out step ``spec`` (which no problem blocks)."""
    if spec.number.startswith("4.") and spec.number != "4":
        return _thrust(spec, work, int(spec.number.partition(".")[2]))
    return _BUILDERS[spec.number](spec, work)


def _new(spec: StepSpec, work: Work, formula: str = "") -> Step:
    return Step(spec.number, spec.name, formula, figure=figure_text(spec, work.inputs),
                depends=spec.depends)


# --------------------------------------------------------------------------- step 1


def _weights(spec: StepSpec, work: Work) -> Step:
    i = work.inputs
    s1 = _new(spec, work)
    motors = [st.motor for st in i.stages]
    counts = [st.count for st in i.stages]
    airframes = [st.airframe_oz for st in i.stages]
    n = len(motors)
    if i.diameter_in is not None:
        label = f"{i.tube.name}, " if i.tube is not None else ""
        s1.lines.append(f"Body diameter = {label}{fmt.given(i.diameter_in)} in.")
    s1.lines.append(f"Rocket empty weight = {fmt.given(i.empty_weight_oz)} oz.")
    for k, (m, c) in enumerate(zip(motors, counts, strict=True), start=1):
        head = f"Stage {k}: " if n > 1 else ""
        engines = f"{c} engines" if c > 1 else "Engine"
        each = " each" if c > 1 else ""
        gone = " (no longer available)" if m.discontinued else ""
        s1.lines.append(f"{head}{engines} = {m.designation}{gone}")
        s1.lines.append(f"    {m.data_words}")
        s1.lines.append(f"    Weight = {fmt.given(m.weight_oz)} oz.{each}")
        s1.lines.append(f"    Propellant weight = {fmt.number(m.propellant_oz, 3)} oz.{each}")
        if airframes[k - 1]:
            s1.lines.append(f"    Booster airframe = {fmt.given(airframes[k - 1])} oz.")
        s1.notes.extend(m.notes)
    lift_off = work.ignition_weights[0]
    c1 = counts[0]
    if n == 1 and c1 == 1:
        s1.formula = "W_I = Rocket empty weight + Engine weight"
        s1.lines.append(f"W_I = {fmt.given(i.empty_weight_oz)} oz. + "
                        f"{fmt.given(motors[0].weight_oz)} oz.")
        s1.lines.append(f"    = {fmt.quantity(lift_off, 'oz')}")
    else:
        s1.formula = "W_actual = Rocket empty weight + engine weights;  W_I = W_actual / N"
        parts = [fmt.given(i.empty_weight_oz) + " oz."]
        for m, c, af in zip(motors, counts, airframes, strict=True):
            parts.append(f"{c}({fmt.given(m.weight_oz)} oz.)" if c > 1
                         else f"{fmt.given(m.weight_oz)} oz.")
            if af:
                parts.append(f"{fmt.given(af)} oz.")
        s1.lines.append("W_actual = " + " + ".join(parts))
        s1.lines.append(f"         = {fmt.quantity(lift_off, 'oz')}")
        if c1 > 1:
            s1.lines.append(f"W_I = W_actual / N = {fmt.quantity(lift_off, 'oz')} / {c1}")
            s1.lines.append(f"    = {fmt.quantity(lift_off / c1, 'oz')}")
        s1.results.append(Quantity("w_actual_oz", "W_actual", lift_off, "oz", 2, 0.01))
    s1.results.append(Quantity("w_i_oz", "W_I", lift_off / c1, "oz", 2, 0.01,
                               work.report.get("w_i_oz")))
    return s1


# --------------------------------------------------------------------------- step 2


def cda_far(inputs: CheckedInputs) -> SolutionWarning | None:
    """Step 2's warning: a typed C_DA more than 25 % from C_D·πd²/4 of the body (or None).

    For checked drag inputs (no drag problem); None when no C_DA is typed or the body's
    C_D or diameter is not given.
    """
    cd, d, cda = inputs.cd, inputs.diameter_in, inputs.typed_cda_in2
    if cda is None or cd is None or d is None:
        return None
    computed = cd * math.pi * d * d / 4.0
    if abs(cda - computed) <= 0.25 * computed:
        return None
    return SolutionWarning(
        "cda-far", f"the typed C_DA {fmt.given(cda)} in² is far from the "
        f"{fmt.quantity(computed, 'in²', 3)} this body and C_D give: clear C_DA to use C_D × the body's area")


def _drag(spec: StepSpec, work: Work) -> Step:
    i = work.inputs
    s2 = _new(spec, work, spec.formula)
    d, cd, cda = i.diameter_in, i.cd, i.cda_in2
    if i.typed_cda_in2 is not None:
        s2.formula = "C_DA as read from Figure 2 (or measured)"
        s2.lines.append(f"C_DA = {fmt.quantity(cda, 'in²', work.cda_decimals())}")
        if cd is not None and d is not None:
            computed = cd * math.pi * d * d / 4.0
            s2.notes.append(
                f"C_D × πd²/4 = {fmt.given(cd)} × π × ({fmt.given(d)} in.)²/4 = "
                f"{fmt.quantity(computed, 'in²', 3)}; the typed C_DA is used")
            far = cda_far(i)
            if far is not None:
                s2.notes.append(str(far))
    else:
        s2.lines.append(f"C_DA = {fmt.given(cd)} × π × ({fmt.given(d)} in.)²/4")
        s2.lines.append(f"     = {fmt.quantity(cda, 'in²', 3)}")
    s2.results.append(Quantity("cda_in2", "C_DA", cda, "in²", work.cda_decimals(), 0.05,
                               work.report.get("cda_in2")))
    return s2


# --------------------------------------------------------------------------- steps 3, 4, 4.k


def _thrust(spec: StepSpec, work: Work, k: int) -> Step:
    """Step 3 (k = 1) or 4.k: the stage's β_t and a, and for k ≥ 2 its (C1), (C2)."""
    st = work.inputs.stages[k - 1]
    m, c = st.motor, st.count
    f = work.flight.stages[k - 1]
    w, w_thrust, thrust, beta_t, a = (f.ignition_weight_oz, f.thrust_weight_oz, f.thrust_oz,
                                      f.beta_t, f.a)
    s3 = _new(spec, work)
    prop = fmt.number(m.propellant_oz, 3)
    # The weight the stage lights with: W_I of a single motor, W_actual of a cluster, W_k above.
    weight = f"W_{k}" if k > 1 else "W_I" if c == 1 else "W_actual"
    half, n_half = (f"{c}({prop} oz./2)", "N·½W_p") if c > 1 else (f"½({prop} oz.)", "½W_p")
    beta_formula = f"β_t = ({weight} − {n_half}) / {work.k_mark()}"
    s3.formula = "Thrusting " + beta_formula
    top = f"{fmt.number(w, 2)} oz. − {half}"
    below = work.below()
    s3.lines += [f"= ({top}) / {below}", f"= {fmt.quantity(w_thrust, 'oz3')} / {below}",
                 f"= {fmt.quantity(beta_t, 'oz/in²')}"]
    if not work.standard:
        s3.notes.append(work.k_text())
    s3.results.append(Quantity("beta_t", "β_t", beta_t, "oz/in²", 2, 0.03,
                               work.report.get("beta_t") if k == 1 else None))
    each = fmt.given(m.thrust_oz)
    total = f"{c} × {each} oz." if c > 1 else f"{fmt.given(thrust)} oz."
    s3.lines.append(f"a = {'N·' if c > 1 else ''}T/({weight} − {n_half}) − 1 = {total} / "
                    f"{fmt.quantity(w_thrust, 'oz3')} − 1 = {a:.2f} g")
    s3.lines += work.defs.define(("a", "a: the drag-free acceleration, in g's"))
    s3.lines += work.defs.define(
        ("T", f"T: the motor's average thrust, total impulse / burn time ({each} ozf for the "
              f"{m.code})"),
        *((("N", "N: the motors burning together in the stage"),) if c > 1 else ()))
    s3.results.append(Quantity("a", "a", a, "g's", 2, 0.03))
    if k == 1:
        return s3
    velocity, gain, v_out = f.ignition_velocity_fps, f.gain_ft, f.burnout_velocity_fps
    s3.formula = "(C1), (C2) with the stage's β, a and V_B of the stage below"
    s3.lines[:0] = [f"Weight at ignition {weight} = {fmt.quantity(w, 'oz')} (stages below "
                    "dropped)", beta_formula]
    s3.lines += sub.upper_stage_lines(k, beta_t, a, m.burn_s, velocity, gain, v_out, work.defs)
    if a <= 0:
        s3.notes.append(f"thrust at or below weight (a = {a:.2f}): the stage slows while it burns")
    if k == 2:  # the report's printed forms, once
        s3.notes.append(sub.upper_stage_note())
    s3.results.append(Quantity(f"s_b{k}_ft", f"S_B{k}", gain, "ft", 0, 0.05))
    s3.results.append(Quantity(f"v_b{k}_fps", f"V_B{k}", v_out, "ft/s", 0, 0.05))
    return s3


def _burnout(spec: StepSpec, work: Work) -> Step:
    m, c = work.inputs.stages[0].motor, work.inputs.stages[0].count
    f = work.flight.stages[0]
    gain, v_out = f.gain_ft, f.burnout_velocity_fps
    one = work.n == 1
    s4 = _new(spec, work, "S_B = (β0/g) ln cosh x   (A1);   V_B = √(aβ0) tanh x   (A2)")
    s4.lines += sub.burnout_lines(f.beta_t, f.a, m.burn_s, gain, v_out, (0, 0), work.defs)
    fig_a, fig_b = (m.figures + (None, None))[:2] if m.figures else (None, None)
    src_a = f"from Figure {fig_a}" if fig_a else "from (A1)"
    src_b = f"from Figure {fig_b}" if fig_b else "from (A2)"
    s4.lines.append(f"Burnout Altitude {src_a} = {fmt.quantity(gain, 'ft')}")
    s4.lines.append(f"Burnout Velocity {src_b} = {fmt.quantity(v_out, 'ft/s')}")
    s4.notes.append(sub.thrusting_note())
    if m.charts_as != m.code and fig_a:
        s4.notes.append(f"the report reads the {m.charts_as} charts for the {m.code}")
    if c > 1:
        s4.notes.append(f"charts indexed by W_I = {fmt.quantity(f.ignition_weight_oz / c, 'oz')} "
                        "per motor and β_t")
    s4.results.append(Quantity("s_b_ft", "S_B", gain, "ft", 0, 0.10,
                               work.report.get("s_b_ft") if one else None))
    s4.results.append(Quantity("v_b_fps", "V_B", v_out, "ft/s", 0, 0.10,
                               work.report.get("v_b_fps") if one else None))
    return s4


# --------------------------------------------------------------------------- steps 5–8


def _coasting_beta(spec: StepSpec, work: Work) -> Step:
    top, c, n = work.inputs.stages[-1].motor, work.inputs.stages[-1].count, work.n
    flight = work.flight
    w_top = flight.stages[-1].ignition_weight_oz
    s5 = _new(spec, work)
    prop = fmt.number(top.propellant_oz, 3)
    weight_name = "W_I" if n == 1 and c == 1 else "W_actual" if n == 1 else f"W_{n}"
    s5.formula = (f"Coasting β_c = ({weight_name} − {'N(W_p)' if c > 1 else 'W_p'}) / "
                  f"{work.k_mark()}")
    count_text = f"{c}({prop} oz.)" if c > 1 else f"{prop} oz."
    top_text = f"{fmt.number(w_top, 2)} oz. − {count_text}"
    if n > 1:
        s5.formula += f"   ({weight_name}: the top stage at its ignition)"
        s5.notes.append("the top stage's weight with its propellant burnt; the boosters "
                        "have dropped")
    below = work.below()
    s5.lines += [f"= ({top_text}) / {below}",
                 f"= {fmt.quantity(flight.coast_weight_oz, 'oz3')} / {below}",
                 f"= {fmt.quantity(flight.beta_c, 'oz/in²')}"]
    if not work.standard:
        s5.notes.append(work.k_text())
    s5.results.append(Quantity("beta_c", "β_c", flight.beta_c, "oz/in²", 2, 0.03,
                               work.report.get("beta_c")))
    return s5


def _coasting_altitude(spec: StepSpec, work: Work) -> Step:
    flight = work.flight
    s_c = flight.coast_altitude_ft
    s6 = _new(spec, work, "S_C = (β0c/2g) ln(1 + V_B²/β0c)   (B1)")
    top = f"V_B{work.n} of step 4.{work.n}" if work.n > 1 else None
    s6.lines += sub.coast_altitude_lines(flight.beta_c, flight.burnout_velocity_fps, s_c, 0,
                                         work.defs, top)
    s6.lines.append(f"Coasting Altitude from Figure 11A = {fmt.quantity(s_c, 'ft')}")
    s6.notes.append(sub.coast_altitude_note())
    s6.results.append(Quantity("s_c_ft", "S_C", s_c, "ft", 0, 0.10, work.report.get("s_c_ft")))
    return s6


def _apogee(spec: StepSpec, work: Work) -> Step:
    flight = work.flight
    s7 = _new(spec, work, "Apogee = Burnout Altitude + Coasting Altitude")
    s_c = fmt.quantity(flight.coast_altitude_ft, "ft", 1)
    if work.n == 1:
        s7.lines.append(f"= {fmt.quantity(flight.burnout_altitude_ft, 'ft', 1)} + {s_c}")
    else:
        parts = " + ".join(fmt.quantity(st.gain_ft, "ft", 1) for st in flight.stages)
        s7.lines.append(f"= ({parts}) + {s_c}")
    s7.lines.append(f"= {fmt.quantity(flight.apogee_ft, 'ft', 1)}")
    s7.results.append(Quantity("apogee_ft", "Apogee", flight.apogee_ft, "ft", 0, 0.10,
                               work.report.get("apogee_ft")))
    return s7


def _coasting_time(spec: StepSpec, work: Work) -> Step:
    """Step 8 without its verdict (the solver adds that: :mod:`tr10tui.worksheet.verdict`)."""
    flight = work.flight
    t_c = flight.coast_time_s
    s8 = _new(spec, work, "t_c = (√β0c/g) atan(V_B/√β0c)   (B2)")
    s8.lines += sub.coast_time_lines(flight.beta_c, flight.burnout_velocity_fps, t_c, 1)
    s8.lines.append(f"Coasting Time from Figure 11B = {fmt.quantity(t_c, 's')}")
    s8.notes.append(sub.coast_time_note())
    s8.results.append(Quantity("t_c_s", "t_c", t_c, "s", 1, 0.10, work.report.get("t_c_s")))
    return s8


_BUILDERS = {
    "1": _weights,
    "2": _drag,
    "3": lambda spec, work: _thrust(spec, work, 1),
    "4": _burnout,
    "5": _coasting_beta,
    "6": _coasting_altitude,
    "7": _apogee,
    "8": _coasting_time,
}
