"""What every study screen shares: the worksheet's rocket, a title, a problem line, a form.

A screen subclasses :class:`StudyScreen`, yields its body in ``compose_body``
and shows its study in ``compute`` (raising :class:`~tr10tui.errors.Tr10Error`
for a problem to show in words).  Its form is made of :func:`field` cells (a
label in words beside its input) laid out in a grid that wraps at 80 columns;
its plots are :class:`~tr10tui.app.studies.plot.StudyPlot`, given their charts
by :meth:`StudyScreen.show_charts`, and share one cursor read in the line
under them.  The look is ``studies.tcss`` beside this file.
"""

from __future__ import annotations

import math

from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.validation import Number
from textual.widget import Widget
from textual.widgets import DataTable, Footer, Input, Static

from tr10tui.app.modal import Modal
from tr10tui.app.studies.plot import StudyPlot
from tr10tui.errors import Tr10Error
from tr10tui.plots.study_curves import StudyChart, cursor_stops, nearest_stop, reading_text
from tr10tui.studies.checks import UNITLESS, check_number
from tr10tui.studies.rocket import study_rocket
from tr10tui.studies.settings import settings, updated_table
from tr10tui.textsafe import visible

__all__ = ["StudyScreen", "field", "number_input", "reset_table"]

#: What can take the focus in a study's body, in the order a screen's first one is looked for.
_FOCUSABLE = "Input, Select, Checkbox, Button, StudyPlot, DataTable"


def number_input(input_id: str, value=None, placeholder: str = "", *, minimum=None,
                 maximum=None) -> Input:
    """A compact number field (marked invalid as it is typed when out of range)."""
    text = "" if value is None else f"{value:g}"
    return Input(text, placeholder=placeholder, id=input_id, compact=True,
                 validators=[Number(minimum=minimum, maximum=maximum)],
                 validate_on=["changed", "submitted"])


def field(label: str, widget: Widget, *, label_id: str | None = None) -> Horizontal:
    """One cell of a study's form: ``label`` in words, then its input."""
    return Horizontal(Static(label, classes="label", id=label_id, markup=False), widget,
                      classes="field")


def reset_table(table: DataTable, *columns: str) -> None:
    """Empty ``table`` for new rows under ``columns`` (kept when they are already there)."""
    if [str(c.label) for c in table.columns.values()] == list(columns):
        table.clear()
    else:
        table.clear(columns=True)
        table.add_columns(*columns)


class StudyScreen(Modal[dict | None]):
    """What every study screen shares: the worksheet's rocket, a title, a problem line.

    Parameters
    ----------
    worksheet : tr10tui.worksheet.Worksheet
        Copied; the screen never changes it.
    base_dir : path, optional
        The folder motor files are relative to (the worksheet's).
    """

    CSS_PATH = "studies.tcss"
    #: The form wraps to two fields a row below 110 columns, three at or above.
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (110, "-wide")]
    AUTO_FOCUS = ""  # the screen focuses its first field itself (on_mount), app or no app
    BINDINGS = [Binding("escape", "close", "Close")]
    TITLE_TEXT = "Study"
    NEED_MOTOR = True

    def __init__(self, worksheet, base_dir=None, **kwargs) -> None:
        super().__init__(**kwargs)
        self.worksheet = worksheet.copy()
        self.base_dir = base_dir
        #: Worksheet-file tables this screen changed (what it dismisses with).
        self.changes: dict = {}
        self.problem: str | None = None
        #: The charts on screen by plot id, the cursor's stops and where it stands.
        self.charts: dict[str, object] = {}
        self.cursor_stops = None
        self.cursor_index: int | None = None
        try:
            self.rocket = study_rocket(self.worksheet, base_dir, need_motor=self.NEED_MOTOR)
        except Tr10Error as err:
            self.rocket = None
            self.problem = str(err)

    def compose(self) -> ComposeResult:
        with Vertical(classes="study-box"):
            yield Static(f"{self.TITLE_TEXT} — {visible(self.worksheet.title)}", classes="study-title",
                         markup=False)
            yield Static("", id="study-problem", classes="study-problem")
            if self.rocket is not None:
                yield from self.compose_body()
            yield Footer()

    def compose_body(self) -> ComposeResult:  # pragma: no cover - every screen has one
        yield from ()

    def on_mount(self) -> None:
        self.update_study()
        first = self.query(_FOCUSABLE).first() if self.query(_FOCUSABLE) else None
        if first is not None:
            first.focus()

    # ------------------------------------------------------------------ the study

    def update_study(self) -> None:
        """Compute the study again and show it; a problem is shown instead of a crash."""
        line = self.query_one("#study-problem", Static)
        if self.rocket is None:
            self._show_problem(line, self.problem)
            return
        try:
            self.compute()
        except Tr10Error as err:
            self.problem = str(err)
            self._show_problem(line, self.problem)
        else:
            self.problem = None
            line.update("")
            line.display = False

    def _show_problem(self, line, text) -> None:
        line.update(text or "")
        line.display = True

    def compute(self) -> None:  # pragma: no cover - every screen has one
        """Compute and show the study; raise Tr10Error for a problem to show."""

    def read_number(self, input_id: str, name: str, unit: str = UNITLESS, default=None):
        """The number typed in ``#input_id``, ``default`` when blank.

        Only that it is a finite number is checked here (InputError in words
        otherwise, :func:`~tr10tui.studies.checks.check_number`); its range is the
        study's to check.
        """
        text = self.query_one(f"#{input_id}", Input).value.strip()
        if not text:
            return default
        return check_number(text, name, unit, low=-math.inf)

    def read_whole(self, input_id: str, name: str, default=None):
        """As :meth:`read_number`, an int when the number is whole (the study refuses any other)."""
        value = self.read_number(input_id, name, default=default)
        return int(value) if isinstance(value, float) and value.is_integer() else value

    # ------------------------------------------------------------------ settings

    def remember(self, table: str, name: str, values: dict) -> None:
        """Keep the study's settings for the worksheet file, if they differ from what it holds."""
        try:
            old = settings(self.worksheet, table, name)
        except Tr10Error:
            old = None
        new = {k: v for k, v in values.items() if v is not None}
        if new != old and not (old is None and not new):
            self.worksheet.extra[table] = updated_table(self.worksheet, table, name, values)
            self.changes[table] = self.worksheet.extra[table]

    def saved_settings(self, table: str, name: str) -> dict:
        try:
            return settings(self.worksheet, table, name)
        except Tr10Error:
            return {}

    # ------------------------------------------------------------------ plots and cursor

    def show_charts(self, charts: dict[str, object]) -> None:
        """Show each chart in the plot of that id, with the screen's one cursor.

        The cursor stays where it stood when the x axis is the same input and
        still holds it; otherwise it starts at the worksheet's own value.
        """
        old = self._study_charts()
        self.charts = dict(charts)
        new = self._study_charts()
        if new:
            stops = cursor_stops(new[0])
            here = self.cursor_x
            same_axis = bool(old) and old[0].x_label == new[0].x_label and \
                old[0].x_names == new[0].x_names
            if here is None or not same_axis or not stops[0] <= here <= stops[-1]:
                here = new[0].marks[0].x if new[0].marks else None
            self.cursor_stops, self.cursor_index = stops, nearest_stop(stops, here)
        else:
            self.cursor_stops = self.cursor_index = None
        for plot_id, chart in charts.items():
            self.query_one(f"#{plot_id}", StudyPlot).show(chart, self.cursor_x)
        self._show_reading()

    @property
    def cursor_x(self) -> float | None:
        """Where the cursor stands [the x unit of the screen's charts], None without one."""
        if self.cursor_stops is None or self.cursor_index is None:
            return None
        return float(self.cursor_stops[self.cursor_index])

    def _study_charts(self) -> list[StudyChart]:
        return [c for c in self.charts.values() if isinstance(c, StudyChart)]

    def _show_reading(self) -> None:
        lines = self.query("#study-reading")
        if not lines:
            return
        charts = self._study_charts()
        x = self.cursor_x
        text = reading_text(charts, x) if charts and x is not None else ""
        lines.first(Static).update(text)

    @on(StudyPlot.CursorMoved)
    def _cursor_moved(self, event: StudyPlot.CursorMoved) -> None:
        if self.cursor_stops is None:
            return
        last = self.cursor_stops.size - 1
        if event.to_end:
            index = 0 if event.steps < 0 else last
        else:
            index = min(max(self.cursor_index + event.steps, 0), last)
        self.cursor_index = index
        for plot in self.query(StudyPlot):
            plot.move_cursor(self.cursor_x)
        self._show_reading()

    def action_close(self) -> None:
        self.dismiss(dict(self.changes) or None)
