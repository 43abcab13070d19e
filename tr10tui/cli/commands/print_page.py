"""``tr10tui print FILE [--blank | --key] [-o page.html] [--paper letter|a4]``.

The worksheet as a printable HTML page, like the report's pairs of pages: the
solution ("B", the default) or, with ``--blank``, the work area to fill in
("A"); ``--key`` writes a teacher's compact answer list instead.  One
self-contained document (inline CSS and SVG, no scripts); to stdout without
``-o``.  A worksheet with problems still prints, with its problems listed and
its blocked steps saying why; a note on stderr says so.
"""

import sys
from pathlib import Path

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._write import check_readable, check_target, write_text
from tr10tui.cli.options import add_worksheet_file
from tr10tui.pages import PAPERS, key_page, solution_page
from tr10tui.pages.text import visible
from tr10tui.worksheet import load, solve

NAME = "print"
HELP = BY_NAME[NAME].help


def add_arguments(parser) -> None:
    add_worksheet_file(parser)
    side = parser.add_mutually_exclusive_group()
    side.add_argument("--blank", action="store_true",
                      help="the work area (A): results blank, ruled answer space")
    side.add_argument("--key", action="store_true",
                      help="a teacher's answer list: step, symbol, value, unit")
    parser.add_argument("-o", "--output", metavar="PAGE.html",
                        help="write the page to this file (default: standard output)")
    parser.add_argument("--paper", choices=tuple(PAPERS), default="letter",
                        help="the paper size the page asks for (default letter; the margins "
                             "fit A4 too)")


def run(args) -> int:
    path = Path(args.file)
    check_readable(path)
    ws = load(path)
    sol = solve(ws, base_dir=path.parent)
    if args.key:
        text = key_page(sol, paper=args.paper)
    else:
        text = solution_page(sol, blank=args.blank, paper=args.paper)
    if args.output:
        target = Path(args.output)
        check_target(target, keep=(path,))
        write_text(target, text)
    else:
        sys.stdout.write(text)
    if not sol.ok:
        print(f"tr10tui print: note: {visible(path)} has problems, listed on the page: "
              f"{visible(sol.first_problem())}", file=sys.stderr)
    return 0
