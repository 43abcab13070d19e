"""Pictures of the workbook (pytest-textual-snapshot): review an SVG before accepting it."""

import pytest
from textual.widgets import Input

from tests.helpers.app import WORKSHEETS, key_event, settle, until
from tr10tui.app import make_app
from tr10tui.worksheet import sample_problem


async def _steady(pilot) -> None:
    """Wait for the screen to settle, with the text cursor shown (not blinking)."""
    await settle(pilot)  # the steps and any answer rows are mounted and drawn
    for entry in pilot.app.query(Input):
        entry.cursor_blink = False
    await settle(pilot)
    await pilot.wait_for_scheduled_animations()


def test_main_screen_80x24(snap_compare):
    """A first run: the report's sample problem at the smallest supported size, one column."""
    assert snap_compare(make_app(), terminal_size=(80, 24), run_before=_steady)


def test_two_panes_at_120x40(snap_compare):
    """From 120 columns: every input of the sample problem beside the steps."""
    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=_steady)


def test_three_panes_at_200x50(snap_compare):
    """From 160 columns: the figure of the focused step (step 4's Figure 5A) beside them."""

    async def focus_step_4(pilot):
        await settle(pilot)
        pilot.app.query_one("#step-4").focus()
        pane = pilot.app.query_one("#figure-pane")
        await until(pilot, lambda: pane.showing == "5A", "Figure 5A in the figure pane")
        await _steady(pilot)

    assert snap_compare(make_app(), terminal_size=(200, 50), run_before=focus_step_4)


def test_main_screen_scrolled_to_the_delay_check(snap_compare):
    """Step 8 and its verdict, the summary still in view."""

    async def scroll(pilot):
        await settle(pilot)
        pilot.app.query_one("#work-area").scroll_end(animate=False)
        await _steady(pilot)

    assert snap_compare(make_app(WORKSHEETS / "cherokee-d.toml"), terminal_size=(100, 30),
                        run_before=scroll)


@pytest.mark.slow  # CI runs it (pytest -m slow); the layouts' snapshots run by default
def test_a_worksheet_with_errors(snap_compare):
    """Bad values marked beside their fields; the steps that need them say why."""
    ws = sample_problem()
    ws.empty_weight_oz = "0.4x"
    ws.stages[0].count = 2.5
    ws.site_temperature_f = 140.0
    assert snap_compare(make_app(worksheet=ws), terminal_size=(100, 40), run_before=_steady)


@pytest.mark.slow  # CI runs it (pytest -m slow); the layouts' snapshots run by default
def test_practice_mode(snap_compare):
    """Blank answer fields in place of the results; the summary gives nothing away."""

    async def practice(pilot):
        await settle(pilot)
        pilot.app.post_message(key_event("f5"))
        await _steady(pilot)

    assert snap_compare(make_app(WORKSHEETS / "astron-alpha.toml"), terminal_size=(100, 40),
                        run_before=practice)
