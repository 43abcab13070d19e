"""A stage's motor named by a designation ("C6-5"), from the worksheet's motor data set.

docs/model.md §5.7.  Two data sets (the worksheet's top-level ``motor_data``):

* ``"current"`` (the default), :func:`current_motor`: today's motor from the
  bundled thrust-curve library (:func:`tr10tui.catalog.library.find_library_motor`:
  the measured file of the motor; several makers and none named: Estes where
  Estes makes it, otherwise refused with the makers listed; ``manufacturer``
  names another).  Average thrust = total impulse / burn time, burn time,
  propellant and loaded weight are the file's, read from the library's index
  (no numpy, no curve read).  A motor or delay the library does not have but the
  report's catalogue does (the A5, the B14, the A8-4) comes from the report's
  figures, with a note.  ``delay_s`` is always the delay flown; a delay the
  motor is not made with is flown too (the flier's checks warn); a motor made
  with several delays and none chosen is flown, and step 8 names the delay to fly.
* ``"report"``, :func:`report_motor`: the figures TR-10's chart pages print
  (:mod:`tr10tui.catalog.motors`), as the report's worked examples use them;
  the designation must name a delay the report lists, as before.

Each returns a :class:`~tr10tui.worksheet.solution.MotorData` without the
stage's overrides (``tr10tui.worksheet.stage_motor.resolve_motor`` applies
them), or None with the problems recorded on the checker.
"""

from __future__ import annotations

import math

from tr10tui.catalog import designation, get_motor, resolve_designation
from tr10tui.catalog.designations import DesignationError, code_of, parse_designation, with_delay
from tr10tui.errors import CatalogError, Tr10Error
from tr10tui.units import G_PER_OZ, OZF_PER_N
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.limits import MAX_DELAY_S
from tr10tui.worksheet.solution import InputGroup, MotorData

__all__ = ["checked_maker", "current_motor", "delay_words", "flown_delay", "report_data",
           "report_motor"]

_G = InputGroup


def delay_words(delays) -> str:
    """"delays of 0, 3, 5 or 7 s", "a 5 s delay", or "no delay (plugged)"."""
    if not delays:
        return "no delay (plugged)"
    if len(delays) == 1:
        return f"a {delays[0]} s delay"
    return "delays of " + ", ".join(str(d) for d in delays[:-1]) + f" or {delays[-1]} s"


def checked_maker(ck, stage, where: str, prefix: str):
    """The stage's ``manufacturer`` as the library names it, None when not given, or
    False when it is no maker the library knows (a problem is recorded)."""
    text = stage.manufacturer
    if text is None or not str(text).strip():
        return None
    from tr10tui.catalog.library import canonical_maker

    try:
        return canonical_maker(str(text))
    except CatalogError as err:
        ck.add(f"{where}.manufacturer", f"{prefix}{err}", _G.MOTOR)
        return False


def report_data(motor, delay, notes=(), delay_open=False) -> MotorData:
    """The report's figures of catalogue ``motor`` flown with ``delay`` [s] (NaN: open)."""
    if delay_open or not math.isfinite(delay):
        shown = motor.code
    elif delay in motor.delays:
        shown = designation(motor, int(delay))
    else:  # a delay the report does not list (the current data set flies it, with a warning)
        shown = f"{motor.code}-{fmt.given(delay)}{motor.suffix}"
    return MotorData(
        designation=shown,
        code=motor.code,
        delay_s=float(delay),
        delays=tuple(motor.delays),
        weight_oz=motor.weight_oz,
        propellant_oz=motor.propellant_oz,
        thrust_oz=motor.thrust_oz,
        burn_s=motor.burn_s,
        figures=tuple(motor.figures),
        discontinued=bool(motor.discontinued),
        charts_as=motor.charts_as,
        source="catalogue",
        notes=tuple(notes),
        data_set="report",
        source_file="motors.toml",
        maker="Estes",
        diameter_mm=motor.diameter_mm,
        delay_open=delay_open,
    )


# --------------------------------------------------------------------------- "report"


def report_motor(ck, stage, where: str, prefix: str) -> MotorData | None:
    """The report's figures of the stage's designation (the ``"report"`` data set)."""
    text = str(stage.motor).strip()
    maker = checked_maker(ck, stage, where, prefix)
    if maker is False:
        return None
    if maker not in (None, "Estes"):
        ck.add(f"{where}.manufacturer", f"{prefix}the report's data set holds Estes motors "
               f"only, not {maker}'s: clear manufacturer, or fly today's motors "
               '(motor_data = "current")', _G.MOTOR)
        return None
    typed_delay = ck.number(stage.delay_s, f"{where}.delay_s", f"{prefix}ejection delay",
                            "seconds", _G.DELAY, required=False, allow_zero=True,
                            high=MAX_DELAY_S)
    try:
        motor, delay = resolve_designation(text)
    except (Tr10Error, ValueError) as err:
        # "A8" with delay_s = 3 names the A8-3.
        whole = typed_delay is not None and typed_delay == int(typed_delay)
        try:
            if not whole or "-" in text:
                raise err
            motor, delay = resolve_designation(f"{text}-{int(typed_delay)}")
        except (Tr10Error, ValueError) as err2:
            ck.add(f"{where}.motor", f"{prefix}{err2}", _G.MOTOR)
            return None
    if typed_delay is not None and typed_delay != delay:
        ck.add(f"{where}.delay_s",
               f"{prefix}the {designation(motor, delay)} has a {delay} s delay, not "
               f"{fmt.given(typed_delay)}: name the motor with the delay you fly "
               f"(for example {designation(motor, max(motor.delays))}) and clear delay_s",
               _G.DELAY)
    return report_data(motor, delay)


# --------------------------------------------------------------------------- "current"


def current_motor(ck, stage, where: str, prefix: str, k: int, n: int) -> MotorData | None:
    """Today's motor of the stage's designation (the ``"current"`` data set)."""
    from tr10tui.catalog.library import find_library_motor  # the index: read on first use

    text = str(stage.motor).strip()
    maker = checked_maker(ck, stage, where, prefix)
    if maker is False:
        return None
    typed = ck.number(stage.delay_s, f"{where}.delay_s", f"{prefix}ejection delay", "seconds",
                      _G.DELAY, required=False, allow_zero=True,
                      high=MAX_DELAY_S)
    bad_delay = stage.delay_s is not None and typed is None
    try:
        parsed = parse_designation(text)
    except DesignationError:
        parsed = None
    named = None if parsed is None else parsed.delay
    if named is not None and named > MAX_DELAY_S:
        ck.add(f"{where}.motor", f"{prefix}the delay in {text!r} must be at most "
               f"{MAX_DELAY_S:g} s, not {named}", _G.MOTOR)
        return None
    plugged_name = parsed is not None and parsed.plugged
    asked = typed if typed is not None else (None if named is None else float(named))
    notes = []
    if typed is not None and named is not None and typed != named:
        notes.append(f"delay_s = {fmt.given(typed)} s is the delay flown, not the {named} s "
                     f"in motor = {text!r}")
    whole = asked is not None and asked == int(asked)
    bare = text if parsed is None else (text if plugged_name else parsed.base)
    query = with_delay(text, int(asked)) if whole and parsed is not None and not plugged_name \
        else text
    try:
        lib = find_library_motor(query, maker)
    except CatalogError as err:
        old = _report_fallback(query, bare, asked, maker, err, notes, k, n)
        if old is not None:
            return old
        if err.field != "delay" or plugged_name or query == bare:
            ck.add(f"{where}.motor", f"{prefix}{_in_worksheet_words(err)}", _G.MOTOR)
            return None
        try:  # the motor is made, not with that delay: fly it (the flier's checks warn)
            lib = find_library_motor(bare, maker)
        except CatalogError as err2:
            ck.add(f"{where}.motor", f"{prefix}{err2}", _G.MOTOR)
            return None
    return _library_data(lib, asked, bad_delay, plugged_name, notes, k, n)


def _report_fallback(text, bare, asked, maker, err, notes, k, n) -> MotorData | None:
    """The report's figures of a motor (or delay) the library does not have, or None.

    ``text`` is the designation with the delay asked, ``bare`` without it.  A delay the
    library's motor is not made with comes from the report only when the report lists
    it (the A8-4); a motor the library does not have at all (the A5, the B14) comes from
    the report with the delay asked, listed or not (the flier's checks warn).
    """
    if maker not in (None, "Estes"):
        return None
    try:
        motor, delay = resolve_designation(text)
        delay, open_delay = float(delay if asked is None else asked), False
    except (Tr10Error, ValueError):
        if err.field == "delay":
            return None
        try:
            motor = get_motor(code_of(bare))
        except (Tr10Error, ValueError):
            return None
        if asked is not None:
            delay, open_delay = asked, False
        else:  # "B14" with no delay: the report's B14, its delay left to step 8
            delay, open_delay = _open_delay(motor.delays, motor.discontinued_delays, k, n,
                                            notes, "the report")
    shown = motor.code if open_delay or not math.isfinite(delay) else \
        f"{motor.code}-{fmt.given(delay)}{motor.suffix}"
    gone = motor.discontinued or (not open_delay and delay in motor.discontinued_delays)
    why = "is no longer made" if gone else "is not among today's motors"
    reason = str(err) if err.field == "delay" else "not in today's motor library"
    notes = [f"the {shown} {why} ({reason}): the report's figures are used (TR-10 figures "
             f"{'/'.join(motor.figures)}, data set \"report\")", *notes]
    return report_data(motor, delay, notes, delay_open=open_delay)


def _in_worksheet_words(err: CatalogError) -> str:
    """The library's refusal, naming the worksheet's key for the maker."""
    return str(err).replace("name one (maker=...)",
                            'name one with manufacturer = "..." in its [[stage]]')


def flown_delay(*, bad: bool, explicit, named, plugged: bool, delays, gone, k: int, n: int,
                notes: list, who: str, where: str) -> tuple[float, bool]:
    """The delay a stage flies [s] and whether it is left open (step 8 names it): the one rule
    for a motor from the library, a motor file, or the report.

    In order: a bad delay (a problem of its own) gives NaN; a delay the worksheet gives
    (``delay_s`` or the name's) is flown; a plugged top-stage motor has none (NaN); a delay
    the motor's own name carries (``named``, "C6-0" in a file) is flown; then
    :func:`_open_delay` (the only one made, a lower stage's booster, or open).  ``who``
    names the motor in the notes ("the C6 (Estes_C6.rse)"), ``where`` the list of delays.
    """
    if bad:
        return math.nan, False
    if explicit is not None:
        delay = float(explicit)
        if plugged:
            notes.append(f"{who} is plugged (P): it has no ejection charge; the "
                         f"{fmt.given(delay)} s delay is taken as the time your own deployment "
                         "(a timer or altimeter) fires after burnout")
        return delay, False
    if plugged and k == n and not named:  # "C6-0" on a plugged top motor: still no charge
        notes.append(f"{who} is plugged (P): it has no ejection charge (give delay_s to check a "
                     "timer or altimeter instead)")
        return math.nan, False
    if named is not None:
        if plugged and named:
            notes.append(f"{who} is marked plugged (P), but its name gives a {named} s delay: "
                         f"the {named} s delay is used")
        return float(named), False
    if plugged:  # a lower stage's plugged motor: a booster
        return 0.0, False
    return _open_delay(delays, gone, k, n, notes, where)


def _open_delay(delays, gone, k, n, notes, where) -> tuple[float, bool]:
    """(delay, open) when the worksheet chose none: the only one, a lower stage's booster
    (-0), or open (step 8 names it)."""
    made = [d for d in delays if d not in gone] or list(delays)
    if len(delays) == 1:
        return float(delays[0]), False
    if k < n and 0 in delays:
        notes.append("a lower stage: taken as a booster (-0) that lights the stage above at "
                     "burnout")
        return 0.0, False
    if delays:
        notes.append(f"no delay chosen: {where} lists {delay_words(made)}; step 8 names the one "
                     "to fly")
        return math.nan, True
    return math.nan, False


def _library_data(lib, asked, bad_delay, plugged_name, notes, k, n) -> MotorData:
    delays = tuple(lib.delays)
    plugged = plugged_name or (lib.plugged and not delays)
    delay, open_delay = flown_delay(bad=bad_delay, explicit=asked, named=None, plugged=plugged,
                                    delays=delays, gone=(), k=k, n=n, notes=notes,
                                    who=f"the {lib.designation} ({lib.file})", where=lib.file)
    thrust_oz = lib.total_impulse_ns / lib.burn_time_s * OZF_PER_N
    weight_oz, prop_oz = lib.loaded_g / G_PER_OZ, lib.propellant_g / G_PER_OZ
    notes.insert(0, f"{lib.maker} {lib.designation} from the motor library ({lib.file}, "
                 f"{lib.data_source} data): average thrust = impulse/burn time = "
                 f"{lib.total_impulse_ns:.3f} N·s / {fmt.given(lib.burn_time_s)} s = "
                 f"{thrust_oz:.2f} ozf; weight {weight_oz:.3f} oz, propellant {prop_oz:.3f} oz")
    code = code_of(lib.designation)
    return MotorData(
        designation=_shown(lib.designation, delay, plugged_name, open_delay),
        code=code,
        delay_s=delay,
        delays=delays,
        weight_oz=weight_oz,
        propellant_oz=prop_oz,
        thrust_oz=thrust_oz,
        burn_s=lib.burn_time_s,
        figures=(),
        discontinued=lib.out_of_production is True,
        charts_as=code,
        source=lib.file,
        plugged=plugged,
        notes=tuple(notes),
        data_set="current",
        source_file=lib.file,
        maker=lib.maker,
        diameter_mm=lib.diameter_mm,
        delay_open=open_delay,
        curve_ref=("library", lib.file),
    )


def _shown(name: str, delay: float, plugged_name: bool, open_delay: bool) -> str:
    """The designation as printed on the motor: "C6-5", "1/4A3-3T", "A10-PT", or "C6"."""
    if plugged_name:
        try:
            d = parse_designation(name)
        except DesignationError:
            return f"{code_of(name)}-P"
        return f"{d.common_name}-P{d.suffix.replace('-', '')}"
    if open_delay or not math.isfinite(delay):
        return code_of(name)
    return with_delay(name, int(delay) if delay == int(delay) else fmt.given(delay))
