"""The user's motor folder: its .eng motors appear in the motor picker beside the catalogue."""

import shutil
from pathlib import Path

import pytest

from tr10tui.app import make_app
from tr10tui.app.widgets import MotorSelect, file_value, user_motors
from tr10tui.worksheet import sample_problem

DATA = Path(__file__).resolve().parent.parent / "data"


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
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.pause()
        # The broken file is reported in words, and the app carries on.
        assert any("broken.eng" in str(n.message) for n in app._notifications)
        select = app.query_one("#stage-1-motor", MotorSelect)
        value = file_value(str(motor_folder / "Estes_C6_1.eng"), "C6-5")
        assert value in {v for _, v in select._options}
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
