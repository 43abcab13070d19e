"""Trade studies: sweep one input of a rocket over a range, everything else held.

:func:`sweep` flies every value in one vectorized call of
:func:`~tr10tui.studies.rocket.fly_stack`, so a sweep of 10^5 values takes a
few milliseconds (``tests/benchmarks/bench_sweep.py`` measures it).  The inputs
that can be swept are :data:`PARAMETERS`:

* ``empty-weight`` [oz], the rocket without motors (ballast or payload added);
* ``cd`` [unitless], C_DA = C_D·πd²/4 on the body diameter;
* ``diameter`` [in], with the worksheet's C_D held (C_DA grows as d²);
* ``temperature`` [°F] and ``site-altitude`` [ft], through σ (Experiment 4);
* ``motor``: every catalogue motor in one stage (its count kept).

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from tr10tui.catalog import all_motors
from tr10tui.errors import InputError
from tr10tui.physics import density_ratio
from tr10tui.records import record
from tr10tui.studies.axes import round_range
from tr10tui.studies.checks import (
    UNITLESS,
    check_numbers,
    check_whole,
    require_area,
    require_motor,
)
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import MAX_POINTS, SITE_RANGE_FT, TEMPERATURE_RANGE_F
from tr10tui.studies.motors import lift_limit_oz, motor_arrays
from tr10tui.studies.rocket import WHY_TEXT, StudyRocket, fly_stack
from tr10tui.worksheet.plausible import PLAUSIBLE

__all__ = ["MAX_POINTS", "PARAMETERS", "SweepResult", "default_range", "sweep"]

#: name: (words, unit)
PARAMETERS = {
    "empty-weight": ("rocket empty weight", "oz"),
    "cd": ("drag coefficient C_D", ""),
    "diameter": ("body diameter", "in"),
    "temperature": ("launch temperature", "°F"),
    "site-altitude": ("launch-site altitude", "ft"),
    "motor": ("motor", ""),
}

#: name: (least, most, least refused, unit word) of the values a sweep may take: the
#: plausible ranges of :mod:`tr10tui.worksheet.plausible` (from 0, no drag, for C_D),
#: the site's limits; an empty weight from nothing to any finite weight (a heavy
#: one does not lift off, which the sweep says).
_ACCEPTED = {
    "empty-weight": (0.0, math.inf, False, "ounces"),
    "cd": (0.0, PLAUSIBLE["rocket.cd"].high, False, UNITLESS),
    "diameter": (0.0, PLAUSIBLE["rocket.diameter_in"].high, True, "inches"),
    "temperature": (*TEMPERATURE_RANGE_F, False, "°F"),
    "site-altitude": (*SITE_RANGE_FT, False, "ft"),
}


@record
class SweepResult:
    """Apogee and coast time against one input, with the worksheet's own value marked."""

    parameter: str
    label: str  #: the input in words
    unit: str
    values: np.ndarray  #: the swept values (for ``motor``: 0, 1, 2 ... indexing ``labels``)
    labels: list[str] | None  #: motor codes for a ``motor`` sweep
    apogee_ft: np.ndarray  #: [ft], NaN where the rocket cannot fly (see ``why``)
    coast_time_s: np.ndarray  #: [s]
    why: np.ndarray  #: 0 flies, else a :data:`~tr10tui.studies.rocket.WHY_TEXT` key
    current_value: float | None  #: the worksheet's value (a position for ``motor``)
    current_apogee_ft: float  #: [ft]
    current_coast_time_s: float  #: [s]

    #: The ``sweep --json`` keys, in order (``labels`` follows for a motor sweep).
    JSON_FIELDS: ClassVar[tuple] = ("parameter", "label", "unit", "values", "apogee_ft",
                                    "coast_time_s", "current_value", "current_apogee_ft",
                                    "current_coast_time_s", "problems")

    @property
    def best(self) -> tuple[float, float] | None:
        """(value, apogee) of the highest apogee of the sweep, None when none flies."""
        ok = np.isfinite(self.apogee_ft)
        if not ok.any():
            return None
        i = int(np.nanargmax(np.where(ok, self.apogee_ft, -np.inf)))
        return float(self.values[i]), float(self.apogee_ft[i])

    def problems(self) -> list[str]:
        """Why some values cannot fly, in words (one line per reason)."""
        out = []
        for code, text in WHY_TEXT.items():
            hit = self.why == code
            if hit.any():
                xs = self.values[hit]
                if self.labels is not None:
                    shown = ", ".join(self.labels[int(i)] for i in xs)
                else:
                    shown = f"{xs.min():g} to {xs.max():g} {self.unit}".rstrip()
                out.append(f"{text} ({shown})")
        return out

    def to_json(self) -> dict:
        """The ``sweep --json`` contract."""
        data = json_fields(self, self.JSON_FIELDS)
        if self.labels is not None:
            data["labels"] = self.labels
        return data


def default_range(rocket: StudyRocket, parameter: str) -> tuple[float, float]:
    """A range for ``parameter`` with round ends that shows the worksheet's value with room.

    Empty weight from 0 to three times the worksheet's (short of what the first
    stage can lift); C_D and the diameter from half the worksheet's value to twice
    it (C_D to 1.5 at least); temperature -20 to 110 °F; site altitude from sea
    level (or the site, when below it) to 15,000 ft or past the site.  The ends are
    round (:func:`~tr10tui.studies.axes.round_range`) and within what a sweep accepts.
    """
    lo, hi = _default_range(rocket, parameter)
    least, most, _, _ = _ACCEPTED[parameter]
    return max(lo, least), min(hi, most)


def _default_range(rocket: StudyRocket, parameter: str) -> tuple[float, float]:
    if parameter == "empty-weight":
        cur = rocket.empty_weight_oz
        top = 3.0 * cur if cur > 0 else 1.0
        limit = lift_limit_oz(rocket.stages[0]) - (rocket.lift_off_weight_oz - cur)
        short = limit > cur and cur + 0.98 * (limit - cur) < top
        if short:  # stop short of the weight the first stage can no longer lift
            top = cur + 0.98 * (limit - cur)
        return 0.0, max(round_range(0.0, top, up=not short)[1], cur)
    if parameter == "cd":
        cd = rocket.cd or 0.0
        return round_range(0.5 * cd, max(1.5, 2.0 * cd))
    if parameter == "diameter":
        d = rocket.diameter_in
        return round_range(0.5 * d, 2.0 * d)
    if parameter == "temperature":
        return -20.0, 110.0
    if parameter == "site-altitude":
        h = rocket.site_altitude_ft
        return round_range(min(0.0, h), max(15000.0, 1.25 * h))
    raise ValueError(f"no numeric range for {parameter!r}")


def sweep(rocket: StudyRocket, parameter: str, start: float | None = None,
          stop: float | None = None, points: int = 201, *, values=None,
          stage: int = 1) -> SweepResult:
    """Sweep one input of ``rocket`` and fly every value (vectorized).

    Parameters
    ----------
    rocket : StudyRocket
    parameter : str
        One of :data:`PARAMETERS`.
    start, stop : float, optional
        The range [unit of the parameter]; :func:`default_range` when left out.
        Ignored for ``motor``.
    points : int
        Values in the range, evenly spaced, 2 to :data:`MAX_POINTS` (100,000:
        :data:`tr10tui.studies.limits.MAX_POINTS`).
    values : array, optional
        The values themselves instead of a range.
    stage : int
        For ``motor``: which stage's motor to replace (1 = the first).

    Raises
    ------
    tr10tui.errors.InputError
        For an unknown parameter, a range outside what the model accepts, or a
        C_D or diameter sweep of a worksheet without a body diameter.
    """
    if parameter not in PARAMETERS:
        raise InputError(f"cannot sweep {parameter!r}: choose one of {', '.join(PARAMETERS)}",
                         "parameter")
    require_motor(rocket)
    label, _unit = PARAMETERS[parameter]
    current = rocket.fly()
    cur_apogee, cur_coast = float(current.apogee_ft), float(current.coast_time_s)
    if parameter == "motor":
        return _motor_sweep(rocket, stage, label, cur_apogee, cur_coast)
    if parameter in ("cd", "diameter"):
        require_area(rocket, f"A {label} sweep")
    x = _values(rocket, parameter, start, stop, points, values, label)
    empty, cda, sigma = rocket.empty_weight_oz, rocket.cda_in2, rocket.sigma
    if parameter == "empty-weight":
        empty, now = x, rocket.empty_weight_oz
    elif parameter == "cd":
        cda, now = x * rocket.area_in2, rocket.cd
    elif parameter == "diameter":
        cda, now = rocket.cd * math.pi * x * x / 4.0, rocket.diameter_in
    elif parameter == "temperature":
        sigma, now = density_ratio(rocket.site_altitude_ft, x), rocket.site_temperature_f
    else:  # site-altitude
        sigma, now = density_ratio(x, rocket.site_temperature_f), rocket.site_altitude_ft
    flight = fly_stack(empty, rocket.stages, cda, sigma)
    return SweepResult(parameter, label, PARAMETERS[parameter][1], x, None, flight.apogee_ft,
                       flight.coast_time_s, flight.why, float(now), cur_apogee, cur_coast)


def _values(rocket, parameter, start, stop, points, values, label) -> np.ndarray:
    """The values to fly, checked against :data:`_ACCEPTED`."""
    if values is None:
        points = check_whole(points, "the number of points", 2, MAX_POINTS, field="points")
        lo, hi = default_range(rocket, parameter)
        lo = lo if start is None else float(start)
        hi = hi if stop is None else float(stop)
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo == hi:
            raise InputError(f"a {label} sweep needs two different finite ends, not {lo:g} and "
                             f"{hi:g}", "range")
        values = np.linspace(lo, hi, points)
    low, high, above, unit = _ACCEPTED[parameter]
    if parameter in ("cd", "diameter"):  # the least first ("zero or more"), then the most
        check_numbers(values, label, unit, low=low, above=above, field="values")
        return check_numbers(values, label, unit, low=-math.inf, high=high, field="values")
    return check_numbers(values, label, unit, low=low, high=high, above=above, field="values")


def _motor_sweep(rocket, stage, label, cur_apogee, cur_coast):
    n = len(rocket.stages)
    stage = check_whole(stage, "stage", 1, n, field="stage")
    motors = all_motors()
    old = rocket.stages[stage - 1]
    stages = list(rocket.stages)
    stages[stage - 1] = motor_arrays(motors, old.count, old.airframe_oz)
    flight = fly_stack(rocket.empty_weight_oz, stages, rocket.cda_in2, rocket.sigma)
    codes = [m.code for m in motors]
    now = float(codes.index(old.code)) if old.code in codes else None
    what = label if n == 1 else f"stage {stage} {label}"
    return SweepResult("motor", what, "", np.arange(len(motors), dtype=float), codes,
                       flight.apogee_ft, flight.coast_time_s, flight.why, now, cur_apogee,
                       cur_coast)
