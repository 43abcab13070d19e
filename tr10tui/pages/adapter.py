"""What a printed page shows, taken from a solved worksheet in ONE place.

:func:`page_data` is the only code of :mod:`tr10tui.pages` that reads the
attributes of :class:`tr10tui.worksheet.Solution` and its steps; everything
else draws the plain :class:`PageData` it returns.  When the solver's objects
change (typed ``inputs`` and ``results``), this function is the one to adjust.

The work area follows the report's "Instructions for using the graphs" and its
worked examples (docs/model.md §5): eight numbered steps (an upper stage adds
4.2 and 4.3), each with its formula, the numbers put into it and its results,
and the figures it reads.
"""

from __future__ import annotations

import math
from dataclasses import replace

from tr10tui.catalog import get_tube
from tr10tui.figures import charts
from tr10tui.records import record
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.display_units import solver_words
from tr10tui.worksheet.model import STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F

__all__ = ["Given", "PageData", "PageStep", "Result", "page_data"]


@record(frozen=True)
class Result:
    """One answer of a step, as the page prints it."""

    step: str  #: "3", "4.2"
    symbol: str  #: "β_t"
    number: str  #: the value as printed: "2.86"
    unit: str  #: "oz/in²"
    value: float  #: the value itself (for checks, never printed directly)
    given: bool = False  #: a typed input (a C_DA read off Figure 2), not a result of the model
    report: str | None = None  #: what the report printed for it, "61 ft"

    @property
    def text(self) -> str:
        return f"{self.number} {self.unit}".rstrip()


@record(frozen=True)
class PageStep:
    """One numbered step of the work area."""

    number: str
    name: str
    formula: str
    lines: tuple[str, ...]  #: the numbers put into the formula, line by line
    notes: tuple[str, ...]
    results: tuple[Result, ...]
    figures: tuple[str, ...]  #: keys of the figures drawn with this step
    blocked: str | None = None  #: why the step cannot be filled in
    verdict: tuple[str, str] | None = None  #: step 8: (headline, sentence)


@record(frozen=True)
class Given:
    """One of the rocket's inputs, filled in on both pages."""

    label: str
    value: str


@record(frozen=True)
class PageData:
    """Everything a page of one worksheet prints (plain values, no solver objects)."""

    title: str
    given: tuple[Given, ...]
    steps: tuple[PageStep, ...]
    problems: tuple[str, ...]
    warnings: tuple[str, ...]
    charts: dict  #: figure key → Chart (for the A page: without the rocket's reading)
    ok: bool

    @property
    def results(self) -> tuple[Result, ...]:
        return tuple(r for s in self.steps for r in s.results)

    def result(self, symbol: str) -> Result | None:
        return next((r for r in self.results if r.symbol == symbol), None)


def page_data(sol, *, blank: bool = False) -> PageData:
    """The page of a solved worksheet (``sol``: a :class:`tr10tui.worksheet.Solution`).

    ``blank`` prepares the work area ("A"): its figures carry no reading and no
    curve drawn for the rocket's own W_I or β_c (each would give an answer away).
    """
    ws = sol.worksheet
    standard = ((ws.site_altitude_ft in (None, STANDARD_ALTITUDE_FT))
                and (ws.site_temperature_f in (None, STANDARD_TEMPERATURE_F)))
    steps, drawn = [], []
    for step in sol.steps:
        keys = tuple(charts.figure_keys_for_step(sol, step.number)) if not step.blocked else ()
        if step.number != "4":
            keys = keys[:1]  # 11A with step 6 and 11B with step 8, once each
        keys = tuple(k for k in keys if k not in drawn and (k != "1" or not standard))
        drawn += keys
        verdict = step.verdict
        results = tuple(
            Result(step.number, q.label, fmt.number(q.value, q.decimals),
                   "oz" if q.unit == "oz3" else q.unit, float(q.value),
                   given=q.key == "cda_in2" and ws.cda_in2 is not None, report=q.report_text())
            for q in step.results)
        if step.number == "3" and not standard and sol.sigma is not None and not step.blocked:
            # K, read off Figure 1: part of step 3's answer away from sea level at 59 °F
            # (docs/model.md §5.5), printed as the solver's note prints it.
            results = (Result("3", "K", f"{sol.sigma:.3f}", "", float(sol.sigma)), *results)
        steps.append(PageStep(
            step.number, step.name, step.formula,
            tuple(solver_words(line) for line in step.lines  # "28 ozf", "28.63 g's"
                  if verdict is None or line != verdict.message),
            tuple(map(solver_words, step.notes)), results, keys, step.blocked,
            None if verdict is None else (verdict.headline, verdict.message)))
    figures = {}
    for key in drawn:
        try:
            chart = charts.chart_for_solution(key, sol)
        except ValueError:
            continue
        figures[key] = _blank_chart(key, chart) if blank else chart
    return PageData(
        title=ws.title,
        given=_given(ws, sol.stages, standard),
        steps=tuple(steps),
        problems=tuple(f"{p.field}: {p.message}" for p in sol.problems),
        warnings=tuple(sol.warnings),
        charts=figures,
        ok=sol.ok and sol.results is not None,
    )


def _blank_chart(key: str, chart):
    """The chart as a work area prints it: no reading, no curve at the rocket's W_I or β_c.

    Figures 1 and 2 keep their own curve (the launch temperature, the body tube:
    inputs); a motor chart keeps the report's W_I curves and Figures 11A/11B the
    report's β_c curves, none highlighted.
    """
    if key in ("1", "2"):
        return replace(chart, reading=None)
    standard = charts.COAST_BETAS if key in ("11A", "11B") else charts.BURNOUT_WEIGHTS_OZ
    curves = tuple(replace(c, own=False) for c in chart.curves
                   if any(abs(c.value - v) < 1e-9 for v in standard))
    top = max((float(max(c.y)) for c in curves if len(c.y)), default=1.0)
    top = top * 1.05 if math.isfinite(top) and top > 0 else 1.0
    return replace(chart, curves=curves, reading=None, y_range=(0.0, top))


def _given(ws, stages, standard: bool) -> tuple[Given, ...]:
    """The rocket's inputs as the worksheet gives them (motor figures from the catalogue)."""
    out = []
    tube = ws.body_tube
    diameter = ws.diameter_in
    if tube:
        try:
            diameter = get_tube(str(tube)).diameter_in if diameter is None else diameter
        except ValueError:
            pass
        out.append(Given("Body tube", str(tube) + (f", {fmt.given(diameter)} in"
                                                   if diameter is not None else "")))
    elif diameter is not None:
        out.append(Given("Body diameter", f"{fmt.given(diameter)} in"))
    if ws.empty_weight_oz is not None:
        out.append(Given("Rocket empty weight", f"{fmt.given(ws.empty_weight_oz)} oz"))
    if ws.cd is not None:
        out.append(Given("Drag coefficient C_D", fmt.given(ws.cd)))
    if ws.cda_in2 is not None:
        out.append(Given("Drag form factor C_DA (given)", f"{fmt.given(ws.cda_in2)} in²"))
    n = len(ws.stages)
    for k, stage in enumerate(ws.stages, start=1):
        flown = stages[k - 1] if k <= len(stages) else None
        head = f"Stage {k} " if n > 1 else ""
        name = flown.motor if flown is not None else (stage.motor or stage.motor_file or "—")
        count = flown.count if flown is not None else stage.count
        many = isinstance(count, (int, float)) and count > 1
        each = " each" if many else ""
        shown = f"{fmt.given(count)} × {name}" if many else str(name)
        if stage.motor_file:
            shown += f" (from {stage.motor_file})"
        out.append(Given(f"{head}{'engines' if many else 'engine'}".capitalize(), shown))
        if flown is not None:
            out.append(Given("    weight", f"{fmt.given(flown.motor_weight_oz)} oz{each}"))
            out.append(Given("    propellant weight W_p",
                             f"{fmt.number(flown.propellant_oz, 3)} oz{each}"))
            out.append(Given("    average thrust T", f"{fmt.given(flown.thrust_oz)} oz{each}"))
            out.append(Given("    burn time t_b", f"{fmt.given(flown.burn_s)} s"))
        if stage.airframe_oz:
            out.append(Given("    booster airframe", f"{fmt.given(stage.airframe_oz)} oz"))
    if standard:
        out.append(Given("Launch site", "sea level, 59 °F (the report's standard conditions)"))
    else:
        alt = STANDARD_ALTITUDE_FT if ws.site_altitude_ft is None else ws.site_altitude_ft
        temp = STANDARD_TEMPERATURE_F if ws.site_temperature_f is None else ws.site_temperature_f
        out.append(Given("Launch site", f"{fmt.given(alt)} ft above sea level, {fmt.given(temp)} °F"))
    return tuple(out)
