"""The flight profile (tr10tui.studies.profile) and ``tr10tui profile``.

The CSV is checked against the closed forms of docs/model.md §2.3–§2.6 written out again
here (A1, A2 with t; C1, C2; the corrected B3, B4; the drag-limited fall) and
against the independent integration of tests/oracle.py.  Inputs are the
report's (the sample problem: W_I = 1.00 oz, C_DA = 0.33 in², A8-3: T = 28 oz,
t_b = 0.32 s, W_p = 0.110 oz).
"""

import csv
import io
import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from tests.helpers import oracle
from tests.helpers.paths import ROOT, SAMPLE
from tr10tui.catalog import get_motor
from tr10tui.cli import main
from tr10tui.errors import InputError
from tr10tui.studies.profile import (
    CSV_HEADER,
    MAX_ROWS,
    flight_profile,
    plan_from_solution,
    profile_of,
)
from tr10tui.worksheet import load, solve

TWO_STAGE = ROOT / "worksheets" / "two-stage.toml"
THREE_STAGE = ROOT / "worksheets" / "three-stage.toml"

# Constants from g and ρ0 alone (docs/model.md §1.3).
G = 32.174
C = (144.0 / 16.0) / (0.5 * 0.002378)

# The sample problem (TR-10's worked example, docs/model.md §6.1 table).
W_I, W_P, T, T_B, CDA, DELAY = 1.00, 0.110, 28.0, 0.32, 0.33, 3.0
W_T = W_I - 0.5 * W_P
W_C = W_I - W_P
BETA_T, BETA_C = W_T / CDA, W_C / CDA
A = T / W_T - 1.0


def _rows(text):
    lines = text.splitlines()
    assert lines[0] == CSV_HEADER
    reader = csv.DictReader(io.StringIO(text))
    rows = list(reader)
    cols = {k: np.array([float(r[k]) for r in rows]) for k in CSV_HEADER.split(",")[:-1]}
    cols["phase"] = np.array([r["phase"] for r in rows])
    return cols


def _cli_csv(capsys, *args):
    assert main(["profile", *map(str, args), "--csv"]) == 0
    out = capsys.readouterr()
    return _rows(out.out), out.err


@pytest.fixture(scope="module")
def sample_csv():
    import contextlib

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["profile", str(SAMPLE), "--csv"]) == 0
    return _rows(buf.getvalue())


# ------------------------------------------------------------------ closed forms, written again


def a1_a2(beta, a, t):
    """(A1), (A2) with t in place of t_b."""
    b0 = C * beta
    x = G * t * np.sqrt(a / b0)
    return b0 / G * np.log(np.cosh(x)), np.sqrt(a * b0) * np.tanh(x)


def c1_c2(beta, a, t, v1):
    """(C1), (C2 rewritten) for a > 0."""
    b0 = C * beta
    vp = np.sqrt(a * b0)
    x = G * t * np.sqrt(a / b0)
    r = v1 / vp
    return b0 / G * np.log(np.cosh(x) + r * np.sinh(x)), vp * (r + np.tanh(x)) / (1 + r * np.tanh(x))


def b1_b2(beta_c, v_b):
    b0 = C * beta_c
    return b0 / (2 * G) * math.log1p(v_b**2 / b0), math.sqrt(b0) / G * math.atan(v_b / math.sqrt(b0))


def b3_b4(beta_c, v_b, tau):
    """Corrected (B3), (B4) of docs/model.md §2.5 (the correction: §3.4), §2.6 before apogee; the drag-limited fall after it."""
    b0 = C * beta_c
    s_c, t_c = b1_b2(beta_c, v_b)
    tau = np.asarray(tau, dtype=float)
    up = tau <= t_c
    th = G * (t_c - tau) / math.sqrt(b0)
    s_up = s_c + b0 / G * np.log(np.cos(np.where(up, th, 0.0)))
    v_up = math.sqrt(b0) * np.tan(np.where(up, th, 0.0))
    fall = G * (tau - t_c) / math.sqrt(b0)
    s_down = s_c - b0 / G * np.log(np.cosh(np.where(up, 0.0, fall)))
    v_down = -math.sqrt(b0) * np.tanh(np.where(up, 0.0, fall))
    return np.where(up, s_up, s_down), np.where(up, v_up, v_down)


def drag(v, cda=CDA, sigma=1.0):
    return sigma * cda * v * v / C  # D = C_DA·½ρV² in oz


# ------------------------------------------------------------------ the sample problem


def test_header_and_phases(sample_csv):
    phases = sample_csv["phase"]
    assert set(phases) <= {"thrust", "coast", "descent"}
    order = np.array([("thrust", "coast", "descent").index(p) for p in phases])
    assert np.all(np.diff(order) >= 0)  # thrust, then coast, then descent
    assert phases[0] == "thrust"


def test_time_column_is_monotone_on_the_step(sample_csv):
    t = sample_csv["t_s"]
    assert t[0] == 0.0
    assert np.all(np.diff(t) > 0)
    _, t_c = b1_b2(BETA_C, a1_a2(BETA_T, A, T_B)[1])
    end = T_B + t_c  # the ejection (3.32 s) comes before apogee: the profile ends at apogee
    grid = np.arange(0, math.floor(end / 0.01) + 1) * 0.01
    grid = grid[grid < end]
    for g in grid:
        assert np.min(np.abs(t - g)) < 1e-9
    extra = [x for x in t if np.min(np.abs(grid - x)) > 1e-9]
    assert_allclose(extra, [end], rtol=1e-9)  # burnout and ejection fall on the grid


def test_thrust_rows_are_a1_a2(sample_csv):
    c = sample_csv
    m = c["phase"] == "thrust"
    s, v = a1_a2(BETA_T, A, c["t_s"][m])
    assert_allclose(c["altitude_ft"][m], s, rtol=1e-8, atol=1e-9)
    assert_allclose(c["velocity_fps"][m], v, rtol=1e-8, atol=1e-9)
    assert_allclose(c["drag_oz"][m], drag(v), rtol=1e-8, atol=1e-12)
    assert_allclose(c["acceleration_g"][m], (T - drag(v)) / W_T - 1.0, rtol=1e-8)
    assert_allclose(c["acceleration_g"][0], T / W_T - 1.0, rtol=1e-9)  # 28.63 g on the pad


def test_coast_rows_are_b3_b4(sample_csv):
    c = sample_csv
    s_b, v_b = a1_a2(BETA_T, A, T_B)
    m = c["phase"] != "thrust"
    gain, v = b3_b4(BETA_C, v_b, c["t_s"][m] - T_B)
    assert_allclose(c["altitude_ft"][m], s_b + gain, rtol=1e-8)
    assert_allclose(c["velocity_fps"][m], v, rtol=1e-7, atol=1e-6)
    assert_allclose(c["drag_oz"][m], drag(v), rtol=1e-7, atol=1e-10)
    assert_allclose(c["acceleration_g"][m], -np.sign(v) * drag(v) / W_C - 1.0, rtol=1e-8)


def test_marked_rows(sample_csv):
    c = sample_csv
    t = c["t_s"]
    s_b, v_b = a1_a2(BETA_T, A, T_B)
    s_c, t_c = b1_b2(BETA_C, v_b)
    for when in (T_B, T_B + DELAY, T_B + t_c):  # burnout, ejection, apogee
        assert np.min(np.abs(t - when)) < 1e-9, when
    i_b = int(np.argmin(np.abs(t - T_B)))
    assert c["phase"][i_b] == "thrust"
    assert_allclose([c["altitude_ft"][i_b], c["velocity_fps"][i_b]], [46.1, 281.7], atol=0.05)
    i_a = int(np.argmin(np.abs(t - (T_B + t_c))))
    assert c["velocity_fps"][i_a] == 0.0
    assert c["acceleration_g"][i_a] == -1.0


def test_peak_is_the_worksheet_apogee(sample_csv):
    sol = solve(load(SAMPLE))
    peak = sample_csv["altitude_ft"].max()
    assert_allclose(peak, sol.results["apogee_ft"], rtol=1e-9)
    assert_allclose(peak, 549.5, atol=0.05)  # docs/model.md §6.1, sample problem


def test_profile_against_the_oracle(sample_csv):
    c = sample_csv
    t = c["t_s"]
    s_b, v_b = oracle.powered(BETA_T, A, T_B)
    for i in np.linspace(0, len(t) - 1, 17).astype(int):
        if c["phase"][i] == "thrust":
            s, v = oracle.powered(BETA_T, A, t[i]) if t[i] > 0 else (0.0, 0.0)
        else:
            gain, v = oracle.coast_state(BETA_C, v_b, t[i] - T_B)
            s = s_b + gain
        assert_allclose(c["altitude_ft"][i], s, rtol=1e-6, atol=1e-9, err_msg=f"t={t[i]}")
        assert_allclose(c["velocity_fps"][i], v, rtol=1e-6, atol=1e-5, err_msg=f"t={t[i]}")


def test_descent_after_apogee(tmp_path, capsys):
    """A long delay: past apogee the rows are the drag-limited fall (phase descent)."""
    path = tmp_path / "late.toml"
    path.write_text(SAMPLE.read_text(encoding="utf-8").replace('"A8-3"', '"A8-5"'), encoding="utf-8")
    c, err = _cli_csv(capsys, path)
    assert not err
    s_b, v_b = a1_a2(BETA_T, A, T_B)
    _, t_c = b1_b2(BETA_C, v_b)
    down = c["phase"] == "descent"
    assert down.any()
    assert np.all(c["t_s"][down] > T_B + t_c)
    assert np.all(c["velocity_fps"][down] < 0)
    gain, v = b3_b4(BETA_C, v_b, c["t_s"][down] - T_B)
    assert_allclose(c["altitude_ft"][down], s_b + gain, rtol=1e-8)
    assert_allclose(c["velocity_fps"][down], v, rtol=1e-7)
    # Drag acts up while falling: the net acceleration is above −1 g.
    assert_allclose(c["acceleration_g"][down], drag(v) / W_C - 1.0, rtol=1e-8)
    assert_allclose(c["t_s"][-1], T_B + 5.0, rtol=1e-12)  # ends at the ejection
    gain, v = oracle.coast_state(BETA_C, oracle.powered(BETA_T, A, T_B)[1], 5.0)
    assert_allclose(c["altitude_ft"][-1], s_b + gain, rtol=1e-6)


def test_lands_before_ejection(tmp_path, capsys):
    """A heavy rocket on a 1/4A3-3T reaches the ground before its ejection: stop there, say so."""
    path = tmp_path / "heavy.toml"
    path.write_text('format = "tr10tui-worksheet"\nversion = 1\ntitle = "Heavy"\n'
                    'motor_data = "report"\n'  # the report's 1/4A3, read below
                    '[rocket]\nbody_tube = "BT-50"\nempty_weight_oz = 2.0\ncd = 0.75\n'
                    '[[stage]]\nmotor = "1/4A3-3T"\n', encoding="utf-8")
    c, err = _cli_csv(capsys, path)
    assert "reaches the ground" in err and err.count("\n") == 1
    assert c["altitude_ft"][-1] == 0.0
    assert c["phase"][-1] == "descent"
    assert np.all(c["altitude_ft"] >= 0.0)
    assert c["t_s"][-1] < 3.0 + get_motor("1/4A3").burn_s  # before the 3 s delay is over
    profile = profile_of(solve(load(path)))
    assert profile.landed_before_ejection
    assert profile.event("ejection") is None and profile.event("ground") is not None
    # The ground row: the drag-limited drop from apogee equals the apogee.
    apogee = profile.apogee
    quarter = get_motor("1/4A3")
    b0 = C * (2.0 + quarter.weight_oz - quarter.propellant_oz) / (0.75 * math.pi * 0.976**2 / 4.0)
    fall = profile.event("ground").t_s - apogee.t_s
    assert_allclose(b0 / G * math.log(math.cosh(G * fall / math.sqrt(b0))), apogee.altitude_ft,
                    rtol=1e-9)


def test_drag_free_comparison(capsys):
    """Experiment 1: no drag, apogee ½·(T/W)(T/W − 1)·g·t_b² (docs/model.md §2.8)."""
    c, _ = _cli_csv(capsys, SAMPLE, "--drag-free")
    assert np.all(c["drag_oz"] == 0.0)
    ratio = T / W_T
    assert_allclose(c["altitude_ft"].max(), 0.5 * ratio * (ratio - 1.0) * G * T_B**2, rtol=1e-9)
    coast_rows = c["phase"] == "coast"
    assert_allclose(c["acceleration_g"][coast_rows], -1.0, rtol=1e-12)


# ------------------------------------------------------------------ multi-stage


def _two_stage():
    """two-stage.toml: BT-20, C_D 0.75, 0.70 oz sustainer, C6-0 + 0.45 oz booster airframe, C6-7."""
    c6 = get_motor("C6")
    cda = 0.75 * math.pi * 0.736**2 / 4.0
    w1 = 0.70 + c6.weight_oz + 0.45 + c6.weight_oz
    w2 = 0.70 + c6.weight_oz
    b1, a1 = (w1 - c6.propellant_oz / 2) / cda, c6.thrust_oz / (w1 - c6.propellant_oz / 2) - 1
    b2, a2 = (w2 - c6.propellant_oz / 2) / cda, c6.thrust_oz / (w2 - c6.propellant_oz / 2) - 1
    bc = (w2 - c6.propellant_oz) / cda
    return c6, b1, a1, b2, a2, bc


def test_two_stage_against_c1_c2_and_the_oracle(capsys):
    c6, b1, a1, b2, a2, bc = _two_stage()
    c, _ = _cli_csv(capsys, TWO_STAGE)
    t = c["t_s"]
    tb = c6.burn_s
    s1, v1 = a1_a2(b1, a1, tb)
    second = (t > tb) & (t <= 2 * tb)
    s, v = c1_c2(b2, a2, t[second] - tb, v1)
    assert_allclose(c["altitude_ft"][second], s1 + s, rtol=1e-8)
    assert_allclose(c["velocity_fps"][second], v, rtol=1e-8)
    assert np.all(c["phase"][t <= 2 * tb] == "thrust")
    # The oracle, from the forces stage by stage.
    os1, ov1 = oracle.powered(b1, a1, tb)
    for i in np.flatnonzero(second)[::40]:
        s, v = oracle.powered(b2, a2, t[i] - tb, v1=ov1)
        assert_allclose(c["altitude_ft"][i], os1 + s, rtol=1e-6)
        assert_allclose(c["velocity_fps"][i], v, rtol=1e-6)
    os2, ov2 = oracle.powered(b2, a2, tb, v1=ov1)
    s_c, _ = oracle.coast_to_apogee(bc, ov2)
    assert_allclose(c["altitude_ft"].max(), os1 + os2 + s_c, rtol=1e-6)
    assert_allclose(c["altitude_ft"].max(), solve(load(TWO_STAGE)).results["apogee_ft"], rtol=1e-9)


@pytest.mark.parametrize("path", [TWO_STAGE, THREE_STAGE], ids=lambda p: p.stem)
def test_continuous_at_each_staging(path):
    """Altitude and velocity extrapolated from either side of each burnout meet its row."""
    sol = solve(load(path))
    h = 1e-3
    profile = profile_of(sol, h)
    burnouts = [e for e in profile.events if e.kind == "burnout"]
    assert len(burnouts) == len(sol.stages) > 1
    t = profile.t_s
    for e in burnouts:
        i = e.index
        assert_allclose(t[i], sum(s.burn_s for s in sol.stages[: burnouts.index(e) + 1]), rtol=1e-12)
        for col, tol in ((profile.altitude_ft, 1e-3), (profile.velocity_fps, 2e-3)):
            left = 2 * col[i - 1] - col[i - 2]
            right = 2 * col[i + 1] - col[i + 2]
            assert abs(left - col[i]) < tol and abs(right - col[i]) < tol, (e.label, left, col[i], right)
    assert [e.label for e in burnouts] == [f"burnout {k}" for k in range(1, len(sol.stages) + 1)]


# ------------------------------------------------------------------ bad input


@pytest.mark.parametrize("step", [0.0, -1.0, math.nan, math.inf, 1e-9])
def test_bad_steps_are_refused(step):
    plan = plan_from_solution(solve(load(SAMPLE)))
    with pytest.raises(InputError, match="step"):
        flight_profile(plan, step)


@pytest.mark.parametrize("step", ["0", "-0.5", "nan", "1e-8", "abc"])
def test_bad_step_on_the_command_line(step, capsys):
    assert main(["profile", str(SAMPLE), "--csv", f"--step={step}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "step" in err


def test_row_limit_is_the_stated_one():
    plan = plan_from_solution(solve(load(SAMPLE)))  # the flight lasts 5.21 s
    with pytest.raises(InputError, match=f"{MAX_ROWS:,}"):
        flight_profile(plan, 5.0 / MAX_ROWS)
    assert 52_000 < len(flight_profile(plan, 1e-4)) < 52_200


@pytest.mark.parametrize("name", ["cannot-lift-off.toml", "malformed.toml", "unknown-motor.toml"])
def test_bad_worksheets(name, capsys):
    assert main(["profile", str(ROOT / "tests" / "data" / "worksheets" / name), "--csv"]) == 2
    out = capsys.readouterr()
    assert out.out == "" and out.err.count("\n") == 1


def test_missing_file(capsys, tmp_path):
    assert main(["profile", str(tmp_path / "nope.toml")]) == 2
    assert "nope.toml" in capsys.readouterr().err


def test_drawing_in_the_terminal(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")
    assert main(["profile", str(TWO_STAGE), "--drag-free"]) == 0
    out = capsys.readouterr().out
    assert "altitude [ft]" in out and "drag [ozf]" in out
    assert "B1 1.70 s" in out and "drag-free" in out
    assert max(len(line) for line in out.splitlines()) <= 80
    assert "\x1b[" not in out  # no colour codes when not on a terminal


def test_the_plan_reads_the_typed_inputs_and_flies_the_stack_once():
    """C_DA, K and the burns come from Solution.inputs through fly_stack: C_DA is the
    worksheet's own number, not C_DA·K back-computed from β_t."""
    sol = solve(load(THREE_STAGE))
    plan = plan_from_solution(sol)
    assert plan.cda_in2 == sol.inputs.cda_in2 and plan.sigma == sol.inputs.sigma
    for burn, st in zip(plan.burns, sol.stages, strict=True):
        assert burn.beta_t == st.beta_t and burn.a == st.a
        assert burn.gain_ft == st.altitude_gain_ft
        assert burn.burnout_velocity_fps == st.burnout_velocity_fps
    assert plan.beta_c == sol.results.beta_c
    free = plan_from_solution(sol, drag_free=True)
    assert free.cda_in2 == 0.0 and math.isinf(free.beta_c)
    assert all(math.isinf(b.beta_t) for b in free.burns)


# ------------------------------------------------------------------ the numerical models


def _model_csv(capsys, *args):
    """The CSV of ``tr10tui profile ARGS --csv``: its first line, and the rows after it."""
    assert main(["profile", *map(str, args), "--csv"]) == 0
    out = capsys.readouterr()
    first, rest = out.out.split("\n", 1)
    return first, _rows(rest), out.err


def test_model_atmosphere_names_itself_and_keeps_the_header(capsys):
    from tr10tui.studies.ledger import ledger

    first, c, err = _model_csv(capsys, SAMPLE, "--model", "atmosphere")
    assert first == "# model: atmosphere" and not err  # _rows: the header follows unchanged
    full = ledger(solve(load(SAMPLE))).row("atmosphere")
    i = int(np.argmax(c["altitude_ft"]))
    assert c["altitude_ft"][i] == pytest.approx(full.apogee_ft, rel=1e-9)  # 10 digits
    assert c["velocity_fps"][i] == 0.0 and c["phase"][i] == "coast"
    order = np.array([("thrust", "coast", "descent").index(p) for p in c["phase"]])
    assert np.all(np.diff(order) >= 0) and np.all(np.diff(c["t_s"]) > 0)
    # the curve's burnout (Estes_A8.eng ends at 0.73 s) and the A8-3's ejection 3 s later
    assert np.min(np.abs(c["t_s"] - 0.73)) < 1e-9 and np.min(np.abs(c["t_s"] - 3.73)) < 1e-9
    assert c["acceleration_g"][0] == 0.0  # held on the pad until the thrust passes the weight


def test_model_closed_is_the_default_profile(capsys, sample_csv):
    first, c, _ = _model_csv(capsys, SAMPLE, "--model", "closed")
    assert first == "# model: closed"
    for key in CSV_HEADER.split(",")[:-1]:
        assert_allclose(c[key], sample_csv[key], rtol=0, atol=0)


def test_model_curve_is_the_ledgers_thrust_curve_row(capsys):
    from tr10tui.studies.ledger import ledger

    first, c, _ = _model_csv(capsys, TWO_STAGE, "--model", "curve")
    assert first == "# model: curve"
    curve = ledger(solve(load(TWO_STAGE))).row("curve")  # coast in closed form (B1)
    assert c["altitude_ft"].max() == pytest.approx(curve.apogee_ft, rel=1e-7)
    assert (c["phase"] == "descent").any()  # the C6-7 ejects after apogee
    assert np.all(c["velocity_fps"][c["phase"] == "descent"] < 0)


def test_the_atmosphere_profile_against_an_independent_integration():
    """Rows between the flight's steps, against scipy's dense output of the same flight
    (measured: altitude and velocity within 2e-8 ft and ft/s, acceleration 3e-6 relative)."""
    from scipy.integrate import solve_ivp

    from tr10tui.catalog.library import find_library_motor
    from tr10tui.physics.atmosphere import Atmosphere

    sol = solve(load(SAMPLE))
    profile = profile_of(sol, 0.01, model="atmosphere")
    a8 = find_library_motor("A8-3", "Estes").curve()  # the data, as the ledger finds it
    w0, wp = 0.43 + a8.weight_oz, a8.propellant_oz
    t = np.r_[0.0, a8.times_s]
    f = np.r_[0.0, a8.thrusts_oz]
    impulse = np.r_[0.0, np.cumsum(np.diff(t) * (f[1:] + f[:-1]) / 2)]
    air = Atmosphere(0.0)
    k = 0.33 / C

    def rhs(time, y):
        j = min(np.searchsorted(t, min(time, t[-1]), side="right") - 1, len(t) - 2)
        q = min(time, t[-1]) - t[j]
        slope = (f[j + 1] - f[j]) / (t[j + 1] - t[j])
        thrust = f[j] + slope * q if time < t[-1] else 0.0
        weight = w0 - wp * (impulse[j] + f[j] * q + slope * q * q / 2) / impulse[-1]
        drag = k * air.density_ratio(y[0]) * y[1] * abs(y[1])
        a = G * ((thrust - drag) / weight - 1.0)
        return [y[1], 0.0 if (y[0] <= 0 and y[1] <= 0 and a < 0) else a]

    y, pieces = [0.0, 0.0], []
    for t0, t1 in [*zip(t[:-1], t[1:], strict=True), (t[-1], profile.t_s[-1])]:
        if t1 > t0:
            run = solve_ivp(rhs, (t0, t1), y, rtol=1e-11, atol=1e-11, dense_output=True)
            pieces.append((t0, t1, run.sol))
            y = run.y[:, -1]
    for i in np.linspace(1, len(profile) - 2, 23).astype(int):
        when = profile.t_s[i]
        s, v = next(p for p in pieces if p[0] <= when <= p[1])[2](when)
        assert profile.altitude_ft[i] == pytest.approx(s, abs=1e-6), when
        assert profile.velocity_fps[i] == pytest.approx(v, abs=1e-6), when
        assert profile.drag_oz[i] == pytest.approx(k * air.density_ratio(s) * v * v, abs=1e-8)
        # the weight between two steps is interpolated linearly (it is quadratic in t): 1e-5
        assert profile.acceleration_g[i] == pytest.approx(rhs(when, [s, v])[1] / G, rel=1e-5,
                                                          abs=1e-9)


@pytest.mark.parametrize(("args", "words"), [
    (("worksheets/astron-streak.toml", "--model", "curve", "--csv"), "A5-4"),
    (("worksheets/sample-problem.toml", "--model", "atmosphere", "--drag-free", "--csv"),
     "drag-free"),
    (("worksheets/sample-problem.toml", "--model", "atmosphere", "--tui"), "--tui"),
])
def test_a_model_that_cannot_be_drawn_is_refused_in_one_line(args, words, capsys):
    assert main(["profile", str(ROOT / args[0]), *args[1:]]) == 2
    out = capsys.readouterr()
    assert out.out == "" and out.err.count("\n") == 1 and words in out.err


def test_an_unknown_model_is_a_usage_mistake(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["profile", str(SAMPLE), "--model", "air"])
    assert caught.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "invalid choice: 'air'" in err


def test_drawing_a_model_beside_the_closed_form(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")
    assert main(["profile", str(SAMPLE), "--model", "atmosphere"]) == 0
    out = capsys.readouterr().out
    assert "(measured curve, standard atmosphere)" in out
    assert "TR-10's closed form: apogee 550 ft" in out
    assert max(len(line) for line in out.splitlines()) <= 80


# ------------------------------------------------------------------ a measured flight (--flight N)
#
# The log is flown by the independent integrator of tests/helpers/flight_traces.py (scipy on the
# library's B6-4 curve and its masses, the ISA above a sea-level site) at a KNOWN C_D of 0.5,
# sampled at 20 Hz with 0.5 ft of noise and rounded to whole feet, and recorded with
# ``flights --add``.  The worksheet predicts with C_D 0.75 on the report's B6 figures.
# What the test expects it reads from the CSV itself: the pad's level (the mean before
# ignition), the first passage of 30 ft (the alignment height: 30 ft > 10σ, and under half
# the B6's burnout altitude), the apogee (the highest sample refined by a cubic through the
# samples within 0.8 s of it); the prediction is the closed forms written out above.

FLOWN_CD = 0.5
#: The printed differences lie within this of the test's [ft], [s]: the log's apogee as
#: analysed and as read here differ by up to 0.32 ft and 0.074 s over twelve seeds (near
#: the top the rocket moves 0.09 ft in 0.075 s, well under the noise and the rounding).
READ_FT, READ_S = 1.0, 0.1


def _b6_sheet(folder, name="rocket.toml", cd=0.75):
    from tests.helpers.study import write_worksheet

    return write_worksheet(folder, name=name, tube="BT-20", empty=1.0, cd=cd,
                           stages=(("B6-4", 1, None),))


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    """(worksheet with the flight recorded, the log, the true flight)."""
    import contextlib

    from tests.helpers.flight_traces import Trajectory, write_log
    from tr10tui.catalog.library import find_library_motor

    folder = tmp_path_factory.mktemp("logged")
    curve = find_library_motor("B6-4").curve()  # the published curve and masses: inputs
    area = math.pi * 0.736**2 / 4.0
    flight = Trajectory(np.array(curve.times_s), np.array(curve.thrusts_oz),
                        1.0 + curve.weight_oz, curve.propellant_oz, FLOWN_CD * area,
                        curve.burn_s + 8.0)  # a late ejection: the log's apogee is a coast's
    (folder / "logs").mkdir()
    log = folder / "logs" / "flight.csv"
    write_log(log, flight, seed=2, noise_ft=0.5)
    path = _b6_sheet(folder)
    same = _b6_sheet(folder, "same.toml", cd=FLOWN_CD)
    with contextlib.redirect_stdout(io.StringIO()):
        for sheet in (path, same):
            assert main(["flights", str(sheet), "--add", str(log)]) == 0
    return path, log, flight, same


def _read_log(log):
    """The CSV's own columns: (t [s], altitude less the pad's level [ft])."""
    rows = np.loadtxt(log, delimiter=",", skiprows=1)
    t, h = rows[:, 0], rows[:, 1]
    return t, h - h[t < 0.95].mean()  # ignition is 1 to 1.05 s into the log


def _apogee_of(t, h):
    """The highest sample, refined by a cubic through the samples within 0.8 s of it."""
    i = int(np.argmax(h))
    near = np.abs(t - t[i]) <= 0.8
    fit = np.polyfit(t[near] - t[i], h[near], 3)
    grid = np.linspace(-0.8, 0.8, 16001)
    j = int(np.argmax(np.polyval(fit, grid)))
    return float(np.polyval(fit, grid[j])), float(t[i] + grid[j])


def _closed_b6(cd=0.75):
    """The worksheet's closed forms: (apogee [ft], time to it [s], b0, a) for the report's B6."""
    b6 = get_motor("B6")
    cda = cd * math.pi * 0.736**2 / 4.0
    w = 1.0 + b6.weight_oz
    beta_t, beta_c = (w - b6.propellant_oz / 2) / cda, (w - b6.propellant_oz) / cda
    a = b6.thrust_oz / (w - b6.propellant_oz / 2) - 1.0
    s_b, v_b = a1_a2(beta_t, a, b6.burn_s)
    s_c, t_c = b1_b2(beta_c, v_b)
    return s_b + s_c, b6.burn_s + t_c, C * beta_t, a


def _said(out, pattern):
    """The numbers ``pattern`` finds in the printed words (wrapped lines joined again)."""
    import re

    found = re.search(pattern, " ".join(out.split()))
    assert found, (pattern, out)
    return [float(x) for x in found.groups()]


def test_the_flight_over_the_prediction_and_its_differences(logged, capsys, monkeypatch):
    path, log, flight, _ = logged
    monkeypatch.setenv("COLUMNS", "100")
    monkeypatch.setenv("LINES", "40")
    assert main(["profile", str(path), "--flight", "1"]) == 0
    out = capsys.readouterr().out
    t, h = _read_log(log)
    top, t_top = _apogee_of(t, h)
    assert top == pytest.approx(flight.apogee()[0], abs=0.5)  # the reading, against the truth
    k = int(np.argmax(h >= 30.0))
    crossing = t[k - 1] + (30.0 - h[k - 1]) * (t[k] - t[k - 1]) / (h[k] - h[k - 1])
    apogee, to_apogee, b0, a = _closed_b6()
    rise = math.acosh(math.exp(G * 30.0 / b0)) / (G * math.sqrt(a / b0))  # (A1) for t
    measured_s = t_top - (crossing - rise)  # from the prediction's lift-off, placed on the log
    d_ft, pct = _said(out, r"apogee: predicted \d+ ft, measured \d+ ft: prediction − measurement "
                           r"([+-]\d+\.\d) ft \(([+-]\d+\.\d) %\)")
    assert d_ft == pytest.approx(apogee - top, abs=READ_FT)
    assert pct == pytest.approx(100 * (apogee - top) / top, abs=0.15)
    (d_s,) = _said(out, r"time to apogee: predicted [\d.]+ s, measured [\d.]+ s: prediction − "
                        r"measurement ([+-]\d+\.\d\d) s")
    assert d_s == pytest.approx(to_apogee - measured_s, abs=READ_S)
    assert f"apogee: predicted {apogee:.0f} ft" in out
    assert "where both pass 30 ft" in out
    assert "flight 1: no ejection time (the log marks none" in out  # unmarked, no spike


def test_the_flown_flight_predicted_again_differs_by_the_reading_alone(logged, capsys):
    """The worksheet at the log's own C_D, flown by the fullest model (the curve through the
    standard atmosphere, the same physics as the integrator that made the log): the
    differences are zero within what the log can tell."""
    *_, same = logged
    assert main(["profile", str(same), "--flight", "1", "--model", "atmosphere"]) == 0
    out = capsys.readouterr().out
    d_ft, _ = _said(out, r"prediction − measurement ([+-]\d+\.\d) ft \(([+-]\d+\.\d) %\)")
    (d_s,) = _said(out, r"prediction − measurement ([+-]\d+\.\d\d) s")
    assert abs(d_ft) <= READ_FT and abs(d_s) <= READ_S


def test_the_csv_gains_the_measured_column(logged, capsys):
    path, log, _, _ = logged
    assert main(["profile", str(path), "--csv"]) == 0
    plain = capsys.readouterr().out.splitlines()
    assert main(["profile", str(path), "--csv", "--flight", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "# model: closed"
    assert lines[1].startswith("# flight 1: log logs/flight.csv: apogee: predicted ")
    assert lines[2] == CSV_HEADER + ",measured_altitude_ft" and plain[0] == CSV_HEADER
    rows = lines[3:]
    assert len(rows) == len(plain) - 1
    t, h = _read_log(log)
    k = int(np.argmax(h >= 30.0))
    crossing = t[k - 1] + (30.0 - h[k - 1]) * (t[k] - t[k - 1]) / (h[k] - h[k - 1])
    _, _, b0, a = _closed_b6()
    clock = crossing - math.acosh(math.exp(G * 30.0 / b0)) / (G * math.sqrt(a / b0))
    measured = []
    for row, before in zip(rows, plain[1:], strict=True):
        head, cell = row.rsplit(",", 1)
        assert head == before  # the profile's own columns, unchanged
        measured.append(float(cell))
    times = np.array([float(r.split(",")[0]) for r in rows])
    # The log's samples at the row's time on the log's clock; the clock agrees to a few ms
    # (the timing of 30 ft is σ/V), which at the boost's 300 ft/s is about a foot.
    assert_allclose(measured, np.interp(times + clock, t, h), atol=1.5)


def test_the_piped_drawing_marks_the_measured_trace_without_colour(logged, capsys, monkeypatch):
    from tr10tui.plots.profile import MEASURED_MARKER

    path, *_ = logged
    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")
    assert main(["profile", str(path)]) == 0
    assert MEASURED_MARKER not in capsys.readouterr().out  # the profile alone draws none
    assert main(["profile", str(path), "--flight", "1"]) == 0
    out = capsys.readouterr().out
    assert "\x1b[" not in out
    plot, words = out.split("Flight profile:")
    assert plot.count(MEASURED_MARKER) >= 10  # the trace, resampled, in its own marker
    assert f"{MEASURED_MARKER} measured: flight 1, log logs/flight.csv" in " ".join(words.split())
    assert max(len(line) for line in out.splitlines()) <= 80


def test_a_typed_flight_is_its_apogee_point(tmp_path, capsys, monkeypatch):
    from tr10tui.plots.profile import MEASURED_MARKER

    path = _b6_sheet(tmp_path)
    path.write_text(path.read_text(encoding="utf-8") + "\n[[flights]]\napogee_ft = 700.0\n"
                    "time_s = 6.0\nejection_time_s = 4.9\n", encoding="utf-8")
    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")
    assert main(["profile", str(path), "--flight", "1"]) == 0
    out = capsys.readouterr().out
    apogee, to_apogee, _, _ = _closed_b6()
    d_ft, pct = _said(out, r"prediction − measurement ([+-]\d+\.\d) ft \(([+-]\d+\.\d) %\)")
    (d_s,) = _said(out, r"prediction − measurement ([+-]\d+\.\d\d) s")
    assert d_ft == pytest.approx(apogee - 700.0, abs=0.05)
    assert pct == pytest.approx(100 * (apogee - 700.0) / 700.0, abs=0.05)
    assert d_s == pytest.approx(to_apogee - 6.0, abs=0.005)
    assert "flight 1: ejection 1.10 s before the measured apogee (the recorded apogee 700 ft at " \
           "6.00 s)" in " ".join(out.split())
    assert out.split("Flight profile:")[0].count(MEASURED_MARKER) == 1


@pytest.mark.parametrize(("flights", "args", "words"), [
    ("", ["--flight", "1"], r"keeps no [[flights]]"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--flight", "2"], "no flight 2: the worksheet keeps 1"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--flight", "0"], "no flight 0"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--flight", "1", "--csv"], "has no log"),
    ('[[flights]]\napogee_ft = 700.0\nlog = "gone.csv"\n', ["--flight", "1"],
     "gone.csv: no such file"),
    ('[[flights]]\napogee_ft = 700.0\nlog = "bad.csv"\n', ["--flight", "1"], "bad.csv, line 3"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--flight", "1", "--tui"], "leave out --tui"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--flight", "1", "--csv", "--drag-free"],
     "leave out --drag-free"),
    ("[[flights]]\napogee_ft = 700.0\n", ["--units", "m"], "--units goes with --flight"),
])
def test_flight_refusals_name_the_file(tmp_path, capsys, flights, args, words):
    path = _b6_sheet(tmp_path)
    path.write_text(path.read_text(encoding="utf-8") + "\n" + flights, encoding="utf-8")
    (tmp_path / "bad.csv").write_text("time_s,altitude_ft\n0.0,0\n0.05,x\n", encoding="utf-8")
    assert main(["profile", str(path), *args]) == 2
    out = capsys.readouterr()
    assert out.out == "" and out.err.count("\n") == 1 and "Traceback" not in out.err
    assert words in out.err
    if not words.startswith(("leave out", "--units")):  # those are the command line's own
        assert str(path) in out.err
