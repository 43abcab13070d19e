"""An entry field of the work area: its label, the control, the unit, and a hint or a problem.

A keystroke in a :class:`FieldInput` goes straight to the screen's
:meth:`~tr10tui.app.work_area.screen.WorkAreaScreen.field_typed`: the ``Input.Changed``
message stops at the field instead of bubbling through the six containers above it.
"""

from typing import Protocol

from textual.content import Content
from textual.geometry import Size
from textual.reactive import Reactive
from textual.widget import Widget
from textual.widgets import Input

from tr10tui.app.work_area.cached import StyledWhenMounted
from tr10tui.app.work_area.lazy_parts import LazyParts
from tr10tui.textsafe import visible
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet.limits import MAX_TITLE_CHARS


class TypingTarget(Protocol):
    """What a :class:`FieldInput` tells its screen (the work area)."""

    def field_typed(self, entry: "FieldInput", text: str) -> None: ...


class FieldInput(LazyParts, StyledWhenMounted, Input):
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
        shown = kwargs.pop("value", None)
        super().__init__(classes=f"field-input {classes}".strip(), select_on_focus=False, **kwargs)
        self.path = path
        self.unit = unit
        if shown:
            # What the field is made with is shown, not typed: Input would say it changed,
            # and a value shown rounded (0.4303 for a file's 0.430342335784881) would then
            # replace the file's, and the worksheet open as changed.
            with self.prevent(Input.Changed):
                self.value = shown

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


class Field(StyledWhenMounted, Widget):
    """One labelled entry (an Input, or a Choice of a list), its unit, and a hint or the reason it is wrong.

    The control is the field's one child; the field draws the rest itself, as text around
    it: the label in the control's left margin, the unit (entry fields only) in its right
    margin, and after that a hint, or (marked in colour) the reason the value cannot be
    used.  So the columns are the control's margins in the CSS (``work_area.tcss``), and a
    field is two widgets, not five: the work area has some twenty fields, and every widget
    costs its share of each layout and of the start.  A ``bare`` field (the rocket's name,
    which nothing checks) has the label and the control alone.

    Lines too long for their column wrap, and the field grows to the taller column.
    """

    #: The narrowest hint column worth having: below it the hint goes under the control.
    MIN_INFO_WIDTH = 12

    def __init__(self, label: str, control, *, path: str, unit: str = "", hint: str = "",
                 id: str | None = None, bare: bool = False):
        super().__init__(control, id=id, classes="field")
        self.label = label
        self.control = control
        self.path = path
        self._unit = unit if not bare and isinstance(control, Input) else ""
        self._hint = hint
        self._problem: str | None = None
        self._bare = bare
        self._height: int | None = None

    # -------------------------------------------------------------- what it shows

    @property
    def unit(self) -> str:
        """The unit shown beside the control ('' for none)."""
        return self._unit

    @property
    def info(self) -> str:
        """The line after the unit: the problem (marked ⚠) or the hint ('' for a bare field)."""
        if self._bare:
            return ""
        return "⚠ " + self._problem if self._problem else self._hint

    @property
    def problem(self) -> str | None:
        return self._problem

    def set_problem(self, message: str | None) -> None:
        if message != self._problem:
            self._problem = message
            self.set_class(message is not None, "-bad")
            self._changed()

    def set_unused(self, unused: bool) -> None:
        """Mark the field as not used (dimmed, its hint in the warning colour), or not."""
        if unused != self.has_class("-unused"):
            self.set_class(unused, "-unused")
            self._changed()

    def set_unit(self, text: str) -> None:
        if text != self._unit and not self._bare and isinstance(self.control, Input):
            self._unit = text
            self._changed()

    def set_hint(self, text: str) -> None:
        if text != self._hint:
            self._hint = text
            self._changed()

    def _changed(self) -> None:
        """Repaint; and lay out again only when the field's height changes."""
        if not self.is_mounted:
            return
        width = self.content_region.width
        height = self._lines_needed(width) if width else None
        self.refresh(layout=height is None or height != self._height)

    # -------------------------------------------------------------- drawing

    def _columns(self, width: int) -> tuple[int, int, int, int]:
        """(label, control, unit, hint) column widths for a field ``width`` cells wide."""
        margin = self.control.styles.margin
        control = self.control.outer_size.width
        if not control:  # not laid out yet: its width from the CSS, if that is in cells
            scalar = self.control.styles.width
            control = int(scalar.value) if scalar is not None and scalar.is_cells else 0
        return (margin.left, control, margin.right,
                max(0, width - margin.left - control - margin.right))

    def _wrapped(self, width: int) -> tuple[tuple[int, int, int, int], list[Content],
                                            list[Content], bool]:
        """The columns (:meth:`_columns`), the label's lines, the hint's lines, and whether
        the hint goes under the control."""
        columns = self._columns(width)
        label_w, info_w = columns[0], columns[3]
        label = Content(self.label).wrap(max(1, label_w - 1)) if label_w > 1 else []
        info = self.info
        below = bool(info) and info_w < self.MIN_INFO_WIDTH
        if below:
            info_w = max(1, width - label_w)
        return columns, label, (Content(info).wrap(info_w) if info else []), below

    @staticmethod
    def _rows(label: list, info: list, below: bool) -> int:
        """The lines the field takes: the label's beside the hint's, or the hint's under."""
        top = max(1, len(label))
        return top + len(info) if below else max(top, len(info))

    def _lines_needed(self, width: int) -> int:
        _, label, info, below = self._wrapped(width)
        return self._rows(label, info, below)

    def get_content_height(self, container: Size, viewport: Size, width: int) -> int:
        self._height = self._lines_needed(width) if width else 0
        return max(self._height, super().get_content_height(container, viewport, width))

    def _styles(self) -> dict[str, str]:
        """The label's, unit's and hint's styles: a problem in the error colour, a field not
        used dimmed with its hint in the warning colour.  Theme variables, not component
        classes: each of those would be styled as a node of its own, three per field.  The
        field's own colour (work_area.tcss) is the hint's: $text-muted is a blend with the
        background, which the CSS knows and a Content style does not."""
        if self.has_class("-bad"):
            return {"label": "$text-error bold", "unit": "$foreground", "info": "$text-error bold"}
        if self.has_class("-unused"):
            return {"label": "$foreground dim", "unit": "$foreground", "info": "$text-warning"}
        return {"label": "$foreground", "unit": "$foreground", "info": ""}

    def render(self) -> Content:
        width = self.content_region.width
        if not width:
            return Content("")
        (label_w, control_w, unit_w, _), label, info, below = self._wrapped(width)
        style = self._styles()
        top = max(1, len(label))
        lines = []
        for row in range(self._rows(label, info, below)):
            left = label[row] if row < len(label) else Content("")
            line = [left.pad_right(label_w - left.cell_length).stylize(style["label"])]
            if below and row >= top:
                line.append(info[row - top].stylize(style["info"]))
            else:
                unit = Content(f" {self._unit}" if row == 0 and self._unit else "").truncate(unit_w)
                line += [Content(" " * control_w),
                         unit.pad_right(unit_w - unit.cell_length).stylize(style["unit"])]
                if not below and row < len(info):
                    line.append(info[row].stylize(style["info"]))
            lines.append(Content.assemble(*line))
        return Content("\n").join(lines)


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
