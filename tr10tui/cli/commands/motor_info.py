"""``tr10tui motor-info FILE.eng [--json]``: what a RASP thrust-curve file holds.

The file's name and the motors' names are shown with their control characters made
visible (:func:`tr10tui.textsafe.visible`): a name cannot send an escape to the terminal.
"""

import json

from tr10tui.catalog.eng import find_motor, read_eng
from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.output import prose
from tr10tui.textsafe import visible

NAME = "motor-info"
HELP = BY_NAME[NAME].help


def add_arguments(parser):
    parser.add_argument("file", help="a RASP .eng thrust-curve file")
    parser.add_argument(
        "--json",
        action="store_true",
        help="print JSON: one object, or a list when the file holds several motors",
    )
    parser.add_argument(
        "--motor",
        metavar="NAME",
        help="only this motor of the file (by designation, e.g. C6 or C6-0)",
    )
    parser.add_argument(
        "--maker",
        metavar="CODE",
        help="with --motor: only motors of this manufacturer code (as written in the file)",
    )


def summary(motor) -> dict:
    """The JSON object for one motor."""
    return {
        "designation": motor.designation,
        "diameter_mm": motor.diameter_mm,
        "delays": list(motor.delays),
        "total_impulse_ns": motor.total_impulse_ns,
        "burn_s": motor.burn_s,
        "average_thrust_oz": motor.average_thrust_oz,
        "peak_thrust_oz": motor.peak_thrust_oz,
        "propellant_oz": motor.propellant_oz,
        "weight_oz": motor.weight_oz,
        "impulse_class": motor.impulse_class,
    }


def _delays(motor) -> str:
    text = motor.delay_text
    return f"{text} (plugged)" if motor.plugged else text


def _block(motor) -> str:
    return "\n".join(
        [
            f"{visible(motor.designation)}  ({visible(motor.manufacturer)}), class {motor.impulse_class}, "
            f"{motor.diameter_mm:g} x {motor.length_mm:g} mm, delays {_delays(motor)}",
            f"  total impulse   {motor.total_impulse_ns:8.3f} N-s",
            f"  burn time       {motor.burn_s:8.3f} s",
            f"  average thrust  {motor.average_thrust_oz:8.2f} oz  ({motor.average_thrust_n:.2f} N)",
            f"  peak thrust     {motor.peak_thrust_oz:8.2f} oz  ({motor.peak_thrust_n:.2f} N)",
            f"  propellant      {motor.propellant_oz:8.3f} oz  ({motor.propellant_kg * 1000:.2f} g)",
            f"  loaded weight   {motor.weight_oz:8.3f} oz  ({motor.total_kg * 1000:.2f} g)",
            f"  curve points    {motor.point_count:8d}  (line {motor.line})",
        ]
    )


def _table(motors) -> str:
    head = (
        f"{'motor':<10} {'maker':<7} {'class':>5} {'I N-s':>9} {'t_b s':>7} "
        f"{'avg oz':>8} {'peak oz':>8} {'prop oz':>8} {'wt oz':>8}  delays"
    )
    rows = [head, "-" * len(head)]
    for m in motors:
        rows.append(
            f"{visible(m.designation):<10} {visible(m.manufacturer):<7} {m.impulse_class:>5} "
            f"{m.total_impulse_ns:9.3f} {m.burn_s:7.3f} {m.average_thrust_oz:8.2f} "
            f"{m.peak_thrust_oz:8.2f} {m.propellant_oz:8.3f} {m.weight_oz:8.3f}  {_delays(m)}"
        )
    return "\n".join(rows)


def run(args) -> int:
    motors = read_eng(args.file)
    if args.motor:
        motors = [find_motor(motors, args.motor, manufacturer=args.maker)]
    if args.json:
        data = [summary(m) for m in motors]
        print(json.dumps(data[0] if len(data) == 1 else data, indent=2))
        return 0
    if len(motors) == 1:
        prose(f"{visible(args.file, limit=400)}:")
        print(_block(motors[0]))
    else:
        prose(f"{visible(args.file, limit=400)}: {len(motors)} motors")
        print(_table(motors))
    return 0
