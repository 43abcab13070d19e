"""The headless features in the workbook: the motor picker, the assumptions ledger (F10), the
profile's model switch and flight selector (F8), OpenRocket designs through Ctrl+O, and
altimeter logs in Experiment 2.  Few app sessions, several checks each.

Expected values come from outside the code under test: the library index's own fields
filtered here, the OpenRocket design read again with zipfile/xml (``tests.helpers.ork``),
flights integrated by scipy's solve_ivp (``tests.helpers.flight_traces``) at a known C_D,
and the files' bytes.
"""

import hashlib
import re
import shutil

import numpy as np
import pytest
from textual.app import App
from textual.widgets import Button, DataTable, Input, OptionList, Select, Static

from tests.helpers import ork
from tests.helpers.app import click, field_of, running, settle, summary, text, type_into, until
from tests.helpers.flight_traces import Trajectory, write_log
from tests.helpers.study import write_worksheet
from tr10tui.app import make_app
from tr10tui.app.dialogs import ChoiceScreen, ConfigScreen, MessageScreen, OpenScreen, PathScreen
from tr10tui.app.ledger_screen import LedgerScreen
from tr10tui.app.profile_screen import ProfileScreen
from tr10tui.app.studies import MeasureCdScreen
from tr10tui.app.work_area.motor_picker import MotorPickerScreen
from tr10tui.catalog.library import all_library_motors, find_library_motor
from tr10tui.worksheet import load, solve

SIZE = (120, 40)


async def _type(pilot, selector: str, value: str) -> None:
    """Put ``value`` in an input of the screen in front (a dialog's), as pasted text."""
    entry = pilot.app.screen.query_one(selector, Input)
    entry.focus()
    entry.value = value
    await settle(pilot)


def _library_shown(screen) -> set[tuple[str, str]]:
    return {(r.file, r.maker) for r in screen.shown if r.kind == "library"}


def _index(keep) -> set[tuple[str, str]]:
    """The library motors (each motor's default file) ``keep`` keeps, read from the index."""
    return {(m.file, m.maker) for m in all_library_motors() if keep(m)}


def _apogee_in(words: str) -> str:
    """The apogee event of a profile's events line: "A 5.24 s 511 ft" → "511 ft"."""
    return re.search(r"\bA [\d.]+ s (\d+ ft)", words)[1]


# --------------------------------------------------------------------------- the work area


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_picker_ledger_and_profile_models_in_one_session():
    app = make_app()  # the report's sample problem, on the report's motor figures
    async with running(app, SIZE) as pilot:
        # The motor field opens the picker on the worksheet's data set: the report's list.
        app.query_one("#stage-1-motor").focus()
        await pilot.press("enter")
        picker = app.screen
        assert isinstance(picker, MotorPickerScreen) and picker.data_set == "report"
        assert {r.designation for r in picker.shown} >= {"A8", "B6", "C6"}
        assert picker.highlighted().designation == "A8"  # the stage's motor, under the cursor
        # Today's motors (Ctrl+T switches the list): search by class, maker and diameter.
        await pilot.press("ctrl+t")
        assert picker.data_set == "current"
        await _type(pilot, "#motor-search", "D")
        assert _library_shown(picker) == _index(lambda m: m.class_ == "D")
        assert all(r.class_ == "D" for r in picker.shown)
        await _type(pilot, "#motor-search", "Quest")
        assert _library_shown(picker) == _index(lambda m: m.maker == "Quest")
        await _type(pilot, "#motor-search", "24mm")
        assert _library_shown(picker) == _index(lambda m: abs(m.diameter_mm - 24) <= 0.5)
        assert all(abs(r.diameter_mm - 24) <= 0.5 for r in picker.shown)
        # A designation with a delay: the first motor made with it, Estes's first, that delay.
        await _type(pilot, "#motor-search", "C6-5")
        assert (picker.highlighted().designation, picker.highlighted().maker) == ("C6", "Estes")
        assert picker.query_one("#motor-delay", Select).value == 5
        # A motor nobody but Apogee makes as a C4: its maker is set, the stage's delay kept.
        await _type(pilot, "#motor-search", "C4 Apogee")
        assert [(r.designation, r.maker) for r in picker.shown] == [("C4", "Apogee")]
        table = picker.query_one("#motor-table", DataTable)
        cells = [str(c) for c in table.get_row_at(0)]
        apogee_c4 = find_library_motor("C4-3", "Apogee")
        assert cells[7] == ", ".join(str(d) for d in apogee_c4.delays)
        assert cells[5] == f"{apogee_c4.total_impulse_ns:.2f}"
        assert picker.query_one("#motor-delay", Select).value == 3  # the A8-3's delay
        await pilot.press("enter")
        assert not isinstance(app.screen, MotorPickerScreen)
        ws = app.worksheet
        assert ws.stages[0].motor == "C4-3" and ws.stages[0].manufacturer == "Apogee"
        assert ws.motor_data == "current" and app.modified
        sol = app.solution
        assert sol.ok, sol.problems
        motor = sol.inputs.stages[0].motor
        assert motor.maker == "Apogee" and motor.source_file == apogee_c4.file
        assert "C4-3 delay 3 s" in summary(app)
        # An Estes motor clears the maker again.
        app.query_one("#stage-1-motor").focus()
        await pilot.press("enter")
        await _type(pilot, "#motor-search", "B6 Estes")
        await pilot.press("enter")
        assert ws.stages[0].motor == "B6-0" and ws.stages[0].manufacturer is None  # its only delay
        # Back to the sample problem for the ledger and the profile.
        await pilot.press("ctrl+n")
        assert isinstance(app.screen, ChoiceScreen)
        await click(pilot, "#choice-discard")
        assert app.worksheet.stages[0].motor == "A8-3" and not app.modified

        # F10: the ledger, computed in a worker; its first row is the summary's apogee.
        await pilot.press("f10")
        ledger = app.screen
        assert isinstance(ledger, LedgerScreen)
        await until(pilot, lambda: ledger.ledger is not None or ledger.problem, "the ledger")
        assert ledger.problem is None
        rows = ledger.query_one("#ledger-table", DataTable)
        assert rows.row_count == len(ledger.ledger.all_rows)
        first = [str(c) for c in rows.get_row_at(0)]
        assert first[0] == "1" and first[1].startswith("TR-10's closed form")
        assert f"Apogee {first[2]}" in summary(app)  # "Apogee 550 ft"
        notes = text(ledger.query_one("#ledger-notes", Static))
        assert "Best estimate" in notes
        await pilot.press("escape")

        # F8: the model switch redraws the profile; no [[flights]], no flight selector.
        await pilot.press("f8")
        profile = app.screen
        assert isinstance(profile, ProfileScreen) and profile.model == "closed"
        assert not profile.query_one("#profile-flight").display
        events = text(profile.query_one("#profile-events", Static))
        assert _apogee_in(events) == "550 ft" and f"Apogee {_apogee_in(events)}" in summary(app)
        profile.query_one("#profile-model", Select).value = "atmosphere"
        await settle(pilot)
        assert profile.model == "atmosphere"
        events = text(profile.query_one("#profile-events", Static))
        # Independently: scipy's solve_ivp on the library's A8 curve (today's weights, as the
        # measured models fly them), the ISA density above sea level on a 59 °F day.
        curve = find_library_motor("A8-3", "Estes").curve()
        flight = Trajectory(np.array(curve.times_s), np.array(curve.thrusts_oz),
                            0.43 + curve.weight_oz, curve.propellant_oz, 0.33, curve.burn_s + 6.0)
        assert _apogee_in(events) == f"{flight.apogee()[0]:.0f} ft" != "550 ft"
        assert "TR-10's closed form: apogee 550 ft" in events  # dashed beside it
        await pilot.press("m")  # m goes on to the next model, round to the closed form
        assert profile.model == "closed"
        assert _apogee_in(text(profile.query_one("#profile-events", Static))) == "550 ft"
        await pilot.press("escape")


# --------------------------------------------------------------------------- OpenRocket designs


def _sha(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


async def _open(pilot, name: str) -> None:
    """Ctrl+O (discarding the unsaved changes), then type ``name`` in the file picker."""
    await pilot.press("ctrl+o")
    if isinstance(pilot.app.screen, ChoiceScreen):
        await click(pilot, "#choice-discard")
    assert isinstance(pilot.app.screen, OpenScreen)
    await _type(pilot, "#open-path", name)
    await pilot.press("enter")


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_ctrl_o_imports_an_ork_configuration_and_saves_a_worksheet_beside_it(
        tmp_path, monkeypatch):
    name = "A simple model rocket.ork"
    design = tmp_path / name
    shutil.copy(ork.DATA / name, design)
    before = _sha(design)
    (tmp_path / "broken.ork").write_bytes(b"PK\x03\x04 this is no zip archive")
    monkeypatch.chdir(tmp_path)
    app = make_app()
    async with running(app, SIZE) as pilot:
        await type_into(pilot, "empty-weight", "0.5")
        assert app.modified
        # A corrupt design: a message in words, nothing written, the worksheet kept.
        await _open(pilot, "broken.ork")
        assert isinstance(app.screen, MessageScreen)
        words = text(app.screen.query_one(".dialog-message", Static))
        assert "broken.ork" in words and "Nothing was written" in words
        assert "Traceback" not in words
        await pilot.press("enter")
        assert app.worksheet.empty_weight_oz == 0.5 and app.modified
        assert sorted(p.name for p in tmp_path.iterdir()) == [name, "broken.ork"]

        # The design: its configurations in a dialog; the fourth is picked.
        await _open(pilot, name)
        assert isinstance(app.screen, ConfigScreen)
        configs = ork.configurations(name)
        choices = app.screen.query_one("#config-list", OptionList)
        assert choices.option_count == len(configs)
        for _ in range(3):
            await pilot.press("down")
        await pilot.press("enter")
        ws = app.worksheet
        want = configs[3]["stages"][0][0]  # (designation-delay, count) read from the XML
        assert [(s.motor, s.count) for s in ws.stages] == [want]
        assert ws.diameter_in == pytest.approx(ork.max_body_diameter_in(name), abs=5e-4)
        assert app.solution.ok, app.solution.problems
        assert app.session.path is None and name in app.title

        # Ctrl+S asks for a name beside the design: DESIGN-CONFIG.toml.
        await pilot.press("ctrl+s")
        assert isinstance(app.screen, PathScreen)
        offered = app.screen.query_one("#path-input", Input).value
        target = tmp_path / f"A-simple-model-rocket-{want[0]}.toml"
        assert offered == str(target)
        await pilot.press("enter")
        await until(pilot, lambda: target.exists(), "the worksheet to be written")
        assert _sha(design) == before  # the design's bytes are unchanged
        saved = load(target)
        assert [(s.motor, s.count) for s in saved.stages] == [want]
        assert "# Where the numbers come from:" in target.read_text(encoding="utf-8")
        assert app.session.path == target and not app.modified


# --------------------------------------------------------------------------- Experiment 2


class Host(App):
    """Pushes one screen at start and keeps what it dismissed with."""

    def __init__(self, screen):
        super().__init__()
        self.first = screen
        self.result = "not dismissed"

    def on_mount(self) -> None:
        self.push_screen(self.first, callback=self.done)

    def done(self, value) -> None:
        self.result = value


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_experiment_2_adds_a_flight_from_a_log_and_fits_its_trace(tmp_path):
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, cd=0.75,
                           stages=(("B6-4", 1, None),))
    ws = load(path)
    screen = MeasureCdScreen(ws, tmp_path)
    rocket = screen.rocket
    # A flight at a KNOWN C_D, flown by solve_ivp on the library's B6 curve (an input).
    curve = find_library_motor("B6-4").curve()
    true_cd = 0.75
    flight = Trajectory(np.array(curve.times_s), np.array(curve.thrusts_oz),
                        rocket.lift_off_weight_oz, rocket.stages[0].propellant_oz,
                        true_cd * rocket.area_in2, curve.burn_s + 4.0)
    (tmp_path / "logs").mkdir()
    write_log(tmp_path / "logs" / "flight-1.csv", flight)
    outside = tmp_path.parent / f"{tmp_path.name}-outside.csv"
    write_log(outside, flight)
    app = Host(screen)
    async with running(app, SIZE) as pilot:
        await settle(pilot)
        # A log outside the worksheet's folder is refused in words.
        await _type(pilot, "#flight-log", str(outside))
        await pilot.press("enter")
        assert screen.flights == []
        assert "outside the worksheet's folder" in text(screen.query_one("#flight-error", Static))
        # A typed flight, then the log.
        await _type(pilot, "#flight-apogee", "300")
        await pilot.press("enter")
        await _type(pilot, "#flight-log", "logs/flight-1.csv")
        await pilot.press("enter")
        assert [f.log for f in screen.flights] == [None, "logs/flight-1.csv"]
        logged = screen.flights[1]
        assert logged.apogee_ft == pytest.approx(flight.apogee()[0], abs=5.0)
        table = screen.query_one("#flights", DataTable)
        assert [str(table.get_row_at(k)[1]) for k in range(2)] == ["typed", "log"]
        # C_D from the log's whole coast: the true one back, within 3 %.
        assert screen.traces is not None and screen.traces.flights == 1
        assert screen.traces.cd_mean == pytest.approx(true_cd, rel=0.03)
        assert "C_D (trace)" in [str(c.label) for c in table.columns.values()]
        assert "From the logs' whole coasts" in text(screen.query_one("#cd-summary", Static))
        await pilot.press("escape")
        await settle(pilot)
        assert [f.get("log") for f in app.result["flights"]] == [None, "logs/flight-1.csv"]

        # F8's flight selector, shown now the worksheet keeps [[flights]].
        ws.extra.update(app.result)
        profile = ProfileScreen(solve(ws, tmp_path), base_dir=tmp_path)
        app.push_screen(profile)
        await settle(pilot)
        chooser = profile.query_one("#profile-flight", Select)
        assert chooser.display
        chooser.value = 2
        await settle(pilot)
        events = text(profile.query_one("#profile-events", Static))
        # The log's trace over the prediction, with the differences (studies.measured).
        assert "measured: flight 2, log logs/flight-1.csv" in events
        import re
        shown = float(re.search(r"measured (\d+) ft: prediction − measurement", events)[1])
        assert abs(shown - logged.apogee_ft) <= 2  # the log's apogee, levelled on its pad


async def test_the_summary_shows_openrockets_apogee_beside_the_models(tmp_path):
    from tests.helpers.app import running, summary
    from tests.helpers.paths import DATA
    from tr10tui.app import make_app
    from tr10tui.cli import main

    out = tmp_path / "simple.toml"
    assert main(["import-ork", str(DATA / "openrocket" / "A simple model rocket.ork"),
                 "--config", "4", "-o", str(out)]) == 0
    import tomllib

    stored = tomllib.loads(out.read_text(encoding="utf-8"))["openrocket"]["max_altitude_ft"]
    async with running(make_app(out)) as pilot:  # noqa: F841
        shown = summary(pilot.app)
        assert f"OpenRocket {stored:.0f} ft" in shown
        model = pilot.app.solution.results["apogee_ft"]
        assert f"(TR-10 {100 * (model - stored) / stored:+.0f}%)" in shown


def _eng_figures(path) -> dict:
    """A RASP .eng file read here, on its own: the header's delays and masses, and the
    curve's impulse (trapezoids from the implied 0,0) over its burn time (the last point)."""
    lines = [ln.split(";")[0].strip() for ln in path.read_text().splitlines()]
    lines = [ln for ln in lines if ln]
    head = lines[0].split()
    points = [(0.0, 0.0)] + [tuple(map(float, ln.split())) for ln in lines[1:]]
    impulse = sum((t1 - t0) * (f0 + f1) / 2
                  for (t0, f0), (t1, f1) in zip(points, points[1:], strict=False))
    burn = points[-1][0]
    oz_per_kg = 1000 / 28.349523125
    return {"delays": [int(d) for d in head[3].split("-")], "burn_s": burn,
            "thrust_ozf": impulse / burn / 0.27801385,  # 1 ozf = 0.27801385 N
            "propellant_oz": float(head[4]) * oz_per_kg, "weight_oz": float(head[5]) * oz_per_kg}


async def test_blank_motor_figures_show_the_data_sets_own():
    """A blank thrust, burn time or weight stands for the motor's figure in the worksheet's
    data set: on today's motors, the library file's, as the solve flies them, not TR-10's."""
    from tests.helpers.paths import ROOT

    eng = _eng_figures(ROOT / "tr10tui" / "catalog" / "thrustcurve" / "Estes_A8.eng")
    app = make_app()  # the sample problem: the report's figures (28 ozf for the A8)
    async with running(app, SIZE) as pilot:
        assert app.query_one("#stage-1-thrust", Input).placeholder == "28"
        app.query_one("#stage-1-motor").focus()
        await pilot.press("enter")
        await pilot.press("ctrl+t")  # today's motors: the library's Estes A8, delay 3
        await settle(pilot)
        app.screen.query_one("#motor-choose", Button).press()
        await settle(pilot)
        assert app.worksheet.motor_data == "current" and app.worksheet.stages[0].motor == "A8-3"
        flown = app.solution.inputs.stages[0].motor
        for input_id, key, attr in (("stage-1-thrust", "thrust_ozf", "thrust_oz"),
                                    ("stage-1-burn", "burn_s", "burn_s"),
                                    ("stage-1-motor-weight", "weight_oz", "weight_oz"),
                                    ("stage-1-propellant", "propellant_oz", "propellant_oz")):
            entry = app.query_one("#" + input_id, Input)
            assert entry.value == ""
            shown = float(entry.placeholder)
            assert shown == pytest.approx(eng[key], rel=1e-3), input_id
            assert shown == pytest.approx(getattr(flown, attr), rel=1e-3), input_id
        hint = field_of(app, "stage-1-motor").info
        assert hint == "delays " + ", ".join(map(str, eng["delays"])) + " s"
