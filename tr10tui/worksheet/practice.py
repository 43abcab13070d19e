"""Practice mode's rule, without the workbook: what a student is asked, how an answer is
marked, why the report's own reading differs from the model's, and the score.

An answer (a number in the report's units) is marked by :func:`judge`:

* **right** when it is within the step's tolerance of the model's value
  (:meth:`~tr10tui.worksheet.solution.Quantity.accepts`: the report's chart-reading
  precision for the steps that read a chart, arithmetic slack for the others);
* **the report's reading** when the worksheet carries the report's own reading of that
  result (its ``[report]`` table), the answer gives that reading (to its printed
  precision, or :data:`REPORT_MATCH` of it, so the same reading typed in metric counts)
  and the reading is not right by the rule above: the student worked from the paper.
  :func:`report_reason` then says in one line why the report's number differs,
  computed from the worksheet's own numbers (``docs/model.md §3.8``): an A8 burnout
  altitude above the drag-free ½·a·g·t_b² of its own motor data, Gemini-Titan's β_c
  divided by a misprinted 2.95 in², Big Bertha's coast time read low off Figure 11B;
* otherwise **wrong**, and :func:`how_far` says which way and roughly how far ("high
  by about 30%"), or names a slipped decimal point or the other system's unit.

A step's working (its substituted lines, and step 8's verdict) may show only when the
values in it are the student's: :func:`working_shown` allows it once every step up to
and including it is answered (right, the report's reading, or shown).  The later steps'
lines quote the earlier steps' results (step 7 is S_B + S_C), so nothing shows before
it is answered.

:class:`PracticeState` keeps the answers checked and the results shown, by
:func:`answer_key` ("7.apogee_ft"), and makes the score (:class:`Score`) and the
worksheet's ``[practice]`` table (:class:`~tr10tui.worksheet.model.PracticeRecord`).

No textual here: the workbook (``tr10tui/app/work_area/practice.py``) shows it.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import field
from enum import StrEnum

from tr10tui.physics import scalar
from tr10tui.physics.constants import G_FTPS2
from tr10tui.records import record
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.model import PracticeRecord
from tr10tui.worksheet.solution import Quantity, Solution, Step

__all__ = [
    "NOT_ASKED",
    "REPORT_MATCH",
    "Judgement",
    "Mark",
    "PracticeState",
    "Score",
    "answer_key",
    "asked",
    "asked_quantities",
    "how_far",
    "judge",
    "mark",
    "matches_report",
    "report_reason",
    "working_shown",
]

#: Results practice mode does not ask for (not on the report's work-area form).
NOT_ASKED = frozenset({"a"})
#: An answer gives the report's reading when within this fraction of it (or half a unit
#: in its last printed place, whichever is larger) [unitless].
REPORT_MATCH = 0.01
#: A ratio this close to 10 or 1/10 is a slipped decimal point [unitless].
_DECIMAL_SLIP = 0.05


class Judgement(StrEnum):
    """What an answer is."""

    RIGHT = "right"  #: within the model's tolerance
    REPORT = "report"  #: the report's own reading, which the model does not accept
    WRONG = "wrong"  #: neither, or not a number


@record(frozen=True)
class Mark:
    """An answer's mark: its kind ("right", "report", "wrong" or "shown") and one line."""

    kind: str
    words: str

    @property
    def done(self) -> bool:
        """The step may go on: the answer is right, the report's reading, or shown."""
        return self.kind in ("right", "report", "shown")


def asked(step: Step) -> list[Quantity]:
    """The results practice mode asks for in ``step`` (none while it is blocked)."""
    if step.blocked:
        return []
    return [q for q in step.results if q.key not in NOT_ASKED]


def asked_quantities(solution: Solution) -> Iterator[tuple[Step, Quantity]]:
    """Every (step, result) the worksheet asks for, in the order of the steps."""
    for step in solution.steps:
        for q in asked(step):
            yield step, q


def answer_key(number: str, key: str) -> str:
    """An answer's key: the step and the result, "7.apogee_ft" (the ``[practice]`` keys)."""
    return f"{number}.{key}"


# --------------------------------------------------------------------------- the rule


def matches_report(q: Quantity, answer: float) -> bool:
    """True when ``answer`` gives the report's own reading of ``q`` (there is one)."""
    if q.report is None or not math.isfinite(answer):
        return False
    slack = max(0.5 * 10.0 ** (-q.decimals), REPORT_MATCH * abs(q.report))
    return abs(answer - q.report) <= slack


def judge(q: Quantity, answer: float) -> Judgement:
    """Right within the model's tolerance, else the report's reading, else wrong."""
    if not math.isfinite(answer):
        return Judgement.WRONG
    if q.accepts(answer):
        return Judgement.RIGHT
    if matches_report(q, answer):
        return Judgement.REPORT
    return Judgement.WRONG


def _about(percent: float) -> int:
    """A percentage as "about" says it: to 1 below 10, to 5 below 100, else to 10."""
    step = 1 if percent < 10 else 5 if percent < 100 else 10
    return max(1, int(step * round(percent / step)))


def _off(value: float, model: float) -> str:
    """'high by about 30%' or 'low by about 9%' (``model`` not 0)."""
    ratio = value / model
    way = "high" if ratio > 1 else "low"
    percent = abs(ratio - 1.0) * 100.0
    if percent < 0.5:
        return f"{way} by less than 1%"
    return f"{way} by about {_about(percent)}%"


def how_far(q: Quantity, answer: float, system: str = units.REPORT) -> str:
    """Which way ``answer`` is off the model's value, and roughly how far, in words.

    "high by about 30%"; "low by a factor of about 10 (the decimal point?)"; "the answer in
    m, where this worksheet asks in ft"; "the wrong sign".
    """
    value = q.value
    typed = units.to_display(answer, q.unit, system)
    other = units.METRIC if system == units.REPORT else units.REPORT
    if q.unit in units.CONVERSIONS and q.accepts(units.to_report(typed, q.unit, other)):
        return (f"the answer in {units.unit_label(q.unit, other)}, where this worksheet asks "
                f"in {units.unit_label(q.unit, system)}")
    if value == 0:
        return "high" if answer > 0 else "low"
    if answer == 0 or (answer > 0) != (value > 0):
        return "the wrong sign" if answer != 0 else "low: the value is not zero"
    ratio = answer / value
    for factor in (10.0, 0.1):
        if abs(ratio / factor - 1.0) <= _DECIMAL_SLIP:
            way = "high" if factor > 1 else "low"
            return f"{way} by a factor of about 10 (the decimal point?)"
    if ratio >= 3:
        return f"high: about {_times(ratio)} times the value"
    if ratio <= 1 / 3:
        return f"low: about 1/{_times(1 / ratio)} of the value"
    return _off(answer, value)


def _times(ratio: float) -> str:
    """3.5 → '3.5', 12.3 → '12'."""
    return f"{ratio:.1f}".removesuffix(".0") if ratio < 10 else f"{ratio:.0f}"


# --------------------------------------------------------------------------- why the report differs


def _reading(solution: Solution, key: str) -> float | None:
    """The report's reading of result ``key`` as the solution carries it (None: none)."""
    for step in solution.steps:
        q = step.result(key)
        if q is not None and q.report is not None:
            return q.report
    return None


def _q(solution: Solution, key: str) -> Quantity | None:
    for step in solution.steps:
        q = step.result(key)
        if q is not None:
            return q
    return None


def _show(q: Quantity, value: float) -> str:
    return fmt.quantity(value, q.unit, q.decimals)


#: A value worked again from the report's own readings "gives" its reading when within this
#: fraction of it (or half a unit in its last printed place) [unitless].
_FOLLOWS = 0.02


def _follows(q: Quantity, own: float) -> bool:
    """``own`` (worked from the report's own readings) gives the report's reading of ``q``."""
    return abs(own - q.report) <= max(abs(q.report) * _FOLLOWS, 0.5 * 10.0 ** (-q.decimals))


def _fine(q: Quantity, value: float) -> str:
    """``value`` as ``q`` prints, with a place more for seconds (3.19 s against 2.9 s)."""
    return fmt.quantity(value, q.unit, q.decimals + (q.unit == "s"))


def _plain_reason(solution: Solution, q: Quantity) -> str:
    return (f"the report prints {_show(q, q.report)}; the worksheet's numbers give "
            f"{_show(q, q.value)}, so the report's is {_off(q.report, q.value)}")


def _burnout_reason(solution: Solution, q: Quantity) -> str:
    """S_B or V_B of a one-stage rocket: the drag-free bound of its own motor data."""
    st, motor = solution.stages[0], solution.inputs.stages[0].motor
    altitude = q.key == "s_b_ft"
    t = st.burn_s
    free = 0.5 * st.a * G_FTPS2 * t * t if altitude else st.a * G_FTPS2 * t
    name = motor.code if st.count == 1 else f"{st.count} × {motor.code}"
    data = f"T = {fmt.given(st.thrust_oz)} oz, t_b = {fmt.given(t)} s"
    formula = "½·a·g·t_b²" if altitude else "a·g·t_b"
    if q.report - free > 0.5 * 10.0 ** (-q.decimals):  # above the bound as printed
        return (f"the report prints {_show(q, q.report)}; its {name} data ({data}) give at most "
                f"{_show(q, free)} even without drag ({formula}), so its chart reading is high")
    beta_t = _reading(solution, "beta_t")
    figure = (motor.figures + ("", ""))[0 if altitude else 1]
    chart = f"off Figure {figure}" if figure else "off its chart"
    tag = "(A1)" if altitude else "(A2)"
    if beta_t is None:
        return (f"the report reads {_show(q, q.report)} {chart}; {tag} gives {_show(q, q.value)} "
                f"from the worksheet's numbers, so its reading is {_off(q.report, q.value)}")
    own = scalar.burnout(beta_t, st.a, t)[0 if altitude else 1]
    beta = f"its own β_t {fmt.number(beta_t, 2)} oz/in²"
    if _follows(q, own):
        return (f"the report prints {_show(q, q.report)}, which {tag} gives from {beta}: the "
                "difference comes from its β_t (step 3)")
    return (f"the report reads {_show(q, q.report)} {chart}; {tag} gives {_fine(q, own)} from "
            f"{beta}, so its chart reading is {_off(q.report, own)}")


def _one_digit_apart(a: str, b: str) -> bool:
    """Two printed numbers of the same length that differ in one digit, and not by a
    rounding's 1 in the last place: a misprint ("2.95" for "2.85")."""
    if len(a) != len(b) or a == b:
        return False
    apart = [k for k, (x, y) in enumerate(zip(a, b, strict=True)) if x != y]
    if len(apart) != 1:
        return False
    k = apart[0]
    if not (a[k].isdigit() and b[k].isdigit()):
        return False
    return not (k == len(a) - 1 and abs(int(a[k]) - int(b[k])) == 1)


def _beta_reason(solution: Solution, q: Quantity) -> str:
    """β_t or β_c: the C_DA the report's figure divides by.

    The worksheet's C_DA is quoted only when it was typed (the report states it): one
    worked out from C_D and the body is step 2's answer, which may not be given yet.
    """
    i = solution.inputs
    cda, k = i.cda_in2, i.sigma
    cda_q = _q(solution, "cda_in2")
    places = cda_q.decimals if cda_q is not None else 2
    weight = q.value * cda * k  # the weight above the division line [oz]
    implied = weight / (q.report * k)  # the C_DA the report's figure divides by [in²]
    name = "β_t" if q.key == "beta_t" else "β_c"
    times = "" if k == 1 else f" × {k:.3f}"
    its = fmt.number(implied, places)
    top = fmt.quantity(weight, "oz", 2)
    head = f"the report prints {name} = {_show(q, q.report)}, which is {top} over {its} in²{times}"
    if i.typed_cda_in2 is None:
        return f"{head}; the worksheet's C_DA gives {_show(q, q.value)}"
    stated = fmt.number(cda, places)
    if _one_digit_apart(stated, its):
        return f"{head}, not over the {stated} in² it states for C_DA: a misprint"
    return f"{head}, not over the {stated} in² it states for C_DA, which gives {_show(q, q.value)}"


def _coast_reason(solution: Solution, q: Quantity) -> str:
    """S_C (B1) or t_c (B2): worked again from the report's own V_B and β_c."""
    v_r, b_r = _reading(solution, "v_b_fps"), _reading(solution, "beta_c")
    if v_r is None and b_r is None:
        return _plain_reason(solution, q)
    r = solution.results
    altitude = q.key == "s_c_ft"
    own = scalar.coast(b_r if b_r is not None else r.beta_c,
                       v_r if v_r is not None else r.burnout_velocity_fps)[0 if altitude else 1]
    parts = []
    if v_r is not None:
        parts.append(f"V_B {fmt.quantity(v_r, 'ft/s', 0)}")
    if b_r is not None:
        parts.append(f"β_c {fmt.number(b_r, 2)} oz/in²")
    words = "its own " + " and ".join(parts)
    if v_r is None or b_r is None:
        words += " with the worksheet's " + ("β_c" if b_r is None else "V_B")
    tag, figure = ("(B1)", "11A") if altitude else ("(B2)", "11B")
    if _follows(q, own):
        return (f"the report prints {_show(q, q.report)}, which {tag} gives from {words}: the "
                "difference comes from those readings")
    return (f"the report reads {_show(q, q.report)} off Figure {figure}; {words} give "
            f"{_fine(q, own)} by {tag}, so its chart reading is {_off(q.report, own)}")


def _apogee_reason(solution: Solution, q: Quantity) -> str:
    """The apogee: the report's own S_B + S_C."""
    s_b, s_c = _reading(solution, "s_b_ft"), _reading(solution, "s_c_ft")
    if s_b is None or s_c is None or abs(s_b + s_c - q.report) > 1.0:
        return _plain_reason(solution, q)
    return (f"the report adds its own S_B {_show(q, s_b)} and S_C {_show(q, s_c)} to "
            f"{_show(q, q.report)}: the difference comes from those readings")


_REASONS = {
    "s_b_ft": _burnout_reason,
    "v_b_fps": _burnout_reason,
    "beta_t": _beta_reason,
    "beta_c": _beta_reason,
    "s_c_ft": _coast_reason,
    "t_c_s": _coast_reason,
    "apogee_ft": _apogee_reason,
}


def report_reason(solution: Solution, q: Quantity) -> str | None:
    """Why the report's reading of ``q`` differs from the model's, in one line (the report's
    units), from the worksheet's own numbers; None when ``q`` carries no reading.

    Only the step's own value and the report's own readings are quoted, never another
    step's result, so the line gives nothing away in practice mode.
    """
    if q.report is None or not math.isfinite(q.report):
        return None
    reason = _REASONS.get(q.key, _plain_reason)
    if reason is _burnout_reason and (len(solution.stages) != 1 or solution.inputs is None):
        reason = _plain_reason
    if q.report == 0 or q.value == 0:
        return f"the report prints {_show(q, q.report)}; the worksheet's numbers give " \
               f"{_show(q, q.value)}"
    return reason(solution, q)


def mark(solution: Solution, q: Quantity, answer, system: str = units.REPORT) -> Mark:
    """The mark of ``answer`` to ``q`` (a number in the report's units; None: blank; text:
    not a number), its words in ``system``'s units."""
    if answer is None:
        return Mark("wrong", "type your value, then press Enter")
    if isinstance(answer, str):
        return Mark("wrong", f"{answer.strip()[:30]!r} is not a number")
    value = units.quantity(q.value, q.unit, q.decimals, system)
    judged = judge(q, answer)
    if judged is Judgement.RIGHT:
        return Mark("right", f"✓ right: {value}")
    if judged is Judgement.REPORT:
        reason = units.convert_text(report_reason(solution, q) or "", system)
        return Mark("report", f"≈ the report's own reading: {reason}. Worked out: {value}")
    return Mark("wrong", f"✗ not right yet: {how_far(q, answer, system)}; check your work")


# --------------------------------------------------------------------------- the score


@record(frozen=True)
class Score:
    """How a practice went: answers asked, right, given as the report reads them, shown."""

    asked: int
    right: int
    report_readings: int
    shown: int

    @property
    def words(self) -> str:
        """'6 of 8 right, 1 shown'; '5 of 9 right, 1 as the report reads it'."""
        words = f"{self.right} of {self.asked} right"
        if self.report_readings:
            words += f", {self.report_readings} as the report reads it"
        if self.shown:
            words += f", {self.shown} shown"
        return words


@record
class PracticeState:
    """The answers checked (by :func:`answer_key`, a number in the report's units, or the
    text typed when it is not one) and the results shown."""

    checked: dict[str, float | str | None] = field(default_factory=dict)
    revealed: set[str] = field(default_factory=set)

    @classmethod
    def from_record(cls, record: PracticeRecord | None) -> PracticeState:
        """The state a worksheet's ``[practice]`` table holds (empty for None)."""
        if record is None:
            return cls()
        return cls(dict(record.answers), set(record.revealed))

    def clear(self) -> None:
        self.checked.clear()
        self.revealed.clear()

    def mark(self, solution: Solution, number: str, q: Quantity,
             system: str = units.REPORT) -> Mark | None:
        """The mark of the answer to ``q`` in step ``number``; None while unchecked."""
        key = answer_key(number, q.key)
        if key in self.revealed:
            return Mark("shown", f"answer: {units.quantity(q.value, q.unit, q.decimals, system)}")
        if key not in self.checked:
            return None
        return mark(solution, q, self.checked[key], system)

    def judged(self, number: str, q: Quantity) -> str | None:
        """"shown", a :class:`Judgement` value, or None while unanswered (no words made)."""
        key = answer_key(number, q.key)
        if key in self.revealed:
            return "shown"
        answer = self.checked.get(key)
        if key not in self.checked or not isinstance(answer, float | int):
            return None if key not in self.checked else Judgement.WRONG.value
        return judge(q, float(answer)).value

    def done(self, number: str, q: Quantity) -> bool:
        return self.judged(number, q) in ("right", "report", "shown")

    def step_done(self, step: Step) -> bool:
        """Every answer ``step`` asks for is right, the report's reading, or shown."""
        qs = asked(step)
        return bool(qs) and all(self.done(step.number, q) for q in qs)

    def working_shown(self, solution: Solution, number: str) -> bool:
        """Step ``number``'s working may show: it and every step before it are answered."""
        return working_shown(solution, number, self.step_done)

    def score(self, solution: Solution) -> Score:
        counts = {"right": 0, "report": 0, "shown": 0}
        total = 0
        for step, q in asked_quantities(solution):
            total += 1
            judged = self.judged(step.number, q)
            if judged in counts:
                counts[judged] += 1
        return Score(total, counts["right"], counts["report"], counts["shown"])

    def record(self, solution: Solution) -> PracticeRecord | None:
        """The worksheet's ``[practice]`` table: the numeric answers checked, the results
        shown and the score; None when nothing was checked or shown."""
        answers = {k: float(v) for k, v in self.checked.items()
                   if isinstance(v, float | int) and not isinstance(v, bool) and math.isfinite(v)}
        if not answers and not self.revealed:
            return None
        s = self.score(solution)
        return PracticeRecord(answers=answers, revealed=tuple(sorted(self.revealed)),
                              asked=s.asked, right=s.right, report_readings=s.report_readings,
                              shown=s.shown)


def working_shown(solution: Solution, number: str, step_done) -> bool:
    """True when step ``number``'s working may show: every step up to it that asks for
    anything is done (``step_done(step)``), and so is it."""
    for step in solution.steps:
        if asked(step) and not step_done(step):
            return False
        if step.number == number:
            return bool(asked(step))
    return False
