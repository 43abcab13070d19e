"""The footer of the work area: the keys that fit its width, the most important first.

Textual's footer shows every key in one row and cuts the row where the terminal ends
(at 80 columns the keys after F1 were lost), and it makes its keys again at every
change of focus (each Tab through the fields).  This one shows the keys that fit,
chosen in the app's order of importance (``FOOTER_RANK``: a tuple of action names) and
shown in the order of the bindings, and draws them again only when that choice or a
key's state changes.  Every key, shown or not, is in the F1 help and the palette.

It is one widget that draws the keys as Textual's compact footer does (the same cells,
colours and places), not a widget per key: each of those was styled three times over (it
and its two parts), which was a tenth of the start.  A click on a key presses it (a key
that is off rings the bell), and the key under the mouse is highlighted with its words as
the tooltip.
"""

from rich.cells import cell_len
from textual import events
from textual.color import Color
from textual.content import Content
from textual.screen import Screen
from textual.style import Style
from textual.widget import Widget

#: Columns of a key in the compact footer besides its key and words: the space
#: between them and the margin after it.
_KEY_EXTRA = 2
#: Columns of the palette's key besides its key and words: its border and the space.
_PALETTE_EXTRA = 3


class KeysFooter(Widget):
    """The keys that fit, drawn as Textual's compact footer draws them (see the module's
    notes), in one widget: Textual's is a widget per key, each styled three times over."""

    ALLOW_SELECT = False
    show_command_palette = True

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self._shown: tuple | None = None
        #: (first column, end column, binding, enabled, tooltip) of each key as drawn.
        self._spans: list[tuple[int, int, object, bool, str]] = []
        self._hover: int | None = None

    def _width(self) -> int:
        return self.size.width or self.app.size.width

    def _palette(self, active: dict):
        """The palette's (binding, enabled, tooltip) in ``active`` (the screen's active
        bindings), or None."""
        if not (self.show_command_palette and self.app.ENABLE_COMMAND_PALETTE):
            return None
        found = active.get(self.app.COMMAND_PALETTE_BINDING)
        return None if found is None else (found[1], found[2], found[3])

    def fitting(self, active: dict | None = None) -> list[tuple]:
        """The (binding, enabled, tooltip) of the keys shown: those that fit the footer's
        width, chosen most important first, in the order of the bindings."""
        active = self.screen.active_bindings if active is None else active
        palette_key = self.app.COMMAND_PALETTE_BINDING
        keys, seen = [], set()
        for key, (_, binding, enabled, tooltip) in active.items():
            if binding.show and key != palette_key and binding.action not in seen:
                seen.add(binding.action)
                keys.append((binding, enabled, tooltip))
        rank = {action: k for k, action in enumerate(getattr(self.app, "FOOTER_RANK", ()))}
        room = self._width()
        palette = self._palette(active)
        if palette is not None:
            room -= self._cells(palette[0]) + _PALETTE_EXTRA
        chosen = set()
        for i, (binding, _, _) in sorted(enumerate(keys),
                                         key=lambda item: (rank.get(item[1][0].action, len(rank)),
                                                           item[0])):
            need = self._cells(binding) + _KEY_EXTRA
            if need <= room:
                room -= need
                chosen.add(i)
        return [k for i, k in enumerate(keys) if i in chosen]

    def _cells(self, binding) -> int:
        return cell_len(self.app.get_key_display(binding)) + cell_len(binding.description)

    # ------------------------------------------------------------------ showing them

    def on_mount(self) -> None:
        self.screen.bindings_updated_signal.subscribe(self, self.bindings_changed)

    def on_unmount(self) -> None:
        self.screen.bindings_updated_signal.unsubscribe(self)

    def _state(self) -> tuple:
        """What the footer shows: each key (binding, enabled, tooltip), and the palette's."""
        active = self.screen.active_bindings
        return tuple(self.fitting(active)), self._palette(active)

    def keys_shown(self) -> list[tuple[str, str, bool]]:
        """(key, words, enabled) of each key as last drawn, the palette's last."""
        return [(b.key, b.description, enabled) for _, _, b, enabled, _ in self._spans]

    def bindings_changed(self, screen: Screen) -> None:
        if not screen.app.app_focus or not self.is_attached or screen is not self.screen:
            return  # as Textual's footer; shown when the app has the focus again
        self._refresh_keys()

    def on_resize(self) -> None:
        self._refresh_keys()

    def _refresh_keys(self) -> None:
        state = self._state()
        if state != self._shown:
            self._shown = state
            self._hover, self.tooltip = None, None  # the keys under the mouse may have moved
            self.refresh()

    def render(self) -> Content:
        if self._shown is None:
            self._shown = self._state()
        keys, palette = self._shown
        variables = self.app.theme_variables
        key_style = f"bold {variables['footer-key-foreground']}"
        words_style = variables["footer-description-foreground"]
        hover = Style(background=Color.parse(variables["block-hover-background"]))
        parts, spans, column = [], [], 0

        def add(binding, enabled, tooltip, *, lead: Content | None = None):
            nonlocal column
            start = column
            shown = Content.assemble(
                (self.app.get_key_display(binding), key_style),
                (f" {binding.description}", words_style))
            if not enabled:
                shown = shown.stylize("dim")
            if self._hover == len(spans):
                shown = shown.stylize(hover)
            if lead is not None:
                parts.append(lead)
                column += lead.cell_length
                start = column
            parts.append(shown)
            column += shown.cell_length
            spans.append((start, column, binding, enabled, tooltip))

        for binding, enabled, tooltip in keys:
            add(binding, enabled, tooltip)
            parts.append(Content(" "))
            column += 1
        if palette is not None:
            binding, enabled, tooltip = palette
            width = self.content_region.width
            room = width - column - self._cells(binding) - _PALETTE_EXTRA
            bar = Style(foreground=self.background_colors[1].blend(Color.parse(
                variables["foreground"]), 0.2))
            add(binding, enabled, tooltip or binding.description,
                lead=Content.assemble(" " * max(0, room), Content("▏").stylize(bar)))
        self._spans = spans
        return Content.assemble(*parts)

    def _key_at(self, x: int) -> int | None:
        return next((i for i, (start, end, *_) in enumerate(self._spans) if start <= x < end),
                    None)

    def on_mouse_move(self, event: events.MouseMove) -> None:
        found = self._key_at(event.x)
        if found != self._hover:
            self._hover = found
            self.tooltip = self._spans[found][4] if found is not None else None
            self.refresh()

    def on_leave(self) -> None:
        if self._hover is not None:
            self._hover = None
            self.refresh()

    def on_mouse_down(self, event: events.MouseDown) -> None:
        found = self._key_at(event.x)
        if found is None:
            return
        _, _, binding, enabled, _ = self._spans[found]
        if enabled:
            self.app.simulate_key(binding.key)
        else:
            self.app.bell()
