"""Pilot tests of the figure and profile screens (tr10tui.app.figure_screen, .profile_screen).

The screens are mounted on a tiny host app of their own (the workbook opens
them the same way: ``push_screen(FigureScreen.for_step(solution, n))``).
"""


import math
import re

import pytest
from textual.app import App
from textual.widgets import Static

from tests.helpers.app import running, until
from tests.helpers.paths import ROOT, SAMPLE
from tr10tui.app.figure_screen import FigureScreen
from tr10tui.app.plot_widgets import ChartPlot, ProfilePlot
from tr10tui.app.profile_screen import ProfileScreen
from tr10tui.figures import charts
from tr10tui.worksheet import load, solve

REPO = ROOT
SIZE = (80, 24)


def _cursor_x(screen) -> float:
    """The x the figure screen's cursor reads, from its words ("cursor at thrusting β_t 3.2")."""
    line = _text(screen.query_one("#figure-reading", Static)).splitlines()[-1]
    return float(re.match(r"cursor at .*? (-?[\d.]+)", line).group(1))


def _text(widget) -> str:
    rendered = widget.render()
    return getattr(rendered, "plain", None) or str(rendered)


class Host(App):
    """Pushes one screen and records what it was dismissed with."""

    def __init__(self, screen):
        super().__init__()
        self._first = screen
        self.dismissed = False

    def on_mount(self) -> None:
        self.push_screen(self._first, callback=self._on_dismiss)

    def _on_dismiss(self, _result) -> None:
        self.dismissed = True


@pytest.fixture(scope="module")
def sample():
    return solve(load(SAMPLE))


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_every_figure_opens_with_its_reading(sample):
    """n steps through all 22 figures; the sample problem's own ones carry its reading."""
    app = Host(FigureScreen(sample, "1"))
    own = {"1", "2", "5A", "5B", "11A", "11B"}
    async with running(app, SIZE) as pilot:
        screen = app.screen
        seen = []
        for _ in charts.figure_keys():
            await pilot.pause()
            key = screen.figure
            seen.append(key)
            chart = screen.query_one(ChartPlot).chart
            assert chart.key == key
            assert f"Figure {key}" in _text(screen.query_one("#figure-title", Static))
            reading = _text(screen.query_one("#figure-reading", Static))
            if key in own:
                assert chart.reading is not None and chart.reading.text in reading, key
            else:
                assert "no operating point" in reading, key
            plot = _text(screen.query_one(ChartPlot))
            assert chart.y_label in plot  # plotext drew it
            await pilot.press("n")
        assert seen == list(charts.figure_keys())
        assert screen.figure == "1"  # round again
        await pilot.press("p")
        assert screen.figure == "11B"


async def test_the_reading_is_on_screen(sample):
    app = Host(FigureScreen.for_step(sample, "4"))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        screen = app.screen
        assert screen.figure == "5A"
        assert "S_B = 46.1 ft" in _text(screen.query_one("#figure-reading", Static))
        legend = _text(screen.query_one("#figure-legend", Static))
        assert legend.startswith("W_I [oz]:") and "1 (yours)" in legend
        # A reader's cursor, as a ruler on the paper chart: it starts on a round value next to
        # the reading (β_t = 2.86), → moves it on, and every curve is read under it.
        start = _cursor_x(screen)
        assert abs(start - 2.86) < 0.5
        await pilot.press("right")
        x = _cursor_x(screen)
        assert x > start and round(x, 1) == x  # a round stop
        line = _text(screen.query_one("#figure-reading", Static)).splitlines()[-1]
        read = float(re.search(r"1 \(yours\) → ([\d.]+)", line).group(1))
        # S_B = (β0/g)·ln cosh x, β0 = C·β_t, x = g·t_b·√(a/β0), a = T/(W_I − ½W_p) − 1 with
        # C = (144/16)/(½ρ0) (docs/model.md §3.2) on the report's A8: 28 oz, 0.32 s, 0.11 oz.
        g, beta0 = 32.174, 144 / 16 / (0.5 * 0.002378) * x
        a = 28 / (1.0 - 0.11 / 2) - 1
        assert read == pytest.approx(beta0 / g * math.log(math.cosh(g * 0.32 * math.sqrt(a / beta0))),
                                     rel=0.01)
        assert len(re.findall(r" → ", line)) == len(screen.chart.curves)  # every curve read
        screen.stop = len(screen.stops) - 2  # the cursor stops at the chart's right edge
        await pilot.press("right", "right")
        assert _cursor_x(screen) == pytest.approx(screen.chart.x_range[1])
        await pilot.press("n")
        assert "V_B = 281.7 ft/s" in _text(screen.query_one("#figure-reading", Static))


async def test_without_colour_each_curve_has_its_character(sample, monkeypatch):
    """NO_COLOR: the app draws in black and white, so the curves get characters, as piped."""
    monkeypatch.setenv("NO_COLOR", "1")
    app = Host(FigureScreen(sample, "5A"))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        screen = app.screen
        legend = _text(screen.query_one("#figure-legend", Static))
        assert legend.startswith("W_I [oz]:  * 0.5  + 0.75") and "@ 1 (yours)" in legend
        plot = _text(screen.query_one(ChartPlot))
        assert "@" in plot and "*" in plot


async def test_each_chart_step_opens_its_figure(sample):
    app = Host(FigureScreen.for_step(sample, "2"))
    async with running(app, SIZE) as pilot:
        for step, key in [("2", "2"), ("3", "1"), ("4", "5A"), ("5", "1"), ("6", "11A"),
                          ("8", "11B")]:
            if step != "2":
                app.dismissed = False
                app.push_screen(FigureScreen.for_step(sample, step), callback=app._on_dismiss)
            await pilot.pause()
            assert app.screen.figure == key, step
            await pilot.press("escape")
            await pilot.pause()
            assert app.dismissed and not isinstance(app.screen, FigureScreen), step


@pytest.mark.parametrize("step", ["1", "7"])
def test_steps_without_a_figure(sample, step):
    assert FigureScreen.for_step(sample, step) is None


async def test_swap_axes_on_motor_charts_only(sample):
    app = Host(FigureScreen(sample, "5A"))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        screen = app.screen
        assert screen.query_one(ChartPlot).chart.x_label.startswith("thrusting β_t")
        await pilot.press("x")
        await pilot.pause()
        chart = screen.query_one(ChartPlot).chart
        assert chart.x_label.startswith("initial weight W_I")
        assert "S_B = 46.1 ft" in chart.reading.text  # same reading either way
        await pilot.press("p", "p", "p")  # 4B, 4A, ... back to Figure 2
        screen.figure = "2"
        await pilot.pause()
        before = screen.against
        await pilot.press("x")
        assert screen.against == before  # no β axis on Figure 2


async def test_chart_resizes_with_the_terminal(sample):
    app = Host(FigureScreen(sample, "11A"))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        plot = app.screen.query_one(ChartPlot)
        small = plot.size
        lines_small = _text(plot).splitlines()
        await pilot.resize_terminal(140, 45)  # Textual lays out a resize on a timer of its own
        await until(pilot, lambda: plot.size.width > small.width, "the resized layout")
        assert plot.size.height > small.height
        lines_big = _text(plot).splitlines()
        assert len(lines_big) == plot.size.height > len(lines_small)
        assert max(len(line) for line in lines_big) == plot.size.width


async def test_profile_screen(sample):
    app = Host(ProfileScreen(sample))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        screen = app.screen
        plots = list(screen.query(ProfilePlot))
        assert [p.quantity for p in plots] == ["altitude_ft", "velocity_fps", "acceleration_g",
                                               "drag_oz"]
        assert all(p.size.width >= 30 and p.size.height >= 8 for p in plots)  # 2×2 at 80×24
        events = _text(screen.query_one("#profile-events", Static))
        assert "B 0.32 s 46 ft +282 ft/s" in events
        assert "A 5.21 s 550 ft" in events and "E 3.32 s 490 ft" in events
        assert "altitude [ft]" in _text(plots[0])
        assert screen.comparison is None
        await pilot.press("d")
        await pilot.pause()
        assert screen.comparison is not None and screen.comparison.drag_free
        assert "drag-free" in _text(screen.query_one("#profile-events", Static))
        await pilot.press("2")
        await pilot.pause()
        shown = [p for p in plots if p.display and p.styles.display != "none" and p.size.width]
        assert [p.quantity for p in shown] == ["velocity_fps"]
        assert shown[0].size.height > 15
        await pilot.press("0")
        await pilot.pause()
        assert all(p.size.width > 0 for p in plots)
        await pilot.press("escape")
        await pilot.pause()
        assert app.dismissed


async def test_profile_drag_free_from_the_start(sample):
    app = Host(ProfileScreen(sample, drag_free=True))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        assert app.screen.comparison is not None
        assert "1397 ft" in _text(app.screen.query_one("#profile-events", Static))


async def test_profile_of_a_worksheet_that_does_not_solve():
    sol = solve(load(REPO / "tests" / "data" / "worksheets" / "cannot-lift-off.toml"))
    app = Host(ProfileScreen(sol))
    async with running(app, SIZE) as pilot:
        await pilot.pause()
        text = _text(app.screen.query_one("#profile-events", Static))
        assert text.startswith("No profile:") and "cannot lift off" in text
        await pilot.press("d")  # nothing to compare: no error
        await pilot.press("escape")
        assert app.dismissed


async def test_multi_stage_profile_marks_every_burnout():
    sol = solve(load(REPO / "worksheets" / "three-stage.toml"))
    app = Host(ProfileScreen(sol))
    async with running(app, (120, 40)) as pilot:
        await pilot.pause()
        events = _text(app.screen.query_one("#profile-events", Static))
        for mark in ("B1 1.70 s", "B2 2.53 s", "B3 3.36 s", "A 10.26 s", "E 9.36 s"):
            assert mark in events


async def test_screens_open_over_the_workbook():
    """The workbook holds its solution in ``app.solution``: both screens open over it."""
    app_module = pytest.importorskip("tr10tui.app")
    if not hasattr(app_module, "make_app"):
        pytest.skip("the workbook is not built")
    app = app_module.make_app(SAMPLE)
    async with running(app, (100, 40)) as pilot:
        await pilot.pause()
        await app.push_screen(FigureScreen.for_step(app.solution, "4"))
        await pilot.pause()
        assert isinstance(app.screen, FigureScreen) and app.screen.figure == "5A"
        assert not app.screen.query_one("#figure-units", Static).display
        await pilot.press("escape")
        await pilot.pause()
        # The charts are the report's, in its units: in metric a caption says so, and the
        # reading stays in feet (the sample problem's S_B, 46.1 ft off Figure 5A).
        await pilot.press("f4")
        await app.push_screen(FigureScreen.for_step(app.solution, "4"))
        await pilot.pause()
        caption = app.screen.query_one("#figure-units", Static)
        assert app.unit_system == "metric" and caption.display
        assert _text(caption) == "TR-10's charts, in the report's units: oz, ozf, in, in², ft, " \
            "ft/s, oz/in²"
        assert "S_B = 46.1 ft" in _text(app.screen.query_one("#figure-reading", Static))
        await pilot.press("escape")
        await pilot.pause()
        await pilot.press("f4")
        await pilot.pause()
        await app.push_screen(ProfileScreen(app.solution))
        await pilot.pause()
        assert isinstance(app.screen, ProfileScreen) and app.screen.profile is not None
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, (FigureScreen, ProfileScreen))
