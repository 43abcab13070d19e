"""The physics' number domain: every finite input gives finite numbers or ValueError in words.

The rule of the issue "Hostile input": a physics function called with finite
numbers, however large or small (1e-300 to 1e300 and beyond, to the largest
double and the subnormals), returns finite results, or NaN only where its
docstring says so (a variant of a stack that does not fly, a rod the rocket never
reaches), or raises ``ValueError`` in words; it never emits a numpy warning
(warnings are errors here) and never raises anything else (ZeroDivisionError,
OverflowError, FloatingPointError).  Each function is called by its scalar path
(Python floats) and its numpy path (one-element arrays) where it has both.

There are no expected values here: what is checked is the kind of outcome.  The
model's values are checked against the report, docs/model.md and an independent
integrator in the other physics tests.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tr10tui.physics import closed_forms, density, scalar
from tr10tui.physics._kernels import atan_ratio, log1p_ratio, psi_phi
from tr10tui.physics.inverse import cd_from_apogee, cd_from_flight_time
from tr10tui.physics.launch_rod import rod_exit_speed
from tr10tui.physics.rocket import single_stage
from tr10tui.physics.stack import StageNumbers, Why, fly_stack

pytestmark = pytest.mark.filterwarnings("error")

CASES = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                 suppress_health_check=list(HealthCheck))
FEW = settings(max_examples=25, deadline=None, derandomize=True, database=None,
               suppress_health_check=list(HealthCheck))


def _magnitude(lo=-300.0, hi=300.0):
    return st.floats(lo, hi).map(lambda e: 10.0**e)


#: Any finite double: zero, the subnormals, 1e-300 to 1e300 of either sign, the largest.
finite = st.one_of(
    st.sampled_from([0.0, -0.0, 5e-324, 1e-308, 1e-300, 1e300, 1e308, 1.7976931348623157e308,
                     -1e308, -5e-324, 1.0, 0.5, 2.0]),
    _magnitude(), _magnitude().map(lambda x: -x),
    st.floats(allow_nan=False, allow_infinity=False),
)
#: A β: any finite double, or ∞ (no drag).
betas = st.one_of(finite, st.just(math.inf))


def finite_or_value_error(call, *, nan_allowed=False):
    """Run ``call``; its numbers must be finite (NaN only when allowed), else ValueError."""
    try:
        out = call()
    except ValueError as err:
        words = str(err)
        assert words and "\n" not in words, words
        assert "math domain error" not in words and "math range error" not in words, words
        return None
    values = np.asarray(out, dtype=float).ravel()
    if nan_allowed:
        values = values[~np.isnan(values)]
    assert np.all(np.isfinite(values)), (out, call)
    return out


def _arr(*xs):
    return tuple(np.array([float(x)]) for x in xs)


@CASES
@given(betas, finite, finite)
def test_burnout(beta, a, t):
    finite_or_value_error(lambda: scalar.burnout(beta, a, t))
    finite_or_value_error(lambda: closed_forms.burnout(*_arr(beta, a, t)))


@CASES
@given(betas, finite)
def test_coast(beta, v):
    finite_or_value_error(lambda: scalar.coast(beta, v))
    finite_or_value_error(lambda: closed_forms.coast(*_arr(beta, v)))


@CASES
@given(betas, finite, finite, finite)
def test_stage_and_stage_climbs(beta, a, t, v1):
    finite_or_value_error(lambda: scalar.stage(beta, a, t, v1))
    finite_or_value_error(lambda: closed_forms.stage(*_arr(beta, a, t, v1)))
    if beta > 0 and t >= 0:  # stage_climbs is a predicate over stage()'s checked domain
        assert isinstance(scalar.stage_climbs(beta, a, t, v1), bool)
        assert closed_forms.stage_climbs(*_arr(beta, a, t, v1)).dtype == bool


@CASES
@given(betas, finite, finite, finite)
def test_coast_state_and_ejection_altitude(beta, v, tau, s_b):
    finite_or_value_error(lambda: scalar.coast_state(beta, v, tau))
    finite_or_value_error(lambda: closed_forms.coast_state(*_arr(beta, v, tau)))
    finite_or_value_error(lambda: closed_forms.ejection_altitude(*_arr(s_b, beta, v, tau)))


@CASES
@given(finite, finite, finite)
def test_drag_acceleration_and_the_drag_free_formula(x, y, z):
    finite_or_value_error(lambda: closed_forms.drag_oz(x, y, z))
    finite_or_value_error(lambda: closed_forms.net_acceleration_g(x, y, z))
    finite_or_value_error(lambda: closed_forms.drag_free_altitude(x, y, z))
    finite_or_value_error(lambda: closed_forms.drag_free_altitude(*_arr(x, y, z)))


@CASES
@given(finite, finite)
def test_density_ratio(h, temp):
    finite_or_value_error(lambda: scalar.density_ratio(h, temp))
    finite_or_value_error(lambda: density.density_ratio(*_arr(h, temp)))


@CASES
@given(st.one_of(finite, st.sampled_from([math.inf, -math.inf])))
def test_the_kernels_are_total(z):
    """ψ, φ, L and A: finite for every z, even ±∞ (the closed forms refuse those first)."""
    psi, phi = psi_phi(np.array([z]))
    assert np.isfinite(psi).all() and np.isfinite(phi).all()
    assert all(math.isfinite(v) for v in scalar.psi_phi(z))
    for kernel, twin in ((log1p_ratio, scalar.log1p_ratio), (atan_ratio, scalar.atan_ratio)):
        w = abs(z)
        assert np.isfinite(kernel(np.array([w]))).all() and math.isfinite(twin(w))


stage_numbers = st.builds(StageNumbers, st.sampled_from([1, 2, 3, 12]), finite, finite, finite,
                          finite, finite)


def _stack_outcome(flight):
    """Where a variant flies every number is finite; where not, ``why`` says why."""
    why = np.asarray(flight.why).ravel()
    ok = why == Why.FLIES
    for name in ("burnout_altitude_ft", "burnout_velocity_fps", "coast_altitude_ft",
                 "coast_time_s", "apogee_ft", "lift_off_weight_oz"):
        values = np.broadcast_to(np.asarray(getattr(flight, name), float).ravel(), ok.shape)
        assert np.isfinite(values[ok]).all(), (name, flight)
    assert set(why.tolist()) <= {int(w) for w in Why}


@CASES
@given(finite, st.lists(stage_numbers, min_size=1, max_size=3), finite, finite)
def test_fly_stack_both_paths(empty, stages, cda, sigma):
    for args in ((empty, stages, cda, sigma),
                 (np.array([empty]), [StageNumbers(*(np.array([float(v)]) for v in s))
                                      for s in stages], np.array([cda]), np.array([sigma]))):
        try:
            flight = fly_stack(*args)
        except ValueError as err:
            assert "\n" not in str(err)
            continue
        _stack_outcome(flight)


@FEW
@given(finite, finite, finite, finite, finite)
def test_single_stage(w, wp, thrust, t, cda):
    """Every number but the β's, which are ∞ without drag (documented: "np.inf: no drag")."""
    def flight():
        f = single_stage(w, wp, thrust, t, cda)
        return [v for k, v in f._asdict().items() if k not in ("beta_t", "beta_c")]

    finite_or_value_error(flight)


@FEW
@given(finite, finite, finite, finite, finite, finite)
def test_the_cd_inverse(measured, w, wp, thrust, t, area):
    finite_or_value_error(lambda: cd_from_apogee(measured, w, wp, thrust, t, area))
    finite_or_value_error(lambda: cd_from_flight_time(measured, w, wp, thrust, t, area))


@CASES
@given(betas, finite, finite, st.one_of(finite, st.just(math.inf)), finite, betas)
def test_rod_exit_speed(beta_t, a, rod, s_b, v_b, beta_c):
    """NaN is documented there: the rocket never reaches the rod's end."""
    finite_or_value_error(lambda: rod_exit_speed(beta_t, a, rod, s_b, v_b, beta_c),
                          nan_allowed=True)


@pytest.mark.parametrize("call, words", [
    (lambda: scalar.burnout(1.0, 1e300, 1e10), "drag-free burnout velocity"),
    (lambda: closed_forms.burnout(*_arr(1.0, 1e300, 1e10)), "drag-free burnout velocity"),
    (lambda: scalar.burnout(5e-324, 10.0, 1.0), "drag term"),
    (lambda: scalar.coast(1.0, 1e200), "square of the burnout velocity"),
    (lambda: closed_forms.coast(*_arr(1.0, 1e200)), "square of the burnout velocity"),
    (lambda: scalar.coast_state(1.0, 10.0, 1e308), "time from apogee"),
    (lambda: scalar.density_ratio(-1e300, 59.0), "density factor K"),
    (lambda: density.density_ratio(*_arr(-1e300, 59.0)), "density factor K"),
])
def test_an_overflow_is_refused_in_words(call, words):
    with pytest.raises(ValueError, match=words) as err:
        call()
    assert scalar.OVERFLOW_WORDS in str(err.value)


def test_a_coast_to_the_last_bit_of_apogee_takes_no_log_of_zero():
    """A burnout so fast that atan(V/√β0) rounds to π/2: (B3) at τ = 0 stays finite."""
    for call in (scalar.coast_state, lambda *a: closed_forms.coast_state(*_arr(*a))):
        gain, v = call(1e-3, 1e150, 0.0)
        assert math.isfinite(float(np.ravel(gain)[0])) and float(np.ravel(v)[0]) > 0
