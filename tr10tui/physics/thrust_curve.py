"""A flight with the motor's real thrust curve, to set beside TR-10's closed form.

TR-10 replaces the thrust curve by its average thrust over the burn time and the
changing weight by the average weight W_I − ½W_p.  This module flies the same
rocket numerically with the curve itself, in the report's units (oz, in², ft,
ft/s, s) and with the report's drag and density model:

* thrust T(t): straight lines between the curve's points, starting from the
  implied (0, 0) of a RASP file; a point repeating the previous time is a
  vertical step;
* weight W(t) = W_I − N·W_p·I(t)/I_total, I(t) the impulse delivered so far
  (the propellant is used up in proportion to the impulse);
* drag D = σ·C_DA·V²/C oz, C = :data:`~tr10tui.physics.constants.C_BETA`,
  σ constant over the flight as in the report;
* the rocket rests on the pad (no motion, the weight still falling as
  propellant burns) until thrust first exceeds weight, then
  dV/dt = g·((T − D)/W − 1), dS/dt = V until burnout (the curve's last point);
* after burnout the weight is constant and the coast is the closed form of
  the report, :func:`~tr10tui.physics.closed_forms.coast` (B1, B2), which is the exact
  solution of the coasting equation of motion: no numerical error there.

The powered phase is integrated by classical fourth-order Runge–Kutta on a
grid that has a node at every point of the curve (and at lift-off), with steps
no longer than ``max_step_s``: :func:`tr10tui.physics.powered.burn_phase`, the
one integrator, which the flight through the atmosphere shares (with the
density a function of height there, a constant here).  Between two nodes thrust and weight are
polynomials in t, so the right-hand side is smooth and RK4 keeps its fourth
order; at the default 2 ms step the apogee is converged to well under 0.01 ft.
A single flight takes a few milliseconds (plain floats, no arrays).

An upper stage lights at the burnout of the stage below, already moving
(``initial_altitude_ft``, ``initial_velocity_fps``): it has no pad to wait on.
:func:`fly_stages` chains the stages that way, as TR-10's (C1)/(C2) do.

A rocket whose thrust falls back below its weight so that it stops climbing
before burnout is outside this model (and TR-10's): that raises
:class:`~tr10tui.errors.InputError`, as does a rocket that never lifts off.

The flight beside TR-10's closed form on the curve's averages, and a flight of
a motor file's motor, are in :mod:`tr10tui.physics.curve_comparison`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from tr10tui.errors import InputError
from tr10tui.physics.closed_forms import coast, coast_state
from tr10tui.physics.constants import DRAG_OZ_PER_IN2_FPS2
from tr10tui.physics.powered import burn_phase, curve_lists, lift_off_point, pad_rows

__all__ = [
    "DEFAULT_MAX_STEP_S",
    "StageCurve",
    "StagedFlight",
    "ThrustCurveFlight",
    "fly_stages",
    "fly_thrust_curve",
]

#: Default longest RK4 step of the powered phase [s].
DEFAULT_MAX_STEP_S = 0.002

#: Number of samples of the coast in a time history.
_COAST_SAMPLES = 200


class ThrustCurveFlight(NamedTuple):
    """Result of :func:`fly_thrust_curve` (floats; times from ignition)."""

    lift_off_s: float  #: when thrust first exceeds weight [s after ignition]
    burn_s: float  #: burnout, the curve's last point [s after ignition]
    burnout_altitude_ft: float  #: S_B
    burnout_velocity_fps: float  #: V_B
    coast_altitude_ft: float  #: S_C, closed form (B1) from V_B
    coast_time_s: float  #: t_c, closed form (B2): burnout to apogee
    apogee_ft: float  #: S_B + S_C
    apogee_time_s: float  #: burn_s + coast_time_s
    max_velocity_fps: float  #: largest V on the integration grid (often before burnout)
    burnout_weight_oz: float  #: W_I − N·W_p
    steps: int  #: RK4 steps taken in the powered phase
    #: Time history (``history=True``), else None: ignition, lift-off, every RK4
    #: node to burnout, then the closed-form coast sampled to apogee.
    time_s: np.ndarray | None = None
    altitude_ft: np.ndarray | None = None
    velocity_fps: np.ndarray | None = None
    thrust_oz: np.ndarray | None = None
    weight_oz: np.ndarray | None = None


def _number(value, name, *, minimum=0.0, strict=False):
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, not {value!r}", field=name) from None
    if not math.isfinite(x) or x < minimum or (strict and x == minimum):
        relation = "more than" if strict else "at least"
        raise InputError(
            f"{name} must be a finite number {relation} {minimum:g}, not {value!r}", field=name
        )
    return x


def fly_thrust_curve(
    lift_off_weight_oz,
    propellant_oz,
    times_s,
    thrusts_oz,
    cda_in2,
    sigma=1.0,
    count=1,
    max_step_s=DEFAULT_MAX_STEP_S,
    history=False,
    initial_altitude_ft=0.0,
    initial_velocity_fps=0.0,
) -> ThrustCurveFlight:
    """Fly one stage on a real thrust curve from the pad (or from a moving start) to apogee.

    Parameters
    ----------
    lift_off_weight_oz : float
        W_I, the whole rocket with its motor(s) loaded [oz] (W_actual for a cluster).
    propellant_oz : float
        W_p of one motor [oz]; ``count`` motors burn ``count · propellant_oz``.
    times_s, thrusts_oz : sequences of float
        One motor's curve as a RASP file writes it: the points after the implied
        (0, 0), the last one normally at zero thrust (its time is the burn time;
        if the last thrust is not zero the thrust is cut off there).  A first
        point at 0 s and repeated times (vertical steps) are allowed.  Thrust in
        ounces-force (``EngMotor.thrusts_oz``).
    cda_in2 : float
        C_DA [in²]; 0 means no drag.
    sigma : float
        Density ratio σ, constant over the flight.
    count : int
        Number of identical motors burning together (a cluster).
    max_step_s : float
        Longest RK4 step [s] of the powered phase.
    history : bool
        Also return the time history arrays.
    initial_altitude_ft, initial_velocity_fps : float
        Where the stage ignites: an upper stage lights at the burnout of the
        stage below, already moving (zero or more each).  With a velocity above
        zero there is no pad: the integration starts at ignition from that state
        (``lift_off_s`` is 0) and the thrust may fall below weight and drag for a
        while, as long as the stage keeps climbing.  With zero velocity the
        stage waits, held as on the pad, until thrust exceeds weight.  Altitudes
        in the result (burnout, apogee, history) include ``initial_altitude_ft``;
        ``lift_off_weight_oz`` is then the weight at this stage's ignition (the
        stages below dropped, those above still full).

    Returns
    -------
    ThrustCurveFlight

    Raises
    ------
    InputError
        Bad inputs; thrust never exceeds weight (no lift-off); the rocket stops
        climbing before burnout.
    """
    w0 = _number(lift_off_weight_oz, "lift-off weight", strict=True)
    wp_one = _number(propellant_oz, "propellant weight")
    cda = _number(cda_in2, "drag form factor C_DA")
    sig = _number(sigma, "density factor K", strict=True)
    step = _number(max_step_s, "max step", strict=True)
    x0 = _number(initial_altitude_ft, "initial altitude")
    v0 = _number(initial_velocity_fps, "initial velocity")
    if isinstance(count, bool) or int(count) != count or count < 1:
        raise InputError(
            f"motor count must be a whole number of 1 or more, not {count!r}", field="count"
        )
    count = int(count)
    wp = count * wp_one
    w_c = w0 - wp
    if not w_c > 0:
        raise InputError(
            f"the propellant ({wp:g} oz) must weigh less than the whole rocket ({w0:g} oz)",
            field="propellant weight",
        )
    t, f, impulse = curve_lists(times_s, thrusts_oz, count)
    per_impulse = wp / impulse[-1]  # oz of weight lost per oz·s delivered

    # -- on the pad: the first moment thrust exceeds weight ---------------------
    if v0 > 0.0:
        lift_seg, lift_tau = 0, 0.0
    else:
        held = lift_off_point(t, f, impulse, w0, per_impulse)
        if held is None:
            raise InputError(
                f"the rocket does not lift off: thrust never exceeds weight "
                f"(peak thrust {max(f):.3g} oz, lift-off weight {w0:.3g} oz)",
                field="lift-off weight",
            )
        lift_seg, lift_tau = held
    lift_off = t[lift_seg] + lift_tau

    # -- powered flight: RK4 on each segment of the curve ------------------------
    hist = pad_rows(t, f, impulse, w0, per_impulse, lift_seg, lift_tau, x0, v0) if history else None

    def drag_at(_height, k=DRAG_OZ_PER_IN2_FPS2 * sig * cda):
        return k  # σ constant over the flight, as in the report

    x, v, v_max, steps, _ = burn_phase(t, f, impulse, w0, per_impulse, lift_seg, lift_tau, x0, v0,
                                       step, drag_at, history=hist)
    burn = t[-1]

    # -- coast: closed form, exact for constant weight ---------------------------
    area = cda * sig
    beta_c = w_c / area if area > 0 else np.inf
    s_c, t_c = coast(beta_c, v)
    s_c, t_c = float(s_c), float(t_c)
    arrays = {}
    if history:
        tau = np.linspace(0.0, t_c, _COAST_SAMPLES + 1)[1:]
        gain, vel = coast_state(beta_c, v, tau)
        power = np.array(hist, dtype=float).reshape(-1, 5)
        arrays = dict(
            time_s=np.concatenate((power[:, 0], burn + tau)),
            altitude_ft=np.concatenate((power[:, 1], x + np.asarray(gain))),
            velocity_fps=np.concatenate((power[:, 2], np.asarray(vel))),
            thrust_oz=np.concatenate((power[:, 3], np.zeros_like(tau))),
            weight_oz=np.concatenate((power[:, 4], np.full_like(tau, w_c))),
        )
    return ThrustCurveFlight(
        lift_off_s=lift_off,
        burn_s=burn,
        burnout_altitude_ft=x,
        burnout_velocity_fps=v,
        coast_altitude_ft=s_c,
        coast_time_s=t_c,
        apogee_ft=x + s_c,
        apogee_time_s=burn + t_c,
        max_velocity_fps=v_max,
        burnout_weight_oz=w_c,
        steps=steps,
        **arrays,
    )


class StageCurve(NamedTuple):
    """One stage for :func:`fly_stages`: its weight at ignition and its motors' curve."""

    ignition_weight_oz: float  #: the whole vehicle when this stage lights (stages below dropped)
    propellant_oz: float  #: W_p of one motor [oz]
    times_s: tuple  #: one motor's curve, as for :func:`fly_thrust_curve`
    thrusts_oz: tuple
    count: int = 1  #: identical motors burning together


class StagedFlight(NamedTuple):
    """Result of :func:`fly_stages`: the stages one after another, then the top stage's coast.

    Times are from the first stage's ignition; altitudes above the pad.
    """

    stages: tuple  #: one :class:`ThrustCurveFlight` per stage (times from its own ignition)
    lift_off_s: float  #: when the first stage's thrust first exceeds the weight
    burn_s: float  #: the top stage's burnout (the sum of the stages' burn times)
    burnout_altitude_ft: float  #: the top stage's burnout altitude
    burnout_velocity_fps: float  #: the top stage's burnout velocity
    coast_altitude_ft: float
    coast_time_s: float  #: top-stage burnout to apogee
    apogee_ft: float
    apogee_time_s: float
    max_velocity_fps: float
    steps: int


def fly_stages(stages, cda_in2, sigma=1.0, max_step_s=DEFAULT_MAX_STEP_S) -> StagedFlight:
    """Fly a multi-stage rocket on its stages' real curves, as TR-10 chains (C1)/(C2).

    Each stage lights the moment the one below burns out, at that stage's
    burnout altitude and velocity, and carries the vehicle as it then is: the
    stages below dropped, those above still full (``StageCurve.ignition_weight_oz``,
    the worksheet's step-1 weights).  The first stage starts on the pad
    (:func:`fly_thrust_curve`'s lift-off rule); the top stage's coast is the
    closed form (B1), (B2), exact for the constant coasting weight.

    Parameters
    ----------
    stages : sequence of :class:`StageCurve` (or 5-tuples in that order)
        First stage first; one stage is a plain :func:`fly_thrust_curve`.
    cda_in2, sigma, max_step_s
        As for :func:`fly_thrust_curve`, the same for every stage.

    Raises
    ------
    InputError
        As :func:`fly_thrust_curve`, the message starting with the stage
        ("stage 2: the rocket stops climbing ...") when there are several.
    """
    stages = [StageCurve(*s) for s in stages]
    if not stages:
        raise InputError("a rocket needs at least one stage", field="stage")
    flights = []
    altitude = velocity = elapsed = 0.0
    v_max = 0.0
    steps = 0
    for k, st in enumerate(stages, start=1):
        try:
            flight = fly_thrust_curve(
                st.ignition_weight_oz,
                st.propellant_oz,
                st.times_s,
                st.thrusts_oz,
                cda_in2,
                sigma,
                st.count,
                max_step_s,
                initial_altitude_ft=altitude,
                initial_velocity_fps=velocity,
            )
        except InputError as err:
            if len(stages) == 1:
                raise
            raise InputError(f"stage {k}: {err}", field=err.field) from None
        flights.append(flight)
        altitude, velocity = flight.burnout_altitude_ft, flight.burnout_velocity_fps
        v_max = max(v_max, flight.max_velocity_fps)
        steps += flight.steps
        if k < len(stages):
            elapsed += flight.burn_s
    top = flights[-1]
    return StagedFlight(
        stages=tuple(flights),
        lift_off_s=flights[0].lift_off_s,
        burn_s=elapsed + top.burn_s,
        burnout_altitude_ft=top.burnout_altitude_ft,
        burnout_velocity_fps=top.burnout_velocity_fps,
        coast_altitude_ft=top.coast_altitude_ft,
        coast_time_s=top.coast_time_s,
        apogee_ft=top.apogee_ft,
        apogee_time_s=elapsed + top.apogee_time_s,
        max_velocity_fps=v_max,
        steps=steps,
    )
