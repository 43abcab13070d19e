"""``tr10tui temperature FILE``: Experiment 4, apogee against launch temperature."""

import numpy as np

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._common import (
    MAX_ROWS,
    add_file,
    add_json,
    file_errors,
    load_rocket,
    number,
    print_json,
    read_flights,
    say,
    title,
)
from tr10tui.errors import InputError
from tr10tui.studies.checks import check_number
from tr10tui.studies.tables import cell
from tr10tui.studies.temperature import temperature_study

NAME = "temperature"
HELP = BY_NAME[NAME].help


def add_arguments(parser) -> None:
    parser.epilog = ("Air density from the site altitude and the temperature (the report's "
                     "Figure 9 correction). Measured flights of the file's [[flights]] table are "
                     "listed at their temperature_f (the worksheet's when they give none). The "
                     "report's cases are flown with this rocket; the report's own apogees are for "
                     "its 1-ounce A8-4 sample rocket (worksheets/denver.toml).")
    add_file(parser)
    parser.add_argument("--from", dest="start", type=number, default=-20.0, metavar="F",
                        help="lowest temperature [°F] (default -20)")
    parser.add_argument("--to", dest="stop", type=number, default=110.0, metavar="F",
                        help="highest temperature [°F] (default 110)")
    parser.add_argument("--step", type=number, default=10.0, metavar="F",
                        help="temperature step [°F] (default 10)")
    parser.add_argument("--site-ft", type=number, default=None, metavar="FT",
                        help="launch-site altitude [ft] (default: the worksheet's)")
    add_json(parser)


def _temperatures(args) -> np.ndarray:
    """--from, --from + --step, ... up to --to [°F]."""
    step = check_number(args.step, "--step", "°F", above=True)
    check_number(args.stop, "--to", "°F", low=args.start)
    count = int(np.floor((args.stop - args.start) / step + 1e-9)) + 1
    if count > MAX_ROWS:
        raise InputError("too many temperatures: use a larger --step")
    return args.start + step * np.arange(count)


def run(args) -> int:
    path, ws, rocket = load_rocket(args.file)
    with file_errors(path):
        result = temperature_study(rocket, _temperatures(args), read_flights(ws),
                                   site_altitude_ft=args.site_ft)
    if args.json:
        print_json(result.to_json())
        return 0
    say(f"{title(rocket.title)}: apogee against launch temperature at "
        f"{result.site_altitude_ft:,.0f} ft", wrap=True)
    say(f"  {'°F':>6}{'apogee':>10}{'coast':>8}")
    for t, a, c in zip(result.temperatures_f, result.apogee_ft, result.coast_time_s, strict=True):
        say(f"  {t:6g}{cell(float(a), 0, 'ft'):>10}{cell(float(c), 2, 's'):>8}")
    cur = result.current
    say(f"  this worksheet ({cur.altitude_ft:,.0f} ft, {cur.temperature_f:g} °F, K "
        f"{cur.sigma:.3f}): {cur.apogee_ft:.0f} ft", wrap=True)
    for c in result.cases:
        report = (f" (the report, for its own rocket: {c.report_apogee_ft:.0f} ft)"
                  if c.report_apogee_ft else "")
        say(f"  {c.name}: K {c.sigma:.3f}, apogee {c.apogee_ft:.0f} ft{report}", wrap=True)
    say("  K: the density factor (the report's Figure 1).")
    for t, a, note in result.flights:  # at most MAX_FLIGHTS
        say(f"  measured at {t:g} °F: {a:g} ft{(' — ' + title(note)) if note else ''}", wrap=True)
    return 0
