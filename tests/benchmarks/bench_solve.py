"""Benchmark of ``worksheet.solve``: ``python tests/benchmarks/bench_solve.py``.

Not collected by the default test run (pyproject's addopts ignore
tests/benchmarks).  Prints times and ratios; asserts nothing.

For each worksheet, interleaved rounds of ``--solves`` calls each time:

* ``solve``: :func:`tr10tui.worksheet.solve` on the loaded worksheet (checks,
  the flight through ``physics.stack.fly_stack``, the verdict, the warnings and
  the flier's checks; the steps' words are written when first read);
* ``solve+steps``: the same, then every step's words read (``sol.steps``): what
  the work area pays when it shows every step (not part of the goal);
* ``fly_stack``: the stage chainer alone on the checked numbers (its scalar path);
* ``bare``: the same closed forms (A1, A2, C1, C2, B1, B2) written inline in
  :mod:`math`, with no checks, no masks and no words: the floor the solver's
  physics could reach, run in the same process so that machine load hits all of them.

Each figure is the median over the rounds, with the best round beside it: on a
shared machine a round the scheduler interrupts is slow, and short rounds
(``--solves``, 50 by default) are interrupted less often.  The workbook
re-solves on every keystroke; the goal is ``solve`` ≤ 100 µs for the sample
problem (a one-stage worksheet) on these machines (``/work/shared/performance.md
§2`` measured ~190 µs before the scalar path, the README ~270 µs under load before
the words were deferred).  ``--no-numpy-check`` skips the check that solving a
catalogue worksheet imports no numpy.
"""

import argparse
import math
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from tr10tui.physics.stack import StageNumbers, fly_stack  # noqa: E402
from tr10tui.worksheet import load, solve  # noqa: E402

G = 32.174
C = (144.0 / 16.0) / (0.5 * 0.002378)
WORKSHEETS = {  # name: (file, folder of its motor files, changes to the loaded worksheet)
    "sample-problem": (ROOT / "worksheets" / "sample-problem.toml", None, {}),
    "sample-problem, today's motors": (ROOT / "worksheets" / "sample-problem.toml", None,
                                       {"motor_data": "current"}),
    "two-stage": (ROOT / "worksheets" / "two-stage.toml", None, {}),
    "c6-5 (motor file)": (ROOT / "tests" / "data" / "motor_files" / "c6-5.toml",
                          ROOT / "tests" / "data" / "motor_files", {}),
}


def bare(empty, stages, cda, sigma):
    """Apogee of a stack by the textbook closed forms, inline (no checks, no safety)."""
    area = cda * sigma
    carried = [s.count * s.motor_weight_oz + s.airframe_oz for s in stages]
    altitude = velocity = 0.0
    for k, s in enumerate(stages):
        w = empty + sum(carried[k:])
        w_t = w - 0.5 * s.count * s.propellant_oz
        b0 = C * w_t / area
        a = s.count * s.thrust_oz / w_t - 1.0
        x = G * s.burn_s * math.sqrt(a / b0)
        r = velocity / math.sqrt(a * b0)
        altitude += b0 / G * math.log(math.cosh(x) + r * math.sinh(x))  # (A1)/(C1)
        th = math.tanh(x)
        velocity = math.sqrt(a * b0) * (r + th) / (1.0 + r * th)  # (A2)/(C2)
    top = stages[-1]
    b0c = C * (empty + carried[-1] - top.count * top.propellant_oz) / area
    s_c = b0c / (2.0 * G) * math.log1p(velocity * velocity / b0c)  # (B1)
    t_c = math.sqrt(b0c) / G * math.atan(velocity / math.sqrt(b0c))  # (B2)
    return altitude + s_c, t_c


def per_call(fn, solves):
    t0 = time.perf_counter()
    for _ in range(solves):
        fn()
    return (time.perf_counter() - t0) / solves


def bench(name, path, base, changes, rounds, solves):
    ws = load(path)
    if changes:
        ws = ws.copy(**changes)
    sol = solve(ws, base_dir=base)
    assert sol.ok, sol.problems
    i = sol.inputs
    stages = [StageNumbers(s.count, s.motor.weight_oz, s.motor.propellant_oz, s.motor.thrust_oz,
                           s.motor.burn_s, s.airframe_oz) for s in i.stages]
    apogee, _ = bare(i.empty_weight_oz, stages, i.cda_in2, i.sigma)
    agree = abs(apogee / sol.results.apogee_ft - 1.0)
    calls = {
        "solve": lambda: solve(ws, base_dir=base),
        "solve+steps": lambda: solve(ws, base_dir=base).steps,
        "fly_stack": lambda: fly_stack(i.empty_weight_oz, stages, i.cda_in2, i.sigma),
        "bare": lambda: bare(i.empty_weight_oz, stages, i.cda_in2, i.sigma),
    }
    times = {k: [] for k in calls}
    for fn in calls.values():
        per_call(fn, solves // 10 or 1)  # warm up
    for _ in range(rounds):  # interleaved
        for key, fn in calls.items():
            times[key].append(per_call(fn, solves))
    med = {k: statistics.median(v) for k, v in times.items()}
    best = {k: min(v) for k, v in times.items()}
    print(f"{name}: apogee {sol.results.apogee_ft:.1f} ft (bare form agrees to {agree:.0e})")
    for key in calls:
        print(f"  {key:12s} median {med[key] * 1e6:8.1f} µs   best {best[key] * 1e6:8.1f} µs")
    print(f"  ratio solve/bare      {med['solve'] / med['bare']:8.1f}")
    print(f"  ratio fly_stack/bare  {med['fly_stack'] / med['bare']:8.1f}")
    print(f"  ratio solve/fly_stack {med['solve'] / med['fly_stack']:8.1f}   "
          f"(solve ≤ 100 µs: {'yes' if med['solve'] <= 100e-6 else 'no'})")


def numpy_free() -> bool:
    code = ("import sys; from tr10tui.worksheet import load, solve; "
            f"solve(load({str(ROOT / 'worksheets' / 'sample-problem.toml')!r})); "
            "sys.exit(int('numpy' in sys.modules))")
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT).returncode == 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rounds", type=int, default=41)
    p.add_argument("--solves", type=int, default=50)
    p.add_argument("--no-numpy-check", action="store_true")
    opts = p.parse_args(argv)
    print(f"median of {opts.rounds} interleaved rounds of {opts.solves} calls")
    for name, (path, base, changes) in WORKSHEETS.items():
        bench(name, path, base, changes, opts.rounds, opts.solves)
    if not opts.no_numpy_check:
        print("solving a catalogue worksheet imports numpy:", "no" if numpy_free() else "YES")


if __name__ == "__main__":
    main()
