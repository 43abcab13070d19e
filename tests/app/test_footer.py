"""The footer draws its keys in one line: a click on a key presses it, the key under the
mouse is highlighted with its words as the tooltip, and a key that is off is drawn dim."""

from tests.helpers.app import running, until
from tr10tui.app import make_app


async def test_a_click_presses_the_key_under_it_and_the_hovered_key_says_what_it_does():
    from tr10tui.app.dialogs import HelpScreen

    app = make_app()
    async with running(app, (120, 40)) as pilot:
        footer = app.screen.query_one("KeysFooter")
        spans = {b.key: (start, end, tooltip) for start, end, b, _, tooltip in footer._spans}
        start, end, tooltip = spans["f1"]
        assert footer.render().plain[start:end] == "f1 Help"
        await pilot.hover(footer, offset=(start + 1, 0))
        await until(pilot, lambda: footer.tooltip == tooltip, "the key's words as the tooltip")
        assert "TR-10's instructions" in tooltip
        await pilot.click(footer, offset=(start + 1, 0))
        await until(pilot, lambda: isinstance(app.screen, HelpScreen), "F1's help, by a click")


async def test_a_key_that_is_off_is_drawn_dim():
    import asyncio

    app = make_app()
    async with running(app, (120, 40)) as pilot:
        footer = app.screen.query_one("KeysFooter")
        gate = asyncio.Event()
        app.run_worker(gate.wait(), group="dialog")  # as while a dialog waits for an answer
        app.work_area.refresh_bindings()
        await until(pilot, lambda: any(not on for _, _, on in footer.keys_shown()), "keys off")
        drawn = footer.render()
        for start, _end, binding, enabled, _ in footer._spans:
            dim = [span for span in drawn.spans if span.start <= start < span.end
                   and "dim" in str(span.style)]
            assert bool(dim) == (not enabled), binding.key
        gate.set()
