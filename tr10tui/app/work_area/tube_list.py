"""The list of body tubes the tube field opens (:class:`~.pickers.TubeChoice`): the
catalogue's tubes and "(typed diameter)", the current one highlighted.  Loaded when first
opened, with its option list."""

from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widgets import Label, OptionList
from textual.widgets.option_list import Option

from tr10tui.app.work_area.pickers import TYPED_DIAMETER as TYPED  # as the field says it


class TubeListScreen(ModalScreen[tuple[str | None] | None]):
    """Choose a tube: dismisses with (name,), (None,) for a typed diameter, or None (escape)."""

    BINDINGS = [Binding("escape", "dismiss(None)", "Cancel")]

    DEFAULT_CSS = """
    TubeListScreen { align: center middle; }
    TubeListScreen > Vertical {
        width: 44; max-width: 100%; height: auto; max-height: 90%;
        border: round $primary; background: $surface; padding: 0 1;
    }
    TubeListScreen OptionList { height: auto; max-height: 20; border: none; }
    """

    def __init__(self, options: list[tuple[str, str]], current: str | None):
        super().__init__()
        self.options = [(TYPED, None), *options]
        self.current = current

    def compose(self):
        with Vertical():
            yield Label("Body tube (Enter chooses, Esc cancels)")
            yield OptionList(*(Option(label) for label, _ in self.options), id="tube-list")

    def on_mount(self) -> None:
        found = self.query_one(OptionList)
        found.highlighted = next((i for i, (_, v) in enumerate(self.options) if v == self.current), 0)
        found.focus()

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        self.dismiss((self.options[event.option_index][1],))
