"""A field that shows one value and opens a list to change it: :class:`Choice`.

Drawn as a compact Select is (the value, and ▼ at the right), but one widget: a Select is
five more widgets and an option list, and its 29 rules of CSS, which every widget of the
app is matched against as it is styled.  The work area's two, the stage's motor and the
body tube, open a screen of their own to choose from (the motor picker, the tube list),
loaded when first opened.
"""

from textual import events
from textual.binding import Binding
from textual.content import Content
from textual.message import Message
from textual.style import Style
from textual.widgets import Static

from tr10tui.app.work_area.cached import StyledWhenMounted


class Choice(StyledWhenMounted, Static, can_focus=True):
    """A value, shown; Enter, space, ↓ or a click opens what changes it (:meth:`choose`)."""

    BINDINGS = [Binding("enter,space,down", "choose", "Choose", show=False)]

    #: Shown, faint, while there is no value.
    PROMPT = ""

    class Changed(Message):
        """The value changed (``value``: the new one, or None)."""

        def __init__(self, choice: "Choice", value: str | None) -> None:
            super().__init__()
            self.choice = choice
            self.value = value

        @property
        def control(self) -> "Choice":
            return self.choice

    def __init__(self, value: str | None, **kwargs):
        super().__init__(**kwargs)
        self._value = value or None

    @property
    def value(self) -> str | None:
        return self._value

    @value.setter
    def value(self, value: str | None) -> None:
        """Set the value as a choice does: shown, and said (:class:`Changed`) if it changed."""
        value = value or None
        if value != self._value:
            self._value = value
            self.refresh()
            self.post_message(self.Changed(self, value))

    def show_value(self, value: str | None) -> None:
        """Show ``value`` (None: none) without it counting as a choice."""
        self._value = value or None
        self.refresh()

    def label(self, value: str) -> str:
        """The words for ``value``."""
        return value

    def render(self) -> Content:
        fg = self.styles.color
        faint = Style(foreground=self.background_colors[1].blend(fg, 0.5))
        shown = (Content(self.label(self._value)).stylize(Style(foreground=fg))
                 if self._value else Content(self.PROMPT).stylize(faint))
        room = max(0, self.content_region.width - 2)  # the arrow and the space before it
        shown = shown.truncate(room, ellipsis=True)
        return Content.assemble(shown, " " * (room - shown.cell_length), " ",
                                Content("▼").stylize(faint))

    async def on_click(self, event: events.Click) -> None:
        event.stop()
        self.action_choose()

    def action_choose(self) -> None:
        """Open what changes the value (a subclass's)."""
        raise NotImplementedError
