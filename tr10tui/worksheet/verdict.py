"""Step 8's delay check: when the top stage's ejection comes, in the report's words.

:class:`VerdictKind` names the six outcomes (its values are the strings of the
``solve --json`` ``"verdict"`` key, the workbook's CSS classes and the command
line's styles); :data:`HEADLINES` gives each its banner.  :func:`delay_check`
compares the coast time t_c (B2) with the motor's delay and names the delay to
use: the made delay closest to t_c, ties to the longer, never 0
(:func:`tr10tui.catalog.designations.best_delay`), as the report does ("the
A8-5 should be used rather than the A8-3").
"""

from __future__ import annotations

import math
from dataclasses import replace
from enum import StrEnum
from functools import lru_cache, partial
from typing import TYPE_CHECKING

from tr10tui.catalog import get_motor
from tr10tui.catalog.designations import best_delay, with_delay
from tr10tui.errors import Tr10Error
from tr10tui.physics.scalar import coast_state
from tr10tui.records import record
from tr10tui.worksheet.deferred import DeferredWords

if TYPE_CHECKING:
    from tr10tui.worksheet.solution import MotorData

__all__ = ["HEADLINES", "NEAR_APOGEE_S", "Verdict", "VerdictKind", "delay_check"]

#: Ejection within this many seconds of apogee counts as "near apogee".
NEAR_APOGEE_S = 0.5


class VerdictKind(StrEnum):
    """The outcomes of the delay check (the values are the JSON, CSS and style names)."""

    BEFORE = "before"  #: ejects more than NEAR_APOGEE_S before apogee
    NEAR = "near"  #: within NEAR_APOGEE_S of apogee: a good delay
    AFTER = "after"  #: more than NEAR_APOGEE_S after apogee
    AT_BURNOUT = "at-burnout"  #: a booster (-0) motor on top: ejects at burnout
    LANDS = "lands"  #: the rocket reaches the ground before ejection
    PLUGGED = "plugged"  #: no ejection charge: deploy by other means

    @property
    def headline(self) -> str:
        """The verdict's banner: "EJECTS BEFORE APOGEE"."""
        return HEADLINES[self]


#: Each kind's banner.
HEADLINES = {
    VerdictKind.BEFORE: "EJECTS BEFORE APOGEE",
    VerdictKind.NEAR: "EJECTS NEAR APOGEE",
    VerdictKind.AFTER: "EJECTS AFTER APOGEE",
    VerdictKind.AT_BURNOUT: "EJECTS AT BURNOUT",
    VerdictKind.LANDS: "LANDS BEFORE EJECTION",
    VerdictKind.PLUGGED: "NO EJECTION CHARGE",
}


@record
class Verdict:
    """Step 8's delay check, in words (TR-10's own phrasing where it has one)."""

    kind: VerdictKind
    headline: str
    #: The verdict in words (written when first read: :class:`DeferredWords`).
    message: str = DeferredWords()
    delay_s: float
    coast_time_s: float
    recommended_delay_s: float | None
    recommended_designation: str | None
    ejection_altitude_ft: float
    ejection_velocity_fps: float
    #: The recommended motor is no longer made (the report marks it so).
    recommended_discontinued: bool = False
    #: False when the worksheet chose no delay and the check is for the one to fly.
    delay_chosen: bool = True


def delay_check(top: MotorData, s_b, beta_c, v_b, t_c, apogee) -> Verdict:
    """The delay check of the top stage's motor ``top``.

    Parameters
    ----------
    top : MotorData
        The top stage's motor (``delay_s`` NaN: a plugged motor, no ejection charge).
    s_b, v_b : float
        Burnout altitude [ft] and velocity [ft/s] of the top stage.
    beta_c : float
        Coasting β of the top stage [oz/in²].
    t_c, apogee : float
        Coast time (B2) [s] and apogee [ft].
    """
    if top.delay_open:
        return _open_delay(top, s_b, beta_c, v_b, t_c, apogee)
    if math.isnan(top.delay_s):
        return _no_ejection(top, t_c, apogee)
    return _timed(top, s_b, beta_c, v_b, t_c, apogee)


def _timed(top: MotorData, s_b, beta_c, v_b, t_c, apogee, opened=None) -> Verdict:
    """The check of a motor with a delay; ``opened`` (the delays it is made with) when the
    worksheet chose none and ``top`` is the one to fly."""
    delay = top.delay_s
    gain, v_eject = coast_state(beta_c, v_b, delay)  # (B3), (B4); the fall after apogee
    eject_alt, v_eject = s_b + float(gain), float(v_eject)
    best = best_delay(top.delays, t_c)
    best_name = None if best is None else _with_delay(top.designation, best)
    gone = _discontinued_delays(top)
    # The name in the verdict's words is marked when it is no longer made.
    marked = bool(best_name and (top.discontinued or best in gone))
    if delay == 0:
        kind = VerdictKind.AT_BURNOUT
    elif eject_alt <= 0:
        kind = VerdictKind.LANDS
    elif delay < t_c - NEAR_APOGEE_S:
        kind = VerdictKind.BEFORE
    elif delay > t_c + NEAR_APOGEE_S:
        kind = VerdictKind.AFTER
    else:
        kind = VerdictKind.NEAR
    words = partial(_words, kind, top, s_b, v_b, t_c, apogee, eject_alt, v_eject, best,
                    best_name, marked, gone, opened)
    return Verdict(kind, kind.headline, words, delay, t_c, None if best is None else float(best),
                   best_name, eject_alt, v_eject, recommended_discontinued=marked)


def _words(kind, top: MotorData, s_b, v_b, t_c, apogee, eject_alt, v_eject, best, best_name,
           marked, gone, opened) -> str:
    """The message of :func:`_timed`'s verdict."""
    delay = top.delay_s
    best_text = f"{best_name} (no longer made)" if marked else best_name
    if kind == VerdictKind.AT_BURNOUT:
        msg = (f"The {top.designation} has no delay (a booster motor): the parachute would "
               f"deploy at burnout, {s_b:.0f} ft up at {v_b:.0f} ft/s, {t_c:.1f} s before apogee.")
        if best_name and best != delay:
            msg += f" Use the {best_text} instead."
    elif kind == VerdictKind.LANDS:
        msg = (f"A {delay:.0f} s delay is {delay - t_c:.1f} s past apogee: the rocket would reach "
               "the ground before ejection.")
        if best_name and best != delay:
            msg += f" Use the {best_text}."
    elif kind == VerdictKind.BEFORE:
        msg = (f"With the {top.designation} the ejection comes {t_c - delay:.1f} s before apogee, "
               f"at {eject_alt:.0f} ft while still climbing at {v_eject:.0f} ft/s: the rocket "
               "will not reach its maximum altitude.")
        if best is not None and best > delay:
            msg += f" The {best_text} should be used rather than the {top.designation}."
    elif kind == VerdictKind.AFTER:
        msg = (f"With the {top.designation} the ejection comes {delay - t_c:.1f} s after apogee, "
               f"{apogee - eject_alt:.0f} ft below it at {eject_alt:.0f} ft, falling at "
               f"{-v_eject:.0f} ft/s.")
        if best is not None and best < delay:
            msg += f" The {best_text} would eject closer to apogee."
        else:
            msg += (" A short descent before ejection limits drift, as the report notes for the "
                    "Cherokee-D.")
    else:
        when = "before" if delay < t_c else "after"
        msg = (f"The {top.designation} ejects {abs(delay - t_c):.1f} s {when} apogee, at "
               f"{eject_alt:.0f} ft: a good choice of delay.")
    if top.discontinued or delay in gone:
        msg += f" The {top.designation} is no longer made."
    if opened is not None:
        code, delays = opened
        made = ", ".join(str(d) for d in delays)
        msg = (f"No delay was chosen: the {code} is made with {made} s delays; "
               f"fly the {top.designation}, the closest to the {t_c:.1f} s coast. " + msg)
    return msg


def _open_delay(top: MotorData, s_b, beta_c, v_b, t_c, apogee) -> Verdict:
    """No delay chosen among the several the motor is made with: the one to fly (closest
    to t_c, as the report picks), and the check with it."""
    best = best_delay(top.delays, t_c)
    if best is None:  # only a booster delay (0) is made
        best = min(top.delays)
    chosen = replace(top, delay_s=float(best), delay_open=False,
                     designation=_with_delay(top.designation, best))
    verdict = _timed(chosen, s_b, beta_c, v_b, t_c, apogee, opened=(top.code, top.delays))
    verdict.delay_chosen = False
    return verdict


def _no_ejection(top: MotorData, t_c, apogee) -> Verdict:
    """A plugged top-stage motor: no ejection charge.  The verdict's delay_s is t_c,
    when a timer or altimeter should deploy the recovery system (at apogee)."""
    msg = (f"The {top.designation} is plugged: it has no ejection charge, so the motor will not "
           f"deploy the recovery system. Apogee, {apogee:.0f} ft, comes {t_c:.1f} s after burnout: "
           "deploy it then by other means (a timer or an altimeter).")
    kind = VerdictKind.PLUGGED
    return Verdict(kind, kind.headline, msg, t_c, t_c, None, None, apogee, 0.0)


#: A designation with a delay depends on the two alone: kept (typed, so 5 and 5.0 stay apart).
_with_delay = lru_cache(maxsize=512, typed=True)(with_delay)


def _discontinued_delays(top: MotorData) -> tuple:
    """The delays the report marks no longer made, for a motor of the report's figures."""
    if top.data_set != "report":
        return ()
    try:
        motor = get_motor(top.code)
    except (Tr10Error, ValueError):
        return ()
    return tuple(getattr(motor, "discontinued_delays", ()))
