"""``tr10tui profile FILE``: the flight's time history, drawn or as CSV.

``--csv`` writes ``t_s,altitude_ft,velocity_fps,acceleration_g,drag_oz,phase``
every ``--step`` seconds with a row at each burnout, at apogee and at the
ejection; without it the four panels are drawn as text (plotext) to fit the
terminal, or ``--tui`` shows them in a window that resizes with the terminal.

``--model closed|curve|atmosphere`` flies TR-10's closed forms (the default),
the measured thrust curves, or the curves through the standard atmosphere (the
ledger's fullest flight); the CSV then starts with a comment line naming the
model (``# model: atmosphere``) above the same header, and the drawing shows the
closed form dashed beside the model's flight.

``--flight N`` puts the worksheet's N-th ``[[flights]]`` (1-based) beside the
prediction (:func:`tr10tui.studies.measured.compare_flight`): its log's trace in
``●`` points on the altitude panel (a flight without a log: its apogee point), the
prediction's apogee and time-to-apogee errors (prediction − measurement), and
whether the ejection came before, near or after the measured apogee.  With
``--csv`` the profile gains one last column, ``measured_altitude_ft`` (the log's
altitude on the prediction's clock; empty where the log does not reach), below a
``# model: NAME`` line and a ``# flight N: ...`` line with the errors; a flight
without a log has no trace for that column and is refused with ``--csv``.
``--units ft|m`` gives the altitude unit of a log that does not state it.
"""

import shutil
import sys
from pathlib import Path

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._common import whole
from tr10tui.cli.options import add_worksheet_file
from tr10tui.errors import InputError, Tr10Error
from tr10tui.studies.profile import DEFAULT_STEP_S, PROFILE_MODELS, profile_of
from tr10tui.textsafe import visible
from tr10tui.worksheet import load, solve
from tr10tui.worksheet.where import file_problems

NAME = "profile"
HELP = BY_NAME[NAME].help

#: The numerical models in the drawing's title.
_MODEL_WORDS = {"curve": "the measured thrust curve", "atmosphere": "measured curve, standard atmosphere"}


def _step(text: str) -> float:
    """--step as a float; the profile itself checks its range (a Tr10Error, exit 2)."""
    try:
        return float(text)
    except ValueError:
        raise InputError(f"--step must be a number of seconds, not {text!r}") from None


def add_arguments(parser) -> None:
    add_worksheet_file(parser)
    out = parser.add_mutually_exclusive_group()
    out.add_argument("--csv", action="store_true",
                     help="write t_s,altitude_ft,velocity_fps,acceleration_g,drag_oz,phase to stdout")
    out.add_argument("--tui", action="store_true", help="show the profile in a window (escape quits)")
    parser.add_argument("--step", default=str(DEFAULT_STEP_S), metavar="S",
                        help=f"time step in seconds (default {DEFAULT_STEP_S})")
    parser.add_argument("--drag-free", action="store_true",
                        help="the drag-free flight (Experiment 1): alone with --csv, dashed beside it otherwise")
    parser.add_argument("--model", choices=PROFILE_MODELS, default=None,
                        help="closed: TR-10's closed forms (default); curve: the measured thrust "
                             "curves; atmosphere: the curves through the standard atmosphere "
                             "(with --csv, a first line '# model: NAME' names it)")
    parser.add_argument("--flight", type=whole, metavar="N",
                        help="draw the worksheet's N-th measured flight (1-based) over the "
                             "prediction, with the apogee and time differences and the delay "
                             "against the measured apogee (with --csv: a last column "
                             "measured_altitude_ft)")
    parser.add_argument("--units", choices=("ft", "m"),
                        help="with --flight: the altitude unit of a log that does not state it")


def _solution(path: Path):
    ws = load(path)
    sol = solve(ws, base_dir=path.parent)
    if not sol.ok:
        raise InputError(file_problems(path, ws, sol.problems))
    return sol


def _profile(path: Path, sol, step, **how):
    """profile_of, a refusal naming the worksheet file."""
    try:
        return profile_of(sol, step, base_dir=path.parent, **how)
    except InputError as err:
        if how.get("model", "closed") == "closed":
            raise
        raise InputError(f"{path}: {err}", field=err.field) from None


def run(args) -> int:
    path = Path(args.file)
    step = _step(args.step)
    sol = _solution(path)
    model = args.model or "closed"
    if args.flight is not None:
        return _against_flight(args, path, sol, step, model)
    if args.units:
        raise InputError("--units goes with --flight N: the unit of the flight's log")
    if args.csv:
        profile = _profile(path, sol, step, drag_free=args.drag_free, model=model)
        if args.model:
            sys.stdout.write(f"# model: {model}\n")
        sys.stdout.writelines(profile.csv_lines())
        if profile.landed_before_ejection:
            print(f"tr10tui profile: {profile.message}", file=sys.stderr)
        return 0
    if model != "closed" and (args.tui or args.drag_free):
        raise InputError(f"--model {model} is drawn as text beside the closed form: leave out "
                         + ("--tui" if args.tui else "--drag-free"))
    profile = _profile(path, sol, step, model=model)
    comparison = profile_of(sol, step, drag_free=True) if args.drag_free else None
    if model != "closed":
        comparison = profile_of(sol, step)
    if args.tui:
        from tr10tui.app.profile_screen import ProfileScreen
        from tr10tui.app.viewer import FigureViewer

        FigureViewer(lambda: ProfileScreen(sol, drag_free=args.drag_free, step_s=step)).run()
        return 0
    sys.stdout.write(draw(sol, profile, comparison))
    return 0


def _against_flight(args, path: Path, sol, step, model) -> int:
    """``--flight N``: the measured flight over the prediction, drawn or as CSV."""
    from tr10tui.studies.measured import compare_flight

    if args.tui:
        raise InputError("--flight is drawn as text: leave out --tui")
    if args.drag_free and (args.csv or model != "closed"):
        raise InputError("--flight compares the measurement with the prediction: leave out "
                         "--drag-free" + (" with --csv" if args.csv else f" with --model {model}"))
    try:
        found = compare_flight(sol, args.flight, path.parent, model, step_s=step,
                               units=args.units)
    except Tr10Error as err:
        raise InputError(f"{path}: {err}", field=getattr(err, "field", None)) from None
    if args.csv:
        if not found.has_trace:
            raise InputError(f"{path}: flight {args.flight} ({found.source}) has no log, only "
                             "its numbers: there is no trace for a measured_altitude_ft column "
                             "(leave out --csv to compare them with the prediction)")
        said = "; ".join(found.lines()[1:4])
        sys.stdout.write(f"# model: {model}\n# flight {args.flight}: {found.source}: {said}\n")
        sys.stdout.writelines(found.csv_lines())
        return 0
    comparison = None
    if args.drag_free:
        comparison = profile_of(sol, step, drag_free=True)
    elif model != "closed":
        comparison = profile_of(sol, step)
    sys.stdout.write(draw(sol, found.profile, comparison, measured=found))
    return 0


def draw(sol, profile, comparison=None, *, width=None, height=None, color=None,
         measured=None) -> str:
    """The four panels as text for a terminal ``width`` × ``height`` (default: this one).

    ``measured`` (a :class:`~tr10tui.studies.measured.FlightComparison`) is drawn
    on the altitude panel and said below the events.
    """
    from rich.text import Text

    from tr10tui.plots import PROFILE_QUANTITIES, draw_profile_panel, events_text, set_ticks
    from tr10tui.plots.text import color_wanted, new_figure, plot_text, rich_text

    size = shutil.get_terminal_size((100, 32))
    width = width or size.columns
    height = height or size.lines
    color = color_wanted() if color is None else color
    title = f"Flight profile: {visible(sol.worksheet.title)}"
    if profile.model == "closed":
        events = events_text(profile, comparison)
    else:  # the closed form beside a numerical model's flight
        title += f" ({_MODEL_WORDS[profile.model]})"
        events = events_text(profile)
        events.append(f"\n╌╌ TR-10's closed form: apogee {comparison.apogee.altitude_ft:.0f} ft "
                      f"at {comparison.apogee.t_s:.2f} s", style="bold")
    shown = [Text(title, style="bold"), events]
    if measured is not None:
        from tr10tui.plots.profile import measured_text

        shown.append(measured_text(measured))
    header = rich_text(*shown, width=width, color=color)
    # Two panels a row where they are wide enough, else one; never so flat they cannot be read.
    two_wide = width >= 72
    panel_w = width // 2 if two_wide else width
    per_column = 2 if two_wide else 4
    panel_h = max(10, (height - header.count("\n") - 1) // per_column)
    plt = new_figure()  # sized as asked: printed text may run longer than the terminal
    if two_wide:
        plt.subplots(2, 2)
    else:
        plt.subplots(4, 1)
    for k, (quantity, _, _) in enumerate(PROFILE_QUANTITIES):
        sub = plt.subplot(k // 2 + 1, k % 2 + 1) if two_wide else plt.subplot(k + 1, 1)
        x_range, y_range = draw_profile_panel(sub, profile, quantity, comparison, width=panel_w,
                                              measured=measured)
        set_ticks(sub, y_range, panel_h, panel_w, x_range)
    text = plot_text(plt, width, per_column * panel_h, color=color)
    return text.rstrip("\n") + "\n" + header
