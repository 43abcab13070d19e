"""Benchmarks of the workbook against a bare Textual app (not tests; not collected by default).

Run:  python tests/benchmarks/bench_app.py [--runs N] [--presses N]

Every figure is a ratio against a bare Textual app measured in the same run, interleaved,
because the machine is shared and absolute times vary by up to 2x from run to run.

1. Cold start to the first complete frame, at 100x30 (one column) and 120x40 (two panes).
   Each start is a fresh interpreter, headless, timed from just before the process is
   spawned to the first frame the app hands its driver (``App._display``) whose whole
   screen reads as the screen the app settles on: nothing still to come, not the footer's
   keys, not an input group, not a scroll bar's thumb.  For the bare app that is its one
   Static.  The child leaves (``os._exit``) once the app has been quiet for a while, so
   interpreter teardown is not counted.  Also reported: the first frame of any kind, and
   the first with step 8 in the DOM.  (Until December 2026 this benchmark took the first
   frame with the summary's apogee as the complete one: it was not, as the footer and the
   inputs below the motors came in later frames.)  The children write and read their
   bytecode under a private ``PYTHONPYCACHEPREFIX`` (warmed by one start of each first), so
   ``PYTHONDONTWRITEBYTECODE=1`` in the environment does not make every start compile the
   sources again, and they see an empty user motor folder.
2. Keystroke to updated apogee, in a pilot run (``App.run_test``): a Key event is posted to
   the app as the terminal driver posts it, for a key in the empty-weight field; timed until
   the summary holds the new apogee ("key → DOM"), and until the first frame with it is handed
   to the driver ("key → frame", what the user sees).  The bare app is one Input whose Changed
   handler updates one Static.  Blocks of presses alternate between the two apps.  Also
   timed: until step 7's result shows the new apogee (the workbook draws the steps after
   the frame with the summary).

Nothing here asserts a time: the numbers are printed for a person to read.
"""

import asyncio
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

# Both children install the same hook on App._display before anything else runs.  Each
# frame the app hands its driver is timed, and the whole screen it leaves is read as text
# (the compositor's full render: what a terminal would show).  Reading it takes a few
# milliseconds, which delay everything after: that time is measured and taken off every
# later timestamp.  Once the app has been quiet for QUIET seconds after SETTLED holds, the
# child prints the start time, the time of the first frame whose screen reads as the last
# frame's (the first complete frame: nothing still to come on screen), the time of the
# first frame where SETTLED held, and the time of the first frame at all.
_HOOK = """
import os, sys, time, asyncio
from textual.app import App

QUIET = 0.4
_display = App._display
_frames = []  # (time, screen text, settled)
_overhead = [0.0]

def _screen_text(app):
    update = app.screen._compositor.render_update(full=True)
    return "\\n".join("".join(seg.text for seg in strip) for strip in update.strips)

def _timed_display(self, screen, renderable):
    _display(self, screen, renderable)
    if renderable is None:
        return
    now = time.time()
    t0 = time.perf_counter()
    _frames.append((now - _overhead[0], _screen_text(self), bool(SETTLED(self))))
    if len(_frames) == 1:
        asyncio.get_running_loop().create_task(_watch(self))
    _overhead[0] += time.perf_counter() - t0

async def _watch(app):
    while True:
        await asyncio.sleep(0.05)
        if _frames and any(f[2] for f in _frames) and time.time() - _overhead[0] - _frames[-1][0] > QUIET:
            break
    last = _frames[-1][1]
    complete = next(t for t, text, _ in _frames if text == last)
    settled = next(t for t, _, s in _frames if s)
    print(complete, settled, _frames[0][0], len(_frames), flush=True)
    os._exit(0)

App._display = _timed_display
"""

_BARE = _HOOK + """
from textual.widgets import Static

def SETTLED(app):
    return bool(app.screen.query("#hello"))

class Bare(App):
    def compose(self):
        yield Static("Hello", id="hello")

Bare().run(headless=True, size=SIZE)
"""

_WORKBOOK = _HOOK + """
from tr10tui.app import make_app

def SETTLED(app):
    return bool(app.screen.query("#verdict"))  # step 8, the last one mounted

make_app().run(headless=True, size=SIZE)
"""

#: The terminal sizes the start is timed at: one column, and two panes.
SIZES = ((100, 30), (120, 40))


def _env(cache: str, motors: str) -> dict:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPYCACHEPREFIX"] = cache
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    env["TR10TUI_MOTOR_DIR"] = motors  # an empty motor folder: the same start everywhere
    return env


def _start(code: str, env: dict, size: tuple[int, int]) -> dict:
    """Spawn → (first complete frame, settled frame, first frame) of a fresh interpreter [s]."""
    t0 = time.time()
    out = subprocess.run([sys.executable, "-c", code.replace("SIZE", repr(size))], cwd=REPO,
                         env=env, capture_output=True, text=True, timeout=60)
    if out.returncode:
        raise RuntimeError(out.stderr)
    complete, settled, first, frames = out.stdout.split()
    return {"complete": float(complete) - t0, "settled": float(settled) - t0,
            "first": float(first) - t0, "frames": int(frames)}


def cold_start(runs: int = 9, size: tuple[int, int] = SIZES[0]) -> dict:
    with (tempfile.TemporaryDirectory(prefix="tr10-bench-pyc-") as cache,
          tempfile.TemporaryDirectory(prefix="tr10-bench-motors-") as motors):
        env = _env(cache, motors)
        _start(_BARE, env, size), _start(_WORKBOOK, env, size)  # write the .pyc files
        bare, workbook = [], []
        for _ in range(runs):
            bare.append(_start(_BARE, env, size))
            workbook.append(_start(_WORKBOOK, env, size))
    b = statistics.median(r["complete"] for r in bare)
    out = {"bare_s": b, "runs": runs, "size": size}
    for key in ("complete", "settled", "first"):
        out[f"workbook_{key}_s"] = w = statistics.median(r[key] for r in workbook)
        out[f"ratio_{key}"] = w / b
    out["ratio_min"] = min(w["complete"] / b_["complete"] for w, b_ in zip(workbook, bare, strict=True))
    return out


class _Frames:
    """Times of the frames an app hands to its driver."""

    def __init__(self, app):
        self.times: list[float] = []
        display = app._display

        def timed(screen, renderable):
            if renderable is not None:
                self.times.append(time.perf_counter())
            return display(screen, renderable)

        app._display = timed

    def after(self, t: float) -> float | None:
        later = [f for f in self.times if f >= t]
        return min(later) if later else None


async def _press_block(app, pilot, entry_id: str, shown_id: str, presses: int,
                       to_dom: list, to_frame: list, to_rest: list, rest_id: str | None) -> None:
    from textual import events

    entry = app.query_one(entry_id)
    entry.focus()
    entry.value = "0.4"  # then "0.45", "0.4", ...: each press changes what is shown
    entry.action_end()
    await pilot.pause()
    shown = app.query_one(shown_id)
    rest = app.query_one(rest_id) if rest_id else None
    frames = _Frames(app)
    for i in range(presses):
        before = str(shown.render())
        rest_before = str(rest.render()) if rest is not None else None
        key, char = ("5", "5") if i % 2 == 0 else ("backspace", None)
        t0 = time.perf_counter()
        app.post_message(events.Key(key, char))  # as the terminal driver does
        t_dom = t_rest = None
        while t_dom is None or (rest is not None and t_rest is None):
            if time.perf_counter() - t0 > 5:
                raise RuntimeError(f"{shown_id} or {rest_id} did not change")
            now = time.perf_counter()
            if t_dom is None and str(shown.render()) != before:
                t_dom = now
            if rest is not None and t_rest is None and str(rest.render()) != rest_before:
                t_rest = now  # the rest of the work area (step 7's apogee)
            await asyncio.sleep(0)
        while frames.after(t_dom) is None:
            if time.perf_counter() - t0 > 5:
                raise RuntimeError("no frame after the change")
            await asyncio.sleep(0.0005)
        to_dom.append(t_dom - t0)
        to_frame.append(frames.after(t_dom) - t0)
        if rest is not None:
            to_rest.append(t_rest - t0)
        await pilot.pause()


def _bare_app():
    from textual.app import App
    from textual.widgets import Input, Static

    class BareKeys(App):
        def compose(self):
            yield Input(id="entry")
            yield Static("", id="echo")

        def on_input_changed(self, event: Input.Changed) -> None:
            self.query_one("#echo", Static).update(f"typed {event.value}")

    return BareKeys()


async def _keystrokes(presses: int, rounds: int) -> dict:
    from tr10tui.app import make_app

    times = {name: ([], [], []) for name in ("bare", "workbook")}
    for _ in range(rounds):
        for name in ("bare", "workbook"):
            app = _bare_app() if name == "bare" else make_app()
            entry, shown, rest = (("#entry", "#echo", None) if name == "bare" else
                                  ("#empty-weight", "#summary-numbers", "#step-7 .step-text"))
            async with app.run_test(size=(100, 30)) as pilot:
                await pilot.pause()
                await _press_block(app, pilot, entry, shown, presses, *times[name], rest)
    return times


def _stats(times: list[float]) -> dict:
    ms = sorted(t * 1000 for t in times)
    return {"median_ms": statistics.median(ms), "p95_ms": ms[max(0, round(0.95 * len(ms)) - 1)],
            "max_ms": ms[-1], "n": len(ms)}


def keystroke(presses: int = 50, rounds: int = 4) -> dict:
    times = asyncio.run(_keystrokes(presses, rounds))
    out = {name: {"dom": _stats(d), "frame": _stats(f)} for name, (d, f, _) in times.items()}
    out["workbook"]["steps"] = _stats(times["workbook"][2])
    for part in ("dom", "frame"):
        for stat in ("median_ms", "p95_ms"):
            out.setdefault("ratio", {})[f"{part}_{stat[:-3]}"] = (
                out["workbook"][part][stat] / out["bare"][part][stat])
    return out


def _print_cold(c: dict) -> None:
    w, h = c["size"]
    print(f"cold start at {w}x{h} (median of {c['runs']} fresh interpreters, alternating):")
    print(f"  bare Textual app, one Static:          {c['bare_s'] * 1000:6.0f} ms")
    print(f"  workbook, first complete frame:        {c['workbook_complete_s'] * 1000:6.0f} ms"
          f"   ratio {c['ratio_complete']:.2f} (min of pairs {c['ratio_min']:.2f})")
    print(f"  workbook, first frame of any kind:     {c['workbook_first_s'] * 1000:6.0f} ms"
          f"   ratio {c['ratio_first']:.2f}")
    print(f"  workbook, step 8 in the DOM:           {c['workbook_settled_s'] * 1000:6.0f} ms"
          f"   ratio {c['ratio_settled']:.2f}")


def _print_keys(k: dict) -> None:
    print("keystroke to updated result (pilot run, Key events posted as the driver does):")
    for part, words in (("dom", "key → DOM  "), ("frame", "key → frame")):
        b, w = k["bare"][part], k["workbook"][part]
        print(f"  {words}: workbook median {w['median_ms']:5.1f} ms, p95 {w['p95_ms']:5.1f} ms;"
              f" bare median {b['median_ms']:5.1f} ms, p95 {b['p95_ms']:5.1f} ms;"
              f" ratio {k['ratio'][part + '_median']:.2f} (p95 {k['ratio'][part + '_p95']:.2f})"
              f"  n={w['n']}")
    r = k["workbook"]["steps"]
    print(f"  key → DOM of step 7 (the workbook's steps below the summary): median "
          f"{r['median_ms']:5.1f} ms, p95 {r['p95_ms']:5.1f} ms")


def test_cold_start_ratio():
    print()
    _print_cold(cold_start())


def test_keystroke_to_apogee():
    print()
    _print_keys(keystroke())


if __name__ == "__main__":
    def _arg(name: str, default: int) -> int:
        return int(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default

    if "--keys-only" not in sys.argv:
        for size in SIZES:
            _print_cold(cold_start(_arg("--runs", 9), size))
    if "--cold-only" not in sys.argv:
        _print_keys(keystroke(_arg("--presses", 50), _arg("--rounds", 4)))
