"""What a model rocket's inputs can be: one plausible range per number, in words.

TR-10's closed forms are defined far beyond any rocket (the physics refuses
only what passes the largest double), but a worksheet whose thrust is 1e308 oz
describes no rocket, and what the model computes for it helps no one.  The
table :data:`PLAUSIBLE` states, for every number of the form, the range a model
rocket's input lies in, with the reason in words; :func:`plausibility_problems`
names each input outside its range.  Every combination of inputs inside the
ranges flies to finite numbers (``tests/worksheet/test_plausible.py`` checks the
corners and random points through :func:`tr10tui.worksheet.solve`), so the core
never meets a number it cannot compute with.

The ranges, in words
--------------------
* rocket empty weight: 0.01 to 1,000 oz (a third of a gram to 62.5 lb);
* body diameter: 0.1 to 40 in;
* drag coefficient C_D: 0.01 to 10 (a flat plate is about 1.2);
* drag form factor C_DA: 0.00005 to 15,000 in², room for every C_D of its
  range on every body of the diameter range (C_D·πd²/4: 7.9e-05 to 12,566 in²),
  so that any C_DA the form computes is one that may be typed;
* motors in a stage's cluster: 1 to 12, and at most 3 stages
  (:mod:`tr10tui.worksheet.limits`: the checks refuse the rest);
* launch site: -1,500 to 36,000 ft, -60 to 130 °F (the same limits);
* booster airframe weight: 0 to 1,000 oz (the empty weight's range);
* loaded motor weight: 0.01 to 3,527 oz, propellant weight: 0.001 to 3,527 oz
  (100 kg, the motor files' limit: :mod:`tr10tui.catalog.motor_limits`);
* average thrust: 0.01 to 359,694 oz (100,000 N, the motor files' limit);
* burn time: 0.01 to 60 s (the motor files' shortest burn and latest point);
* ejection delay: 0 to 60 s (:data:`tr10tui.worksheet.limits.MAX_DELAY_S`; a motor
  file may write 1000 for "no ejection charge", which is not a delay).

The limits of the motor files are imported from there, not typed again, so a
motor file's figures typed into the form as overrides are never refused.

:func:`add_plausibility_problems` records the problems on a
:class:`tr10tui.worksheet.checks.Checker`, each in its input group, skipping a
field the checks have already refused, and values the checks refuse anyway (not
a number, NaN, infinite, zero or less where more than zero is asked).

No numpy: the standard library and the worksheet's own modules.
"""

from __future__ import annotations

import math

from tr10tui.catalog import motor_limits
from tr10tui.records import record
from tr10tui.units import OZ_PER_KG, OZF_PER_N
from tr10tui.worksheet.limits import (
    MAX_DELAY_S,
    MAX_MOTORS_PER_STAGE,
    SITE_RANGE_FT,
    TEMPERATURE_RANGE_F,
)
from tr10tui.worksheet.solution import InputGroup
from tr10tui.worksheet.stage_motor import stage_words

__all__ = [
    "PLAUSIBLE",
    "Plausible",
    "add_plausibility_problems",
    "plausibility_problems",
    "plausible_group",
    "range_words",
]

_G = InputGroup


@record(frozen=True)
class Plausible:
    """The plausible range of one input of the form."""

    table: str  #: "rocket", "site" or "stage" (each stage's key: ``stage[k].key``)
    key: str  #: the key in its table, "empty_weight_oz"
    words: str  #: the input in words, "rocket empty weight"
    low: float  #: the least plausible value [unit]
    high: float  #: the largest plausible value [unit]
    unit: str  #: the unit as written after a number, "oz"
    why: str  #: where the range comes from, in words
    group: InputGroup  #: what a problem with it blocks
    #: True when :mod:`tr10tui.worksheet.checks` already refuses values outside
    #: the range (the site, the motor count): stated here, not checked twice.
    in_checks: bool = False

    def text(self) -> str:
        """The range in words: ``"rocket empty weight: 0.01 to 1,000 oz"``."""
        unit = f" {self.unit}" if self.unit else ""
        return f"{self.words}: {_end(self.low)} to {_end(self.high)}{unit}"


def _number(x: float) -> str:
    """A value as a person reads it: 0.01, 1,000.5, 7.854e-05, 1e+308 (four decimals at most)."""
    if x != 0 and not 1e-3 <= abs(x) < 1e7:
        return f"{x:.4g}"
    text = f"{x:,.4f}".rstrip("0").rstrip(".")
    return text if text not in ("", "-0") else "0"


def _end(x: float) -> str:
    """A range end: 0.01, 60, 3,527, 7.854e-05 (whole above 1,000)."""
    return f"{x:,.0f}" if 1000 <= abs(x) < 1e7 else _number(x)


_CD = (0.01, 10.0)
_DIAMETER_IN = (0.1, 40.0)
_EMPTY_OZ = (0.01, 1000.0)
_MOTOR_OZ = motor_limits.MAX_MASS_KG * OZ_PER_KG
_THRUST_OZ = motor_limits.MAX_THRUST_N * OZF_PER_N


#: Round ends around C_D·πd²/4 over the two ranges above (7.85e-05 to 12,566 in²).
_CDA_IN2 = (5e-5, 15_000.0)


_TABLE = (
    Plausible("rocket", "empty_weight_oz", "rocket empty weight", *_EMPTY_OZ, "oz",
              "a third of a gram to 62.5 lb", _G.WEIGHTS),
    Plausible("rocket", "diameter_in", "body diameter", *_DIAMETER_IN, "in",
              "a tenth of an inch to 40 in", _G.DRAG),
    Plausible("rocket", "cd", "drag coefficient C_D", *_CD, "",
              "a flat plate is about 1.2", _G.DRAG),
    Plausible("rocket", "cda_in2", "drag form factor C_DA", *_CDA_IN2, "in²",
              "room for every C_D of its range on every body of the diameter range", _G.DRAG),
    Plausible("site", "altitude_ft", "launch-site altitude", *SITE_RANGE_FT, "ft",
              "the Dead Sea shore to just below the tropopause", _G.SITE, in_checks=True),
    Plausible("site", "temperature_f", "launch temperature", *TEMPERATURE_RANGE_F, "°F",
              "the launch temperatures the form accepts", _G.SITE, in_checks=True),
    Plausible("stage", "count", "motors in the cluster", 1.0, float(MAX_MOTORS_PER_STAGE), "",
              "the largest cluster the form accepts", _G.WEIGHTS, in_checks=True),
    Plausible("stage", "airframe_oz", "booster airframe weight", 0.0, _EMPTY_OZ[1], "oz",
              "the empty weight's range", _G.WEIGHTS),
    Plausible("stage", "motor_weight_oz", "motor weight", 0.01, _MOTOR_OZ, "oz",
              f"{motor_limits.MAX_MASS_KG:g} kg, the motor files' limit", _G.WEIGHTS),
    Plausible("stage", "propellant_oz", "propellant weight", 0.001, _MOTOR_OZ, "oz",
              f"{motor_limits.MAX_MASS_KG:g} kg, the motor files' limit", _G.WEIGHTS),
    Plausible("stage", "thrust_oz", "average thrust", 0.01, _THRUST_OZ, "oz",
              f"{motor_limits.MAX_THRUST_N:,.0f} N, the motor files' limit", _G.THRUST),
    Plausible("stage", "burn_s", "burn time", motor_limits.MIN_BURN_S, motor_limits.MAX_TIME_S,
              "s", "the motor files' shortest burn and latest point", _G.THRUST),
    Plausible("stage", "delay_s", "ejection delay", 0.0, MAX_DELAY_S, "s",
              "the checks' longest delay", _G.DELAY),
)

#: ``"rocket.empty_weight_oz"``, ``"stage.thrust_oz"`` ...: the plausible range of each input.
PLAUSIBLE: dict[str, Plausible] = {f"{p.table}.{p.key}": p for p in _TABLE}

#: The model-file attribute of each [site] key (the Worksheet's names).
_SITE_ATTRIBUTES = {"altitude_ft": "site_altitude_ft", "temperature_f": "site_temperature_f"}


def range_words() -> list[str]:
    """Every range in words, one line each, in the order of the form."""
    return [p.text() for p in _TABLE]


def _as_number(value) -> float | None:
    """A finite number the checks would accept as one, or None (theirs to refuse)."""
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, str):
        try:
            value = float(value.strip())
        except ValueError:
            return None
    if not isinstance(value, (int, float)):
        return None
    try:
        number = float(value)
    except OverflowError:  # an integer beyond any double: the checks' to refuse
        return None
    return number if math.isfinite(number) else None


def _problem(p: Plausible, value, field_path: str, prefix: str = "") -> tuple[str, str] | None:
    if value is None or ((type(value) is float or type(value) is int) and p.low <= value <= p.high):
        return None  # blank, or a number in range: the common cases, the quick way (each solve)
    number = _as_number(value)
    if number is None or p.in_checks:
        return None
    if number < 0 or (number == 0 and p.low > 0):  # the checks say "more than zero"
        return None
    if p.low <= number <= p.high:
        return None
    unit = f" {p.unit}" if p.unit else ""
    return field_path, (f"{prefix}{p.words} must be {_end(p.low)} to {_end(p.high)}{unit} "
                        f"({p.why}), not {_number(number)}")


def plausibility_problems(ws) -> list[tuple[str, str]]:
    """Every input of ``ws`` outside its plausible range: ``(field path, words)``, in form order.

    Parameters
    ----------
    ws : tr10tui.worksheet.Worksheet

    Returns
    -------
    list of (str, str)
        The field's TOML path as the checks name it (``"rocket.empty_weight_oz"``,
        ``"stage[2].thrust_oz"``) and one sentence.  Values the checks refuse
        anyway (missing, not a number, NaN, infinite, zero or less where more
        than zero is asked) and the ranges the checks enforce themselves are
        left out, so no input is refused twice.
    """
    out = []
    for key in ("empty_weight_oz", "diameter_in", "cd", "cda_in2"):
        found = _problem(PLAUSIBLE[f"rocket.{key}"], getattr(ws, key, None), f"rocket.{key}")
        if found:
            out.append(found)
    for key, attribute in _SITE_ATTRIBUTES.items():
        found = _problem(PLAUSIBLE[f"site.{key}"], getattr(ws, attribute, None), f"site.{key}")
        if found:
            out.append(found)
    stages = list(getattr(ws, "stages", ()) or ())
    for k, stage in enumerate(stages, start=1):  # at most the stages the file holds
        prefix = stage_words(k, len(stages))
        for p in _TABLE:
            if p.table == "stage":
                found = _problem(p, getattr(stage, p.key, None), f"stage[{k}].{p.key}", prefix)
                if found:
                    out.append(found)
    return out


def plausible_group(field_path: str) -> InputGroup:
    """The input group of a field path (``"stage[2].thrust_oz"`` → thrust)."""
    table, _, key = field_path.partition(".")
    return PLAUSIBLE[f"{table.split('[')[0]}.{key}"].group


def add_plausibility_problems(ck, ws) -> None:
    """Record :func:`plausibility_problems` on a Checker, each in its group.

    A field the checks have already refused (a delay that is not the motor's,
    say) is left alone: one problem per field.
    """
    refused = {p.field for p in ck.problems}
    for field_path, words in plausibility_problems(ws):
        if field_path not in refused:
            ck.add(field_path, words, plausible_group(field_path))
