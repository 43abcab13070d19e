"""Check every input of a worksheet: typed numbers, or a problem in words for each bad one.

:func:`check` never raises for bad input.  Each problem names its field (the
TOML path, e.g. ``stage[2].count``), says what is wrong in a sentence, and
belongs to an :class:`InputGroup`, which tells the solver which steps it blocks.
"""

from __future__ import annotations

import math

from tr10tui.catalog import get_tube
from tr10tui.errors import Tr10Error
from tr10tui.physics.scalar import density_ratio
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.limits import (
    DEFAULT_MOTOR_DATA,
    DEFAULT_ROD_LENGTH_FT,
    MAX_MOTORS_PER_STAGE,
    MAX_STAGES,
    MOTOR_DATA_SETS,
    ROD_RANGE_FT,
    SITE_RANGE_FT,
    STANDARD_ALTITUDE_FT,
    STANDARD_TEMPERATURE_F,
    TEMPERATURE_RANGE_F,
)
from tr10tui.worksheet.model import Worksheet
from tr10tui.worksheet.plausible import add_plausibility_problems
from tr10tui.worksheet.solution import CheckedInputs, CheckedStage, InputGroup, Problem
from tr10tui.worksheet.stage_motor import resolve_motor, stage_words

__all__ = ["Checker", "InputGroup", "check", "data_set_of"]

_G = InputGroup


class Checker:
    """Collects problems while turning raw inputs into checked numbers."""

    def __init__(self):
        self.problems: list[Problem] = []

    def add(self, field_path: str, message: str, group: InputGroup) -> None:
        self.problems.append(Problem(field_path, message, group))

    def has(self, group: InputGroup) -> bool:
        """True when some problem of ``group`` was recorded."""
        return any(p.group == group for p in self.problems)

    def number(self, value, field_path, words, unit, group, *, required=True, positive=True,
               allow_zero=False, low=None, high=None):
        """A finite number in range, or None (with a problem recorded when it matters)."""
        kind = type(value)
        if kind is float or kind is int:  # the common case, checked the quick way
            value = float(value)
            if value == value and value - value == 0.0 and (
                    not positive or value > 0 or (value == 0 and allow_zero)) and (
                    low is None or value >= low) and (high is None or value <= high):
                return value
        of, tail = (f" of {unit}", f" {unit}") if unit else ("", "")  # "": no unit (C_D)
        if value is None or (isinstance(value, str) and not value.strip()):
            if required:
                self.add(field_path, f"{words} is missing: enter a number{of}", group)
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            try:
                value = float(str(value).strip())
            except ValueError:
                self.add(field_path, f"{words} must be a number{of}, not {value!r}", group)
                return None
        value = float(value)
        if math.isnan(value):
            self.add(field_path, f"{words} is not a number (NaN): enter a number{of}", group)
            return None
        if math.isinf(value):
            self.add(field_path, f"{words} must be finite, not infinite", group)
            return None
        if positive and (value < 0 or (value == 0 and not allow_zero)):
            least = "zero or more" if allow_zero else "more than zero"
            self.add(field_path, f"{words} must be {least}{tail}, not {fmt.given(value)}", group)
            return None
        if low is not None and value < low:
            self.add(field_path, f"{words} must be at least {fmt.given(low)}{tail}, "
                     f"not {fmt.given(value)}", group)
            return None
        if high is not None and value > high:
            self.add(field_path, f"{words} must be at most {fmt.given(high)}{tail}, "
                     f"not {fmt.given(value)}", group)
            return None
        return value


def check(ws: Worksheet, base_dir=None) -> tuple[CheckedInputs, list[Problem]]:
    """Check every input of ``ws``.

    Parameters
    ----------
    ws : Worksheet
    base_dir : path, optional
        The folder motor files are relative to (the worksheet's).

    Returns
    -------
    inputs : CheckedInputs
        The checked numbers; a field is None where its input is missing or bad.
    problems : list of Problem
        One per bad input, in the order of the form.
    """
    ck = Checker()
    data_set = _check_data_set(ck, ws)
    empty = ck.number(ws.empty_weight_oz, "rocket.empty_weight_oz", "rocket empty weight",
                      "ounces", _G.WEIGHTS)
    tube, diameter, cd, typed_cda, cda = _check_drag(ck, ws)
    sigma, alt, temp = _check_site(ck, ws)
    rod = _check_rod(ck, ws)
    stages = _check_stages(ck, ws, base_dir, data_set)
    add_plausibility_problems(ck, ws)  # a model rocket's ranges, so the core stays finite
    return CheckedInputs(empty, diameter, tube, cd, typed_cda, cda, alt, temp, sigma,
                         stages, data_set, rod), ck.problems


def data_set_of(ws: Worksheet) -> str:
    """The motor data set ``ws`` flies: its ``motor_data`` ("current" or "report", any case),
    or "current" when it gives none, or one that is not a data set."""
    given = ws.motor_data
    key = DEFAULT_MOTOR_DATA if given is None else str(given).strip().lower()
    return key if key in MOTOR_DATA_SETS else DEFAULT_MOTOR_DATA


def _check_data_set(ck: Checker, ws: Worksheet) -> str:
    """The worksheet's motor data set: "current" (the default) or "report"."""
    given = ws.motor_data
    if given is None or str(given).strip().lower() in MOTOR_DATA_SETS:
        return data_set_of(ws)
    ck.add("motor_data", f"motor_data must be \"current\" (today's motors, the bundled "
           f"motor library) or \"report\" (TR-10's figures), not {given!r}", _G.MOTOR)
    return DEFAULT_MOTOR_DATA


def _check_rod(ck: Checker, ws: Worksheet) -> float | None:
    """The launch-rod length [ft]: 3 ft when left blank."""
    if ws.site_rod_length_ft is None:
        return DEFAULT_ROD_LENGTH_FT
    return ck.number(ws.site_rod_length_ft, "site.rod_length_ft", "launch-rod length", "feet",
                     _G.LAUNCH, high=ROD_RANGE_FT[1])


def _check_drag(ck: Checker, ws: Worksheet):
    """A body tube or a diameter, and C_D or a typed C_DA; C_DA = C_D·πd²/4 when not typed."""
    tube = None
    if ws.body_tube:
        try:
            tube = get_tube(str(ws.body_tube))
        except (Tr10Error, ValueError) as err:
            ck.add("rocket.body_tube", str(err), _G.DRAG)
    diameter = ck.number(ws.diameter_in, "rocket.diameter_in", "body diameter", "inches", _G.DRAG,
                         required=False)
    if tube is not None and diameter is not None and abs(diameter - tube.diameter_in) > 5e-4:
        ck.add("rocket.diameter_in",
               f"body diameter {fmt.given(diameter)} in does not match the {tube.name} "
               f"({fmt.given(tube.diameter_in)} in): clear one of them", _G.DRAG)
    if tube is not None and diameter is None:
        diameter = tube.diameter_in
    typed = ck.number(ws.cda_in2, "rocket.cda_in2", "drag form factor C_DA", "square inches",
                      _G.DRAG, required=False)
    cd = ck.number(ws.cd, "rocket.cd", "drag coefficient C_D", "", _G.DRAG,
                   required=typed is None)
    if typed is None and cd is not None and diameter is None and not ws.body_tube:
        ck.add("rocket.diameter_in", "body diameter is missing: pick a body tube or enter the "
               "diameter in inches (or type C_DA)", _G.DRAG)
    cda = None
    if not ck.has(_G.DRAG):
        cda = typed if typed is not None else cd * math.pi * diameter * diameter / 4.0
    return tube, diameter, cd, typed, cda


def _check_site(ck: Checker, ws: Worksheet):
    """(σ, altitude, temperature) of the launch site; blank means the standard site."""
    low_ft, high_ft = SITE_RANGE_FT
    low_f, high_f = TEMPERATURE_RANGE_F
    alt = ck.number(ws.site_altitude_ft, "site.altitude_ft", "launch-site altitude", "feet",
                    _G.SITE, required=False, positive=False, low=low_ft, high=high_ft)
    temp = ck.number(ws.site_temperature_f, "site.temperature_f", "launch temperature", "°F",
                     _G.SITE, required=False, positive=False, low=low_f, high=high_f)
    alt = STANDARD_ALTITUDE_FT if ws.site_altitude_ft is None else alt
    temp = STANDARD_TEMPERATURE_F if ws.site_temperature_f is None else temp
    sigma = None if ck.has(_G.SITE) else density_ratio(alt, temp)  # the report's K
    return sigma, alt, temp


def _check_stages(ck: Checker, ws: Worksheet, base_dir, data_set) -> tuple[CheckedStage, ...]:
    n = len(ws.stages)
    if n == 0:
        ck.add("stage", "add a stage: the rocket has no motor", _G.MOTOR)
    if n > MAX_STAGES:
        ck.add("stage", f"TR-10's method covers up to {MAX_STAGES} stages, not {n}", _G.MOTOR)
    stages = []
    for k, stage in enumerate(ws.stages, start=1):
        prefix = stage_words(k, n)
        where = f"stage[{k}]"
        motor = resolve_motor(ck, stage, k, n, base_dir, data_set)
        count = ck.number(stage.count, f"{where}.count", f"{prefix}motors in the cluster",
                          "motors", _G.WEIGHTS, high=MAX_MOTORS_PER_STAGE)
        if count is not None and count != int(count):
            ck.add(f"{where}.count", f"{prefix}motors in the cluster must be a whole number, "
                   f"not {fmt.given(count)}", _G.WEIGHTS)
            count = None
        airframe = ck.number(stage.airframe_oz, f"{where}.airframe_oz",
                             f"{prefix}booster airframe weight", "ounces", _G.WEIGHTS,
                             required=False, allow_zero=True)
        if k == n and airframe:
            ck.add(f"{where}.airframe_oz", f"{prefix}the top stage's airframe is the rocket empty "
                   "weight: a booster airframe weight belongs to a lower stage", _G.WEIGHTS)
        stages.append(CheckedStage(motor, None if count is None else int(count), airframe or 0.0))
    return tuple(stages)
