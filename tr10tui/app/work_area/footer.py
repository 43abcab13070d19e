"""The footer of the work area: the keys that fit its width, the most important first.

Textual's footer shows every key in one row and cuts the row where the terminal ends
(at 80 columns the keys after F1 were lost), and it makes its keys again at every
change of focus (each Tab through the fields).  This one shows the keys that fit,
chosen in the app's order of importance (``FOOTER_RANK``: a tuple of action names) and
shown in the order of the bindings, and makes them again only when that choice or a
key's state changes.  Every key, shown or not, is in the F1 help and the palette.
"""

from rich.cells import cell_len
from textual.screen import Screen
from textual.widgets import Footer
from textual.widgets._footer import FooterKey

#: Columns of a key in the compact footer besides its key and words: the space
#: between them and the margin after it.
_KEY_EXTRA = 2
#: Columns of the palette's key besides its key and words: its border and the space.
_PALETTE_EXTRA = 3


class KeysFooter(Footer):
    """Textual's footer, compact, with the keys that fit (see the module's notes)."""

    def __init__(self, **kwargs) -> None:
        super().__init__(compact=True, **kwargs)
        self._shown: tuple | None = None

    # ------------------------------------------------------------------ which keys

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

    def compose(self):
        # The keys from the start (Textual's footer waits for the screen's first bindings
        # signal, at its first idle: its keys came a frame or two after the rest).
        self._bindings_ready = True
        active = self.screen.active_bindings
        if self._shown is None:
            self._shown = self._state()
        # "-compact" from the start: a FooterKey sets it on itself as it mounts (compact is
        # its default), and a class set then styles the key and its parts again.
        for binding, enabled, tooltip in self.fitting(active):
            yield FooterKey(binding.key, self.app.get_key_display(binding), binding.description,
                            binding.action, classes="-compact", disabled=not enabled,
                            tooltip=tooltip).data_bind(compact=Footer.compact)
        palette = self._palette(active)
        if palette is not None:
            binding, enabled, tooltip = palette
            yield FooterKey(binding.key, self.app.get_key_display(binding), binding.description,
                            binding.action, classes="-command-palette -compact",
                            disabled=not enabled, tooltip=binding.tooltip or binding.description)

    def _state(self) -> tuple:
        """What the footer shows: each key, its words and whether it is on."""
        active = self.screen.active_bindings
        keys = tuple((b.key, b.action, b.description, enabled, tooltip)
                     for b, enabled, tooltip in self.fitting(active))
        return keys, self._palette(active)

    def bindings_changed(self, screen: Screen) -> None:
        self._bindings_ready = True
        if not screen.app.app_focus or not self.is_attached or screen is not self.screen:
            return  # as Textual's footer; shown when the app has the focus again
        self._refresh_keys()

    def on_resize(self) -> None:
        if self._bindings_ready:
            self._refresh_keys()

    def _refresh_keys(self) -> None:
        state = self._state()
        if state != self._shown:
            self._shown = state
            self.call_after_refresh(self.recompose)
