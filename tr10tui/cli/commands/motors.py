"""``tr10tui motors``: list today's motors (the bundled library), or TR-10's (``--report``).

The default lists the motor library (the "current" data set a worksheet flies by
default, docs/model.md §5.7): one line per motor (its default file; ``--all``
every file), filtered by ``--class``, ``--diameter`` and ``--maker``.
``--report`` lists the report's catalogue instead, as this command always did
(the "report" data set); ``--user`` the motor files in the user's folder.
``--json`` prints a list of objects for programs.
"""


from tr10tui.catalog.motors import Motor, all_motors
from tr10tui.catalog.no_longer_made import no_longer_made
from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._common import number, print_json
from tr10tui.cli.output import prose
from tr10tui.textsafe import visible
from tr10tui.units import G_PER_OZ, OZF_PER_N

NAME = "motors"
HELP = BY_NAME[NAME].help


def add_arguments(parser):
    parser.add_argument(
        "--json",
        action="store_true",
        help="print the motors as a JSON list of objects instead of a table",
    )
    source = parser.add_mutually_exclusive_group()
    source.add_argument(
        "--report",
        action="store_true",
        help="list the report's catalogue (TR-10's figures, the 'report' data set) instead",
    )
    source.add_argument(
        "--user",
        action="store_true",
        help="list the .eng files in your motor folder instead (TR10TUI_MOTOR_DIR moves it)",
    )
    parser.add_argument("--class", dest="class_", metavar="CLASS",
                        help="only this impulse class (1/4A, 1/2A, A, B, C, D, ...)")
    parser.add_argument("--diameter", type=number, metavar="MM",
                        help="only motors of this diameter [mm] (within 0.5 mm): 13, 18, 24, 29")
    parser.add_argument("--maker", metavar="NAME",
                        help="only this maker's motors (Estes, Quest, AeroTech, ...)")
    parser.add_argument("--all", action="store_true",
                        help="every file of the library, not only each motor's default one")


def run(args) -> int:
    if args.user:
        return _run_user(args)
    if args.report:
        return _run_report(args)
    from tr10tui.catalog.library import search

    motors = search(class_=args.class_, diameter_mm=args.diameter, maker=args.maker,
                    include_alternatives=args.all)
    gone = no_longer_made(_filtered_report(args))
    if args.json:
        records = [library_record(m) for m in motors] + [gone_record(m, d) for m, d in gone]
        print_json(records, readable=True)
    else:
        print(format_library_table(motors, gone))
    return 0


def _filtered_report(args) -> list[Motor]:
    """The report's motors that pass the command line's filters."""
    motors = all_motors()
    if args.class_ is not None:
        from tr10tui.catalog.designations import class_bounds

        class_bounds(args.class_)  # refuses a name that is not a class, listing them
        motors = [m for m in motors if m.impulse_class == args.class_.strip().upper()]
    if args.diameter is not None:
        motors = [m for m in motors if m.diameter_mm is not None
                  and abs(m.diameter_mm - args.diameter) <= 0.5]
    if args.maker is not None:
        from tr10tui.catalog.library import canonical_maker

        motors = motors if canonical_maker(args.maker) == "Estes" else []
    return motors


def gone_record(motor: Motor, delays) -> dict:
    """A report motor (or some of its delays) no longer made, with the library's keys."""
    return {
        "maker": "Estes",
        "designation": motor.code,
        "common_name": motor.code,
        "impulse_class": motor.impulse_class,
        "average_thrust_n": motor.thrust_oz / OZF_PER_N,
        "average_thrust_oz": motor.thrust_oz,
        "burn_s": motor.burn_s,
        "total_impulse_ns": motor.total_impulse_ns,
        "diameter_mm": motor.diameter_mm,
        "delays": list(delays),
        "plugged": False,
        "propellant_oz": motor.propellant_oz,
        "weight_oz": motor.weight_oz,
        "data_source": "report",
        "no_longer_made": True,
        "data_set": "report",
        "file": "motors.toml",
    }


def _run_report(args) -> int:
    """``--report``: the report's catalogue, as this command listed it before the library."""
    motors = _filtered_report(args)
    if args.json:
        print_json([motor_record(m) for m in motors], readable=True)
    else:
        print(format_table(motors))
    return 0


def library_record(motor) -> dict:
    """One library motor (a :class:`~tr10tui.catalog.library.LibraryMotor`) as JSON-ready data."""
    return {
        "maker": motor.maker,
        "designation": motor.designation,
        "common_name": motor.common_name,
        "impulse_class": motor.class_,
        "average_thrust_n": motor.total_impulse_ns / motor.burn_time_s,
        "average_thrust_oz": motor.total_impulse_ns / motor.burn_time_s * OZF_PER_N,
        "burn_s": motor.burn_time_s,
        "total_impulse_ns": motor.total_impulse_ns,
        "peak_thrust_n": motor.peak_thrust_n,
        "diameter_mm": motor.diameter_mm,
        "length_mm": motor.length_mm,
        "delays": list(motor.delays),
        "plugged": motor.plugged,
        "propellant_oz": motor.propellant_g / G_PER_OZ,
        "weight_oz": motor.loaded_g / G_PER_OZ,
        "data_source": motor.data_source,
        "out_of_production": motor.out_of_production,
        "no_longer_made": motor.out_of_production is True,
        "data_set": "current",
        "file": motor.file,
    }


_LIBRARY_HEADINGS = ("maker", "motor", "class", "T N", "T oz", "t_b s", "I N·s", "dia mm",
                     "delays s", "data", "file")


def _library_row(m) -> tuple[str, ...]:
    delays = ", ".join(str(d) for d in m.delays)
    if m.plugged:
        delays = f"{delays}, P" if delays else "P"
    gone = " *" if m.out_of_production else ""
    thrust_n = m.total_impulse_ns / m.burn_time_s
    return (m.maker, m.designation + gone, m.class_, f"{thrust_n:.2f}",
            f"{thrust_n * OZF_PER_N:.1f}", f"{m.burn_time_s:.2f}", f"{m.total_impulse_ns:.2f}",
            f"{m.diameter_mm:g}", delays, m.data_source, m.file)


def _gone_row(motor: Motor, delays) -> tuple[str, ...]:
    thrust_n = motor.thrust_oz / OZF_PER_N
    size = "?" if motor.diameter_mm is None else f"{motor.diameter_mm:g}"
    return ("Estes", f"{motor.code} *", motor.impulse_class, f"{thrust_n:.2f}",
            f"{motor.thrust_oz:.1f}", f"{motor.burn_s:.2f}", f"{motor.total_impulse_ns:.2f}", size,
            ", ".join(str(d) for d in delays), "report", "motors.toml")


def format_library_table(motors, gone=()) -> str:
    """Library motors as a plain-text table, one motor a line, then the report's motors
    (or delays) no longer made, marked *, with footnotes."""
    if not motors and not gone:
        return "No motor of the library passes those filters."
    rows = [_LIBRARY_HEADINGS, *(_library_row(m) for m in motors),
            *(_gone_row(m, d) for m, d in gone)]
    widths = [max(len(row[i]) for row in rows) for i in range(len(_LIBRARY_HEADINGS))]
    numeric = {3, 4, 5, 6, 7}

    def line(row):
        cells = (c.rjust(w) if i in numeric else c.ljust(w)
                 for i, (c, w) in enumerate(zip(row, widths, strict=True)))
        return "  ".join(cells).rstrip()

    body = [line(r) for r in rows[1:]]
    out = [line(rows[0]), "  ".join("-" * w for w in widths), *body[:len(motors)]]
    if gone:
        out += ["", "No longer made (TR-10's figures; a worksheet's designation still reaches "
                "them):", *body[len(motors):]]
    out += ["", f"{len(motors)} motor{'s' if len(motors) != 1 else ''} of today's library.  "
            "T = total impulse / burn time of each thrust-curve file",
            "(thrustcurve.org, as OpenRocket bundles them).  P: made plugged (no ejection "
            "charge).",
            "* no longer made: the delays listed are those today's Estes motor is not made with.",
            "tr10tui motors --report lists the report's catalogue."]
    return "\n".join(out)


def motor_record(motor: Motor) -> dict:
    """One motor as a JSON-ready dict (units in the key names)."""
    return {
        "code": motor.code,
        "designations": list(motor.designations),
        "thrust_oz": motor.thrust_oz,
        "burn_s": motor.burn_s,
        "propellant_oz": motor.propellant_oz,
        "weight_oz": motor.weight_oz,
        "delays": list(motor.delays),
        "figures": list(motor.figures),
        "discontinued": motor.discontinued,
        "total_impulse_ns": motor.total_impulse_ns,
        "impulse_class": motor.impulse_class,
        "discontinued_delays": list(motor.discontinued_delays),
        "charts_as": motor.charts_as,
        "suffix": motor.suffix,
        "diameter_mm": motor.diameter_mm,
        "weight_source": motor.weight_source,
        "source": motor.source,
    }


_HEADINGS = (
    "motor",
    "class",
    "T oz",
    "t_b s",
    "W_p oz",
    "weight oz",
    "I N·s",
    "delays s",
    "figures",
    "notes",
)


def _row(motor: Motor) -> tuple[str, ...]:
    delays = ", ".join(f"{d}*" if d in motor.discontinued_delays else str(d) for d in motor.delays)
    notes = []
    if motor.discontinued:
        notes.append("no longer available")
    if motor.charts_as != motor.code:
        notes.append(f"read on the {motor.charts_as} charts")
    if motor.suffix:
        notes.append(f"written {motor.designations[-1]}")
    return (
        motor.code,
        motor.impulse_class,
        f"{motor.thrust_oz:g}",
        f"{motor.burn_s:.2f}",
        f"{motor.propellant_oz:.4f}",
        f"{motor.weight_oz:.2f}",
        f"{motor.total_impulse_ns:.2f}",
        delays,
        "/".join(motor.figures),
        "; ".join(notes),
    )


def format_table(motors) -> str:
    """The catalogue as a plain-text table, one motor a line, with footnotes."""
    rows = [_HEADINGS, *(_row(m) for m in motors)]
    widths = [max(len(row[i]) for row in rows) for i in range(len(_HEADINGS))]
    numeric = {2, 3, 4, 5, 6}

    def line(row):
        cells = (
            c.rjust(w) if i in numeric else c.ljust(w)
            for i, (c, w) in enumerate(zip(row, widths, strict=True))
        )
        return "  ".join(cells).rstrip()

    out = [line(rows[0]), "  ".join("-" * w for w in widths)]
    out += [line(row) for row in rows[1:]]
    out.append("")
    out.append("* delay no longer available.  T, t_b and W_p as printed on the report's chart")
    out.append(
        "  pages; weights from its worked examples or, where it gives none, a RASP .eng file."
    )
    return "\n".join(out)


def _run_user(args) -> int:
    """``--user``: the motors of the user's folder, and the files left out (exit 0)."""
    from tr10tui.catalog.user_folder import ENV_VAR, scan_user_motors, user_motor_dir
    from tr10tui.cli.commands.motor_info import summary

    folder = user_motor_dir()
    found, errors = scan_user_motors(folder)
    if args.json:
        records = [
            {"file": str(path), **summary(m), "manufacturer": m.manufacturer, "plugged": m.plugged}
            for path, m in found
        ]
        data = {"folder": str(folder), "motors": records, "errors": errors}
        print_json(data, readable=True)
        return 0
    prose(f"Your motor folder: {visible(folder, limit=400)}  (set {ENV_VAR} to use another)")
    if not found:
        state = "" if folder.is_dir() else " (it does not exist yet: create it)"
        prose(f"No motors there{state}. Put RASP .eng thrust-curve files from thrustcurve.org in it.")
    else:
        files = len({path for path, _ in found})
        print(format_user_table(found))
        prose(f"{len(found)} motor{'s' if len(found) != 1 else ''} in {files} "
              f"file{'s' if files != 1 else ''}.")
    for error in errors:
        prose(f"left out: {visible(error, limit=None)}")  # already visible: a second look
    return 0


def format_user_table(found) -> str:
    """The user's motors as a plain-text table: one motor a line, with its file's name."""
    rows = [("motor", "maker", "class", "T oz", "t_b s", "W_p oz", "weight oz", "delays", "file")]
    for path, m in found:
        rows.append((
            visible(m.designation),
            visible(m.manufacturer),
            m.impulse_class,
            f"{m.average_thrust_oz:.2f}",
            f"{m.burn_s:.2f}",
            f"{m.propellant_oz:.4f}",
            f"{m.weight_oz:.2f}",
            m.delay_text + (" (plugged)" if m.plugged else ""),
            visible(path.name),
        ))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    numeric = {3, 4, 5, 6}
    lines = []
    for row in rows:
        cells = (c.rjust(w) if i in numeric else c.ljust(w)
                 for i, (c, w) in enumerate(zip(row, widths, strict=True)))
        lines.append("  ".join(cells).rstrip())
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
