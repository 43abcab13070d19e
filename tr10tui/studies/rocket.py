"""The rocket a study works on, and the vectorized flight of a whole stack of stages.

A study starts from a worksheet: :func:`study_rocket` checks it with
:func:`tr10tui.worksheet.solve` (so a study never sees an input the workbook
would refuse), and every number against its plausible range
(:func:`tr10tui.worksheet.plausible.plausibility_problems`: a model rocket's
weight, thrust, burn time ...), and keeps only the numbers the closed forms
need, read from the solution's typed inputs.  :func:`fly_stack` (:func:`tr10tui.physics.stack.fly_stack`,
the one stage chainer) then flies any number of variants of that rocket at once:
every argument may be a numpy array, and the arrays broadcast.  A variant the
model cannot fly (thrust below weight on the pad, an upper stage that stops
climbing before it burns out) is not an error there: its results are NaN and
:attr:`StackFlight.why` says which, so that a sweep over 10^5 values can run
past the few it cannot fly.  The layers above never print a NaN: they say why.
A variant whose arithmetic passes the largest double (the physics' number
domain, a ``ValueError`` in words) is refused as an :class:`InputError` in the
same words by :func:`fly_stack` here, so no study ends in an internal error.

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from tr10tui.errors import InputError
from tr10tui.physics.stack import StackFlight, Why
from tr10tui.physics.stack import fly_stack as _fly_stack
from tr10tui.records import record

__all__ = [
    "FLIES",
    "NO_LIFT_OFF",
    "STOPS_CLIMBING",
    "StackFlight",
    "StageSpec",
    "StudyRocket",
    "fly_stack",
    "json_list",
    "study_rocket",
]

#: Values of :attr:`StackFlight.why` (:class:`tr10tui.physics.stack.Why`).
FLIES = Why.FLIES
NO_LIFT_OFF = Why.NO_LIFT_OFF  #: the first stage's thrust does not exceed the rocket's weight
STOPS_CLIMBING = Why.STOPS_CLIMBING  #: an upper stage slows to a stop before it burns out

WHY_TEXT = {
    NO_LIFT_OFF: "does not lift off: thrust does not exceed weight",
    STOPS_CLIMBING: "an upper stage stops climbing before it burns out",
}


def fly_stack(empty_weight_oz, stages, cda_in2, sigma=1.0) -> StackFlight:
    """:func:`tr10tui.physics.stack.fly_stack`, its ValueError an InputError in the same words.

    The physics refuses what passes the largest double (a sweep to C_D = 1e300,
    say) with a ValueError in words; here that is the input's fault, named as
    such (field ``"values"``), so the study command ends in one line.
    """
    try:
        return _fly_stack(empty_weight_oz, stages, cda_in2, sigma)
    except ValueError as err:
        raise InputError(f"the rocket cannot be flown with these numbers: {err}",
                         "values") from None


@record(frozen=True)
class StageSpec:
    """One stage of a study rocket: N identical motors and the airframe that drops with them.

    Weights in ounces, thrust in ounces per motor, times in seconds, as the
    worksheet's step 1 resolved them (catalogue figures with any overrides).
    """

    designation: str  #: "A8-3"
    code: str  #: "A8"
    count: int
    motor_weight_oz: float
    propellant_oz: float
    thrust_oz: float
    burn_s: float
    delay_s: float
    delays: tuple[int, ...] = ()
    airframe_oz: float = 0.0

    @property
    def carried_oz(self) -> float:
        """What the stage adds to the rocket's weight: its motors and its airframe [oz]."""
        return self.count * self.motor_weight_oz + self.airframe_oz


@record(frozen=True)
class StudyRocket:
    """A checked worksheet reduced to the numbers the closed forms need.

    ``cda_in2`` is the drag form factor the worksheet uses (typed, or C_D·πd²/4);
    ``diameter_in`` is the body diameter (from the body tube when only that is
    given), None when the worksheet has neither (a typed C_DA alone).
    """

    title: str
    empty_weight_oz: float
    cda_in2: float
    diameter_in: float | None
    site_altitude_ft: float
    site_temperature_f: float
    sigma: float
    stages: tuple[StageSpec, ...]

    @property
    def area_in2(self) -> float | None:
        """Reference area πd²/4 of the body [in²], the A of C_DA; None without a diameter."""
        return None if self.diameter_in is None else math.pi * self.diameter_in**2 / 4.0

    @property
    def cd(self) -> float | None:
        """The drag coefficient the worksheet's C_DA amounts to on its body diameter [unitless]."""
        area = self.area_in2
        return None if area is None else self.cda_in2 / area

    @property
    def lift_off_weight_oz(self) -> float:
        """Weight on the pad: empty weight, every motor and booster airframe [oz]."""
        return self.empty_weight_oz + sum(s.carried_oz for s in self.stages)

    def with_(self, **changes) -> StudyRocket:
        """A copy with ``changes`` applied (``stages=`` takes a sequence)."""
        if "stages" in changes:
            changes["stages"] = tuple(changes["stages"])
        return replace(self, **changes)

    def fly(self, **overrides) -> StackFlight:
        """:func:`fly_stack` of this rocket; ``overrides`` replace empty_weight_oz, cda_in2, sigma."""
        args = {"empty_weight_oz": self.empty_weight_oz, "cda_in2": self.cda_in2,
                "sigma": self.sigma, **overrides}
        return fly_stack(args["empty_weight_oz"], self.stages, args["cda_in2"], args["sigma"])


def study_rocket(ws, base_dir: str | Path | None = None, *, need_motor: bool = True) -> StudyRocket:
    """Check a worksheet and reduce it to a :class:`StudyRocket`.

    Parameters
    ----------
    ws : tr10tui.worksheet.Worksheet
    base_dir : path, optional
        The folder motor files are relative to (the worksheet's).
    need_motor : bool
        When False, problems with the motors alone (an unknown motor, a rocket
        that does not lift off) are tolerated and the rocket may come back with
        no stages: what ranking the catalogue's motors needs.

    Raises
    ------
    tr10tui.errors.InputError
        Naming every problem of the worksheet, as ``tr10tui solve`` does, and
        every number outside its plausible range (``field path: words``).
    """
    from tr10tui.worksheet import solve
    from tr10tui.worksheet.plausible import plausibility_problems
    from tr10tui.worksheet.where import problems_text

    implausible = plausibility_problems(ws)  # before the core sees a number it cannot fly
    if implausible:
        raise InputError(f"{ws.title}: " + problems_text(ws, implausible), implausible[0][0])
    try:
        sol = solve(ws, base_dir=base_dir)
    except ValueError as err:  # the physics' number domain, in words (see the module)
        raise InputError(f"{ws.title}: the rocket cannot be flown with these numbers: {err}",
                         "rocket") from None
    tolerated = set() if need_motor else {"motor", "thrust", "delay"}
    blocking = [p for p in sol.problems if p.group not in tolerated]
    if blocking:
        raise InputError(f"{ws.title}: " + problems_text(ws, blocking))
    inputs = sol.inputs
    stages = []
    if sol.ok and sol.stages:
        for st in inputs.stages:
            m = st.motor
            stages.append(StageSpec(
                designation=m.designation, code=m.code, count=int(st.count),
                motor_weight_oz=float(m.weight_oz), propellant_oz=float(m.propellant_oz),
                thrust_oz=float(m.thrust_oz), burn_s=float(m.burn_s), delay_s=float(m.delay_s),
                delays=tuple(m.delays), airframe_oz=float(st.airframe_oz)))
    return StudyRocket(
        title=ws.title,
        empty_weight_oz=float(inputs.empty_weight_oz),
        cda_in2=float(inputs.cda_in2),
        diameter_in=None if inputs.diameter_in is None else float(inputs.diameter_in),
        site_altitude_ft=float(inputs.site_altitude_ft),
        site_temperature_f=float(inputs.site_temperature_f),
        sigma=float(inputs.sigma),
        stages=tuple(stages),
    )


def json_list(values) -> list:
    """A list for JSON: NaN (a variant that cannot fly) becomes null, never NaN."""
    return [float(v) if math.isfinite(v) else None for v in np.asarray(values, float).ravel()]
