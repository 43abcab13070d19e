"""The one stage chainer: a stack of one to three stages from the pad to apogee.

Every flight of the product goes through :func:`fly_stack`: the worksheet's
steps 3 to 8, the studies' sweeps of 10^5 variants, the time history, and
:func:`tr10tui.physics.rocket.single_stage`.  The rules are written here once
(TR-10, "Second and later stages"; ``docs/model.md §5.4``):

* a stage ignites with everything above it still attached: its ignition weight
  is the empty weight plus the motors and airframes of itself and every stage
  above (:func:`ignition_weights`); a dropped stage takes its motors and its
  airframe with it;
* stage 1 flies by (A1), (A2) from rest, each upper stage by (C1), (C2) from the
  velocity the stage below burnt out at, and the top stage coasts by (B1), (B2);
* for a cluster of N motors the stage's β and a use the totals N·½W_p and N·T.

A variant the model cannot fly is not an error here: its results are NaN and
:attr:`StackFlight.why` says why (:class:`Why`), decided by the same predicates
the closed forms raise with (a > 0 on the pad; :func:`stage_climbs` above it).

The number domain (``tr10tui.physics.scalar``): finite inputs give finite
results where the variant flies, or ``ValueError`` in words when a weight, an
acceleration N·T/W − 1, a stage's gain or the apogee would pass the largest
double (~1.8e308).  A C_DA·σ so small that W/(C_DA·σ) passes it gives β = ∞:
drag that small is no drag.

Arguments may be floats or numpy arrays, which broadcast.  With Python floats
only, the flight is computed in pure :mod:`math` (the scalar twins of
:mod:`tr10tui.physics.scalar`) and every field is a Python number; importing
this module does not import numpy, which the array path imports when it runs.
"""

from __future__ import annotations

import math
from enum import IntEnum
from typing import NamedTuple

from tr10tui.physics import scalar as _scalar

__all__ = [
    "StackFlight",
    "StageFlight",
    "StageNumbers",
    "Why",
    "fly_stack",
    "ignition_weights",
    "stage_climbs",
]


class Why(IntEnum):
    """Whether (and why not) a variant flies; the values of :attr:`StackFlight.why`."""

    FLIES = 0
    #: The first stage's thrust does not exceed the rocket's weight (a ≤ 0).
    NO_LIFT_OFF = 1
    #: An upper stage slows to a stop before it burns out (:func:`stage_climbs` is False).
    STOPS_CLIMBING = 2


class StageNumbers(NamedTuple):
    """One stage as :func:`fly_stack` needs it (any object with these attributes will do).

    Weights in ounces, thrust in ounces per motor, time in seconds; each may be
    an array.
    """

    count: float  #: N identical motors
    motor_weight_oz: float  #: loaded weight of one motor [oz]
    propellant_oz: float  #: propellant W_p of one motor [oz]
    thrust_oz: float  #: average thrust T of one motor [oz]
    burn_s: float  #: burn time t_b [s]
    airframe_oz: float = 0.0  #: a lower stage's airframe, dropped with it [oz]


class StageFlight(NamedTuple):
    """One stage of a :class:`StackFlight` (NaN where the variant did not fly the stage)."""

    ignition_weight_oz: object  #: W: the vehicle when the stage ignites [oz]
    thrust_weight_oz: object  #: W − N·½W_p, the average weight while it burns [oz]
    thrust_oz: object  #: N·T [oz]
    beta_t: object  #: (W − N·½W_p)/(C_DA·σ) [oz/in²] (inf without drag)
    a: object  #: N·T/(W − N·½W_p) − 1 [g's]
    ignition_velocity_fps: object  #: V1: 0 for stage 1, else the burnout velocity below [ft/s]
    gain_ft: object  #: (A1) for stage 1, (C1) above [ft]
    burnout_velocity_fps: object  #: (A2) for stage 1, (C2) above [ft/s]


class StackFlight(NamedTuple):
    """Results of :func:`fly_stack`: the broadcast shape (Python numbers for scalar inputs).

    Where ``why`` is not :attr:`Why.FLIES` the flight's results are NaN.
    """

    why: object  #: :class:`Why` per variant (int8 array, or a ``Why``)
    lift_off_weight_oz: object  #: W_actual on the pad [oz]
    a: object  #: first stage's drag-free acceleration [g's]
    burnout_altitude_ft: object  #: S_B: the gains of every stage [ft]
    burnout_velocity_fps: object  #: V_B of the top stage [ft/s]
    beta_c: object  #: coasting β of the top stage (W − N·W_p)/(C_DA·σ) [oz/in²]
    coast_altitude_ft: object  #: S_C (B1) [ft]
    coast_time_s: object  #: t_c (B2) [s]
    apogee_ft: object  #: S_B + S_C [ft]
    burn_time_s: object  #: Σ t_b of every stage [s]
    stages: tuple = ()  #: one :class:`StageFlight` per stage, first stage first
    failed_stage: object = 0  #: 1-based stage the variant failed at; 0 where it flies
    coast_weight_oz: object = math.nan  #: the top stage burnt out, W − N·W_p [oz]

    @property
    def ok(self):
        """True where the variant flies (bool or bool array)."""
        return self.why == Why.FLIES


_FIELDS = ("count", "motor_weight_oz", "propellant_oz", "thrust_oz", "burn_s")
#: What an acceleration past the largest double is called in its refusal.
ACCELERATION_WORDS = "the drag-free acceleration N·T/W − 1"


def ignition_weights(empty_weight_oz, carried_oz) -> list:
    """The vehicle's weight when each stage ignites, first stage first [oz].

    Parameters
    ----------
    empty_weight_oz : float or array
        The top stage's empty weight (the rocket without motors and boosters).
    carried_oz : sequence of float or array
        What each stage adds, first stage first: N·(motor weight) + its airframe.

    Returns
    -------
    list
        W_k = empty + Σ_{j ≥ k} carried_j: the stages below k have dropped, those
        above are full.  W_1 is the lift-off weight W_actual.
    """
    n = len(carried_oz)
    return [empty_weight_oz + sum(carried_oz[j] for j in range(k, n)) for k in range(n)]


def stage_climbs(beta_t, a, burn_s, ignition_velocity_fps):
    """:func:`tr10tui.physics.closed_forms.stage_climbs` (here for the stack's readers)."""
    if _scalar_args(beta_t, a, burn_s, ignition_velocity_fps):
        return _scalar.stage_climbs(beta_t, a, burn_s, ignition_velocity_fps)
    from tr10tui.physics.closed_forms import stage_climbs as climbs

    return climbs(beta_t, a, burn_s, ignition_velocity_fps)


def fly_stack(empty_weight_oz, stages, cda_in2, sigma=1.0) -> StackFlight:
    """Fly a rocket of one to three stages from the pad to apogee, vectorized.

    Parameters
    ----------
    empty_weight_oz : float or array
        The top stage's empty weight (the rocket without motors and boosters) [oz].
    stages : sequence of StageNumbers (or objects with the same attributes)
        First stage first.  ``count``, ``motor_weight_oz``, ``propellant_oz``,
        ``thrust_oz``, ``burn_s`` and ``airframe_oz`` (0 when absent) may be arrays.
    cda_in2 : float or array
        Drag form factor C_DA [in²]; 0 means no drag (every β = ∞).
    sigma : float or array
        Density ratio [unitless].

    Returns
    -------
    StackFlight
        Every field of the broadcast shape: Python numbers when every input is a
        Python float or int, else numpy arrays (0-d for 0-d inputs).

    Raises
    ------
    ValueError
        For no stages, or for inputs outside the closed forms' domain in a
        variant that flies (a negative burn time, say).
    """
    if not stages:
        raise ValueError("a rocket needs at least one stage")
    rows = [tuple(st) if type(st) is StageNumbers
            else tuple(getattr(st, f) for f in _FIELDS) + (getattr(st, "airframe_oz", 0.0),)
            for st in stages]
    if _scalar_args(empty_weight_oz, cda_in2, sigma) and all(_scalar_args(*r) for r in rows):
        area = cda_in2 * sigma
        if not area < math.inf:  # NaN: the area test in beta() reads it as no drag
            if area == math.inf:
                raise ValueError(_scalar.overflow_message("the drag form factor C_DA·K"))
        return _chain(_ScalarOps(area), empty_weight_oz, rows)
    return _fly_arrays(empty_weight_oz, rows, cda_in2, sigma)


# --------------------------------------------------------------------------- the chain


def _chain(ops, empty, rows) -> StackFlight:
    """The stack's flight, written once for both :class:`_ScalarOps` and :class:`_ArrayOps`."""
    closed = ops.closed_forms()
    carried = [n * m + af for n, m, _, _, _, af in rows]
    weights = ignition_weights(empty, carried)
    if not all(ops.all_finite(w) for w in weights):
        raise ValueError(_scalar.overflow_message("the rocket's weight"))
    why = ops.full(Why.FLIES)
    failed = ops.full(0)
    altitude = 0.0
    velocity = 0.0
    burn_total = 0.0
    flights = []
    for k, (n, _m, wp, thrust, t_b, _af) in enumerate(rows):
        w = weights[k]
        w_thrust = w - 0.5 * n * wp  # the report's average weight while burning
        total = n * thrust
        beta_t = ops.beta(w_thrust)
        a = ops.divide(total, w_thrust) - 1.0
        if ops.overflows(a, w_thrust):
            raise ValueError(_scalar.overflow_message(ACCELERATION_WORDS))
        burn_total = burn_total + t_b
        v1 = velocity
        if k == 0:
            ok = ops.lifts(w_thrust, a)
            why = ops.where(ok, why, Why.NO_LIFT_OFF)
            failed = ops.where(ok, failed, 1)
        else:
            flying = ops.equal(why, Why.FLIES)
            ok = ops.both(flying, ops.isfinite(a))
            if ops.any(ok):
                ok = ops.both(ok, closed.stage_climbs(
                    ops.mask(beta_t, ok, 1.0), ops.mask(a, ok, 1.0), ops.mask(t_b, ok, 0.0),
                    ops.mask(velocity, ok, 0.0)))
            stopped = ops.but_not(flying, ok)
            why = ops.where(stopped, Why.STOPS_CLIMBING, why)
            failed = ops.where(stopped, k + 1, failed)
        if ops.any(ok):
            args = (ops.mask(beta_t, ok, 1.0), ops.mask(a, ok, 1.0), ops.mask(t_b, ok, 0.0))
            if k == 0:
                gain, v_out = closed.burnout(*args)  # (A1), (A2)
            else:
                gain, v_out = closed.stage(*args, ops.mask(velocity, ok, 0.0))  # (C1), (C2)
            gain, v_out = ops.mask(gain, ok, math.nan), ops.mask(v_out, ok, math.nan)
        else:
            gain = v_out = ops.full(math.nan, float)
        flights.append(StageFlight(w, w_thrust, total, beta_t, a, v1, gain, v_out))
        altitude = altitude + gain
        velocity = v_out
    n, wp = rows[-1][0], rows[-1][2]
    w_coast = weights[-1] - n * wp
    beta_c = ops.beta(w_coast)
    ok = ops.equal(why, Why.FLIES)
    if ops.any(ok):
        # (B1), (B2)
        s_c, t_c = closed.coast(ops.mask(beta_c, ok, 1.0), ops.mask(velocity, ok, 0.0))
        s_c, t_c = ops.mask(s_c, ok, math.nan), ops.mask(t_c, ok, math.nan)
    else:
        s_c = t_c = ops.full(math.nan, float)
    s_b = ops.mask(altitude, ok, math.nan)
    apogee = s_b + s_c
    for value, words in ((apogee, "the apogee"), (burn_total, "the total burn time")):
        if not ops.all_finite(ops.mask(value, ok, 0.0)):
            raise ValueError(_scalar.overflow_message(words))
    return StackFlight(
        why=why,
        lift_off_weight_oz=weights[0],
        a=flights[0].a,
        burnout_altitude_ft=s_b,
        burnout_velocity_fps=ops.mask(velocity, ok, math.nan),
        beta_c=ops.mask(beta_c, ok, math.nan),
        coast_altitude_ft=s_c,
        coast_time_s=t_c,
        apogee_ft=apogee,
        burn_time_s=burn_total,
        stages=tuple(flights),
        failed_stage=failed,
        coast_weight_oz=w_coast,
    )


_SCALAR_TYPES = (float, int)


def _scalar_args(*values) -> bool:
    for v in values:
        if type(v) not in _SCALAR_TYPES:
            return False
    return True


class _ScalarClosedForms:
    burnout = staticmethod(_scalar.burnout)
    stage = staticmethod(_scalar.stage)
    coast = staticmethod(_scalar.coast)
    stage_climbs = staticmethod(_scalar.stage_climbs)


class _ScalarOps:
    """The chain's operations on Python numbers (one variant)."""

    __slots__ = ("area",)

    def __init__(self, area):
        self.area = area

    @staticmethod
    def closed_forms():
        return _ScalarClosedForms

    def beta(self, weight):
        return weight / self.area if self.area > 0 else math.inf

    @staticmethod
    def divide(x, y):
        return x / y if y else math.nan

    @staticmethod
    def lifts(w_thrust, a):
        return w_thrust > 0 and a > 0 and a < math.inf

    @staticmethod
    def overflows(a, w_thrust):
        """True when N·T/W passed the largest double for a weight that is there."""
        return w_thrust > 0 and a == math.inf

    @staticmethod
    def all_finite(x):
        return x - x == 0.0

    @staticmethod
    def full(value, kind=None):
        return value

    @staticmethod
    def where(cond, x, y):
        return x if cond else y

    @staticmethod
    def mask(x, ok, fill):
        return x if ok else fill

    @staticmethod
    def equal(x, value):
        return x == value

    @staticmethod
    def isfinite(x):
        return math.isfinite(x)

    @staticmethod
    def both(x, y):
        return bool(x and y)

    @staticmethod
    def but_not(x, y):
        return bool(x and not y)

    @staticmethod
    def any(x):
        return bool(x)


class _ArrayOps:
    """The chain's operations on flat numpy arrays of one size (many variants)."""

    def __init__(self, np, size, area):
        self.np = np
        self.size = size
        self.drag = area > 0
        self.safe_area = np.where(self.drag, area, 1.0)

    def closed_forms(self):
        from tr10tui.physics import closed_forms

        return closed_forms

    def beta(self, weight):
        np = self.np
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # past 1e308: ∞
            return np.where(self.drag, weight / self.safe_area, np.inf)

    def divide(self, x, y):
        with self.np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return x / y

    def lifts(self, w_thrust, a):
        return (w_thrust > 0) & (a > 0) & self.np.isfinite(a)

    def overflows(self, a, w_thrust):
        """True when N·T/W passed the largest double for a weight that is there."""
        return bool(((a == self.np.inf) & (w_thrust > 0)).any())

    def all_finite(self, x):
        x = self.np.asarray(x)
        return not x.size or bool(x.min() > -self.np.inf and x.max() < self.np.inf)

    def full(self, value, kind=None):
        dtype = kind if kind is not None else self.np.int8
        return self.np.full(self.size, value, dtype=dtype)

    def where(self, cond, x, y):
        return self.np.where(cond, x, y)

    def mask(self, x, ok, fill):
        """``x`` where ``ok``, ``fill`` elsewhere (no copy when every element is ok)."""
        if ok.all():
            return x
        return self.np.where(ok, x, fill)

    @staticmethod
    def equal(x, value):
        return x == value

    def isfinite(self, x):
        return self.np.isfinite(x)

    @staticmethod
    def both(x, y):
        return x & y

    @staticmethod
    def but_not(x, y):
        return x & ~y

    @staticmethod
    def any(x):
        return bool(x.any())


def _fly_arrays(empty, rows, cda, sigma) -> StackFlight:
    """:func:`_chain` over flat arrays of the broadcast shape, reshaped back."""
    import numpy as np

    inputs = [np.asarray(empty, dtype=float), np.asarray(cda, dtype=float),
              np.asarray(sigma, dtype=float)]
    inputs += [np.asarray(x, dtype=float) for row in rows for x in row]
    shape = np.broadcast_shapes(*(x.shape for x in inputs))
    size = math.prod(shape)
    flat = [np.broadcast_to(x, shape).reshape(size) for x in inputs]
    width = len(rows[0])
    flat_rows = [tuple(flat[3 + width * k: 3 + width * (k + 1)]) for k in range(len(rows))]
    # What passes 1e308 is refused in words (a C_DA·σ that does is a drag beyond any rocket's).
    with np.errstate(over="ignore", invalid="ignore"):
        area = flat[1] * flat[2]
        if not (area.size == 0 or area.max() < np.inf):
            raise ValueError(_scalar.overflow_message("the drag form factor C_DA·K"))
        flight = _chain(_ArrayOps(np, size, area), flat[0], flat_rows)

    def shaped(x):
        return np.broadcast_to(x, (size,)).reshape(shape)

    stages = tuple(StageFlight(*(shaped(x) for x in st)) for st in flight.stages)
    fields = {name: shaped(value) for name, value in flight._asdict().items()
              if name != "stages"}
    fields["why"] = fields["why"].astype(np.int8)
    fields["failed_stage"] = fields["failed_stage"].astype(np.int8)
    return StackFlight(**fields, stages=stages)
