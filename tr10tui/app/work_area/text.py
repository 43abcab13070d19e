"""What each part of the work area says, from a solved worksheet.

Plain functions from :mod:`tr10tui.worksheet` objects to text: the widgets only
show it.  Numbers and units pass through :mod:`tr10tui.worksheet.display_units`
so the same work area reads in the report's units or in metric.  No physics here.
"""

import re
from dataclasses import replace

from textual.content import Content

from tr10tui.worksheet import Quantity, Solution, Step, Verdict
from tr10tui.worksheet import display_units as units

#: The results each step gives, shown as "label = —" while the step is blocked.
EXPECTED = {
    "1": (("W_I", "oz"),),
    "2": (("C_DA", "in²"),),
    "3": (("β_t", "oz/in²"),),
    "4": (("S_B", "ft"), ("V_B", "ft/s")),
    "5": (("β_c", "oz/in²"),),
    "6": (("S_C", "ft"),),
    "7": (("Apogee", "ft"),),
    "8": (("t_c", "s"),),
}

#: Step names as the report's instructions give them, for steps not yet solved.
NAMES = {
    "1": "Weights",
    "2": "Drag form factor",
    "3": "Thrusting β",
    "4": "Burnout altitude and velocity",
    "5": "Coasting β",
    "6": "Coasting altitude",
    "7": "Apogee point",
    "8": "Coasting time and the delay check",
}

#: The report's standard launch temperature [°F], the placeholder of the temperature field.
STANDARD_TEMPERATURE_F = 59.0


def expected(number: str) -> tuple[tuple[str, str], ...]:
    """(label, unit) of each result step ``number`` gives ("4.2": an upper stage's)."""
    if number in EXPECTED:
        return EXPECTED[number]
    k = number.split(".")[-1]
    return ((f"S_B{k}", "ft"), (f"V_B{k}", "ft/s"))


def step_name(number: str) -> str:
    return NAMES.get(number) or f"Stage {number.split('.')[-1]} thrusting"


def shown_step(solution: Solution, number: str, stages: int) -> Step | None:
    """The step the view ``number`` shows, or None when there is none to show (a stage
    the rocket does not have).

    The solver leaves a step out when an earlier one is blocked, and leaves a step
    filled in when a bad override falls back to the catalogue's figure; the work area
    shows both blocked, so that it never shows numbers computed from a value other than
    the one typed.
    """
    step = next((s for s in solution.steps if s.number == number), None)
    if step is None:
        return _missing_step(solution, number, stages)
    if step.blocked:
        return step
    reason = next((p.message for p in solution.problems if p.group in step.depends), None)
    if reason is None:
        return step
    return replace(step, blocked=reason, results=[], lines=[], notes=[], verdict=None)


def _missing_step(solution: Solution, number: str, stages: int) -> Step | None:
    """A step the solution left out because an earlier one is blocked."""
    if "." in number:
        if int(number.split(".")[1]) > stages:
            return None
        later = next((s for s in solution.steps if s.number == "5"), None)
        reason = later.blocked if later is not None and later.blocked else "the stage below is not solved"
        return Step(number, step_name(number), blocked=reason)
    later = next((s for s in solution.steps if s.blocked), None)
    return Step(number, step_name(number), blocked=later.blocked if later else "an input above is missing")


def quantity_text(q: Quantity, system: str) -> str:
    return units.quantity(q.value, q.unit, q.decimals, system)


def report_text(q: Quantity, system: str) -> str | None:
    if q.report is None:
        return None
    return units.quantity(q.report, q.unit, q.decimals, system)


def standard_temperature_hint(system: str) -> str:
    """The temperature field's hint: blank means the report's standard day."""
    return "blank: " + units.quantity(STANDARD_TEMPERATURE_F, "°F", 0, system).replace(".0 ", " ")


def head(number: str, name: str, figure: str | None, formula: str) -> Content:
    """'4. Burnout altitude and velocity   read from Figure 5A / Figure 5B' and the formula."""
    parts = [(f"{number}. {name}", "bold $text-primary")]
    if figure:
        parts.append((f"   read from {figure}", "italic $text-primary"))
    if formula:
        parts.append(("\n" + formula, "italic dim"))
    return Content.assemble(*parts)


def lines(step: Step, system: str) -> str:
    """The substituted lines, without the verdict (step 8 shows that on its own)."""
    message = step.verdict.message if step.verdict else None
    shown = [units.convert_text(line, system) for line in step.lines if line != message]
    return "\n".join(shown)


def notes(step: Step, system: str) -> str:
    return "\n".join("note: " + units.convert_text(n, system) for n in step.notes)


#: A number in scientific notation, as format.number writes a huge or a tiny one.
_SCIENTIFIC = re.compile(r"\d\.\d+e[-+]\d+")
#: The note under a step that shows such a number.
PLAUSIBILITY_NOTE = ("note: a number as large or as small as {number} is far from any model "
                     "rocket's: check the inputs")


def plausibility_note(step: Step, system: str, text: str) -> str:
    """The note for a step whose lines (``text``) or results hold a huge or tiny number."""
    found = _SCIENTIFIC.search(text) or next(
        (m for q in step.results if (m := _SCIENTIFIC.search(quantity_text(q, system)))), None)
    return PLAUSIBILITY_NOTE.format(number=found[0]) if found else ""


def worked(step: Step, system: str) -> Content:
    """The substituted lines, then the notes (dim), and a plausibility note (a warning)
    when a number is huge or tiny."""
    text, extra = lines(step, system), notes(step, system)
    doubt = plausibility_note(step, system, text)
    parts = [text]
    if extra:
        parts.append(("\n" if text else "", ""))
        parts.append((extra, "dim"))
    if doubt:
        parts.append(("\n" if text or extra else "", ""))
        parts.append((doubt, "$text-warning"))
    return Content.assemble(*parts) if len(parts) > 1 else Content(text)


def results(step: Step, system: str, *, with_report: bool = True) -> Content:
    """'W_I = 1.00 oz   report 1.00 oz', one result a line."""
    rows = []
    for q in step.results:
        parts = [(f"{q.label} = ", ""), (quantity_text(q, system), "bold")]
        reading = report_text(q, system) if with_report else None
        if reading is not None:
            parts.append((f"   report {reading}", "italic dim"))
        rows.append(Content.assemble(*parts))
    return Content("\n").join(rows)


def blocked(step: Step, system: str) -> Content:
    """'Apogee = —' and why, for a step an input blocks."""
    labels = "\n".join(f"{label} = —" for label, _ in expected(step.number))
    reason = "— cannot be worked out yet: " + units.convert_message(step.blocked or "", system)
    return Content.assemble(labels, "\n", (reason, "$text-warning"))


def verdict_text(verdict: Verdict, system: str) -> Content:
    """Step 8's delay check: the verdict in words, the delay to use, the altitude at ejection."""
    parts = [(verdict.headline, "bold"), ("\n", "")]
    parts.append((units.convert_text(verdict.message, system), ""))
    extra = []
    if verdict.recommended_designation and verdict.recommended_delay_s != verdict.delay_s:
        gone = " (no longer made)" if verdict.recommended_discontinued else ""
        extra.append(f"Use instead: {verdict.recommended_designation}{gone}")
    elif verdict.recommended_designation:
        extra.append(f"Delay to use: {verdict.recommended_designation} (the one chosen)")
    extra.append("Altitude at ejection: " + units.quantity(verdict.ejection_altitude_ft, "ft", 0, system))
    parts.append(("\n" + "   ".join(extra), "bold"))
    return Content.assemble(*parts)


def advice(v: Verdict, system: str) -> str:
    """The summary's short advice beside the verdict: the delay to use, the ejection altitude."""
    parts = []
    if v.recommended_designation and v.recommended_delay_s != v.delay_s:
        gone = " (not made)" if v.recommended_discontinued else ""  # short: the banner is one line
        parts.append(f"use the {v.recommended_designation}{gone} instead")
    elif v.recommended_designation and v.kind in ("before", "after"):
        parts.append("the closest delay made")
    parts.append("ejection at " + units.quantity(v.ejection_altitude_ft, "ft", 0, system))
    return " · ".join(parts)


# --------------------------------------------------------------------------- the inputs pane

#: The headings of the inputs pane's groups: (group, step it feeds, heading), top to bottom.
INPUT_GROUPS = (
    ("rocket", "1", "Rocket — step 1"),
    ("motors", "4", "Motors and stages — steps 1, 3 and 4"),
    ("drag", "2", "Drag — step 2"),
    ("site", "3", "Launch site and rod — step 3"),
)

#: What the summary says while the worksheet's C_DA is typed (C_D and the tube unused).
CDA_TYPED = "C_DA typed"
#: The drag group's note while a C_DA is typed.
CDA_TYPED_NOTE = ("C_DA is typed, so C_D, the tube and the diameter are not used: "
                  "clear C_DA to use C_D × the tube's area.")


def cda_typed(worksheet) -> bool:
    """True while the worksheet has a C_DA of its own (typed, or read from its file)."""
    return worksheet.cda_in2 is not None


def drag_hints(typed: bool, tube_name: str | None) -> dict[str, str]:
    """The hints beside the drag inputs, by worksheet path: while a C_DA is ``typed``,
    C_D, the tube and the diameter say they are not used (:data:`CDA_TYPED_NOTE` says
    how to use them)."""
    if typed:
        unused = "not used: C_DA typed"
        return {"rocket.cd": unused, "rocket.body_tube": unused, "rocket.diameter_in": unused,
                "rocket.cda_in2": "typed: used as it is"}
    return {"rocket.cd": "TR-10 uses 0.75",
            "rocket.body_tube": "",
            "rocket.diameter_in": f"the {tube_name}'s" if tube_name else "typed",
            "rocket.cda_in2": "blank: C_D × πd²/4"}


def rod_hint(default_ft: float, system: str) -> str:
    """The rod field's hint: blank means the common 3 ft rod."""
    return "blank: " + units.quantity(default_ft, "ft", 0, system).replace(".0 ", " ")


def warnings_text(solution: Solution, system: str) -> str:
    """The summary's warnings, one a line ('' when there are none)."""
    return "\n".join("⚠ " + units.convert_message(str(w), system) for w in solution.warnings)
