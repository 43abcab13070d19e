"""The work area's title line: the file and the rocket's name centred, following edits, and
the icon at its left opening the command palette (as Textual's Header did)."""

from textual.command import CommandPalette

from tests.helpers.app import WORKSHEETS, running, text, type_into, until
from tr10tui.app import make_app
from tr10tui.app.work_area.title_bar import ICON_COLUMNS, RIGHT_COLUMNS


async def test_the_title_line_follows_the_file_and_the_rocket_and_opens_the_palette():
    app = make_app(WORKSHEETS / "astron-alpha.toml")
    async with running(app, (100, 30)) as pilot:
        bar = app.screen.query_one("TitleBar")
        line = text(bar)
        assert line.startswith(" ▲") and "astron-alpha.toml — Astron Alpha" in line
        # Centred between the icon's columns and the space that balances them.
        words = "astron-alpha.toml — Astron Alpha"
        middle = 100 - ICON_COLUMNS - RIGHT_COLUMNS
        assert line.index(words) == ICON_COLUMNS + (middle - len(words)) // 2
        await type_into(pilot, "title", "Beta")
        await until(pilot, lambda: "astron-alpha.toml * — Beta" in text(bar), "the new title")
        await pilot.click(bar, offset=(2, 0))  # the icon
        await until(pilot, lambda: isinstance(app.screen, CommandPalette), "the palette")
