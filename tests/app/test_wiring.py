"""The figures, the flight profile and the studies open from the work area with one key."""

from tr10tui.app import make_app
from tr10tui.app.figures import FigureScreen, ProfileScreen
from tr10tui.app.studies import StudiesMenu
from tr10tui.worksheet import sample_problem


async def test_f7_f8_f9_open_figure_profile_and_studies():
    app = make_app(worksheet=sample_problem())
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        await pilot.press("f7")
        await pilot.pause()
        assert isinstance(app.screen, FigureScreen)
        await pilot.press("escape")
        await pilot.pause()
        await pilot.press("f8")
        await pilot.pause()
        assert isinstance(app.screen, ProfileScreen)
        await pilot.press("escape")
        await pilot.pause()
        await pilot.press("f9")
        await pilot.pause()
        assert isinstance(app.screen, StudiesMenu)
        await pilot.press("escape")
        await pilot.pause()
        assert app.screen is app.screen_stack[0]


async def test_f7_opens_the_chart_of_the_focused_step():
    app = make_app(worksheet=sample_problem())
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        app.query_one("#cd").focus()  # step 2: C_D, read off Figure 2
        await pilot.press("f7")
        await pilot.pause()
        assert isinstance(app.screen, FigureScreen)
        assert "Figure 2" in app.screen.query_one("#figure-title").render().plain


async def test_profile_refused_in_words_while_the_worksheet_has_problems():
    app = make_app(worksheet=sample_problem().copy(empty_weight_oz=-1.0))
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        await pilot.press("f8")
        await pilot.pause()
        assert app.screen is app.screen_stack[0]
        assert any("needs a worksheet without problems" in str(n.message)
                   for n in app._notifications)


async def test_tab_reaches_the_chart_steps_and_f7_opens_their_figures():
    app = make_app(worksheet=sample_problem())
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        for step, figure in (("step-4", "Figure 5A"), ("step-6", "Figure 11A"),
                             ("step-8", "Figure 11B")):
            app.query_one(f"#{step}").focus()
            await pilot.press("f7")
            await pilot.pause()
            assert isinstance(app.screen, FigureScreen)
            assert figure in app.screen.query_one("#figure-title").render().plain
            await pilot.press("escape")
            await pilot.pause()
        # Keyboard alone: Tab from the last field of step 3 lands on step 4.
        app.query_one("#site-temperature").focus()
        await pilot.press("tab")
        assert app.focused.id == "step-4"


async def test_the_studies_menu_takes_the_keyboard_at_once():
    app = make_app(worksheet=sample_problem())
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        await pilot.press("f9")
        await pilot.pause()
        assert isinstance(app.screen, StudiesMenu)
        await pilot.press("down", "enter")  # the second entry: Experiment 2
        await pilot.pause()
        assert type(app.screen).__name__ == "MeasureCdScreen"


async def test_saving_an_edited_example_leaves_out_the_reports_readings(tmp_path):
    from tr10tui.worksheet import load, save

    original = tmp_path / "example.toml"
    save(sample_problem(), original)
    app = make_app(original)
    async with app.run_test(size=(100, 32)) as pilot:
        await pilot.pause()
        app.query_one("#title").value = "Renamed"  # the rocket itself is unchanged
        await pilot.pause()
        await pilot.press("ctrl+s")  # opened from a file: saves there without asking
        await app.workers.wait_for_complete()
        await pilot.pause()
        assert load(original).report["apogee_ft"] == 571
        app.query_one("#empty-weight").value = "0.9"  # now it is another rocket
        await pilot.pause()
        await pilot.press("ctrl+s")
        await app.workers.wait_for_complete()
        await pilot.pause()
    assert load(original).report == {}
    assert load(original).empty_weight_oz == 0.9
