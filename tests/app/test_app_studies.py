"""Pilot tests of the study screens (tr10tui.app.studies) on a tiny host app of their own."""

import re

import pytest
from textual.app import App
from textual.widgets import DataTable, Input, Select, Static

from tests.helpers.app import running, settle, text
from tests.helpers.paths import WORKSHEETS
from tests.helpers.study import A8, C6, oracle_single
from tr10tui.app.studies import (
    STUDIES,
    ClusterScreen,
    DragFreeScreen,
    MeasureCdScreen,
    OptimumWeightScreen,
    RankMotorsScreen,
    StagingScreen,
    StudiesMenu,
    StudyPlot,
    SweepScreen,
    TemperatureScreen,
    open_study,
)
from tr10tui.studies.flights import FlightRecord
from tr10tui.studies.measure_cd import measure_cd
from tr10tui.studies.rocket import study_rocket
from tr10tui.worksheet import load

SIZE = (120, 34)


class Host(App):
    """Pushes one screen at start and keeps what it dismissed with."""

    def __init__(self, screen=None):
        super().__init__()
        self.first = screen
        self.result = "not dismissed"

    def on_mount(self) -> None:
        if self.first is not None:
            self.push_screen(self.first, callback=self.done)

    def done(self, value) -> None:
        self.result = value


def sample():
    return load(WORKSHEETS / "sample-problem.toml")


async def submit(pilot, screen, input_id, text):
    field = screen.query_one(f"#{input_id}", Input)
    field.focus()
    field.value = text
    await pilot.press("enter")
    await settle(pilot)


class NoAutoFocusHost(Host):
    """A host that focuses nothing by itself, as the workbook (AUTO_FOCUS = None)."""

    AUTO_FOCUS = None


def problem_text(screen) -> str:
    line = screen.query_one("#study-problem", Static)
    return str(line.render()) if line.display else ""


# --------------------------------------------------------------------------- each screen opens


# --------------------------------------------------------------------------- Experiment 2


async def test_record_flights_and_see_cd():
    app = Host(MeasureCdScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        screen.query_one("#flight-time", Input).value = "5.0"
        await submit(pilot, screen, "flight-apogee", "520")
        assert screen.query_one("#flights", DataTable).row_count == 1
        await submit(pilot, screen, "flight-apogee", "480")
        await submit(pilot, screen, "flight-apogee", "500")
        got = screen.measurement
        want = measure_cd(study_rocket(sample()), [FlightRecord(520.0, 5.0), FlightRecord(480.0),
                                                   FlightRecord(500.0)])
        assert got.cd_values == pytest.approx(want.cd_values)
        assert got.warnings == []  # three flights
        assert "C_D = " in str(screen.query_one("#cd-summary", Static).render())
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"flights": [{"apogee_ft": 520.0, "time_s": 5.0}, {"apogee_ft": 480.0},
                                      {"apogee_ft": 500.0}]}


async def test_impossible_flight_is_refused_with_the_reason():
    app = Host(MeasureCdScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        await submit(pilot, screen, "flight-apogee", "5000")
        assert screen.flights == []
        error = str(screen.query_one("#flight-error", Static).render())
        assert "Not added" in error and "drag-free" in error
        await submit(pilot, screen, "flight-apogee", "")
        assert "enter a measured apogee" in str(screen.query_one("#flight-error", Static).render())


async def test_delete_a_recorded_flight():
    ws = sample()
    ws.extra["flights"] = [{"apogee_ft": 520.0}, {"apogee_ft": 500.0, "note": "gusty"}]
    app = Host(MeasureCdScreen(ws))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        table = screen.query_one("#flights", DataTable)
        assert table.row_count == 2
        table.focus()
        await pilot.press("down", "delete")
        await settle(pilot)
        assert [f.apogee_ft for f in screen.flights] == [520.0]
        assert "only 1 flight" in str(screen.query_one("#cd-summary", Static).render())
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"flights": [{"apogee_ft": 520.0}]}
    assert len(ws.extra["flights"]) == 2  # the caller's worksheet is untouched


async def test_multi_stage_worksheet_says_why():
    app = Host(MeasureCdScreen(load(WORKSHEETS / "two-stage.toml")))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        await submit(pilot, screen, "flight-apogee", "1500")
        assert "single-stage" in problem_text(screen)


async def test_bad_flights_table_is_shown_not_raised():
    ws = sample()
    ws.extra["flights"] = [{"apogee": 3}]
    app = Host(MeasureCdScreen(ws))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        assert "unknown key" in problem_text(app.screen)


# --------------------------------------------------------------------------- the other experiments


async def test_drag_free_numbers():
    app = Host(DragFreeScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert screen.query_one("#drag-table", DataTable).row_count == 5
        assert "Drag costs" in str(screen.query_one("#drag-cost", Static).render())
        assert screen.result.drag_free.apogee_ft > screen.result.real.apogee_ft


async def test_temperature_site_altitude_is_settable():
    ws = load(WORKSHEETS / "denver.toml")
    ws.extra["flights"] = [{"apogee_ft": 760.0, "temperature_f": 70.0}]
    app = Host(TemperatureScreen(ws))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert screen.result.site_altitude_ft == 5000.0
        assert screen.result.flights == [(70.0, 760.0, "")]
        assert screen.query_one("#site-cases", DataTable).row_count == 4
        await submit(pilot, screen, "site-altitude", "14110")
        assert screen.result.site_altitude_ft == 14110.0


async def test_cluster_count_and_payload_are_kept_for_the_file():
    app = Host(ClusterScreen(load(WORKSHEETS / "scrambler.toml")))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert screen.result.count == 3
        screen.query_one("#max-payload", Input).value = "8"
        await submit(pilot, screen, "cluster-count", "4")
        assert screen.result.count == 4 and screen.result.payload_oz.max() == 8.0
        await submit(pilot, screen, "cluster-count", "1")
        assert "2 to 12" in problem_text(screen)
        await submit(pilot, screen, "cluster-count", "4")
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"experiments": {"cluster": {"count": 4, "max_payload_oz": 8.0}}}


async def test_staging_answers_which_goes_higher():
    app = Host(StagingScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert "goes higher" in str(screen.query_one("#staging-answer", Static).render())
        table = screen.query_one("#staging-table", DataTable)  # a rocket a column (fits 80)
        assert [str(c.label) for c in table.columns.values()] == ["", "three-stage", "two-stage"]
        await submit(pilot, screen, "lower-motor", "Z9-0")
        assert "unknown motor" in problem_text(screen)
        await submit(pilot, screen, "lower-motor", "A8-0")
        assert problem_text(screen) == ""
        assert screen.result.three_stage[0][0] == "A8-0"
        await submit(pilot, screen, "top-motor", "A8-5")
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"experiments": {"staging": {"lower": "A8-0", "top": "A8-5"}}}


# --------------------------------------------------------------------------- trade studies


async def test_sweep_another_input():
    app = Host(SweepScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert screen.result.parameter == "empty-weight"
        screen.query_one("#sweep-parameter", Select).value = "cd"
        await settle(pilot)
        assert screen.result.parameter == "cd"
        assert screen.result.current_value == pytest.approx(study_rocket(sample()).cd)
        await submit(pilot, screen, "sweep-points", "100000")
        assert screen.result.values.size == 100_000
        await submit(pilot, screen, "sweep-from", "-1")
        assert "zero or more" in problem_text(screen)
        await submit(pilot, screen, "sweep-from", "0.2")
        screen.query_one("#sweep-parameter", Select).value = "motor"
        await settle(pilot)
        assert screen.result.labels[int(screen.result.current_value)] == "A8"
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"studies": {"sweep": {"parameter": "motor", "points": 100000}}}


async def test_optimum_weight_says_already_heavier():
    app = Host(OptimumWeightScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        assert screen.result.already_heavier and screen.result.ballast_oz == 0.0
        assert "already heavier" in str(screen.query_one("#optimum-message", Static).render())


async def test_rank_motors_rod_and_safe_speed():
    app = Host(RankMotorsScreen(sample()))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        screen = app.screen
        table = screen.query_one("#ranking", DataTable)
        assert table.row_count == len(screen.result.ranked) > 5
        assert all(m.safe for m in screen.result.ranked)
        screen.query_one("#min-speed", Input).value = "60"
        await submit(pilot, screen, "rod-length", "2")
        slow = [m.code for m in screen.result.ranked if not m.safe]
        assert slow and "below the safe 60" in str(screen.query_one("#ranking-notes", Static).render())
        await submit(pilot, screen, "rod-length", "-2")
        assert "rod length" in problem_text(screen)
        await submit(pilot, screen, "rod-length", "2")
        await pilot.press("escape")
        await settle(pilot)
    assert app.result == {"studies": {"rank_motors": {"rod_ft": 2.0, "min_speed_fps": 60.0}}}


async def test_a_worksheet_that_does_not_solve_shows_its_problem():
    ws = sample()
    ws.empty_weight_oz = -1.0
    app = Host(OptimumWeightScreen(ws))
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        assert "empty weight" in problem_text(app.screen)


# --------------------------------------------------------------------------- menu and wiring


async def test_menu_opens_a_study_and_changes_reach_the_worksheet():
    ws = sample()
    changed = []
    app = Host()
    async with running(app, SIZE) as pilot:
        open_study(app, ws, key=None, on_change=lambda: changed.append(True))
        await settle(pilot)
        assert isinstance(app.screen, StudiesMenu)
        keys = [k for k, *_ in STUDIES]
        for _ in range(keys.index("measure-cd")):
            await pilot.press("down")
        await pilot.press("enter")
        await settle(pilot)
        screen = app.screen
        assert isinstance(screen, MeasureCdScreen)
        await submit(pilot, screen, "flight-apogee", "500")
        await pilot.press("escape")
        await settle(pilot)
    assert changed == [True]
    assert ws.extra["flights"] == [{"apogee_ft": 500.0}]


async def test_menu_cancel():
    app = Host(StudiesMenu())
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        await pilot.press("escape")
        await settle(pilot)
    assert app.result is None


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_screens_open_over_the_main_workbook():
    from tr10tui.app import make_app

    app = make_app(WORKSHEETS / "sample-problem.toml")
    changed = []
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        for key, cls in (("measure-cd", MeasureCdScreen), ("rank-motors", RankMotorsScreen)):
            open_study(app, app.worksheet, app.base_dir, key=key, on_change=lambda: changed.append(1))
            await settle(pilot)
            assert isinstance(app.screen, cls) and problem_text(app.screen) == "", key
            if key == "measure-cd":
                await submit(pilot, app.screen, "flight-apogee", "500")
            await pilot.press("escape")
            await settle(pilot)
    assert changed == [1] and app.worksheet.extra["flights"] == [{"apogee_ft": 500.0}]


# --------------------------------------------------------------------------- at 80 columns

#: What each screen focuses on open: its first field (without one, its first table or plot).
FIRST_FIELD = {"drag-free": "drag-table", "measure-cd": "flight-apogee",
               "temperature": "site-altitude", "clusters": "cluster-count",
               "staging": "lower-motor", "sweep": "sweep-parameter",
               "optimum-weight": "optimum-plot", "rank-motors": "rod-length"}


async def test_every_screen_draws_at_80x24_focuses_its_first_field_fits_and_closes():
    """One session, every screen in turn: it draws, focus, width, labels and words
    (independent checks), and escape changes nothing."""
    app = NoAutoFocusHost()
    async with running(app, (80, 24)) as pilot:
        for key, _title, _help, cls in STUDIES:
            ws = load(WORKSHEETS / "scrambler.toml") if key == "clusters" else sample()
            before = ws.copy()
            app.result = "not dismissed"
            app.push_screen(cls(ws), callback=app.done)
            await settle(pilot)
            screen = app.screen
            assert isinstance(screen, cls) and problem_text(screen) == "", key
            for plot in screen.query(StudyPlot):
                assert plot.painted >= 1, key
            assert app.focused is not None and app.focused.id == FIRST_FIELD[key], key
            # Nothing past the right edge: every widget shown lies inside the 80 columns,
            # and no table has columns to scroll to.
            for widget in screen.walk_children():
                if widget.display and widget.region.width:
                    assert widget.region.right <= screen.size.width, (key, widget, widget.region)
            for table in screen.query(DataTable):
                assert table.max_scroll_x == 0, (key, table)
            # Every field is named in words beside it, no command-line flag, and the density
            # factor is the report's K.
            for entry in screen.query(Input):
                assert text(entry.parent.query_one(".label", Static)).strip(), (key, entry)
            words = "\n".join(text(w) for w in screen.query(Static))
            assert not re.search(r"(^|\s|\()--[a-z]", words), key
            assert "σ" not in words and "sigma" not in words.lower(), key
            if key == "temperature":
                assert "K" in [str(c.label) for c in screen.query_one(DataTable).columns.values()]
            if key == "clusters":
                # The payload axis stops about where one C6 gives three times the weight
                # (21 oz of thrust over 2.8 oz empty + 0.91 oz motor + payload), not at T/W = 1.
                end = float(screen.result.payload_oz[-1])
                assert 2.5 <= C6["thrust"] / (2.8 + C6["weight"] + end) <= 3.0
            await pilot.press("escape")
            await settle(pilot)
            assert app.result is None, key  # nothing changed
            assert ws == before, key  # the screen worked on a copy


async def test_add_flight_leaves_the_focus_where_the_next_apogee_goes():
    app = NoAutoFocusHost(MeasureCdScreen(sample()))
    async with running(app, (80, 24)) as pilot:
        await settle(pilot)
        screen = app.screen
        assert app.focused.id == "flight-apogee"
        await pilot.press("5", "2", "0", "tab", "5", "enter")  # apogee, Tab, time, Enter
        await settle(pilot)
        assert [(f.apogee_ft, f.time_s) for f in screen.flights] == [(520.0, 5.0)]
        assert app.focused.id == "flight-apogee"
        await pilot.press("4", "8", "0", "enter")  # the next flight's apogee, typed at once
        await settle(pilot)
        assert [(f.apogee_ft, f.time_s) for f in screen.flights] == [(520.0, 5.0), (480.0, None)]


async def test_the_cursor_moves_and_reads_the_curves_under_it():
    app = Host(SweepScreen(sample()))
    async with running(app, (80, 24)) as pilot:
        await settle(pilot)
        screen = app.screen

        def reading():
            return text(screen.query_one("#study-reading", Static))

        # The empty-weight sweep runs 0 to 1.3 oz, ticks 0.25 apart, so the cursor stops
        # 0.05 oz apart; it starts at the stop nearest the worksheet's 0.43 oz.
        assert screen.cursor_x == pytest.approx(0.45)
        before = reading()
        screen.query_one("#sweep-apogee-plot", StudyPlot).focus()
        await pilot.press("right")
        await settle(pilot)
        assert screen.cursor_x == pytest.approx(0.50)
        assert {p.cursor for p in screen.query(StudyPlot)} == {screen.cursor_x}  # one cursor
        after = reading()
        assert after != before and "rocket empty weight 0.50 oz" in after
        # What it reads is the rocket at 0.50 oz empty (the oracle: a plain integration).
        want = oracle_single(0.50 + A8["weight"], A8, 0.33)
        assert float(re.search(r"apogee (\d+) ft", after).group(1)) == pytest.approx(
            want["apogee"], abs=1.0)
        assert float(re.search(r"coast time ([\d.]+) s", after).group(1)) == pytest.approx(
            want["t_c"], abs=0.01)
        await pilot.press("shift+left")
        await settle(pilot)
        assert screen.cursor_x == pytest.approx(0.25)
        await pilot.press("end")
        await settle(pilot)
        assert screen.cursor_x == pytest.approx(1.3) and "1.30 oz" in reading()
        # Another input: the cursor goes to the worksheet's C_D, and the C_D is said to come
        # from the typed C_DA (0.33 in² on BT-20 is C_D 0.7757).
        screen.query_one("#sweep-parameter", Select).value = "cd"
        await settle(pilot)
        assert screen.result.values[0] == pytest.approx(0.3)  # a round start, not C_D 0
        assert screen.cursor_x == pytest.approx(0.80)
        assert "C_D 0.78, from the typed C_DA" in text(screen.query_one("#sweep-summary", Static))
