"""The flight's time history from the closed forms (numpy only).

From lift-off through each burnout and apogee to the ejection, at a fixed time
step, with a row at every event: altitude, velocity, net acceleration in g's and
drag in ounces.  Every value is a closed form of ``tr10tui.physics`` evaluated
at that time, not a numerical integration:

* first stage thrusting, 0 ≤ t ≤ t_b: (A1), (A2) with t in place of t_b;
* each upper stage, from the burnout of the one below: (C1), (C2) with the time
  since its ignition, from the stage's own β, a and ignition velocity;
* the coast after the top stage's burnout: (B3), (B4) (``coast_state``), and
  after apogee the drag-limited fall of ``docs/model.md §2.6`` (phase ``"descent"``);
* net acceleration (T − D)/W − 1 while thrusting, −D/W − 1 while climbing and
  +D/W − 1 while falling (drag acts against the motion); W is the report's
  average weight W − N·½W_p while a stage burns, W − N·W_p after.

The profile runs to the later of apogee and ejection, so the apogee is always
in it, even when the ejection comes first (a too-short delay); past that it is
the path the rocket would fly without its parachute.  If the rocket would reach
the ground before the ejection, the profile stops at the ground and says so.

``drag_free=True`` flies the same rocket with no drag (every β = ∞), the
comparison of Experiment 1.

:func:`flight_plan` flies the stack once with :func:`tr10tui.physics.stack.fly_stack`
(the one stage chainer); :func:`flight_profile` then evaluates the closed forms
at the profile's times.
"""

from __future__ import annotations

import math

import numpy as np

from tr10tui.errors import InputError
from tr10tui.physics.closed_forms import (
    burnout,
    coast,
    coast_state,
    drag_oz,
    net_acceleration_g,
    stage,
)
from tr10tui.physics.constants import C_BETA, G_FTPS2
from tr10tui.physics.scalar import NO_LIFT_OFF_MESSAGE, STOPS_CLIMBING_MESSAGE
from tr10tui.physics.stack import Why, fly_stack
from tr10tui.records import record

__all__ = [
    "CSV_HEADER",
    "DEFAULT_STEP_S",
    "MAX_ROWS",
    "PHASES",
    "Burn",
    "Event",
    "FlightPlan",
    "FlownRows",
    "Profile",
    "fall_time",
    "flight_plan",
    "flight_profile",
    "rows_profile",
]

#: The CSV header of ``tr10tui profile FILE --csv``.
CSV_HEADER = "t_s,altitude_ft,velocity_fps,acceleration_g,drag_oz,phase"
#: Default time step of the profile [s].
DEFAULT_STEP_S = 0.01
#: Most rows a profile may have (a smaller step is refused).
MAX_ROWS = 1_000_000
#: The phases, in flight order.
PHASES = ("thrust", "coast", "descent")

# Two times closer than this are one row [s].
_SAME_TIME_S = 1e-9


@record(frozen=True)
class Burn:
    """One stage's powered flight, as :func:`~tr10tui.physics.stack.fly_stack` flew it."""

    beta_t: float  #: thrusting β [oz/in²] (np.inf: no drag)
    a: float  #: drag-free acceleration N·T/W − 1 [g's]
    burn_s: float  #: burn time t_b [s]
    thrust_oz: float  #: total thrust N·T [oz]
    weight_oz: float  #: average weight while burning, W − N·½W_p [oz]
    ignition_velocity_fps: float  #: V1 at ignition [ft/s] (0 for the first stage)
    gain_ft: float  #: altitude gained while it burns, (A1) or (C1) [ft]
    burnout_velocity_fps: float  #: (A2) or (C2) [ft/s]


@record(frozen=True)
class FlightPlan:
    """What a profile needs: the burns in order, the coast, the drag and the delay.

    Build it with :func:`flight_plan`, which flies the stack once.
    """

    burns: tuple[Burn, ...]
    beta_c: float  #: coasting β of the top stage [oz/in²] (np.inf: no drag)
    coast_weight_oz: float  #: top stage burnt out, W − N·W_p [oz]
    cda_in2: float  #: drag form factor C_DA [in²] (0: no drag)
    sigma: float  #: density ratio K [unitless]
    delay_s: float  #: ejection delay after the top stage's burnout [s]
    drag_free: bool = False


@record(frozen=True)
class Event:
    """A marked row of a profile."""

    kind: str  #: "burnout", "apogee", "ejection" or "ground"
    label: str  #: "burnout", "burnout 1", "apogee", "ejection", "ground"
    t_s: float
    altitude_ft: float
    velocity_fps: float
    index: int  #: row of the profile


@record(frozen=True)
class Profile:
    """A flight's time history (arrays of equal length) and its events."""

    t_s: np.ndarray
    altitude_ft: np.ndarray
    velocity_fps: np.ndarray
    acceleration_g: np.ndarray
    drag_oz: np.ndarray
    phase: np.ndarray  #: "thrust", "coast" or "descent" per row
    events: tuple[Event, ...]
    drag_free: bool
    #: True when the rocket reaches the ground before the ejection (the profile stops there).
    landed_before_ejection: bool
    #: When the ejection would come [s] (also when it is past the landing).
    ejection_s: float
    message: str  #: a sentence on how the profile ends
    #: The flight model: "closed" (TR-10's closed forms), "curve" or "atmosphere".
    model: str = "closed"

    def __len__(self) -> int:
        return len(self.t_s)

    def event(self, kind: str) -> Event | None:
        """The first event of ``kind``, or None."""
        return next((e for e in self.events if e.kind == kind), None)

    @property
    def apogee(self) -> Event:
        return self.event("apogee")

    def csv_lines(self):
        """The CSV text, line by line (header first), each ending in a newline."""
        yield CSV_HEADER + "\n"
        columns = (self.t_s, self.altitude_ft, self.velocity_fps, self.acceleration_g, self.drag_oz)
        for i in range(len(self.t_s)):
            yield ",".join(_csv_number(c[i]) for c in columns) + f",{self.phase[i]}\n"


def _csv_number(value) -> str:
    text = f"{float(value):.10g}"
    return "0" if text == "-0" else text


# --------------------------------------------------------------------------- the plan


def flight_plan(empty_weight_oz, stages, cda_in2, sigma, delay_s, *, drag_free=False) -> FlightPlan:
    """The :class:`FlightPlan` of a stack: :func:`~tr10tui.physics.stack.fly_stack` once.

    Parameters
    ----------
    empty_weight_oz, stages, cda_in2, sigma :
        As for :func:`~tr10tui.physics.stack.fly_stack` (Python floats).
    delay_s : float
        Ejection delay after the top stage's burnout [s].
    drag_free : bool
        Fly the same rocket with no drag (C_DA = 0, every β = ∞), Experiment 1.

    Raises
    ------
    ValueError
        When the stack cannot fly (it does not lift off, or a stage stops climbing).
    """
    cda = 0.0 if drag_free else cda_in2
    flight = fly_stack(empty_weight_oz, stages, cda, sigma)
    if not flight.ok:
        raise ValueError(NO_LIFT_OFF_MESSAGE if flight.why == Why.NO_LIFT_OFF
                         else STOPS_CLIMBING_MESSAGE)
    burns = tuple(Burn(f.beta_t, f.a, st.burn_s, f.thrust_oz, f.thrust_weight_oz,
                       f.ignition_velocity_fps, f.gain_ft, f.burnout_velocity_fps)
                  for st, f in zip(stages, flight.stages, strict=True))
    return FlightPlan(burns, flight.beta_c, flight.coast_weight_oz, cda, sigma, delay_s,
                      drag_free)


# --------------------------------------------------------------------------- the time history


def fall_time(height_ft, beta_c):
    """Seconds to fall ``height_ft`` from rest against drag, the inverse of the drop [s].

    The drop after apogee is (β0c/g)·ln cosh(g·τ/√β0c) (``docs/model.md §2.6``, step 8),
    so τ = (√β0c/g)·acosh(e^y), y = g·H/β0c, written as
    acosh(e^y) = y + ln(1 + √(1 − e^(−2y))), which neither overflows nor
    cancels; β = ∞ gives the drag-free √(2H/g).
    """
    h = np.asarray(height_ft, dtype=float)
    beta0 = C_BETA * np.asarray(beta_c, dtype=float)
    free = np.sqrt(2.0 * np.maximum(h, 0.0) / G_FTPS2)
    with np.errstate(divide="ignore", invalid="ignore"):
        y = np.where(np.isfinite(beta0), G_FTPS2 * h / beta0, 0.0)
        acosh = y + np.log1p(np.sqrt(-np.expm1(-2.0 * y)))
        dragged = np.sqrt(np.where(np.isfinite(beta0), beta0, 1.0)) / G_FTPS2 * acosh
    return np.where(np.isfinite(beta0) & (y > 0), dragged, free)[()]


def _stage_states(plan: FlightPlan):
    """Start time, start altitude and start velocity of each burn, and the top burnout.

    The gains and velocities are the stack's (the plan was flown once by fly_stack).
    """
    starts = []
    t0 = s0 = v0 = 0.0
    for b in plan.burns:
        starts.append((t0, s0, v0))
        t0, s0, v0 = t0 + b.burn_s, s0 + float(b.gain_ft), float(b.burnout_velocity_fps)
    return starts, (t0, s0, v0)


def _states(plan: FlightPlan, t, starts, top):
    """Altitude, velocity, acceleration, drag and phase index at the times ``t``."""
    n = len(t)
    alt = np.empty(n)
    vel = np.empty(n)
    acc = np.empty(n)
    phase = np.empty(n, dtype=np.int8)
    t_top, s_top, v_top = top
    done = np.zeros(n, dtype=bool)
    for k, (b, (t0, s0, v0)) in enumerate(zip(plan.burns, starts, strict=True)):
        inside = ~done & (t <= t0 + b.burn_s)
        if not inside.any():
            continue
        tau = np.clip(t[inside] - t0, 0.0, b.burn_s)
        if k == 0:
            gain, v = burnout(b.beta_t, b.a, tau)  # (A1), (A2) with t
        else:
            gain, v = stage(b.beta_t, b.a, tau, v0)  # (C1), (C2) with t
        v = np.asarray(v, dtype=float)
        alt[inside] = s0 + np.asarray(gain, dtype=float)
        vel[inside] = v
        d = drag_oz(plan.cda_in2, v, plan.sigma)
        acc[inside] = net_acceleration_g(b.thrust_oz, d, b.weight_oz)  # (T − D)/W − 1
        phase[inside] = 0
        done |= inside
    rest = ~done
    if rest.any():
        tau = t[rest] - t_top
        gain, v = coast_state(plan.beta_c, v_top, tau)  # (B3), (B4); the fall after apogee
        v = np.asarray(v, dtype=float)
        alt[rest] = s_top + np.asarray(gain, dtype=float)
        vel[rest] = v
        d = drag_oz(plan.cda_in2, v, plan.sigma)
        # Drag against the motion: down while climbing, up while falling.
        acc[rest] = net_acceleration_g(0.0, np.sign(v) * d, plan.coast_weight_oz)
        _, t_c = coast(plan.beta_c, v_top)
        phase[rest] = np.where(tau <= float(t_c), 1, 2)
    return alt, vel, acc, drag_oz(plan.cda_in2, vel, plan.sigma), phase


def _check_step(step_s) -> float:
    try:
        step = float(step_s)
    except (TypeError, ValueError):
        raise InputError(f"the time step must be a number of seconds, not {step_s!r}",
                         field="step") from None
    if math.isnan(step):
        raise InputError("the time step is not a number (NaN): give seconds, e.g. 0.01", field="step")
    if not step > 0 or math.isinf(step):
        raise InputError(f"the time step must be a finite number of seconds above zero, not {step_s}",
                         field="step")
    return step


def flight_profile(plan: FlightPlan, step_s=DEFAULT_STEP_S) -> Profile:
    """The time history of ``plan`` every ``step_s`` seconds, with a row at each event.

    Parameters
    ----------
    plan : FlightPlan
    step_s : float
        Time step [s], > 0; the profile may have at most :data:`MAX_ROWS` rows.

    Returns
    -------
    Profile

    Raises
    ------
    InputError
        For a step that is not a positive finite number, or so small that the
        profile would pass :data:`MAX_ROWS` rows.
    """
    starts, top = _stage_states(plan)
    t_top, s_top, v_top = top
    _, t_c = coast(plan.beta_c, v_top)
    t_apogee = t_top + float(t_c)
    t_eject = t_top + plan.delay_s
    end = max(t_apogee, t_eject)
    apogee_ft = s_top + float(coast(plan.beta_c, v_top)[0])
    t_ground = t_apogee + float(fall_time(apogee_ft, plan.beta_c))
    landed = t_eject > t_ground
    if landed:
        end = t_ground
    step, rows = _rows_checked(step_s, end, len(plan.burns) + 3)
    marks = [(t0 + b.burn_s, "burnout", "burnout" if len(plan.burns) == 1 else f"burnout {k}")
             for k, (b, (t0, _, _)) in enumerate(zip(plan.burns, starts, strict=True), start=1)]
    marks.append((t_apogee, "apogee", "apogee"))
    marks.append((t_ground, "ground", "ground") if landed else (t_eject, "ejection", "ejection"))
    t = _times(rows, step, end, marks)
    alt, vel, acc, drag, phase = _states(plan, t, starts, top)
    # The closed forms at these marked times, exactly.
    i_apogee = _index(t, t_apogee)
    alt[i_apogee], vel[i_apogee] = apogee_ft, 0.0
    acc[i_apogee] = -1.0
    drag[i_apogee] = 0.0
    phase[i_apogee] = 1
    if landed:
        alt[-1] = 0.0
    names = np.array(PHASES)[phase]
    return Profile(t, alt, vel, acc, drag, names, _events(marks, t, alt, vel), plan.drag_free,
                   landed, t_eject, _ending(landed, t_ground, t_eject, t_apogee))


def _times(rows, step, end, marks) -> np.ndarray:
    """The profile's times: every ``step`` before ``end``, and each mark's time exactly."""
    grid = np.arange(rows, dtype=float) * step
    grid = grid[grid < end - _SAME_TIME_S]
    mark_t = np.array([m[0] for m in marks])
    if len(grid):
        near = np.min(np.abs(grid[:, None] - mark_t[None, :]), axis=1) < _SAME_TIME_S
        grid = grid[~near]
    t = np.unique(np.concatenate([grid, mark_t]))
    keep = np.concatenate([[True], np.diff(t) >= _SAME_TIME_S])
    return t[keep]


def _events(marks, t, alt, vel) -> tuple[Event, ...]:
    events = []
    for when, kind, label in marks:
        i = _index(t, when)
        events.append(Event(kind, label, float(t[i]), float(alt[i]), float(vel[i]), i))
    events.sort(key=lambda e: (e.t_s, ("burnout", "apogee", "ejection", "ground").index(e.kind)))
    return tuple(events)


def _ending(landed, t_ground, t_eject, t_apogee) -> str:
    """How the profile ends, in a sentence."""
    if landed:
        return (f"the rocket reaches the ground {t_ground:.2f} s after lift-off, before the "
                f"ejection at {t_eject:.2f} s: the profile stops at the ground")
    if t_eject < t_apogee:
        return (f"ejection at {t_eject:.2f} s comes {t_apogee - t_eject:.2f} s before apogee; "
                f"the profile goes on to apogee at {t_apogee:.2f} s")
    return f"apogee at {t_apogee:.2f} s, ejection at {t_eject:.2f} s"


def _rows_checked(step_s, end, marks):
    """The step, checked, and the grid's rows before ``end`` (refused with the marks past
    MAX_ROWS)."""
    step = _check_step(step_s)
    rows = math.floor(end / step) + 1
    if rows + marks > MAX_ROWS:
        raise InputError(f"a time step of {step_s} s gives {rows:,} rows over the {end:.2f} s "
                         f"flight; the most is {MAX_ROWS:,}: use a step of at least "
                         f"{end / (MAX_ROWS - 10):.2g} s", field="step")
    return step, rows


def _index(t, when) -> int:
    return int(np.argmin(np.abs(t - when)))


# --------------------------------------------------------------------------- a numerical flight


@record(frozen=True)
class FlownRows:
    """A numerical flight's rows, for :func:`rows_profile` (times from first ignition).

    ``rows`` are (t [s], h [ft], V [ft/s], F [oz], W [oz]) at every step's end, as
    :func:`tr10tui.physics.atmosphere_flight.fly_through_atmosphere` keeps them
    (``history=True``), running to the ejection or the ground.
    """

    rows: tuple
    drag_per_v2: object  #: h [ft] (array) → drag per (ft/s)², K(h)·C_DA/C [oz·s²/ft²]
    lift_off_s: float  #: before it the rocket is held on the pad
    burnouts_s: tuple  #: each stage's burnout [s]
    apogee_s: float
    apogee_ft: float
    ejection_s: float  #: when the ejection comes (also when past the landing) [s]
    ground_s: float | None  #: when the fall reaches the ground, if before the ejection
    model: str  #: the flight model's name ("curve", "atmosphere")


def rows_profile(flown: FlownRows, step_s=DEFAULT_STEP_S) -> Profile:
    """The :class:`Profile` of a numerical flight, every ``step_s`` s and at each event.

    Between two of the flight's steps, altitude and velocity are the cubic Hermite
    interpolants of the step's ends (with V and the acceleration as slopes: fourth
    order, like the RK4 steps themselves); thrust and weight are interpolated
    linearly.  The events' rows are the flight's own numbers.  Raises as
    :func:`flight_profile` for a bad step.
    """
    landed = flown.ground_s is not None
    end = flown.ground_s if landed else max(flown.apogee_s, flown.ejection_s)
    n = len(flown.burnouts_s)
    step, rows = _rows_checked(step_s, end, n + 3)
    marks = [(b, "burnout", "burnout" if n == 1 else f"burnout {k}")
             for k, b in enumerate(flown.burnouts_s, start=1)]
    marks.append((flown.apogee_s, "apogee", "apogee"))
    marks.append((flown.ground_s, "ground", "ground") if landed
                 else (flown.ejection_s, "ejection", "ejection"))
    t = _times(rows, step, end, marks)
    t_n, x_n, v_n, f_n, w_n = np.asarray(flown.rows, dtype=float).reshape(-1, 5).T
    a_n = G_FTPS2 * _net(f_n, flown.drag_per_v2(x_n), v_n, w_n)
    a_n[t_n < flown.lift_off_s] = 0.0  # held by the pad
    i = np.clip(np.searchsorted(t_n, t, side="right") - 1, 0, len(t_n) - 2)
    h = t_n[i + 1] - t_n[i]
    u = np.divide(t - t_n[i], h, out=np.zeros_like(t), where=h > 0)
    alt = _hermite(x_n[i], v_n[i], x_n[i + 1], v_n[i + 1], u, h)
    vel = _hermite(v_n[i], a_n[i], v_n[i + 1], a_n[i + 1], u, h)
    thrust = f_n[i] + u * (f_n[i + 1] - f_n[i])
    weight = w_n[i] + u * (w_n[i + 1] - w_n[i])
    per_v2 = flown.drag_per_v2(alt)
    drag = np.broadcast_to(per_v2 * vel * vel, t.shape).copy()
    acc = _net(thrust, per_v2, vel, weight)
    acc[t < flown.lift_off_s] = 0.0
    phase = np.where(t <= flown.burnouts_s[-1] + _SAME_TIME_S, 0,
                     np.where(t <= flown.apogee_s + _SAME_TIME_S, 1, 2))
    top = _index(t, flown.apogee_s)
    alt[top], vel[top], acc[top], drag[top], phase[top] = flown.apogee_ft, 0.0, -1.0, 0.0, 1
    if landed:
        alt[-1] = 0.0
    return Profile(t, alt, vel, acc, drag, np.array(PHASES)[phase], _events(marks, t, alt, vel),
                   False, landed, flown.ejection_s,
                   _ending(landed, flown.ground_s, flown.ejection_s, flown.apogee_s), flown.model)


def _net(thrust, per_v2, v, weight):
    """(F − D)/W − 1 [g's], the drag D = k·V² against the motion."""
    return (thrust - np.sign(v) * per_v2 * v * v) / weight - 1.0


def _hermite(p0, m0, p1, m1, u, h):
    """The cubic through p0, p1 with slopes m0, m1 at u ∈ [0, 1] of a step of h seconds."""
    u2, u3 = u * u, u * u * u
    return ((2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * h * m0
            + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * h * m1)
