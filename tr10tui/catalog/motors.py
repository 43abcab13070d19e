"""The motor catalogue: every motor Estes TR-10 charts, with its delays.

The numbers live in ``motors.toml`` beside this module (package data, read with
:mod:`tomllib` once and cached).  Thrust, burn time and propellant weight are
exactly as the report's chart pages print them ("Burn Time / Propellant Weight /
Average Thrust", figures 2A-10B); the loaded weights are the report's worked
examples where it gives one, otherwise a RASP ``.eng`` header's total mass,
and every motor says where its numbers came from (:attr:`Motor.source`,
:attr:`Motor.weight_source`).

A *designation* is a motor and its delay as printed on the motor, e.g.
``"A8-3"``, ``"B6-0"`` or ``"1/4A3-3T"`` (the ``T`` marks the 13 mm "tiny"
motors); :func:`resolve_designation` reads one and :func:`designation` writes
one.  Unknown motors and delays raise :class:`tr10tui.errors.CatalogError`,
whose message names the valid choices.
"""

from __future__ import annotations

import functools
import operator
import re
import tomllib
from pathlib import Path

from tr10tui.catalog.designations import IMPULSE_CLASSES, impulse_class
from tr10tui.errors import CatalogError
from tr10tui.records import record
from tr10tui.units import N_PER_OZF, OZ_PER_KG

__all__ = [
    "IMPULSE_CLASSES",
    "N_PER_OZF",
    "Motor",
    "all_motors",
    "designation",
    "get_motor",
    "resolve_designation",
]

_CLASS_RANK = {name: rank for rank, (name, _) in enumerate(IMPULSE_CLASSES)}

# "1/2A6", "A8", "D13": the impulse class and the average thrust [N] of the code.
_CODE_RE = re.compile(r"(?P<cls>(?:1/[248])?[A-Z])(?P<thrust>\d+)")


@record(frozen=True)
class Motor:
    """One motor type of the catalogue, with every delay it was made with.

    Parameters
    ----------
    code : str
        The motor without its delay, as the report writes it: ``"A8"``,
        ``"1/4A3"``, ``"D13"``.
    thrust_oz : float
        Average thrust T [oz] (ounce-force, as the report).
    burn_s : float
        Burn time t_b [s].
    propellant_oz : float
        Propellant weight W_p [oz].
    weight_oz : float
        Loaded motor weight, propellant included [oz].
    delays : tuple of int
        Every delay the motor was made with, ascending [s]; 0 is a booster
        (ejection charge, no delay).  Includes the discontinued delays.
    discontinued : bool
        The report marks the motor "no longer available".
    discontinued_delays : tuple of int
        Delays the report marks "no longer available" although the motor
        itself is still listed (the A8-4 and A8-5, the 1/2A6-0) [s].
    figures : tuple of str
        The report's burnout-altitude and burnout-velocity charts for it,
        e.g. ``("5A", "5B")``.
    charts_as : str
        Code of the motor whose charts the report reads: ``"D12"`` for the
        D13, otherwise (and when given as ``""``) the motor's own code.
    suffix : str
        ``"T"`` for the 13 mm "tiny" motors (written after the delay,
        ``"1/4A3-3T"``), else ``""``.
    diameter_mm : float or None
        Motor diameter from a RASP .eng header [mm]; None where none exists.
    weight_source : str
        Exactly where ``weight_oz`` comes from.
    source : str
        Where the other numbers and the delays come from.
    """

    code: str
    thrust_oz: float
    burn_s: float
    propellant_oz: float
    weight_oz: float
    delays: tuple[int, ...] = ()
    discontinued: bool = False
    discontinued_delays: tuple[int, ...] = ()
    figures: tuple[str, ...] = ()
    charts_as: str = ""
    suffix: str = ""
    diameter_mm: float | None = None
    weight_source: str = ""
    source: str = ""

    def __post_init__(self):
        # Normalise sequences so that equal motors compare and hash equal.
        object.__setattr__(self, "delays", tuple(sorted({int(d) for d in self.delays})))
        object.__setattr__(
            self, "discontinued_delays", tuple(sorted({int(d) for d in self.discontinued_delays}))
        )
        object.__setattr__(self, "figures", tuple(self.figures))
        if not self.charts_as:
            object.__setattr__(self, "charts_as", self.code)

    @property
    def total_impulse_ns(self) -> float:
        """Total impulse T·t_b [N·s] (1 oz-force = 0.27801385 N)."""
        return self.thrust_oz * self.burn_s * N_PER_OZF

    @property
    def impulse_class(self) -> str:
        """NAR impulse class of the motor: ``"1/4A"``, ``"1/2A"``, ``"A"``, ...

        The class the motor is designated with (the letter of its code).  The
        report rounds T and t_b, so T·t_b of the A5 (2.502 N·s), B4 (5.004)
        and B6 (5.076) lands just above their class's upper end; use
        :func:`tr10tui.catalog.designations.impulse_class` on :attr:`total_impulse_ns` for the class
        of the charted numbers.  A code that names no class (a name read from
        a file, say) falls back to that.
        """
        match = _CODE_RE.match(self.code.upper())
        if match and match.group("cls") in _CLASS_RANK:
            return match.group("cls")
        return impulse_class(self.total_impulse_ns)

    @property
    def designations(self) -> tuple[str, ...]:
        """Every designation of the motor, one per delay: ``("A8-0", "A8-3", ...)``."""
        return tuple(designation(self, d) for d in self.delays)

    def available(self, delay: int | None = None) -> bool:
        """Whether the report treats the motor (with this delay) as still made.

        Parameters
        ----------
        delay : int, optional
            A delay [s]; without it, the motor type alone is judged.

        Returns
        -------
        bool
            False if the motor is discontinued or the delay is one of its
            :attr:`discontinued_delays`.
        """
        if self.discontinued:
            return False
        return delay is None or int(delay) not in self.discontinued_delays


# --------------------------------------------------------------------------- loading

_REQUIRED = {
    "code",
    "thrust_oz",
    "burn_s",
    "propellant_oz",
    "weight_source",
    "delays",
    "discontinued",
    "figures",
    "source",
}
_OPTIONAL = {"suffix", "discontinued_delays", "charts_as", "diameter_mm", "weight_oz", "weight_kg"}


def _motor_from_table(table: dict, position: int) -> Motor:
    """Build a :class:`Motor` from one ``[[motor]]`` table of motors.toml."""
    where = f"motors.toml entry {position + 1} ({table.get('code', '?')})"
    missing = _REQUIRED - table.keys()
    unknown = table.keys() - _REQUIRED - _OPTIONAL
    if missing or unknown:
        raise ValueError(f"{where}: missing keys {sorted(missing)}, unknown keys {sorted(unknown)}")
    if ("weight_oz" in table) == ("weight_kg" in table):
        raise ValueError(f"{where}: give exactly one of weight_oz and weight_kg")
    weight_oz = table["weight_oz"] if "weight_oz" in table else table["weight_kg"] * OZ_PER_KG
    diameter = table.get("diameter_mm")
    return Motor(
        code=table["code"],
        thrust_oz=float(table["thrust_oz"]),
        burn_s=float(table["burn_s"]),
        propellant_oz=float(table["propellant_oz"]),
        weight_oz=float(weight_oz),
        delays=tuple(table["delays"]),
        discontinued=bool(table["discontinued"]),
        discontinued_delays=tuple(table.get("discontinued_delays", ())),
        figures=tuple(table["figures"]),
        charts_as=table.get("charts_as", ""),
        suffix=table.get("suffix", ""),
        diameter_mm=None if diameter is None else float(diameter),
        weight_source=table["weight_source"],
        source=table["source"],
    )


@functools.cache
def _catalogue() -> tuple[Motor, ...]:
    """The motors of motors.toml, ordered by impulse class (stable), read once."""
    text = Path(__file__).with_name("motors.toml").read_text(encoding="utf-8")
    motors = [_motor_from_table(t, i) for i, t in enumerate(tomllib.loads(text)["motor"])]
    for motor in motors:
        if not set(motor.discontinued_delays) <= set(motor.delays):
            raise ValueError(f"motors.toml: {motor.code} discontinues a delay it is not made with")
    return tuple(sorted(motors, key=lambda m: _CLASS_RANK[m.impulse_class]))


@functools.cache
def _index() -> dict[str, Motor]:
    return {_normalise(m.code): m for m in _catalogue()}


@functools.lru_cache(maxsize=256)  # the work area asks again on every keystroke
def _normalise(text: str) -> str:
    """Upper case, no white space, the fraction characters spelt out."""
    text = text.replace("½", "1/2").replace("¼", "1/4").replace("⅛", "1/8")
    return re.sub(r"\s+", "", text).upper()


def _codes() -> str:
    return ", ".join(m.code for m in _catalogue())


def _whole_seconds(delay) -> int:
    """A delay as an int, from an int (numpy's too) or an integral float."""
    if not isinstance(delay, bool):
        if isinstance(delay, float) and delay.is_integer():
            return int(delay)
        try:
            return operator.index(delay)
        except TypeError:
            pass
    raise CatalogError(f"a delay is a whole number of seconds, not {delay!r}", "delay")


def _delay_list(motor: Motor) -> str:
    """``"delays 0, 3, 4, 5 s"``, or ``"delay 4 s only"`` for a single one."""
    if len(motor.delays) == 1:
        return f"delay {motor.delays[0]} s only"
    return f"delays {', '.join(str(d) for d in motor.delays)} s"


# --------------------------------------------------------------------------- public API


def all_motors() -> list[Motor]:
    """Every motor of the catalogue, in order of impulse class.

    Within a class the report's chart order is kept: 1/4A3, 1/2A6, A5, A8, B4,
    B6, B14, C6, D12, D13.

    Returns
    -------
    list of Motor
        A new list each call (the motors themselves are immutable).
    """
    return list(_catalogue())


def get_motor(code: str) -> Motor:
    """The catalogue motor with this code.

    Parameters
    ----------
    code : str
        A motor without its delay: ``"A8"``, ``"1/2A6"``.  Case and white space
        do not matter (``"1/2 a6"``); ``½`` and ``¼`` are read as 1/2 and 1/4,
        and a tiny motor's ``T`` may follow (``"1/4A3T"``).

    Returns
    -------
    Motor

    Raises
    ------
    tr10tui.errors.CatalogError
        If no motor has this code; the message lists the codes there are.
    """
    if not isinstance(code, str):
        raise CatalogError(f"a motor must be given as text, such as 'A8', not {code!r}", "motor")
    key = _normalise(code)
    index = _index()
    if key in index:
        return index[key]
    if key.endswith("T") and key[:-1] in index and index[key[:-1]].suffix == "T":
        return index[key[:-1]]
    raise CatalogError(f"unknown motor '{code.strip()}': choose one of {_codes()}", "motor")


_DESIGNATION_RE = re.compile(r"(?P<code>[^-]+)-(?P<delay>\d+)(?P<suffix>T?)")


def resolve_designation(text: str) -> tuple[Motor, int]:
    """Read a designation such as ``"A8-3"`` into its motor and delay.

    Parameters
    ----------
    text : str
        Motor code, dash, delay in whole seconds, and the tiny motors' ``T``:
        ``"A8-3"``, ``"B6-0"``, ``"1/4A3-3T"``.  Case and surrounding or inner
        white space do not matter (``" c6-5 "``, ``"1/2 A6-4"``); the ``T``
        may be left out or written after the code (``"1/4A3T-3"``).

    Returns
    -------
    motor : Motor
    delay : int
        The delay [s]; 0 for a booster.

    Raises
    ------
    tr10tui.errors.CatalogError
        For an unknown motor (naming the motors there are), a code without a
        delay or a delay the motor is not made with (naming its delays), or a
        ``T`` on a motor that is not a tiny one.
    """
    if not isinstance(text, str):
        raise CatalogError(f"a motor must be given as text, such as 'A8-3', not {text!r}", "motor")
    shown = text.strip()
    key = _normalise(text)
    if not key:
        raise CatalogError(f"no motor given: choose one of {_codes()}, with a delay", "motor")
    match = _DESIGNATION_RE.fullmatch(key)
    if match is None:
        if "-" not in key:
            motor = get_motor(shown)
            raise CatalogError(
                f"'{shown}' needs a delay: the {motor.code} is made with "
                f"{_delay_list(motor)}, written {', '.join(motor.designations)}",
                "motor",
            )
        code = key.split("-", 1)[0]
        motor = get_motor(code)  # an unknown motor is the more useful message
        raise CatalogError(
            f"cannot read '{shown}': write the {motor.code} with one of its delays, "
            f"{', '.join(motor.designations)}",
            "motor",
        )
    motor = get_motor(match.group("code"))
    delay = int(match.group("delay"))
    # get_motor accepts a "T" after the code only for the T motors themselves.
    if match.group("suffix") and motor.suffix != "T":
        raise CatalogError(
            f"'{shown}': the {motor.code} is not a 13 mm 'T' motor; "
            f"write {', '.join(motor.designations)}",
            "motor",
        )
    if delay not in motor.delays:
        raise CatalogError(
            f"the {motor.code} is made with {_delay_list(motor)}, not {delay}", "motor"
        )
    return motor, delay


def designation(motor: Motor | str, delay: int) -> str:
    """The canonical text of a motor with a delay, as printed on the motor.

    Parameters
    ----------
    motor : Motor or str
        A catalogue motor, or its code (see :func:`get_motor`).
    delay : int
        The delay [s]; it must be one the motor is made with.

    Returns
    -------
    str
        ``"A8-3"``, ``"B6-0"``, ``"1/4A3-3T"``.

    Raises
    ------
    tr10tui.errors.CatalogError
        If the code is unknown or the motor is not made with this delay.
    """
    if isinstance(motor, str):
        motor = get_motor(motor)
    delay = _whole_seconds(delay)
    if motor.delays and delay not in motor.delays:
        raise CatalogError(
            f"the {motor.code} is made with {_delay_list(motor)}, not {delay}", "delay"
        )
    return f"{motor.code}-{delay}{motor.suffix}"
