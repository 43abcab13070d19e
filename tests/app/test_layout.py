"""The work area's layout by width: every input and step reachable, nothing clipped, every key
in the footer that fits, and the words beside C_D and the tube while a C_DA is typed."""

import asyncio
import json
import math
import subprocess
import sys

import pytest
from textual.containers import ScrollableContainer
from textual.widgets import Button, Static

from tests.helpers.app import field_columns, results, running, settle, summary, type_into, until
from tests.helpers.paths import ROOT
from tr10tui.app import make_app
from tr10tui.app.work_area.field import Field
from tr10tui.app.work_area.press import PressLine
from tr10tui.app.work_area.step_view import StepView

#: (width, height) of the three layouts: one column, two panes, three panes.
SIZES = [(80, 24), (120, 40), (200, 50)]
#: Every entry of the sample problem's work area, by id (a single stage: no airframe).
INPUT_IDS = ("title", "empty-weight", "stage-1-motor", "stage-1-count", "stage-1-motor-weight",
             "stage-1-propellant", "stage-1-thrust", "stage-1-burn", "body-tube", "diameter",
             "cd", "cda", "site-altitude", "site-temperature", "site-rod")
STEP_IDS = ("step-1", "step-2", "step-3", "step-4", "step-5", "step-6", "step-7", "step-8")


def _scrolls_vertically(widget) -> bool:
    return any(isinstance(node, ScrollableContainer) and node.allow_vertical_scroll
               for node in widget.ancestors)


def _clipped(screen) -> list[str]:
    """Every widget on ``screen`` that is cut: wider than the room it is given (no widget may
    be cut left or right), cut at the top or bottom by a container that does not scroll,
    or a Static or a field whose text needs more lines than it has."""
    cut = []
    for widget in screen.walk_children():
        if not widget.display:
            continue
        try:
            geometry = screen.find_widget(widget)
        except Exception:  # noqa: BLE001  (not laid out: inside a hidden container)
            continue
        region, clip = geometry.region, geometry.clip
        if not region.width or not region.height:
            continue
        if region.x < clip.x or region.right > clip.right:
            cut.append(f"{widget!r} {region} beside {clip}")
        elif (region.y < clip.y or region.bottom > clip.bottom) and not _scrolls_vertically(widget):
            cut.append(f"{widget!r} {region} above or below {clip}")
        if isinstance(widget, (Static, Field)) and widget.content_size.width > 0:
            size = widget.content_size
            needed = widget.get_content_height(size, size, size.width)
            if needed > size.height:
                cut.append(f"{widget!r}: {needed} lines of text in {size.height}")
    return cut


def _footer_keys(app) -> list[str]:
    """The keys the footer shows, each checked to be drawn (its key and words, in place)."""
    footer = app.screen.query_one("KeysFooter")
    line = footer.render().plain
    for start, end, binding, _, _ in footer._spans:
        assert line[start:end] == f"{app.get_key_display(binding)} {binding.description}"
    return [key for key, _, _ in footer.keys_shown()]


def _uncovered(app, widget) -> bool:
    """True when ``widget``'s top left corner is on screen and shows ``widget`` itself."""
    x, y = widget.region.offset
    if not app.screen.region.contains(x, y):
        return False
    hit, _ = app.get_widget_at(x, y)
    return hit is widget or widget in hit.ancestors


async def _in_view(pilot, widget) -> None:
    """Focus ``widget`` (the steps take the focus too) and check it is on screen, uncovered."""
    app = pilot.app
    widget.focus()  # and scrolls it into view, on the animator's next tick
    await until(pilot, lambda: _uncovered(app, widget), f"{widget} to be scrolled into view",
                timeout=2.0)
    assert app.focused is widget, widget


@pytest.mark.parametrize("size", [pytest.param(size, id=f"{size[0]}x{size[1]}",
                                               marks=[pytest.mark.slow] if size[0] >= 200 else [])
                                  for size in SIZES])  # 200x50 also has its snapshot test
async def test_every_input_and_step_is_reachable_and_nothing_is_clipped(size):
    width, height = size
    app = make_app()  # the report's sample problem
    app.animation_level = "none"  # focus scrolls in one step, not in a quarter-second glide
    async with running(app, size) as pilot:
        screen = app.screen
        assert screen.has_class("-wide") == (width >= 120)
        assert screen.has_class("-wider") == (width >= 160)
        inputs, steps = screen.query_one("#inputs"), screen.query_one("#steps")
        if width >= 120:  # side by side, each scrolling on its own
            assert inputs.region.right <= steps.region.x and inputs.region.y == steps.region.y
        else:  # one column: the steps below the inputs
            assert steps.region.y >= inputs.region.bottom
        panes = screen.query("#figure-pane")
        if width >= 160:  # the focused step's figure, or the flight profile
            assert panes.first().display and panes.first().region.width >= 40
        else:
            assert not panes  # not even made (nor its plots loaded)
        assert _clipped(screen) == []
        # INPUT_IDS is every entry there is (a new field would be left unchecked otherwise).
        assert {w.id for w in screen.query("Input, Choice") if w.id} == set(INPUT_IDS)
        assert len(screen.query(PressLine)) == 1  # Add a stage
        # The summary is in view, whole, and stays so however far the work area scrolls.
        summary_widget = screen.query_one("#summary")
        assert screen.region.contains_region(summary_widget.region)
        assert "Apogee 550 ft" in summary(app)  # docs/model.md §6.1: 549.5 ft
        for ident in (*INPUT_IDS, "add-stage"):
            await _in_view(pilot, screen.query_one("#" + ident))
            assert screen.region.contains_region(summary_widget.region), ident
        for ident in STEP_IDS:
            await _in_view(pilot, screen.query_one("#" + ident, StepView))
        assert _clipped(screen) == []  # scrolled to the end as well
        # The footer's keys all fit: none is cut; F1 (which lists them all) always shows.
        footer = screen.query_one("KeysFooter")
        assert footer._spans and all(end <= footer.region.width for _, end, *_ in footer._spans)
        assert "f1" in _footer_keys(app)
        if width >= 120:
            assert {"f8", "f9", "f7", "f1", "ctrl+s", "ctrl+o"} <= set(_footer_keys(app))


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_the_footer_keeps_its_keys_after_practice_mode_and_a_dialog():
    from tr10tui.app.dialogs import ChoiceScreen, HelpScreen, key_name

    app = make_app()
    async with running(app, (120, 40)) as pilot:
        # F1's table of keys is made from the bindings: every one is there, with its words.
        await pilot.press("f1")
        assert isinstance(app.screen, HelpScreen)
        source = app.screen.query_one("#help-text").source
        for binding in app.BINDINGS:
            assert f"| {key_name(binding.key)} | {binding.tooltip} |" in source, binding.key
        assert "chart- " not in source and "chart-reading" in source
        await pilot.press("escape")
        before = _footer_keys(app)
        assert {"f8", "f9"} <= set(before)
        await pilot.press("f5")  # practice mode on, then off
        assert _footer_keys(app) == before
        await pilot.press("f5")
        assert _footer_keys(app) == before
        # A dialog's keys are off while it waits (one question at a time), and on again
        # after it.  Here Ctrl+N on a changed worksheet asks first, and the new worksheet
        # takes its time to show after the question has gone, as a file being opened does
        # (the worker is held at a gate): the keys stay in the footer, dimmed, and are on
        # again once the work is done; they used to be gone until the next Tab.
        gate = asyncio.Event()
        show_session = app.show_session

        async def slow_show_session(session):
            await gate.wait()
            await show_session(session)

        app.show_session = slow_show_session
        await type_into(pilot, "empty-weight", "0.5")
        await pilot.press("ctrl+n")
        assert isinstance(app.screen, ChoiceScreen)
        app.screen.query_one("#choice-discard", Button).press()
        await settle(pilot)
        assert app.screen is app.work_area and app.dialog_open()
        assert _footer_keys(app) == before
        footer = app.screen.query_one("KeysFooter")
        dimmed = {key for key, _, enabled in footer.keys_shown() if not enabled}
        assert {"ctrl+o", "ctrl+n", "f8"} <= dimmed and "f6" not in dimmed
        gate.set()
        await app.workers.wait_for_complete()
        await settle(pilot)
        assert not app.modified and app.worksheet.empty_weight_oz == 0.43  # the sample again
        assert _footer_keys(app) == before
        assert all(enabled for _, _, enabled in footer.keys_shown())


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_a_typed_cda_leaves_c_d_unused_and_the_figure_pane_follows_the_focus(monkeypatch):
    from tr10tui.app.work_area import screen as work_area

    monkeypatch.setattr(work_area, "FIGURE_PAUSE_S", 0.01)  # no pause to wait out
    app = make_app()  # the sample problem: C_DA 0.33 in² typed, as the report reads Figure 2
    async with running(app, (120, 40)) as pilot:
        screen = app.screen

        def hint(ident):
            return field_columns(app, ident)[2]

        def apogee_ft() -> float:
            return float(summary(app).split("Apogee ")[1].split(" ft")[0])

        # While C_DA is typed, C_D, the tube and the diameter say they are not used, and how.
        assert "C_DA typed" in summary(app)
        for ident in ("cd", "body-tube", "diameter"):
            assert "not used" in hint(ident), ident
        note = screen.query_one("#drag-note").render().plain
        assert "clear C_DA to use C_D × the tube's area" in note
        typed = apogee_ft()
        await type_into(pilot, "cd", "0.5")  # changes nothing while C_DA is typed
        assert apogee_ft() == typed
        await type_into(pilot, "cda", "")  # cleared: C_D × the tube's area
        assert "C_DA typed" not in summary(app)
        assert not any("not used" in hint(i) for i in ("cd", "body-tube", "diameter"))
        assert not screen.query_one("#drag-note").display
        # C_DA = C_D·πd²/4 with the BT-20's 0.736 in (TR-10 Figure 2), worked out here.
        assert f"C_DA = {0.5 * math.pi * 0.736 ** 2 / 4:.3f} in²" in \
            results(app, "2")
        assert apogee_ft() > typed  # less drag than the typed 0.33 in²: higher

        # The figure pane: not made below 160 columns; from 160, the focused step's figure.
        assert app.work_area._figure_pane is None
        await pilot.resize_terminal(200, 50)
        await pilot.pause(0.05)  # Textual passes a resize on after 1/120 s
        pane = screen.query_one("#figure-pane")
        assert pane.display and pane.region.width > 40
        for ident, shows in (("step-4", "5A"), ("cd", "2"), ("step-8", "11B"),
                             ("empty-weight", "profile")):
            screen.query_one("#" + ident).focus()  # drawn once the Tabs pause
            await until(pilot, lambda shows=shows: pane.showing == shows, f"{ident}: {shows}")
        await type_into(pilot, "empty-weight", "0.6")  # live: the new solution's profile
        await until(pilot, lambda: pane._shown[0] is app.solution, "the new profile")
        await pilot.resize_terminal(150, 40)
        await pilot.pause(0.05)
        assert not pane.display and not screen.has_class("-wider")


def test_a_start_below_160_columns_loads_no_plot():
    # The figure pane and its plots load when the screen is first 160 columns wide.
    probe = """
import asyncio, json, sys
from tr10tui.app import make_app

async def main():
    app = make_app()
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.pause()
        await pilot.pause()
        later = ("tr10tui.app.work_area.figure_pane", "tr10tui.plots", "textual_plotext")
        print(json.dumps(sorted(m for m in sys.modules if m.startswith(later))))

asyncio.run(main())
"""
    out = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True,
                         check=True, timeout=60)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


@pytest.mark.parametrize("size", SIZES)
async def test_the_motor_table_fits_its_dialog_and_no_cell_is_cut(size):
    """Both motor lists, at each size: every column in view (no scrolling sideways), and every
    heading and cell no wider than its column.  Short of room, the table says less in a
    column (a delay range, a maker's short name) or moves the status under the table; with
    room (200 columns), today's motors show each delay."""
    from textual.widgets import DataTable

    app = make_app()
    async with running(app, size) as pilot:
        app.query_one("#stage-1-motor").focus()
        await pilot.press("enter")
        picker = app.screen
        table = picker.query_one("#motor-table", DataTable)
        for data_set in ("report", "current"):
            if picker.data_set != data_set:
                await pilot.press("ctrl+t")
            await settle(pilot)
            columns = list(table.columns.values())
            room = table.scrollable_content_region.width
            assert table.virtual_size.width <= room, (size, data_set)
            assert table.max_scroll_x == 0
            rows = [[str(cell) for cell in table.get_row_at(r)] for r in range(table.row_count)]
            for k, column in enumerate(columns):
                widest = max(len(text) for text in [column.label.plain, *(r[k] for r in rows)])
                assert widest <= column.width, (size, data_set, column.label.plain, widest)
            headings = [c.label.plain for c in columns]
            delays = [r[headings.index("delays s")] for r in rows]
            if size[0] >= 200 or data_set == "report":
                assert delays == [row.delays_text for row in picker.shown]
            if "" not in headings:  # no status column: a motor no longer made says so below
                gone = next(k for k, row in enumerate(picker.shown) if row.status)
                table.move_cursor(row=gone, animate=False)
                await settle(pilot)
                details = str(picker.query_one("#motor-details").render())
                assert f"({picker.shown[gone].status})" in details, details
