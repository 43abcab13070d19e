"""The classroom's palette commands: the worksheet's printed page beside it (never over a
file without asking), and a new practice problem opened in practice mode."""

import re
import shutil

import pytest
from textual.command import CommandList

from tests.helpers.app import WORKSHEETS, running, until
from tr10tui.app import make_app
from tr10tui.app.classroom import practice_worksheet
from tr10tui.app.dialogs import ChoiceScreen, MessageScreen, PathScreen
from tr10tui.app.work_area.practice import AnswerInput, PracticeRow
from tr10tui.pages import key_page, solution_page
from tr10tui.worksheet import solve


async def _choose(pilot, value: str) -> None:
    """Press the button ``value`` of the ChoiceScreen in front."""
    assert isinstance(pilot.app.screen, ChoiceScreen)
    pilot.app.screen.query_one(f"#choice-{value}").press()
    await pilot.pause()


async def _name(pilot, path=None) -> str:
    """Answer the PathScreen in front with ``path`` (None: its suggestion); the suggestion."""
    assert isinstance(pilot.app.screen, PathScreen)
    entry = pilot.app.screen.query_one("#path-input")
    suggestion = entry.value
    if path is not None:
        entry.value = str(path)
    await pilot.press("enter")
    return suggestion


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_print_a_page_writes_beside_the_worksheet_and_asks_before_replacing(tmp_path):
    sheet = tmp_path / "sample-problem.toml"
    shutil.copy(WORKSHEETS / "sample-problem.toml", sheet)
    app = make_app(sheet)
    async with running(app) as pilot:
        titles = [c.title for c in app.get_system_commands(app.screen)]
        assert "Print a page" in titles and "New practice problem" in titles
        # The answer key, under the name offered: beside the worksheet.
        await app.run_action("print_page")
        await pilot.pause()
        await _choose(pilot, "key")
        key = tmp_path / "sample-problem-key.html"
        assert await _name(pilot) == str(key)
        await until(pilot, key.exists, "the page to be written")
        page = key.read_text(encoding="utf-8")
        assert page == key_page(solve(app.worksheet, tmp_path))
        # The report's sample problem in the model (docs/model.md §6.1): apogee 549.5 ft.
        assert "Answer key" in page and "550" in page
        # The solution page under the same name: asked first; Cancel leaves the key.
        await app.run_action("print_page")
        await pilot.pause()
        await _choose(pilot, "B")
        await _name(pilot, "sample-problem-key")  # a name without suffix: .html
        assert isinstance(app.screen, ChoiceScreen) and "exists already" in app.screen.message
        await _choose(pilot, "cancel")
        assert key.read_text(encoding="utf-8") == page
        # Replace: the B page is there now.
        await app.run_action("print_page")
        await pilot.pause()
        await _choose(pilot, "B")
        await _name(pilot, key)
        await _choose(pilot, "replace")
        await until(pilot, lambda: key.read_text(encoding="utf-8") != page, "the page replaced")
        assert key.read_text(encoding="utf-8") == solution_page(solve(app.worksheet, tmp_path))
        # The work area (A) over the worksheet itself: refused, the worksheet unchanged.
        before = sheet.read_bytes()
        await app.run_action("print_page")
        await pilot.pause()
        await _choose(pilot, "A")
        await _name(pilot, sheet)
        assert isinstance(app.screen, MessageScreen) and "worksheet itself" in app.screen.message
        await pilot.press("enter")
        assert sheet.read_bytes() == before
        assert sorted(p.name for p in tmp_path.iterdir()) == ["sample-problem-key.html",
                                                             "sample-problem.toml"]


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_a_new_practice_problem_opens_in_practice_mode_from_the_palette():
    app = make_app()
    async with running(app, size=(100, 40)) as pilot:
        await pilot.press("ctrl+p", *"practice problem")
        results = app.screen.query_one(CommandList)
        await until(pilot, lambda: results.highlighted is not None and "New practice problem"
                    in str(results.get_option_at_index(results.highlighted).prompt),
                    "the palette to offer the command")
        await pilot.press("enter")
        await until(pilot, lambda: "practice problem" in app.worksheet.title, "the problem")
        await pilot.pause()
        found = re.search(r"\((?:practice problem), (\w+), seed (\d+)\)$", app.worksheet.title)
        assert found, app.worksheet.title
        kind, seed = found[1], int(found[2])
        # The seed makes it again (tr10tui problem-set --seed makes the same rockets).
        ws, again_kind = practice_worksheet(seed)
        assert (kind, ws) == (again_kind, app.worksheet)
        assert app.solution.ok and app.session.path is None
        assert f"seed {seed}" in app.title
        assert app.work_area.practice.on and app.query(PracticeRow)
        assert isinstance(app.focused, AnswerInput) and app.focused.parent.key[0] == "1"
