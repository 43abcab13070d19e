"""The user's motor folder: its .eng motors appear in the motor picker beside the catalogue."""

import shutil

import pytest

from tests.helpers.app import running, step_text
from tests.helpers.paths import DATA
from tr10tui.app import make_app
from tr10tui.app.work_area.pickers import MotorChoice, file_value, user_motors
from tr10tui.worksheet import sample_problem


@pytest.fixture
def motor_folder(tmp_path, monkeypatch):
    folder = tmp_path / "motors"
    folder.mkdir()
    shutil.copy(DATA / "Estes_C6_1.eng", folder)
    (folder / "broken.eng").write_text("; header only\nC6 18 70 0-3-5-7 0.0108 0.0231 Estes\n")
    monkeypatch.setenv("TR10TUI_MOTOR_DIR", str(folder))
    user_motors.cache_clear()
    yield folder
    user_motors.cache_clear()


async def test_a_downloaded_curve_can_be_picked_and_flies(motor_folder):
    app = make_app(worksheet=sample_problem())
    async with running(app, (120, 40)) as pilot:
        # The broken file is reported in words, and the app carries on.
        assert any("broken.eng" in str(n.message) for n in app._notifications)
        assert __import__("gc").isenabled()  # the start's pause is over (tr10tui.app.startup)
        select = app.query_one("#stage-1-motor", MotorChoice)
        value = file_value(str(motor_folder / "Estes_C6_1.eng"), "C6-5")
        assert value in {v for _, v in user_motors().options}  # the picker's list has it
        select.value = value
        await pilot.pause()
        stage = app.worksheet.stages[0]
        assert stage.motor_file == str(motor_folder / "Estes_C6_1.eng")
        assert stage.motor == "C6-5"
        sol = app.solution
        assert sol.ok, sol.problems
        # The curve's own figures: 8.817 N·s over 1.86 s (tests/data/MOTORS-SOURCES.md),
        # 10.8 g of propellant in a 23.1 g motor.
        assert sol.stages[0].burn_s == pytest.approx(1.86)
        assert sol.stages[0].propellant_oz == pytest.approx(10.8 / 28.349523125)
        assert sol.verdict.delay_s == 5
        assert app.modified


async def test_a_plugged_top_stage_and_a_thrust_curve_rocket():
    from tr10tui.app.session import Session
    from tr10tui.worksheet import Stage
    from tr10tui.worksheet.curve_flight import thrust_curve_flight

    # A plugged top stage opens and says it has no ejection charge.
    app = make_app(DATA / "motor_files" / "plugged.toml")
    async with running(app, (120, 40)) as pilot:
        assert app.solution.ok and app.solution.verdict.kind == "plugged"
        assert app.solution.results["delay_s"] is None
        await pilot.press("f8")  # the profile still flies to apogee
        assert type(app.screen).__name__ == "ProfileScreen"
        await pilot.press("escape")

        # A rocket flying a real thrust curve shows the curve's flight beside the apogee.
        ws = sample_problem().copy(stages=[Stage(motor="C6-5", motor_file=str(DATA / "Estes_C6_1.eng"))])
        await app.show_session(Session(ws))
        await pilot.pause()
        assert app.solution.ok, app.solution.problems
        curve = thrust_curve_flight(app.solution, app.base_dir)
        note = next(n for n in app.solution.step("7").notes if n.startswith("With the real thrust curve"))
        assert f"apogee {curve['apogee_ft']:.0f} ft" in note
        assert note in step_text(app, "7")  # shown beside the apogee
        # The closed form and the curve agree within the few percent issue 7 expects.
        assert abs(curve["difference_percent"]) < 2.0
