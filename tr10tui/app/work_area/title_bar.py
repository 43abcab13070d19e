"""The work area's title line: the icon that opens the command palette, and the app's title
and sub-title (the file, and the rocket's name) centred, as Textual's Header draws them.

One widget, not Textual's four (the header, its icon, title and clock space): each widget
costs the start its share of styling and layout, and the Header's CSS its parse.
"""

from textual import events
from textual.content import Content
from textual.widget import Widget

#: Columns of the icon at the left (as Textual's HeaderIcon), and of the space at the right
#: that balances it (as its HeaderClockSpace), so the title is centred on the screen.
ICON_COLUMNS, RIGHT_COLUMNS = 8, 10


class TitleBar(Widget):
    """The title line at the top of the work area (see the module's notes)."""

    def __init__(self, icon: str = "▲", **kwargs):
        super().__init__(**kwargs)
        self.icon = icon
        self.tooltip = "The file and the rocket; click ▲ for the command palette"

    def on_mount(self) -> None:
        for obj in (self.app, self.screen):
            self.watch(obj, "title", self.refresh, init=False)
            self.watch(obj, "sub_title", self.refresh, init=False)

    def render(self) -> Content:
        screen, app = self.screen, self.app
        title = screen.title if screen.title is not None else app.title
        sub_title = screen.sub_title if screen.sub_title is not None else app.sub_title
        middle = max(0, self.size.width - ICON_COLUMNS - RIGHT_COLUMNS)
        shown = app.format_title(title, sub_title).truncate(middle, ellipsis=True)
        left = (middle - shown.cell_length) // 2
        return Content.assemble(f" {self.icon}".ljust(ICON_COLUMNS), " " * left, shown)

    async def on_click(self, event: events.Click) -> None:
        if event.x < ICON_COLUMNS and self.app.ENABLE_COMMAND_PALETTE:
            event.stop()
            self.app.action_command_palette()
