"""Experiment 6 of TR-10's Appendix II: three stages, or two with a clustered booster?

Each rocket is solved by the worksheet's own solver (so its verdict and
recommended motor are the workbook's, step 8), on the worksheet's body.

numpy only: no textual, no rich.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import ClassVar, NamedTuple

from tr10tui.errors import InputError
from tr10tui.records import record
from tr10tui.studies.checks import check_number
from tr10tui.studies.jsonable import json_fields, json_value
from tr10tui.studies.motors import motor_code
from tr10tui.units import N_PER_OZF

__all__ = [
    "STAGING_AIRFRAME_OZ",
    "STAGING_LOWER",
    "STAGING_TOP",
    "StageLayout",
    "StagingFlight",
    "StagingStudy",
    "staging_study",
]

#: The report's Experiment 6 motors: 1/2A6-0 boosters and a 1/2A6-4 on top.
STAGING_LOWER = "1/2A6-0"
STAGING_TOP = "1/2A6-4"
#: Booster airframe of each lower stage when the worksheet gives none [oz]
#: (a 1/2A6 booster section: tube, fins and coupler).  An assumption; settable.
STAGING_AIRFRAME_OZ = 0.15
#: Apogees closer than this are "equal" [ft].
_EQUAL_FT = 0.5


class StageLayout(NamedTuple):
    """One stage of a compared rocket (first stage first)."""

    motor: str  #: designation with its delay, "1/2A6-0"
    count: int  #: motors in the stage
    airframe_oz: float  #: the stage's airframe, dropped with it [oz]


@record(frozen=True)
class StagingFlight:
    """One compared rocket as the worksheet's solver flies it."""

    apogee_ft: float  #: [ft]
    coast_time_s: float  #: [s]
    burnout_altitude_ft: float  #: [ft]
    burnout_velocity_fps: float  #: [ft/s]
    recommended_motor: str | None  #: the top motor with the delay to use
    verdict: str  #: the delay check's kind ("near", "before", ...)
    verdict_headline: str
    verdict_text: str

    def to_json(self) -> dict:
        return asdict(self)


@record
class StagingStudy:
    """Experiment 6: a three-stage rocket beside a two-stage one with a clustered booster."""

    three_stage: list[StageLayout]  #: per stage, first first
    two_stage: list[StageLayout]
    lift_off_weight_oz: float  #: the same for both [oz]
    total_impulse_ns: float  #: the same for both [N·s]
    three: StagingFlight  #: the three-stage rocket flown
    two: StagingFlight  #: the two-stage rocket flown
    higher: str  #: "three-stage", "two-stage" or "equal"
    answer: str  #: the report's question answered in a sentence
    assumed: list[str]  #: what was assumed (airframe weights) in words

    #: The ``staging-study --json`` keys after the two rockets, in order.
    JSON_FIELDS: ClassVar[tuple] = ("lift_off_weight_oz", "total_impulse_ns", "higher", "answer",
                                    "assumed")

    def to_json(self) -> dict:
        """The ``staging-study --json`` contract: each rocket's stages beside its flight."""
        return {"three_stage": {"stages": json_value(self.three_stage), **self.three.to_json()},
                "two_stage": {"stages": json_value(self.two_stage), **self.two.to_json()},
                **json_fields(self, self.JSON_FIELDS)}


def staging_study(ws, base_dir=None, *, lower: str | None = None, top: str | None = None,
                  airframe_oz: tuple[float, float] | None = None,
                  how_to_choose: str = "--lower and --top choose others") -> StagingStudy:
    """Experiment 6: which goes higher, three stages or two with a clustered booster?

    Both rockets have the worksheet's body (C_DA, empty weight, site), the same
    three motors (so the same total impulse) and the same lift-off weight: the
    three-stage rocket's two booster airframes weigh ``airframe_oz`` = (a1, a2),
    the two-stage rocket's single clustered booster a1 + a2
    (``docs/model.md §5.4``).

    Taken from the worksheet when it already is one of the pair: three stages
    whose first two have the same motor (one each), or two stages with two
    motors in the first.  Otherwise the report's example, 1/2A6-0, 1/2A6-0,
    1/2A6-4 against two 1/2A6-0 clustered + 1/2A6-4, on this worksheet's body,
    with booster airframes of :data:`STAGING_AIRFRAME_OZ` each unless given.

    Parameters
    ----------
    ws : tr10tui.worksheet.Worksheet
        The rocket whose body both fly on (its own motors are used only when
        they are one of the pair).
    base_dir : path, optional
        The worksheet's folder.
    lower, top : str, optional
        The booster and top motors, with their delays.
    airframe_oz : (float, float), optional
        The three-stage rocket's booster airframes [oz].
    how_to_choose : str
        How the caller's face chooses other motors, in the assumption that says the
        report's pair is flown (the command line's flags; a screen names its fields).

    Raises
    ------
    tr10tui.errors.InputError
        For a bad airframe weight, lower stages of different motors, or a rocket
        the solver refuses (naming which).
    """
    from tr10tui.worksheet import Stage, solve

    assumed = []
    st = ws.stages
    if lower is None and top is None and len(st) == 3 and st[0].motor and st[1].motor \
            and motor_code(st[0].motor) == motor_code(st[1].motor) \
            and st[0].count == st[1].count == 1:
        lower_1, lower_2, top_m = st[0].motor, st[1].motor, st[2].motor
        a1, a2 = (airframe_oz or (st[0].airframe_oz or 0.0, st[1].airframe_oz or 0.0))
    elif lower is None and top is None and len(st) == 2 and st[0].count == 2 and st[0].motor:
        lower_1 = lower_2 = st[0].motor
        top_m = st[1].motor
        if airframe_oz is None:
            half = 0.5 * (st[0].airframe_oz or 0.0)
            a1 = a2 = half
            assumed.append(f"the three-stage rocket's boosters split the clustered booster's "
                           f"{2 * half:g} oz airframe evenly, {half:g} oz each")
        else:
            a1, a2 = airframe_oz
    else:
        lower_1 = lower_2 = lower or STAGING_LOWER
        top_m = top or STAGING_TOP
        if lower is None or top is None:
            pair = "report" if lower is None and top is None else "default"
            assumed.append(
                "this worksheet's stages are not one of the pair (three stages whose first two "
                "share a motor, or two with two motors in the first), so its motors are not "
                f"used: the {pair} pair {lower_1} + {lower_1} + {top_m} against "
                f"2×{lower_1} + {top_m} flies on its body ({how_to_choose})")
        if airframe_oz is None:
            a1 = a2 = STAGING_AIRFRAME_OZ
            assumed.append(f"each booster airframe of the three-stage rocket weighs "
                           f"{STAGING_AIRFRAME_OZ:g} oz, the clustered booster "
                           f"{2 * STAGING_AIRFRAME_OZ:g} oz")
        else:
            a1, a2 = airframe_oz
    a1, a2 = (check_number(v, "a booster airframe weight", "ounces", field="airframe_oz")
              for v in (a1, a2))
    if motor_code(lower_1) != motor_code(lower_2):
        raise InputError("the two lower stages must use the same motor", "stage")
    three_layout = [StageLayout(lower_1, 1, a1), StageLayout(lower_2, 1, a2),
                    StageLayout(top_m, 1, 0.0)]
    two_layout = [StageLayout(lower_1, 2, a1 + a2), StageLayout(top_m, 1, 0.0)]

    def flown(layout, name):
        stages = [Stage(motor=d, count=n, airframe_oz=af or None) for d, n, af in layout]
        sol = solve(ws.copy(stages=stages), base_dir=base_dir)
        if not sol.ok:
            raise InputError(f"the {name} rocket: " + "; ".join(p.message for p in sol.problems),
                             "stage")
        r = sol.results
        return sol, StagingFlight(
            apogee_ft=float(r["apogee_ft"]), coast_time_s=float(r["coast_time_s"]),
            burnout_altitude_ft=float(r["burnout_altitude_ft"]),
            burnout_velocity_fps=float(r["burnout_velocity_fps"]),
            recommended_motor=r["recommended_motor"], verdict=sol.verdict.kind,
            verdict_headline=sol.verdict.headline, verdict_text=sol.verdict.message)

    sol3, three = flown(three_layout, "three-stage")
    _sol2, two = flown(two_layout, "two-stage")
    lift_off = sol3.stages[0].ignition_weight_oz
    impulse = sum(s.count * s.thrust_oz * s.burn_s for s in sol3.stages) * N_PER_OZF
    higher, answer = _answer(three, two, lift_off, impulse)
    return StagingStudy(three_layout, two_layout, lift_off, impulse, three, two, higher, answer,
                        assumed)


def _answer(three: StagingFlight, two: StagingFlight, lift_off: float,
            impulse: float) -> tuple[str, str]:
    """("three-stage" | "two-stage" | "equal", the sentence that says so)."""
    diff = three.apogee_ft - two.apogee_ft
    if abs(diff) < _EQUAL_FT:
        return "equal", f"Both reach {three.apogee_ft:.0f} ft: neither goes higher."
    higher = "three-stage" if diff > 0 else "two-stage"
    hi, lo = (three, two) if diff > 0 else (two, three)
    gap = f"{abs(diff):.1f}" if abs(diff) < 10 else f"{abs(diff):.0f}"
    return higher, (f"The {higher} rocket goes higher: {hi.apogee_ft:.0f} ft against "
                    f"{lo.apogee_ft:.0f} ft ({gap} ft, "
                    f"{100 * abs(diff) / lo.apogee_ft:.1f}% more), with the same "
                    f"{lift_off:.2f} oz lift-off weight and {impulse:.2f} N·s total impulse.")
