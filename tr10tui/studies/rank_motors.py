"""Best motor: every catalogue motor that fits the rocket, ranked by apogee.

Each with its coast time, the delay to use and the speed leaving the launch
rod (:func:`~tr10tui.physics.launch_rod.rod_exit_speed`).

numpy only: no textual, no rich.
"""

from __future__ import annotations

import math
from dataclasses import field
from typing import ClassVar, NamedTuple

import numpy as np

from tr10tui.catalog import all_motors, designation
from tr10tui.errors import InputError
from tr10tui.physics.launch_rod import rod_exit_speed
from tr10tui.records import record
from tr10tui.studies.checks import check_number, check_whole, require_single_stage
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import MAX_MOTORS_PER_STAGE, MAX_ROD_FT
from tr10tui.studies.motors import available_delays, best_delay, motor_arrays
from tr10tui.studies.rocket import WHY_TEXT, StudyRocket, fly_stack
from tr10tui.units import IN_PER_MM

__all__ = [
    "DEFAULT_MIN_SPEED_FPS",
    "DEFAULT_ROD_FT",
    "Exclusion",
    "MotorRank",
    "MotorRanking",
    "rank_motors",
]

#: Launch rod length [ft] and the least speed leaving it that keeps a model
#: rocket's fins in control [ft/s] (the usual rule of thumb), both settable.
DEFAULT_ROD_FT = 3.0
DEFAULT_MIN_SPEED_FPS = 45.0
#: A motor fits a built mount when its diameter is within this of the mount's [mm].
_MOUNT_TOLERANCE_MM = 0.5


class Exclusion(NamedTuple):
    """A catalogue motor left out of the ranking, and why."""

    motor: str  #: the motor code
    reason: str


@record(frozen=True)
class MotorRank:
    """One motor that fits, flown in the rocket."""

    code: str
    designation: str | None  #: with the delay to use; None when no delay suits
    count: int
    lift_off_weight_oz: float  #: [oz]
    thrust_to_weight: float  #: N·T / W_actual on the pad [unitless]
    apogee_ft: float  #: [ft]
    coast_time_s: float  #: [s]
    delay_s: int | None  #: [s]
    rod_exit_speed_fps: float  #: [ft/s]
    safe: bool  #: rod-exit speed at least the safe speed
    available: bool  #: still made (the report's "no longer available" otherwise)
    notes: tuple[str, ...] = ()

    #: The keys of one ranked motor in ``rank-motors --json``: (key, attribute).
    JSON_FIELDS: ClassVar[tuple] = (
        ("motor", "code"), "designation", "count", "lift_off_weight_oz", "thrust_to_weight",
        "apogee_ft", "coast_time_s", "delay_s", "rod_exit_speed_fps", "safe", "available",
        "notes")

    def to_json(self) -> dict:
        return json_fields(self, self.JSON_FIELDS)


@record
class MotorRanking:
    """The ranking, with what was left out and why."""

    rod_ft: float  #: [ft]
    min_speed_fps: float  #: [ft/s]
    count: int
    ranked: list[MotorRank]  #: highest apogee first
    excluded: list[Exclusion] = field(default_factory=list)
    current: str | None = None  #: the worksheet's motor code
    notes: list[str] = field(default_factory=list)  #: about the ranking as a whole

    #: The ``rank-motors --json`` keys, in order: (key, attribute).
    JSON_FIELDS: ClassVar[tuple] = ("rod_ft", "min_speed_fps", "count", "current",
                                    ("motors", "ranked"), "excluded", "warnings", "notes")

    @property
    def warnings(self) -> list[str]:
        return [f"{m.code}: leaves the {self.rod_ft:g} ft rod at {m.rod_exit_speed_fps:.0f} ft/s, "
                f"below the safe {self.min_speed_fps:g} ft/s: use a longer rod or a stronger motor"
                for m in self.ranked if not m.safe]

    def to_json(self) -> dict:
        """The ``rank-motors --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def rank_motors(rocket: StudyRocket, *, count: int | None = None, rod_ft: float = DEFAULT_ROD_FT,
                min_speed_fps: float = DEFAULT_MIN_SPEED_FPS, mount_mm: float | None = None,
                available_only: bool = False, motors=None) -> MotorRanking:
    """Every catalogue motor that fits the rocket, ranked by apogee.

    A motor *fits* when

    * it is no wider than the body: its diameter (from the .eng headers, where
      the catalogue knows it) is less than the body diameter, so a motor mount
      (with an adapter for a narrower motor) can hold it; with ``mount_mm``
      only motors of that diameter fit, as in a rocket whose mount is built;
    * it lifts the rocket: N·T exceeds the weight while thrusting;
    * the rocket reaches the end of the rod.

    A motor that fits but leaves the rod slower than ``min_speed_fps`` is kept
    and marked not safe (:attr:`MotorRanking.warnings`).  The rocket's empty
    weight, C_DA and σ are the worksheet's; each motor's own weight is added,
    ``count`` of them (the worksheet's first-stage count).  Single stage only.

    Parameters
    ----------
    rocket : StudyRocket
        One stage, or none (a worksheet whose own motor is unusable).
    count : int, optional
        Motors in the cluster, 1 to 12 (default the worksheet's).
    rod_ft : float
        Launch rod length [ft], more than 0 and at most
        :data:`~tr10tui.studies.limits.MAX_ROD_FT` (1,000 ft).
    min_speed_fps : float
        Least safe speed off the rod [ft/s], ≥ 0.
    mount_mm : float, optional
        The diameter of a built motor mount [mm], > 0.
    available_only : bool
        Leave out motors no longer made.
    motors : sequence of Motor, optional
        The catalogue to rank (default all of it).

    Raises
    ------
    tr10tui.errors.InputError
        For a multi-stage rocket, or a rod length, safe speed, mount or count
        out of range; the error's ``field`` is the argument's name (``"rod_ft"``),
        the key of the ``[studies.rank_motors]`` table.
    """
    require_single_stage(rocket, "Ranking motors", allow_none=True)
    rod_ft = check_number(rod_ft, "rod length", "feet", above=True, high=MAX_ROD_FT,
                          field="rod_ft")
    min_speed_fps = check_number(min_speed_fps, "safe speed", "ft/s", field="min_speed_fps")
    if count is None:
        count = rocket.stages[0].count if rocket.stages else 1
    count = check_whole(count, "motors in the cluster", 1, MAX_MOTORS_PER_STAGE, field="count")
    if mount_mm is not None:
        mount_mm = check_number(mount_mm, "motor mount diameter", "mm", above=True,
                                field="mount_mm")
    motors = all_motors() if motors is None else list(motors)
    excluded = []
    candidates = []
    for m in motors:
        why = _misfit(m, available_only, mount_mm, rocket.diameter_in)
        if why is None:
            candidates.append(m)
        else:
            excluded.append(Exclusion(m.code, why))
    ranked = []
    if candidates:
        ranked = _fly_candidates(rocket, candidates, count, rod_ft, min_speed_fps, excluded)
    ranked.sort(key=lambda r: -r.apogee_ft)
    current = rocket.stages[0].code if rocket.stages else None
    notes = []
    if rocket.diameter_in is None and mount_mm is None:
        notes.append("the worksheet gives no body diameter (a typed C_DA): motor diameters "
                     "were not checked")
    return MotorRanking(rod_ft, min_speed_fps, count, ranked, excluded, current, notes)


def _misfit(m, available_only, mount_mm, body_in) -> str | None:
    """Why motor ``m`` cannot go in the rocket, or None when it fits."""
    if available_only and not m.available():
        return "no longer made"
    if mount_mm is not None:
        if m.diameter_mm is None:
            return f"diameter unknown: cannot say it fits a {mount_mm:g} mm mount"
        if abs(m.diameter_mm - mount_mm) > _MOUNT_TOLERANCE_MM:
            return f"{m.diameter_mm:g} mm: does not fit the {mount_mm:g} mm motor mount"
        return None
    if body_in is None:
        return None  # a typed C_DA without a diameter: nothing to compare with
    if m.diameter_mm is not None and m.diameter_mm * IN_PER_MM >= body_in:
        return (f"{m.diameter_mm:g} mm ({m.diameter_mm * IN_PER_MM:.3f} in) is not narrower "
                f"than the {body_in:g} in body")
    return None


def _fly_candidates(rocket, candidates, count, rod_ft, min_speed_fps, excluded) -> list[MotorRank]:
    """Fly every candidate at once; those that cannot fly or leave the rod go to ``excluded``."""
    arrays = motor_arrays(candidates, count)
    flight = fly_stack(rocket.empty_weight_oz, [arrays], rocket.cda_in2, rocket.sigma)
    w = flight.lift_off_weight_oz
    w_thrust = w - 0.5 * count * arrays.propellant_oz
    area = rocket.cda_in2 * rocket.sigma
    with np.errstate(over="ignore"):  # a β past 1e308 is ∞, no drag, as fly_stack's
        beta_t = w_thrust / area if area > 0 else np.full(w.shape, np.inf)
    speed = np.full(w.shape, np.nan)
    ok = flight.ok
    try:
        speed[ok] = rod_exit_speed(beta_t[ok], flight.a[ok], rod_ft,
                                   flight.burnout_altitude_ft[ok],
                                   flight.burnout_velocity_fps[ok], flight.beta_c[ok])
    except ValueError as err:  # the physics' number domain, in words
        raise InputError(f"the speed off the rod cannot be computed: {err}", "rod_ft") from None
    ranked = []
    for j, m in enumerate(candidates):
        if not ok[j]:
            what = f"{count}×{m.code}" if count > 1 else f"the {m.code}"
            excluded.append(Exclusion(m.code, f"{what} " + WHY_TEXT[int(flight.why[j])]))
            continue
        if not math.isfinite(speed[j]):
            excluded.append(Exclusion(m.code, f"does not climb the {rod_ft:g} ft rod"))
            continue
        t_c = float(flight.coast_time_s[j])
        delay = best_delay(m.delays, t_c, available_delays(m))
        ranked.append(MotorRank(
            code=m.code, designation=None if delay is None else designation(m, delay),
            count=count, lift_off_weight_oz=float(w[j]),
            thrust_to_weight=float(count * m.thrust_oz / w[j]),
            apogee_ft=float(flight.apogee_ft[j]), coast_time_s=t_c, delay_s=delay,
            rod_exit_speed_fps=float(speed[j]), safe=bool(speed[j] >= min_speed_fps),
            available=m.available(), notes=_notes(m, delay, t_c)))
    return ranked


def _notes(m, delay, t_c) -> tuple[str, ...]:
    """What a rocketeer should know about motor ``m`` with ``delay`` for coast time ``t_c``."""
    notes = []
    if not m.available():
        notes.append("no longer made")
    if m.diameter_mm is None:
        notes.append("diameter unknown: check that it fits")
    if delay is None:
        notes.append("made only as a booster (no delay)")
        return tuple(notes)
    notes.append(f"ejects {abs(delay - t_c):.1f} s {'before' if delay < t_c else 'after'} apogee")
    if m.available() and not m.available(delay):
        notes.append(f"the {delay} s delay is no longer made")
    closest = best_delay(m.delays, t_c)
    if closest != delay and m.available():
        notes.append(f"the {designation(m, closest)} would be closer but is no longer made")
    return tuple(notes)
