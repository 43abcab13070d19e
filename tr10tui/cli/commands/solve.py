"""``tr10tui solve FILE``: the filled worksheet, like the report's solution page."""

import json
import sys
from pathlib import Path

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.options import add_worksheet_file
from tr10tui.errors import InputError
from tr10tui.studies.ledger import ledger
from tr10tui.studies.openrocket_compare import compare
from tr10tui.worksheet import load, solve
from tr10tui.worksheet.curve_flight import thrust_curve_flight
from tr10tui.worksheet.page import page_lines, to_markdown
from tr10tui.worksheet.verdict import VerdictKind
from tr10tui.worksheet.where import file_problems

NAME = "solve"
HELP = BY_NAME[NAME].help

_STYLES = {
    "title": "bold underline",
    "step": "bold cyan",
    "formula": "italic",
    "line": "",
    "note": "dim",
    "warning": "bold yellow",
    "result": "bold",
    "blocked": "yellow",
    "problem": "bold red",
    "summary": "bold green",
}
#: The verdict banner's style for every kind of delay check (a test holds it to VerdictKind).
VERDICT_STYLES = {
    VerdictKind.NEAR: "bold green",
    VerdictKind.BEFORE: "bold yellow",
    VerdictKind.AFTER: "bold yellow",
    VerdictKind.AT_BURNOUT: "bold white on red",
    VerdictKind.LANDS: "bold white on red",
    VerdictKind.PLUGGED: "bold magenta",  # no ejection charge: deploy by other means
}


def add_arguments(parser) -> None:
    add_worksheet_file(parser)
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--json", action="store_true", help="print the results as one JSON object")
    group.add_argument("--markdown", action="store_true", help="print the solution page as Markdown")


def run(args) -> int:
    path = Path(args.file)
    ws = load(path)
    sol = solve(ws, base_dir=path.parent)
    if not sol.ok:
        raise InputError(file_problems(path, ws, sol.problems))
    curve = thrust_curve_flight(sol, base_dir=path.parent)  # None unless every stage has a curve
    costs = ledger(sol, base_dir=path.parent)  # what each of TR-10's assumptions costs
    beside = compare(sol, costs, base_dir=path.parent)  # None without an [openrocket] table
    if args.json:
        data = sol.to_json()
        if curve is not None:
            data["thrust_curve"] = curve
        data.update(costs.to_json())  # "ledger", "ledger_not_computed", "best_estimate"
        if beside is not None:
            data["openrocket"] = beside.to_json()
        print(json.dumps(data, indent=2))
    elif args.markdown:
        sys.stdout.write(to_markdown(sol, curve, costs, beside))
    else:
        print_solution(sol, curve, costs, beside)
    return 0


def print_solution(sol, thrust_curve=None, costs=None, openrocket=None) -> None:
    """Print a solution page with rich (plain text when not on a terminal)."""
    from rich.text import Text

    from tr10tui.cli.output import console as make_console

    console = make_console()
    for kind, text in page_lines(sol, thrust_curve, costs, openrocket):
        if kind == "step":
            console.print()
        if kind == "verdict":
            line = Text()
            line.append(f" {sol.verdict.headline} ", style=VERDICT_STYLES[sol.verdict.kind])
            line.append(" " + text)
            console.print(line)
            continue
        indent = "    " if kind in ("line", "formula", "note", "result", "blocked") else ""
        if kind == "note" and text.startswith("Motor data: "):
            indent = ""
        console.print(Text(indent + text, style=_STYLES.get(kind, "")))
