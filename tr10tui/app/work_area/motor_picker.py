"""The motor picker: a stage's motor chosen from a table of the worksheet's motor data set.

Opened by the stage's motor field (:class:`~tr10tui.app.work_area.pickers.MotorChoice`:
Enter, a click).  The table lists today's motors (the bundled library) or the
report's (:mod:`.motor_list`), and the user's motor files, each with its maker,
class, average thrust, burn time, total impulse, diameter and delays, the motors
no longer made marked; the search above it keeps the rows whose designation,
class, maker or diameter match what is typed (``C6``, ``D Quest``, ``24mm``).
The data set can be switched in the picker: a motor picked from the other list
switches the worksheet's ``motor_data``.  It dismisses with a :class:`Pick`, or
None (escape, Cancel).

The library's index is read when the picker opens, not at start-up.
"""

from __future__ import annotations

from textual import on
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Button, DataTable, Input, Label, Select, Static

from tr10tui.app.dialogs import Dialog
from tr10tui.app.work_area import motor_list, motor_table
from tr10tui.app.work_area.motor_list import MotorRow
from tr10tui.records import record
from tr10tui.worksheet import display_units as units

__all__ = ["DATA_SETS", "MotorPickerScreen", "Pick"]

#: The data sets the picker lists: (value of ``motor_data``, its words).
DATA_SETS = (("current", "today's motors (the motor library)"),
             ("report", "the report's motors (TR-10's figures)"))


@record(frozen=True)
class Pick:
    """What the picker chose: the motor field's value, the stage's maker, the data set."""

    #: The motor field's value (:func:`~tr10tui.app.work_area.pickers.pick_value`).
    value: str
    #: The stage's ``manufacturer`` (None: Estes, or a motor file's).
    maker: str | None
    #: The worksheet's ``motor_data`` the pick comes from (None: a motor file, either).
    data_set: str | None


class MotorPickerScreen(Dialog[Pick | None]):
    """Pick a stage's motor (module docstring).

    Parameters
    ----------
    title : str
        "Motor", "Stage 2 motor".
    data_set : str
        The worksheet's motor data set, "current" or "report": the list shown first.
    current : tuple of (str or None, str or None, str or None)
        The stage's motor now: (designation, maker, motor file).
    files : sequence
        The user's motor files, as (path, EngMotor) pairs.
    booster : bool
        A lower stage: a 0 s (booster) delay is offered first.
    system : str
        The units shown (the app's, report or metric).
    """

    BINDINGS = [Binding("escape", "cancel", "Cancel"),
                Binding("ctrl+t", "switch_data_set", "Other motor list")]
    # CSS, not DEFAULT_CSS: the app's dialogs.tcss (.dialog's width) would win over a default.
    CSS = """
    MotorPickerScreen .dialog.-picker { width: 130; max-width: 98%; height: 95%; padding: 0 1; }
    MotorPickerScreen #motor-search { margin: 1 0; }
    MotorPickerScreen #motor-table { height: 1fr; }
    MotorPickerScreen .picker-row { height: auto; margin: 0; }
    MotorPickerScreen .picker-row Label { padding: 0 1 0 0; }
    MotorPickerScreen #motor-data-set { width: 46; }
    MotorPickerScreen #motor-delay { width: 46; }
    MotorPickerScreen #motor-details { height: auto; color: $text-muted; margin: 0; }
    """

    def __init__(self, title: str, data_set: str, current=(None, None, None), files=(),
                 booster: bool = False, system: str = units.REPORT) -> None:
        super().__init__()
        self.title_text = title
        self.data_set = data_set if data_set in dict(DATA_SETS) else DATA_SETS[0][0]
        self.current = current
        self.booster = booster
        self.system = system
        self._files = motor_list.file_rows(files)
        self._lists: dict[str, list[MotorRow]] = {}
        #: The rows in the table, in its order.
        self.shown: list[MotorRow] = []
        #: The table's columns (motor_table.layout), and the list they were made for.
        self._layout: motor_table.Layout | None = None
        self._layout_of: str | None = None

    def rows(self, data_set: str) -> list[MotorRow]:
        """Every row of ``data_set``'s list (the library's index read at the first call)."""
        if data_set not in self._lists:
            made = motor_list.current_rows() if data_set == "current" else motor_list.report_rows()
            self._lists[data_set] = made + self._files
        return self._lists[data_set]

    def compose(self):
        with Vertical(classes="dialog -picker"):
            yield Label(f"{self.title_text}: choose a motor", classes="dialog-title")
            with Horizontal(classes="picker-row"):
                yield Label("List")
                yield Select([(words, value) for value, words in DATA_SETS], value=self.data_set,
                             allow_blank=False, compact=True, id="motor-data-set")
            yield Input(compact=True, placeholder="search: designation, class, maker or diameter "
                                    "(C6, D Quest, 24mm)", id="motor-search")
            yield DataTable(id="motor-table", cursor_type="row", zebra_stripes=True)
            yield Static("", id="motor-details", markup=False)
            with Horizontal(classes="picker-row"):
                yield Label("Delay")
                yield Select([], allow_blank=True, prompt="(pick a motor)", compact=True,
                             id="motor-delay")
            with Horizontal(classes="dialog-buttons"):
                yield Button("Choose", id="motor-choose", variant="primary")
                yield Button("Cancel", id="motor-cancel")

    def on_mount(self) -> None:
        self._fill(select_current=True)
        self.query_one("#motor-search", Input).focus()

    # ------------------------------------------------------------------ the table

    def _fill(self, select_current: bool = False) -> None:
        table = self.query_one("#motor-table", DataTable)
        text = self.query_one("#motor-search", Input).value
        whole = self.rows(self.data_set)
        if self._layout_of != self.data_set:  # the columns of this list (motor_table.py)
            self._layout_of = self.data_set
            self._layout = motor_table.layout(whole, self.system, _table_width(self.app.size.width))
            table.clear(columns=True)
            for column in self._layout.columns:
                table.add_column(column.heading, width=column.width, key=column.key)
        self.shown = motor_list.matching(whole, text)
        table.clear()
        for k, row in enumerate(self.shown):
            table.add_row(*self._layout.cells(row), key=str(k))
        here = self._current_row() if select_current else None
        typed = motor_list.parse_search(text).delay
        if typed is not None:  # "C6-5": the first motor made with that delay, Estes's first
            offering = [k for k, row in enumerate(self.shown) if typed in row.delays]
            if offering:
                here = min(offering, key=lambda k: self.shown[k].maker != "Estes")
        if here is not None:
            table.move_cursor(row=here, animate=False)
        self._show_row()

    def _current_row(self) -> int | None:
        from tr10tui.catalog.designations import code_of

        motor, maker, path = self.current
        if not motor and not path:
            return None
        for k, row in enumerate(self.shown):
            if path:
                if row.kind == "file" and row.file == path:
                    return k
            elif row.kind != "file" and row.designation == code_of(motor) \
                    and row.maker == (maker or "Estes"):
                return k
        return None

    def highlighted(self) -> MotorRow | None:
        """The row under the table's cursor (None: the search kept none)."""
        table = self.query_one("#motor-table", DataTable)
        if not self.shown or table.cursor_row is None or not 0 <= table.cursor_row < len(self.shown):
            return None
        return self.shown[table.cursor_row]

    def _show_row(self) -> None:
        row = self.highlighted()
        details = self.query_one("#motor-details", Static)
        delay = self.query_one("#motor-delay", Select)
        if row is None:
            details.update("No motor of this list matches the search." if self.shown == [] else "")
            delay.set_options([])
            return
        said = motor_table.status(row) if self._layout.status_below else ""
        details.update(f"{row.maker} {row.designation}{f' ({said})' if said else ''}: {row.note}")
        choices = motor_list.delay_choices(row)
        delay.set_options(choices)
        typed = motor_list.parse_search(self.query_one("#motor-search", Input).value).delay
        start = motor_list.starting_delay(row, self.current[0], self.booster, typed)
        if start in {c for _, c in choices}:
            delay.value = start

    @on(DataTable.RowHighlighted, "#motor-table")
    def _highlighted(self) -> None:
        self._show_row()

    @on(Input.Changed, "#motor-search")
    def _searched(self) -> None:
        self._fill()

    @on(Select.Changed, "#motor-data-set")
    def _data_set_changed(self, event: Select.Changed) -> None:
        if event.value is not Select.NULL and event.value != self.data_set:
            self.data_set = str(event.value)
            self._fill(select_current=True)

    def action_switch_data_set(self) -> None:
        other = next(value for value, _ in DATA_SETS if value != self.data_set)
        self.query_one("#motor-data-set", Select).value = other

    # ------------------------------------------------------------------ the answer

    def pick(self) -> Pick | None:
        """The highlighted motor with the delay chosen, or None."""
        from tr10tui.app.work_area.pickers import pick_value

        row = self.highlighted()
        if row is None:
            return None
        delay = self.query_one("#motor-delay", Select).value
        if delay is Select.NULL:
            delay = motor_list.starting_delay(row, None, self.booster)
        if row.kind == "file":
            return Pick(pick_value(row.designation_for(delay), path=row.file), None, None)
        maker = None if row.maker == "Estes" else row.maker
        name = row.designation_for(delay)
        return Pick(pick_value(name, maker=maker), maker, self.data_set)

    @on(Input.Submitted, "#motor-search")
    @on(DataTable.RowSelected, "#motor-table")
    @on(Button.Pressed, "#motor-choose")
    def _choose(self) -> None:
        chosen = self.pick()
        if chosen is not None:
            self.dismiss(chosen)

    def on_key(self, event) -> None:
        # Down from the search moves into the table (Tab does too).
        if event.key == "down" and self.focused is self.query_one("#motor-search", Input):
            event.stop()
            self.query_one("#motor-table", DataTable).focus()

    @on(Button.Pressed, "#motor-cancel")
    def action_cancel(self) -> None:
        self.dismiss(None)


#: The picker dialog's width, as its CSS gives it: 130 columns, at most 98 % of the screen's.
DIALOG_WIDTH, DIALOG_SHARE = 130, 0.98


def _table_width(screen_width: int) -> int:
    """The columns the motor table has for its cells in a screen ``screen_width`` wide: the
    dialog's width less its border (2), its padding (2) and the table's scroll bar (2)."""
    return min(DIALOG_WIDTH, int(screen_width * DIALOG_SHARE)) - 6
