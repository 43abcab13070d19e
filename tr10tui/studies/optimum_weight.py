"""Optimum weight: the ballast that gives the highest apogee with the worksheet's motors.

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from tr10tui.errors import InputError
from tr10tui.records import record
from tr10tui.studies.checks import require_motor
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.motors import best_delay, lift_limit_oz
from tr10tui.studies.rocket import WHY_TEXT, StudyRocket

__all__ = ["OptimumWeight", "optimum_weight"]

_GRID = 2001  # first pass of the weight search
_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
_GOLDEN_STEPS = 200  # the bound of the golden-section loop (its tolerance is met long before)


@record(frozen=True)
class OptimumWeight:
    """The ballast that gives the highest apogee, or none when the rocket is heavy enough."""

    current_lift_off_weight_oz: float  #: [oz]
    current_apogee_ft: float  #: [ft]
    optimum_lift_off_weight_oz: float  #: the best weight with these motors, ballast or not [oz]
    best_lift_off_weight_oz: float  #: the best weight reachable by adding ballast [oz]
    ballast_oz: float  #: ≥ 0 [oz]
    apogee_ft: float  #: at the best reachable weight [ft]
    coast_time_s: float  #: [s]
    recommended_delay_s: int | None  #: [s]
    already_heavier: bool
    lightest_is_best: bool  #: apogee only falls as weight is added (no optimum above the motors)
    message: str

    #: The ``optimize-weight --json`` keys, in order.
    JSON_FIELDS: ClassVar[tuple] = (
        "ballast_oz", "best_lift_off_weight_oz", "apogee_ft", "already_heavier",
        "optimum_lift_off_weight_oz", "current_lift_off_weight_oz", "current_apogee_ft",
        "coast_time_s", "recommended_delay_s", "message")

    def to_json(self) -> dict:
        """The ``optimize-weight --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def optimum_weight(rocket: StudyRocket) -> OptimumWeight:
    """The lift-off weight that gives the highest apogee with the rocket's motors.

    Apogee against weight rises while more weight means less drag loss (a
    larger β) and falls once the thrust must lift it: the optimum is found by a
    scan of every weight from the motors alone (empty weight 0) to the weight
    the first stage can just lift (a = 0), then golden-section search between
    the scan's neighbours of the best.  Ballast goes in the top stage (it is
    added to the empty weight) and so rides every stage.

    Raises
    ------
    tr10tui.errors.InputError
        When the rocket has no motor or does not lift off as it is.
    """
    require_motor(rocket)
    w0 = rocket.lift_off_weight_oz
    now = rocket.fly()
    if not now.ok:
        raise InputError(f"the rocket {WHY_TEXT[int(now.why)]}: no ballast can help",
                         "stage[1].motor")
    lo = -rocket.empty_weight_oz  # ballast that would leave a weightless airframe
    hi = lift_limit_oz(rocket.stages[0]) - w0  # ballast at a = 0

    def apogee(ballast):
        f = rocket.fly(empty_weight_oz=rocket.empty_weight_oz + np.asarray(ballast, dtype=float))
        return np.where(f.ok, f.apogee_ft, -np.inf)

    grid = np.linspace(lo, hi, _GRID)[:-1]  # a = 0 itself does not lift off
    values = apogee(grid)
    i = int(np.argmax(values))
    left, right = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    best = _golden_max(lambda b: float(apogee(b)), left, right)
    if float(apogee(best)) < values[i]:
        best = float(grid[i])
    optimum_w = w0 + best
    lightest = i == 0
    motors = ", ".join(f"{s.count}×{s.designation}" if s.count > 1 else s.designation
                       for s in rocket.stages)
    if best <= 1e-9 * max(w0, 1.0):
        ballast, w_best = 0.0, w0
        apo = float(now.apogee_ft)
        t_c = float(now.coast_time_s)
        already = True
        if lightest:
            message = (f"With the {motors} the apogee only falls as weight is added: no ballast; "
                       f"a lighter rocket would go higher ({apo:.0f} ft at {w0:.2f} oz now).")
        else:
            message = (f"The rocket is already heavier than the optimum for the {motors} "
                       f"({optimum_w:.2f} oz lift-off weight against its {w0:.2f} oz): add no "
                       f"ballast; it would only lower the {apo:.0f} ft apogee.")
    else:
        ballast, w_best = best, optimum_w
        f = rocket.fly(empty_weight_oz=rocket.empty_weight_oz + best)
        apo, t_c = float(f.apogee_ft), float(f.coast_time_s)
        already = False
        message = (f"Add {ballast:.2f} oz of ballast (lift-off weight {w_best:.2f} oz): the "
                   f"{motors} then reaches {apo:.0f} ft, {apo - float(now.apogee_ft):.0f} ft higher "
                   f"than the {float(now.apogee_ft):.0f} ft now.")
    delay = best_delay(rocket.stages[-1].delays, t_c)
    if delay is not None and not already:
        message += f" Use a {delay} s delay (coast {t_c:.1f} s)."
    return OptimumWeight(float(w0), float(now.apogee_ft), float(optimum_w), float(w_best),
                         float(ballast), apo, t_c, delay, already, lightest, message)


def _golden_max(f, a, b, tol=1e-12):
    """The x in [a, b] maximizing a unimodal f (golden-section search)."""
    c = b - _GOLDEN * (b - a)
    d = a + _GOLDEN * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(_GOLDEN_STEPS):
        if abs(b - a) <= tol * max(1.0, abs(a) + abs(b)):
            break
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - _GOLDEN * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + _GOLDEN * (b - a)
            fd = f(d)
    return 0.5 * (a + b)
