"""A PressLine is pressed by Enter, the space bar and a click, once each; disabled, by none."""

from textual import on
from textual.app import App

from tests.helpers.app import running
from tr10tui.app.work_area.press import PressLine


class Lines(App):
    def __init__(self):
        super().__init__()
        self.pressed: list[str] = []

    def compose(self):
        yield PressLine("First", id="first")
        yield PressLine("Second", id="second", disabled=True)

    @on(PressLine.Pressed)
    def _pressed(self, event: PressLine.Pressed) -> None:
        self.pressed.append(event.control.id)


async def test_enter_space_and_a_click_press_it_and_a_disabled_one_does_nothing():
    app = Lines()
    async with running(app, (40, 5)) as pilot:
        first = app.query_one("#first")
        first.focus()
        await pilot.press("enter")
        await pilot.press("space")
        await pilot.click("#first")
        await pilot.pause()
        assert app.pressed == ["first", "first", "first"]
        second = app.query_one("#second")
        assert not second.focusable  # disabled: Tab passes it by
        await pilot.click("#second")
        second.action_press()
        await pilot.pause()
        assert app.pressed == ["first", "first", "first"]
