"""A stage's motor numbers: its data set's or a motor file's, with the stage's overrides.

:func:`resolve_motor` reads a stage's ``motor`` (a designation, "C6-5", from the
worksheet's motor data set: :mod:`tr10tui.worksheet.designated_motor`) or its
``motor_file`` (a RASP .eng or RockSim .rse file: average thrust = impulse /
burn time), applies ``motor_weight_oz``, ``propellant_oz``, ``thrust_oz`` and
``burn_s``, and returns a :class:`~tr10tui.worksheet.solution.MotorData`, or
None with the problems recorded on the checker.  :func:`stage_curve` gives the
measured thrust curve behind a stage's numbers (docs/model.md §5.7).
"""

from __future__ import annotations

import math
from dataclasses import replace

from tr10tui.catalog.designations import (
    DesignationError,
    code_of,
    delay_in,
    parse_designation,
    with_delay,
)
from tr10tui.errors import CatalogError, Tr10Error
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.designated_motor import (
    checked_maker,
    current_motor,
    delay_words,
    flown_delay,
    report_motor,
)
from tr10tui.worksheet.limits import MAX_DELAY_S
from tr10tui.worksheet.model import Stage
from tr10tui.worksheet.solution import InputGroup, MotorData

__all__ = ["data_set_motor", "delay_words", "resolve_motor", "stage_curve", "stage_words"]

_G = InputGroup


def stage_words(k: int, n: int) -> str:
    """"stage 2: " before a stage's message in a rocket of several stages; "" for one."""
    return "" if n == 1 else f"stage {k}: "


def resolve_motor(ck, stage: Stage, k: int, n: int, base_dir,
                  data_set: str = "current") -> MotorData | None:
    """Stage ``k`` of ``n``'s motor with its overrides applied, or None (problems on ``ck``).

    ``ck`` is a :class:`tr10tui.worksheet.checks.Checker`; ``data_set`` the worksheet's
    motor data set ("current" or "report"), for a designation (a motor file is its own).
    """
    where = f"stage[{k}]"
    prefix = stage_words(k, n)
    if stage.motor_file:
        base = _motor_from_file(ck, stage, k, n, base_dir)
        if base is None:
            return None
    elif stage.motor is None or not str(stage.motor).strip():
        ck.add(f"{where}.motor", f"{prefix}choose a motor (for example A8-3)", _G.MOTOR)
        return None
    else:
        base = _designated(ck, stage, where, prefix, k, n, data_set)
        if base is None:
            return None
    weight = ck.number(stage.motor_weight_oz, f"{where}.motor_weight_oz",
                       f"{prefix}motor weight", "ounces", _G.WEIGHTS, required=False)
    prop = ck.number(stage.propellant_oz, f"{where}.propellant_oz", f"{prefix}propellant weight",
                     "ounces", _G.WEIGHTS, required=False)
    thrust = ck.number(stage.thrust_oz, f"{where}.thrust_oz", f"{prefix}average thrust", "ounces",
                       _G.THRUST, required=False)
    burn = ck.number(stage.burn_s, f"{where}.burn_s", f"{prefix}burn time", "seconds", _G.THRUST,
                     required=False)
    if not (weight is None and prop is None and thrust is None and burn is None):
        base = replace(
            base,
            weight_oz=base.weight_oz if weight is None else weight,
            propellant_oz=base.propellant_oz if prop is None else prop,
            thrust_oz=base.thrust_oz if thrust is None else thrust,
            burn_s=base.burn_s if burn is None else burn,
        )
    if base.propellant_oz >= base.weight_oz:
        ck.add(f"{where}.propellant_oz",
               f"{prefix}propellant weight {fmt.given(base.propellant_oz)} oz must be less than "
               f"the loaded motor weight {fmt.given(base.weight_oz)} oz", _G.WEIGHTS)
        return None
    return base



def data_set_motor(stage: Stage, k: int, n: int, data_set: str = "current") -> MotorData | None:
    """The motor stage ``k`` of ``n``'s designation names in ``data_set``, with that data
    set's figures (none typed over them: what a blank override field stands for), or None
    (a motor file, no motor, or one the data set lacks)."""
    if stage.motor_file or stage.motor is None or not str(stage.motor).strip():
        return None
    from tr10tui.worksheet.checks import Checker  # (checks reads stage motors with this module)

    return _designated(Checker(), stage, f"stage[{k}]", stage_words(k, n), k, n, data_set)


#: The motors read from designations, with the problems reading them recorded: a
#: designation's figures depend only on the catalogue (which does not change while the
#: program runs) and the stage's ``motor``, ``manufacturer`` and ``delay_s``.  Emptied
#: when full, so that it holds at most _DESIGNATED_MAX entries.
_DESIGNATED: dict = {}
_DESIGNATED_MAX = 512


def _designated(ck, stage: Stage, where: str, prefix: str, k: int, n: int,
                data_set: str) -> MotorData | None:
    """The stage's motor from its designation in ``data_set`` (kept: :data:`_DESIGNATED`)."""
    key = (data_set, type(stage.motor), stage.motor, type(stage.manufacturer),
           stage.manufacturer, type(stage.delay_s), stage.delay_s, k, n)
    try:
        found = _DESIGNATED.get(key)
    except TypeError:  # a value that cannot be a key (a list where a number belongs)
        key = found = None
    if found is None:
        fresh = type(ck)()
        if data_set == "report":
            base = report_motor(fresh, stage, where, prefix)
        else:
            base = current_motor(fresh, stage, where, prefix, k, n)
        found = (base, tuple(fresh.problems))
        if key is not None:
            if len(_DESIGNATED) >= _DESIGNATED_MAX:
                _DESIGNATED.clear()
            _DESIGNATED[key] = found
    ck.problems.extend(found[1])
    return found[0]


def _motor_from_file(ck, stage: Stage, k: int, n: int, base_dir) -> MotorData | None:
    """A stage's motor from its motor file (the curve's I/t_b and t_b), or None.

    The delay flown, in order: ``delay_s`` (always, listed or not: the flier's checks
    warn when the file does not list it); a delay in ``motor`` ("C6-5"); the delay in
    the file's designation ("B6-0"); the file's only delay; 0 for a lower stage made
    as a booster; none for a plugged top stage (step 8 then says it has no ejection
    charge); none chosen among several (step 8 names the one to fly).
    """
    where = f"stage[{k}]"
    prefix = stage_words(k, n)
    from tr10tui.catalog.eng import EngFileError
    from tr10tui.catalog.motor_files import _shown

    shown = _shown(stage.motor_file)
    try:
        path, chosen = _file_motor(stage, base_dir)
    except EngFileError as err:
        ck.add(f"{where}.motor_file", f"{prefix}motor file {err}", _G.MOTOR)
        return None
    except (Tr10Error, ValueError, OSError) as err:
        ck.add(f"{where}.motor", f"{prefix}{err}", _G.MOTOR)
        return None
    if not _same_maker(ck, stage, chosen, where, prefix, shown):
        return None
    base_name = code_of(chosen.designation)
    named = delay_in(chosen.designation)  # "C6-0" carries its delay in its name
    delays = sorted(set(chosen.delays) | ({named} if named is not None else set()))
    asked = None
    name = (stage.motor or "").strip()
    if name and name.lower() != chosen.designation.lower():
        asked = delay_in(name)
    too_long = asked is not None and asked > MAX_DELAY_S
    if too_long:
        ck.add(f"{where}.motor", f"{prefix}the delay in {name!r} must be at most "
               f"{MAX_DELAY_S:g} s, not {asked}", _G.DELAY)
    # A bad delay is a problem of its own (group "delay"): the motor's weights and
    # thrust still fill steps 1-4, so the motor is returned with a NaN delay.
    given = ck.number(stage.delay_s, f"{where}.delay_s", f"{prefix}delay", "seconds", _G.DELAY,
                      required=False, allow_zero=True,
                      high=MAX_DELAY_S)
    bad_delay = too_long or (stage.delay_s is not None and given is None)
    thrust_oz = chosen.average_thrust_oz
    notes = [f"{chosen.designation} from {shown}: average thrust = impulse/burn time = "
             f"{chosen.total_impulse_ns:.3f} N·s / {fmt.given(chosen.burn_s)} s = "
             f"{thrust_oz:.2f} oz; weight {chosen.weight_oz:.3f} oz, propellant "
             f"{chosen.propellant_oz:.3f} oz"]
    if given is not None and asked is not None and given != asked:
        notes.append(f"delay_s = {fmt.given(given)} s is the delay flown, not the {asked} s in "
                     f"motor = {name!r}")
    explicit = given if given is not None else asked
    plugged = chosen.plugged
    delay, open_delay = flown_delay(bad=bad_delay, explicit=explicit, named=named,
                                    plugged=plugged, delays=delays, gone=(), k=k, n=n,
                                    notes=notes, who=f"the {chosen.designation} in {shown}",
                                    where=f"{shown} (the {chosen.designation})")
    if math.isnan(delay) or (plugged and explicit is not None):
        name_with_delay = base_name if open_delay else chosen.designation
    else:
        name_with_delay = with_delay(chosen.designation,
                                     int(delay) if delay == int(delay) else fmt.given(delay))
    return MotorData(
        designation=name_with_delay,
        code=base_name,
        delay_s=delay,
        delays=tuple(delays),
        weight_oz=chosen.weight_oz,
        propellant_oz=chosen.propellant_oz,
        thrust_oz=thrust_oz,
        burn_s=chosen.burn_s,
        figures=(),
        discontinued=False,
        charts_as=base_name,
        source=str(stage.motor_file),
        plugged=plugged,
        notes=tuple(notes),
        data_set="file",
        source_file=shown,
        maker=chosen.manufacturer,
        diameter_mm=chosen.diameter_mm,
        delay_open=open_delay,
        curve_ref=("file", str(path), chosen.line),
    )


def _file_motor(stage: Stage, base_dir):
    """:func:`tr10tui.catalog.motor_files.stage_motor`, and a printed designation's
    tiny-motor ``T`` after its delay read as the header writes it: ``motor = "1/4A3-3T"``
    finds the file's ``1/4A3T`` made with a 3 s delay."""
    from tr10tui.catalog.motor_files import stage_motor

    try:
        return stage_motor(stage, base_dir)
    except CatalogError as err:
        name = (stage.motor or "").strip()
        try:
            d = parse_designation(name)
        except DesignationError:
            raise err from None
        if d.delay is None or not d.suffix or d.plugged:
            raise
        try:  # "1/4A3-3T" is printed on the motor; the file's header writes "1/4A3T"
            return stage_motor(replace(stage, motor=f"{d.base}-{d.delay}"), base_dir)
        except CatalogError:
            raise err from None


def _same_maker(ck, stage, chosen, where, prefix, shown) -> bool:
    """A stage's ``manufacturer`` with a motor file must be the file motor's maker."""
    wanted = checked_maker(ck, stage, where, prefix)
    if wanted is None:
        return True
    if wanted is False:
        return False
    from tr10tui.catalog.library import canonical_maker

    try:
        maker = canonical_maker(chosen.manufacturer)
    except CatalogError:
        maker = chosen.manufacturer
    if maker == wanted:
        return True
    ck.add(f"{where}.manufacturer", f"{prefix}the {chosen.designation} in {shown} is made by "
           f"{chosen.manufacturer}, not {wanted}", _G.MOTOR)
    return False


def stage_curve(stage) -> object | None:
    """The measured thrust curve behind a stage's motor numbers, or None.

    Parameters
    ----------
    stage : CheckedStage or MotorData
        A stage of ``Solution.inputs.stages`` (or its ``motor``).

    Returns
    -------
    tr10tui.catalog.eng.EngMotor or None
        The library file's curve (data set "current"), or the motor file's motor
        (data set "file"); None for the report's figures (there is no curve of them),
        a motor resolved from the report in the current data set, or a stage whose
        motor did not resolve.  The curve is the file's as written: a stage's
        ``thrust_oz`` or ``burn_s`` override is not applied to it.  Reading it imports
        numpy.

    Raises
    ------
    tr10tui.errors.Tr10Error
        When the file can no longer be read (a motor file changed or removed since
        solving; a damaged bundled file).
    """
    motor = getattr(stage, "motor", stage)
    ref = getattr(motor, "curve_ref", None)
    if ref is None:
        return None
    if ref[0] == "library":
        from tr10tui.catalog.library import find_library_motor

        return find_library_motor(None, file=ref[1]).curve()
    from tr10tui.catalog.motor_files import read_motor_file

    _, path, line = ref
    for candidate in read_motor_file(path):
        if candidate.line == line:
            return candidate
    raise CatalogError(f"{path}: the motor on line {line} is no longer there", field="motor")
