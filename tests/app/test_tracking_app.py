"""Experiment 2's screen: flights from tracking stations' angles (issue 15, item 2).

One app session adds a two-station flight (elevation and azimuth), a single-station
flight and an in-line flight, refuses an open track in words (then keeps it when asked),
and refuses bad angles.  Every altitude expected here is worked out in the test by plain
trigonometry, independently of tr10tui.flightlog.tracking: the two stations' ground point
by intersecting their sight lines in coordinates (not by the law of sines), the single
station by h = d·tan E, the in-line pair by h = L·tan a·tan b / (tan a + tan b).
"""

import math
import shutil

from textual.app import App
from textual.widgets import Checkbox, Input, Select, Static

from tests.helpers.app import key_event, running, settle, text
from tests.helpers.cli import run_json
from tests.helpers.paths import WORKSHEETS
from tr10tui.app.studies import MeasureCdScreen
from tr10tui.worksheet import load


class Host(App):
    """Pushes the screen at start and keeps what it dismissed with."""

    AUTO_FOCUS = None  # as the workbook: the screen focuses its own first field

    def __init__(self, screen):
        super().__init__()
        self.first, self.result = screen, "not dismissed"

    def on_mount(self) -> None:
        self.push_screen(self.first, callback=self.done)

    def done(self, value) -> None:
        self.result = value


def tan(degrees):
    return math.tan(math.radians(degrees))


def two_stations(b, e1, a1, e2, a2):
    """Each station's altitude: station 1 at (0, 0), station 2 at (b, 0), the ground point
    where the sight lines y = x·tan a1 and y = (b − x)·tan a2 meet."""
    x = b * tan(a2) / (tan(a1) + tan(a2))
    y = x * tan(a1)
    return math.hypot(x, y) * tan(e1), math.hypot(b - x, y) * tan(e2)


async def type_keys(pilot, input_id, value):
    """Focus ``#input_id``, empty it and type ``value`` as the terminal sends keys."""
    entry = pilot.app.screen.query_one(f"#{input_id}", Input)
    entry.focus()
    entry.value = ""
    for ch in value:
        pilot.app.post_message(key_event(ch))
    await settle(pilot)


AZIMUTH = {"baseline_ft": 300.0, "elevation1_deg": 55.0, "azimuth1_deg": 60.0,
           "elevation2_deg": 57.0, "azimuth2_deg": 65.0}
OPEN = dict(AZIMUTH, elevation2_deg=40.0)  # station 2 reads far too low: 28 % apart


async def test_tracked_flights_are_recorded_as_the_cli_records_them(tmp_path, capsys):
    screen = MeasureCdScreen(load(WORKSHEETS / "sample-problem.toml"))
    app = Host(screen)
    async with running(app, (80, 24)) as pilot:
        said = screen.query_one("#track-said", Static)
        error = screen.query_one("#flight-error", Static)

        def problem():
            return text(error) if error.display else ""

        # Nothing but the choice of method until one is picked.
        assert not screen.query_one("#track-baseline").parent.display
        method = screen.query_one("#track-method", Select)
        method.focus()
        await pilot.press("enter", "down", "down", "enter")  # the second: two stations, azimuth
        assert method.value == "azimuth"
        assert app.focused.id == "track-baseline"  # the picked method's first reading
        assert not screen.query_one("#track-distance").parent.display
        assert screen.query_one("#track-keep-open", Checkbox).display

        # A closed two-station track, with a stopwatch time and a note typed above.
        await type_keys(pilot, "flight-time", "5")
        await type_keys(pilot, "flight-note", "calm")
        for key, value in AZIMUTH.items():
            await type_keys(pilot, "track-" + key.rsplit("_", 1)[0], f"{value:g}")
        await pilot.press("enter")
        h1, h2 = two_stations(*AZIMUTH.values())
        assert 100 * abs(h1 - h2) / (h1 + h2) < 10  # it closes
        assert len(screen.flights) == 1 and problem() == ""
        assert abs(screen.flights[0].apogee_ft - (h1 + h2) / 2) <= 0.051
        assert "Added flight 1" in text(said) and "closure" in text(said)
        # The baseline stays for the next flight; its first angle is where the focus goes.
        assert screen.query_one("#track-baseline", Input).value == "300"
        assert screen.query_one("#track-elevation1", Input).value == ""
        assert app.focused.id == "track-elevation1"

        # An open track: refused with both stations' answers and the closure, in words.
        for key in ("elevation1_deg", "azimuth1_deg", "elevation2_deg", "azimuth2_deg"):
            await type_keys(pilot, "track-" + key.rsplit("_", 1)[0], f"{OPEN[key]:g}")
        await pilot.press("enter")
        o1, o2 = two_stations(*OPEN.values())
        closure = 100 * abs(o1 - o2) / (o1 + o2)
        assert closure > 10 and len(screen.flights) == 1
        assert f"station 1 gives {o1:.0f} ft and station 2 {o2:.0f} ft" in problem()
        assert f"a closure of {closure:.1f} %" in problem() and "Not added" in problem()
        # Kept when asked: recorded, and the warning stays on the screen.
        screen.query_one("#track-keep-open", Checkbox).value = True
        await pilot.press("enter")
        assert len(screen.flights) == 2 and problem() == ""
        assert abs(screen.flights[1].apogee_ft - (o1 + o2) / 2) <= 0.051
        assert "⚠ the track is not closed" in text(said)

        # One station at a known distance: bad angles first, each one problem, nothing added.
        method.value = "single"
        await settle(pilot)
        await type_keys(pilot, "track-distance", "400")
        for apogee, angle, words in (("", "95", "less than 90°, not 95°"),
                                     ("", "abc", "a number of degrees, not 'abc'"),
                                     ("", "", "enter the elevation angle"),
                                     ("500", "52", "apogee comes from its angles")):
            await type_keys(pilot, "flight-apogee", apogee)
            await type_keys(pilot, "track-elevation", angle)
            await pilot.press("enter")
            assert words in problem() and "\n" not in problem() and "Traceback" not in problem()
            assert len(screen.flights) == 2
        await type_keys(pilot, "flight-apogee", "")
        await type_keys(pilot, "track-distance", "1e308")  # d·tan E overflows: no "inf" shown
        await type_keys(pilot, "track-elevation", "89.9")
        await pilot.press("enter")
        assert "no finite altitude" in problem() and "inf" not in problem()
        assert len(screen.flights) == 2
        await type_keys(pilot, "track-distance", "400")
        await type_keys(pilot, "track-elevation", "52")
        await pilot.press("enter")
        assert abs(screen.flights[2].apogee_ft - 400 * tan(52)) <= 0.051
        assert app.focused.id == "track-elevation"

        # Two stations in line, the rocket between them.
        method.value = "in-line"
        await settle(pilot)
        await type_keys(pilot, "track-baseline", "600")
        await type_keys(pilot, "track-elevation1", "50")
        await type_keys(pilot, "track-elevation2", "60")
        await pilot.press("enter")
        want = 600 * tan(50) * tan(60) / (tan(50) + tan(60))
        assert abs(screen.flights[3].apogee_ft - want) <= 0.051
        assert [str(screen.query_one("#flights").get_row_at(k)[1]) for k in range(4)] == \
            ["tracking"] * 4
        await pilot.press("escape")
        await settle(pilot)

    table = app.result["flights"]
    assert [f["tracking"] for f in table] == ["azimuth", "azimuth", "single", "in-line"]
    assert table[3]["same_side"] is False and table[2]["elevation_deg"] == 52.0
    # The same entry as the command line's for the same readings.
    path = shutil.copy(WORKSHEETS / "sample-problem.toml", tmp_path / "w.toml")
    cli = run_json(capsys, "flights", path, "--add-tracking", "azimuth", "--time", "5",
                   "--note", "calm", *(f"--{k.rsplit('_', 1)[0]}={v:g}"
                                       for k, v in AZIMUTH.items()))
    assert table[0] == cli["added"]
