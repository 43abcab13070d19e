"""An entry field of the work area: its label, the control, the unit, and a hint or a problem.

A keystroke in a :class:`FieldInput` goes straight to the screen's
:meth:`~tr10tui.app.work_area.screen.WorkAreaScreen.field_typed`: the ``Input.Changed``
message stops at the field instead of bubbling through the six containers above it.
"""

from typing import Protocol

from textual.containers import Horizontal
from textual.geometry import Size
from textual.reactive import Reactive
from textual.widgets import Input, Select, Static

from tr10tui.app.work_area.cached import CachedStatic, StyledWhenMounted
from tr10tui.textsafe import visible
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet.schema import MAX_TITLE_CHARS


class TypingTarget(Protocol):
    """What a :class:`FieldInput` tells its screen (the work area)."""

    def field_typed(self, entry: "FieldInput", text: str) -> None: ...


class FieldInput(StyledWhenMounted, Input):
    """An entry field bound to a worksheet path, typed in ``unit`` (a report unit)."""

    # Input grows its virtual size with every character, and Textual's Reactive for
    # it asks for a layout of the whole screen each time.  A FieldInput has a fixed
    # width and height, so a repaint is enough: this keeps a keystroke cheap.
    virtual_size: Reactive[Size] = Reactive(Size(0, 0), layout=False)

    def __init__(self, path: str, unit: str = "", **kwargs):
        kwargs.setdefault("compact", True)
        #: (the title as read, as shown): the shown text stands for the title as read.
        self._title = ("", "")
        if path == "title":  # the longest a worksheet file may hold: typing stops there
            kwargs.setdefault("max_length", MAX_TITLE_CHARS)
            kwargs["value"] = self._show_title(kwargs.get("value", ""))
        classes = kwargs.pop("classes", "")
        super().__init__(classes=f"field-input {classes}".strip(), select_on_focus=False, **kwargs)
        self.path = path
        self.unit = unit

    def on_input_changed(self, event: Input.Changed) -> None:
        event.stop()
        typed = self._title[0] if event.value == self._title[1] else event.value
        screen: TypingTarget = self.screen  # type: ignore[assignment]  (only the work area has fields)
        screen.field_typed(self, typed)

    def show_text(self, text: str) -> None:
        """Show ``text`` without it counting as typing (a loaded file, a units switch)."""
        with self.prevent(Input.Changed):
            self.value = self._show_title(text) if self.path == "title" else text

    def _show_title(self, title: str) -> str:
        """A title as the field shows it: its control characters (a newline, an escape)
        visible, as everywhere a title is shown; the worksheet keeps it as read."""
        self._title = (title, visible(title, limit=None))
        return self._title[1]


class FieldLabel(StyledWhenMounted, Static):
    """A field's label."""


class Field(StyledWhenMounted, Horizontal):
    """One labelled entry (an Input or a Select), its unit, and a hint or the reason it is wrong.

    The label, the control, the unit (entry fields only), and a line that shows
    the hint, or (marked in colour) the reason the value cannot be used.  A ``bare``
    field (the rocket's name, which nothing checks) has the label and the control alone.
    """

    def __init__(self, label: str, control, *, path: str, unit: str = "", hint: str = "",
                 id: str | None = None, bare: bool = False):
        super().__init__(id=id, classes="field")
        self.label = label
        self.control = control
        self.path = path
        self._unit = unit
        self._hint = hint
        self._problem: str | None = None
        self._bare = bare
        self._unit_text = self._info_text = None

    def compose(self):
        # A Static, not a Label (a Static of width auto, which the CSS sets to 24 here): each
        # Label is matched against the Label rules too, and their CSS parsed at start-up.
        yield FieldLabel(self.label, classes="field-label")
        yield self.control
        if self._bare:
            return
        if not isinstance(self.control, Select):
            self._unit_text = CachedStatic(self._unit, hide_empty=False, classes="field-unit")
            yield self._unit_text
        self._info_text = CachedStatic(self._info(), hide_empty=False, classes="field-info")
        yield self._info_text

    def _info(self) -> str:
        return "⚠ " + self._problem if self._problem else self._hint

    def _mounted(self) -> bool:
        return self.is_mounted and bool(self.children) and not self._bare

    def set_problem(self, message: str | None) -> None:
        if message == self._problem:
            return
        self._problem = message
        self.set_class(message is not None, "-bad")
        if self._mounted():
            self._info_text.show(self._info())

    @property
    def problem(self) -> str | None:
        return self._problem

    def set_unit(self, text: str) -> None:
        if text != self._unit:
            self._unit = text
            if self._mounted() and not isinstance(self.control, Select):
                self._unit_text.show(text)

    def set_hint(self, text: str) -> None:
        if text != self._hint:
            self._hint = text
            if self._mounted() and not self._problem:
                self._info_text.show(self._info())


def number_field(label: str, path: str, value, unit: str, input_id: str, system: str, *,
                 placeholder: str = "", hint: str = "") -> Field:
    """A labelled entry for the number at worksheet ``path`` (``value``, stored in ``unit``),
    shown and typed in ``system``'s units."""
    text = units.input_text(value, unit, system)
    entry = FieldInput(path, unit, value=text, placeholder=placeholder, id=input_id)
    return Field(label, entry, path=path, unit=unit_label(unit, system), hint=hint)


def unit_label(unit: str, system: str) -> str:
    """The unit a field shows beside its entry ('' for a plain number)."""
    return units.unit_label(unit, system) if unit else ""
