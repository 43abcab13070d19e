"""A problem set: worksheets of plausible rockets for a class to work through.

TR-10 teaches by worked examples ("To gain skill in using these graphs, you can
solve a problem, then check your work against the complete solution").
:func:`problem_set` makes as many new problems as a teacher asks for, each a
:class:`~tr10tui.worksheet.Worksheet` that the workbook solves without a
problem, from one seed (``random.Random(seed)``, no global state): the same
seed gives the same problems.

A candidate rocket is put together from the catalogues:

* a catalogue body tube (:func:`tr10tui.catalog.all_tubes`) that holds its
  motor(s): the tube's inside diameter (outside less :data:`WALL_IN`) at least
  the motor diameter times the circle-packing factor of the cluster;
* an empty weight in :data:`WEIGHT_STEP_OZ` steps from a range that grows with
  the tube's cross-section (:func:`weight_range`, calibrated on the report's
  worked examples);
* a drag coefficient from :data:`DRAG_COEFFICIENTS` (the report's 0.75, Bill's
  0.9 and Carl's 0.6 and between);
* motors of the report's catalogue that are still made, with a delay they are
  made with (:meth:`tr10tui.catalog.Motor.available`), that lift the rocket at
  :data:`MIN_THRUST_TO_WEIGHT` : 1 or better at lift-off;
* for ``"stages"`` two or three stages, booster (-0) motors below (TR-10's
  assumption 9: the next stage lights at burnout) each with a booster
  airframe, every upper motor of the same diameter as the one below it and of
  no more total impulse; for ``"site"`` a launch-site altitude and temperature drawn from
  :data:`SITE_ALTITUDES_FT` and :data:`SITE_TEMPERATURES_F`, inside the ranges
  the worksheet accepts.

Each candidate is solved; it is kept only when it solves with no problem and no
warning, and its solution keeps to what the report's charts can be read for
(:func:`rejection`).  A rejected candidate is replaced by a fresh one, at most
:data:`MAX_TRIES` times for one problem.
"""

from __future__ import annotations

import math
import random

from tr10tui.catalog import all_motors, all_tubes, designation
from tr10tui.errors import InputError
from tr10tui.records import record
from tr10tui.units import MM_PER_IN
from tr10tui.worksheet import Stage, Worksheet, solve

# The site ranges the worksheet accepts (to move to tr10tui.worksheet.limits with the split).
from tr10tui.worksheet.limits import SITE_RANGE_FT, TEMPERATURE_RANGE_F
from tr10tui.worksheet.model import STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F

SITE_MIN_FT, SITE_MAX_FT = SITE_RANGE_FT
TEMP_MIN_F, TEMP_MAX_F = TEMPERATURE_RANGE_F

__all__ = [
    "KINDS",
    "MAX_PROBLEMS",
    "MAX_TRIES",
    "MIN_THRUST_TO_WEIGHT",
    "ProblemSet",
    "candidate",
    "problem_set",
    "rejection",
    "weight_range",
]

#: The kinds of problem: one motor, a cluster, a two- or three-stage stack, a launch site;
#: "mixed" takes them in turn (:data:`MIXED_ORDER`).
KINDS = ("single", "cluster", "stages", "site", "mixed")
MIXED_ORDER = ("single", "site", "cluster", "stages")
#: Most problems in one set.
MAX_PROBLEMS = 100
#: Most candidates tried for one problem before giving up.
MAX_TRIES = 200
#: Least lift-off thrust-to-weight ratio: N·T / lift-off weight [unitless].
MIN_THRUST_TO_WEIGHT = 5.0
#: Highest burnout velocity kept [ft/s]: the report's drag law is "quite reasonable up to
#: 700 ft/sec." (Appendix I, assumption 2), and Figures 11A/11B end there.
MAX_BURNOUT_VELOCITY_FPS = 700.0
#: Lowest apogee kept [ft]: a problem worth flying (the report's examples reach 283 ft and more).
MIN_APOGEE_FT = 100.0
#: Highest first-stage thrusting β kept [oz/in²]: the motor charts' axis ends at β = 10
#: (Experiment 2: "for ballistic coefficient (β) values greater than 10 we just use β = 10").
MAX_BETA_T = 10.0
#: Body-tube wall: inside diameter = outside − this [in] (BT-20: 0.736 in outside, 0.710 in
#: inside, the 18 mm motor mount).
WALL_IN = 0.026
#: Slack allowed when a motor meets the tube wall [mm].
FIT_SLACK_MM = 0.2
#: Smallest circle holding N equal circles, in circle diameters (N = 1 to 4).
PACKING = {1: 1.0, 2: 2.0, 3: 1.0 + 2.0 / math.sqrt(3.0), 4: 1.0 + math.sqrt(2.0)}
#: Motors in a cluster.
CLUSTER_SIZES = (2, 3, 4)
#: Drag coefficients [unitless]: the report's assumed 0.75 (twice as likely), Bill's 0.9,
#: Carl's 0.6 ("Effects of streamlining") and between.
DRAG_COEFFICIENTS = (0.6, 0.65, 0.7, 0.75, 0.75, 0.8, 0.85, 0.9)
#: Weights are given to the nearest this [oz], as a kitchen scale reads them.
WEIGHT_STEP_OZ = 0.05
#: Empty weight range [oz] = (LOW·d², HIGH·d² + HIGH_EXTRA) for a tube of diameter d [in].
#: The report's worked examples fall inside (sample problem 0.43 oz on BT-20, Astron Alpha
#: 0.8 on BT-50, Cherokee-D 2.75 on BT-55, Big Bertha 2.2 on BT-60, Scrambler 2.8 on BT-65,
#: Gemini-Titan 3.8 on BT-70), except the 0.1 oz Astron Streak.
WEIGHT_LOW_PER_IN2 = 0.4
WEIGHT_HIGH_PER_IN2 = 2.0
WEIGHT_HIGH_EXTRA_OZ = 0.3
#: Booster airframe range [oz] per stage, (LOW·d² + EXTRA, HIGH·d² + EXTRA)
#: (the three-stage example: 0.45 and 0.35 oz on BT-20).
AIRFRAME_LOW_PER_IN2 = 0.3
AIRFRAME_HIGH_PER_IN2 = 0.8
AIRFRAME_EXTRA_OZ = 0.15
#: Launch sites [ft] and temperatures [°F] drawn from (the report's sites reach Pike's Peak,
#: 14,110 ft), in steps of 50 ft and 1 °F; both inside what the worksheet accepts.
SITE_ALTITUDES_FT = (0.0, 14000.0)
SITE_TEMPERATURES_F = (20.0, 100.0)
#: Names for the rockets.
NAMES = ("Lark", "Comet", "Vega", "Kestrel", "Zephyr", "Nova", "Swift", "Orion", "Aurora",
         "Falcon", "Juno", "Meteor", "Pulsar", "Quasar", "Sparrow", "Tern", "Wren", "Altair",
         "Deneb", "Rigel", "Osprey", "Phoebe", "Tethys", "Castor", "Pollux", "Mira")

if not (SITE_MIN_FT <= SITE_ALTITUDES_FT[0] and SITE_ALTITUDES_FT[1] <= SITE_MAX_FT
        and TEMP_MIN_F <= SITE_TEMPERATURES_F[0] and SITE_TEMPERATURES_F[1] <= TEMP_MAX_F):
    raise ImportError("the problem set's site ranges lie outside what the worksheet accepts")


@record(frozen=True)
class ProblemSet:
    """The problems, each solved, and how many candidates each took."""

    seed: int
    kind: str
    worksheets: tuple[Worksheet, ...]
    solutions: tuple
    tries: tuple[int, ...]
    kinds: tuple[str, ...]


def weight_range(diameter_in: float) -> tuple[float, float]:
    """The empty weights [oz] drawn from for a rocket of this body diameter [in]."""
    d2 = diameter_in * diameter_in
    return WEIGHT_LOW_PER_IN2 * d2, WEIGHT_HIGH_PER_IN2 * d2 + WEIGHT_HIGH_EXTRA_OZ


def _step_weight(rng: random.Random, low: float, high: float) -> float | None:
    """A weight in WEIGHT_STEP_OZ steps within [low, high] (at least one step), or None."""
    first = max(1, math.ceil(low / WEIGHT_STEP_OZ - 1e-9))
    last = math.floor(high / WEIGHT_STEP_OZ + 1e-9)
    if last < first:
        return None
    return round(rng.randint(first, last) * WEIGHT_STEP_OZ, 2)


def _fits(tube, motor, count: int) -> bool:
    inside_mm = (tube.diameter_in - WALL_IN) * MM_PER_IN
    return inside_mm + FIT_SLACK_MM >= PACKING[count] * motor.diameter_mm


def _made() -> list:
    """The catalogue motors still made whose diameter is known (to fit them in a tube)."""
    return [m for m in all_motors() if m.available() and m.diameter_mm]


def _delays(motor, *, booster: bool) -> list[int]:
    if booster:
        return [0] if 0 in motor.delays and motor.available(0) else []
    return [d for d in motor.delays if d > 0 and motor.available(d)]


def candidate(rng: random.Random, kind: str, number: int) -> Worksheet | None:
    """One candidate problem of ``kind`` ("single", "cluster", "stages", "site"), or None
    when the draw cannot make one (no motor fits the tube, no weight it lifts at 5:1)."""
    tube = rng.choice(all_tubes())
    count = rng.choice(CLUSTER_SIZES) if kind == "cluster" else 1
    levels = rng.choice((2, 3)) if kind == "stages" else 1
    motors = []
    for level in range(levels):
        booster = level < levels - 1
        below = motors[-1][0] if motors else None
        choices = [m for m in _made() if _fits(tube, m, count) and _delays(m, booster=booster)
                   and (below is None or (m.diameter_mm == below.diameter_mm
                                          and m.total_impulse_ns <= below.total_impulse_ns))]
        if not choices:
            return None
        motor = rng.choice(choices)
        motors.append((motor, rng.choice(_delays(motor, booster=booster))))
    d2 = tube.diameter_in ** 2
    airframes = [_step_weight(rng, AIRFRAME_LOW_PER_IN2 * d2 + AIRFRAME_EXTRA_OZ,
                              AIRFRAME_HIGH_PER_IN2 * d2 + AIRFRAME_EXTRA_OZ)
                 for _ in range(levels - 1)]
    first = motors[0][0]
    carried = sum(count * m.weight_oz for m, _ in motors) + sum(a or 0.0 for a in airframes)
    low, high = weight_range(tube.diameter_in)
    high = min(high, count * first.thrust_oz / MIN_THRUST_TO_WEIGHT - carried)
    empty = _step_weight(rng, low, high)
    if empty is None or any(a is None for a in airframes):
        return None
    cd = rng.choice(DRAG_COEFFICIENTS)
    altitude, temperature = STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F
    if kind == "site":
        altitude = 50.0 * rng.randint(*(round(v / 50.0) for v in SITE_ALTITUDES_FT))
        temperature = float(rng.randint(*(round(v) for v in SITE_TEMPERATURES_F)))
    stages = [Stage(motor=designation(m, delay), count=count,
                    airframe_oz=airframes[k] if k < levels - 1 else None)
              for k, (m, delay) in enumerate(motors)]
    return Worksheet(title=f"Problem {number}: {rng.choice(NAMES)}", body_tube=tube.name,
                     motor_data="report",  # the report's motors and charts, worked by hand
                     empty_weight_oz=empty, cd=cd, site_altitude_ft=altitude,
                     site_temperature_f=temperature, stages=stages)


def rejection(sol) -> str | None:
    """Why a solved candidate is not a good problem, or None when it is.

    It must solve with no problem and no warning; lift off at
    :data:`MIN_THRUST_TO_WEIGHT` : 1 or better; keep its first-stage β_t within the
    motor charts (:data:`MAX_BETA_T`) and every burnout velocity within Figures
    11A/11B (:data:`MAX_BURNOUT_VELOCITY_FPS`); reach :data:`MIN_APOGEE_FT`; and eject
    while in the air.
    """
    if not sol.ok or sol.results is None:
        return "does not solve: " + sol.first_problem()
    if sol.warnings:
        return "a warning: " + sol.warnings[0]
    first = sol.stages[0]
    ratio = first.count * first.thrust_oz / first.ignition_weight_oz
    if ratio < MIN_THRUST_TO_WEIGHT:
        return f"lift-off thrust-to-weight {ratio:.2f} is below {MIN_THRUST_TO_WEIGHT:g}"
    if first.beta_t > MAX_BETA_T:
        return f"β_t {first.beta_t:.2f} oz/in² is beyond the charts' {MAX_BETA_T:g}"
    fastest = max(s.burnout_velocity_fps for s in sol.stages)
    if fastest > MAX_BURNOUT_VELOCITY_FPS:
        return f"burnout velocity {fastest:.0f} ft/s is over {MAX_BURNOUT_VELOCITY_FPS:g}"
    if sol.results["apogee_ft"] < MIN_APOGEE_FT:
        return f"apogee {sol.results['apogee_ft']:.0f} ft is below {MIN_APOGEE_FT:g} ft"
    if sol.verdict.kind in ("lands", "at-burnout"):
        return f"ejection: {sol.verdict.headline.lower()}"
    return None


def problem_set(count: int, seed: int, kind: str = "mixed") -> ProblemSet:
    """``count`` problems of ``kind`` from ``seed``, each solved.

    Parameters
    ----------
    count : int
        1 to :data:`MAX_PROBLEMS`.
    seed : int
        The same seed gives the same problems (``random.Random(seed)``).
    kind : {"single", "cluster", "stages", "site", "mixed"}

    Raises
    ------
    tr10tui.errors.InputError
        For a count or kind out of range, or when :data:`MAX_TRIES` candidates in a row
        do not make a good problem.
    """
    if kind not in KINDS:
        raise InputError(f"kind must be one of {', '.join(KINDS)}, not {kind!r}", "kind")
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_PROBLEMS:
        raise InputError(f"the number of problems must be a whole number from 1 to "
                         f"{MAX_PROBLEMS}, not {count!r}", "count")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise InputError(f"the seed must be a whole number, not {seed!r}", "seed")
    rng = random.Random(seed)
    worksheets, solutions, tries, kinds = [], [], [], []
    for number in range(1, count + 1):
        this = MIXED_ORDER[(number - 1) % len(MIXED_ORDER)] if kind == "mixed" else kind
        found = None
        for attempt in range(1, MAX_TRIES + 1):
            ws = candidate(rng, this, number)
            sol = solve(ws) if ws is not None else None
            if sol is not None and rejection(sol) is None:
                found = (ws, sol, attempt)
                break
        if found is None:
            raise InputError(f"no good {this} problem in {MAX_TRIES} tries (problem {number}, "
                             f"seed {seed})", "kind")
        worksheets.append(found[0])
        solutions.append(found[1])
        tries.append(found[2])
        kinds.append(this)
    return ProblemSet(seed, kind, tuple(worksheets), tuple(solutions), tuple(tries), tuple(kinds))
