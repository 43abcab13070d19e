"""``tr10tui figure KEY [FILE]``: one of the report's figures, regenerated, as text.

With a worksheet FILE the chart carries its operating point and reading;
``--tui`` shows it in a window instead (n/p step through the figures).
"""

import shutil
import sys
from pathlib import Path

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.options import add_motor_dir
from tr10tui.errors import InputError
from tr10tui.figures import charts
from tr10tui.worksheet import load, solve

NAME = "figure"
HELP = BY_NAME[NAME].help


def add_arguments(parser) -> None:
    parser.add_argument("key", help="the figure: 1 (or 9), 2, 2A ... 10B, 11A, 11B")
    parser.add_argument("file", nargs="?", help="a worksheet whose operating point to mark")
    add_motor_dir(parser)
    parser.add_argument("--against", choices=("beta", "weight"), default="beta",
                        help="x axis of figures 2A-10B: β_t (the report's, default) or W_I")
    parser.add_argument("--tui", action="store_true", help="show it in a window (escape quits)")


def run(args) -> int:
    try:
        key = charts.normalise_key(args.key)
    except ValueError as err:
        raise InputError(str(err)) from None
    sol = None
    if args.file:
        path = Path(args.file)
        sol = solve(load(path), base_dir=path.parent)
    if args.tui:
        from tr10tui.app.figure_screen import FigureScreen
        from tr10tui.app.viewer import FigureViewer

        FigureViewer(lambda: FigureScreen(sol, key, against=args.against)).run()
        return 0
    chart = (charts.chart(key, against=args.against) if sol is None
             else charts.chart_for_solution(key, sol, against=args.against))
    sys.stdout.write(draw(chart))
    return 0


def draw(chart, *, width=None, height=None, color=None) -> str:
    """The chart, its legend and its reading as text for a ``width`` × ``height`` terminal.

    Without colour (``color`` False; by default: stdout is not a terminal, or
    ``NO_COLOR`` is set) each curve is drawn with its own character, which the
    legend shows.
    """
    from tr10tui.plots import draw_chart, legend_text, reading_text, set_ticks
    from tr10tui.plots.text import color_wanted, new_figure, plot_text, rich_text

    size = shutil.get_terminal_size((100, 32))
    width = width or size.columns
    height = height or size.lines
    color = color_wanted() if color is None else color
    footer = rich_text(legend_text(chart, mono=not color), reading_text(chart),
                       width=width, color=color)
    rows = max(12, height - footer.count("\n") - 1)
    plt = new_figure()
    draw_chart(plt, chart, mono=not color, height=rows)
    set_ticks(plt, chart.y_range, rows, width, chart.x_range)
    return plot_text(plt, width, rows, color=color).rstrip("\n") + "\n" + footer
