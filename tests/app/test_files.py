"""Files in the workbook: save, save as, open, new, the unsaved-changes prompt, failed saves."""

import pytest

from tests.helpers.app import WORKSHEETS, click, results, running, settle, summary, type_into, until
from tr10tui.app import make_app, run_app
from tr10tui.app.dialogs import ChoiceScreen, MessageScreen, OpenScreen, PathScreen
from tr10tui.app.session import Session
from tr10tui.errors import WorksheetFileError
from tr10tui.worksheet import file as io
from tr10tui.worksheet import load, sample_problem


async def _answer_path(pilot, path) -> None:
    """Type ``path`` into the Save-as dialog and press Enter."""
    assert isinstance(pilot.app.screen, PathScreen)
    entry = pilot.app.screen.query_one("#path-input")
    entry.value = str(path)
    await pilot.press("enter")


async def test_save_asks_a_name_the_first_time_then_reopening_gives_the_same_worksheet(tmp_path):
    app = make_app()
    target = tmp_path / "my-rocket.toml"
    async with running(app) as pilot:
        await type_into(pilot, "title", "My rocket")
        assert app.sub_title == "My rocket" and app.modified
        assert "report 571 ft" in results(app, "7")  # a new title keeps the report's readings
        await type_into(pilot, "empty-weight", "0.52")
        await click(pilot, "#add-stage")
        await type_into(pilot, "stage-1-airframe", "0.3")
        assert app.title.endswith("*")
        await pilot.press("ctrl+s")
        await _answer_path(pilot, target)
        assert target.exists()
        assert app.session.path == target and not app.modified
        assert app.title == "my-rocket.toml"
        saved = app.worksheet.copy()
        # A second save writes to the same file without asking.
        await type_into(pilot, "cd", "0.7")
        await pilot.press("ctrl+s")
        assert not isinstance(app.screen, PathScreen)
        assert load(target).cd == 0.7
        saved.cd = 0.7
    assert load(target) == saved
    text = target.read_text()
    assert "[results]" in text and "apogee_ft" in text
    # Reopening shows the same worksheet.
    again = make_app(target)
    async with running(again) as pilot:
        assert again.worksheet == saved
        assert again.query_one("#empty-weight").value == "0.52"
        assert again.query_one("#stage-1-airframe").value == "0.3"
        assert again.query_one("#title").value == "My rocket"
        assert not again.modified


async def test_save_as_and_replacing_a_file_then_quitting_asks_nothing(tmp_path):
    first, second = tmp_path / "a.toml", tmp_path / "b.toml"
    second.write_text("not a worksheet")
    app = make_app(WORKSHEETS / "astron-alpha.toml")
    async with running(app) as pilot:
        app.session.path = first  # pretend it was opened from a copy
        await pilot.press("f2")
        await _answer_path(pilot, second)
        assert isinstance(app.screen, ChoiceScreen)  # b.toml exists: replace it?
        await click(pilot, "#choice-replace")
        assert app.session.path == second
        assert load(second) == load(WORKSHEETS / "astron-alpha.toml")
        # Nothing unsaved: quitting asks no question.
        await pilot.press("ctrl+q")
    assert app.return_code == 0


async def test_quitting_with_unsaved_changes_asks_first():
    app = make_app()
    async with running(app) as pilot:
        await type_into(pilot, "empty-weight", "0.5")
        await pilot.press("ctrl+q")
        assert isinstance(app.screen, ChoiceScreen)
        assert "not saved" in str(app.screen.query_one(".dialog-message").render())
        await pilot.press("escape")  # cancel: keep working
        assert not isinstance(app.screen, ChoiceScreen) and app.is_running
        assert app.worksheet.empty_weight_oz == 0.5
        await pilot.press("ctrl+q")
        await click(pilot, "#choice-discard")
    assert app.return_code == 0


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_new_with_unsaved_changes_can_save_first_then_open_through_the_file_picker(
        tmp_path, monkeypatch):
    target = tmp_path / "kept.toml"
    good = tmp_path / "scrambler.toml"
    good.write_bytes((WORKSHEETS / "scrambler.toml").read_bytes())
    bad = tmp_path / "broken.toml"
    bad.write_text('format = "tr10tui-worksheet"\nversion = 1\n[rocket\n')
    monkeypatch.chdir(tmp_path)
    app = make_app()
    async with running(app) as pilot:
        await type_into(pilot, "empty-weight", "0.5")
        await pilot.press("ctrl+n")
        assert isinstance(app.screen, ChoiceScreen)
        await click(pilot, "#choice-save")
        await _answer_path(pilot, target)
        assert load(target).empty_weight_oz == 0.5
        # Then the new worksheet: the sample problem again.
        assert app.worksheet.empty_weight_oz == 0.43 and app.session.path is None
        assert app.query_one("#empty-weight").value == "0.43"
        assert "Apogee 550 ft" in summary(app)

        # Open through the file picker (the working folder's files).
        await pilot.press("ctrl+o")
        assert isinstance(app.screen, OpenScreen)
        app.screen.query_one("#open-path").value = "scrambler.toml"
        app.screen.query_one("#open-path").focus()
        await pilot.press("enter")
        assert app.session.path == good and app.worksheet.stages[0].count == 3
        assert "Apogee 1077 ft" in summary(app)  # docs/model.md §6.1: 1077.3 ft
        # A broken file: said in a dialog; the open worksheet stays.
        await pilot.press("ctrl+o")
        app.screen.query_one("#open-path").value = str(bad)
        app.screen.query_one("#open-path").focus()
        await pilot.press("enter")
        assert isinstance(app.screen, MessageScreen)
        assert "not a valid TOML file" in str(app.screen.query_one(".dialog-message").render())
        await pilot.press("enter")
        assert app.session.path == good and "Apogee 1077 ft" in summary(app)


async def test_a_save_that_cannot_be_made_says_why_and_keeps_the_worksheet(tmp_path, monkeypatch):
    target = tmp_path / "r.toml"
    app = make_app(worksheet=sample_problem(), path=target)
    async with running(app) as pilot:
        # A field holding text is not saved.
        await type_into(pilot, "empty-weight", "0.4x")
        await pilot.press("ctrl+s")
        assert isinstance(app.screen, MessageScreen)
        said = str(app.screen.query_one(".dialog-message").render())
        assert "not a number" in said and "'0.4x'" in said
        await pilot.press("enter")
        assert not target.exists() and app.modified
        assert app.query_one("#empty-weight").value == "0.4x"

        # A new worksheet: the folder is gone (a removed file's folder, an unplugged stick).
        await app.show_session(Session.new())
        await type_into(pilot, "empty-weight", "0.61")
        await pilot.press("ctrl+s")
        await _answer_path(pilot, tmp_path / "gone" / "rocket.toml")
        assert isinstance(app.screen, MessageScreen)
        said = str(app.screen.query_one(".dialog-message").render())
        assert "does not exist" in said and "still open" in said
        await pilot.press("enter")
        assert app.modified and app.session.path is None
        assert app.worksheet.empty_weight_oz == 0.61
        assert app.query_one("#empty-weight").value == "0.61"
        # A full disk.
        app.session.path = tmp_path / "rocket.toml"

        def full(*args, **kwargs):
            raise WorksheetFileError(f"{app.session.path}: cannot save: No space left on device")

        monkeypatch.setattr(io, "save", full)
        await pilot.press("ctrl+s")
        assert isinstance(app.screen, MessageScreen)
        assert "No space left" in str(app.screen.query_one(".dialog-message").render())
        await pilot.press("enter")
        assert app.modified and app.title.endswith("*")
        assert not (tmp_path / "rocket.toml").exists()
        assert app.worksheet.empty_weight_oz == 0.61


def test_run_app_reports_a_file_it_cannot_read_on_stderr(tmp_path, capsys):
    missing = tmp_path / "nope.toml"
    assert run_app(str(missing)) == 2
    err = capsys.readouterr().err
    assert err.startswith("tr10tui: ") and "nope.toml" in err and err.count("\n") == 1
    bad = tmp_path / "bad.toml"
    bad.write_text("format = 3\n")
    assert run_app(str(bad)) == 2
    assert "Traceback" not in capsys.readouterr().err


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_the_command_palette_opens_an_example_as_a_new_worksheet():
    from textual.command import CommandList

    from tr10tui import examples

    app = make_app()
    async with running(app) as pilot:
        example = next(e for e in examples.examples() if e.name == "two-stage.toml")
        await pilot.press("ctrl+p")
        await pilot.press(*example.path.stem)
        results = app.screen.query_one(CommandList)
        await until(pilot, lambda: results.highlighted is not None
                    and example.title in str(results.get_option_at_index(results.highlighted).prompt),
                    "the palette to offer the example")
        await pilot.press("enter")
        await until(pilot, lambda: app.session.origin == "two-stage.toml", "the example to open")
        assert app.session.path is None and app.session.origin == "two-stage.toml"
        assert app.worksheet == load(example.path)
        assert "from two-stage.toml" in app.title
        assert app.query_one("#step-4-2").display
        # Saving an example asks for a name: the bundled file is never overwritten.
        await pilot.press("ctrl+s")
        assert isinstance(app.screen, PathScreen)
        assert app.screen.query_one("#path-input").value.endswith(".toml")
        await pilot.press("escape")
        assert not isinstance(app.screen, PathScreen)


async def test_a_value_shown_rounded_is_not_taken_for_an_edit(tmp_path):
    """A file's 0.430342335784881 oz shows as 0.4303: opening it changes nothing, and saving
    it keeps every digit (the field used to put its rounded text back into the worksheet)."""
    import tomllib

    path = tmp_path / "precise.toml"
    path.write_text((WORKSHEETS / "sample-problem.toml").read_text(encoding="utf-8").replace(
        "empty_weight_oz = 0.43", "empty_weight_oz = 0.430342335784881"), encoding="utf-8")
    app = make_app(path)
    async with running(app) as pilot:
        await settle(pilot)
        assert app.query_one("#empty-weight").value == "0.4303"
        assert not app.modified and app.worksheet.empty_weight_oz == 0.430342335784881
        app.session.write(path)
    assert tomllib.loads(path.read_text(encoding="utf-8"))["rocket"]["empty_weight_oz"] \
        == 0.430342335784881
