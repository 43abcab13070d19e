"""``tr10tui flights FILE``: the measured flights a worksheet keeps (its ``[[flights]]`` table).

Lists them, each with the delay against its measurement (the ejection before,
near or after the measured apogee: :func:`tr10tui.studies.measured.check_flights`;
``--json`` gives them as ``ejection_checks``, one per flight, beside ``flights``);
``--add LOG`` records an altimeter's log (its apogee, time to apogee
and ejection time, and the log's path relative to the worksheet's folder);
``--add-tracking single|azimuth|in-line`` records a tracking reduction (the
angles, and the altitude they give).  Experiments 2 and 4 (``measure-cd``,
``temperature``) then use them.  Adding rewrites the file in tr10tui's canonical
form (:func:`tr10tui.worksheet.save`); nothing is written when anything is refused.
"""

import argparse

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._common import add_file, add_json, file_errors, number, print_json
from tr10tui.cli.output import prose
from tr10tui.errors import InputError
from tr10tui.studies.flights import (
    TRACKING_KEYS,
    flight_from_log,
    flight_from_tracking,
    flights_from_table,
    flights_to_table,
)
from tr10tui.studies.measured import MeasuredFlight, check_flights, ejection_check
from tr10tui.studies.tables import cell
from tr10tui.textsafe import visible
from tr10tui.worksheet import load, save
from tr10tui.worksheet.verdict import NEAR_APOGEE_S

NAME = "flights"
HELP = BY_NAME[NAME].help

_EPILOG = """\
tracking (TR-3's reductions, angles in degrees, lengths in feet):
  single    one station a measured --distance from the pad reads the --elevation
            angle at apogee: h = d tan E
  azimuth   two theodolites a --baseline apart each read an elevation and an
            azimuth from the baseline (--elevation1 --azimuth1 --elevation2
            --azimuth2); a track whose two answers differ by more than 10 %
            (closure) is refused unless --keep-open-track
  in-line   two elevation-only stations in line with the rocket, a --baseline
            apart (--elevation1 --elevation2), and --same-side or --between

A log must lie inside the worksheet's folder (a worksheet keeps its path
relative to the folder); one outside it, by its path or through a symbolic
link, is refused before it is opened."""

#: The command line's name for each tracking reading (the table's key on the right).
_READINGS = {"distance": "distance_ft", "elevation": "elevation_deg",
             "baseline": "baseline_ft", "elevation1": "elevation1_deg",
             "azimuth1": "azimuth1_deg", "elevation2": "elevation2_deg",
             "azimuth2": "azimuth2_deg"}


def add_arguments(parser) -> None:
    parser.epilog = _EPILOG
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    add_file(parser)
    what = parser.add_mutually_exclusive_group()
    what.add_argument("--add", metavar="LOG", help="record an altimeter's log (inside the "
                                                   "worksheet's folder)")
    what.add_argument("--add-tracking", choices=tuple(TRACKING_KEYS), metavar="METHOD",
                      help="record a tracking reduction: single, azimuth or in-line")
    parser.add_argument("--note", default="", metavar="TEXT", help="a note for the flight")
    parser.add_argument("--temperature", type=number, metavar="F",
                        help="the launch temperature [°F] (Experiment 4 uses it)")
    parser.add_argument("--units", choices=("ft", "m"),
                        help="the altitude unit of a log that does not state it (--add LOG, "
                             "or the recorded logs the listing reads)")
    parser.add_argument("--time", type=number, metavar="S",
                        help="tracking: the stopwatch time from lift-off to apogee [s]")
    parser.add_argument("--distance", type=number, metavar="FT",
                        help="single: the station's distance from the pad [ft]")
    parser.add_argument("--elevation", type=number, metavar="DEG",
                        help="single: the elevation angle at apogee [deg]")
    parser.add_argument("--baseline", type=number, metavar="FT",
                        help="azimuth, in-line: the distance between the two stations [ft]")
    for k in (1, 2):
        parser.add_argument(f"--elevation{k}", type=number, metavar="DEG",
                            help=f"azimuth, in-line: station {k}'s elevation angle [deg]")
        parser.add_argument(f"--azimuth{k}", type=number, metavar="DEG",
                            help=f"azimuth: station {k}'s azimuth from the baseline [deg]")
    side = parser.add_mutually_exclusive_group()
    side.add_argument("--same-side", dest="same_side", action="store_const", const=True,
                      help="in-line: both stations on the same side of the rocket")
    side.add_argument("--between", dest="same_side", action="store_const", const=False,
                      help="in-line: the rocket between the two stations")
    parser.add_argument("--keep-open-track", action="store_true",
                        help="azimuth: record a track that does not close")
    add_json(parser)


def _tracking_readings(args) -> dict:
    """The readings the tracking method takes; any other reading given is refused."""
    method = args.add_tracking
    given = {key: getattr(args, arg) for arg, key in _READINGS.items()
             if getattr(args, arg) is not None}
    if args.same_side is not None:
        given["same_side"] = args.same_side
    wanted = TRACKING_KEYS[method] if method else ()
    for key in given:
        if key not in wanted:
            option = "--same-side/--between" if key == "same_side" else \
                "--" + next(arg for arg, k in _READINGS.items() if k == key)
            raise InputError(f"{option} is not a reading of "
                             + (f"{method} tracking" if method else "a log: it goes with "
                                "--add-tracking"), key)
    missing = [key for key in wanted if key not in given]
    if missing:
        options = ["--same-side or --between" if key == "same_side" else
                   "--" + next(arg for arg, k in _READINGS.items() if k == key) for key in wanted]
        raise InputError(f"{method} tracking needs " + ", ".join(options), missing[0])
    return given


def run(args) -> int:
    from pathlib import Path

    path = Path(args.file)
    ws = load(path)  # errors name the file and line
    with file_errors(path):
        saved = flights_from_table(ws.extra.get("flights"))
    adding = args.add is not None or args.add_tracking is not None
    readings = _tracking_readings(args)
    if not adding:
        extra = [name for name, value in (("--note", args.note), ("--temperature",
                 args.temperature), ("--time", args.time)) if value]
        if extra:
            raise InputError(f"{extra[0]} goes with --add or --add-tracking")
        return _list(path, saved, args.json, args.units)
    if args.add is not None:
        if args.time is not None or args.keep_open_track:
            raise InputError("--time and --keep-open-track go with --add-tracking: a log gives "
                             "its own time to apogee")
        record, found = flight_from_log(args.add, path.parent, note=args.note,
                                        temperature_f=args.temperature, units=args.units)
        twice = [k for k, f in enumerate(saved, start=1) if f.log == record.log]
        if twice:
            raise InputError(f"{args.add}: already recorded in {path} as flight {twice[0]}")
        said = ["ejection " + ("not found" if record.ejection_time_s is None
                               else f"{record.ejection_time_s:.2f} s after lift-off")]
        said.append(ejection_check(MeasuredFlight(len(saved) + 1, record, found)).words)
        said += list(found.warnings)
    else:
        if args.units:
            raise InputError("--units goes with --add LOG")
        with file_errors(path):  # the readings' refusals name the worksheet they were for
            record, found = flight_from_tracking(args.add_tracking, readings, time_s=args.time,
                                                 note=args.note, temperature_f=args.temperature,
                                                 keep_open=args.keep_open_track)
        said = [found.method] + list(found.warnings)
    flights = saved + [record]
    ws.extra["flights"] = flights_to_table(flights)
    save(ws, path)
    if args.json:
        print_json({"added": flights_to_table([record])[0], "flights": len(flights)})
        return 0
    prose(f"{visible(path)}: flight {len(flights)} added from {visible(record.source)}: apogee "
          f"{cell(record.apogee_ft, 1, 'ft')}, time to apogee {cell(record.time_s, 2, 's')}")
    for line in said:
        prose(f"  {visible(line, limit=None)}")
    return 0


def _list(path, flights, as_json: bool, units=None) -> int:
    checks = check_flights(flights, path.parent, units=units)
    if as_json:
        print_json({"flights": flights_to_table(flights),
                    "ejection_checks": [c.to_json() for c in checks]})
        return 0
    if not flights:
        prose(f"{visible(path)}: no flights recorded (add one with --add LOG or --add-tracking)")
        return 0
    prose(f"{visible(path)}: {len(flights)} flight(s)")
    print(f"  {'#':>2}  {'apogee':>10}  {'to apogee':>9}  {'ejection':>8}  {'temp':>7}  source")
    for k, f in enumerate(flights, start=1):
        print(f"  {k:>2}  {cell(f.apogee_ft, 1, 'ft'):>10}  {cell(f.time_s, 2, 's'):>9}  "
              f"{cell(f.ejection_time_s, 2, 's'):>8}  {cell(f.temperature_f, 0, '°F'):>7}  "
              f"{visible(f.source)}" + (f"  ({visible(f.note)})" if f.note else ""))
    print(f"  the delay against the measurement (near: within {NEAR_APOGEE_S:g} s of the "
          "measured apogee):")
    for check in checks:
        print(f"  {visible(check.words, limit=None)}")
    return 0
