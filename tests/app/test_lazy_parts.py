"""An entry field styles its cursor, placeholder and selection only when it draws them, and
draws them as Textual's own Input does: the same cells, the same colours, in every theme."""

from dataclasses import replace

import pytest
from textual.app import App
from textual.containers import Vertical
from textual.screen import Screen
from textual.theme import BUILTIN_THEMES
from textual.widgets import Input

from tests.helpers.app import running, settle
from tr10tui.app.work_area.field import FieldInput


class Pair(Screen):
    """A FieldInput and a plain compact Input, alike in all else, one above the other."""

    CSS = "Input { width: 20; }"

    def compose(self):
        with Vertical():
            yield FieldInput("title", placeholder="placeholder text", id="lazy")
            yield Input(placeholder="placeholder text", compact=True, id="plain")

    def field_typed(self, entry, text: str) -> None:
        pass


class PairApp(App):
    def on_mount(self) -> None:
        # textual-dark with other colours for the cursor and the selection alone: a change
        # to it leaves the fields' own styles as they were.
        self.register_theme(replace(BUILTIN_THEMES["textual-dark"], name="red-cursor", variables={
            "input-cursor-background": "#ff0000", "input-selection-background": "#00ff00"}))

    def get_default_screen(self):
        return Pair()


def _cells(widget) -> list[tuple[str, object]]:
    """The widget's one line as drawn: each cell's text and its style."""
    strip = widget.render_line(0)
    return [(seg.text, seg.style) for seg in strip]


async def _drawn(pilot, widget, value: str, *, focus: bool = False, cursor: int | None = None,
                 select: bool = False) -> list:
    """``widget``'s line with ``value`` in it, focused (a steady cursor at ``cursor``, or
    all of it selected) or not."""
    widget.value = value
    widget.cursor_blink = False
    if focus:
        widget.focus()
    else:
        pilot.app.set_focus(None)
    await settle(pilot)
    if select:
        widget.select_all()
    elif cursor is not None:
        widget.cursor_position = cursor
    await settle(pilot)
    return _cells(widget)


STATES = {
    "empty: the placeholder": dict(value=""),
    "empty and focused: the cursor on the placeholder": dict(value="", focus=True),
    "typed": dict(value="12.5 oz"),
    "typed, the cursor inside": dict(value="12.5 oz", focus=True, cursor=2),
    "typed, the cursor at the end": dict(value="12.5 oz", focus=True, cursor=7),
    "typed and selected": dict(value="12.5 oz", focus=True, select=True),
}


async def test_the_parts_are_styled_only_when_drawn():
    app = PairApp()
    async with running(app, (40, 6)):
        lazy, plain = app.query_one("#lazy", Input), app.query_one("#plain", Input)
        # Textual styles none of the field's parts as it is mounted; the Input has all four.
        assert lazy._get_component_classes() == frozenset()
        assert set(plain._component_styles) == set(Input.COMPONENT_CLASSES)
        # Drawn: its placeholder (it is empty) and its cursor (it has the focus); no more.
        assert app.focused is lazy
        assert set(lazy._component_styles) == {"input--placeholder", "input--cursor"}


@pytest.mark.parametrize("themes", [["textual-dark"], ["textual-light"], ["nord"],
                                    ["textual-dark", "textual-light", "gruvbox"],
                                    ["textual-dark", "red-cursor"], ["ansi"]])
async def test_the_parts_look_as_an_inputs_do(themes):
    """In a theme, and after a change of theme (new colours for the parts: they are styled
    again); "ansi": the terminal's own colours, the parts' `:ansi` rules."""
    app = PairApp(ansi_color=themes == ["ansi"])
    async with running(app, (40, 6)) as pilot:
        lazy, plain = app.query_one("#lazy", Input), app.query_one("#plain", Input)
        for theme in themes:
            if theme != "ansi":
                app.theme = theme
            for what, state in STATES.items():
                assert (await _drawn(pilot, lazy, **state)
                        == await _drawn(pilot, plain, **state)), f"{what} in {theme}"


async def test_a_theme_that_changes_only_the_parts_redraws_them():
    app = PairApp()
    async with running(app, (40, 6)) as pilot:
        drawn = []
        for widget in (app.query_one("#lazy", Input), app.query_one("#plain", Input)):
            app.theme = "textual-dark"
            await _drawn(pilot, widget, "12.5 oz", focus=True, cursor=2)
            app.theme = "red-cursor"  # the field keeps the focus: nothing else restyles it
            await settle(pilot)
            drawn.append(_cells(widget))
        assert drawn[0] == drawn[1]
        assert any(style.bgcolor.name == "#ff0000" for _text, style in drawn[0])
