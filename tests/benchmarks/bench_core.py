"""Benchmark of the closed-form core: ``python tests/benchmarks/bench_core.py``.

Not collected by the default test run (pyproject's addopts ignore
tests/benchmarks).  Prints ratios only; asserts nothing.

1. tr10tui.physics ``burnout`` + ``coast`` on 10^6 random rockets against the
   bare numpy expression of the same formulas (A1, A2, B1, B2) in the same
   process, interleaved repeats, median of the runs, ratio core/bare.  The goal
   is a ratio within 1.5: the core's safety (series near drag-free, no cosh
   overflow, input checks) should cost little.
2. scipy's ``solve_ivp`` (RK45, rtol 1e-10) on a sample of single rockets
   against the core called on the same single rocket: per-rocket time ratio
   solve_ivp/core (and against the core's per-rocket share of a vectorized call).

Options: ``--n`` rockets (default 1e6), ``--repeats`` (default 9),
``--ivp`` rockets for solve_ivp (default 200), ``--seed``.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from tr10tui.physics import burnout, coast  # noqa: E402

G = 32.174
C = (144.0 / 16.0) / (0.5 * 0.002378)


def random_rockets(n, rng):
    """Model rockets: β_t 0.3–20 oz/in² (log-uniform), a 1–40 g, t_b 0.1–3 s, β_c ≈ 0.8–0.98 β_t."""
    beta_t = np.exp(rng.uniform(np.log(0.3), np.log(20.0), n))
    a = np.exp(rng.uniform(np.log(1.0), np.log(40.0), n))
    t_b = rng.uniform(0.1, 3.0, n)
    beta_c = beta_t * rng.uniform(0.8, 0.98, n)
    return beta_t, a, t_b, beta_c


def core(beta_t, a, t_b, beta_c):
    s_b, v_b = burnout(beta_t, a, t_b)
    s_c, t_c = coast(beta_c, v_b)
    return s_b, v_b, s_c, t_c


def bare(beta_t, a, t_b, beta_c):
    b0 = C * beta_t
    x = G * t_b * np.sqrt(a / b0)
    s_b = b0 / G * np.log(np.cosh(x))
    v_b = np.sqrt(a * b0) * np.tanh(x)
    b0c = C * beta_c
    s_c = b0c / (2.0 * G) * np.log1p(v_b * v_b / b0c)
    rb0c = np.sqrt(b0c)
    t_c = rb0c / G * np.arctan(v_b / rb0c)
    return s_b, v_b, s_c, t_c


def _time(fn, args):
    t0 = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t0


def bench_vectorized(n, repeats, rng):
    args = random_rockets(n, rng)
    # Same answers first (the bare form is fine for these realistic rockets).
    for name, got, want in zip(("S_B", "V_B", "S_C", "t_c"), core(*args), bare(*args), strict=True):
        worst = float(np.max(np.abs(got - want) / np.abs(want)))
        print(f"  agreement {name}: max relative difference {worst:.1e}")
    core(*args), bare(*args)  # warm up
    t_core, t_bare = [], []
    for _ in range(repeats):  # interleaved, so drifts in machine speed hit both
        t_core.append(_time(core, args))
        t_bare.append(_time(bare, args))
    mc, mb = statistics.median(t_core), statistics.median(t_bare)
    print(f"  core burnout+coast : median {mc * 1e3:8.1f} ms  ({mc / n * 1e9:6.1f} ns/rocket)")
    print(f"  bare numpy formulas: median {mb * 1e3:8.1f} ms  ({mb / n * 1e9:6.1f} ns/rocket)")
    print(f"  ratio core/bare    : {mc / mb:.2f}   (goal <= 1.5)")
    return mc / n


def _ivp_one(beta_t, a, t_b, beta_c):
    from scipy.integrate import solve_ivp

    b0, b0c = C * beta_t, C * beta_c

    def thrust(_t, y):
        return [y[1], G * a - G * y[1] * abs(y[1]) / b0]

    def climb(_t, y):
        return [y[1], -G - G * y[1] * abs(y[1]) / b0c]

    def apogee(_t, y):
        return y[1]

    apogee.terminal = True
    apogee.direction = -1
    up = solve_ivp(thrust, (0.0, t_b), [0.0, 0.0], rtol=1e-10, atol=1e-10)
    s_b, v_b = up.y[0, -1], up.y[1, -1]
    top = solve_ivp(climb, (0.0, 1e3), [0.0, v_b], rtol=1e-10, atol=1e-10, events=apogee)
    return s_b, v_b, top.y_events[0][0][0], top.t_events[0][0]


def bench_solve_ivp(m, rng, core_vector_per_rocket):
    beta_t, a, t_b, beta_c = random_rockets(m, rng)
    rows = list(zip(beta_t.tolist(), a.tolist(), t_b.tolist(), beta_c.tolist(), strict=True))
    t0 = time.perf_counter()
    ivp = [_ivp_one(*r) for r in rows]
    t_ivp = (time.perf_counter() - t0) / m
    core(*rows[0])  # warm up
    t0 = time.perf_counter()
    mine = [core(*r) for r in rows]
    t_core = (time.perf_counter() - t0) / m
    worst = max(abs(x / y - 1.0) for p, q in zip(ivp, mine, strict=True) for x, y in zip(p, q, strict=True))
    print(f"  solve_ivp (RK45, rtol 1e-10): {t_ivp * 1e3:8.3f} ms/rocket  "
          f"(max relative difference from the core {worst:.1e})")
    print(f"  core, one rocket per call   : {t_core * 1e6:8.1f} µs/rocket")
    print(f"  ratio solve_ivp/core (scalar calls)   : {t_ivp / t_core:10.0f}")
    print(f"  ratio solve_ivp/core (vectorized share): {t_ivp / core_vector_per_rocket:10.0f}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=1_000_000)
    p.add_argument("--repeats", type=int, default=9)
    p.add_argument("--ivp", type=int, default=200)
    p.add_argument("--seed", type=int, default=20240610)
    opts = p.parse_args(argv)
    rng = np.random.default_rng(opts.seed)
    print(f"numpy {np.__version__}, {opts.n:,} rockets, median of {opts.repeats} interleaved runs")
    per_rocket = bench_vectorized(opts.n, opts.repeats, rng)
    print(f"solve_ivp on {opts.ivp} single rockets")
    bench_solve_ivp(opts.ivp, rng, per_rocket)


if __name__ == "__main__":
    main()
