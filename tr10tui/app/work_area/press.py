"""A one-line button that costs the start what a Static costs: :class:`PressLine`.

Textual's Button brings 45 rules of CSS, which every widget of the app is then matched
against, and the work area needs one button at start-up (add a stage).  A PressLine looks
as a compact Button does (work_area.tcss), takes the focus, and is pressed by Enter, the
space bar or a click; disabled, it is dimmed and does nothing.
"""

from textual import events
from textual.binding import Binding
from textual.message import Message
from textual.widgets import Static


class PressLine(Static, can_focus=True):
    """A compact one-line button (see the module's notes)."""

    BINDINGS = [Binding("enter,space", "press", "Press", show=False)]

    class Pressed(Message):
        """The line was pressed (``control``: the PressLine)."""

        def __init__(self, line: "PressLine") -> None:
            super().__init__()
            self.line = line

        @property
        def control(self) -> "PressLine":
            return self.line

    def action_press(self) -> None:
        if not self.disabled:
            self.post_message(self.Pressed(self))

    async def on_click(self, event: events.Click) -> None:
        event.stop()
        self.action_press()
