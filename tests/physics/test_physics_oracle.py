"""The closed forms of tr10tui.physics against an independent numerical integration.

Requirement: within 1e-6 relative of a direct integration of the equation of
motion for β from 0.01 to 1e9 oz/in² and β = ∞, a from 0.05 to 200 g and times
up to 20 s; never NaN, never a numpy warning (warnings are errors here).  The
reference is ``tests/oracle.py`` (adaptive RK4 with Richardson extrapolation,
~1e-10 relative), which shares no code or constants with the package.
"""

import math
import os
import sys

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

import tr10tui.physics as phys
from tests.helpers import oracle

pytestmark = pytest.mark.filterwarnings("error")

RTOL = 1e-6  # the requirement
# TR10_EXAMPLES=5000 for a thorough run; the default keeps the suite fast.
FAST = settings(max_examples=int(os.environ.get("TR10_EXAMPLES", "80")), deadline=None)


def floats(lo, hi):
    """Floats in [lo, hi], without subnormals (times of 1e-320 s mean nothing here)."""
    return st.floats(lo, hi, allow_subnormal=False)


def log_uniform(lo, hi):
    """Floats spread evenly in log10 between lo and hi (both ends included)."""
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: 10.0**e)


finite_betas = log_uniform(0.01, 1e9)  # oz/in²
betas = st.one_of(finite_betas, st.just(math.inf))
accelerations = log_uniform(0.05, 200.0)  # g's
times = st.one_of(st.just(0.0), floats(1e-9, 20.0))  # s
speeds = st.one_of(st.just(0.0), log_uniform(1e-3, 5000.0))  # ft/s


def assert_close(got, want, scale=0.0, rtol=RTOL, what=""):
    """|got − want| ≤ rtol·max(|want|, scale); ``scale`` guards quantities passing through 0.

    Never below the smallest normal float: two subnormal results (a fall of 1e-162 s from
    rest drops 8e-323 ft) differ in their last bits by more than a relative 1e-6 allows.
    """
    got = float(got)
    assert math.isfinite(got), f"{what}: {got} is not finite"
    bound = max(rtol * max(abs(want), scale), sys.float_info.min)
    assert abs(got - want) <= bound, f"{what}: got {got!r}, oracle {want!r} (allowed {bound:.3g})"


def v_terminal(beta, a):
    """Powered terminal speed √(a·β0) [ft/s] from the oracle's own constant."""
    return math.sqrt(a * oracle.beta0_of(beta))


# --- thrusting from rest: (A1), (A2) -------------------------------------------


@FAST
@given(betas, accelerations, times)
def test_burnout_matches_integration(beta, a, t):
    s, v = phys.burnout(beta, a, t)
    s_ref, v_ref = oracle.powered(beta, a, t)
    assert_close(s, s_ref, what="S_B")
    assert_close(v, v_ref, what="V_B")


def test_burnout_at_the_corners_of_the_range():
    for beta in (0.01, 1e9, math.inf):
        for a in (0.05, 200.0):
            for t in (1e-3, 20.0):
                s, v = phys.burnout(beta, a, t)
                s_ref, v_ref = oracle.powered(beta, a, t)
                assert_close(s, s_ref, what=f"S_B({beta}, {a}, {t})")
                assert_close(v, v_ref, what=f"V_B({beta}, {a}, {t})")


@FAST
@given(betas, accelerations, floats(0.01, 20.0),
       st.lists(floats(0.0, 1.0), min_size=1, max_size=8))
def test_burnout_time_history(beta, a, t_b, fractions):
    """burnout() with an array of times is the thrusting time history (Appendix A1, A2)."""
    ts = [f * t_b for f in fractions]
    s, v = phys.burnout(beta, a, np.array(ts))
    assert s.shape == v.shape == (len(ts),)
    s_end, v_end = oracle.powered(beta, a, t_b)
    for i, (s_ref, v_ref) in enumerate(oracle.powered_history(beta, a, ts)):
        assert_close(s[i], s_ref, scale=RTOL * s_end, what=f"S({ts[i]})")
        assert_close(v[i], v_ref, scale=RTOL * v_end, what=f"V({ts[i]})")


# --- coasting to apogee: (B1), (B2) --------------------------------------------


@FAST
@given(betas, speeds)
def test_coast_matches_integration(beta, v):
    s_c, t_c = phys.coast(beta, v)
    s_ref, t_ref = oracle.coast_to_apogee(beta, v)
    assert_close(s_c, s_ref, what="S_C")
    assert_close(t_c, t_ref, what="t_c")


@FAST
@given(betas, accelerations, times, floats(0.0, 0.9))
def test_burnout_then_coast_matches_integration(beta_t, a, t_b, burnt_fraction):
    """The two phases chained, with a lighter coasting β as after the propellant burns."""
    beta_c = beta_t * (1.0 - burnt_fraction)
    _, v_b = phys.burnout(beta_t, a, t_b)
    s_c, t_c = phys.coast(beta_c, v_b)
    _, v_ref = oracle.powered(beta_t, a, t_b)
    s_ref, t_ref = oracle.coast_to_apogee(beta_c, v_ref)
    assert_close(s_c, s_ref, what="S_C")
    assert_close(t_c, t_ref, what="t_c")


@FAST
@given(
    floats(0.3, 200.0),  # lift-off weight [oz]
    floats(0.0, 0.5),  # propellant fraction
    accelerations,
    floats(0.01, 20.0),  # burn time [s]
    st.one_of(st.just(0.0), log_uniform(1e-3, 20.0)),  # C_DA [in²]
    floats(0.5, 1.2),  # σ
)
def test_single_stage_matches_a_force_integration(weight, wp_fraction, a, t_b, cda, sigma):
    """single_stage (steps 3–8) against m·dV/dt = T − W − ½ρσV²·C_DA integrated from the forces."""
    wp = wp_fraction * weight
    thrust = (1.0 + a) * (weight - 0.5 * wp)
    f = phys.single_stage(weight, wp, thrust, t_b, cda, sigma)
    ref = oracle.fly(weight, wp, thrust, t_b, cda, sigma)
    assert_close(f.burnout_altitude_ft, ref["S_B"], what="S_B")
    assert_close(f.burnout_velocity_fps, ref["V_B"], what="V_B")
    assert_close(f.coast_altitude_ft, ref["S_C"], what="S_C")
    assert_close(f.coast_time_s, ref["t_c"], what="t_c")
    assert_close(f.apogee_ft, ref["apogee"], what="apogee")


# --- upper stages: (C1), (C2) and the a ≤ 0 forms -------------------------------


@FAST
@given(betas, accelerations, times, speeds)
def test_stage_matches_integration(beta, a, t, v1):
    s, v = phys.stage(beta, a, t, v1)
    s_ref, v_ref = oracle.powered(beta, a, t, v1)
    assert_close(s, s_ref, what="S_2")
    assert_close(v, v_ref, what="V_2")


@FAST
@given(log_uniform(0.01, 1e4), accelerations, times, floats(1.0, 20.0))
def test_stage_igniting_above_its_powered_terminal_speed(beta, a, t, r):
    """V1 > √(a·β0): the printed tanh⁻¹ form of (C2) has no value; the rewritten one must."""
    v1 = r * v_terminal(beta, a)
    s, v = phys.stage(beta, a, t, v1)
    s_ref, v_ref = oracle.powered(beta, a, t, v1)
    assert_close(s, s_ref, what="S_2")
    assert_close(v, v_ref, what="V_2")
    assert v <= v1 * (1 + 1e-12)  # drag wins: it slows towards √(a·β0)


@FAST
@given(betas, times, log_uniform(1e-3, 5000.0))
def test_stage_with_thrust_equal_to_weight(beta, t, v1):
    """a = 0: V = V1/(1 + g·V1·t/β0), only drag acts."""
    s, v = phys.stage(beta, 0.0, t, v1)
    s_ref, v_ref = oracle.powered(beta, 0.0, t, v1)
    assert_close(s, s_ref, what="S_2")
    assert_close(v, v_ref, what="V_2")


def _stops(beta, a, t, v1):
    try:
        oracle.powered(beta, a, t, v1)
    except oracle.StoppedClimbing:
        return True
    return False


@FAST
@given(betas, log_uniform(1e-3, 50.0), times, log_uniform(1e-2, 5000.0))
def test_stage_with_thrust_below_weight(beta, minus_a, t, v1):
    """a < 0 while still climbing: numbers while V > 0, a ValueError once it would stop."""
    a = -minus_a
    stops = _stops(beta, a, t, v1)
    # Not within a part per million of the moment V reaches 0: there either answer is right.
    assume(stops == _stops(beta, a, t * (1 - 1e-6), v1) == _stops(beta, a, t * (1 + 1e-6), v1))
    if stops:
        with pytest.raises(ValueError, match="stops climbing"):
            phys.stage(beta, a, t, v1)
        return
    s, v = phys.stage(beta, a, t, v1)
    s_ref, v_ref = oracle.powered(beta, a, t, v1)
    assert_close(s, s_ref, what="S_2")
    assert_close(v, v_ref, scale=RTOL * v1, what="V_2")
    assert v > 0


def test_drag_free_stage_with_thrust_below_weight():
    """β = ∞, a < 0: V = V1 + a·g·t while positive (this once raised ValueError for any V1)."""
    s, v = phys.stage(math.inf, -0.5, 1.0, 100.0)
    s_ref, v_ref = oracle.powered(math.inf, -0.5, 1.0, 100.0)
    assert_close(s, s_ref, what="S_2")
    assert_close(v, v_ref, what="V_2")
    with pytest.raises(ValueError, match="stops climbing"):
        phys.stage(math.inf, -0.5, 7.0, 100.0)  # 100 ft/s is gone after 6.2 s


@pytest.mark.parametrize("a", [-1e-3, -0.5, -10.0])
def test_stage_from_rest_with_thrust_below_weight_raises(a):
    with pytest.raises(ValueError):
        phys.stage(3.0, a, 1.0, 0.0)


@pytest.mark.parametrize("a", [0.0, -0.01, -3.0])
def test_burnout_without_lift_off_raises(a):
    with pytest.raises(ValueError, match="does not lift off"):
        phys.burnout(3.0, a, 0.5)


@pytest.mark.parametrize("a", [math.nan, math.inf])
def test_burnout_with_a_non_finite_acceleration_says_so(a):
    with pytest.raises(ValueError, match="finite"):
        phys.burnout(3.0, a, 0.5)


def test_single_stage_without_lift_off_raises():
    with pytest.raises(ValueError, match="does not lift off"):
        phys.single_stage(10.0, 0.5, 9.0, 1.0, 0.5)  # 9 oz of thrust under 9.75 oz


# --- time histories after burnout: (B3), (B4) and the fall ----------------------


@FAST
@given(betas, speeds, floats(0.0, 1.0))
def test_coast_state_before_apogee(beta, v, fraction):
    s_c, t_c = oracle.coast_to_apogee(beta, v)
    tau = fraction * t_c
    s, vel = phys.coast_state(beta, v, tau)
    s_ref, v_ref = oracle.coast_state(beta, v, tau)
    assert_close(s, s_ref, scale=s_c, what="S(τ)")
    assert_close(vel, v_ref, scale=v, what="V(τ)")


@FAST
@given(betas, speeds, floats(0.0, 30.0))
@example(math.inf, 0.0, 2.267474084504565e-162)  # a subnormal drop
def test_coast_state_after_apogee(beta, v, past):
    """After apogee the rocket falls against drag: drop (β0c/g)·ln cosh(g·τ/√β0c)."""
    s_c, t_c = oracle.coast_to_apogee(beta, v)
    tau = t_c + past
    s, vel = phys.coast_state(beta, v, tau)
    s_ref, v_ref = oracle.coast_state(beta, v, tau)
    assert_close(s, s_ref, scale=s_c, what="S(τ)")
    assert_close(vel, v_ref, scale=v, what="V(τ)")
    assert vel <= 1e-9 * max(v, 1.0)  # falling (or at the top)


@FAST
@given(betas, accelerations, floats(0.01, 20.0), floats(0.0, 25.0))
def test_ejection_altitude(beta, a, t_b, delay):
    """Altitude at ejection, delay s after burnout, before or after apogee (step 8)."""
    s_b, v_b = phys.burnout(beta, a, t_b)
    got = phys.ejection_altitude(s_b, beta, v_b, delay)
    s_b_ref, v_b_ref = oracle.powered(beta, a, t_b)
    gain_ref, _ = oracle.coast_state(beta, v_b_ref, delay)
    s_c_ref, _ = oracle.coast_to_apogee(beta, v_b_ref)
    assert_close(got, s_b_ref + gain_ref, scale=s_b_ref + s_c_ref, what="ejection altitude")


def test_coast_state_far_past_apogee_stays_finite():
    """Long falls: the drop's ln cosh argument passes 700 where cosh overflows."""
    beta, v, tau = 0.01, 300.0, 1000.0
    s, vel = phys.coast_state(beta, v, tau)
    s_ref, v_ref = oracle.coast_state(beta, v, tau)
    assert_close(s, s_ref, what="S(τ)")
    assert_close(vel, v_ref, what="V(τ)")


def test_the_oracle_converges():
    """The reference itself: a tighter tolerance changes it far less than the 1e-6 asked."""
    cases = [(0.01, 200.0, 20.0), (2.86, 28.6, 0.32), (1e9, 0.05, 20.0), (0.3, 0.05, 20.0)]
    loose = [oracle.powered(*c) for c in cases]
    saved = oracle.TOL
    try:
        oracle.TOL = 1e-14
        tight = [oracle.powered(*c) for c in cases]
    finally:
        oracle.TOL = saved
    for (s1, v1), (s2, v2) in zip(loose, tight, strict=True):
        assert abs(s1 - s2) <= 1e-9 * abs(s2)
        assert abs(v1 - v2) <= 1e-9 * abs(v2)
