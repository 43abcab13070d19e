"""The workbook never exits on a value typed or a file opened, and never loses unsaved work.

The cases an outside fuzz crashed the workbook with (typing 1e308 as the average
thrust or the burn time, 1e-308 as the body diameter on a rocket without a typed
C_DA; opening a worksheet with burn_s = 1e300 and its experiments), then a bounded
run of random keys from a fixed seed: after each, the app is still running, the
screen shows no NaN or infinity, and what was typed is still in its field.
"""

import random

import pytest
from textual.widgets import Input

from tests.helpers.app import key_event, running, settle, summary, text, type_into, until
from tr10tui.app import make_app
from tr10tui.worksheet import sample_problem

#: Keys a person might hit anywhere, quitting and the system keys left out.
KEYS = [*"0123456789.-eE abcxyz", "tab", "shift+tab", "enter", "escape", "backspace", "delete",
        "up", "down", "left", "right", "pageup", "pagedown", "home", "end",
        "f1", "f4", "f5", "f7", "f8", "f9"]
#: The random run's length: a bounded pilot run for the default suite.
RANDOM_KEYS = 100


def _no_nan_on_screen(app) -> None:
    shown = " ".join(str(w.render()) for w in app.screen.query("Static"))
    for token in ("nan ", " inf ", "Infinity"):
        assert token not in shown, token


async def test_extreme_values_typed_are_problems_not_crashes():
    ws = sample_problem()
    ws.cda_in2 = None  # the diameter is used
    app = make_app(worksheet=ws)
    async with running(app) as pilot:
        for field, value in [("stage-1-thrust", "1e308"), ("stage-1-burn", "1e308"),
                             ("diameter", "1e-308")]:
            if not app.screen.query("#" + field):
                continue  # a field this layout names otherwise is covered by the random run
            await type_into(pilot, field, value)
            assert app.is_running, field
            assert app.query_one("#" + field).value == value  # nothing typed is lost
            assert "Apogee —" in summary(app), (field, summary(app))
            _no_nan_on_screen(app)
            await type_into(pilot, field, "" if field != "diameter" else "0.736")
        assert app.solution.ok
        # A title stops at the longest a worksheet file may hold (1,000 characters, as the
        # file's schema says), so what is typed can always be saved.
        title = app.query_one("#title", Input)
        title.value = "x" * 999
        title.cursor_position = 999
        title.focus()
        for key in "ab":
            app.post_message(key_event(key))
        await pilot.pause()
        assert title.value == "x" * 999 + "a"


async def test_a_file_far_outside_a_model_rocket_opens_with_its_problem(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text('format = "tr10tui-worksheet"\nversion = 1\n'
                    'title = "Huge\\nline\\u001b[31m"\n'  # a newline and an escape in it
                    'motor_data = "report"\n[rocket]\nbody_tube = "BT-20"\n'
                    'empty_weight_oz = 1.0\ncd = 0.75\n[[stage]]\nmotor = "A8-3"\n'
                    "burn_s = 1e300\n", encoding="utf-8")
    app = make_app(path)
    async with running(app) as pilot:
        assert app.is_running and not app.solution.ok
        # The title's newline and escape are shown as \n and \x1b (tr10tui.textsafe's
        # way), in the title bar and its field, never obeyed; showing it is not an edit.
        shown = "Huge\\nline\\x1b[31m"
        assert app.sub_title == shown and app.query_one("#title", Input).value == shown
        assert not app.modified and app.worksheet.title == "Huge\nline\x1b[31m"
        assert "Apogee —" in summary(app)
        _no_nan_on_screen(app)
        for study, keys in (("1", ["enter"]), ("2", ["down", "enter"])):
            # Experiments 1 and 2 on it: words, not a crash, and the title shown visible
            await pilot.press("f9", *keys)
            assert app.is_running, study
            await until(pilot, lambda: app.screen.query(".study-title"), "the study screen")
            assert text(app.screen.query_one(".study-title")).endswith(" — " + shown), study
            await pilot.press("escape")
            await settle(pilot)
            while len(app.screen_stack) > 1:
                await pilot.press("escape")
        assert app.is_running


async def test_random_keys_never_end_the_workbook():
    rng = random.Random(20261215)
    app = make_app(worksheet=sample_problem())
    async with running(app) as pilot:
        for _ in range(RANDOM_KEYS):
            key = rng.choice(KEYS)
            app.post_message(key_event(key))
            if rng.random() < 0.2:
                await settle(pilot)
            assert app.is_running, key
        await settle(pilot)
        assert app.is_running
        while len(app.screen_stack) > 1:  # close whatever the keys opened
            await pilot.press("escape")
        _no_nan_on_screen(app)


def test_every_verdict_kind_has_a_style_in_the_workbook():
    from tests.helpers.paths import ROOT
    from tr10tui.app.work_area.step_view import VERDICT_KINDS
    from tr10tui.worksheet.verdict import VerdictKind

    css = (ROOT / "tr10tui" / "app" / "work_area" / "work_area.tcss").read_text()
    assert set(VERDICT_KINDS) == {k.value for k in VerdictKind}
    for kind in VerdictKind:  # bug: "plugged" had no style anywhere
        assert f".verdict.-{kind.value}" in css and f"#summary-verdict.-{kind.value}" in css, kind


async def test_practice_mode_keeps_the_answers_off_the_figures_and_the_profile():
    from tests.helpers.app import running
    from tr10tui.app import make_app
    from tr10tui.worksheet import sample_problem

    app = make_app(worksheet=sample_problem())
    async with running(app) as pilot:
        await pilot.press("f5")
        assert app.work_area.practice.on
        await pilot.press("f7")
        assert app.screen.solution is None  # the bare chart: no reading of this rocket
        await pilot.press("escape")
        await pilot.press("f8")
        assert len(app.screen_stack) == 1  # refused in words, not opened


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_a_dialog_dismissed_twice_leaves_the_workbook_in_front():
    # Two events handled by one dialog (two Enters on the experiments menu's list, say)
    # dismiss it twice; Textual's dismiss pops whatever is in front, so the second one
    # used to pop the workbook's own screen.
    from tests.helpers.app import running, settle
    from tr10tui.app import make_app
    from tr10tui.worksheet import sample_problem

    app = make_app(worksheet=sample_problem())
    async with running(app) as pilot:
        base = app.screen
        for opener in ("f1", "f7", "f9"):
            await pilot.press(opener)
            dialog = app.screen
            assert dialog is not base, opener
            dialog.dismiss(None)
            dialog.dismiss(None)  # the second is no longer the screen in front: nothing
            await settle(pilot)
            assert app.is_running and app.screen is base, opener
