"""Benchmarks of the workbook (not timed tests; not collected by default).

Run:  python tests/benchmarks/bench_app.py [--runs N]
  or: pytest tests/benchmarks/bench_app.py -s -o addopts=""   (pyproject ignores tests/benchmarks)

1. Cold start to the first complete frame, as a ratio against a bare Textual
   app that shows one Static, measured in the same run: each start is a fresh
   interpreter (imports included), headless, exiting right after the first
   refresh; bare and workbook starts alternate and the medians are compared.
   Goal: ratio ≤ 1.5.
2. Keystroke to updated apogee, in a pilot run (App.run_test): a Key event is
   posted to the app as the terminal driver posts it, for a key in the
   empty-weight field; timed until the summary holds the new apogee, and until
   the first frame with it is displayed (Textual paints at most 60 frames a
   second).  pilot.press() is timed too, but it waits for the app to go idle
   after each key, so it measures the pilot more than the app.  Goal: a median
   under 16 ms.
"""

import asyncio
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

_BARE = """
import time
t0 = time.perf_counter()
from textual.app import App
from textual.widgets import Static

class Bare(App):
    def compose(self):
        yield Static("Hello")

    def on_mount(self):
        self.call_after_refresh(self.exit)

Bare().run(headless=True, size=(100, 30))
print(time.perf_counter() - t0)
"""

_WORKBOOK = """
import time
t0 = time.perf_counter()
from tr10tui.app import make_app

app = make_app()
cls = type(app)
first_mount = cls.on_mount

def on_mount(self):
    first_mount(self)

    def first_frame():
        self.shown = str(self.query_one("#summary-numbers").render())
        self.exit()

    self.call_after_refresh(first_frame)

cls.on_mount = on_mount
app.run(headless=True, size=(100, 30))
assert "Apogee 550 ft" in app.shown, app.shown
print(time.perf_counter() - t0)
"""


def _start(code: str) -> float:
    """Wall time of a fresh interpreter running ``code`` (process start to exit) [s]."""
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                         timeout=60)
    if out.returncode:
        raise RuntimeError(out.stderr)
    wall = time.perf_counter() - t0
    float(out.stdout.strip().splitlines()[-1])  # the script ran to its end
    return wall


def cold_start(runs: int = 7) -> dict:
    bare, workbook = [], []
    _start(_BARE), _start(_WORKBOOK)  # warm the file cache and .pyc files
    for _ in range(runs):
        bare.append(_start(_BARE))
        workbook.append(_start(_WORKBOOK))
    b, w = statistics.median(bare), statistics.median(workbook)
    return {"bare_s": b, "workbook_s": w, "ratio": w / b, "runs": runs}


async def _keystrokes(presses: int) -> tuple[list[float], list[float], list[float]]:
    """(key → summary updated, key → frame with it displayed, pilot.press round trip) [s]."""
    from textual import events

    from tr10tui.app import make_app

    app = make_app()
    to_dom, to_frame, round_trip = [], [], []
    async with app.run_test(size=(100, 30)) as pilot:
        await pilot.pause()
        entry = app.query_one("#empty-weight")
        entry.focus()
        entry.value = "0.4"  # then "0.45", "0.4", ...: each press moves the apogee
        entry.action_end()
        await pilot.pause()
        shown = app.query_one("#summary-numbers")
        frames = []
        display = app._display

        def timed_display(screen, renderable):
            frames.append(time.perf_counter())
            return display(screen, renderable)

        app._display = timed_display
        for i in range(presses):
            before = str(shown.render())
            key, char = ("5", "5") if i % 2 == 0 else ("backspace", None)
            frames.clear()
            t0 = time.perf_counter()
            app.post_message(events.Key(key, char))  # as the terminal driver does
            while str(shown.render()) == before:
                if time.perf_counter() - t0 > 5:
                    raise RuntimeError("the apogee did not change")
                await asyncio.sleep(0)
            t_dom = time.perf_counter()
            while not [f for f in frames if f >= t_dom]:
                await asyncio.sleep(0.0005)
            to_dom.append(t_dom - t0)
            to_frame.append(min(f for f in frames if f >= t_dom) - t0)
            await pilot.pause()
        for i in range(presses // 2):
            before = str(shown.render())
            t0 = time.perf_counter()
            await pilot.press("5" if i % 2 == 0 else "backspace")
            round_trip.append(time.perf_counter() - t0)
            assert str(shown.render()) != before
    return to_dom, to_frame, round_trip


def _stats(times: list[float]) -> dict:
    ms = sorted(t * 1000 for t in times)
    return {"median_ms": statistics.median(ms), "p90_ms": ms[max(0, int(0.9 * len(ms)) - 1)],
            "max_ms": ms[-1], "n": len(ms)}


def keystroke(presses: int = 60) -> dict:
    to_dom, to_frame, round_trip = asyncio.run(_keystrokes(presses))
    return {"dom": _stats(to_dom), "frame": _stats(to_frame), "pilot_press": _stats(round_trip)}


def test_cold_start_ratio():
    result = cold_start()
    print(f"\ncold start: bare {result['bare_s'] * 1000:.0f} ms, workbook "
          f"{result['workbook_s'] * 1000:.0f} ms, ratio {result['ratio']:.2f} (goal ≤ 1.5)")


def _print_keystroke(k: dict) -> None:
    print("keystroke to updated apogee (pilot run, key events posted as the driver does):")
    for name, words in (("dom", "key → summary shows the new apogee"),
                        ("frame", "key → first frame displayed with it"),
                        ("pilot_press", "pilot.press() round trip (includes the pilot's waits)")):
        r = k[name]
        print(f"  {words}: median {r['median_ms']:.1f} ms, p90 {r['p90_ms']:.1f} ms, "
              f"max {r['max_ms']:.1f} ms (n={r['n']})")
    print("  goal: median < 16 ms")


def test_keystroke_to_apogee():
    print()
    _print_keystroke(keystroke())


if __name__ == "__main__":
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 7
    c = cold_start(runs)
    print(f"cold start to first complete frame (median of {c['runs']} fresh interpreters):")
    print(f"  bare Textual app, one Static: {c['bare_s'] * 1000:.0f} ms")
    print(f"  tr10tui workbook:             {c['workbook_s'] * 1000:.0f} ms")
    print(f"  ratio:                        {c['ratio']:.2f}   (goal ≤ 1.5)")
    _print_keystroke(keystroke())
