"""Helpers for the workbook's pilot tests: what the screen says, typing like a person, and
waiting for the app without sleeping.

Textual's ``pilot.pause()`` and ``pilot.press()`` wait for the process to look idle
(20 ms sleeps until the CPU is quiet, twice a key).  :func:`settle` waits for the app
itself instead: until every message is handled, the screen is painted and every
callback waiting for that paint has run.  :func:`running` starts an app and hands
out a :class:`Pilot` whose ``pause`` and ``press`` do that.
"""

import asyncio
import unicodedata
from contextlib import asynccontextmanager

from textual import events
from textual.keys import REPLACED_KEYS, _character_to_key, _get_unicode_name_from_key
from textual.pilot import Pilot as TextualPilot
from textual.widgets import Button, Input

from tests.helpers.paths import ROOT, WORKSHEETS  # noqa: F401 (re-exported)

REPO = ROOT
SIZE = (80, 24)
#: Rounds (one turn of the event loop each) before an app that never settles is an error.
_MAX_ROUNDS = 20_000


def _messages_waiting(app) -> bool:
    """True while a message or a "next" callback waits on the app or a node of a screen."""
    if app.message_queue_size or app._next_callbacks:
        return True
    return any(node.message_queue_size or node._next_callbacks
               for screen in app.screen_stack for node in screen.walk_children(with_self=True))


def _paint_waiting(app) -> bool:
    """True while the screen in front has something to lay out or paint, or callbacks that
    wait for its paint (a screen behind runs its own when it is in front again)."""
    screen = app.screen
    return bool(screen._layout_required or screen._scroll_required or screen._repaint_required
                or screen._dirty_widgets or screen._callbacks)


async def settle(pilot) -> None:
    """Wait until the app has nothing left to do (see the module's notes); no sleeping.

    Messages are handled until none is left and no task is ready to run (only timers
    and tasks waiting for something, such as a worker waiting for a dialog's answer),
    and only then is the screen painted (as Textual's refresh timer gathers a frame's
    changes into one paint); then again, until a round leaves nothing to handle and
    nothing to paint.
    """
    app = pilot.app
    loop = asyncio.get_running_loop()
    for _ in range(_MAX_ROUNDS):
        if app._exit or not app.is_running:  # quitting: nothing more will settle
            return
        await asyncio.sleep(0)  # let every task that can run (message pumps, workers) run
        # Still working: a message waits, or a task is ready to run on.
        if _messages_waiting(app) or loop._ready:
            continue
        if not _paint_waiting(app):
            return
        app.screen._on_timer_update()  # paint now, as the refresh timer would
    raise AssertionError(f"the app did not settle in {_MAX_ROUNDS} rounds")


async def until(pilot, condition, what: str, timeout: float = 5.0) -> None:
    """Settle until ``condition()`` holds, for work the app does on a timer or in a
    worker of its own (the command palette's search); an AssertionError after ``timeout``."""
    loop = asyncio.get_running_loop()
    end = loop.time() + timeout
    while True:
        await settle(pilot)
        if condition():
            return
        if loop.time() > end:
            raise AssertionError(f"waited {timeout} s for {what}")
        await asyncio.sleep(0.01)


def key_event(key: str) -> events.Key:
    """The Key event the terminal driver sends for ``key`` ("a", "enter", "ctrl+s", ".")."""
    if len(key) == 1 and not key.isalnum():
        key = _character_to_key(key)
    try:
        char = unicodedata.lookup(_get_unicode_name_from_key(REPLACED_KEYS.get(key, key)))
    except KeyError:
        char = key if len(key) == 1 else None
    return events.Key(key, char)


class Pilot(TextualPilot):
    """Textual's pilot, with :func:`settle` in place of its idle waits."""

    async def pause(self, delay: float | None = None) -> None:
        """Settle (after sleeping ``delay`` seconds, for something that runs on a timer)."""
        if delay is not None:
            await asyncio.sleep(delay)
        await settle(self)

    async def press(self, *keys: str) -> None:
        """Post each key as the driver does, and settle after each."""
        for key in keys:
            self.app.post_message(key_event(key))
            await settle(self)


@asynccontextmanager
async def running(app, size=SIZE):
    """Run ``app`` headless at ``size`` and yield a settled :class:`Pilot`."""
    async with app.run_test(size=size):
        pilot = Pilot(app)
        await pilot.pause()
        yield pilot


def text(widget) -> str:
    """The plain text a widget shows."""
    rendered = widget.render()
    plain = getattr(rendered, "plain", None)
    return plain if plain is not None else str(rendered)


def shown(app, selector: str) -> str:
    return text(app.query_one(selector))


def step_text(app, number: str) -> str:
    """Everything step ``number`` shows: heading, formula, lines, results, blocked reason."""
    view = app.query_one("#step-" + number.replace(".", "-"))
    parts = [text(view.query_one(".step-text"))]
    if number == "8":
        verdict = view.query_one("#verdict")
        if verdict.display:
            parts.append(text(verdict))
    return "\n".join(parts)


def results(app, number: str) -> str:
    """The results of step ``number`` (or why it is blocked), read off the step's drawn text:
    what follows its heading and worked lines ('' when nothing does)."""
    view = app.query_one("#step-" + number.replace(".", "-"))
    drawn = text(view.query_one(".step-text"))
    before = "\n".join(plain for plain in (getattr(view.shown[name], "plain", view.shown[name])
                                            for name in ("head", "lines")) if plain)
    assert drawn.startswith(before), (drawn, before)
    return drawn[len(before):].lstrip("\n")


def summary(app) -> str:
    return shown(app, "#summary-numbers") + "\n" + shown(app, "#summary-verdict")


def field_of(app, input_id: str):
    return app.query_one("#" + input_id).parent


def field_columns(app, input_id: str) -> tuple[str, str, str]:
    """(label, unit, hint) as the field of ``input_id`` draws them, read back off its text by
    the columns the control stands in (its left margin, itself, its right margin)."""
    field = field_of(app, input_id)
    control = field.control.region
    left = control.x - field.content_region.x
    right = left + control.width + field.control.styles.margin.right
    rows = text(field).splitlines()
    label = " ".join(r[:left].strip() for r in rows if r[:left].strip())
    unit = rows[0][left + control.width:right].strip()
    hint = " ".join(r[right:].strip() for r in rows if r[right:].strip())
    return label, unit, hint


def problem(app, input_id: str) -> str | None:
    """The reason shown beside a field, or None when it is not marked."""
    return field_of(app, input_id).problem


async def type_into(pilot, input_id: str, value: str, *, key_by_key: bool = False) -> None:
    """Focus a field, clear it and type ``value`` key by key, as a person would.

    The keys go in as the terminal driver sends them (Key events to the app), all
    at once as a quick typist's do, then the app settles; ``key_by_key``: the app
    settles after each key.
    """
    app = pilot.app
    entry = app.query_one("#" + input_id, Input)
    entry.focus()  # queued on the app before the keys below, so no pause is needed
    entry.action_end()
    entry.action_delete_left_all()
    for ch in value:
        app.post_message(key_event(ch))
        if key_by_key:
            await settle(pilot)
    await settle(pilot)


async def click(pilot, target) -> None:
    """Scroll ``target`` (a widget or a selector) into view and click it, as the driver sends a
    click: a mouse button down and up at the widget's top left corner (the app makes the Click)."""
    app = pilot.app
    widget = app.screen.query_one(target) if isinstance(target, str) else target
    widget.scroll_visible(animate=False)
    await settle(pilot)
    if isinstance(widget, Button):  # a button just pressed ignores clicks for 0.2 s (its timer)
        await until(pilot, lambda: not widget.has_class("-active"), f"{widget} to be pressable")
    x, y = widget.region.offset
    assert app.get_widget_at(x, y)[0] is widget, f"{widget} is covered at ({x}, {y})"
    for event in (events.MouseDown, events.MouseUp):
        app.post_message(event(None, x, y, 0, 0, 1, False, False, False, screen_x=x, screen_y=y))
    await settle(pilot)
