"""The body-tube field opens the list of the catalogue's tubes: Enter chooses one, Esc
changes nothing, and "(typed diameter)" goes back to a typed diameter (the tube's)."""

from tests.helpers.app import running, until
from tr10tui.app import make_app
from tr10tui.app.work_area.tube_list import TYPED, TubeListScreen
from tr10tui.catalog import all_tubes


async def test_the_tube_list_chooses_cancels_and_goes_back_to_a_typed_diameter():
    app = make_app()  # the sample problem: a BT-20
    async with running(app, (100, 30)) as pilot:
        names = [t.name for t in all_tubes()]
        field = app.query_one("#body-tube")
        field.focus()
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, TubeListScreen), "the tube list")
        listed = app.screen.query_one("#tube-list")
        shown = [str(listed.get_option_at_index(i).prompt) for i in range(listed.option_count)]
        assert shown[0] == TYPED and [line.split()[0] for line in shown[1:]] == names
        for line, tube in zip(shown[1:], all_tubes(), strict=True):  # each with its diameter
            assert line.split()[1:] == [f"{tube.diameter_in:g}", "in"], line
        assert listed.highlighted == 1 + names.index("BT-20")
        await pilot.press("down", "enter")
        chosen = names[names.index("BT-20") + 1]
        await until(pilot, lambda: app.worksheet.body_tube == chosen, "the next tube chosen")
        assert app.worksheet.diameter_in is None and app.modified
        assert field.value == chosen and app.focused is field

        await pilot.press("enter")  # again, and Esc: nothing changes
        await until(pilot, lambda: isinstance(app.screen, TubeListScreen), "the tube list")
        await pilot.press("escape")
        await until(pilot, lambda: not isinstance(app.screen, TubeListScreen), "the list gone")
        assert app.worksheet.body_tube == chosen

        diameter = next(t.diameter_in for t in all_tubes() if t.name == chosen)
        await pilot.press("enter")
        await until(pilot, lambda: isinstance(app.screen, TubeListScreen), "the tube list")
        await pilot.press("home", "enter")  # (typed diameter): the tube's, to start from
        await until(pilot, lambda: app.worksheet.body_tube is None, "a typed diameter")
        assert app.worksheet.diameter_in == diameter and field.value is None
        assert "typed diameter" in field.render().plain
        await until(pilot, lambda: app.focused is app.query_one("#diameter"),
                    "the focus where the diameter is typed")
