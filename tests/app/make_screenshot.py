"""Write the README's pictures of the work area: tr10tui/app/screenshot-120.svg (the inputs
beside the steps) and screenshot-200.svg (with the focused step's figure beside them).

Run:  python -m tests.app.make_screenshot   (then look at them before committing: render
each to PNG with ``chromium --headless --screenshot``, as docs/ and the notes say)
"""

import asyncio

from textual.widgets import Input

from tests.helpers.app import running, settle, until
from tests.helpers.paths import ROOT
from tr10tui.app import make_app

OUT = ROOT / "tr10tui" / "app"
#: (file, terminal size, the widget focused: its step's figure fills the third pane).
SHOTS = (("screenshot-120.svg", (120, 40), "#step-4"),
         ("screenshot-200.svg", (200, 50), "#step-4"))


async def shoot(name: str, size: tuple[int, int], focus: str) -> None:
    app = make_app()  # the report's sample problem
    async with running(app, size) as pilot:
        for entry in app.query(Input):
            entry.cursor_blink = False
        app.query_one(focus).focus()
        if app.query("#figure-pane"):  # drawn once the focus rests
            pane = app.query_one("#figure-pane")
            await until(pilot, lambda: pane.showing not in (None, "profile"), "the figure")
        await settle(pilot)
        await pilot.wait_for_scheduled_animations()
        await settle(pilot)
        app.save_screenshot(name, path=str(OUT))
    print(OUT / name)


async def main() -> None:
    for name, size, focus in SHOTS:
        await shoot(name, size, focus)


if __name__ == "__main__":
    asyncio.run(main())
