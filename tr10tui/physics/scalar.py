"""The closed forms for one rocket, in pure :mod:`math` (no numpy).

The workbook solves its worksheet again on every keystroke; for one rocket
numpy's per-call overhead (broadcasting, 0-d temporaries, reductions) costs a
hundred times the arithmetic.  :mod:`tr10tui.physics.closed_forms` hands its
work to the functions here whenever every argument is a Python ``float`` or
``int``, so a call with scalars never touches numpy, and importing this module
does not import it.

Each function is the same formula as its numpy twin, written in the same order
of operations (the kernels ψ, φ, L and A of :mod:`tr10tui.physics._kernels`, the
same domain checks and the same words), so the two agree to the last bit or
two: numpy's own tanh and sinh round differently from the C library's in the
last place (``tests/physics/test_physics_limits.py`` holds them to 1e-15).
The equations and their tags are documented on the numpy functions
(``docs/model.md §2``).

Also here: the words of the model's domain errors, shared by both twins.

The number domain (both twins): every finite input either gives finite results
or raises ``ValueError`` in words.  Where a product or a square would pass the
largest double (about 1.8e308) the function refuses with
:func:`overflow_message` rather than return an infinity or a NaN; the
intermediates checked are the drag-free velocity a·g·t, the drag term
x² = a·g²·t²/β0 (or V²/β0 while coasting) and each result.  No input a model
rocket can have comes within a hundred orders of magnitude of that
(``tr10tui.worksheet.plausible`` states the ranges).  Python's ``float``
arithmetic returns ``inf`` on overflow where numpy warns; the numpy twins
compute under ``np.errstate`` and make the same checks, so neither path warns.
"""

import math

from tr10tui.physics.constants import (
    C_BETA,
    G_FTPS2,
    ISA_EXPONENT,
    ISA_LAPSE_PER_FT,
    ISA_TROPOPAUSE_FT,
    RANKINE_OFFSET,
    T0_RANKINE,
)

__all__ = [
    "NO_LIFT_OFF_MESSAGE",
    "OVERFLOW_WORDS",
    "STOPS_CLIMBING_MESSAGE",
    "burnout",
    "coast",
    "coast_state",
    "density_ratio",
    "is_finite",
    "overflow_message",
    "rod_exit_speed",
    "stage",
    "stage_climbs",
]

_G = G_FTPS2
_INV_C = 1.0 / C_BETA
# As in _kernels: the ratios are exactly 1 below this floor (a power of two).
_TINY = 2.0**-1000
_HALF_X_MAX = 350.0
_HALF_PI = 0.5 * math.pi
# The largest y = √(−z) the kernels take: the double just below π/2 (cos y > 0 there),
# so that a coast computed to the last bit of apogee never takes the log of cos y ≤ 0.
_Y_MAX = _HALF_PI
# The largest z the kernels take: the largest double (x = √z stays finite).
_Z_MAX = 1.7976931348623157e308

#: Words of the model's domain errors (the numpy twins raise the same).
NO_LIFT_OFF_MESSAGE = (
    "the rocket does not lift off: thrust must exceed weight (drag-free acceleration a > 0)"
)
NON_FINITE_A_MESSAGE = "drag-free acceleration a must be a finite number of g's"
NON_FINITE_STAGE_A_MESSAGE = "stage drag-free acceleration a must be a finite number"
STOPS_CLIMBING_MESSAGE = (
    "an upper stage with thrust below its weight stops climbing before it burns "
    "out; TR-10's method does not cover that flight"
)


def beta_message(name: str) -> str:
    return f"{name} must be a positive number of oz/in² (np.inf for no drag)"


def time_message(name: str) -> str:
    return f"{name} must be a finite time of zero seconds or more"


def velocity_message(name: str) -> str:
    return f"{name} must be a finite upward velocity of zero ft/s or more"


def site_message() -> str:
    return f"site altitude must be a finite number of feet below {ISA_TROPOPAUSE_FT:,.0f}"


TEMPERATURE_MESSAGE = "temperature must be a finite number of °F above absolute zero"

#: What every overflow refusal ends with.
OVERFLOW_WORDS = "the inputs are far outside any model rocket's"


def overflow_message(what: str) -> str:
    """The refusal of an input whose arithmetic passes the largest double (~1.8e308)."""
    return f"{what} is too large to compute (beyond 1e308): {OVERFLOW_WORDS}"


def is_finite(x) -> bool:
    """True for a finite float (False for ±inf and NaN), without a call into math."""
    return x - x == 0.0


def _require_finite(x, what):
    if not x - x == 0.0:
        raise ValueError(overflow_message(what))
    return x


DENSITY_OVERFLOW = "the density factor K of this site and temperature"


def _check_beta(beta, name):
    if not beta > 0:  # NaN fails too
        raise ValueError(beta_message(name))


def _check_time(t, name):
    if not (t >= 0 and t < math.inf):
        raise ValueError(time_message(name))


def _check_velocity(v, name):
    if not (v >= 0 and v < math.inf):
        raise ValueError(velocity_message(name))


# --------------------------------------------------------------------------- kernels


def psi_phi(z):
    """(ψ(z), φ(z)) of one float: tanh(x)/x and 2·ln cosh(x)/x² with z = x² (see _kernels)."""
    if z >= 0.0:
        zc = z if z > _TINY else _TINY
        if zc > _Z_MAX:  # z = inf: the callers refuse it first; here only no NaN
            zc = _Z_MAX
        x = math.sqrt(zc)
        psi = math.tanh(x) / x
        half = x * 0.5
        excess = 0.0
        if half > _HALF_X_MAX:  # x > 700: cosh would overflow
            excess = half - _HALF_X_MAX
            half = _HALF_X_MAX
        s = math.sinh(half)
        phi = math.log1p(s * s * 2.0)  # ln cosh x = ln(1 + 2·sinh²(x/2))
        if excess:
            phi += excess * 2.0
        return psi, phi / (zc * 0.5)
    yc = -z if -z > _TINY else _TINY
    y = math.sqrt(yc)
    if not y <= _Y_MAX:  # y = π/2 is apogee itself; beyond it is outside the domain
        y = _Y_MAX
        yc = y * y
    psi = math.tan(y) / y
    s = math.sin(y * 0.5)
    phi = math.log1p(s * s * -2.0)  # ln cos y = ln(1 − 2·sin²(y/2))
    return psi, phi / (yc * -0.5)


def log1p_ratio(u):
    """ln(1+u)/u for u >= 0, 1 at u = 0."""
    u = u if u > _TINY else _TINY
    u = u if u < _Z_MAX else _Z_MAX
    return math.log1p(u) / u


def atan_ratio(w):
    """atan(w)/w for w >= 0, 1 at w = 0."""
    w = w if w > _TINY else _TINY
    w = w if w < _Z_MAX else _Z_MAX
    return math.atan(w) / w


# --------------------------------------------------------------------------- closed forms


def check_lifts(a) -> None:
    """Raise the model's words unless 0 < a < ∞ (the first stage must lift off)."""
    if not (a > 0 and a < math.inf):
        if not math.isfinite(a):
            raise ValueError(NON_FINITE_A_MESSAGE)
        raise ValueError(NO_LIFT_OFF_MESSAGE)


#: What each overflow refusal names (both twins say the same).
V_FREE_WORDS = "the drag-free burnout velocity a·g·t_b"
DRAG_TERM_WORDS = "the drag term x² = a·g²·t_b²/β0"
BURNOUT_ALTITUDE_WORDS = "the burnout altitude"
COAST_SPEED_WORDS = "the square of the burnout velocity"
COAST_TERM_WORDS = "the coast's drag term V_B²/β0"
STAGE_V_FREE_WORDS = "the stage's drag-free velocity a·g·t"
STAGE_TERM_WORDS = "the stage's drag term g·t/β0"
STAGE_RESULT_WORDS = "the stage's altitude gain or burnout velocity"
FALL_WORDS = "the time from apogee, g·(t_c − τ)"
FALL_TERM_WORDS = "the fall's drag term g²·(t_c − τ)²/β0"
COAST_STATE_WORDS = "the altitude gained since burnout"


def burnout(beta_t, a, burn_s):
    """(S_B, V_B) of one rocket thrusting from rest, Eqs. (A1), (A2)."""
    _check_beta(beta_t, "thrusting beta")
    check_lifts(a)
    _check_time(burn_s, "burn time")
    v_free = _G * burn_s
    z = v_free * _INV_C
    v_free *= a  # a·g·t
    z *= v_free
    z /= beta_t  # x² = a·g²·t²/β0
    if not z - z == 0.0:  # not finite: a·g·t itself, or the drag term
        raise ValueError(overflow_message(
            DRAG_TERM_WORDS if v_free - v_free == 0.0 else V_FREE_WORDS))
    psi, phi = psi_phi(z)
    altitude = phi * v_free * burn_s * 0.5  # (A1)
    if not altitude - altitude == 0.0:
        raise ValueError(overflow_message(BURNOUT_ALTITUDE_WORDS))
    return altitude, psi * v_free  # (A2): ψ ≤ 1, finite with a·g·t


def coast(beta_c, burnout_velocity_fps):
    """(S_C, t_c) of one coast from burnout to apogee, Eqs. (B1), (B2)."""
    _check_beta(beta_c, "coasting beta")
    v = burnout_velocity_fps
    _check_velocity(v, "burnout velocity")
    v2 = v * v
    u = v2 / beta_c * _INV_C  # V_B²/β0c
    if not u - u == 0.0:  # not finite: V_B² itself, or the drag term
        raise ValueError(overflow_message(
            COAST_TERM_WORDS if v2 - v2 == 0.0 else COAST_SPEED_WORDS))
    altitude = log1p_ratio(u) * v2 * (0.5 / _G)  # (B1): L(u) ≤ 1
    time = atan_ratio(math.sqrt(u)) * v * (1.0 / _G)  # (B2): A(w) ≤ 1
    return altitude, time


def stage_climbs(beta_t, a, burn_s, ignition_velocity_fps) -> bool:
    """True when an upper stage is still climbing when it burns out.

    Only a < 0 can stop one: with y = √(−x²) it climbs at burnout when y < π/2
    and V1 + a·g·t·ψ(x²) > 0 (the numerator of (C2) stays positive).  An x²
    too large for a double (−inf, or NaN from ∞/∞ without drag) has stopped it.
    """
    if not a < 0:
        return True
    gt = _G * burn_s
    z = a * (gt * gt) / (C_BETA * beta_t)  # signed x² (≤ 0 here)
    if not math.sqrt(-z) < _HALF_PI:  # NaN fails too
        return False
    psi, _ = psi_phi(z)
    return ignition_velocity_fps + a * _G * burn_s * psi > 0.0


def stage(beta_t, a, burn_s, ignition_velocity_fps):
    """(gain, V_2) of one upper stage igniting at V1, Eqs. (C1), (C2)."""
    _check_beta(beta_t, "stage thrusting beta")
    if not math.isfinite(a):
        raise ValueError(NON_FINITE_STAGE_A_MESSAGE)
    t, v1 = burn_s, ignition_velocity_fps
    _check_time(t, "stage burn time")
    _check_velocity(v1, "ignition velocity")
    if not stage_climbs(beta_t, a, t, v1):
        raise ValueError(STOPS_CLIMBING_MESSAGE)
    beta0 = C_BETA * beta_t
    q = _G * t / beta0
    gt = _G * t
    _require_finite(a * gt, STAGE_V_FREE_WORDS)
    _require_finite(q, STAGE_TERM_WORDS)
    z = _require_finite(a * (gt * gt) / beta0, DRAG_TERM_WORDS)
    psi, phi = psi_phi(z)
    k = _require_finite(v1 * q * psi, STAGE_TERM_WORDS)  # r·tanh x
    velocity = (v1 + a * _G * t * psi) / (1.0 + k)  # (C2)
    altitude = 0.5 * a * _G * t * t * phi + v1 * t * psi * log1p_ratio(k)  # (C1)
    if not (is_finite(altitude) and is_finite(velocity)):
        raise ValueError(overflow_message(STAGE_RESULT_WORDS))
    return altitude, velocity


def coast_state(beta_c, burnout_velocity_fps, time_since_burnout_s):
    """(gain since burnout, V) τ seconds after burnout: (B3), (B4), then the fall."""
    tau = time_since_burnout_s
    _check_time(tau, "time since burnout")
    s_c, t_c = coast(beta_c, burnout_velocity_fps)
    beta0 = C_BETA * beta_c
    s = t_c - tau  # seconds to apogee; negative after it
    sign = (s > 0.0) - (s < 0.0)
    gs = _require_finite(_G * s, FALL_WORDS)
    z = _require_finite(-float(sign) * (gs * gs) / beta0, FALL_TERM_WORDS)  # −θ², +θ² after
    psi, phi = psi_phi(z)
    gain = _require_finite(s_c - 0.5 * _G * s * s * phi, COAST_STATE_WORDS)  # (B3)
    return gain, _G * s * psi  # (B4): ψ ≤ 1 after apogee, ≤ tan(y)/y before


def density_ratio(site_altitude_ft, temperature_f):
    """σ = δ(H)·518.67/(T + 459.67) of one site [unitless] (``docs/model.md §4.2``)."""
    h, temp = site_altitude_ft, temperature_f
    if not (math.isfinite(h) and h < ISA_TROPOPAUSE_FT):
        raise ValueError(site_message())
    if not (math.isfinite(temp) and temp > -RANKINE_OFFSET):
        raise ValueError(TEMPERATURE_MESSAGE)
    try:  # a site a million miles below sea level overflows the power
        delta = (1.0 - ISA_LAPSE_PER_FT * h) ** ISA_EXPONENT
    except OverflowError:
        raise ValueError(overflow_message(DENSITY_OVERFLOW)) from None
    sigma = delta / (1.0 + (temp - (T0_RANKINE - RANKINE_OFFSET)) / T0_RANKINE)
    return _require_finite(sigma, DENSITY_OVERFLOW)


def rod_exit_speed(beta_t, a, rod_ft, burnout_altitude_ft=math.inf, burnout_velocity_fps=0.0,
                   beta_c=math.inf):
    """Speed leaving a launch rod of length ``rod_ft`` [ft/s]; NaN where it is never reached.

    The scalar twin of :func:`tr10tui.physics.launch_rod.rod_exit_speed` (the same
    formulas, (A1), (A2) and (B1) solved for the speed at height L; documented there).
    """
    def ratio(k):  # (1 − e^(−k))/k, 1 at k = 0
        k = max(k, 1e-300)
        return -math.expm1(-k) / k

    if rod_ft <= burnout_altitude_ft:
        k = 2.0 * _G * rod_ft / (C_BETA * beta_t)
        v2 = 2.0 * a * _G * rod_ft * ratio(k)  # (A1), (A2)
    else:
        h = rod_ft - burnout_altitude_ft
        k = 2.0 * _G * h / (C_BETA * beta_c)
        v2 = burnout_velocity_fps * burnout_velocity_fps * math.exp(-k) - 2.0 * _G * h * ratio(k)
    return math.sqrt(v2) if v2 > 0 else math.nan
