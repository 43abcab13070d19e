"""A filled worksheet as text: the report's solution page, in Markdown or plain lines.

No rich here; the command line adds colour on top of :func:`page_lines`.
"""

from tr10tui.textsafe import markdown_escape, visible
from tr10tui.worksheet.display_units import solver_words
from tr10tui.worksheet.solution import DATA_SET_WORDS, Solution, Step


def _step_title(step: Step) -> str:
    return f"{step.number}. {step.name}"


def _report_line(step: Step) -> str | None:
    """The report's own chart readings for this step, beside the model's, if it has any."""
    parts = [f"{q.label} {q.text} (report: {q.report_text()})" for q in step.results
             if q.report is not None]
    return "Model vs report: " + "; ".join(parts) if parts else None


def page_lines(sol: Solution, thrust_curve: dict | None = None,
               ledger=None, openrocket=None) -> list[tuple[str, str]]:
    """(kind, text) pairs: kind is 'title', 'step', 'formula', 'line', 'note', 'result',
    'blocked', 'verdict', 'warning', 'summary' or 'problem', for a renderer to style.

    After the title, the worksheet's motor data set; step 1 says each stage's (and
    the file its numbers come from); the warnings (the flier's checks that failed
    among them) come after the steps, and the summary counts them.

    ``thrust_curve`` is :func:`tr10tui.worksheet.curve_flight.thrust_curve_flight`'s
    result, shown as a note after the summary when given; ``ledger``
    (:func:`tr10tui.studies.ledger.ledger`'s result) its table after step 8;
    ``openrocket`` (:func:`tr10tui.studies.openrocket_compare.compare`'s result, for a
    worksheet with an ``[openrocket]`` table) OpenRocket's answers beside the model's
    after the ledger."""
    out = [("title", visible(sol.worksheet.title)),
           ("note", f"Motor data: {sol.motor_data}, {DATA_SET_WORDS[sol.motor_data]}")]
    for p in sol.problems:
        out.append(("problem", f"{p.field}: {p.message}"))
    for step in sol.steps:
        head = _step_title(step)
        if step.figure:
            head += f"  [{step.figure}]"
        out.append(("step", head))
        if step.blocked:
            out.append(("blocked", f"— {step.blocked}"))
            continue
        if step.formula:
            out.append(("formula", step.formula))
        for line in step.lines:
            kind = "verdict" if step.verdict and line == step.verdict.message else "line"
            out.append((kind, solver_words(line)))  # "28 ozf", "28.63 g's", as the app
        for note in step.notes:
            out.append(("note", f"({solver_words(note)})"))
        compare = _report_line(step)
        if compare:
            out.append(("result", compare))
    out += _ledger_lines(ledger)
    out += [] if openrocket is None else openrocket.page_lines()
    for warning in sol.warnings:
        out.append(("warning", f"Warning: {warning}"))
    if sol.ok:
        r = sol.results
        summary = (f"Apogee {r['apogee_ft']:.0f} ft, coast time {r['coast_time_s']:.1f} s: "
                   f"{sol.verdict.headline.lower()}")
        if sol.warnings:
            count = len(sol.warnings)
            kinds = ", ".join(dict.fromkeys(getattr(w, "kind", "note") for w in sol.warnings))
            summary += f" ({count} warning{'s' if count > 1 else ''}: {kinds})"
        out.append(("summary", summary))
        curve_line = _curve_line(thrust_curve)
        if curve_line:
            out.append(("note", curve_line))
    return out


def _curve_line(thrust_curve: dict | None) -> str | None:
    if not thrust_curve:
        return None
    from tr10tui.worksheet.curve_flight import summary_line  # numpy: only with a curve

    return summary_line(thrust_curve)


def _ledger_lines(ledger) -> list[tuple[str, str]]:
    """"What each assumption costs" (a heading, the table's lines, its notes), or nothing."""
    return [] if ledger is None else ledger.page_lines()


def to_markdown(sol: Solution, thrust_curve: dict | None = None, ledger=None,
                openrocket=None) -> str:
    """The solution page as Markdown, for handouts and lab notebooks."""
    lines = []
    for kind, text in page_lines(sol, thrust_curve, ledger, openrocket):
        if kind == "title":
            lines += [f"# {markdown_escape(text)}", ""]
        elif kind == "problem":
            lines.append(f"- **Problem:** {text}")
        elif kind == "step":
            lines += ["", f"## {text}", ""]
        elif kind == "formula":
            lines += [f"*{text}*", ""]
        elif kind == "line":
            lines.append(f"    {text}")
        elif kind == "note":
            lines += ["", f"> {text}"]
        elif kind == "warning":
            lines += ["", f"> **{text}**"]
        elif kind == "result":
            lines += ["", f"**{text}**"]
        elif kind == "blocked":
            lines.append(f"*{text}*")
        elif kind == "verdict":
            lines += ["", f"**{sol.verdict.headline}.** {text}"]
        elif kind == "summary":
            lines += ["", "---", "", f"**{text}**"]
    return "\n".join(lines).strip() + "\n"
